//! The bulk solids, `ShardBuffers::with_convex_parts`: every shard of a
//! default tempered pane diced whole by a 100 m/s hit at (0.7, 0.7)
//! (about 39 650 dice, 1.42 million vertices), as the npm and Python
//! packages build them for `shards()`; and `ShardBuffers::of` alone.
//!
//! ```text
//! cargo bench -p splitter --bench shards
//! ```
//!
//! Each iteration allocates 61 MB afresh; glibc hands such blocks back to
//! the kernel on free, so half the time is page faults unless the heap
//! keeps them: `GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:glibc.malloc.trim_threshold=4294967295`
//! (every array of the set is under 32 MB).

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
    // The same fragments deep-copied: each one's rings and triangles are
    // then allocated one after the other, as a flat arena of them would
    // lay them out; the gap to the case above is what reading the
    // fracture's scattered per-fragment allocations costs.
    let compacted = fragments.to_vec();
    group.bench_function("with_convex_parts/tempered_100ms/compacted", |b| {
        b.iter(|| {
            black_box(ShardBuffers::with_convex_parts(
                black_box(&compacted),
                &pane,
            ))
        })
    });
    group.bench_function("of/tempered_100ms", |b| {
        b.iter(|| black_box(ShardBuffers::of(black_box(fragments), &pane)))
    });
    group.finish();
}

criterion_group!(benches, shards);
criterion_main!(benches);
