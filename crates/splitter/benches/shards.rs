//! The bulk solids, `ShardBuffers::with_convex_parts`: every shard of a
//! default tempered pane diced whole by a 100 m/s hit at (0.7, 0.7)
//! (about 39 650 dice, 1.42 million vertices), as the npm and Python
//! packages build them for `shards()`; and `ShardBuffers::of` alone.
//!
//! ```text
//! cargo bench -p splitter --bench shards
//! ```

use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use splitter::solid::ShardBuffers;
use splitter::{Fracture, Glass, Model, Pane, Point, Strike};
use std::hint::black_box;

fn shards(c: &mut Criterion) {
    let pane = Pane::default().with_glass(Glass::Tempered);
    let strike = Strike::new(Point::new(0.7, 0.7), 100.0, 0);
    let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
    let fragments = fracture.fragments();
    let mut group = c.benchmark_group("shards");
    group.sample_size(20);
    group.throughput(Throughput::Elements(fragments.len() as u64));
    group.bench_function("with_convex_parts/tempered_100ms", |b| {
        b.iter(|| black_box(ShardBuffers::with_convex_parts(black_box(fragments), &pane)))
    });
    group.bench_function("of/tempered_100ms", |b| {
        b.iter(|| black_box(ShardBuffers::of(black_box(fragments), &pane)))
    });
    group.finish();
}

criterion_group!(benches, shards);
criterion_main!(benches);
