//! Crack growth: the plan turned into segments, all through the arrangement.
//!
//! 1. Radials: straight from the impact, through a vertex at each ring
//!    distance, to their planned length (or until they meet the frame).
//! 2. Rings: from each ring vertex a straight chord towards the same distance
//!    on the clockwise neighbour, joining it there (the spider web).
//! 3. Bending cracks: from each radial's end a walk of short steps whose
//!    direction drifts a few degrees per step, spending energy per step; an
//!    air bubble may turn it sharply or split it in two.
//!
//! Every crack stops where it meets another crack or the frame.
//!
//! Each crack carries its [`Front`]: how far the break has run from the
//! impact along the cracks when it gets there. A radial starts at the
//! impact, a ring where its radial passed it (the ring distance), a bending
//! crack where its radial ended, a branch where its bubble was.

use crate::arrangement::{Arrangement, Front, Step, VertexId};
use crate::geometry::Point;
use crate::model::{CrackPlan, Model};
use crate::rng::Random;

/// How far past its neighbour a ring chord is aimed, as a multiple of the
/// chord. The chord stops where it meets the neighbour; aiming past makes it
/// a clean crossing, and a neighbour cut short leaves a short dead end.
const CHORD_OVERSHOOT: f64 = 1.005;

/// Grows the cracks of `plan` from the impact vertex `origin`, strike
/// number `strike`'s. `unit` is metres per model unit.
pub(crate) fn grow(
    arrangement: &mut Arrangement,
    (strike, origin): (u32, VertexId),
    plan: &CrackPlan,
    model: &Model,
    unit: f64,
    rng: &mut Random,
) {
    let impact = Front::new(strike, 0.0);
    let centre = arrangement.position(origin);
    let (vertices, edges) = expected_size(plan, model);
    arrangement.reserve(vertices, edges);
    let min_gap = crate::tolerance::RING_GAP * arrangement.tolerance();
    let n = plan.radials.len();

    // Radials: one straight edge each (clipped where it meets something),
    // then a vertex at each ring distance along it.
    let mut ring_vertices: Vec<Vec<(f64, VertexId)>> = Vec::with_capacity(n);
    let mut tails: Vec<Option<(VertexId, Front)>> = Vec::with_capacity(n);
    for (i, radial) in plan.radials.iter().enumerate() {
        let dir = Point::from_angle(radial.angle);
        let length = plan.radial_length(model, i) * unit;
        let mut rings = Vec::with_capacity(radial.rings.len());
        let (end, open) = match arrangement.extend_front(origin, centre + dir * length, impact) {
            Step::Open(v) => (Some(v), true),
            Step::Joined(v) => (Some(v), false),
            Step::Blocked => (None, false),
        };
        let mut tail = None;
        if let Some(end) = end {
            let reach = arrangement.position(end).distance(centre);
            tail = open.then_some((end, impact.ahead(reach)));
            let mut travelled = 0.0;
            let mut distances = Vec::with_capacity(radial.rings.len());
            for distance in radial.rings.iter().map(|d| d * unit) {
                if distance - travelled >= min_gap && reach - distance >= min_gap {
                    distances.push(distance);
                    travelled = distance;
                }
            }
            let points: Vec<Point> = distances.iter().map(|&d| centre + dir * d).collect();
            let edge = arrangement.last_edge();
            let made = arrangement.subdivide(edge, &points);
            let placed = distances.into_iter().zip(made);
            rings.extend(placed.filter_map(|(d, v)| Some((d, v?))));
        }
        ring_vertices.push(rings);
        tails.push(tail);
    }

    // Rings: chords to the clockwise neighbour at the same distance, aimed
    // a little past it (`CHORD_OVERSHOOT`) so they cross it and stop on it.
    for (i, rings) in ring_vertices.iter().enumerate() {
        if !plan.rings_join_clockwise(model, i) {
            continue;
        }
        let neighbour = Point::from_angle(plan.radials[(i + n - 1) % n].angle);
        for &(distance, v) in rings {
            let from = arrangement.position(v);
            let target = centre + neighbour * distance;
            let aim = from + (target - from) * CHORD_OVERSHOOT;
            arrangement.extend_front(v, aim, impact.ahead(distance));
        }
    }

    // Bending cracks from the tails of the radials.
    for (radial, tail) in plan.radials.iter().zip(&tails) {
        if let Some((v, front)) = *tail {
            if radial.bending_energy > 0.0 {
                walk(
                    arrangement,
                    (v, front),
                    radial.angle,
                    radial.bending_energy,
                    model,
                    unit,
                    rng,
                );
            }
        }
    }
}

/// About how many vertices and edges `plan` adds: per radial its edge, a
/// vertex and two edges at each ring (its split and the chord), and a
/// vertex and an edge per bending step (branches share the energy). Only a
/// capacity hint: growing past it costs a reallocation, nothing else.
fn expected_size(plan: &CrackPlan, model: &Model) -> (usize, usize) {
    let steps = |energy: f64| (energy / model.energy_per_step).clamp(0.0, 1e4) as usize + 1;
    let (mut vertices, mut edges) = (1, 0);
    for radial in &plan.radials {
        let rings = radial.rings.len();
        let bending = steps(radial.bending_energy);
        vertices += 1 + 2 * rings + bending;
        edges += 1 + 2 * rings + bending;
    }
    (vertices, edges)
}

/// One bending crack and the branches its air bubbles split off, grown
/// depth-first from vertex `start` (its front there) heading `angle`
/// radians with `energy`.
fn walk(
    arrangement: &mut Arrangement,
    start: (VertexId, Front),
    angle: f64,
    energy: f64,
    model: &Model,
    unit: f64,
    rng: &mut Random,
) {
    let step = model.step_length * unit;
    let mut stack = vec![(start, angle, energy)];
    while let Some(((at, front), heading, energy)) = stack.pop() {
        // At most two new directions: a bubble may split the crack.
        let mut headings = [0.0f64; 2];
        let mut count = 1usize;
        let bubble = energy >= model.bubble_min_energy && rng.chance(model.bubble_chance);
        if bubble {
            if energy >= model.bubble_split_energy {
                count += rng.below(2) as usize;
            }
            // Spread the new directions evenly over the circle, away from
            // the way back, each jittered within its share.
            let share = 360.0 / (count + 1) as f64;
            let spread = share - model.min_radial_gap_deg / 2.0;
            for (k, h) in headings.iter_mut().enumerate().take(count) {
                let turn = 180.0 + share * (k + 1) as f64 + rng.range(-spread / 2.0, spread / 2.0);
                *h = heading + turn.to_radians();
            }
        } else {
            let turn = rng.range(model.turn_min_deg, model.turn_max_deg);
            headings[0] = heading + turn.to_radians();
        }
        let left = energy / count as f64 - model.energy_per_step;
        let from = arrangement.position(at);
        let mut grown = [None; 2];
        for (k, &dir) in headings.iter().enumerate().take(count) {
            let aim = from + Point::from_angle(dir) * step;
            if let Step::Open(v) = arrangement.extend_front(at, aim, front) {
                if left >= 0.0 {
                    let front = front.ahead(arrangement.position(v).distance(from));
                    grown[k] = Some(((v, front), dir, left));
                }
            }
        }
        // Pushed in reverse so that the first branch grows first.
        stack.extend(grown.into_iter().rev().flatten());
    }
}
