//! glTF 2.0 binary (`.glb`) of a fracture's shards.
//!
//! One node and one mesh per fragment, in the pane frame (metres; glTF's
//! +y up matches the pane's). Node names read `fragment-<id>-held` or
//! `fragment-<id>-loose`; the node's `extras` carry `id`, `loose`,
//! `area_m2` and `mass_kg`. Every mesh has positions, normals, UVs and
//! 32-bit indices, and shares one glass material.
//!
//! The scene's `extras` carry the break in time: `cracks` (every crack
//! segment, `[[x0, y0], [x1, y1]]`, pane frame, metres, in the order of
//! [`Fracture::cracks`]), `crack_times` (`[t0, t1]`, seconds after the
//! impact of the strike that grew it, when the front reached each point:
//! [`Fracture::crack_times`]), `crack_strikes` (that strike's index) and
//! `crack_speed_m_s`. Numbers there are single precision, like the meshes.

use crate::fracture::Fracture;
use crate::solid::{Shard, ShardMesh};
use serde_json::{json, Value};

const ARRAY_BUFFER: u32 = 34962;
const ELEMENT_ARRAY_BUFFER: u32 = 34963;
pub(super) const FLOAT: u32 = 5126;
const UNSIGNED_INT: u32 = 5125;
const GLB_MAGIC: u32 = 0x4654_6C67;
const CHUNK_JSON: u32 = 0x4E4F_534A;
const CHUNK_BIN: u32 = 0x004E_4942;

/// The glTF 2.0 binary of every fragment of `fracture` as a solid shard.
pub fn glb(fracture: &Fracture) -> Vec<u8> {
    let mut doc = Document::default();
    for fragment in fracture.fragments() {
        doc.add_shard(&Shard::of(fragment, fracture.pane()));
    }
    doc.into_glb("pane", crack_extras(fracture), None)
}

/// The scene's extras: the cracks and when they formed (see the module
/// docs), in single precision.
pub(super) fn crack_extras(fracture: &Fracture) -> Value {
    let single = |v: f64| json!(v as f32);
    let cracks: Vec<Value> = fracture
        .cracks()
        .map(|[a, b]| json!([[single(a.x), single(a.y)], [single(b.x), single(b.y)]]))
        .collect();
    let times: Vec<Value> = fracture
        .crack_times()
        .map(|[t0, t1]| json!([single(t0), single(t1)]))
        .collect();
    let strikes: Vec<u32> = fracture.crack_strikes().collect();
    json!({
        "crack_speed_m_s": fracture.model().crack_speed,
        "cracks": cracks,
        "crack_times": times,
        "crack_strikes": strikes,
    })
}

/// The glTF JSON being built and its binary buffer.
#[derive(Default)]
pub(super) struct Document {
    buffer: Vec<u8>,
    views: Vec<Value>,
    accessors: Vec<Value>,
    meshes: Vec<Value>,
    nodes: Vec<Value>,
}

impl Document {
    /// Adds `shard` as a node and mesh, its vertices in the pane frame;
    /// returns the node's index.
    pub(super) fn add_shard(&mut self, shard: &Shard) -> usize {
        self.add_shard_mesh(shard, &shard.mesh)
    }

    /// Adds `shard` as a node with `mesh` (the shard's surface in whatever
    /// frame the node is placed in); returns the node's index.
    pub(super) fn add_shard_mesh(&mut self, shard: &Shard, mesh: &ShardMesh) -> usize {
        let (min, max) = bounds(mesh);
        let count = mesh.vertex_count();
        let position = self.accessor(
            floats(&mesh.positions),
            Some(ARRAY_BUFFER),
            FLOAT,
            count,
            "VEC3",
        );
        self.accessors[position]["min"] = json!(min);
        self.accessors[position]["max"] = json!(max);
        let normal = self.accessor(
            floats(&mesh.normals),
            Some(ARRAY_BUFFER),
            FLOAT,
            count,
            "VEC3",
        );
        let uv = self.accessor(floats(&mesh.uvs), Some(ARRAY_BUFFER), FLOAT, count, "VEC2");
        let indices = self.accessor(
            mesh.indices.iter().flat_map(|i| i.to_le_bytes()).collect(),
            Some(ELEMENT_ARRAY_BUFFER),
            UNSIGNED_INT,
            mesh.indices.len(),
            "SCALAR",
        );
        let state = if shard.loose { "loose" } else { "held" };
        let name = format!("fragment-{}-{state}", shard.id);
        self.meshes.push(json!({
            "name": name,
            "primitives": [{
                "attributes": { "POSITION": position, "NORMAL": normal, "TEXCOORD_0": uv },
                "indices": indices,
                "material": 0,
            }],
        }));
        self.nodes.push(json!({
            "name": name,
            "mesh": self.meshes.len() - 1,
            "extras": {
                "id": shard.id,
                "loose": shard.loose,
                "area_m2": shard.area,
                "mass_kg": shard.mass.mass,
            },
        }));
        self.nodes.len() - 1
    }

