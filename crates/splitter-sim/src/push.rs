//! The projectile's push on the pieces a strike frees.
//!
//! The projectile (mass [`Settings::projectile_mass`], kg, at the strike's
//! velocity, into the pane) hands [`Settings::push_fraction`] of its
//! momentum to the freed pieces, like a pressure on the glass that falls
//! off away from the impact. Piece `i` of area `Aᵢ` at distance `dᵢ` from
//! the impact (0 when the impact is on it) gets the share `wᵢ / Σw` of a
//! pressure `exp(−|x − impact| / push_radius)`: `wᵢ` is the pressure's
//! integral over the piece (`Aᵢ exp(−dᵢ / push_radius)` for a small one),
//! so pieces in the same place get the same speed, pieces near the impact
//! the most, and far pieces get almost nothing and mostly drop. No piece
//! is pushed faster than the projectile came in.
//!
//! The push acts at the centre of that pressure over the piece, so a piece
//! with the impact on one side spins, at about its speed / `push_radius`
//! (more for a piece that holds the impact): close to the rigid motion of
//! one smooth field of speeds across the pane, so neighbours leave
//! together. Applied at a piece's point nearest the impact instead (as
//! before), 1–3 g pieces near a 30–60 m/s impact spun at 10³–10⁵ rad/s,
//! and released neighbours went 4.5–6.7 mm into each other within the
//! first 1/60 s step (`examples/release_report.rs`, ARCHITECTURE.md).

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
    let r = settings.push_radius;
    let nearest: Vec<(f64, Point)> = pieces.iter().map(|f| nearest(f, strike.at)).collect();
    let pressure: Vec<Option<(f64, Point)>> = pieces
        .iter()
        .zip(&nearest)
        .map(|(f, &(d, _))| pressure(f, strike.at, d, r))
        .collect();
    let weights: Vec<f64> = nearest
        .iter()
        .zip(&pressure)
        .map(|(&(d, _), p)| p.map_or(0.0, |(area, _)| area) * libm::exp(-d / r))
        .collect();
    let total: f64 = weights.iter().sum();
    let momentum = settings.push_fraction * settings.projectile_mass * strike.velocity;
    nearest
        .iter()
        .zip(&weights)
        .zip(masses)
        .zip(&pressure)
        .map(|(((&(_, at), &w), &mass), p)| {
            let share = if total > 0.0 { w / total } else { 0.0 };
            Push {
                impulse: (momentum * share).min(mass * strike.velocity),
                at: p.map_or(at, |(_, centre)| centre),
            }
        })
        .collect()
}

/// The pressure `exp(−(|x − impact| − nearest) / radius)` over
/// `fragment` (relative to its value at the fragment's distance `nearest`
/// from the impact, so that far pieces do not underflow): its integral, m²
/// (at most the fragment's area), and its centre, pane frame, metres. By
/// the midpoint rule on each of the fragment's triangles (exact for
/// quadratics), or on a fan of its outline when it has none. `None` if it
/// still underflows or the fragment has no area.
fn pressure(fragment: &Fragment, impact: Point, nearest: f64, radius: f64) -> Option<(f64, Point)> {
    let mut sum = (0.0, 0.0, 0.0);
    let mut add = |a: Point, b: Point, c: Point| {
        let third = 0.5 * orient(a, b, c) / 3.0;
        for m in
            [(a, b), (b, c), (c, a)].map(|(p, q)| Point::new(0.5 * (p.x + q.x), 0.5 * (p.y + q.y)))
        {
            let w = third * libm::exp(-(m.distance(impact) - nearest) / radius);
            sum = (sum.0 + w, sum.1 + w * m.x, sum.2 + w * m.y);
        }
    };
    let t = &fragment.triangles;
    if !t.is_empty() {
        for abc in t.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| t.vertices[abc[k] as usize]);
            add(a, b, c);
        }
    } else if let Some((&first, rest)) = fragment.outer.split_first() {
        for pair in rest.windows(2) {
            add(first, pair[0], pair[1]);
        }
    }
    (sum.0 > 0.0).then(|| (sum.0, Point::new(sum.1 / sum.0, sum.2 / sum.0)))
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
        // At least exp(−0.4 m / 0.1 m) ≈ 1/55 (the far square's nearest
        // point is 0.45 m away, its farthest 0.55 m; the near one's 0.07 m).
        let ratio = p[0].impulse / p[1].impulse;
        assert!(ratio > libm::exp(4.0), "{p:?}");
        // The pressure is centred on the impact, at the near square's centre.
        assert!(p[0].at.distance(strike.at) < 1e-12, "{p:?}");
        // On the far square, off its centre (1.05, 0.55) towards the impact.
        assert!(p[1].at.x > 1.03 && p[1].at.x < 1.045, "{p:?}");
        assert!((p[1].at.y - 0.55).abs() < 1e-12, "{p:?}");
        let total = p[0].impulse + p[1].impulse;
        let expected = settings.push_fraction * settings.projectile_mass * 30.0;
        assert!((total - expected).abs() < 1e-12 * expected);
    }

    #[test]
    fn pieces_in_the_same_place_get_the_same_speed_and_big_ones_less() {
        // Two small squares 5 cm either side of the impact, and a big one
        // whose nearest edge is 5 cm away too.
        let left = square(0.39, 0.545, 0.01);
        let right = square(0.5, 0.545, 0.01);
        let big = square(0.5, 0.6, 0.1);
        let strike = Strike::new(Point::new(0.45, 0.55), 30.0, 1);
        let (ms, mb) = (2500.0 * 1e-4 * 0.006, 2500.0 * 1e-2 * 0.006);
        let p = pushes(
            &[&left, &right, &big],
            &[ms, ms, mb],
            &strike,
            &Settings::default(),
        );
        let v = [p[0].impulse / ms, p[1].impulse / ms, p[2].impulse / mb];
        assert!((v[0] - v[1]).abs() < 1e-9 * v[0], "{v:?}");
        // Most of the big square lies farther out, where the pressure is lower.
        assert!(v[2] < 0.7 * v[1], "{v:?}");
    }

    #[test]
    fn the_pressure_over_a_piece_is_its_area_near_the_impact_and_centred_on_it() {
        let piece = square(0.5, 0.5, 0.1);
        let (area, centre) = pressure(&piece, Point::new(2.0, 0.55), 1.45, 1e3).unwrap();
        assert!((area - 0.01).abs() < 1e-6, "{area}");
        assert!(centre.distance(Point::new(0.55, 0.55)) < 1e-5, "{centre:?}");
        // A steep pressure from the right: centred near the right edge.
        let (area, centre) = pressure(&piece, Point::new(0.7, 0.55), 0.1, 0.01).unwrap();
        assert!(area < 0.002, "{area}");
        assert!(centre.x > 0.58 && centre.x < 0.6, "{centre:?}");
    }

    #[test]
    fn no_piece_is_pushed_faster_than_the_projectile() {
        let tiny = square(0.5, 0.5, 0.001);
        let strike = Strike::new(Point::new(0.5005, 0.5005), 40.0, 1);
        let p = pushes(&[&tiny], &[1e-5], &strike, &Settings::default());
        assert_eq!(p[0].impulse, 1e-5 * 40.0);
    }
}
