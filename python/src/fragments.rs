//! `Fragments`: the pieces of a pane as numpy arrays.

use crate::arrays::{self, matrix, rows, vector};
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyList;
use splitter::{Fragment, Point};

/// The fragments of a pane in flat arrays, gathered without the GIL.
pub(crate) struct Gathered {
    ids: Vec<u32>,
    areas: Vec<f64>,
    frame_contact: Vec<f64>,
    loose: Vec<bool>,
    outer_points: Vec<f64>,
    outer_offsets: Vec<i64>,
    hole_points: Vec<f64>,
    hole_offsets: Vec<i64>,
    fragment_hole_offsets: Vec<i64>,
    crack_segments: Vec<f64>,
    crack_offsets: Vec<i64>,
}

fn push_ring(points: &mut Vec<f64>, ring: &[Point]) {
    points.extend(ring.iter().flat_map(|p| [p.x, p.y]));
}

impl Gathered {
    pub(crate) fn of(fragments: &[Fragment]) -> Self {
        let n = fragments.len();
        let mut g = Gathered {
            ids: Vec::with_capacity(n),
            areas: Vec::with_capacity(n),
            frame_contact: Vec::with_capacity(n),
            loose: Vec::with_capacity(n),
            outer_points: Vec::new(),
            outer_offsets: vec![0],
            hole_points: Vec::new(),
            hole_offsets: vec![0],
            fragment_hole_offsets: vec![0],
            crack_segments: Vec::new(),
            crack_offsets: vec![0],
        };
        for f in fragments {
            g.ids.push(f.id);
            g.areas.push(f.area);
            g.frame_contact.push(f.frame_contact);
            g.loose.push(f.loose);
            push_ring(&mut g.outer_points, &f.outer);
            g.outer_offsets.push((g.outer_points.len() / 2) as i64);
            for hole in &f.holes {
                push_ring(&mut g.hole_points, hole);
                g.hole_offsets.push((g.hole_points.len() / 2) as i64);
            }
            g.fragment_hole_offsets
                .push((g.hole_offsets.len() - 1) as i64);
            for [a, b] in &f.cracks {
                g.crack_segments.extend_from_slice(&[a.x, a.y, b.x, b.y]);
            }
            g.crack_offsets.push((g.crack_segments.len() / 4) as i64);
        }
        g
    }
}

/// The pieces of a pane (in place, or fallen) as numpy arrays, one entry
/// per fragment, in the engine's fragment order. Rings are ragged, so
/// they are stored flat with offsets: fragment `i`'s outer ring is
/// `outer_points[outer_offsets[i]:outer_offsets[i + 1]]`. Metres, pane
/// frame (x right, y up from the lower-left corner); outer rings
/// counter-clockwise, holes clockwise, not closed. All arrays read-only
/// by convention (they are fresh copies: writing changes no pane).
#[pyclass(module = "splitter_glass", frozen)]
pub struct Fragments {
    /// Fragment ids, `uint32 (n,)`: an id lasts across strikes.
    #[pyo3(get)]
    ids: Py<PyArray1<u32>>,
    /// Areas, m², `float64 (n,)`.
    #[pyo3(get)]
    areas: Py<PyArray1<f64>>,
    /// Length of each outline on the frame, m, `float64 (n,)`.
    #[pyo3(get)]
    frame_contact: Py<PyArray1<f64>>,
    /// True where the frame does not hold the piece, `bool (n,)`.
    #[pyo3(get)]
    loose: Py<PyArray1<bool>>,
    /// Every outer ring's points, `float64 (P, 2)`.
    #[pyo3(get)]
    outer_points: Py<PyArray2<f64>>,
    /// Fragment `i`'s outer ring starts at point `outer_offsets[i]`,
    /// `int64 (n + 1,)`.
    #[pyo3(get)]
    outer_offsets: Py<PyArray1<i64>>,
    /// Every hole's points, `float64 (Q, 2)`.
    #[pyo3(get)]
    hole_points: Py<PyArray2<f64>>,
    /// Hole `j` starts at point `hole_offsets[j]`, `int64 (h + 1,)`.
    #[pyo3(get)]
    hole_offsets: Py<PyArray1<i64>>,
    /// Fragment `i`'s holes are holes `fragment_hole_offsets[i]` up to
    /// `fragment_hole_offsets[i + 1]`, `int64 (n + 1,)`.
    #[pyo3(get)]
    fragment_hole_offsets: Py<PyArray1<i64>>,
    /// Cracks inside fragments that do not cut them apart (dead ends,
    /// bridges), `float64 (K, 2, 2)`: `[[x1, y1], [x2, y2]]`.
    #[pyo3(get)]
    crack_segments: Py<PyArray3<f64>>,
    /// Fragment `i`'s inner cracks start at `crack_offsets[i]`,
    /// `int64 (n + 1,)`.
    #[pyo3(get)]
    crack_offsets: Py<PyArray1<i64>>,
    /// Number of fragments.
    count: usize,
    /// The offsets again, for indexing without numpy.
    outer_at: Vec<i64>,
    hole_at: Vec<i64>,
    fragment_holes_at: Vec<i64>,
    crack_at: Vec<i64>,
}

