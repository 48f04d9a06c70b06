//! Rust vectors as numpy arrays (the buffer moves, nothing is copied), and
//! Python-style indices into them.

use numpy::ndarray::{Array1, Array2, Array3};
use numpy::{Element, IntoPyArray, PyArray1, PyArray2, PyArray3};
use pyo3::exceptions::PyIndexError;
use pyo3::prelude::*;
use pyo3::types::PySlice;

/// `v` as a 1-D array.
pub(crate) fn vector<T: Element>(py: Python<'_>, v: Vec<T>) -> Py<PyArray1<T>> {
    Array1::from_vec(v).into_pyarray(py).unbind()
}

/// `flat` as rows of `width`: `(len / width, width)`.
pub(crate) fn matrix<T: Element>(py: Python<'_>, flat: Vec<T>, width: usize) -> Py<PyArray2<T>> {
    let rows = flat.len() / width;
    Array2::from_shape_vec((rows, width), flat)
        .expect("whole rows")
        .into_pyarray(py)
        .unbind()
}

/// Segments `x1 y1 x2 y2` as `(n, 2, 2)`: `[[x1, y1], [x2, y2]]`.
pub(crate) fn segments(py: Python<'_>, flat: Vec<f64>) -> Bound<'_, PyArray3<f64>> {
    let n = flat.len() / 4;
    Array3::from_shape_vec((n, 2, 2), flat)
        .expect("four numbers per segment")
        .into_pyarray(py)
}

/// A Python index (negative counts from the end) of one of `len` `what`s.
pub(crate) fn index(what: &str, index: isize, len: usize) -> PyResult<usize> {
    let n = len as isize;
    let i = if index < 0 { index + n } else { index };
    if i < 0 || i >= n {
        return Err(PyIndexError::new_err(format!(
            "{what} index {index} is out of range for {len} {what}s"
        )));
    }
    Ok(i as usize)
}

/// `array[start:end]`: a view, no copy.
pub(crate) fn rows<'py>(
    array: &Bound<'py, PyAny>,
    start: impl TryInto<isize>,
    end: impl TryInto<isize>,
) -> PyResult<Bound<'py, PyAny>> {
    let (start, end) = (
        start.try_into().unwrap_or(isize::MAX),
        end.try_into().unwrap_or(isize::MAX),
    );
    array.get_item(PySlice::new(array.py(), start, end, 1))
}
