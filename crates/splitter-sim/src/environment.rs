//! A user's static scene for a [`crate::World`] instead of the [`crate::Room`]:
//! boxes at any rotation, planes and triangle meshes, the gravity, and the
//! pane's pose among them ([`PanePose`]).
//!
//! Everything is world frame: metres, and whatever axes the user's scene
//! has (gravity says which way is down; default −y). Every value is
//! checked ([`Environment::validate`], [`PanePose::validate`]) before a
//! collider is made: finite, in range, quaternions of unit length, normals
//! not zero, mesh indices in range; the error names the field.

use core::fmt;

use rapier3d::prelude::{ColliderBuilder, Pose, Rotation, SharedShape, Vector};

/// Largest distance from the world's origin of any point given, metres:
/// rapier works in f32, which resolves about 1 mm at 10 km.
pub const MAX_COORDINATE: f64 = 1e4;
/// How far a quaternion's length may be from 1 (it is normalised then).
const UNIT_TOLERANCE: f64 = 1e-3;
/// Most vertices (and most triangles) in one mesh.
const MAX_MESH_SIZE: usize = 10_000_000;
/// Contact skin of a triangle mesh, metres (at least; more when the
/// settings' `contact_skin` is larger): shards rest up to this far above
/// a mesh, and a resting corner's soft-contact sinking stays above its
/// surface.
pub(crate) const MESH_SKIN: f32 = 0.002;
/// How deep the solid behind each triangle of a mesh is, metres (at most
/// the triangle's longest edge): deeper than a landing shard's corner goes
/// in one step (2–9 cm measured on the room's floor, `crate::floor`).
pub(crate) const MESH_DEPTH: f64 = 0.1;
/// Largest gravity, m/s² (any direction).
const MAX_GRAVITY: f64 = 1e3;

/// Where the pane lies in the world: the rigid map from the pane frame
/// (metres, origin at the pane's lower-left corner, mid-thickness, x along
/// the width, y along the height, +z out of the front face) to the world,
/// `world = rotation · pane + position`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PanePose {
    /// Where the pane frame's origin lies, world frame, metres.
    pub position: [f64; 3],
    /// The pane frame's rotation, a unit quaternion `[x, y, z, w]`
    /// (normalised by [`PanePose::validate`] when its length is within
    /// 1e-3 of 1).
    pub rotation: [f64; 4],
}

