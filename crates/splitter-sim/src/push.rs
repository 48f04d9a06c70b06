//! The projectile's push on the pieces a strike frees.
//!
//! The projectile (mass [`Settings::projectile_mass`], kg, at the strike's
//! velocity, into the pane) hands [`Settings::push_fraction`] of its
//! momentum to the freed pieces, like a pressure on the glass that falls
//! off away from the impact. Piece `i` of area `Aᵢ` at distance `dᵢ` from
//! the impact (0 when the impact is on it) gets the share `wᵢ / Σw` with
//! `wᵢ = Aᵢ exp(−dᵢ / push_radius)`, applied at its point nearest the
//! impact: every piece at the same distance gets the same speed, pieces
//! near the impact the most, a push off a piece's centre of mass spins
//! it, and far pieces get almost nothing and mostly drop. No piece is
//! pushed faster than the projectile came in.

use splitter::{orient, Fragment, Point, Strike};

use crate::settings::Settings;

/// One piece's push: the impulse into the pane, N·s (kg·m/s), and where
/// it acts, pane frame (metres).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Push {
    pub impulse: f64,
    pub at: Point,
}

/// The push of `strike`'s projectile on each of `pieces` (of masses
/// `masses`, kg), in order.
pub(crate) fn pushes(
    pieces: &[&Fragment],
    masses: &[f64],
    strike: &Strike,
    settings: &Settings,
) -> Vec<Push> {
    let nearest: Vec<(f64, Point)> = pieces.iter().map(|f| nearest(f, strike.at)).collect();
    let weights: Vec<f64> = nearest
        .iter()
        .zip(pieces)
        .map(|(&(d, _), f)| f.area.max(0.0) * libm::exp(-d / settings.push_radius))
        .collect();
    let total: f64 = weights.iter().sum();
    let momentum = settings.push_fraction * settings.projectile_mass * strike.velocity;
    nearest
        .iter()
        .zip(&weights)
        .zip(masses)
        .map(|((&(_, at), &w), &mass)| {
            let share = if total > 0.0 { w / total } else { 0.0 };
            Push {
                impulse: (momentum * share).min(mass * strike.velocity),
                at,
            }
        })
        .collect()
}

/// How far `p` is from `fragment` (0 inside it), metres, and the point of
/// the fragment nearest `p` (`p` itself inside).
fn nearest(fragment: &Fragment, p: Point) -> (f64, Point) {
    if inside(&fragment.outer, p) && !fragment.holes.iter().any(|h| inside(h, p)) {
        return (0.0, p);
    }
    let mut best = (f64::INFINITY, p);
    for ring in std::iter::once(&fragment.outer).chain(&fragment.holes) {
        for (i, &a) in ring.iter().enumerate() {
            let b = ring[(i + 1) % ring.len()];
            let ab = b - a;
            let len2 = ab.dot(ab);
            let t = if len2 > 0.0 {
                ((p - a).dot(ab) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            let q = a + ab * t;
            let d = q.distance(p);
            if d < best.0 {
                best = (d, q);
            }
        }
    }
    best
}

/// True when `p` is inside the ring (either orientation), by the winding
/// number with exact orientation tests.
fn inside(ring: &[Point], p: Point) -> bool {
    let mut winding = 0i32;
    for (i, &a) in ring.iter().enumerate() {
        let b = ring[(i + 1) % ring.len()];
        if a.y <= p.y {
            if b.y > p.y && orient(a, b, p) > 0.0 {
                winding += 1;
            }
        } else if b.y <= p.y && orient(a, b, p) < 0.0 {
            winding -= 1;
        }
    }
    winding != 0
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::Triangles;

    fn square(x: f64, y: f64, side: f64) -> Fragment {
        let p = Point::new;
        let outer = vec![
            p(x, y),
            p(x + side, y),
            p(x + side, y + side),
            p(x, y + side),
        ];
        Fragment {
            id: 0,
            triangles: Triangles::default(),
            outer,
            holes: vec![],
            cracks: vec![],
            area: side * side,
            frame_contact: 0.0,
            loose: true,
        }
    }

    #[test]
    fn near_pieces_get_more_and_the_total_is_the_fraction_of_the_momentum() {
        let near = square(0.5, 0.5, 0.1);
        let far = square(1.0, 0.5, 0.1);
        let strike = Strike::new(Point::new(0.55, 0.55), 30.0, 1);
        let settings = Settings::default();
        let p = pushes(&[&near, &far], &[10.0, 10.0], &strike, &settings);
        // exp(−0.45 m / 0.1 m) ≈ 1/90.
        let ratio = p[0].impulse / p[1].impulse;
        assert!((ratio - libm::exp(4.5)).abs() < 1e-9 * ratio, "{p:?}");
        assert_eq!(p[0].at, strike.at);
        assert_eq!(p[1].at, Point::new(1.0, 0.55));
        let total = p[0].impulse + p[1].impulse;
        let expected = settings.push_fraction * settings.projectile_mass * 30.0;
        assert!((total - expected).abs() < 1e-12 * expected);
    }

    #[test]
    fn pieces_at_the_same_distance_get_the_same_speed() {
        // Both 5 cm to the right of the impact.
        let small = square(0.5, 0.545, 0.01);
        let big = square(0.5, 0.5, 0.1);
        let strike = Strike::new(Point::new(0.45, 0.55), 30.0, 1);
        let (ms, mb) = (2500.0 * 1e-4 * 0.006, 2500.0 * 1e-2 * 0.006);
        let p = pushes(&[&small, &big], &[ms, mb], &strike, &Settings::default());
        let (vs, vb) = (p[0].impulse / ms, p[1].impulse / mb);
        assert!((vs - vb).abs() < 1e-9 * vs, "{vs} vs {vb}");
    }

    #[test]
    fn no_piece_is_pushed_faster_than_the_projectile() {
        let tiny = square(0.5, 0.5, 0.001);
        let strike = Strike::new(Point::new(0.5005, 0.5005), 40.0, 1);
        let p = pushes(&[&tiny], &[1e-5], &strike, &Settings::default());
        assert_eq!(p[0].impulse, 1e-5 * 40.0);
    }
}
