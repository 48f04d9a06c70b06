//! Continuous collision of a shard with the floor plane, for what rapier's
//! own continuous collision detection leaves out.
//!
//! A thin shard that lands on a corner spins up (about 1.5 v / L rad/s
//! for a plate of length L landing at v m/s: 50 rad/s and more at 5.5 m/s)
//! and its far end swings down through the floor within the same 1/60 s
//! step. Rapier's contact manifold holds only the points of one face
//! within the prediction distance (1 cm here), so the solver never sees
//! the far corner, and its continuous pass gives up on a body that starts
//! the step touching the floor (a time of impact of zero). Measured: dips
//! of 2–9 cm for a step before the solver pushes the shard back out.
//!
//! [`keep_above`] fixes that after each step, for the floor plane only: if
//! a corner of a shard's collider ended the step more than [`DEPTH`] under
//! the floor, the shard is moved back along its path (its centre of mass
//! interpolated linearly, its rotation normalised-linearly) to the latest
//! pose where no corner is deeper than that, as rapier's own continuous
//! pass clamps a pose, and the corners still under the floor lose their
//! downward speed (an inelastic impulse at each, like a contact's). A
//! shard already lying on the floor whose step sank a corner by at most
//! [`LIFT`] too far is lifted straight back up instead, keeping the step's
//! motion; so is one for which no part of the step is clear. Only
//! `+`, `×` and square roots: deterministic per platform.
//!
//! Parry's manifold between two convex polyhedra also holds the first four
//! corners of a face only (`PolygonalFeature` has room for four), so a
//! shard lying on a face of five or more corners is held up by the solver
//! at one end alone; the guard catches the other corners' sinking.

use rapier3d::prelude::{Pose, RigidBody, Shape, Vector};

/// How deep under the floor a corner may go before the guard steps in,
/// metres: twice the overlap the solver leaves alone, so that resting
/// shards are left to the solver.
pub(crate) const DEPTH: f32 = 1e-3;
/// How close to the floor a shard's lowest corner must be (after the
/// guard) for the shard to count as lying on it, metres.
pub(crate) const RESTING: f32 = 1e-3;
/// Angular damping of a shard lying on the floor, 1/s (in the air it is
/// `ANGULAR_DAMPING`, 1/s): rolling resistance. A glass plate rocking on a
/// floor loses its rocking to the floor and to the air squeezed under it
/// far faster than a tumbling one does to the air; the contact solver on
/// its own left some shards rocking at 1–4 rad/s for good. 10/s takes
/// 1/e off a rocking in 0.1 s; 20/s and 60/s let other shards rock on
/// (measured on 18 breaks, see `tests/fall.rs`).
pub(crate) const ROLLING_DAMPING: f32 = 10.0;
/// Largest correction made by lifting a shard straight up instead of moving
/// it back along its path, metres: a shard lying on the floor whose step
/// sank a corner under its limit keeps the rest of the step's motion (the
/// solver's position correction of its other corners among it). Moving it
/// back along its path instead undid that correction every step: the
/// shard stayed in one pose, 2 mm deep, with the same velocity, step after
/// step, and never fell asleep.
const LIFT: f32 = 3e-3;
/// Evenly spaced poses tried along the step before bisecting.
const SAMPLES: u32 = 8;
/// Bisection steps after the first sample that is too deep.
const BISECTIONS: u32 = 10;
/// Sequential-impulse passes over the corners under the floor.
const PASSES: u32 = 8;

/// Appends the vertices of every convex part of a compound collider, in
/// the collider's frame, to `out` (a convex collider's are its points).
pub(crate) fn compound_corners(shape: &dyn Shape, out: &mut Vec<Vector>) {
    if let Some(compound) = shape.as_compound() {
        for (pose, part) in compound.shapes() {
            if let Some(poly) = part.as_convex_polyhedron() {
                out.extend(poly.points().iter().map(|&p| pose.transform_point(p)));
            }
        }
    }
}

/// How far the farthest of a collider's corners lies from `centre` (the
/// body's centre of mass, collider frame), metres: with it a shard high
/// above the floor is skipped without looking at its corners.
pub(crate) fn reach(shape: &dyn Shape, centre: Vector) -> f32 {
    let mut corners = Vec::new();
    match shape.as_convex_polyhedron() {
        Some(poly) => corners.extend_from_slice(poly.points()),
        None => compound_corners(shape, &mut corners),
    }
    corners
        .iter()
        .map(|&c| (c - centre).length())
        .fold(0.0, f32::max)
}

