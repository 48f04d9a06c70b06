//! Random cases across the whole accepted input range, aimed at the places
//! where geometry degenerates: corners, edges, points a hair from an edge,
//! repeated points and seeds, old crack vertices.

use splitter::{
    Fracture, Glass, Pane, Point, Random, Strike, MAX_ASPECT_RATIO, MAX_PANE_SIDE, MAX_THICKNESS,
    MAX_VELOCITY, MIN_PANE_SIDE, MIN_THICKNESS,
};

/// Most strikes in one case.
pub const MAX_STRIKES: u32 = 10;

/// Tempered panes that dice into more pieces than this are drawn again but
/// one time in fifty, and take at most [`BIG_DICING_STRIKES`] strikes, to
/// keep the campaign's pace: each check of a pane at the piece cap (250 000
/// pieces) takes most of a second.
const BIG_DICING: f64 = 5_000.0;

/// Most strikes on a tempered pane that dices into more than
/// [`BIG_DICING`] pieces.
const BIG_DICING_STRIKES: u32 = 3;

/// A random pane and the most strikes to make on it: any glass, sides
/// log-uniform over the accepted range with aspect ratios up to the limit
/// (often exactly at a limit), and a thickness log-uniform over the
/// accepted range (often at a limit). Tempered panes that dice into many
/// pieces are rarer (see `BIG_DICING`), but every size still comes.
pub fn pane(rng: &mut Random) -> (Pane, u32) {
    loop {
        let pane = any_pane(rng);
        let dice = splitter::Model::splitter_2004().dice_size * pane.thickness;
        let big = pane.glass == Glass::Tempered && pane.area() / (dice * dice) > BIG_DICING;
        if !big {
            return (pane, MAX_STRIKES);
        }
        if rng.chance(0.02) {
            return (pane, BIG_DICING_STRIKES);
        }
    }
}

fn any_pane(rng: &mut Random) -> Pane {
    let glass = Glass::ALL[rng.below(3) as usize];
    let short = log_uniform(rng, MIN_PANE_SIDE, MAX_PANE_SIDE);
    let aspect = match rng.below(8) {
        0 => 1.0,
        1 => MAX_ASPECT_RATIO,
        _ => log_uniform(rng, 1.0, MAX_ASPECT_RATIO),
    };
    let mut long = (short * aspect).min(MAX_PANE_SIDE);
    while long / short > MAX_ASPECT_RATIO {
        long = f64::from_bits(long.to_bits() - 1); // rounding up
    }
    let (short, long) = match rng.below(16) {
        0 => (MIN_PANE_SIDE, MIN_PANE_SIDE),
        1 => (MIN_PANE_SIDE, MIN_PANE_SIDE * MAX_ASPECT_RATIO),
        2 => (MAX_PANE_SIDE, MAX_PANE_SIDE),
        3 => (MAX_PANE_SIDE / MAX_ASPECT_RATIO, MAX_PANE_SIDE),
        _ => (short, long),
    };
    let (width, height) = if rng.chance(0.5) {
        (short, long)
    } else {
        (long, short)
    };
    let thickness = match rng.below(8) {
        0 => MIN_THICKNESS,
        1 => MAX_THICKNESS,
        _ => log_uniform(rng, MIN_THICKNESS, MAX_THICKNESS),
    };
    Pane::new(width, height, thickness).with_glass(glass)
}

/// The next strike on `fracture` (which has taken `earlier`): where, how
/// fast, with which seed.
pub fn strike(rng: &mut Random, fracture: &Fracture, earlier: &[Strike]) -> Strike {
    let pane = fracture.pane().clone();
    let at = point(rng, fracture, earlier);
    let velocity = match rng.below(10) {
        0 => MAX_VELOCITY,
        1 => 30.0, // the laminated punch speed, exactly
        2 => rng.range(0.0, MAX_VELOCITY),
        3 => log_uniform(rng, 100.0, MAX_VELOCITY),
        _ => rng.range(5.0, 60.0),
    };
    let seed = match (rng.below(6), earlier.last()) {
        (0, Some(last)) => last.seed,
        (1, _) => 0,
        (2, _) => u64::MAX,
        _ => seed(rng),
    };
    debug_assert!(pane.contains(at));
    Strike::new(at, velocity, seed)
}

/// A strike point: a corner, a point on an edge, a point 1e-12 to 1e-6 m
/// inside an edge (or from a corner), an earlier strike point, an old crack
/// vertex or a point a hair from one, or anywhere.
fn point(rng: &mut Random, fracture: &Fracture, earlier: &[Strike]) -> Point {
    let pane = fracture.pane();
    let (w, h) = (pane.width, pane.height);
    let corners = pane.corners();
    let vertices = fracture.arrangement().vertices();
    let hair = |rng: &mut Random| log_uniform(rng, 1e-12, 1e-6);
    let p = match rng.below(9) {
        0 => corners[rng.below(4) as usize],
        1 => on_edge(rng, w, h, 0.0),
        2 => {
            let d = hair(rng);
            on_edge(rng, w, h, d)
        }
        3 => {
            let (dx, dy) = (hair(rng), hair(rng));
            let c = corners[rng.below(4) as usize];
            Point::new((c.x - dx).abs(), (c.y - dy).abs())
        }
        4 if !earlier.is_empty() => earlier[rng.below(earlier.len() as u32) as usize].at,
        5 | 6 if vertices.len() > 4 => {
            let v = vertices[4 + rng.below(vertices.len() as u32 - 4) as usize];
            if rng.chance(0.5) {
                v
            } else {
                let tol = fracture.arrangement().tolerance();
                let angle = rng.range(0.0, core::f64::consts::TAU);
                v + Point::from_angle(angle) * (tol * log_uniform(rng, 1e-3, 10.0))
            }
        }
        _ => Point::new(rng.range(0.0, w), rng.range(0.0, h)),
    };
    Point::new(p.x.clamp(0.0, w), p.y.clamp(0.0, h))
}

/// A point on one of the four edges, or `d` metres inside it.
fn on_edge(rng: &mut Random, w: f64, h: f64, d: f64) -> Point {
    let (x, y) = (rng.range(0.0, w), rng.range(0.0, h));
    match rng.below(4) {
        0 => Point::new(x, d),
        1 => Point::new(w - d, y),
        2 => Point::new(x, h - d),
        _ => Point::new(d, y),
    }
}

/// Whether to knock the loose pieces out before the next strike.
pub fn knock_out(rng: &mut Random) -> bool {
    rng.chance(0.3)
}

/// Uniform in `[lo, hi]` on a log scale.
fn log_uniform(rng: &mut Random, lo: f64, hi: f64) -> f64 {
    let (a, b) = (lo.ln(), hi.ln());
    (a + (b - a) * rng.unit()).exp().clamp(lo, hi)
}

/// A uniform 64-bit seed.
fn seed(rng: &mut Random) -> u64 {
    (u64::from(rng.below(u32::MAX)) << 32) | u64::from(rng.below(u32::MAX))
}
