//! The World's contract: errors, transforms, mass, knock-out bookkeeping,
//! determinism.

mod common;
use common::*;
use splitter::Pane;
use splitter_sim::{World, GLASS_DENSITY};

#[test]
fn bad_panes_are_errors_not_panics() {
    for (w, h, t) in [
        (f64::NAN, 1.0, 0.006),
        (0.0, 1.0, 0.006),
        (1.0, 1.0, -0.006),
        (1e9, 1.0, 0.006),
        (100.0, 0.5, 0.006),
    ] {
        assert!(World::new(&Pane::new(w, h, t)).is_err(), "{w} {h} {t}");
    }
    for (w, h) in [(0.01, 0.01), (100.0, 100.0), (0.5, 2.0)] {
        assert!(World::new(&Pane::new(w, h, 0.006)).is_ok(), "{w} {h}");
    }
}

#[test]
fn unmoved_bodies_sit_at_the_pane_origin() {
    let (pane, fracture) = broken(30.0, 1);
    let world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    let mut t = Vec::new();
    world.transforms_into(&mut t);
    assert_eq!(t.len(), 7 * world.body_count());
    let o = world.room().pane_origin;
    for body in t.chunks_exact(7) {
        assert_eq!(body[..3], [o[0] as f32, o[1] as f32, o[2] as f32]);
        assert_eq!(body[3..], [0.0, 0.0, 0.0, 1.0]);
    }
}

#[test]
fn mass_is_density_times_volume() {
    let (pane, fracture) = broken(30.0, 1);
    let world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    for (i, body) in world.bodies().iter().enumerate() {
        let f = fragment_of(&world, &fracture, i);
        let expected = GLASS_DENSITY * f.area * pane.thickness;
        assert!(
            (body.mass - expected).abs() <= 1e-5 * expected,
            "{} vs {expected}",
            body.mass
        );
    }
}

#[test]
fn knocking_out_twice_adds_nothing_and_reset_allows_again() {
    let (pane, fracture) = broken(30.0, 1);
    let mut world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    let n = world.body_count();
    for _ in 0..10 {
        world.step();
    }
    assert_eq!(world.knock_out(&fracture, [0.0, 0.0, -1.5]), 0);
    assert_eq!(world.body_count(), n);
    world.reset();
    assert_eq!(world.body_count(), 0);
    assert_eq!(world.knock_out(&fracture, [0.0, 0.0, -1.5]), n);
    // A non-finite push is no push, not a panic.
    world.reset();
    assert_eq!(
        world.knock_out(&fracture, [f64::NAN, f64::INFINITY, 0.0]),
        n
    );
    world.step();
}

#[test]
fn the_same_inputs_give_bit_identical_transforms() {
    let run = || {
        let (pane, fracture) = broken(40.0, 5);
        let mut world = knocked_out(&pane, &fracture, [0.2, 0.0, -1.5]);
        let mut t = Vec::new();
        for _ in 0..120 {
            world.step();
        }
        world.transforms_into(&mut t);
        t.iter().map(|v| v.to_bits()).collect::<Vec<_>>()
    };
    let (a, b) = (run(), run());
    assert!(!a.is_empty());
    assert_eq!(a, b);
    // And a reset world repeats a fresh one.
    let (pane, fracture) = broken(40.0, 5);
    let mut world = knocked_out(&pane, &fracture, [0.2, 0.0, -1.5]);
    for _ in 0..30 {
        world.step();
    }
    world.reset();
    world.knock_out(&fracture, [0.2, 0.0, -1.5]);
    for _ in 0..120 {
        world.step();
    }
    let mut t = Vec::new();
    world.transforms_into(&mut t);
    assert_eq!(t.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), a);
}
