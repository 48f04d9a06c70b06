//! The render mesh of a shard: front, back and side walls.

use crate::fragments::Fragment;
use crate::pane::Pane;
use std::mem::MaybeUninit;

/// A triangle mesh with flat-shaded faces, in the pane frame (metres).
///
/// Front and back share their face's vertices; each side wall has four
/// vertices of its own, so every face gets its own normal. Triangles are
/// counter-clockwise seen from outside the solid.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ShardMesh {
    /// Vertex positions, x y z per vertex, metres.
    pub positions: Vec<f32>,
    /// Unit outward normals, x y z per vertex.
    pub normals: Vec<f32>,
    /// Texture coordinates, u v per vertex. Front and back map the whole
    /// pane onto [0, 1]² (u = x / width, v = y / height). Side walls run
    /// u along the boundary (metres / the pane's longer side) and v across
    /// the thickness (0 at the back, 1 at the front).
    pub uvs: Vec<f32>,
    /// Three vertex indices per triangle.
    pub indices: Vec<u32>,
}

impl ShardMesh {
    /// Number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// Number of triangles.
    pub fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The closed surface of `fragment` extruded to `pane.thickness`.
    pub fn extrude(fragment: &Fragment, pane: &Pane) -> ShardMesh {
        let (vertices, indices) = ShardMesh::counts(fragment);
        let mut mesh = ShardMesh {
            positions: Vec::with_capacity(3 * vertices),
            normals: Vec::with_capacity(3 * vertices),
            uvs: Vec::with_capacity(2 * vertices),
            indices: Vec::with_capacity(indices),
        };
        mesh.append(fragment, pane);
        mesh
    }

    /// The number of vertices and of indices of `fragment`'s mesh: each
    /// face has the triangulation's vertices, each outline edge a wall of
    /// four vertices and two triangles.
    pub(crate) fn counts(fragment: &Fragment) -> (usize, usize) {
        let t = &fragment.triangles;
        let edges: usize =
            fragment.outer.len() + fragment.holes.iter().map(Vec::len).sum::<usize>();
        (
            2 * t.vertices.len() + 4 * edges,
            2 * t.indices.len() + 6 * edges,
        )
    }

    /// Appends `fragment`'s closed surface (as [`ShardMesh::extrude`])
    /// after the vertices already here, its indices counted from its own
    /// first vertex: [`super::ShardBuffers`] builds many shards this way
    /// into one set of arrays.
    ///
    /// The arrays reserve the shard's exact size, then every vertex and
    /// index is written once, in place, into the reserved (not yet
    /// initialised) memory: front and back from one pass over the face's
    /// vertices, four vertices and two triangles per edge for the walls.
    /// Nothing is zeroed first (a `resize` per shard was a `memory.fill`
    /// call per array and shard in wasm). The bulk readout of 40 000 dice
    /// is mostly this loop.
    pub(crate) fn append(&mut self, fragment: &Fragment, pane: &Pane) {
        let (vertices, indices) = ShardMesh::counts(fragment);
        self.positions.reserve(3 * vertices);
        self.normals.reserve(3 * vertices);
        self.uvs.reserve(2 * vertices);
        self.indices.reserve(indices);
        let out = Writer {
            positions: &mut self.positions.spare_capacity_mut()[..3 * vertices],
            normals: &mut self.normals.spare_capacity_mut()[..3 * vertices],
            uvs: &mut self.uvs.spare_capacity_mut()[..2 * vertices],
        };
        let index = &mut self.indices.spare_capacity_mut()[..indices];
        let written = write(fragment, pane, out, index);
        // Checked, not assumed: `write` puts vertices 0, 1, … and indices
        // 0, 1, … in order without gaps, so these counts reaching the
        // reserved ones means every reserved element was written.
        assert_eq!(written, (vertices, indices), "a shard's mesh size");
        // SAFETY: the first `3 * vertices` (positions, normals),
        // `2 * vertices` (uvs) and `indices` spare elements were all
        // initialised by `write` (checked just above), and are within the
        // capacity reserved above.
        unsafe {
            self.positions.set_len(self.positions.len() + 3 * vertices);
            self.normals.set_len(self.normals.len() + 3 * vertices);
            self.uvs.set_len(self.uvs.len() + 2 * vertices);
            self.indices.set_len(self.indices.len() + indices);
        }
    }
}

