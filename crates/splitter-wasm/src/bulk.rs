//! Bulk readouts: every shard of a pane in one call
//! ([`ShardBuffers`], the layout of `docs/bulk-shards.md`), and the pane's
//! `splitter.fracture/1` JSON document. The npm package reads its
//! `Pane.shards()`, `Pane.fallen()` and `Pane.toJSON()` from here.

use crate::pane::Pane;
use js_sys::{Float32Array, Float64Array, Uint32Array, Uint8Array};
use splitter::solid::{ConvexParts, ShardBuffers as Buffers};
use wasm_bindgen::prelude::*;

/// Every shard of a set (the pieces in place, or the fallen ones) in flat
/// arrays, shard after shard: `splitter::solid::ShardBuffers`, documented
/// in `docs/bulk-shards.md`, with each shard's convex parts
/// (`splitter::solid::ConvexParts`). Pane frame, metres, kg. Each getter returns a fresh
/// copy, owned by JS; `layout()` says where the arrays are in the module's
/// memory instead, for views without a copy.
#[wasm_bindgen]
pub struct ShardBuffers(Buffers, ConvexParts);

impl ShardBuffers {
    /// The solids and convex parts of `fragments`.
    fn of(fragments: &[splitter::Fragment], pane: &splitter::Pane) -> ShardBuffers {
        let (buffers, parts) = Buffers::with_convex_parts(fragments, pane);
        ShardBuffers(buffers, parts)
    }
}

/// Where `v`'s elements are in the module's memory: byte address, count.
fn span<T>(v: &[T]) -> [u32; 2] {
    [v.as_ptr() as usize as u32, v.len() as u32]
}

#[wasm_bindgen]
impl ShardBuffers {
    /// Where each array lies in the module's linear memory, as byte
    /// address and element count pairs (30 numbers), in this order:
    /// positions, normals, uvs, indices, vertexOffsets, indexOffsets, ids,
    /// loose, area, mass, center, inertia, convexPoints,
    /// convexPointOffsets, convexPartOffsets. Typed-array views made from
    /// them see this object's own arrays (no copy); they hold while this
    /// object lives and the memory does not grow (growing detaches every
    /// view of the old buffer).
    pub fn layout(&self) -> Vec<u32> {
        let (b, p) = (&self.0, &self.1);
        [
            span(&b.positions),
            span(&b.normals),
            span(&b.uvs),
            span(&b.indices),
            span(&b.vertex_offsets),
            span(&b.index_offsets),
            span(&b.ids),
            span(&b.loose),
            span(&b.area),
            span(&b.mass),
            span(&b.center),
            span(&b.inertia),
            span(&p.points),
            span(&p.point_offsets),
            span(&p.part_offsets),
        ]
        .concat()
    }

    /// Number of shards.
    #[wasm_bindgen(getter)]
    pub fn count(&self) -> u32 {
        self.0.len() as u32
    }

