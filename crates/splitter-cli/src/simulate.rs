//! `splitter simulate`: the strikes of `break`, then the fall of the freed
//! pieces in the room (splitter-sim), summarised as JSON measured from the
//! final poses and the exact colliders, or written as an animated glTF
//! (`.glb`, [`splitter::export::animated_glb`]).

use crate::args::{ReleaseArg, SimulateArgs};
use crate::output::{self, Format};
use crate::CliError;
use serde_json::json;
use splitter::export::{animated_glb, Pose, ShardTrack};
use splitter::{Fracture, Model, Strike};
use splitter_sim::{Release, Settings, World, TIME_STEP};
use std::time::Instant;

/// The longest fall written as `.glb`, seconds: a minute at 30 Hz is
/// 1 800 keyframes per shard that moves all along.
const GLB_SECONDS: f64 = 60.0;
/// The most keyframes a `.glb` may hold (all shards together, after the
/// repeats of shards at rest are left out): 2 million keyframes are 64 MB.
const GLB_KEYFRAMES: usize = 2_000_000;
/// Physics steps per keyframe: 30 Hz keyframes of the 60 Hz steps.
const STEPS_PER_KEYFRAME: usize = 2;

/// How close above the floor a body's lowest corner must come for it to
/// count as landed, metres (a body that falls asleep elsewhere, on the
/// sill or a pile, lands when it falls asleep).
const LANDED: f64 = 0.01;

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let b = &args.strike;
    let format = match &b.output {
        Some(path) => match Format::from_path(path) {
            Ok(f @ (Format::Json | Format::Glb)) => f,
            _ => {
                return Err(CliError::Input(format!(
                    "simulate writes a .json summary or an animated .glb; '{}' is neither",
                    path.display()
                )))
            }
        },
        None => Format::Json,
    };
    if !args.seconds.is_finite() || !(0.1..=600.0).contains(&args.seconds) {
        return Err(CliError::Input(format!(
            "--seconds = {} is out of range: 0.1 to 600 s",
            args.seconds
        )));
    }
    if format == Format::Glb && args.seconds > GLB_SECONDS {
        return Err(CliError::Input(format!(
            "--seconds = {} is too long for a .glb: at most {GLB_SECONDS} s (30 keyframes a second per shard)",
            args.seconds
        )));
    }
    let settings = Settings {
        release: match args.release {
            ReleaseArg::OnStrike => Release::OnStrike,
            ReleaseArg::OnKnockOut => Release::OnKnockOut,
        },
        projectile_mass: args.projectile_mass,
        shard_contacts: args.shard_contacts,
        convex_parts: args.convex_parts,
        ..Settings::default()
    };
    let pane = b.pane.shaped()?;
    pane.validate()?;
    let mut world = World::with_settings(&pane, settings)?;
    let hits = if b.strikes.is_empty() {
        vec![(b.hit.at.unwrap_or(pane.center()), b.hit.velocity)]
    } else {
        b.strikes.clone()
    };
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004())?;
    world.sync(&fracture);
    let mut tracks = Vec::new();
    for (i, &(at, velocity)) in hits.iter().enumerate() {
        let strike = Strike::new(at, velocity, b.seed.wrapping_add(i as u64));
        fracture.strike(&strike)?;
        let fallen = fracture.fallen().len();
        world.struck(&mut fracture, &strike);
        add_tracks(&mut tracks, &world, &fracture, fallen)?;
    }
    if settings.release == Release::OnKnockOut {
        let fallen = fracture.fallen().len();
        world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
        add_tracks(&mut tracks, &world, &fracture, fallen)?;
    }
    let steps = (args.seconds / TIME_STEP).round() as usize;
    let animate = format == Format::Glb;
    if animate {
        record(&mut tracks, &world, 0)?;
    }
    let floor = world.room().inner_min[1];
    let mut landed: Vec<Option<usize>> = vec![None; world.body_count()];
    let mut asleep_since = None;
    let mut ms = Vec::with_capacity(steps);
    for step in 1..=steps {
        let t = Instant::now();
        world.step();
        ms.push(t.elapsed().as_secs_f64() * 1e3);
        for (i, l) in landed.iter_mut().enumerate() {
            let sleeping = world.motion(i).is_some_and(|m| m.sleeping);
            let low = world.lowest_point(i).unwrap_or(f64::INFINITY);
            if l.is_none() && (sleeping || low < floor + LANDED) {
                *l = Some(step);
            }
        }
        let all = world.sleeping_count() == world.body_count();
        asleep_since = match (all, asleep_since) {
            (true, None) => Some(step),
            (true, since) => since,
            (false, _) => None,
        };
        if animate && (step % STEPS_PER_KEYFRAME == 0 || step == steps) {
            record(&mut tracks, &world, step)?;
        }
    }
    if animate {
        let bytes = animated_glb(&fracture, world.room().pane_origin, &tracks);
        return match &b.output {
            Some(path) => output::write_file(path, &bytes),
            None => Ok(()),
        };
    }
    let overlaps = world.overlaps();
    let last_landing = landed.iter().flatten().max().copied();
    let settle = match (asleep_since, last_landing) {
        (Some(a), Some(l)) => Some(a.saturating_sub(l) as f64 * TIME_STEP),
        (Some(_), None) => Some(0.0),
        _ => None,
    };
    ms.sort_by(f64::total_cmp);
    let pick = |q: f64| {
        ms.get(((ms.len() as f64 - 1.0) * q).round() as usize)
            .copied()
    };
    let summary = json!({
        "schema": "splitter.fall/1",
        "seconds": steps as f64 * TIME_STEP,
        "bodies": world.body_count(),
        "asleep": world.sleeping_count(),
        "shard_contacts": settings.shard_contacts,
        "convex_parts": settings.convex_parts,
        "max_shard_overlap_m": overlaps.shard,
        "max_floor_penetration_m": overlaps.floor,
        "max_wall_overlap_m": overlaps.wall,
        "max_frame_overlap_m": overlaps.frame,
        "max_held_overlap_m": overlaps.held,
        "last_landing_s": last_landing.map(|s| s as f64 * TIME_STEP),
        "settle_time_s": settle,
        "step_ms": { "median": pick(0.5), "p90": pick(0.9) },
    });
    let text = serde_json::to_string_pretty(&summary)
        .map_err(|e| CliError::Io(format!("cannot encode the summary: {e}")))?;
    match &b.output {
        Some(path) => output::write_file(path, format!("{text}\n").as_bytes()),
        None => output::print_line(&text),
    }
}