impl Fragments {
    pub(crate) fn new(py: Python<'_>, g: Gathered) -> Self {
        let crack_segments = arrays::segments(py, g.crack_segments).unbind();
        Fragments {
            count: g.ids.len(),
            ids: vector(py, g.ids),
            areas: vector(py, g.areas),
            frame_contact: vector(py, g.frame_contact),
            loose: vector(py, g.loose),
            outer_points: matrix(py, g.outer_points, 2),
            outer_offsets: vector(py, g.outer_offsets.clone()),
            hole_points: matrix(py, g.hole_points, 2),
            hole_offsets: vector(py, g.hole_offsets.clone()),
            fragment_hole_offsets: vector(py, g.fragment_hole_offsets.clone()),
            crack_segments,
            crack_offsets: vector(py, g.crack_offsets.clone()),
            outer_at: g.outer_offsets,
            hole_at: g.hole_offsets,
            fragment_holes_at: g.fragment_hole_offsets,
            crack_at: g.crack_offsets,
        }
    }

    fn check(&self, index: isize) -> PyResult<usize> {
        arrays::index("fragment", index, self.count)
    }
}

#[pymethods]
impl Fragments {
    fn __len__(&self) -> usize {
        self.count
    }

    /// Fragment `index`'s outer ring, `float64 (k, 2)` (a view).
    fn outer<'py>(&self, py: Python<'py>, index: isize) -> PyResult<Bound<'py, PyAny>> {
        let i = self.check(index)?;
        rows(
            self.outer_points.bind(py).as_any(),
            self.outer_at[i],
            self.outer_at[i + 1],
        )
    }

    /// Fragment `index`'s holes, a list of `float64 (k, 2)` views.
    fn holes<'py>(&self, py: Python<'py>, index: isize) -> PyResult<Bound<'py, PyList>> {
        let i = self.check(index)?;
        let all = self.hole_points.bind(py).as_any();
        let (first, last) = (self.fragment_holes_at[i], self.fragment_holes_at[i + 1]);
        let holes = (first..last)
            .map(|j| rows(all, self.hole_at[j as usize], self.hole_at[j as usize + 1]))
            .collect::<PyResult<Vec<_>>>()?;
        PyList::new(py, holes)
    }

    /// Fragment `index`'s inner cracks, `float64 (k, 2, 2)` (a view).
    fn cracks<'py>(&self, py: Python<'py>, index: isize) -> PyResult<Bound<'py, PyAny>> {
        let i = self.check(index)?;
        rows(
            self.crack_segments.bind(py).as_any(),
            self.crack_at[i],
            self.crack_at[i + 1],
        )
    }

    fn __repr__(&self) -> String {
        format!("<Fragments: {} pieces>", self.count)
    }
}
