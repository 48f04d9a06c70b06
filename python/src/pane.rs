//! `Pane`: a glass pane and its fracture.

use crate::arrays;
use crate::errors::{self, value_error};
use crate::fragments::{Fragments, Gathered};
use crate::outline;
use crate::report::StrikeReport;
use crate::shards::Shards;
use numpy::{PyArray1, PyArray2, PyArray3};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use splitter::solid::ShardBuffers;
use splitter::{Fracture, Model, Point, Strike};

/// A glass pane and every strike it took, under the engine's default
/// model (the 2004 report's, `Model::splitter_2004()`).
///
/// Pane frame: metres, x right and y up from the lower-left corner, z
/// through the thickness. Not for two threads at once: a pane being
/// struck in one thread raises `RuntimeError` if another uses it.
#[pyclass(module = "splitter_glass")]
#[derive(Clone)]
pub struct Pane {
    fracture: Fracture,
}

#[pymethods]
impl Pane {
    /// An intact pane: `width` and `height` 0.01–100 m (at most 100:1,
    /// 1.4 m each by default), `thickness` up to 0.1 m, `glass`
    /// `"annealed"`, `"tempered"` or `"laminated"`. `outline` gives its
    /// shape: a preset name (`"circle"`, `"ellipse"`, `"arch"`,
    /// `"rounded"`, `"car"`, `"rectangle"`) in the `width` × `height` box,
    /// or the polygon itself as `[x, y]` points in metres (3–4096, either
    /// orientation, simple; an `(N, 2)` array too), whose bounding box is
    /// the pane's (then leave out `width` and `height`). Raises
    /// `ValueError` when a size is not finite or out of range, the glass
    /// or shape unknown, or the polygon not simple; `TypeError` for a
    /// value of the wrong type.
    #[new]
    #[pyo3(signature = (width = None, height = None, thickness = 0.006, glass = "annealed", outline = None))]
    fn new(
        py: Python<'_>,
        width: Option<f64>,
        height: Option<f64>,
        thickness: f64,
        glass: &str,
        outline: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let glass = errors::glass(glass)?;
        let pane = outline::pane(outline, width, height, thickness)?.with_glass(glass);
        let fracture = py
            .detach(|| Fracture::new(&pane, &Model::splitter_2004()))
            .map_err(value_error)?;
        Ok(Pane { fracture })
    }

