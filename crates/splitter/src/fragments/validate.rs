//! Invariants of a set of fragments.

use super::Fragment;
use crate::geometry::{point_in_ring, ring_area};
use crate::invalid::{ensure, Invalid};
use crate::pane::Pane;
use crate::solid::{MassProperties, GLASS_DENSITY};
use crate::triangulate::coverage_slack;

/// Checks every piece of `pane` (in place or knocked out): rings simple and oriented, areas
/// consistent and summing to the pane's, triangles covering each fragment.
///
/// `quantum` (metres) is the triangulator's integer grid step: triangles are
/// exact on the quantised rings, and mapping their corners back to the exact
/// vertices moves each by at most `quantum`, which can tip a sliver's signed
/// area by up to `quantum` times its perimeter. That, and no more, is allowed
/// for one triangle. Their sum, and the shard's mass, must match the
/// fragment's own area to [`COVERAGE_TOLERANCE`] of it (and rounding).
///
/// [`COVERAGE_TOLERANCE`]: crate::triangulate::COVERAGE_TOLERANCE
pub(crate) fn validate(pane: &Pane, fragments: &[&Fragment], quantum: f64) -> Result<(), Invalid> {
    let pane_area = pane.area();
    let mut total = 0.0;
    for &f in fragments {
        let id = f.id;
        ensure!(f.outer.len() >= 3, "fragment {id} has no outer ring");
        ensure!(
            ring_area(&f.outer) > 0.0,
            "fragment {id}: outer ring not counter-clockwise"
        );
        for (k, hole) in f.holes.iter().enumerate() {
            ensure!(
                hole.len() >= 3,
                "fragment {id}: hole {k} has under 3 points"
            );
            ensure!(
                ring_area(hole) < 0.0,
                "fragment {id}: hole {k} not clockwise"
            );
        }
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            let mut sorted: Vec<(u64, u64)> = ring
                .iter()
                .map(|p| (p.x.to_bits(), p.y.to_bits()))
                .collect();
            sorted.sort_unstable();
            ensure!(
                sorted.windows(2).all(|w| w[0] != w[1]),
                "fragment {id}: a ring visits a point twice (not simple)"
            );
        }
        let area = ring_area(&f.outer) + f.holes.iter().map(|h| ring_area(h)).sum::<f64>();
        ensure!(
            (area - f.area).abs() <= coverage_slack(f, 0),
            "fragment {id}: area {} but rings give {area}",
            f.area
        );
        ensure!(f.area > 0.0, "fragment {id} has no area");
        // Triangles: counter-clockwise (or degenerate), inside, and adding
        // up to the fragment.
        let mut covered = 0.0;
        for [a, b, c] in f.triangles.iter() {
            let t = 0.5 * (b - a).cross(c - a);
            let perimeter = a.distance(b) + b.distance(c) + c.distance(a);
            ensure!(
                t >= -quantum * perimeter,
                "fragment {id}: triangle {a:?} {b:?} {c:?} is clockwise"
            );
            covered += t;
            let centre = (a + b + c) * (1.0 / 3.0);
            if t > 1e-9 * f.area {
                let inside = point_in_ring(&f.outer, centre)
                    && !f.holes.iter().any(|h| point_in_ring(h, centre));
                ensure!(inside, "fragment {id}: a triangle lies outside it");
            }
        }
        // Relative to the fragment's own area: the triangles use its exact
        // vertices, so only rounding may separate the sums.
        let slack = coverage_slack(f, f.triangles.len());
        ensure!(
            (covered - f.area).abs() <= slack,
            "fragment {id}: triangles cover {covered} of {} m²",
            f.area
        );
        // The shard's mass comes from the same triangles, summed apart.
        let mass = MassProperties::of_slab(&f.triangles, pane.thickness, GLASS_DENSITY).mass;
        let per_area = pane.thickness * GLASS_DENSITY;
        ensure!(
            (mass - f.area * per_area).abs() <= slack * per_area,
            "fragment {id}: shard mass {mass:e} kg, but area × thickness × density is {:e} kg",
            f.area * per_area
        );
        total += f.area;
    }
    ensure!(
        (total - pane_area).abs() <= 1e-9 * pane_area,
        "fragment areas sum to {total}, the pane is {pane_area}"
    );
    let mut ids: Vec<u32> = fragments.iter().map(|f| f.id).collect();
    ids.sort_unstable();
    ensure!(
        ids.windows(2).all(|w| w[0] != w[1]),
        "two fragments share an id"
    );
    Ok(())
}
