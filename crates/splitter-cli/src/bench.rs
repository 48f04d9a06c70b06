//! `splitter bench`: the pipeline timed strike by strike, no I/O.

use crate::args::BenchArgs;
use crate::CliError;
use serde_json::json;
use splitter::{BroadPhase, Fracture, Model, Strike};
use std::time::Instant;

/// Untimed strikes run first to warm caches and the allocator.
const WARM_UP: u64 = 10;

pub fn run(args: &BenchArgs) -> Result<(), CliError> {
    if !(1..=1_000_000).contains(&args.strikes) {
        return Err(CliError::Input(format!(
            "--strikes = {} is out of range: must be between 1 and 1000000",
            args.strikes
        )));
    }
    if !(args.step_scale.is_finite() && (0.01..=10.0).contains(&args.step_scale)) {
        return Err(CliError::Input(format!(
            "--step-scale = {} is out of range: must be between 0.01 and 10",
            args.step_scale
        )));
    }
    let pane = args.pane.shaped()?;
    pane.validate()?;
    let at = args.hit.at.unwrap_or(pane.center());
    let model = Model::splitter_2004().with_step_scale(args.step_scale);
    let broad_phase = if args.all_pairs {
        BroadPhase::AllPairs
    } else {
        BroadPhase::Grid
    };
    let one = |seed: u64| -> Result<Fracture, splitter::Error> {
        let mut fracture = Fracture::with_broad_phase(&pane, &model, broad_phase)?;
        fracture.strike(&Strike::new(at, args.hit.velocity, seed))?;
        Ok(fracture)
    };
    // Validate the inputs once, untimed, so errors surface before timing.
    one(0)?;
    for seed in 0..WARM_UP.min(args.strikes as u64) {
        std::hint::black_box(one(seed)?);
    }
    let mut times = Vec::with_capacity(args.strikes as usize);
    let (mut segments, mut fragments, mut broke) = (0usize, 0usize, 0usize);
    for seed in 0..args.strikes as u64 {
        let start = Instant::now();
        let fracture = std::hint::black_box(one(seed)?);
        times.push(start.elapsed().as_secs_f64() * 1e6);
        segments += fracture.cracks().count();
        fragments += fracture.fragments().len();
        broke += fracture.strikes()[0].broke as usize;
    }
    times.sort_by(f64::total_cmp);
    let n = times.len();
    let quantile = |q: f64| times[((q * (n - 1) as f64).round() as usize).min(n - 1)];
    let line = json!({
        "median_us": quantile(0.5),
        "p95_us": quantile(0.95),
        "segments": segments as f64 / n as f64,
        "fragments": fragments as f64 / n as f64,
        "strikes": n,
        "broke": broke as f64 / n as f64,
        "glass": pane.glass.name(),
    });
    crate::output::print_line(&line.to_string())
}
