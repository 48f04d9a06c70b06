//! Python exceptions for what the engine rejects, and the arguments the
//! engine leaves to its callers (seeds, glass names).

use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyInt;
use splitter::Glass;

/// A `ValueError` carrying the engine's message.
pub(crate) fn value_error(message: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(message.to_string())
}

/// A seed: an `int` (or any integer with `__index__`, such as numpy's)
/// from 0 to 2⁶⁴ − 1. A negative or too large integer is a `ValueError`,
/// anything else a `TypeError`.
pub(crate) fn seed(value: &Bound<'_, PyAny>) -> PyResult<u64> {
    if value.is_instance_of::<pyo3::types::PyBool>() {
        return Err(PyTypeError::new_err("seed must be an int, got bool"));
    }
    match value.extract::<u64>() {
        Ok(seed) => Ok(seed),
        Err(_) if value.is_instance_of::<PyInt>() || value.hasattr("__index__")? => {
            Err(value_error(format!(
                "seed must be an integer from 0 to 2^64 - 1, got {value}"
            )))
        }
        Err(_) => Err(PyTypeError::new_err(format!(
            "seed must be an int, got {}",
            value.get_type().name()?
        ))),
    }
}

/// A glass kind by name (`annealed`, `tempered`, `laminated`, any case).
pub(crate) fn glass(name: &str) -> PyResult<Glass> {
    name.parse::<Glass>().map_err(value_error)
}