impl PanePose {
    /// The pane frame moved to `position` (metres), not rotated.
    pub const fn at(position: [f64; 3]) -> PanePose {
        PanePose {
            position,
            rotation: [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// The pose checked: a finite position within [`MAX_COORDINATE`] and
    /// a finite rotation of length 1 ± 1e-3, returned normalised.
    pub fn validate(&self) -> Result<PanePose, EnvironmentError> {
        Ok(PanePose {
            position: point("pose.position", self.position)?,
            rotation: unit_quaternion("pose.rotation", self.rotation)?,
        })
    }

    /// `p` (pane frame, metres) in the world. For the unrotated pose this
    /// is exactly `p + position`: every term of the rotation is a product
    /// with 0 or 1.
    pub(crate) fn apply(&self, p: [f64; 3]) -> [f64; 3] {
        let r = self.rotate(p);
        [0, 1, 2].map(|i| r[i] + self.position[i])
    }

    /// `v` (pane frame) rotated into the world: `v + 2 q × (q × v + w v)`.
    pub(crate) fn rotate(&self, v: [f64; 3]) -> [f64; 3] {
        rotate(self.rotation, v)
    }

    /// The pose as rapier's (f32).
    pub(crate) fn to_rapier(self) -> Pose {
        let [x, y, z, w] = self.rotation.map(|v| v as f32);
        Pose::from_parts(vec3(self.position), Rotation::from_xyzw(x, y, z, w))
    }
}

/// A static box, world frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticBox {
    /// Centre, metres.
    pub center: [f64; 3],
    /// Half the size along the box's own x, y and z, metres: each more
    /// than 0 and at most [`MAX_COORDINATE`].
    pub half_extents: [f64; 3],
    /// Rotation, a unit quaternion `[x, y, z, w]` (`[0, 0, 0, 1]`: axis
    /// aligned).
    pub rotation: [f64; 4],
}

/// A static plane: everything on the side opposite its normal is solid
/// (a half-space), so a floor is a plane with normal +y.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Plane {
    /// A point on the plane, metres.
    pub point: [f64; 3],
    /// The normal, pointing out of the solid into the air (any non-zero
    /// length; normalised).
    pub normal: [f64; 3],
}

/// A static triangle mesh (a floor, a terrain, furniture). Its triangles'
/// fronts are the sides from which their corners run counter-clockwise;
/// behind each is solid: the triangle becomes a convex prism reaching
/// 0.1 m (at most its longest edge) behind its front, so a shard that a
/// landing step takes deep into it is pushed back out through the front
/// (a zero-thickness triangle let shards through). The mesh has a contact
/// skin of 2 mm, so shards rest up to 2 mm above it. Triangles without an
/// area are dropped. A closed mesh thinner than 0.1 m has prisms reaching
/// out through its far side.
#[derive(Clone, Debug, PartialEq)]
pub struct TriangleMesh {
    /// Vertex positions, metres.
    pub vertices: Vec<[f64; 3]>,
    /// Three vertex indices per triangle.
    pub indices: Vec<[u32; 3]>,
}

/// The static scene a [`crate::World::in_environment`] world is made of.
#[derive(Clone, Debug, PartialEq)]
pub struct Environment {
    /// Static boxes.
    pub boxes: Vec<StaticBox>,
    /// Static planes (half-spaces).
    pub planes: Vec<Plane>,
    /// Static triangle meshes.
    pub meshes: Vec<TriangleMesh>,
    /// Gravity, m/s², world frame. Default `[0, −9.81, 0]`.
    pub gravity: [f64; 3],
}

impl Default for Environment {
    /// Nothing static, and gravity 9.81 m/s² along −y.
    fn default() -> Self {
        Environment {
            boxes: Vec::new(),
            planes: Vec::new(),
            meshes: Vec::new(),
            gravity: [0.0, -9.81, 0.0],
        }
    }
}

impl Environment {
    /// Checks every value (see the fields) and returns the environment
    /// with its quaternions and normals normalised.
    pub fn validate(&self) -> Result<Environment, EnvironmentError> {
        let gravity = finite3("gravity", self.gravity)?;
        let g = libm::sqrt(gravity.iter().map(|v| v * v).sum());
        if g > MAX_GRAVITY {
            return Err(EnvironmentError::OutOfRange {
                what: "gravity".into(),
                value: g,
                allowed: "at most 1000 m/s²",
            });
        }
        let boxes = self
            .boxes
            .iter()
            .enumerate()
            .map(|(i, b)| {
                let what = |field: &str| format!("boxes[{i}].{field}");
                let half_extents = finite3(&what("halfExtents"), b.half_extents)?;
                for (axis, &h) in half_extents.iter().enumerate() {
                    if h <= 0.0 || h > MAX_COORDINATE {
                        return Err(EnvironmentError::OutOfRange {
                            what: format!("boxes[{i}].halfExtents[{axis}]"),
                            value: h,
                            allowed: "more than 0 and at most 10000 m",
                        });
                    }
                }
                Ok(StaticBox {
                    center: point(&what("center"), b.center)?,
                    half_extents,
                    rotation: unit_quaternion(&what("rotation"), b.rotation)?,
                })
            })
            .collect::<Result<_, _>>()?;
        let planes = self
            .planes
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let normal = finite3(&format!("planes[{i}].normal"), p.normal)?;
                let length = libm::sqrt(normal.iter().map(|v| v * v).sum());
                if length <= 1e-9 {
                    return Err(EnvironmentError::OutOfRange {
                        what: format!("planes[{i}].normal"),
                        value: length,
                        allowed: "a direction: its length must be more than 1e-9",
                    });
                }
                Ok(Plane {
                    point: point(&format!("planes[{i}].point"), p.point)?,
                    normal: normal.map(|v| v / length),
                })
            })
            .collect::<Result<_, _>>()?;
        let meshes = self
            .meshes
            .iter()
            .enumerate()
            .map(|(i, m)| mesh(i, m))
            .collect::<Result<_, _>>()?;
        Ok(Environment {
            boxes,
            planes,
            meshes,
            gravity,
        })
    }

    /// One collider per box, plane and mesh, in that order (of a validated
    /// environment: rapier's own mesh check may still refuse a mesh).
    pub(crate) fn colliders(&self) -> Result<Vec<ColliderBuilder>, EnvironmentError> {
        let mut out = Vec::with_capacity(self.boxes.len() + self.planes.len() + self.meshes.len());
        for b in &self.boxes {
            let [hx, hy, hz] = b.half_extents.map(|v| v as f32);
            let pose = PanePose {
                position: b.center,
                rotation: b.rotation,
            };
            out.push(ColliderBuilder::cuboid(hx, hy, hz).position(pose.to_rapier()));
        }
        for p in &self.planes {
            let shape = SharedShape::halfspace(vec3(p.normal).normalize());
            out.push(ColliderBuilder::new(shape).translation(vec3(p.point)));
        }
        for (i, m) in self.meshes.iter().enumerate() {
            let prisms = solid_behind(m);
            if prisms.is_empty() {
                return Err(EnvironmentError::Mesh {
                    what: format!("meshes[{i}]"),
                    problem: "no triangle has an area".into(),
                });
            }
            out.push(ColliderBuilder::new(SharedShape::compound(prisms)));
        }
        Ok(out)
    }

    /// The height of the floor the floor guard keeps shards above, world
    /// y, metres: the highest plane whose normal is +y, when gravity
    /// points straight down (−y); else `None` (the guard knows only a
    /// horizontal floor plane under −y gravity).
    pub fn guarded_floor(&self) -> Option<f64> {
        let [gx, gy, gz] = self.gravity;
        if !(gx == 0.0 && gz == 0.0 && gy < 0.0) {
            return None;
        }
        self.planes
            .iter()
            .filter(|p| p.normal == [0.0, 1.0, 0.0])
            .map(|p| p.point[1])
            .reduce(f64::max)
    }
}

