//! The error type of `validate()`: a broken invariant, described.

use core::fmt;

/// A broken invariant found by a `validate()` method. This is a bug in the
/// engine, never a user error; the message says which invariant and where.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Invalid(pub String);

impl fmt::Display for Invalid {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "invariant broken: {}", self.0)
    }
}

impl std::error::Error for Invalid {}

/// Returns `Err(Invalid(..))` with a formatted message when `cond` is false.
macro_rules! ensure {
    ($cond:expr, $($msg:tt)+) => {
        let holds: bool = $cond;
        if !holds {
            return Err($crate::invalid::Invalid(format!($($msg)+)));
        }
    };
}
pub(crate) use ensure;
