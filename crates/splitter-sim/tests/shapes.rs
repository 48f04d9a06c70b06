//! Shaped panes in the room: the frame follows the outline and the wall
//! closes in around it, shards knocked out of a circle or an arch fall
//! through the glass's opening only, and none ends inside the fill, the
//! frame or the wall.

mod common;
use common::*;
use splitter::{Fracture, Model, Pane, Point, Shape, Strike};
use splitter_sim::{BoxKind, Room, FRAME_HALF_DEPTH, FRAME_WIDTH, WINDOW_WALL_THICKNESS};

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

/// What covers world point (x, y) in the opening: the kinds of the fill's
/// prisms that contain it (strictly inside).
fn fill_at(room: &Room, x: f64, y: f64) -> Vec<BoxKind> {
    room.fill
        .iter()
        .filter(|part| {
            let ring = &part.ring;
            let n = ring.len();
            (0..n).all(|i| {
                let (a, b) = (ring[i], ring[(i + 1) % n]);
                (b[0] - a[0]) * (y - a[1]) - (b[1] - a[1]) * (x - a[0]) > 0.0
            })
        })
        .map(|part| part.kind)
        .collect()
}

/// The shortest distance from pane point `p` to the outline, metres.
fn distance_to_outline(pane: &Pane, p: Point) -> f64 {
    let pts = pane.outline().unwrap().points();
    (0..pts.len())
        .map(|i| {
            let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
            let (dx, dy) = (b.x - a.x, b.y - a.y);
            let t = (((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
            (p.x - a.x - t * dx).hypot(p.y - a.y - t * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn rectangles_keep_their_frame_bars_and_have_no_fill() {
    let default = Room::for_pane(&Pane::default());
    assert!(default.fill.is_empty());
    assert_eq!(
        default
            .boxes
            .iter()
            .filter(|b| b.kind == BoxKind::Frame)
            .count(),
        4
    );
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
        default
    );
}

/// For every preset: the wall's opening (the box grown by a frame width)
/// is covered by exactly one of glass, frame or wall at every point of a
/// grid; the frame is the band along the outline (every point within 0.9
/// frame widths of it that is not glass is frame; no frame point is
/// farther than a mitre's tip) and the wall keeps a frame width away; the
/// frame is as deep as a rectangle's bars and the wall as the wall; no
/// frame bars stand around the box.
#[test]
fn the_frame_follows_the_outline_and_the_wall_closes_in_around_it() {
    for shape in Shape::ALL
        .iter()
        .copied()
        .filter(|&s| s != Shape::Rectangle)
    {
        let pane = Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
        let outline = pane.outline().unwrap();
        let room = Room::for_pane(&pane);
        assert!(
            room.boxes.iter().all(|b| b.kind != BoxKind::Frame),
            "{shape:?}: frame bars"
        );
        for part in &room.fill {
            let want = match part.kind {
                BoxKind::Frame => FRAME_HALF_DEPTH,
                BoxKind::Wall => 0.5 * WINDOW_WALL_THICKNESS,
                other => panic!("{shape:?}: a {other:?} prism"),
            };
            assert_eq!(part.half_depth, want);
        }
        let o = room.pane_origin;
        let f = FRAME_WIDTH;
        let (mut frame, mut wall) = (0, 0);
        for i in 1..80 {
            for j in 1..70 {
                let x = -f + (pane.width + 2.0 * f) * i as f64 / 80.0;
                let y = -f + (pane.height + 2.0 * f) * j as f64 / 70.0;
                let p = Point::new(x, y);
                let glass = (0.0..=pane.width).contains(&x)
                    && (0.0..=pane.height).contains(&y)
                    && outline.contains(p);
                let kinds = fill_at(&room, o[0] + x, o[1] + y);
                let d = distance_to_outline(&pane, p);
                if d < 1e-6 {
                    continue; // on the outline
                }
                if glass {
                    assert!(
                        kinds.is_empty(),
                        "{shape:?}: ({x}, {y}) glass and {kinds:?}"
                    );
                    continue;
                }
                if kinds.is_empty() {
                    // Only on a boundary between two parts: a nudge lands in one.
                    let near = (-1..=1).any(|a| {
                        (-1..=1).any(|b| {
                            let (x, y) = (x + 1e-6 * a as f64, y + 1e-6 * b as f64);
                            !fill_at(&room, o[0] + x, o[1] + y).is_empty()
                        })
                    });
                    assert!(near, "{shape:?}: ({x}, {y}) is neither glass nor fill");
                    continue;
                }
                assert_eq!(kinds.len(), 1, "{shape:?}: ({x}, {y}) in {kinds:?}");
                match kinds[0] {
                    BoxKind::Frame => {
                        frame += 1;
                        assert!(d <= 3.9 * f, "{shape:?}: frame at ({x}, {y}), {d} m off");
                    }
                    _ => {
                        wall += 1;
                        assert!(d >= f - 1e-6, "{shape:?}: wall at ({x}, {y}), {d} m off");
                    }
                }
                if d < 0.9 * f {
                    assert_eq!(kinds[0], BoxKind::Frame, "{shape:?}: ({x}, {y}), {d} m off");
                }
            }
        }
        assert!(frame > 0, "{shape:?}: no frame");
        if shape != Shape::Arch && shape != Shape::Rounded {
            assert!(wall > 0, "{shape:?}: no wall in the corners");
        }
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

#[test]
fn a_car_window_broken_at_30_m_s_falls_through_its_opening() {
    check(Shape::Car, 1);
}
