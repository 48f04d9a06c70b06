//! `Shards`: every shard of a pane in bulk numpy arrays, in the layout of
//! `splitter::solid::ShardBuffers` (docs/bulk-shards.md).

use crate::arrays::{self, matrix, rows, vector};
use numpy::{PyArray1, PyArray2};
use pyo3::prelude::*;
use pyo3::types::PyTuple;
use splitter::solid::{ConvexParts, ShardBuffers};

/// Every shard (each fragment as a solid slab of glass) in bulk arrays,
/// shard after shard: the layout of the npm package's bulk form, see
/// docs/bulk-shards.md. Pane frame, metres (x right, y up from the
/// lower-left corner, z through the thickness, +z the front).
///
/// Shard `i` owns vertices `vertex_offsets[i]:vertex_offsets[i + 1]` and
/// indices `index_offsets[i]:index_offsets[i + 1]`; its indices count from
/// its own first vertex (`mesh(i)` gives both as views). Shard `i`'s
/// convex parts are parts `convex_part_offsets[i]:convex_part_offsets[i +
/// 1]`, part `j` the corners `convex_point_offsets[j]:convex_point_offsets[j
/// + 1]` of `convex_points` (`convex_parts(i)` gives them as views).
#[pyclass(module = "splitter_glass", frozen)]
pub struct Shards {
    /// Vertex positions, `float32 (V, 3)`, metres.
    #[pyo3(get)]
    positions: Py<PyArray2<f32>>,
    /// Unit outward normals, `float32 (V, 3)`.
    #[pyo3(get)]
    normals: Py<PyArray2<f32>>,
    /// Texture coordinates, `float32 (V, 2)`: faces map the pane onto
    /// [0, 1]²; side walls run u along the outline, v across the thickness.
    #[pyo3(get)]
    uvs: Py<PyArray2<f32>>,
    /// Triangle corners, `uint32 (I,)`, three per triangle,
    /// counter-clockwise seen from outside, counted from the shard's
    /// first vertex.
    #[pyo3(get)]
    indices: Py<PyArray1<u32>>,
    /// Shard `i`'s first vertex, `uint32 (n + 1,)`; the last is `V`.
    #[pyo3(get)]
    vertex_offsets: Py<PyArray1<u32>>,
    /// Shard `i`'s first index, `uint32 (n + 1,)`; the last is `I`.
    #[pyo3(get)]
    index_offsets: Py<PyArray1<u32>>,
    /// Fragment id of each shard, `uint32 (n,)`.
    #[pyo3(get)]
    ids: Py<PyArray1<u32>>,
    /// True where the shard is loose (it falls), `bool (n,)`.
    #[pyo3(get)]
    loose: Py<PyArray1<bool>>,
    /// Face area of each shard, m², `float64 (n,)`.
    #[pyo3(get)]
    area: Py<PyArray1<f64>>,
    /// Mass, kg, `float64 (n,)` (float glass, 2500 kg/m³).
    #[pyo3(get)]
    mass: Py<PyArray1<f64>>,
    /// Centre of mass, metres, `float64 (n, 3)`.
    #[pyo3(get)]
    center: Py<PyArray2<f64>>,
    /// Inertia tensor about the centre of mass, kg·m², `float64 (n, 6)`:
    /// `Ixx, Iyy, Izz, Ixy, Ixz, Iyz` (the tensor's entries).
    #[pyo3(get)]
    inertia: Py<PyArray2<f64>>,
    /// Corners of every convex part, `float32 (P, 2)`, metres: x y in the
    /// pane's plane, each part a counter-clockwise ring (not closed), a
    /// convex prism through the thickness; together a shard's parts are
    /// the shard.
    #[pyo3(get)]
    convex_points: Py<PyArray2<f32>>,
    /// Part `j`'s first corner, `uint32 (parts + 1,)`; the last is `P`.
    #[pyo3(get)]
    convex_point_offsets: Py<PyArray1<u32>>,
    /// Shard `i`'s first part, `uint32 (n + 1,)`; the last is the number
    /// of parts.
    #[pyo3(get)]
    convex_part_offsets: Py<PyArray1<u32>>,
    /// The offsets again, for `mesh(i)` and `convex_parts(i)`.
    vertex_at: Vec<u32>,
    index_at: Vec<u32>,
    corner_at: Vec<u32>,
    part_at: Vec<u32>,
}

impl Shards {
    pub(crate) fn new(py: Python<'_>, b: ShardBuffers, parts: ConvexParts) -> Self {
        let loose = b.loose.iter().map(|&l| l != 0).collect();
        Shards {
            positions: matrix(py, b.positions, 3),
            normals: matrix(py, b.normals, 3),
            uvs: matrix(py, b.uvs, 2),
            indices: vector(py, b.indices),
            vertex_offsets: vector(py, b.vertex_offsets.clone()),
            index_offsets: vector(py, b.index_offsets.clone()),
            ids: vector(py, b.ids),
            loose: vector(py, loose),
            area: vector(py, b.area),
            mass: vector(py, b.mass),
            center: matrix(py, b.center, 3),
            inertia: matrix(py, b.inertia, 6),
            convex_points: matrix(py, parts.points, 2),
            convex_point_offsets: vector(py, parts.point_offsets.clone()),
            convex_part_offsets: vector(py, parts.part_offsets.clone()),
            vertex_at: b.vertex_offsets,
            index_at: b.index_offsets,
            corner_at: parts.point_offsets,
            part_at: parts.part_offsets,
        }
    }

    fn count(&self) -> usize {
        self.vertex_at.len() - 1
    }
}

#[pymethods]
impl Shards {
    fn __len__(&self) -> usize {
        self.count()
    }

    /// Shard `index` as a mesh of its own: `(vertices float32 (k, 3),
    /// triangles uint32 (t, 3))`, both views into the bulk arrays.
    fn mesh<'py>(&self, py: Python<'py>, index: isize) -> PyResult<Bound<'py, PyTuple>> {
        let i = arrays::index("shard", index, self.count())?;
        let (v0, v1) = (self.vertex_at[i], self.vertex_at[i + 1]);
        let vertices = rows(self.positions.bind(py).as_any(), v0, v1)?;
        let (i0, i1) = (self.index_at[i], self.index_at[i + 1]);
        let triangles = rows(self.indices.bind(py).as_any(), i0, i1)?
            .call_method1("reshape", ((-1isize, 3isize),))?;
        PyTuple::new(py, [vertices, triangles])
    }

    /// Shard `index`'s convex parts: a list of corner rings, each `float32
    /// (k, 2)`, views into `convex_points`.
    fn convex_parts<'py>(&self, py: Python<'py>, index: isize) -> PyResult<Vec<Bound<'py, PyAny>>> {
        let i = arrays::index("shard", index, self.count())?;
        let points = self.convex_points.bind(py).as_any();
        (self.part_at[i] as usize..self.part_at[i + 1] as usize)
            .map(|j| rows(points, self.corner_at[j], self.corner_at[j + 1]))
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "<Shards: {} shards, {} vertices, {} triangles>",
            self.count(),
            self.vertex_at.last().copied().unwrap_or(0),
            self.index_at.last().copied().unwrap_or(0) / 3
        )
    }
}
