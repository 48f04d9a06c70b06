//! Animated glTF 2.0 binary (`.glb`) of falling shards.
//!
//! The same document as [`glb`](super::glb) (one node and mesh per shard,
//! the one glass material, the cracks in the scene's extras), with one
//! animation, `fall`: every falling shard's node has a `translation` and a
//! `rotation` channel, both `LINEAR` (rotations are unit quaternions, which
//! readers slerp). The glass still in the frame is static.
//!
//! A falling shard's mesh is in its own frame: the pane frame moved to the
//! shard's centre of mass ([`Shard::mass`]), so the node's translation is
//! where that centre is and its rotation turns the shard about it; between
//! keyframes a reader's interpolation then moves the centre of mass along
//! a straight line, close to the real path. The static glass's nodes are
//! placed at the pane's origin, unrotated.
//!
//! A falling shard's node `extras` carry, besides those of
//! [`glb`](super::glb)'s nodes, `center_of_mass_m` (the node origin in the
//! pane frame) and `end_pose`: the last pose given to [`ShardTrack::push`],
//! as a [`Pose`] (`translation`, `rotation`), so a reader can check where
//! the animation ends without the mesh.

use super::glb::{crack_extras, floats, Document, FLOAT};
use crate::error::Error;
use crate::fracture::Fracture;
use crate::fragments::Fragment;
use crate::pane::Pane;
use crate::solid::Shard;
use serde_json::json;

/// How far a keyframe's quaternion may be from unit length.
const UNIT_TOLERANCE: f64 = 1e-5;

/// A rigid pose that maps the pane frame to the world:
/// `world = rotation · p + translation`, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Pose {
    /// Where the pane frame's origin goes, metres.
    pub translation: [f32; 3],
    /// Unit quaternion `[x, y, z, w]`.
    pub rotation: [f32; 4],
}

/// The keyframes of one falling shard, built by [`ShardTrack::push`].
///
/// A keyframe equal, bit for bit, to the one before it and the one after
/// it is left out: linear interpolation between two equal keyframes is
/// that keyframe, so the animation is unchanged. A shard at rest (asleep)
/// therefore costs two keyframes per rest, not one per frame.
#[derive(Clone, Debug)]
pub struct ShardTrack {
    shard: Shard,
    times: Vec<f32>,
    /// Node translations: where the centre of mass is, world, metres.
    translations: Vec<[f32; 3]>,
    rotations: Vec<[f32; 4]>,
    end: Option<Pose>,
}

impl ShardTrack {
    /// An empty track of `fragment` as a solid of `pane`'s thickness.
    pub fn new(fragment: &Fragment, pane: &Pane) -> ShardTrack {
        ShardTrack {
            shard: Shard::of(fragment, pane),
            times: Vec::new(),
            translations: Vec::new(),
            rotations: Vec::new(),
            end: None,
        }
    }

    /// The id of the shard's fragment.
    pub fn fragment_id(&self) -> u32 {
        self.shard.id
    }

    /// How many keyframes are kept (see the type's docs).
    pub fn keyframe_count(&self) -> usize {
        self.times.len()
    }

    /// Adds the shard's pose at `time` seconds. Fails, and keeps nothing,
    /// when `time` is not finite, negative or not after the previous
    /// keyframe's, or when `pose` is not finite or its rotation is not a
    /// unit quaternion (within 1e-5).
    pub fn push(&mut self, time: f64, pose: Pose) -> Result<(), Error> {
        let t = time as f32;
        if !t.is_finite() {
            return Err(Error::NotFinite {
                what: "keyframe time",
                value: time,
            });
        }
        let after = self.times.last().map_or(0.0, |&last| last);
        if t < 0.0 || (!self.times.is_empty() && t <= after) {
            return Err(Error::OutOfRange {
                what: "keyframe time",
                value: time,
                allowed: "at least 0 s and later than the previous keyframe (single precision)",
            });
        }
        let numbers = pose.translation.iter().chain(&pose.rotation);
        if let Some(&bad) = numbers.clone().find(|v| !v.is_finite()) {
            return Err(Error::NotFinite {
                what: "keyframe pose",
                value: f64::from(bad),
            });
        }
        let norm = pose
            .rotation
            .iter()
            .map(|&v| f64::from(v) * f64::from(v))
            .sum::<f64>()
            .sqrt();
        if (norm - 1.0).abs() > UNIT_TOLERANCE {
            return Err(Error::OutOfRange {
                what: "keyframe rotation's length",
                value: norm,
                allowed: "1 within 1e-5 (a unit quaternion)",
            });
        }
        let translation = carry(&pose, self.shard.mass.center);
        let n = self.times.len();
        let repeats = n >= 2
            && same(&self.translations[n - 1], &translation)
            && same(&self.translations[n - 2], &translation)
            && same(&self.rotations[n - 1], &pose.rotation)
            && same(&self.rotations[n - 2], &pose.rotation);
        if repeats {
            self.times[n - 1] = t;
        } else {
            self.times.push(t);
            self.translations.push(translation);
            self.rotations.push(pose.rotation);
        }
        self.end = Some(pose);
        Ok(())
    }
}