    /// The accessors' JSON, to add `min` and `max` to.
    pub(super) fn accessors_mut(&mut self) -> &mut [Value] {
        &mut self.accessors
    }

    /// Node `index`'s JSON, to add a transform or extras to.
    pub(super) fn node_mut(&mut self, index: usize) -> &mut Value {
        &mut self.nodes[index]
    }

    /// Appends `bytes` as a buffer view with one accessor; returns its index.
    /// `target` is `None` for data no vertex shader reads (animation
    /// keyframes: glTF forbids a target on their buffer views).
    pub(super) fn accessor(
        &mut self,
        bytes: Vec<u8>,
        target: Option<u32>,
        component: u32,
        count: usize,
        kind: &str,
    ) -> usize {
        let mut view = json!({
            "buffer": 0,
            "byteOffset": self.buffer.len(),
            "byteLength": bytes.len(),
        });
        if let Some(target) = target {
            view["target"] = json!(target);
        }
        self.views.push(view);
        self.buffer.extend_from_slice(&bytes);
        self.accessors.push(json!({
            "bufferView": self.views.len() - 1,
            "componentType": component,
            "count": count,
            "type": kind,
        }));
        self.accessors.len() - 1
    }

    /// The `.glb` bytes: one scene named `scene` of every node, with
    /// `scene_extras`, and `animations` when given.
    pub(super) fn into_glb(
        self,
        scene: &str,
        scene_extras: Value,
        animations: Option<Value>,
    ) -> Vec<u8> {
        let mut root = json!({
            "asset": { "version": "2.0", "generator": concat!("splitter ", env!("CARGO_PKG_VERSION")) },
            "scene": 0,
            "scenes": [{
                "name": scene,
                "nodes": (0..self.nodes.len()).collect::<Vec<_>>(),
                "extras": scene_extras,
            }],
            "nodes": self.nodes,
            "meshes": self.meshes,
            "materials": [{
                "name": "glass",
                "pbrMetallicRoughness": {
                    "baseColorFactor": [0.85, 0.95, 0.92, 0.35],
                    "metallicFactor": 0.0,
                    "roughnessFactor": 0.05,
                },
                "alphaMode": "BLEND",
                "doubleSided": false,
            }],
            "accessors": self.accessors,
            "bufferViews": self.views,
            "buffers": [{ "byteLength": self.buffer.len() }],
        });
        if let Some(animations) = animations {
            root["animations"] = animations;
        }
        let mut json = serde_json::to_vec(&root).unwrap_or_default();
        pad(&mut json, b' ');
        let mut bin = self.buffer;
        pad(&mut bin, 0);
        let total = 12 + 8 + json.len() + 8 + bin.len();
        let mut out = Vec::with_capacity(total);
        for word in [GLB_MAGIC, 2, total as u32] {
            out.extend_from_slice(&word.to_le_bytes());
        }
        for (kind, chunk) in [(CHUNK_JSON, &json), (CHUNK_BIN, &bin)] {
            out.extend_from_slice(&(chunk.len() as u32).to_le_bytes());
            out.extend_from_slice(&kind.to_le_bytes());
            out.extend_from_slice(chunk);
        }
        out
    }
}

pub(super) fn floats(values: &[f32]) -> Vec<u8> {
    values.iter().flat_map(|v| v.to_le_bytes()).collect()
}

/// Per-axis minimum and maximum of the positions.
fn bounds(mesh: &ShardMesh) -> ([f32; 3], [f32; 3]) {
    let mut min = [f32::INFINITY; 3];
    let mut max = [f32::NEG_INFINITY; 3];
    for p in mesh.positions.chunks_exact(3) {
        for axis in 0..3 {
            min[axis] = min[axis].min(p[axis]);
            max[axis] = max[axis].max(p[axis]);
        }
    }
    (min, max)
}

/// Pads `bytes` with `fill` to a multiple of four.
fn pad(bytes: &mut Vec<u8>, fill: u8) {
    while bytes.len() % 4 != 0 {
        bytes.push(fill);
    }
}
