//! Many shards in one set of flat arrays: the bulk form that the Python
//! package and the npm package hand out (documented in
//! `docs/bulk-shards.md`).

use super::Shard;

/// Every shard of a set, concatenated into flat arrays, shard after shard.
///
/// Shard `i` owns vertices `vertex_offsets[i] .. vertex_offsets[i + 1]` of
/// `positions`, `normals` and `uvs`, and indices
/// `index_offsets[i] .. index_offsets[i + 1]` of `indices`; its indices
/// count from its own first vertex, so each range is a mesh on its own
/// (add `vertex_offsets[i]` to index into the concatenated vertices).
/// Lengths: `n + 1` offsets for `n` shards; `3 ×` the vertex count floats
/// of positions and normals, `2 ×` of uvs. Pane frame, metres, as
/// [`super::ShardMesh`].
///
/// ```
/// use splitter::{Fracture, Model, Pane, Strike, solid::ShardBuffers};
/// let pane = Pane::default();
/// let fracture = Fracture::of(&pane, &Strike::new(pane.center(), 25.0, 7), &Model::splitter_2004())?;
/// let bulk: ShardBuffers = fracture.shards().collect();
/// assert_eq!(bulk.len(), fracture.fragments().len());
/// let (first, second) = (bulk.vertex_offsets[0], bulk.vertex_offsets[1]);
/// let shard = fracture.shards().next().unwrap();
/// assert_eq!(&bulk.positions[3 * first as usize..3 * second as usize], &shard.mesh.positions[..]);
/// let mass: f64 = bulk.mass.iter().sum();
/// assert!((mass - 2500.0 * pane.area() * pane.thickness).abs() < 1e-9);
/// # Ok::<(), splitter::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ShardBuffers {
    /// Vertex positions, x y z per vertex, metres.
    pub positions: Vec<f32>,
    /// Unit outward normals, x y z per vertex.
    pub normals: Vec<f32>,
    /// Texture coordinates, u v per vertex (see [`super::ShardMesh::uvs`]).
    pub uvs: Vec<f32>,
    /// Three indices per triangle, counter-clockwise seen from outside,
    /// each counted from its shard's first vertex.
    pub indices: Vec<u32>,
    /// Shard `i`'s vertices start at `vertex_offsets[i]` (in vertices, not
    /// floats); the last entry is the total vertex count.
    pub vertex_offsets: Vec<u32>,
    /// Shard `i`'s indices start at `index_offsets[i]` (in indices: three
    /// per triangle); the last entry is the total index count.
    pub index_offsets: Vec<u32>,
    /// The fragment id of each shard.
    pub ids: Vec<u32>,
    /// 1 where the shard is loose (it falls), 0 where the frame holds it.
    pub loose: Vec<u8>,
    /// The area of each shard's face, m².
    pub area: Vec<f64>,
    /// The mass of each shard, kg.
    pub mass: Vec<f64>,
    /// Centre of mass, x y z per shard, metres (pane frame).
    pub center: Vec<f64>,
    /// Inertia tensor about the centre of mass along the pane's axes, six
    /// numbers per shard, kg·m²: `Ixx, Iyy, Izz, Ixy, Ixz, Iyz`, the
    /// tensor's own entries (so `Ixy` is minus the product of inertia).
    pub inertia: Vec<f64>,
    // The convex parts of each shard (for compound colliders) join here
    // once `Shard::convex_parts` is on main: flat x y points, the points of
    // each part, and the parts of each shard, as offsets like the above.
}

impl Default for ShardBuffers {
    fn default() -> Self {
        ShardBuffers {
            positions: Vec::new(),
            normals: Vec::new(),
            uvs: Vec::new(),
            indices: Vec::new(),
            vertex_offsets: vec![0],
            index_offsets: vec![0],
            ids: Vec::new(),
            loose: Vec::new(),
            area: Vec::new(),
            mass: Vec::new(),
            center: Vec::new(),
            inertia: Vec::new(),
        }
    }
}

impl ShardBuffers {
    /// Number of shards.
    pub fn len(&self) -> usize {
        self.ids.len()
    }

    /// True when there are no shards.
    pub fn is_empty(&self) -> bool {
        self.ids.is_empty()
    }

    /// Total number of vertices.
    pub fn vertex_count(&self) -> usize {
        self.positions.len() / 3
    }

    /// Appends `shard` after the others. Counts are kept in `u32`, as the
    /// GPU buffers they feed: at most 2³² − 1 vertices and indices in all.
    pub fn push(&mut self, shard: &Shard) {
        let mesh = &shard.mesh;
        self.positions.extend_from_slice(&mesh.positions);
        self.normals.extend_from_slice(&mesh.normals);
        self.uvs.extend_from_slice(&mesh.uvs);
        self.indices.extend_from_slice(&mesh.indices);
        self.vertex_offsets.push(self.vertex_count() as u32);
        self.index_offsets.push(self.indices.len() as u32);
        self.ids.push(shard.id);
        self.loose.push(shard.loose as u8);
        self.area.push(shard.area);
        let mass = &shard.mass;
        self.mass.push(mass.mass);
        self.center.extend_from_slice(&mass.center);
        let i = &mass.inertia;
        self.inertia
            .extend_from_slice(&[i[0][0], i[1][1], i[2][2], i[0][1], i[0][2], i[1][2]]);
    }
}

impl FromIterator<Shard> for ShardBuffers {
    fn from_iter<I: IntoIterator<Item = Shard>>(shards: I) -> Self {
        let mut buffers = ShardBuffers::default();
        for shard in shards {
            buffers.push(&shard);
        }
        buffers
    }
}