/// Where `pose` puts the pane-frame point `center`, single precision.
fn carry(pose: &Pose, center: [f64; 3]) -> [f32; 3] {
    let [qx, qy, qz, qw] = pose.rotation.map(f64::from);
    let [x, y, z] = center;
    // v + 2 q × (q × v + w v)
    let (cx, cy, cz) = (
        qy * z - qz * y + qw * x,
        qz * x - qx * z + qw * y,
        qx * y - qy * x + qw * z,
    );
    let r = [
        x + 2.0 * (qy * cz - qz * cy),
        y + 2.0 * (qz * cx - qx * cz),
        z + 2.0 * (qx * cy - qy * cx),
    ];
    let t = pose.translation.map(f64::from);
    [
        (r[0] + t[0]) as f32,
        (r[1] + t[1]) as f32,
        (r[2] + t[2]) as f32,
    ]
}

/// Bit-for-bit equality (so that −0 and 0 differ, as they may for a reader).
fn same<const N: usize>(a: &[f32; N], b: &[f32; N]) -> bool {
    a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits())
}

/// The animated glTF 2.0 binary of a fall (see the module docs): the
/// fragments still in `fracture`'s pane, static, with the pane's origin at
/// `pane_origin` (world, metres), and one animated node per track. A track
/// without keyframes is left where it was in the pane, unanimated.
pub fn animated_glb(fracture: &Fracture, pane_origin: [f64; 3], tracks: &[ShardTrack]) -> Vec<u8> {
    let mut doc = Document::default();
    let origin = pane_origin.map(|v| v as f32);
    for fragment in fracture.fragments() {
        let node = doc.add_shard(&Shard::of(fragment, fracture.pane()));
        doc.node_mut(node)["translation"] = json!(origin);
    }
    let mut channels = Vec::new();
    let mut samplers = Vec::new();
    for track in tracks {
        let shard = &track.shard;
        let c = shard.mass.center;
        let mut mesh = shard.mesh.clone();
        for p in mesh.positions.chunks_exact_mut(3) {
            for axis in 0..3 {
                p[axis] = (f64::from(p[axis]) - c[axis]) as f32;
            }
        }
        let node = doc.add_shard_mesh(shard, &mesh);
        let (translation, rotation) = match (track.translations.first(), track.rotations.first()) {
            (Some(t), Some(r)) => (*t, *r),
            _ => (
                [0, 1, 2].map(|a| (pane_origin[a] + c[a]) as f32),
                [0.0, 0.0, 0.0, 1.0],
            ),
        };
        let value = doc.node_mut(node);
        value["translation"] = json!(translation);
        value["rotation"] = json!(rotation);
        value["extras"]["center_of_mass_m"] = json!(c);
        if let Some(end) = &track.end {
            value["extras"]["end_pose"] =
                json!({ "translation": end.translation, "rotation": end.rotation });
        }
        if track.times.is_empty() {
            continue;
        }
        let count = track.times.len();
        let input = doc.accessor(floats(&track.times), None, FLOAT, count, "SCALAR");
        let (first, last) = (track.times[0], track.times[count - 1]);
        doc.accessors_mut()[input]["min"] = json!([first]);
        doc.accessors_mut()[input]["max"] = json!([last]);
        let flat_t: Vec<f32> = track.translations.iter().flatten().copied().collect();
        let flat_r: Vec<f32> = track.rotations.iter().flatten().copied().collect();
        let outputs = [
            (
                "translation",
                doc.accessor(floats(&flat_t), None, FLOAT, count, "VEC3"),
            ),
            (
                "rotation",
                doc.accessor(floats(&flat_r), None, FLOAT, count, "VEC4"),
            ),
        ];
        for (path, output) in outputs {
            channels.push(json!({
                "sampler": samplers.len(),
                "target": { "node": node, "path": path },
            }));
            samplers.push(json!({ "input": input, "output": output, "interpolation": "LINEAR" }));
        }
    }
    let animations = (!channels.is_empty())
        .then(|| json!([{ "name": "fall", "channels": channels, "samplers": samplers }]));
    doc.into_glb("fall", crack_extras(fracture), animations)
}
