//! Interchange formats that live with the engine (so that the CLI and the
//! WebAssembly module write the same bytes).

mod glb;

pub use glb::glb;
