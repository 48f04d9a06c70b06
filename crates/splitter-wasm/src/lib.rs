//! Splitter for the browser: a wasm-bindgen API over the engine and the
//! simulation.
//!
//! Thin newtypes over the core; the JS contract is `docs/wasm-api.md`.
//! Every fallible method returns `Err(JsValue)` holding a JS `Error` with
//! the engine's message, and every argument is checked: its type first (a
//! `TypeError` naming it, see `args`), then its value (NaN, infinities,
//! seeds, indices), so that nothing panics or traps into the page.
//!
//! - [`Pane`]: a pane and its fracture (strikes, cracks, fragments, glTF).
//! - [`ShardMesh`]: one fragment as a solid (mesh, mass properties).
//! - [`ShardBuffers`]: every shard of a pane in one set of flat arrays
//!   (`Pane.shardBuffers()`, `Pane.fallenBuffers()`), and the pane's
//!   JSON document (`Pane.exportJson()`): the npm package's bulk readouts.
//! - [`World`], [`RoomLayout`]: the physics of the window (rapier3d), with
//!   the cargo feature `physics` (on by default; off for the npm package's
//!   core module, which is then the engine alone). `World.inEnvironment`
//!   makes one of the user's static boxes, planes and triangle meshes
//!   with the pane at any pose instead (the npm package's
//!   `splitter-glass/physics`).
#![warn(missing_docs)]

mod args;
mod bulk;
#[cfg(feature = "physics")]
mod environment;
mod error;
mod mesh;
#[cfg(feature = "physics")]
mod options;
mod pane;
mod shape;
#[cfg(feature = "physics")]
mod world;

pub use bulk::ShardBuffers;
pub use error::MAX_SEED;
pub use mesh::ShardMesh;
pub use pane::{Pane, StrikeReport};
#[cfg(feature = "physics")]
pub use world::{RoomLayout, World};
