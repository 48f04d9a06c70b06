//! Interchange formats that live with the engine, so that every binding
//! (the CLI, the WebAssembly module, the Python package) writes the same
//! bytes.

mod animation;
mod glb;
mod json;

pub use animation::{animated_glb, Pose, ShardTrack};
pub use glb::glb;
pub use json::json;