    /// Vertex positions, x y z per vertex, metres.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Float32Array {
        self.0.positions.as_slice().into()
    }

    /// Unit outward normals, x y z per vertex.
    #[wasm_bindgen(getter)]
    pub fn normals(&self) -> Float32Array {
        self.0.normals.as_slice().into()
    }

    /// Texture coordinates, u v per vertex.
    #[wasm_bindgen(getter)]
    pub fn uvs(&self) -> Float32Array {
        self.0.uvs.as_slice().into()
    }

    /// Three indices per triangle, each counted from its shard's first
    /// vertex.
    #[wasm_bindgen(getter)]
    pub fn indices(&self) -> Uint32Array {
        self.0.indices.as_slice().into()
    }

    /// Shard `i`'s vertices start at `vertexOffsets[i]`; n + 1 entries.
    #[wasm_bindgen(getter, js_name = vertexOffsets)]
    pub fn vertex_offsets(&self) -> Uint32Array {
        self.0.vertex_offsets.as_slice().into()
    }

    /// Shard `i`'s indices start at `indexOffsets[i]`; n + 1 entries.
    #[wasm_bindgen(getter, js_name = indexOffsets)]
    pub fn index_offsets(&self) -> Uint32Array {
        self.0.index_offsets.as_slice().into()
    }

    /// The fragment id of each shard.
    #[wasm_bindgen(getter)]
    pub fn ids(&self) -> Uint32Array {
        self.0.ids.as_slice().into()
    }

    /// 1 where the shard is loose, 0 where the frame holds it.
    #[wasm_bindgen(getter)]
    pub fn loose(&self) -> Uint8Array {
        self.0.loose.as_slice().into()
    }

    /// Face area of each shard, m².
    #[wasm_bindgen(getter)]
    pub fn area(&self) -> Float64Array {
        self.0.area.as_slice().into()
    }

    /// Mass of each shard, kg.
    #[wasm_bindgen(getter)]
    pub fn mass(&self) -> Float64Array {
        self.0.mass.as_slice().into()
    }

    /// Centre of mass, x y z per shard, metres.
    #[wasm_bindgen(getter)]
    pub fn center(&self) -> Float64Array {
        self.0.center.as_slice().into()
    }

    /// Inertia tensor about the centre of mass, `Ixx, Iyy, Izz, Ixy, Ixz,
    /// Iyz` per shard, kg·m².
    #[wasm_bindgen(getter)]
    pub fn inertia(&self) -> Float64Array {
        self.0.inertia.as_slice().into()
    }

    /// The corners of every convex part, x y per corner, metres: rings
    /// counter-clockwise in the pane's plane, each a prism through the
    /// thickness.
    #[wasm_bindgen(getter, js_name = convexPoints)]
    pub fn convex_points(&self) -> Float32Array {
        self.1.points.as_slice().into()
    }

    /// Part `j`'s corners start at `convexPointOffsets[j]` (in corners);
    /// one more entry than parts.
    #[wasm_bindgen(getter, js_name = convexPointOffsets)]
    pub fn convex_point_offsets(&self) -> Uint32Array {
        self.1.point_offsets.as_slice().into()
    }

    /// Shard `i`'s parts start at `convexPartOffsets[i]`; n + 1 entries.
    #[wasm_bindgen(getter, js_name = convexPartOffsets)]
    pub fn convex_part_offsets(&self) -> Uint32Array {
        self.1.part_offsets.as_slice().into()
    }
}

#[wasm_bindgen]
impl Pane {
    /// Every piece still in place (held or loose) as a solid, in fragment
    /// order, in one set of flat arrays.
    #[wasm_bindgen(js_name = shardBuffers)]
    pub fn shard_buffers(&self) -> ShardBuffers {
        let fracture = self.fracture();
        ShardBuffers::of(fracture.fragments(), fracture.pane())
    }

    /// Every piece knocked out of the pane as a solid, in the order they
    /// fell, in one set of flat arrays.
    #[wasm_bindgen(js_name = fallenBuffers)]
    pub fn fallen_buffers(&self) -> ShardBuffers {
        let fracture = self.fracture();
        ShardBuffers::of(fracture.fallen(), fracture.pane())
    }

    /// The `splitter.fracture/1` JSON document: the same text as the CLI's
    /// `splitter break … -o out.json` for the same strikes.
    #[wasm_bindgen(js_name = exportJson)]
    pub fn export_json(&self) -> String {
        splitter::export::json(&self.fracture())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn buffers_hold_every_shard_in_place_and_fallen() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        pane.strike(0.7, 0.7, 30.0, 3.0).unwrap();
        let bulk = pane.shard_buffers().0;
        assert_eq!(bulk.len(), pane.fragment_count() as usize);
        assert_eq!(bulk.ids, pane.fragment_ids());
        let loose = pane.loose_count() as usize;
        assert!(loose > 0);
        pane.knock_out_loose();
        let fallen_buffers = pane.fallen_buffers();
        assert_eq!(fallen_buffers.1.part_offsets.len(), loose + 1);
        let fallen = &fallen_buffers.0;
        assert_eq!(fallen.len(), loose);
        assert_eq!(fallen.ids, pane.fallen_ids());
        assert!(fallen.loose.iter().all(|&l| l == 1));
        assert!(pane.export_json().starts_with('{'));
        let layout = fallen_buffers.layout();
        assert_eq!(layout.len(), 30);
        let counts: Vec<u32> = layout.iter().skip(1).step_by(2).copied().collect();
        let b = &fallen_buffers.0;
        assert_eq!(
            counts[..4],
            [
                b.positions.len(),
                b.normals.len(),
                b.uvs.len(),
                b.indices.len()
            ]
            .map(|n| n as u32)
        );
        assert_eq!(counts[7], loose as u32);
        assert_eq!(counts[14], loose as u32 + 1);
        assert_eq!(layout[0], b.positions.as_ptr() as usize as u32);
    }
}
