//! The World's contract: errors, transforms, mass, knock-out bookkeeping
//! (what falls is the engine's fallen list, each piece once), determinism.

mod common;
use common::*;
use splitter::{Fracture, Hit, Pane, Strike};
use splitter_sim::{Settings, World, GLASS_DENSITY};
use std::collections::BTreeSet;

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
fn unmoved_bodies_map_the_pane_frame_to_the_pane_origin() {
    let (pane, fracture) = broken(30.0, 1);
    let world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    let mut t = Vec::new();
    world.transforms_into(&mut t);
    assert_eq!(t.len(), 7 * world.body_count());
    let o = world.room().pane_origin;
    for body in t.chunks_exact(7) {
        // A body's own origin is its centre of mass; the pane frame's origin
        // comes back through one f32 subtraction (a rounding of ~0.1 µm).
        for k in 0..3 {
            let off = (f64::from(body[k]) - o[k]).abs();
            assert!(off < 1e-6, "{:?} vs {o:?}", &body[..3]);
        }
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
    let (pane, mut fracture) = broken(30.0, 1);
    let mut world = World::new(&pane).unwrap();
    world.sync(&fracture);
    let n = world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
    assert!(n > 0);
    assert_eq!(fracture.fallen().len(), n);
    assert!(fracture.fragments().iter().all(|f| !f.loose));
    for _ in 0..10 {
        world.step();
    }
    assert_eq!(world.knock_out(&mut fracture, [0.0, 0.0, -1.5]), 0);
    assert_eq!(world.drop_fallen(&fracture, [0.0, 0.0, -1.5]), 0);
    assert_eq!(world.body_count(), n);
    // After a reset the world takes the fallen list from its start again.
    world.reset();
    assert_eq!(world.body_count(), 0);
    assert_eq!(world.knock_out(&mut fracture, [0.0, 0.0, -1.5]), n);
    // A non-finite push is no push, not a panic.
    world.reset();
    assert_eq!(
        world.drop_fallen(&fracture, [f64::NAN, f64::INFINITY, 0.0]),
        n
    );
    world.step();
}

/// The loose fragments in place of `fracture`, by id.
fn loose_ids(fracture: &Fracture) -> BTreeSet<u32> {
    fracture
        .fragments()
        .iter()
        .filter(|f| f.loose)
        .map(|f| f.id)
        .collect()
}

#[test]
fn a_strike_on_a_loose_piece_drops_only_that_piece() {
    let (pane, mut fracture) = broken(30.0, 1);
    let mut world = World::new(&pane).unwrap();
    world.sync(&fracture);
    let loose = loose_ids(&fracture);
    assert!(loose.len() > 2, "{} loose pieces", loose.len());
    // Nothing has left the pane yet.
    assert_eq!(world.drop_fallen(&fracture, [0.0, 0.0, -1.5]), 0);
    let piece = fracture
        .fragments()
        .iter()
        .find(|f| f.loose)
        .unwrap()
        .clone();
    let outcome = fracture
        .strike(&Strike::new(inside(&piece), 20.0, 2))
        .unwrap();
    assert_eq!(outcome.hit, Hit::Loose { fragment: piece.id });
    assert_eq!(world.drop_fallen(&fracture, [0.0, 0.0, -1.5]), 1);
    assert_eq!(world.body_count(), 1);
    let body = world.bodies()[0];
    assert_eq!(body.fragment_id, piece.id);
    let expected = GLASS_DENSITY * piece.area * pane.thickness;
    assert!(
        (body.mass - expected).abs() <= 1e-5 * expected,
        "{} vs {expected}",
        body.mass
    );
    // The other loose pieces stay in place, with no body, however often
    // the fallen are dropped; the struck one falls.
    let rest = loose_ids(&fracture);
    assert_eq!(rest.len(), loose.len() - 1);
    assert!(!rest.contains(&piece.id));
    let y0 = world.motion(0).unwrap().translation[1];
    for _ in 0..30 {
        assert_eq!(world.drop_fallen(&fracture, [0.0, 0.0, -1.5]), 0);
        world.step();
    }
    assert_eq!(world.body_count(), 1);
    assert!(world.motion(0).unwrap().translation[1] < y0 - 0.05);
    // Knocking the rest out adds them, each once, after the first.
    assert_eq!(
        world.knock_out(&mut fracture, [0.0, 0.0, -1.5]),
        loose.len() - 1
    );
    assert_eq!(world.body_count(), loose.len());
    let ids: Vec<u32> = world.bodies().iter().map(|b| b.fragment_id).collect();
    assert_eq!(ids[0], piece.id);
    assert_eq!(ids.iter().copied().collect::<BTreeSet<_>>(), loose);
    let fallen: Vec<u32> = fracture.fallen().iter().map(|f| f.id).collect();
    assert_eq!(ids, fallen, "bodies in the order the pieces fell");
    assert_eq!(world.knock_out(&mut fracture, [0.0, 0.0, -1.5]), 0);
    assert_eq!(world.drop_fallen(&fracture, [0.0, 0.0, -1.5]), 0);
    assert_eq!(world.body_count(), loose.len());
}

#[test]
fn a_reset_pane_is_followed_from_its_first_fallen_piece() {
    let (pane, mut fracture) = broken(30.0, 1);
    let mut world = World::new(&pane).unwrap();
    world.sync(&fracture);
    let n = world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
    assert!(n > 1);
    // The same pane broken afresh (as after the app's reset, had it kept
    // the world's bodies): its one fallen piece is new to the world.
    let (_, mut again) = broken(30.0, 1);
    world.sync(&again);
    let piece = again.fragments().iter().find(|f| f.loose).unwrap().clone();
    let outcome = again.strike(&Strike::new(inside(&piece), 20.0, 2)).unwrap();
    assert_eq!(outcome.hit, Hit::Loose { fragment: piece.id });
    assert_eq!(world.drop_fallen(&again, [0.0, 0.0, -1.5]), 1);
    assert_eq!(world.bodies()[n].fragment_id, piece.id);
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
    world.knock_out(&mut fracture.clone(), [0.2, 0.0, -1.5]);
    for _ in 0..120 {
        world.step();
    }
    let mut t = Vec::new();
    world.transforms_into(&mut t);
    assert_eq!(t.iter().map(|v| v.to_bits()).collect::<Vec<_>>(), a);
}

/// `World::overlaps` measures the exact colliders: in the pane, before any
/// step, the shards lie where the glass was, each drawn in by 0.2 mm, so no
/// collider overlaps another, the held glass or the room, with hull
/// colliders (the default) and with convex parts. (Stock parry 0.31.1 made
/// neighbours overlap by up to 4.8 mm here; `sliver_contact.rs` pins why.)
#[test]
fn in_the_pane_no_collider_overlaps_another_hulls_or_convex_parts() {
    let (pane, fracture) = broken(30.0, 1);
    for parts in [false, true] {
        let settings = Settings {
            convex_parts: parts,
            ..Settings::default()
        };
        let mut world = World::with_settings(&pane, settings).unwrap();
        world.sync(&fracture);
        assert!(world.knock_out(&mut fracture.clone(), [0.0; 3]) > 100);
        let o = world.overlaps();
        assert_eq!(o.worst_collider(), 0.0, "convex parts {parts}: {o:?}");
        assert_eq!(o.floor, 0.0, "{o:?}");
        assert_eq!(o.deepest_pair, None);
    }
}
