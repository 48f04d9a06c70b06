//! Typed errors for every public entry point.

use crate::outline::OutlineError;
use core::fmt;

/// Why an input was rejected. Every public function that takes user input
/// validates it and returns one of these instead of panicking.
#[derive(Clone, Debug, PartialEq)]
pub enum Error {
    /// A number that must be finite was NaN or infinite.
    NotFinite {
        /// The parameter's name, e.g. `"velocity"`.
        what: &'static str,
        /// The value given.
        value: f64,
    },
    /// A number was outside the range the engine accepts.
    OutOfRange {
        /// The parameter's name, e.g. `"pane.width"`.
        what: &'static str,
        /// The value given.
        value: f64,
        /// A human-readable statement of what is allowed, with units.
        allowed: &'static str,
    },
    /// The strike point is not on the pane.
    StrikeOffPane {
        /// The strike's x, metres.
        x: f64,
        /// The strike's y, metres.
        y: f64,
        /// The pane's width, metres.
        width: f64,
        /// The pane's height, metres.
        height: f64,
    },
    /// The strike point is inside the pane's bounding box but outside its
    /// outline.
    StrikeOffOutline {
        /// The strike's x, metres.
        x: f64,
        /// The strike's y, metres.
        y: f64,
    },
    /// A pane outline was refused: what is wrong with it.
    Outline(OutlineError),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::NotFinite { what, value } => {
                write!(f, "{what} must be a finite number, got {value}")
            }
            Error::OutOfRange {
                what,
                value,
                allowed,
            } => write!(f, "{what} = {value} is out of range: {allowed}"),
            Error::StrikeOffPane {
                x,
                y,
                width,
                height,
            } => write!(
                f,
                "strike at ({x}, {y}) m is off the pane: x must be in [0, {width}] and y in [0, {height}] (metres from the lower-left corner)"
            ),
            Error::StrikeOffOutline { x, y } => write!(
                f,
                "strike at ({x}, {y}) m is off the pane: it is inside the bounding box but outside the outline"
            ),
            Error::Outline(e) => write!(f, "bad pane outline: {e}"),
        }
    }
}

impl std::error::Error for Error {}

/// Checks that `value` is finite and within `[min, max]`.
pub(crate) fn check_range(
    what: &'static str,
    value: f64,
    min: f64,
    max: f64,
    allowed: &'static str,
) -> Result<(), Error> {
    if !value.is_finite() {
        return Err(Error::NotFinite { what, value });
    }
    if value < min || value > max {
        return Err(Error::OutOfRange {
            what,
            value,
            allowed,
        });
    }
    Ok(())
}
