//! The render mesh of a shard: front, back and side walls.

use crate::fragments::Fragment;
use crate::geometry::Point;
use crate::pane::Pane;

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
    pub(crate) fn append(&mut self, fragment: &Fragment, pane: &Pane) {
        let first = self.vertex_count() as u32;
        let half = 0.5 * pane.thickness;
        self.add_face(fragment, pane, first, half, 1.0);
        self.add_face(fragment, pane, first, -half, -1.0);
        let along_scale = 1.0 / pane.width.max(pane.height);
        for ring in std::iter::once(&fragment.outer).chain(&fragment.holes) {
            self.add_walls(ring, first, half, along_scale);
        }
    }

    /// Appends a vertex; returns its index counted from vertex `first`.
    fn push_vertex(&mut self, first: u32, p: Point, z: f64, normal: [f64; 3], uv: [f64; 2]) -> u32 {
        let index = self.vertex_count() as u32 - first;
        self.positions
            .extend_from_slice(&[p.x as f32, p.y as f32, z as f32]);
        self.normals.extend(normal.iter().map(|&n| n as f32));
        self.uvs.extend(uv.iter().map(|&t| t as f32));
        index
    }

    /// One flat face at height `z`, facing `side` (+1 front, −1 back).
    fn add_face(&mut self, fragment: &Fragment, pane: &Pane, first: u32, z: f64, side: f64) {
        let triangles = &fragment.triangles;
        let base = self.vertex_count() as u32 - first;
        for &p in &triangles.vertices {
            let uv = [p.x / pane.width, p.y / pane.height];
            self.push_vertex(first, p, z, [0.0, 0.0, side], uv);
        }
        for t in triangles.indices.chunks_exact(3) {
            // The triangles are counter-clockwise seen from +z; the back
            // face is seen from −z, so its winding flips.
            let (b, c) = if side > 0.0 {
                (t[1], t[2])
            } else {
                (t[2], t[1])
            };
            self.indices
                .extend_from_slice(&[base + t[0], base + b, base + c]);
        }
    }

    /// One wall per edge of `ring`. Rings keep the material on their left
    /// (outer counter-clockwise, holes clockwise), so the outward normal of
    /// the edge a → b points to its right.
    fn add_walls(&mut self, ring: &[Point], first: u32, half: f64, along_scale: f64) {
        let mut along = 0.0;
        for (i, &a) in ring.iter().enumerate() {
            let b = ring[(i + 1) % ring.len()];
            let d = b - a;
            let length = d.length();
            let normal = [d.y / length, -d.x / length, 0.0];
            let (u0, u1) = (along * along_scale, (along + length) * along_scale);
            along += length;
            let a0 = self.push_vertex(first, a, -half, normal, [u0, 0.0]);
            let b0 = self.push_vertex(first, b, -half, normal, [u1, 0.0]);
            let b1 = self.push_vertex(first, b, half, normal, [u1, 1.0]);
            let a1 = self.push_vertex(first, a, half, normal, [u0, 1.0]);
            self.indices.extend_from_slice(&[a0, b0, b1, a0, b1, a1]);
        }
    }
}
