//! Many shards in one set of flat arrays: the bulk form that the Python
//! package and the npm package hand out (documented in
//! `docs/bulk-shards.md`).

use super::{mass_of, ConvexParts, MassProperties, Shard, ShardMesh};
use crate::fragments::Fragment;
use crate::pane::Pane;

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

    /// The solids of `fragments`, extruded to `pane`'s thickness, built
    /// straight into the flat arrays: equal to collecting [`Shard::of`] of
    /// each (as `fracture.shards().collect()`), without a mesh per shard
    /// in between, so several times faster for many small pieces.
    pub fn of(fragments: &[Fragment], pane: &Pane) -> ShardBuffers {
        ShardBuffers::build(fragments, pane, |_| ())
    }

    /// [`ShardBuffers::of`] `fragments` and their [`ConvexParts::of`], in
    /// one pass over them.
    pub fn with_convex_parts(fragments: &[Fragment], pane: &Pane) -> (ShardBuffers, ConvexParts) {
        let mut parts = ConvexParts::default();
        parts.part_offsets.reserve(fragments.len());
        let buffers = ShardBuffers::build(fragments, pane, |f| parts.push(f));
        (buffers, parts)
    }

    /// [`ShardBuffers::of`], calling `also` with each fragment in turn.
    fn build(fragments: &[Fragment], pane: &Pane, mut also: impl FnMut(&Fragment)) -> ShardBuffers {
        let (vertices, indices) = fragments
            .iter()
            .map(ShardMesh::counts)
            .fold((0, 0), |(v, i), (fv, fi)| (v + fv, i + fi));
        let mut mesh = ShardMesh {
            positions: Vec::with_capacity(3 * vertices),
            normals: Vec::with_capacity(3 * vertices),
            uvs: Vec::with_capacity(2 * vertices),
            indices: Vec::with_capacity(indices),
        };
        let n = fragments.len();
        let starting_at_zero = || {
            let mut offsets = Vec::with_capacity(n + 1);
            offsets.push(0);
            offsets
        };
        let mut buffers = ShardBuffers {
            positions: Vec::new(),
            normals: Vec::new(),
            uvs: Vec::new(),
            indices: Vec::new(),
            vertex_offsets: starting_at_zero(),
            index_offsets: starting_at_zero(),
            ids: Vec::with_capacity(n),
            loose: Vec::with_capacity(n),
            area: Vec::with_capacity(n),
            mass: Vec::with_capacity(n),
            center: Vec::with_capacity(3 * n),
            inertia: Vec::with_capacity(6 * n),
        };
        for fragment in fragments {
            mesh.append(fragment, pane);
            buffers.vertex_offsets.push(mesh.vertex_count() as u32);
            buffers.index_offsets.push(mesh.indices.len() as u32);
            let mass = mass_of(fragment, pane);
            buffers.push_properties(fragment.id, fragment.loose, fragment.area, &mass);
            also(fragment);
        }
        ShardBuffers {
            positions: mesh.positions,
            normals: mesh.normals,
            uvs: mesh.uvs,
            indices: mesh.indices,
            ..buffers
        }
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
        self.push_properties(shard.id, shard.loose, shard.area, &shard.mass);
    }

    /// Appends one shard's id, looseness, area and mass properties.
    fn push_properties(&mut self, id: u32, loose: bool, area: f64, mass: &MassProperties) {
        self.ids.push(id);
        self.loose.push(loose as u8);
        self.area.push(area);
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solid::reference_fractures::reference_fractures;

    #[test]
    fn built_in_place_equals_collected_shard_by_shard() {
        let mut holes = false;
        for (pane, mut fracture) in reference_fractures() {
            assert!(fracture.fragments().len() > 10);
            holes |= fracture.fragments().iter().any(|f| !f.holes.is_empty());
            let collected: ShardBuffers = fracture.shards().collect();
            assert_eq!(ShardBuffers::of(fracture.fragments(), &pane), collected);
            assert_eq!(
                ShardBuffers::with_convex_parts(fracture.fragments(), &pane),
                (collected, ConvexParts::of(fracture.fragments()))
            );
            fracture.knock_out_loose();
            let fallen: ShardBuffers = fracture
                .fallen()
                .iter()
                .map(|f| Shard::of(f, &pane))
                .collect();
            assert!(!fallen.is_empty());
            assert_eq!(ShardBuffers::of(fracture.fallen(), &pane), fallen);
            let (bulk, parts) = ShardBuffers::with_convex_parts(fracture.fallen(), &pane);
            assert_eq!((bulk, parts.len()), (fallen, fracture.fallen().len()));
        }
        assert!(
            holes,
            "no case has a piece with a hole (whose walls are built too)"
        );
        assert_eq!(
            ShardBuffers::of(&[], &Pane::default()),
            ShardBuffers::default()
        );
    }
}