/// Appends an empty track for each body `world` added since the fracture's
/// fallen list was `fallen_before` long: its fragment is among the pieces
/// that fell since (looked up by id, as [`splitter_sim::Body`] names it).
fn add_tracks(
    tracks: &mut Vec<ShardTrack>,
    world: &World,
    fracture: &Fracture,
    fallen_before: usize,
) -> Result<(), CliError> {
    let new = fracture.fallen().get(fallen_before..).unwrap_or_default();
    for body in &world.bodies()[tracks.len()..] {
        let fragment = new
            .iter()
            .find(|f| f.id == body.fragment_id)
            .ok_or_else(|| {
                CliError::Io(format!(
                    "internal error: no fallen fragment {} for a falling body",
                    body.fragment_id
                ))
            })?;
        tracks.push(ShardTrack::new(fragment, fracture.pane()));
    }
    Ok(())
}

/// Adds every body's pose after `step` steps to its track; fails (bad
/// input: nothing is written) when the keyframes outgrow [`GLB_KEYFRAMES`].
fn record(tracks: &mut [ShardTrack], world: &World, step: usize) -> Result<(), CliError> {
    let time = step as f64 * TIME_STEP;
    let mut kept = 0;
    for (i, track) in tracks.iter_mut().enumerate() {
        if let Some(m) = world.motion(i) {
            let pose = Pose {
                translation: m.translation,
                rotation: m.rotation,
            };
            track
                .push(time, pose)
                .map_err(|e| CliError::Io(format!("internal error: body {i}: {e}")))?;
        }
        kept += track.keyframe_count();
    }
    if kept > GLB_KEYFRAMES {
        return Err(CliError::Input(format!(
            "the animation outgrew {GLB_KEYFRAMES} keyframes after {time:.1} s; ask for fewer --seconds"
        )));
    }
    Ok(())
}
