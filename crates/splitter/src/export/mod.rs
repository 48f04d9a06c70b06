//! Interchange formats that live with the engine, so that every binding
//! (the CLI, the WebAssembly module, the Python package) writes the same
//! bytes.

mod glb;
mod json;

pub use glb::glb;
pub use json::json;