    /// Strikes the pane at (`x`, `y`) metres with `velocity` m/s (0–2000)
    /// and `seed` (an int, 0 to 2⁶⁴ − 1), with the GIL released. It lands
    /// on one piece: held glass may break (new cracks stop at old ones),
    /// a loose piece still in place is knocked out, a hole is a miss.
    /// Raises `ValueError` for NaN, a velocity out of range or a point off
    /// the pane (the pane is unchanged then).
    #[pyo3(signature = (x, y, velocity, seed = None))]
    fn strike(
        &mut self,
        py: Python<'_>,
        x: f64,
        y: f64,
        velocity: f64,
        seed: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<StrikeReport> {
        let seed = seed.map_or(Ok(0), errors::seed)?;
        let strike = Strike::new(Point::new(x, y), velocity, seed);
        let fracture = &mut self.fracture;
        py.detach(|| fracture.strike(&strike).map(StrikeReport::from))
            .map_err(value_error)
    }

    /// Every strike so far, in order (misses included).
    #[getter]
    fn strikes(&self) -> Vec<StrikeReport> {
        self.fracture
            .strikes()
            .iter()
            .map(StrikeReport::from)
            .collect()
    }

    /// Width, metres.
    #[getter]
    fn width(&self) -> f64 {
        self.fracture.pane().width
    }

    /// Height, metres.
    #[getter]
    fn height(&self) -> f64 {
        self.fracture.pane().height
    }

    /// The outline's vertices, counter-clockwise, `float64 (N, 2)`
    /// metres in the pane frame; `None` for a rectangle.
    #[getter]
    fn outline<'py>(&self, py: Python<'py>) -> Option<Bound<'py, PyArray2<f64>>> {
        let outline = self.fracture.pane().outline()?;
        let flat = outline.points().iter().flat_map(|p| [p.x, p.y]).collect();
        Some(arrays::matrix(py, flat, 2).into_bound(py))
    }

    /// True when the point `(x, y)` (metres, pane frame) lies on the
    /// glass, its rim included: the engine's own exact test, the one a
    /// strike must pass (false for NaN or a point off the box).
    fn contains(&self, x: f64, y: f64) -> bool {
        self.fracture.pane().contains(Point::new(x, y))
    }

    /// Thickness, metres.
    #[getter]
    fn thickness(&self) -> f64 {
        self.fracture.pane().thickness
    }

    /// `"annealed"`, `"tempered"` or `"laminated"`.
    #[getter]
    fn glass(&self) -> &'static str {
        self.fracture.pane().glass.name()
    }

    /// The pieces still in place, held or loose (one while intact).
    fn fragments(&self, py: Python<'_>) -> Fragments {
        let fragments = self.fracture.fragments();
        let gathered = py.detach(|| Gathered::of(fragments));
        Fragments::new(py, gathered)
    }

    /// The pieces knocked out of the pane, in the order they fell.
    fn fallen(&self, py: Python<'_>) -> Fragments {
        let fallen = self.fracture.fallen();
        let gathered = py.detach(|| Gathered::of(fallen));
        Fragments::new(py, gathered)
    }

    /// Every crack segment once, split at every junction, `float64
    /// (C, 2, 2)`: `[[x1, y1], [x2, y2]]`, metres.
    fn cracks<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray3<f64>> {
        let flat: Vec<f64> = self
            .fracture
            .cracks()
            .flat_map(|[a, b]| [a.x, a.y, b.x, b.y])
            .collect();
        arrays::segments(py, flat)
    }

    /// Every piece in place (or, with `fallen=True`, every piece knocked
    /// out) as a solid shard, in bulk arrays.
    #[pyo3(signature = (fallen = false))]
    fn shards(&self, py: Python<'_>, fallen: bool) -> Shards {
        let fracture = &self.fracture;
        let (buffers, parts) = py.detach(|| {
            let pieces = if fallen {
                fracture.fallen()
            } else {
                fracture.fragments()
            };
            ShardBuffers::with_convex_parts(pieces, fracture.pane())
        });
        Shards::new(py, buffers, parts)
    }

    /// Knocks every loose piece still in place out of the pane; returns
    /// their ids, `uint32`, in the order they fell.
    fn knock_out_loose<'py>(&mut self, py: Python<'py>) -> Bound<'py, PyArray1<u32>> {
        let ids: Vec<u32> = self
            .fracture
            .knock_out_loose()
            .iter()
            .map(|f| f.id)
            .collect();
        arrays::vector(py, ids).into_bound(py)
    }

    /// The `splitter.fracture/1` JSON document, the same bytes as the
    /// CLI's `splitter break … -o out.json`.
    fn to_json<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        let fracture = &self.fracture;
        let text = py.detach(|| splitter::export::json(fracture));
        PyBytes::new(py, text.as_bytes())
    }

    /// glTF 2.0 binary (`.glb`) of every piece in place: one node and mesh
    /// per fragment, the CLI's `.glb` bytes.
    fn to_glb<'py>(&self, py: Python<'py>) -> Bound<'py, PyBytes> {
        let fracture = &self.fracture;
        let bytes = py.detach(|| splitter::export::glb(fracture));
        PyBytes::new(py, &bytes)
    }

    /// The engine's bit-exact fingerprint of the fracture (strikes, cracks,
    /// fragments, triangles), 16 hex digits: equal everywhere for the same
    /// strikes.
    fn fingerprint(&self) -> String {
        format!("{:016x}", self.fracture.fingerprint())
    }

    /// An independent copy (strike it without changing this one).
    fn copy(&self) -> Pane {
        self.clone()
    }

    fn __copy__(&self) -> Pane {
        self.clone()
    }

    fn __deepcopy__(&self, _memo: &Bound<'_, PyAny>) -> Pane {
        self.clone()
    }

    fn __repr__(&self) -> String {
        let pane = self.fracture.pane();
        let shape = pane.outline().map_or(String::new(), |o| {
            format!(", outline=<{} vertices>", o.points().len())
        });
        format!(
            "Pane(width={}, height={}, thickness={}, glass='{}'{shape})  # {} strikes, {} fragments, {} fallen",
            pane.width,
            pane.height,
            pane.thickness,
            pane.glass.name(),
            self.fracture.strikes().len(),
            self.fracture.fragments().len(),
            self.fracture.fallen().len()
        )
    }
}
