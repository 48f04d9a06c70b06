//! Properties of the convex parts of every fragment (Hertel–Mehlhorn over
//! its triangles): each part is convex, no two overlap, and together they
//! have the fragment's area. Random panes, glass kinds, strikes and
//! repeated strikes; a fixed generator seed (see `properties.rs` for the
//! `PROPTEST_*` variables that explore further).

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use splitter::{
    convex_parts, orient, ring_area, Fracture, Glass, Model, Pane, Point, Shard, Strike,
};

fn config(cases: u32) -> ProptestConfig {
    let mut config = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0xc0_4e_c5);
    }
    config
}

/// True when every corner of the counter-clockwise ring turns left or goes
/// straight on, and one turns left (exact).
fn is_convex(ring: &[Point]) -> bool {
    let n = ring.len();
    let turns: Vec<f64> = (0..n)
        .map(|i| orient(ring[i], ring[(i + 1) % n], ring[(i + 2) % n]))
        .collect();
    n >= 3 && turns.iter().all(|&o| o >= 0.0) && turns.iter().any(|&o| o > 0.0)
}

/// How deep convex rings `a` and `b` overlap, metres: the least, over the
/// edge lines of both, of how far the other ring reaches inside that line
/// (0 when an edge line separates them, exactly by [`orient`]). Convex
/// rings whose interiors are disjoint have a separating edge line.
fn overlap(a: &[Point], b: &[Point]) -> f64 {
    let by_edges_of = |p: &[Point], q: &[Point]| {
        (0..p.len())
            .map(|i| {
                let (u, v) = (p[i], p[(i + 1) % p.len()]);
                let inside = q.iter().map(|&c| orient(u, v, c)).fold(0.0, f64::max);
                inside / (v - u).length()
            })
            .fold(f64::INFINITY, f64::min)
    };
    by_edges_of(a, b).min(by_edges_of(b, a))
}

fn bounds(ring: &[Point]) -> [f64; 4] {
    ring.iter().fold(
        [
            f64::INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NEG_INFINITY,
        ],
        |[x0, y0, x1, y1], p| [x0.min(p.x), y0.min(p.y), x1.max(p.x), y1.max(p.y)],
    )
}

fn check(fracture: &Fracture) -> Result<(), TestCaseError> {
    let tolerance = fracture.arrangement().tolerance();
    for f in fracture.fragments().iter().chain(fracture.fallen()) {
        let parts = Shard::convex_parts(f);
        prop_assert_eq!(&parts, &convex_parts(&f.triangles));
        prop_assert!(!parts.is_empty(), "fragment {} has no part", f.id);
        prop_assert!(parts.len() <= f.triangles.len());
        let mut area = 0.0;
        for (i, p) in parts.iter().enumerate() {
            prop_assert!(
                is_convex(p),
                "fragment {} part {i} is not convex: {p:?}",
                f.id
            );
            area += ring_area(p);
        }
        let slack = 1e-9 * f.area + 1e-15;
        prop_assert!(
            (area - f.area).abs() <= slack,
            "fragment {}: parts sum to {area}, fragment is {}",
            f.id,
            f.area
        );
        let boxes: Vec<_> = parts.iter().map(|p| bounds(p)).collect();
        for i in 0..parts.len() {
            for j in i + 1..parts.len() {
                let ([a0, a1, a2, a3], [b0, b1, b2, b3]) = (boxes[i], boxes[j]);
                if a2 < b0 || b2 < a0 || a3 < b1 || b3 < a1 {
                    continue;
                }
                // The triangles themselves may overlap by a rounding error
                // where the triangulator's integer grid saw a corner the
                // exact predicate calls a hair reflex.
                let depth = overlap(&parts[i], &parts[j]);
                prop_assert!(
                    depth <= tolerance,
                    "fragment {}: parts {i} and {j} overlap by {depth} m",
                    f.id
                );
            }
        }
    }
    Ok(())
}

fn glass() -> impl Strategy<Value = Glass> {
    prop_oneof![
        3 => Just(Glass::Annealed),
        2 => Just(Glass::Laminated),
        1 => Just(Glass::Tempered),
    ]
}

proptest! {
    #![proptest_config(config(24))]

    #[test]
    fn parts_are_convex_disjoint_and_cover_the_fragment(
        w in 0.3f64..=2.0,
        h in 0.3f64..=2.0,
        glass in glass(),
        strikes in prop::collection::vec((0.05f64..=0.95, 0.05f64..=0.95, 12.0f64..=60.0, 0u64..1000), 1..=3),
    ) {
        let pane = Pane::new(w, h, 0.006).with_glass(glass);
        let model = Model::splitter_2004();
        let at = |fx: f64, fy: f64| Point::new(fx * w, fy * h);
        let (fx, fy, v, seed) = strikes[0];
        let mut fracture = Fracture::of(&pane, &Strike::new(at(fx, fy), v, seed), &model).unwrap();
        for &(fx, fy, v, seed) in &strikes[1..] {
            fracture.strike(&Strike::new(at(fx, fy), v, seed)).unwrap();
        }
        check(&fracture)?;
    }
}

/// Concave fragments are common at the default strike and they come out
/// in fewer parts than triangles.
#[test]
fn concave_fragments_merge_into_fewer_parts_than_triangles() {
    let pane = Pane::default();
    let fracture = Fracture::of(
        &pane,
        &Strike::new(pane.center(), 30.0, 1),
        &Model::splitter_2004(),
    )
    .unwrap();
    let (mut parts, mut triangles, mut concave) = (0, 0, 0);
    for f in fracture.fragments() {
        let p = convex_parts(&f.triangles).len();
        parts += p;
        triangles += f.triangles.len();
        concave += usize::from(p > 1);
    }
    assert!(concave > 0, "no concave fragment");
    assert!(
        2 * parts < triangles,
        "{parts} parts of {triangles} triangles"
    );
}