/// What is wrong with an environment or a pose (or, through
/// [`EnvironmentError::Invalid`], with the pane or the settings).
#[derive(Clone, Debug, PartialEq)]
pub enum EnvironmentError {
    /// A number that must be finite was NaN or infinite.
    NotFinite {
        /// Which, e.g. `"boxes[2].center[1]"`.
        what: String,
        /// The value given.
        value: f64,
    },
    /// A number outside its range.
    OutOfRange {
        /// Which, e.g. `"planes[0].normal"`.
        what: String,
        /// The value given (for a vector or quaternion: its length).
        value: f64,
        /// What is allowed, with units.
        allowed: &'static str,
    },
    /// A triangle mesh refused.
    Mesh {
        /// Which, e.g. `"meshes[0]"`.
        what: String,
        /// Why.
        problem: String,
    },
    /// The pane or the settings are invalid.
    Invalid(splitter::Error),
}

impl fmt::Display for EnvironmentError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            EnvironmentError::NotFinite { what, value } => {
                write!(f, "{what} must be a finite number, got {value}")
            }
            EnvironmentError::OutOfRange {
                what,
                value,
                allowed,
            } => write!(f, "{what} = {value} is out of range: {allowed}"),
            EnvironmentError::Mesh { what, problem } => write!(f, "{what}: {problem}"),
            EnvironmentError::Invalid(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for EnvironmentError {}

impl From<splitter::Error> for EnvironmentError {
    fn from(e: splitter::Error) -> Self {
        EnvironmentError::Invalid(e)
    }
}

/// `v` rotated by the unit quaternion `q` (`[x, y, z, w]`).
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [qx, qy, qz, qw] = q;
    let [x, y, z] = v;
    let (cx, cy, cz) = (
        qy * z - qz * y + qw * x,
        qz * x - qx * z + qw * y,
        qx * y - qy * x + qw * z,
    );
    [
        x + 2.0 * (qy * cz - qz * cy),
        y + 2.0 * (qz * cx - qx * cz),
        z + 2.0 * (qx * cy - qy * cx),
    ]
}

fn finite3(what: &str, v: [f64; 3]) -> Result<[f64; 3], EnvironmentError> {
    for (i, &value) in v.iter().enumerate() {
        if !value.is_finite() {
            return Err(EnvironmentError::NotFinite {
                what: format!("{what}[{i}]"),
                value,
            });
        }
    }
    Ok(v)
}

/// A finite point within [`MAX_COORDINATE`] of the origin on each axis.
fn point(what: &str, v: [f64; 3]) -> Result<[f64; 3], EnvironmentError> {
    for (i, &value) in finite3(what, v)?.iter().enumerate() {
        if value.abs() > MAX_COORDINATE {
            return Err(EnvironmentError::OutOfRange {
                what: format!("{what}[{i}]"),
                value,
                allowed: "-10000 to 10000 m",
            });
        }
    }
    Ok(v)
}