/// Keeps the corners of `rb` (`corners`, in the body's frame) from ending
/// the step that moved the body from `before` to its current pose more
/// than [`DEPTH`] under the floor top at `floor` (world y); a corner that
/// began the step deeper than half that may sink by half [`DEPTH`] more,
/// slowly, as resting shards do in the solver's soft contacts, but never
/// below twice [`DEPTH`] (or below where it began, if that is lower): a
/// corner the solver's manifold leaves out would sink on. Returns true
/// when it moved the body.
pub(crate) fn keep_above(
    rb: &mut RigidBody,
    corners: &[Vector],
    before: &Pose,
    floor: f32,
    dt: f32,
) -> bool {
    let after = *rb.position();
    if corners
        .iter()
        .all(|&c| after.transform_point(c).y >= floor - DEPTH)
    {
        return false;
    }
    let limits: Vec<f32> = corners
        .iter()
        .map(|&c| {
            let y = before.transform_point(c).y;
            let fall = f32::min(floor - DEPTH, y - 0.5 * DEPTH);
            let floor_limit = f32::min(y, floor - 2.0 * DEPTH);
            fall.max(floor_limit)
        })
        .collect();
    let clear = |pose: &Pose| {
        corners
            .iter()
            .zip(&limits)
            .all(|(&c, &limit)| pose.transform_point(c).y >= limit)
    };
    if clear(&after) {
        return false;
    }
    // A shard lying on the floor whose step sank a corner a little too far:
    // lifted straight back up, as the solver's own position correction
    // would, keeping the rest of the step's motion.
    let lift = corners
        .iter()
        .zip(&limits)
        .map(|(&c, &limit)| limit - after.transform_point(c).y)
        .fold(0.0, f32::max);
    if lift <= LIFT {
        let pose = Pose::from_parts(after.translation + Vector::Y * lift, after.rotation);
        rb.set_position(pose, false);
        stop_sinking(rb, corners, &pose, floor, dt);
        return true;
    }
    let com = rb.local_center_of_mass();
    let (c0, c1) = (before.transform_point(com), after.transform_point(com));
    let pose_at = |s: f32| {
        let rotation = before.rotation.lerp(after.rotation, s);
        let centre = c0.lerp(c1, s);
        Pose::from_parts(centre - rotation * com, rotation)
    };
    // The first sample too deep, then bisection: `lo` stays clear.
    let mut hi = 1.0;
    let mut lo = 0.0;
    for k in 1..=SAMPLES {
        let s = k as f32 / SAMPLES as f32;
        if !clear(&pose_at(s)) {
            hi = s;
            break;
        }
        lo = s;
    }
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (lo + hi);
        if clear(&pose_at(mid)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    // No part of the step is clear (a corner at its limit sank at once):
    // moving back would return to `before` with the same velocity and
    // repeat the step for ever, so lift instead.
    let pose = if lo > 0.0 {
        pose_at(lo)
    } else {
        Pose::from_parts(after.translation + Vector::Y * lift, after.rotation)
    };
    rb.set_position(pose, false);
    stop_sinking(rb, corners, &pose, floor, dt);
    true
}

/// Speculative contacts with the floor at every corner, solved by a few
/// projected Gauss–Seidel passes of impulses along +y: a corner may
/// approach the floor by no more than its height above it in the next
/// step, and one under the floor stops sinking (upward speed 0 m/s: the
/// solver's contacts lift it back out). Asking a corner 2 mm under to
/// rise by all of that in one step (0.12 m/s) kicked lying shards into
/// rocking at up to 4 rad/s that the guard then fed every step.
fn stop_sinking(rb: &mut RigidBody, corners: &[Vector], pose: &Pose, floor: f32, dt: f32) {
    let points: Vec<Vector> = corners.iter().map(|&c| pose.transform_point(c)).collect();
    let mut total = vec![0.0f32; points.len()];
    for _ in 0..PASSES {
        let mut pushed = false;
        for (&p, total) in points.iter().zip(&mut total) {
            let slowest = f32::min((floor - p.y) / dt, 0.0);
            let vy = rb.velocity_at_point(p).y;
            let mprops = rb.mass_properties();
            let r = p - mprops.world_com;
            let arm = r.cross(Vector::Y);
            let k =
                mprops.effective_inv_mass.y + (mprops.effective_world_inv_inertia * arm).cross(r).y;
            if k <= 0.0 {
                continue;
            }
            let next = f32::max(*total + (slowest - vy) / k, 0.0);
            let delta = next - *total;
            if delta != 0.0 {
                rb.apply_impulse_at_point(Vector::Y * delta, p, false);
                *total = next;
                pushed = true;
            }
        }
        if !pushed {
            break;
        }
    }
}
