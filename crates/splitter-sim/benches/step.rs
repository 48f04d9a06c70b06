//! One `World::step` with 300 falling shards: the default pane broken at
//! 30 m/s (seed 1 gives 300 loose fragments), knocked out at 1.5 m/s
//! towards −z. Measured in flight (0.25 s after the knock-out) and at the
//! landing (0.6 s), when most contacts are new; with the default settings
//! (hull colliders, no shard-to-shard contacts) and with shard contacts on
//! and convex-part colliders; and the same pane's pieces released by the
//! strike itself (pushed by the projectile, spread out), 1 s after it.

use criterion::{criterion_group, criterion_main, Criterion};
use splitter::{Fracture, Model, Pane, Strike};
use splitter_sim::{Settings, World};

fn world_after(steps: usize, settings: Settings, on_strike: bool) -> World {
    let pane = Pane::default();
    let strike = Strike::new(pane.center(), 30.0, 1);
    let mut fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    let mut world = World::with_settings(&pane, settings).unwrap();
    let n = if on_strike {
        world.struck(&mut fracture, &strike)
    } else {
        world.sync(&fracture);
        world.knock_out(&mut fracture, [0.0, 0.0, -1.5])
    };
    assert!(n >= 300, "only {n} loose shards");
    for _ in 0..steps {
        world.step();
    }
    world
}

fn step(c: &mut Criterion) {
    let contacts = Settings {
        shard_contacts: true,
        convex_parts: true,
        ..Settings::default()
    };
    let cases = [
        ("step_300_in_flight", 15, Settings::default(), false),
        ("step_300_landing", 36, Settings::default(), false),
        ("step_300_contacts_in_flight", 15, contacts, false),
        ("step_300_contacts_landing", 36, contacts, false),
        ("step_300_contacts_released_by_strike", 60, contacts, true),
    ];
    for (name, steps, settings, on_strike) in cases {
        c.bench_function(name, |b| {
            b.iter_batched(
                || world_after(steps, settings, on_strike),
                |mut world| world.step(),
                criterion::BatchSize::LargeInput,
            )
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().sample_size(20);
    targets = step
}
criterion_main!(benches);