/// A finite quaternion of length 1 ± [`UNIT_TOLERANCE`], normalised (the
/// identity is returned as it is).
fn unit_quaternion(what: &str, q: [f64; 4]) -> Result<[f64; 4], EnvironmentError> {
    for (i, &value) in q.iter().enumerate() {
        if !value.is_finite() {
            return Err(EnvironmentError::NotFinite {
                what: format!("{what}[{i}]"),
                value,
            });
        }
    }
    let length = libm::sqrt(q.iter().map(|v| v * v).sum());
    if (length - 1.0).abs() > UNIT_TOLERANCE {
        return Err(EnvironmentError::OutOfRange {
            what: what.to_string(),
            value: length,
            allowed: "a unit quaternion [x, y, z, w]: its length must be 1 (± 0.001)",
        });
    }
    Ok(q.map(|v| v / length))
}

fn mesh(i: usize, m: &TriangleMesh) -> Result<TriangleMesh, EnvironmentError> {
    let what = format!("meshes[{i}]");
    if m.indices.is_empty() || m.indices.len() > MAX_MESH_SIZE || m.vertices.len() > MAX_MESH_SIZE {
        return Err(EnvironmentError::Mesh {
            what,
            problem: format!(
                "it must have 1 to {MAX_MESH_SIZE} triangles and at most as many vertices, got {} triangles and {} vertices",
                m.indices.len(),
                m.vertices.len()
            ),
        });
    }
    for (j, &v) in m.vertices.iter().enumerate() {
        point(&format!("{what}.vertices[{j}]"), v)?;
    }
    for (t, triangle) in m.indices.iter().enumerate() {
        if let Some(&bad) = triangle.iter().find(|&&k| k as usize >= m.vertices.len()) {
            return Err(EnvironmentError::Mesh {
                what,
                problem: format!(
                    "triangle {t} uses vertex {bad} but there are {} vertices",
                    m.vertices.len()
                ),
            });
        }
    }
    Ok(m.clone())
}

/// A mesh made solid: each triangle with an area becomes the convex prism
/// between it and its copy moved [`MESH_DEPTH`] (at most its longest edge)
/// behind it, placed at its centroid (f32 keeps full precision near it).
///
/// Why not parry's triangle mesh: its triangles have no inside. A shard
/// whose landing step (or slap down from a corner) takes it more than half
/// its thickness into a triangle gets the shorter way out, through the
/// back: with `FIX_INTERNAL_EDGES` (one-sided) that contact is dropped,
/// two-sided it pushes the shard on down; either way it falls through (3
/// of 276 shards on a two-triangle floor, 1 of 276 over a box mesh;
/// `examples/mesh_probe.rs`). Rapier's continuous collision detection
/// cannot stop it: it skips a pair that starts the step touching, as a
/// shard that landed on one corner does; soft CCD's longer prediction
/// counts linear motion only, and a landing shard spins at 50–200 rad/s.
/// Behind a prism's face there are [`MESH_DEPTH`] of solid, so the way out
/// stays the front.
fn solid_behind(m: &TriangleMesh) -> Vec<(Pose, SharedShape)> {
    let mut prisms = Vec::with_capacity(m.indices.len());
    for t in &m.indices {
        let [a, b, c] = t.map(|k| m.vertices[k as usize]);
        let centre = [0, 1, 2].map(|k| (a[k] + b[k] + c[k]) / 3.0);
        let local = |p: [f64; 3]| [0, 1, 2].map(|k| p[k] - centre[k]);
        let [a, b, c] = [local(a), local(b), local(c)];
        let (u, v) = (
            [0, 1, 2].map(|k| b[k] - a[k]),
            [0, 1, 2].map(|k| c[k] - a[k]),
        );
        let n = [
            u[1] * v[2] - u[2] * v[1],
            u[2] * v[0] - u[0] * v[2],
            u[0] * v[1] - u[1] * v[0],
        ];
        let twice_area = libm::sqrt(n.iter().map(|x| x * x).sum());
        let longest = [u, v, [0, 1, 2].map(|k| c[k] - b[k])]
            .iter()
            .map(|e| libm::sqrt(e.iter().map(|x| x * x).sum()))
            .fold(0.0, f64::max);
        // Slivers (height under a micrometre) make no solid.
        if twice_area <= 1e-6 * longest {
            continue;
        }
        let depth = MESH_DEPTH.min(longest);
        let back = n.map(|x| -x / twice_area * depth);
        let points: Vec<Vector> = [a, b, c]
            .into_iter()
            .flat_map(|p| [vec3(p), vec3([0, 1, 2].map(|k| p[k] + back[k]))])
            .collect();
        if let Some(prism) = SharedShape::convex_hull(&points) {
            prisms.push((Pose::from_translation(vec3(centre)), prism));
        }
    }
    prisms
}

