//! Shared scenes for the simulation tests.
#![allow(dead_code)]

use splitter::{Fracture, Fragment, Model, Pane, Point, Strike};
use splitter_sim::{Motion, World};

/// Most steps a scene may take to come to rest: 30 simulated seconds.
pub const MAX_STEPS: usize = 30 * 60;

/// The default pane broken at its centre at `velocity` m/s with `seed`.
pub fn broken(velocity: f64, seed: u64) -> (Pane, Fracture) {
    let pane = Pane::default();
    let strike = Strike::new(pane.center(), velocity, seed);
    let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    (pane, fracture)
}

/// A world with `fracture`'s held glass in the frame and its loose
/// fragments knocked out with `push` m/s (out of a copy of `fracture`:
/// the pieces stay among `fracture`'s fragments, for [`fragment_of`]).
pub fn knocked_out(pane: &Pane, fracture: &Fracture, push: [f64; 3]) -> World {
    let mut world = World::new(pane).unwrap();
    world.sync(fracture);
    let n = world.knock_out(&mut fracture.clone(), push);
    assert_eq!(n, fracture.fragments().iter().filter(|f| f.loose).count());
    world
}

/// The fragment body `index` was made from: in place or fallen.
pub fn fragment_of<'a>(world: &World, fracture: &'a Fracture, index: usize) -> &'a Fragment {
    let id = world.bodies()[index].fragment_id;
    fracture
        .fragments()
        .iter()
        .chain(fracture.fallen())
        .find(|f| f.id == id)
        .unwrap()
}

/// A point inside `fragment`: the centroid of its first triangle.
pub fn inside(fragment: &Fragment) -> Point {
    let [a, b, c] = fragment.triangles.iter().next().unwrap();
    Point::new((a.x + b.x + c.x) / 3.0, (a.y + b.y + c.y) / 3.0)
}

/// The corners of a fragment's solid (outer ring at both faces), pane frame.
pub fn corners(fragment: &Fragment, thickness: f64) -> Vec<[f64; 3]> {
    let h = 0.5 * thickness;
    fragment
        .outer
        .iter()
        .flat_map(|p| [[p.x, p.y, -h], [p.x, p.y, h]])
        .collect()
}

/// The lowest and highest world corner of body `index`, metres.
pub fn extent(world: &World, fracture: &Fracture, index: usize) -> ([f64; 3], [f64; 3]) {
    let motion = world.motion(index).unwrap();
    let f = fragment_of(world, fracture, index);
    let mut lo = [f64::INFINITY; 3];
    let mut hi = [f64::NEG_INFINITY; 3];
    for c in corners(f, fracture.pane().thickness) {
        let w = motion.apply(c);
        for i in 0..3 {
            lo[i] = lo[i].min(w[i]);
            hi[i] = hi[i].max(w[i]);
        }
    }
    (lo, hi)
}

/// Linear speed, m/s, and angular speed, rad/s.
pub fn speeds(m: &Motion) -> (f64, f64) {
    let norm = |v: [f32; 3]| v.iter().map(|&x| f64::from(x).powi(2)).sum::<f64>().sqrt();
    (norm(m.linvel), norm(m.angvel))
}

/// What a run to rest saw.
#[derive(Debug)]
pub struct Run {
    /// Steps taken.
    pub steps: usize,
    /// The lowest any corner of any body went, metres (world y).
    pub lowest: f64,
}

/// Steps until every body sleeps (or [`MAX_STEPS`]), tracking the lowest
/// corner seen.
pub fn run_to_rest(world: &mut World, fracture: &Fracture) -> Run {
    let mut lowest = f64::INFINITY;
    let mut steps = 0;
    while steps < MAX_STEPS && world.sleeping_count() < world.body_count() {
        world.step();
        steps += 1;
        for i in 0..world.body_count() {
            lowest = lowest.min(extent(world, fracture, i).0[1]);
        }
    }
    Run { steps, lowest }
}
