//! Errors across the boundary, and checks of the arguments the engine does
//! not check itself (seeds, indices).
//!
//! The checks return `Result<_, String>` so that they are plain Rust and
//! testable natively; [`js_error`] turns any message into a JS `RangeError` at the
//! boundary.

use core::fmt::Display;
use wasm_bindgen::JsValue;

/// Largest seed accepted from JS: 2^53, the last integer a JS number holds
/// exactly.
pub const MAX_SEED: f64 = 9_007_199_254_740_992.0;

/// A JS `RangeError` (a kind of `Error`) carrying `message`: what the
/// engine and these checks refuse is a value of the right type outside
/// its range or set (NaN, a size out of range, a point off the pane, an
/// unknown glass name), as JS's own functions throw `RangeError` for.
pub(crate) fn js_error(message: impl Display) -> JsValue {
    js_sys::RangeError::new(&message.to_string()).into()
}

/// A seed from a JS number: a non-negative integer no larger than 2^53.
pub(crate) fn seed(value: f64) -> Result<u64, String> {
    if !(0.0..=MAX_SEED).contains(&value) || value.fract() != 0.0 {
        return Err(format!(
            "seed must be a non-negative integer at most 2^53 (9007199254740992), got {value}"
        ));
    }
    // Exact: a non-negative integer at most 2^53.
    Ok(value as u64)
}

/// An index from a JS number: an integer in `[0, len)`.
pub(crate) fn index(what: &str, value: f64, len: usize) -> Result<usize, String> {
    if !value.is_finite() || value < 0.0 || value.fract() != 0.0 || value >= len as f64 {
        let allowed = match len {
            0 => "there are none".to_string(),
            1 => "it must be 0".to_string(),
            _ => format!("it must be an integer from 0 to {}", len - 1),
        };
        return Err(format!("{what} {value} is out of range: {allowed}"));
    }
    Ok(value as usize)
}

/// A finite number, named `what` in the message.
#[cfg(feature = "physics")]
pub(crate) fn finite(what: &str, value: f64) -> Result<f64, String> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(format!("{what} must be a finite number, got {value}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds() {
        assert_eq!(seed(0.0), Ok(0));
        assert_eq!(seed(1.0), Ok(1));
        assert_eq!(seed(MAX_SEED), Ok(1 << 53));
        for bad in [-1.0, 0.5, f64::NAN, f64::INFINITY, MAX_SEED * 2.0, -0.5] {
            assert!(seed(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn indices() {
        assert_eq!(index("shard", 0.0, 3), Ok(0));
        assert_eq!(index("shard", 2.0, 3), Ok(2));
        for bad in [3.0, -1.0, 0.5, f64::NAN, f64::INFINITY] {
            let e = index("shard", bad, 3).unwrap_err();
            assert!(e.contains("0 to 2"), "{e}");
        }
        assert!(index("shard", 0.0, 0).unwrap_err().contains("none"));
    }

    #[test]
    #[cfg(feature = "physics")]
    fn finite_numbers() {
        assert_eq!(finite("push x", 1.5), Ok(1.5));
        assert!(finite("push x", f64::NAN).unwrap_err().contains("push x"));
    }
}