fn vec3(v: [f64; 3]) -> Vector {
    Vector::new(v[0] as f32, v[1] as f32, v[2] as f32)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_unrotated_pose_is_a_pure_translation_bit_for_bit() {
        let pose = PanePose::at([-0.7, 0.85, 0.0]);
        for p in [[0.3, 1.1, 0.0], [1e-9, -0.0, 0.003], [1.4, 1.4, -0.003]] {
            let q = pose.apply(p);
            assert_eq!(q, [p[0] - 0.7, p[1] + 0.85, p[2] + 0.0]);
        }
    }

    #[test]
    fn a_quarter_turn_about_y_maps_the_pane_normal_to_x() {
        let h = core::f64::consts::FRAC_1_SQRT_2;
        let pose = PanePose {
            position: [1.0, 2.0, 3.0],
            rotation: [0.0, h, 0.0, h],
        };
        let n = pose.rotate([0.0, 0.0, 1.0]);
        assert!((n[0] - 1.0).abs() < 1e-12 && n[1].abs() < 1e-12 && n[2].abs() < 1e-12);
        let p = pose.apply([1.0, 0.0, 0.0]);
        assert!((p[0] - 1.0).abs() < 1e-12 && (p[2] - 2.0).abs() < 1e-12);
    }

    #[test]
    fn bad_values_are_named() {
        let mut env = Environment::default();
        env.boxes.push(StaticBox {
            center: [0.0; 3],
            half_extents: [1.0, 0.0, 1.0],
            rotation: [0.0, 0.0, 0.0, 1.0],
        });
        let e = env.validate().unwrap_err().to_string();
        assert!(e.contains("boxes[0].halfExtents[1]"), "{e}");
        env.boxes[0].half_extents[1] = 1.0;
        env.boxes[0].rotation = [0.0, 0.0, 0.0, 2.0];
        let e = env.validate().unwrap_err().to_string();
        assert!(
            e.contains("boxes[0].rotation") && e.contains("unit quaternion"),
            "{e}"
        );
        env.boxes[0].rotation = [0.0, 0.0, 0.0, 1.0005];
        let valid = env.validate().unwrap();
        assert_eq!(valid.boxes[0].rotation, [0.0, 0.0, 0.0, 1.0]);
        env.planes.push(Plane {
            point: [0.0; 3],
            normal: [0.0; 3],
        });
        let e = env.validate().unwrap_err().to_string();
        assert!(e.contains("planes[0].normal"), "{e}");
        env.planes[0].normal = [0.0, 2.0, 0.0];
        assert_eq!(env.validate().unwrap().planes[0].normal, [0.0, 1.0, 0.0]);
        env.meshes.push(TriangleMesh {
            vertices: vec![[0.0; 3], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
            indices: vec![[0, 1, 3]],
        });
        let e = env.validate().unwrap_err().to_string();
        assert!(e.contains("meshes[0]") && e.contains("vertex 3"), "{e}");
        env.meshes[0].indices = vec![];
        assert!(env.validate().is_err());
        env.meshes[0].indices = vec![[0, 1, 2]];
        env.meshes[0].vertices[1][0] = f64::NAN;
        let e = env.validate().unwrap_err().to_string();
        assert!(e.contains("meshes[0].vertices[1][0]"), "{e}");
        env.meshes[0].vertices[1][0] = 1.0;
        env.gravity = [0.0, -2e3, 0.0];
        assert!(env.validate().unwrap_err().to_string().contains("gravity"));
        env.gravity = [0.0, -9.81, 0.0];
        assert_eq!(env.validate().unwrap().colliders().unwrap().len(), 3);
        let pose = PanePose {
            position: [0.0, 2e4, 0.0],
            rotation: [0.0, 0.0, 0.0, 1.0],
        };
        assert!(pose
            .validate()
            .unwrap_err()
            .to_string()
            .contains("pose.position[1]"));
    }
}
