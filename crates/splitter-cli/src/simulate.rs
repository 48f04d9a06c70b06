//! `splitter simulate`: the strikes of `break`, then the fall of the freed
//! pieces in the room (splitter-sim), summarised as JSON measured from the
//! final poses and the exact colliders.

use crate::args::{ReleaseArg, SimulateArgs};
use crate::output::{self, Format};
use crate::CliError;
use serde_json::json;
use splitter::{Fracture, Model, Strike};
use splitter_sim::{Release, Settings, World, TIME_STEP};
use std::time::Instant;

/// How close above the floor a body's lowest corner must come for it to
/// count as landed, metres (a body that falls asleep elsewhere, on the
/// sill or a pile, lands when it falls asleep).
const LANDED: f64 = 0.01;

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let b = &args.strike;
    if let Some(path) = &b.output {
        if Format::from_path(path)? != Format::Json {
            return Err(CliError::Input(format!(
                "simulate writes a .json summary; '{}' is not one (an animated .glb is not written yet)",
                path.display()
            )));
        }
    }
    if !args.seconds.is_finite() || !(0.1..=600.0).contains(&args.seconds) {
        return Err(CliError::Input(format!(
            "--seconds = {} is out of range: 0.1 to 600 s",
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
    let pane = b.pane.pane();
    pane.validate()?;
    let mut world = World::with_settings(&pane, settings)?;
    let hits = if b.strikes.is_empty() {
        vec![(b.hit.at.unwrap_or(pane.center()), b.hit.velocity)]
    } else {
        b.strikes.clone()
    };
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004())?;
    world.sync(&fracture);
    for (i, &(at, velocity)) in hits.iter().enumerate() {
        let strike = Strike::new(at, velocity, b.seed.wrapping_add(i as u64));
        fracture.strike(&strike)?;
        world.struck(&mut fracture, &strike);
    }
    if settings.release == Release::OnKnockOut {
        world.knock_out(&mut fracture, [0.0, 0.0, -1.5]);
    }
    let steps = (args.seconds / TIME_STEP).round() as usize;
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
