//! Any pane, strike and seed: the engine returns an error or a fracture
//! that validates; it never panics.
//!
//! ```text
//! cargo +nightly fuzz run strike -- -max_total_time=60
//! ```
#![no_main]

use libfuzzer_sys::fuzz_target;
use splitter::{Fracture, Model, Pane, Point, Strike};

fn number(bytes: &[u8], i: usize) -> f64 {
    let mut b = [0u8; 8];
    for (k, slot) in b.iter_mut().enumerate() {
        *slot = bytes.get(i * 8 + k).copied().unwrap_or(0);
    }
    f64::from_le_bytes(b)
}

/// A fraction in [0, 1] from a byte pair, to aim inside the usual ranges.
fn unit(bytes: &[u8], i: usize) -> f64 {
    let b = |k| bytes.get(k).copied().unwrap_or(0) as f64;
    (b(i) * 256.0 + b(i + 1)) / 65535.0
}

fuzz_target!(|bytes: &[u8]| {
    let raw = bytes.first().copied().unwrap_or(0) & 1 == 1;
    let (pane, strike) = if raw {
        // Arbitrary floats: NaN, infinities, negatives, huge values.
        let pane = Pane::new(number(bytes, 0), number(bytes, 1), number(bytes, 2));
        let at = Point::new(number(bytes, 3), number(bytes, 4));
        (pane, Strike::new(at, number(bytes, 5), bytes.len() as u64))
    } else {
        // Valid-looking input, with strikes often right on the frame.
        let w = 0.05 + 3.0 * unit(bytes, 1);
        let h = 0.05 + 3.0 * unit(bytes, 3);
        let snap = |v: f64, side: f64| {
            if v < 0.05 {
                0.0
            } else if v > 0.95 {
                side
            } else {
                v * side
            }
        };
        let at = Point::new(snap(unit(bytes, 5), w), snap(unit(bytes, 7), h));
        let velocity = 60.0 * unit(bytes, 9);
        let seed = u64::from(bytes.get(11).copied().unwrap_or(0)) << 8
            | u64::from(bytes.get(12).copied().unwrap_or(0));
        (Pane::new(w, h, 0.006), Strike::new(at, velocity, seed))
    };
    if let Ok(fracture) = Fracture::of(&pane, &strike, &Model::splitter_2004()) {
        if let Err(e) = fracture.validate() {
            panic!("{pane:?} {strike:?}: {e}");
        }
    }
});
