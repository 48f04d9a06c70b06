//! The whole pipeline, `Fracture::of`: break decision, crack plan, growth
//! through the arrangement, fragments and triangles.
//!
//! One strike at the centre of the default pane at 20 m/s (bending cracks
//! and a loose web) and 40 m/s (a dense web, no bending), with the default
//! step and quarter steps, with the grid broad phase and the all-pairs
//! baseline. Each iteration uses the next of 16 seeds, so the figures are
//! averages over 16 different fractures.
//!
//! ```text
//! cargo bench -p splitter --bench pipeline
//! cargo bench -p splitter --bench pipeline -- --warm-up-time 1 --measurement-time 3
//! ```

use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use splitter::{BroadPhase, Fracture, Model, Pane, Strike};
use std::hint::black_box;

const SEEDS: u64 = 16;

fn fracture(pane: &Pane, model: &Model, broad_phase: BroadPhase, strike: &Strike) -> Fracture {
    let mut f = Fracture::with_broad_phase(pane, model, broad_phase).unwrap();
    f.strike(strike).unwrap();
    f
}

fn pipeline(c: &mut Criterion) {
    let pane = Pane::default();
    let mut group = c.benchmark_group("fracture");
    for velocity in [20.0, 40.0] {
        for scale in [1.0, 0.25] {
            let model = Model::splitter_2004().with_step_scale(scale);
            for (name, broad_phase) in [
                ("grid", BroadPhase::Grid),
                ("all_pairs", BroadPhase::AllPairs),
            ] {
                // Report crack segments per second: the mean crack count
                // over the seeds the benchmark cycles through.
                let cracks: usize = (0..SEEDS)
                    .map(|seed| {
                        let strike = Strike::new(pane.center(), velocity, seed);
                        fracture(&pane, &model, broad_phase, &strike)
                            .cracks()
                            .count()
                    })
                    .sum();
                group.throughput(Throughput::Elements(cracks as u64 / SEEDS));
                let id = BenchmarkId::new(format!("{velocity}ms/step{scale}/{name}"), "centre");
                let mut seed = 0;
                group.bench_function(id, |b| {
                    b.iter(|| {
                        seed = (seed + 1) % SEEDS;
                        let strike = Strike::new(pane.center(), black_box(velocity), seed);
                        if broad_phase == BroadPhase::Grid {
                            // The front door, as callers use it.
                            black_box(Fracture::of(&pane, &strike, &model).unwrap())
                        } else {
                            black_box(fracture(&pane, &model, broad_phase, &strike))
                        }
                    })
                });
            }
        }
    }
    group.finish();
}

criterion_group!(benches, pipeline);
criterion_main!(benches);
