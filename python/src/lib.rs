//! `splitter_glass._native`: the Splitter engine for Python.
//!
//! A thin layer over the engine's public API: `Pane` (`pane.rs`) wraps a
//! [`splitter::Fracture`] under the default model, `StrikeReport`
//! (`report.rs`) says what a strike did, and `Fragments` (`fragments.rs`)
//! and `Shards` (`shards.rs`, [`splitter::solid::ShardBuffers`]) hand the
//! pieces out as numpy arrays. The engine runs
//! with the GIL released; its errors become `ValueError` with the engine's
//! message. The Python package (`python/splitter_glass`) adds batches and
//! datasets on top.

mod arrays;
mod errors;
mod fragments;
mod outline;
mod pane;
mod report;
mod shards;

use pyo3::prelude::*;

/// mimalloc for the engine's allocations (fragments are many small ones,
/// and threads of a batch allocate at once); Python's own memory is not
/// affected. Arrays handed to numpy keep their Rust buffer and free it
/// through this allocator.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// The engine's classes.
#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<pane::Pane>()?;
    m.add_class::<report::StrikeReport>()?;
    m.add_class::<fragments::Fragments>()?;
    m.add_class::<shards::Shards>()?;
    m.add("ENGINE_VERSION", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
