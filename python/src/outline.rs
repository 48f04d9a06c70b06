//! The `outline=` argument of `Pane`: a preset shape by name, sized by
//! `width` × `height`, or the polygon itself as `[x, y]` points.

use crate::errors::value_error;
use numpy::PyReadonlyArray2;
use pyo3::exceptions::PyTypeError;
use pyo3::prelude::*;
use pyo3::types::PyString;
use splitter::Point;
use splitter::Shape;

/// The default side of a pane, metres (the CLI's and the npm package's).
const DEFAULT_SIDE: f64 = 1.4;

/// The pane `outline`, `width`, `height` and `thickness` ask for
/// (annealed; the caller sets the glass). `outline` is `None` (the
/// `width` × `height` rectangle), a shape name (`"rectangle"`,
/// `"circle"`, `"ellipse"`, `"arch"`, `"rounded"`, `"car"`) in that box,
/// or a sequence of `[x, y]` points (metres; an `(N, 2)` array too), whose
/// bounding box is then the pane's, so `width` and `height` must be left
/// out. A bad size or polygon is a `ValueError` with the engine's message
/// (naming, say, the two edges that cross); a value of the wrong type a
/// `TypeError`.
pub(crate) fn pane(
    outline: Option<&Bound<'_, PyAny>>,
    width: Option<f64>,
    height: Option<f64>,
    thickness: f64,
) -> PyResult<splitter::Pane> {
    let Some(outline) = outline.filter(|o| !o.is_none()) else {
        let (w, h) = (
            width.unwrap_or(DEFAULT_SIDE),
            height.unwrap_or(DEFAULT_SIDE),
        );
        return Ok(splitter::Pane::new(w, h, thickness));
    };
    if let Ok(name) = outline.cast::<PyString>() {
        let shape: Shape = name.to_cow()?.parse().map_err(value_error)?;
        let (w, h) = (
            width.unwrap_or(DEFAULT_SIDE),
            height.unwrap_or(DEFAULT_SIDE),
        );
        return splitter::Pane::shaped(shape, w, h, thickness).map_err(value_error);
    }
    if let Some(given) = width.or(height) {
        return Err(value_error(format!(
            "width and height come from the outline's bounding box: leave them out \
             (got {} = {given})",
            if width.is_some() { "width" } else { "height" }
        )));
    }
    let points = points(outline)?;
    splitter::Pane::with_outline(&points, thickness).map_err(value_error)
}

/// `[x, y]` points from an `(N, 2)` float array or any sequence of pairs.
fn points(outline: &Bound<'_, PyAny>) -> PyResult<Vec<Point>> {
    if let Ok(array) = outline.extract::<PyReadonlyArray2<'_, f64>>() {
        let view = array.as_array();
        if view.ncols() != 2 {
            return Err(value_error(format!(
                "outline must have 2 columns (x, y), got shape ({}, {})",
                view.nrows(),
                view.ncols()
            )));
        }
        return Ok(view
            .rows()
            .into_iter()
            .map(|r| Point::new(r[0], r[1]))
            .collect());
    }
    let pairs: Vec<[f64; 2]> = outline.extract().map_err(|_| {
        PyTypeError::new_err(format!(
            "outline must be a shape name or a sequence of [x, y] points in metres, got {}",
            outline
                .get_type()
                .name()
                .map_or_else(|_| "an object".into(), |n| n.to_string())
        ))
    })?;
    Ok(pairs.into_iter().map(|[x, y]| Point::new(x, y)).collect())
}
