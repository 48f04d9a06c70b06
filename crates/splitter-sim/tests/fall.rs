//! Loose shards knocked out of the default pane fall, land on the floor
//! inside the room and come to rest.

mod common;
use common::*;

/// How far a resting shard may sink into the floor, metres.
const SINK: f64 = 0.01;
/// How high above the floor a resting shard's lowest point may be: a few
/// thicknesses, for small piles.
const PILE: f64 = 0.05;

fn check(velocity: f64, seed: u64) {
    let (pane, fracture) = broken(velocity, seed);
    let mut world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
    assert!(
        world.body_count() > 0,
        "{velocity} m/s seed {seed}: nothing loose"
    );
    let run = run_to_rest(&mut world, &fracture);
    let room = world.room().clone();
    let mut bad = Vec::new();
    for i in 0..world.body_count() {
        let (lo, hi) = extent(&world, &fracture, i);
        let m = world.motion(i).unwrap();
        let (v, w) = speeds(&m);
        if !(m.sleeping || (v < 0.05 && w < 2.0)) {
            bad.push(format!("body {i} still moving: {v} m/s, {w} rad/s"));
        }
        if lo[1] < -SINK || lo[1] > PILE {
            bad.push(format!(
                "body {i} rests with its lowest point at y = {}",
                lo[1]
            ));
        }
        let inside =
            (0..3).all(|k| lo[k] >= room.inner_min[k] - SINK && hi[k] <= room.inner_max[k] + SINK);
        if !inside {
            bad.push(format!("body {i} outside the room: {lo:?} .. {hi:?}"));
        }
        if lo[2] > -0.05 {
            bad.push(format!(
                "body {i} did not leave the window towards -z: {lo:?}"
            ));
        }
    }
    assert!(
        bad.is_empty(),
        "{velocity} m/s seed {seed}: {} of {} bodies wrong after {} steps: {bad:#?}",
        bad.len(),
        world.body_count(),
        run.steps
    );
    assert!(
        run.lowest > -0.1,
        "a shard fell through the floor: {}",
        run.lowest
    );
}

#[test]
fn a_light_break_settles_on_the_floor() {
    check(20.0, 2);
}

#[test]
fn a_30_m_s_break_settles_on_the_floor() {
    check(30.0, 1);
}

#[test]
fn a_60_m_s_break_settles_on_the_floor() {
    check(60.0, 3);
}

/// The strict form of the floor check: no corner of any shard (its true
/// outline, not its collider) ever more than 3 mm under the floor, for
/// breaks of 20 to 60 m/s, and every body asleep at the end.
#[test]
fn no_shard_ever_dips_under_the_floor() {
    for (v, seed) in [
        (20.0, 2),
        (30.0, 1),
        (60.0, 3),
        (40.0, 5),
        (40.0, 7),
        (50.0, 9),
        (35.0, 12),
        (45.0, 13),
        (33.0, 16),
    ] {
        let (pane, fracture) = broken(v, seed);
        let mut world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
        let run = run_to_rest(&mut world, &fracture);
        assert!(run.lowest > -0.003, "{v} m/s seed {seed}: {}", run.lowest);
        assert_eq!(
            world.sleeping_count(),
            world.body_count(),
            "{v} m/s seed {seed}"
        );
    }
}

/// The same bound on breaks where a few shards lying flat used to keep
/// rocking after 30 s (the floor guard held them still in a pose and kept
/// their velocity, or pushed them out with a kick): every body must end
/// asleep or nearly still.
#[test]
fn no_shard_dips_under_the_floor_where_some_keep_rocking() {
    for (v, seed) in [
        (25.0, 11),
        (20.0, 7),
        (35.0, 6),
        (25.0, 2),
        (30.0, 4),
        (25.0, 3),
        (20.0, 14),
        (28.0, 15),
    ] {
        let (pane, fracture) = broken(v, seed);
        let mut world = knocked_out(&pane, &fracture, [0.0, 0.0, -1.5]);
        let run = run_to_rest(&mut world, &fracture);
        assert!(run.lowest > -0.003, "{v} m/s seed {seed}: {}", run.lowest);
        for i in 0..world.body_count() {
            let m = world.motion(i).unwrap();
            let (lin, ang) = speeds(&m);
            assert!(
                m.sleeping || (lin < 0.05 && ang < 2.0),
                "{v} m/s seed {seed}: body {i} still moving: {lin} m/s, {ang} rad/s"
            );
        }
    }
}