/// Writes `fragment`'s closed surface into `out` and `index`, vertex by
/// vertex and index by index from the first, with no gaps; returns how
/// many vertices and indices it wrote.
fn write(
    fragment: &Fragment,
    pane: &Pane,
    mut out: Writer<'_>,
    index: &mut [MaybeUninit<u32>],
) -> (usize, usize) {
    let half = (0.5 * pane.thickness) as f32;
    let face = &fragment.triangles;
    let k = face.vertices.len();
    // Front vertices 0..k at +t/2, back vertices k..2k at −t/2: the
    // same corners and uvs.
    for (i, p) in face.vertices.iter().enumerate() {
        let (x, y) = (p.x as f32, p.y as f32);
        let uv = [(p.x / pane.width) as f32, (p.y / pane.height) as f32];
        out.put(i, [x, y, half], [0.0, 0.0, 1.0], uv);
        out.put(k + i, [x, y, -half], [0.0, 0.0, -1.0], uv);
    }
    // The triangles are counter-clockwise seen from +z; the back face
    // is seen from −z, so its winding flips.
    let n = face.indices.len();
    let back = k as u32;
    for j in (0..n).step_by(3) {
        let (a, b, c) = (face.indices[j], face.indices[j + 1], face.indices[j + 2]);
        fill(&mut index[j..j + 3], [a, b, c]);
        fill(&mut index[n + j..n + j + 3], [back + a, back + c, back + b]);
    }
    let along_scale = 1.0 / pane.width.max(pane.height);
    let (mut v, mut at) = (2 * k, 2 * n);
    for ring in std::iter::once(&fragment.outer).chain(&fragment.holes) {
        // Rings keep the material on their left (outer
        // counter-clockwise, holes clockwise), so the outward normal
        // of the edge a → b points to its right.
        let mut along = 0.0;
        for i in 0..ring.len() {
            let (a, b) = (ring[i], ring[if i + 1 < ring.len() { i + 1 } else { 0 }]);
            let d = b - a;
            let length = d.length();
            let normal = [(d.y / length) as f32, (-d.x / length) as f32, 0.0];
            let u0 = (along * along_scale) as f32;
            let u1 = ((along + length) * along_scale) as f32;
            along += length;
            let (ax, ay, bx, by) = (a.x as f32, a.y as f32, b.x as f32, b.y as f32);
            out.put(v, [ax, ay, -half], normal, [u0, 0.0]);
            out.put(v + 1, [bx, by, -half], normal, [u1, 0.0]);
            out.put(v + 2, [bx, by, half], normal, [u1, 1.0]);
            out.put(v + 3, [ax, ay, half], normal, [u0, 1.0]);
            let w = v as u32;
            fill(&mut index[at..at + 6], [w, w + 1, w + 2, w, w + 2, w + 3]);
            (v, at) = (v + 4, at + 6);
        }
    }
    (v, at)
}

/// Initialises `slots` with `values` (of the same length).
fn fill<T: Copy, const N: usize>(slots: &mut [MaybeUninit<T>], values: [T; N]) {
    for (slot, value) in slots.iter_mut().zip(values) {
        slot.write(value);
    }
}

/// One shard's part of a mesh's arrays (reserved, not yet initialised),
/// written vertex by vertex.
struct Writer<'a> {
    positions: &'a mut [MaybeUninit<f32>],
    normals: &'a mut [MaybeUninit<f32>],
    uvs: &'a mut [MaybeUninit<f32>],
}

impl Writer<'_> {
    /// Vertex `i` (counted from the shard's first): position, normal, uv.
    fn put(&mut self, i: usize, position: [f32; 3], normal: [f32; 3], uv: [f32; 2]) {
        fill(&mut self.positions[3 * i..3 * i + 3], position);
        fill(&mut self.normals[3 * i..3 * i + 3], normal);
        fill(&mut self.uvs[2 * i..2 * i + 2], uv);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::geometry::Point;
    use crate::solid::reference_fractures::reference_fractures;

    /// The mesh as it was built before the in-place writer, vertex by
    /// vertex from the f64 geometry: what `append` must reproduce bit for
    /// bit.
    fn reference(fragment: &Fragment, pane: &Pane) -> ShardMesh {
        let mut m = ShardMesh::default();
        let push = |m: &mut ShardMesh, p: Point, z: f64, n: [f64; 3], uv: [f64; 2]| {
            let index = m.vertex_count() as u32;
            m.positions.extend([p.x as f32, p.y as f32, z as f32]);
            m.normals.extend(n.map(|c| c as f32));
            m.uvs.extend(uv.map(|c| c as f32));
            index
        };
        let half = 0.5 * pane.thickness;
        for side in [1.0, -1.0] {
            let base = m.vertex_count() as u32;
            for &p in &fragment.triangles.vertices {
                let uv = [p.x / pane.width, p.y / pane.height];
                push(&mut m, p, side * half, [0.0, 0.0, side], uv);
            }
            for t in fragment.triangles.indices.chunks_exact(3) {
                let (b, c) = if side > 0.0 {
                    (t[1], t[2])
                } else {
                    (t[2], t[1])
                };
                m.indices.extend([base + t[0], base + b, base + c]);
            }
        }
        let along_scale = 1.0 / pane.width.max(pane.height);
        for ring in std::iter::once(&fragment.outer).chain(&fragment.holes) {
            let mut along = 0.0;
            for (i, &a) in ring.iter().enumerate() {
                let b = ring[(i + 1) % ring.len()];
                let d = b - a;
                let length = d.length();
                let n = [d.y / length, -d.x / length, 0.0];
                let (u0, u1) = (along * along_scale, (along + length) * along_scale);
                along += length;
                let a0 = push(&mut m, a, -half, n, [u0, 0.0]);
                let b0 = push(&mut m, b, -half, n, [u1, 0.0]);
                let b1 = push(&mut m, b, half, n, [u1, 1.0]);
                let a1 = push(&mut m, a, half, n, [u0, 1.0]);
                m.indices.extend([a0, b0, b1, a0, b1, a1]);
            }
        }
        m
    }

    #[test]
    fn written_in_place_equals_built_vertex_by_vertex() {
        let mut holes = false;
        for (pane, fracture) in reference_fractures() {
            let mut all = ShardMesh::default();
            let mut expected = ShardMesh::default();
            for fragment in fracture.fragments() {
                holes |= !fragment.holes.is_empty();
                let own = reference(fragment, &pane);
                assert_eq!(ShardMesh::extrude(fragment, &pane), own);
                // Appended after others: the same vertices, indices local.
                all.append(fragment, &pane);
                expected.positions.extend(&own.positions);
                expected.normals.extend(&own.normals);
                expected.uvs.extend(&own.uvs);
                expected.indices.extend(&own.indices);
            }
            assert!(all.vertex_count() > 100);
            assert_eq!(all, expected);
        }
        assert!(holes, "no case has a piece with a hole");
    }
}
