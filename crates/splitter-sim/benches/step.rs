//! One `World::step` with 300 falling shards: the default pane broken at
//! 30 m/s (seed 1 gives 300 loose fragments), knocked out at 1.5 m/s
//! towards −z. Measured in flight (0.25 s after the knock-out) and at the
//! landing (0.6 s), when most contacts are new.

use criterion::{criterion_group, criterion_main, Criterion};
use splitter::{Fracture, Model, Pane, Strike};
use splitter_sim::World;

fn world_after(steps: usize) -> World {
    let pane = Pane::default();
    let strike = Strike::new(pane.center(), 30.0, 1);
    let mut fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    let mut world = World::new(&pane).unwrap();
    world.sync(&fracture);
    let n = world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
    assert!(n >= 300, "only {n} loose shards");
    for _ in 0..steps {
        world.step();
    }
    world
}

fn step(c: &mut Criterion) {
    for (name, steps) in [("step_300_in_flight", 15), ("step_300_landing", 36)] {
        c.bench_function(name, |b| {
            b.iter_batched(
                || world_after(steps),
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
