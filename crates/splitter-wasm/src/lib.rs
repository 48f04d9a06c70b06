//! Splitter for the browser: a wasm-bindgen API over the engine and the
//! simulation.
#![warn(missing_docs)]
