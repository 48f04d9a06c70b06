//! What the campaign checks after every strike, besides
//! `Fracture::validate`: every shard's mass properties, computed by the
//! engine from its triangles, against the fragment's own outline.

use splitter::{Fracture, Fragment, MassProperties, GLASS_DENSITY};

/// How far a shard's mass may be from area × thickness × density, as a
/// fraction of it (besides the rounding of the two sums, see
/// `rounding`). The triangles use the ring's exact vertices, so only
/// floating-point rounding separates the two sums.
pub const MASS_TOLERANCE: f64 = 1e-9;

/// Checks the shard of every piece, in place and fallen: its mass is the
/// fragment's area × the pane's thickness × [`GLASS_DENSITY`] (relative,
/// [`MASS_TOLERANCE`]), its centre of mass lies in the fragment's bounding
/// box, and its inertia tensor is positive definite.
pub fn check_shards(fracture: &Fracture) -> Result<(), String> {
    let pane = fracture.pane();
    for f in fracture.fragments().iter().chain(fracture.fallen()) {
        // What `Shard::of` computes, without the render mesh.
        let mass = MassProperties::of_slab(&f.triangles, pane.thickness, GLASS_DENSITY);
        check_mass(f, &mass, pane.thickness)
            .map_err(|e| format!("shard of fragment {}: {e}", f.id))?;
    }
    Ok(())
}

fn check_mass(f: &Fragment, m: &MassProperties, thickness: f64) -> Result<(), String> {
    let expected = f.area * thickness * GLASS_DENSITY;
    let off = (m.mass - expected).abs() / expected;
    let allowed = MASS_TOLERANCE + rounding(f) / f.area;
    // NaN fails too.
    if off.is_nan() || off > allowed {
        return Err(format!(
            "mass {:e} kg, but area × thickness × density is {expected:e} kg (off by {off:e})",
            m.mass
        ));
    }
    let (lo, hi) = bounds(&f.outer);
    let [cx, cy, cz] = m.center;
    let inside = cx >= lo.0 && cx <= hi.0 && cy >= lo.1 && cy <= hi.1 && cz == 0.0;
    if !inside {
        return Err(format!(
            "centre of mass ({cx:e}, {cy:e}, {cz:e}) outside the bounding box {lo:?}..{hi:?}"
        ));
    }
    if !positive_definite(&m.inertia) {
        return Err(format!("inertia {:?} is not positive definite", m.inertia));
    }
    Ok(())
}

/// The rounding of an area summed from `f`'s triangles or rings, square
/// metres: a few units in the last place of each cross product of vectors
/// as long as the fragment, at coordinates up to the pane's size.
fn rounding(f: &Fragment) -> f64 {
    let ((x0, y0), (x1, y1)) = bounds(&f.outer);
    let extent = (x1 - x0).hypot(y1 - y0);
    let reach = x1.abs().max(y1.abs()).max(extent);
    let terms = f.triangles.len() + f.outer.len() + f.holes.iter().map(Vec::len).sum::<usize>();
    8.0 * terms as f64 * f64::EPSILON * extent * reach
}

/// The bounding box of `ring`: (min x, min y), (max x, max y).
fn bounds(ring: &[splitter::Point]) -> ((f64, f64), (f64, f64)) {
    ring.iter().fold(
        (
            (f64::INFINITY, f64::INFINITY),
            (f64::NEG_INFINITY, f64::NEG_INFINITY),
        ),
        |((x0, y0), (x1, y1)), p| ((x0.min(p.x), y0.min(p.y)), (x1.max(p.x), y1.max(p.y))),
    )
}

/// Sylvester's criterion: every leading principal minor positive.
fn positive_definite(i: &[[f64; 3]; 3]) -> bool {
    let m1 = i[0][0];
    let m2 = i[0][0] * i[1][1] - i[0][1] * i[1][0];
    let m3 = i[0][0] * (i[1][1] * i[2][2] - i[1][2] * i[2][1])
        - i[0][1] * (i[1][0] * i[2][2] - i[1][2] * i[2][0])
        + i[0][2] * (i[1][0] * i[2][1] - i[1][1] * i[2][0]);
    m1 > 0.0 && m2 > 0.0 && m3 > 0.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn sylvester_tells_definite_from_not() {
        let diag = |a, b, c| [[a, 0.0, 0.0], [0.0, b, 0.0], [0.0, 0.0, c]];
        assert!(positive_definite(&diag(1.0, 2.0, 3.0)));
        assert!(!positive_definite(&diag(1.0, 0.0, 3.0)));
        assert!(!positive_definite(&diag(1.0, 2.0, -3.0)));
        let coupled = [[1.0, 2.0, 0.0], [2.0, 1.0, 0.0], [0.0, 0.0, 1.0]];
        assert!(!positive_definite(&coupled));
    }
}
