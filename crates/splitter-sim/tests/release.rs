//! Pieces a strike frees fall at once, pushed by the projectile
//! ([`Release::OnStrike`], the default), or wait in the pane until knocked
//! out ([`Release::OnKnockOut`], the 2004 report's behaviour).

mod common;
use common::*;
use splitter::{Fracture, Model, Pane, Strike};
use splitter_sim::{Release, Settings, World};

fn struck(velocity: f64, seed: u64, settings: Settings) -> (World, Fracture, Strike) {
    let pane = Pane::default();
    let strike = Strike::new(pane.center(), velocity, seed);
    let mut fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    let mut world = World::with_settings(&pane, settings).unwrap();
    world.struck(&mut fracture, &strike);
    (world, fracture, strike)
}

#[test]
fn a_piece_freed_by_a_strike_starts_moving_without_a_knock_out() {
    let (mut world, fracture, _) = struck(30.0, 1, Settings::default());
    assert!(world.body_count() > 10, "{} bodies", world.body_count());
    assert!(fracture.fragments().iter().all(|f| !f.loose));
    // A point of each piece, pane frame, and where it is in the world.
    let point = |world: &World, i: usize| {
        let p = inside(fragment_of(world, &fracture, i));
        world.motion(i).unwrap().apply([p.x, p.y, 0.0])
    };
    let start: Vec<_> = (0..world.body_count()).map(|i| point(&world, i)).collect();
    for _ in 0..20 {
        world.step();
    }
    for (i, s) in start.iter().enumerate() {
        let now = point(&world, i);
        // A third of a second: g t² / 2 ≈ 0.5 m down in free fall, or
        // pushed out of the pane towards −z.
        let dropped = s[1] - now[1];
        let pushed = s[2] - now[2];
        assert!(
            dropped > 0.1 || pushed > 0.05,
            "body {i} has not moved: {s:?} → {now:?}"
        );
    }
}

#[test]
fn pieces_near_the_impact_are_pushed_hardest_and_off_centre_pushes_spin() {
    let (world, fracture, strike) = struck(30.0, 1, Settings::default());
    // Just after the strike, before any step: the push alone.
    let mut near = (f64::INFINITY, 0.0);
    let mut far = (0.0, 0.0);
    let mut spinning = 0;
    for i in 0..world.body_count() {
        let f = fragment_of(&world, &fracture, i);
        let c = inside(f);
        let d = c.distance(strike.at);
        let m = world.motion(i).unwrap();
        let vz = -f64::from(m.linvel[2]);
        assert!(vz >= 0.0, "body {i} pushed towards the player: {vz}");
        if d < near.0 {
            near = (d, vz);
        }
        if d > far.0 {
            far = (d, vz);
        }
        let (_, w) = speeds(&m);
        spinning += usize::from(w > 2.0);
    }
    assert!(near.1 > far.1, "near {near:?}, far {far:?}");
    assert!(spinning > 0, "no piece spins from its push");
}

#[test]
fn a_heavier_projectile_pushes_harder() {
    let light = Settings {
        projectile_mass: 0.05,
        ..Settings::default()
    };
    let heavy = Settings {
        projectile_mass: 0.5,
        ..Settings::default()
    };
    let total = |s: Settings| {
        let (world, _, _) = struck(30.0, 1, s);
        (0..world.body_count())
            .map(|i| {
                let m = world.motion(i).unwrap();
                -f64::from(m.linvel[2]) * world.bodies()[i].mass
            })
            .sum::<f64>()
    };
    let (a, b) = (total(light), total(heavy));
    assert!(b > 5.0 * a, "{a} vs {b} kg·m/s");
}

#[test]
fn with_release_on_knock_out_loose_pieces_wait_in_the_pane() {
    let settings = Settings {
        release: Release::OnKnockOut,
        ..Settings::default()
    };
    let (mut world, mut fracture, _) = struck(30.0, 1, settings);
    assert_eq!(world.body_count(), 0);
    let loose = fracture.fragments().iter().filter(|f| f.loose).count();
    assert!(loose > 10);
    for _ in 0..10 {
        world.step();
    }
    assert_eq!(world.body_count(), 0);
    assert_eq!(world.knock_out(&mut fracture, [0.0, 0.0, -1.5]), loose);
}

#[test]
fn bad_settings_are_errors_not_panics() {
    let pane = Pane::default();
    for s in [
        Settings {
            projectile_mass: f64::NAN,
            ..Settings::default()
        },
        Settings {
            push_fraction: 2.0,
            ..Settings::default()
        },
        Settings {
            length_unit: 0.0,
            ..Settings::default()
        },
        Settings {
            solver_iterations: 0,
            ..Settings::default()
        },
    ] {
        assert!(World::with_settings(&pane, s).is_err(), "{s:?}");
    }
}

#[test]
fn the_same_strike_releases_bit_identical_falls() {
    let settings = Settings {
        shard_contacts: true,
        convex_parts: true,
        ..Settings::default()
    };
    let run = |settings: Settings| {
        let (mut world, _, _) = struck(25.0, 3, settings);
        for _ in 0..90 {
            world.step();
        }
        let mut t = Vec::new();
        world.transforms_into(&mut t);
        t.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    for s in [Settings::default(), settings] {
        let (a, b) = (run(s), run(s));
        assert!(!a.is_empty());
        assert_eq!(a, b);
    }
}
