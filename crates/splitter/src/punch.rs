//! Laminated glass: a hard enough hit tears the interlayer and knocks out
//! a disc about the projectile's size.
//!
//! The disc is a regular polygon inscribed in the projectile's circle (kept
//! on the pane), cut into the arrangement as cracks; the pieces inside it
//! are the only ones laminated glass lets fall.

use crate::arrangement::{Arrangement, Step};
use crate::fragments::Fragment;
use crate::geometry::{closest_on_segment, point_in_ring, Point};

/// Sides of the punched polygon.
const SIDES: usize = 16;

/// The punched polygon around `centre` of `radius` metres, counter-clockwise,
/// its corners moved onto the pane where they fall off it.
pub(crate) fn polygon(arrangement: &Arrangement, centre: Point, radius: f64) -> Vec<Point> {
    let pane = arrangement.pane();
    (0..SIDES)
        .map(|k| {
            let angle = 2.0 * core::f64::consts::PI * k as f64 / SIDES as f64;
            let p = centre + Point::from_angle(angle) * radius;
            Point::new(p.x.clamp(0.0, pane.width), p.y.clamp(0.0, pane.height))
        })
        .collect()
}

/// Cuts `ring` into the arrangement: each side runs from corner to corner,
/// going on from wherever it meets an existing crack.
pub(crate) fn cut(arrangement: &mut Arrangement, ring: &[Point]) {
    let Some(mut from) = arrangement.insert_point(ring[0]) else {
        return;
    };
    let reach = 2.0 * arrangement.tolerance();
    for k in 1..=ring.len() {
        let target = ring[k % ring.len()];
        // Each crack met on the way splits the side; a side along an
        // existing crack adds nothing and jumps to the next corner.
        for _ in 0..256 {
            if arrangement.position(from).distance(target) <= reach {
                break;
            }
            match arrangement.extend(from, target) {
                Step::Open(v) | Step::Joined(v) if v != from => from = v,
                _ => match arrangement.insert_point(target) {
                    Some(v) => from = v,
                    None => return,
                },
            }
        }
    }
}

/// True when a disc of `radius` metres around `centre` overlaps none of the
/// pieces that already fell (`fallen`): only then is a punch cut. A disc
/// reaching into an old hole would cut through air and split the hole's
/// record; such a hit breaks the glass but punches nothing (a limitation).
pub(crate) fn clear_of(fallen: &[Fragment], centre: Point, radius: f64) -> bool {
    fallen.iter().all(|f| {
        let rings = || std::iter::once(&f.outer).chain(&f.holes);
        let inside =
            point_in_ring(&f.outer, centre) && !f.holes.iter().any(|h| point_in_ring(h, centre));
        let near = rings().any(|ring| {
            (0..ring.len()).any(|i| {
                closest_on_segment(ring[i], ring[(i + 1) % ring.len()], centre).1 <= radius
            })
        });
        !inside && !near
    })
}

/// True when `fragment` lies inside one of the punched `rings` (tested at
/// the centre of its largest triangle).
pub(crate) fn is_punched(fragment: &Fragment, rings: &[Vec<Point>]) -> bool {
    let largest = fragment
        .triangles
        .iter()
        .max_by(|a, b| twice_area(a).total_cmp(&twice_area(b)));
    let Some([a, b, c]) = largest else {
        return false;
    };
    let inside = (a + b + c) * (1.0 / 3.0);
    rings.iter().any(|ring| point_in_ring(ring, inside))
}

fn twice_area([a, b, c]: &[Point; 3]) -> f64 {
    (*b - *a).cross(*c - *a)
}
