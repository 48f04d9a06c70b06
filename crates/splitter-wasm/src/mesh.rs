//! `ShardMesh`: one fragment as a solid (render mesh and mass properties).

use wasm_bindgen::prelude::*;

/// One fragment as a solid slab of glass, in the pane frame (metres):
/// its flat-shaded mesh and its mass properties. Getters return copies.
#[wasm_bindgen]
pub struct ShardMesh(splitter::Shard);

impl ShardMesh {
    /// Wraps an engine shard.
    pub fn new(shard: splitter::Shard) -> Self {
        ShardMesh(shard)
    }

    /// The wrapped shard.
    pub fn shard(&self) -> &splitter::Shard {
        &self.0
    }
}

#[wasm_bindgen]
impl ShardMesh {
    /// Vertex positions, x y z per vertex, pane frame, metres.
    #[wasm_bindgen(getter)]
    pub fn positions(&self) -> Vec<f32> {
        self.0.mesh.positions.clone()
    }

    /// Unit outward normals, x y z per vertex.
    #[wasm_bindgen(getter)]
    pub fn normals(&self) -> Vec<f32> {
        self.0.mesh.normals.clone()
    }

    /// Texture coordinates, u v per vertex (front and back: the pane onto
    /// [0, 1]²; side walls: u along the boundary, v across the thickness).
    #[wasm_bindgen(getter)]
    pub fn uvs(&self) -> Vec<f32> {
        self.0.mesh.uvs.clone()
    }

    /// Three vertex indices per triangle, counter-clockwise seen from
    /// outside.
    #[wasm_bindgen(getter)]
    pub fn indices(&self) -> Vec<u32> {
        self.0.mesh.indices.clone()
    }

    /// The fragment's id.
    #[wasm_bindgen(getter)]
    pub fn id(&self) -> u32 {
        self.0.id
    }

    /// True when the fragment is loose (no edge held by the frame).
    #[wasm_bindgen(getter)]
    pub fn loose(&self) -> bool {
        self.0.loose
    }

    /// The fragment's area, m².
    #[wasm_bindgen(getter)]
    pub fn area(&self) -> f64 {
        self.0.area
    }

    /// Mass, kg (float glass, 2500 kg/m³).
    #[wasm_bindgen(getter)]
    pub fn mass(&self) -> f64 {
        self.0.mass.mass
    }

    /// Centre of mass, x y z, pane frame, metres.
    #[wasm_bindgen(getter)]
    pub fn center(&self) -> Vec<f64> {
        self.0.mass.center.to_vec()
    }

    /// Inertia tensor about the centre of mass along the pane's axes,
    /// kg·m², 9 numbers row by row.
    #[wasm_bindgen(getter)]
    pub fn inertia(&self) -> Vec<f64> {
        self.0.mass.inertia.iter().flatten().copied().collect()
    }
}
