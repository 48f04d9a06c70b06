//! Two neighbouring convex-part prisms from the 30 m/s seed 1 break (piece
//! 175's first part and piece 176's sliver part, pane frame, metres, as
//! built by `shape::loose_shape` with convex parts): they are 0.16 mm
//! apart, yet stock parry 0.31.1 reports them overlapping by 4.8 mm. The
//! last two tests fail on stock parry 0.31.1 and pass with the patched copy
//! in `vendor/parry3d` (see its `SPLITTER_PATCH.md`).

use rapier3d::parry::query;
use rapier3d::prelude::{Pose, SharedShape, Vector};

/// A strip 4 mm wide and 13 mm long (counter-clockwise, pane frame).
const WIDE: [[f32; 2]; 4] = [
    [0.640_032_3, 0.682_390_45],
    [0.635_993_5, 0.681_226_1],
    [0.640_948_65, 0.669_012_07],
    [0.644_657_14, 0.670_990_7],
];
/// A sliver 19 µm wide at one end, 0.5 mm at the other, 14 mm long,
/// beside `WIDE`'s edge from its corner 1 to its corner 2.
const SLIVER: [[f32; 2]; 4] = [
    [0.635_890_2, 0.681_001_84],
    [0.640_352_85, 0.668_734_9],
    [0.640_791_1, 0.668_968_74],
    [0.635_907_35, 0.681_006_8],
];
const THICKNESS: f32 = 0.006;

/// The ring moved by `d` metres along `WIDE`'s outward normal towards
/// `SLIVER` (negative: into `WIDE`).
fn moved(ring: &[[f32; 2]; 4], d: f32) -> Vec<[f32; 2]> {
    let (x, y) = (WIDE[2][0] - WIDE[1][0], WIDE[2][1] - WIDE[1][1]);
    let len = (x * x + y * y).sqrt();
    let n = [y / len, -x / len];
    ring.iter()
        .map(|p| [p[0] + d * n[0], p[1] + d * n[1]])
        .collect()
}

/// The ring extruded through the thickness, as `shape.rs` builds it.
fn prism(ring: &[[f32; 2]]) -> SharedShape {
    let h = 0.5 * THICKNESS;
    let points: Vec<Vector> = ring
        .iter()
        .flat_map(|p| [Vector::new(p[0], p[1], -h), Vector::new(p[0], p[1], h)])
        .collect();
    SharedShape::convex_hull(&points).unwrap()
}

/// The largest gap between the two convex rings' projections over their
/// edge normals (f64 separating-axis test): > 0 when they are apart, else
/// minus the overlap.
fn gap(a: &[[f32; 2]], b: &[[f32; 2]]) -> f64 {
    let f = |r: &[[f32; 2]]| -> Vec<[f64; 2]> {
        r.iter()
            .map(|p| [f64::from(p[0]), f64::from(p[1])])
            .collect()
    };
    let (a, b) = (f(a), f(b));
    let mut best = f64::NEG_INFINITY;
    for ring in [&a, &b] {
        for i in 0..ring.len() {
            let (p, q) = (ring[i], ring[(i + 1) % ring.len()]);
            let n = [q[1] - p[1], p[0] - q[0]];
            let on = |r: &[[f64; 2]]| {
                r.iter()
                    .map(|v| v[0] * n[0] + v[1] * n[1])
                    .collect::<Vec<_>>()
            };
            let (pa, pb) = (on(&a), on(&b));
            let max = |v: &[f64]| v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
            let min = |v: &[f64]| v.iter().copied().fold(f64::INFINITY, f64::min);
            let len = n[0].hypot(n[1]);
            best = best.max((min(&pb) - max(&pa)).max(min(&pa) - max(&pb)) / len);
        }
    }
    best
}

fn depth(a: &SharedShape, b: &SharedShape) -> f32 {
    let id = Pose::IDENTITY;
    match query::contact(&id, &**a, &id, &**b, 0.0).unwrap() {
        Some(c) => -c.dist,
        None => 0.0,
    }
}

#[test]
fn the_two_parts_are_apart_and_their_hulls_are_the_prisms() {
    // Our side: the rings are 0.16 mm apart (f64 separating axis).
    let g = gap(&WIDE, &SLIVER);
    assert!(g > 1.5e-4 && g < 1.7e-4, "{g}");
    // Moved 1 mm into WIDE they overlap by 0.84 mm.
    let g = gap(&WIDE, &moved(&SLIVER, -1e-3));
    assert!((g + 8.4e-4).abs() < 1e-5, "{g}");
    // The hulls keep all 8 corners and have 6 faces: two caps, four sides.
    for ring in [&WIDE, &SLIVER] {
        let shape = prism(ring);
        let hull = shape.as_convex_polyhedron().unwrap();
        assert_eq!(hull.points().len(), 8);
        assert_eq!(hull.faces().len(), 6);
    }
    // Parry is right about a real overlap in the pane frame (0.84 mm)...
    let d = depth(&prism(&WIDE), &prism(&moved(&SLIVER, -1e-3)));
    assert!((d - 8.4e-4).abs() < 2e-5, "{d}");
    // ...and in the other order about the separated pair.
    assert_eq!(depth(&prism(&SLIVER), &prism(&WIDE)), 0.0);
}

/// Fails on stock parry 0.31.1: GJK calls the separated pair intersecting (and
/// EPA then gives 4.8 mm along a direction that is no face normal), and the
/// "depth" grows as the sliver moves further away, until 3 mm.
#[test]
fn parry_sees_the_separated_pair_apart() {
    for d in [0.0, 1e-4, 1e-3] {
        let sliver = prism(&moved(&SLIVER, d));
        assert_eq!(depth(&prism(&WIDE), &sliver), 0.0, "moved away by {d} m");
        let id = Pose::IDENTITY;
        let hit = query::intersection_test(&id, &*prism(&WIDE), &id, &*sliver).unwrap();
        assert!(!hit.intersecting, "moved away by {d} m");
    }
}

/// Fails on stock parry 0.31.1: with each prism in its own frame (centred on its
/// vertex average), GJK now sees the separated pair apart, but EPA gives up
/// on a real 0.34 mm and 0.84 mm overlap (`contact` says `None`).
#[test]
fn parry_sees_a_real_overlap_with_the_prisms_in_their_own_frames() {
    let centred = |ring: &[[f32; 2]]| {
        let n = ring.len() as f32;
        let c = [
            ring.iter().map(|p| p[0]).sum::<f32>() / n,
            ring.iter().map(|p| p[1]).sum::<f32>() / n,
        ];
        let local: Vec<[f32; 2]> = ring.iter().map(|p| [p[0] - c[0], p[1] - c[1]]).collect();
        (
            Pose::from_translation(Vector::new(c[0], c[1], 0.0)),
            prism(&local),
        )
    };
    let (pa, a) = centred(&WIDE);
    for (d, expected) in [(-5e-4f32, 3.4e-4f32), (-1e-3, 8.4e-4)] {
        let (pb, b) = centred(&moved(&SLIVER, d));
        let c = query::contact(&pa, &*a, &pb, &*b, 0.0).unwrap();
        let depth = c.map_or(0.0, |c| -c.dist);
        assert!(
            (depth - expected).abs() < 2e-5,
            "moved in by {d} m: {depth}"
        );
    }
}
