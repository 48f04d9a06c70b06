//! Splitter for the browser: a wasm-bindgen API over the engine and the
//! simulation.
//!
//! Thin newtypes over the core; the JS contract is `docs/wasm-api.md`.
//! Every fallible method returns `Err(JsValue)` holding a JS `Error` with
//! the engine's message, and every argument is checked (NaN, infinities,
//! seeds, indices) so that nothing panics into the page.
//!
//! - [`Pane`]: a pane and its fracture (strikes, cracks, fragments).
#![warn(missing_docs)]

mod error;
mod pane;

pub use error::MAX_SEED;
pub use pane::{Pane, StrikeReport};
