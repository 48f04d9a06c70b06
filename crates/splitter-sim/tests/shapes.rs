//! Shaped panes in the room: the fill closes the bounding box's opening
//! around the outline, shards knocked out of a circle or an arch fall
//! through the glass's opening only, and none ends inside the fill, the
//! frame or the wall.

mod common;
use common::*;
use splitter::{Fracture, Model, Pane, Point, Shape, Strike};
use splitter_sim::{Room, FRAME_HALF_DEPTH};

/// How deep a resting shard's collider may sit in a static collider,
/// metres: rapier's allowed overlap (0.5 mm) and a little more.
const DEPTH: f64 = 1e-3;
/// How far a resting shard may sink into the floor, metres (as in
/// `fall.rs`).
const SINK: f64 = 0.01;

/// `shape` in a 1.2 × 1.0 m box, annealed, broken at its centre at
/// 30 m/s with `seed`.
fn shaped_break(shape: Shape, seed: u64) -> (Pane, Fracture) {
    let pane = Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
    let centre = Point::new(0.5 * pane.width, 0.5 * pane.height);
    let strike = Strike::new(centre, 30.0, seed);
    let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    (pane, fracture)
}

/// True when world point (x, y) lies inside a ring of the fill.
fn in_fill(room: &Room, x: f64, y: f64) -> bool {
    room.fill.iter().any(|ring| {
        let n = ring.len();
        (0..n).all(|i| {
            let (a, b) = (ring[i], ring[(i + 1) % n]);
            (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) > 0.0
        })
    })
}

#[test]
fn the_fill_closes_the_box_around_the_outline_and_rectangles_have_none() {
    assert!(Room::for_pane(&Pane::default()).fill.is_empty());
    assert_eq!(
        Room::for_pane(
            &Pane::with_outline(
                &[
                    Point::new(0.0, 0.0),
                    Point::new(1.4, 0.0),
                    Point::new(1.4, 1.4),
                    Point::new(0.0, 1.4)
                ],
                0.006
            )
            .unwrap()
        ),
        Room::for_pane(&Pane::default())
    );
    for shape in [Shape::Circle, Shape::Arch, Shape::Car] {
        let pane = Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
        let outline = pane.outline().unwrap();
        let room = Room::for_pane(&pane);
        let o = room.pane_origin;
        // A grid over the box: every point is glass or fill, never both
        // (points on a boundary skipped).
        let mut fill = 0;
        for i in 1..60 {
            for j in 1..50 {
                let (x, y) = (pane.width * i as f64 / 60.0, pane.height * j as f64 / 50.0);
                let glass = outline.contains(Point::new(x, y));
                let filled = in_fill(&room, o[0] + x, o[1] + y);
                assert!(glass != filled || !glass, "{shape:?}: ({x}, {y}) both");
                fill += usize::from(filled);
                if !glass && !filled {
                    // Only on a boundary: a nudge lands in one of them.
                    let near = (-1..=1).any(|a| {
                        (-1..=1).any(|b| {
                            let (x, y) = (x + 1e-6 * a as f64, y + 1e-6 * b as f64);
                            in_fill(&room, o[0] + x, o[1] + y)
                        })
                    });
                    assert!(near, "{shape:?}: ({x}, {y}) is neither glass nor fill");
                }
            }
        }
        assert!(fill > 0, "{shape:?}");
    }
}

fn check(shape: Shape, seed: u64) {
    let (pane, fracture) = shaped_break(shape, seed);
    let held_before: Vec<u32> = fracture
        .fragments()
        .iter()
        .filter(|f| !f.loose)
        .map(|f| f.id)
        .collect();
    assert!(!held_before.is_empty(), "{shape:?}: nothing held");
    let mut world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    assert!(
        world.body_count() > 0,
        "{shape:?} seed {seed}: nothing loose"
    );
    assert!(!world.room().fill.is_empty());
    let run = run_to_rest(&mut world, &fracture);
    let room = world.room().clone();
    let mut bad = Vec::new();
    for i in 0..world.body_count() {
        let (lo, hi) = extent(&world, &fracture, i);
        let inside =
            (0..3).all(|k| lo[k] >= room.inner_min[k] - SINK && hi[k] <= room.inner_max[k] + SINK);
        if !inside {
            bad.push(format!("body {i} outside the room: {lo:?} .. {hi:?}"));
        }
        if lo[2] > -0.05 {
            bad.push(format!(
                "body {i} did not leave the window towards -z: {lo:?}"
            ));
        }
        // Not lodged in the window wall's slab (the fill, the frame, the wall).
        if lo[2] < FRAME_HALF_DEPTH && hi[2] > -FRAME_HALF_DEPTH && lo[1] > 0.05 {
            bad.push(format!(
                "body {i} rests in the window's slab: {lo:?} .. {hi:?}"
            ));
        }
        if fragment_of(&world, &fracture, i).loose {
            continue;
        }
        bad.push(format!("body {i} is a held fragment"));
    }
    let o = world.overlaps();
    if o.frame > DEPTH || o.wall > DEPTH || o.held > DEPTH {
        bad.push(format!("overlaps at rest: {o:?}"));
    }
    assert!(
        bad.is_empty(),
        "{shape:?} seed {seed}: {} of {} bodies wrong after {} steps: {bad:#?}",
        bad.len(),
        world.body_count(),
        run.steps
    );
    // The held glass is still the same pieces, fixed where they were.
    let held_after: Vec<u32> = fracture
        .fragments()
        .iter()
        .filter(|f| !f.loose)
        .map(|f| f.id)
        .collect();
    assert_eq!(held_before, held_after);
    assert!(world
        .bodies()
        .iter()
        .all(|b| !held_after.contains(&b.fragment_id)));
}

#[test]
fn a_circle_broken_at_30_m_s_falls_through_its_opening() {
    check(Shape::Circle, 1);
}

#[test]
fn an_arch_broken_at_30_m_s_falls_through_its_opening() {
    check(Shape::Arch, 2);
}
