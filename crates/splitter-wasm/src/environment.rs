//! A user environment and a pane pose from flat JS arrays (what
//! `World.inEnvironment` takes; the npm package's `splitter-glass/physics`
//! packs its option objects into them).
//!
//! Only lengths are checked here; the values are checked by
//! [`splitter_sim::Environment::validate`] and
//! [`splitter_sim::PanePose::validate`], whose messages name the field.

use splitter_sim::{Environment, PanePose, Plane, StaticBox, TriangleMesh};

/// Numbers per box: centre x y z, half extents x y z, rotation x y z w.
pub(crate) const BOX_LENGTH: usize = 10;
/// Numbers per plane: point x y z, normal x y z.
pub(crate) const PLANE_LENGTH: usize = 6;

/// The pane pose from `position x y z, rotation x y z w` (7 numbers).
pub(crate) fn pose(values: &[f64]) -> Result<PanePose, String> {
    let [px, py, pz, qx, qy, qz, qw] = <[f64; 7]>::try_from(values).map_err(|_| {
        format!(
            "pose must be 7 numbers (position x y z, rotation x y z w), got {}",
            values.len()
        )
    })?;
    Ok(PanePose {
        position: [px, py, pz],
        rotation: [qx, qy, qz, qw],
    })
}

/// The environment from its flat parts: [`BOX_LENGTH`] numbers per box,
/// [`PLANE_LENGTH`] per plane, the meshes' vertices (x y z each) and
/// triangles (3 indices each, local to their mesh) one mesh after the
/// other, `mesh_sizes` a vertex count and a triangle count per mesh, and
/// the gravity (3 numbers, m/s²).
pub(crate) fn environment(
    boxes: &[f64],
    planes: &[f64],
    mesh_vertices: &[f64],
    mesh_indices: &[u32],
    mesh_sizes: &[u32],
    gravity: &[f64],
) -> Result<Environment, String> {
    let multiple = |what: &str, len: usize, of: usize, parts: &str| {
        if len % of == 0 {
            Ok(())
        } else {
            Err(format!(
                "{what} must be {of} numbers per item ({parts}), got {len}"
            ))
        }
    };
    multiple(
        "boxes",
        boxes.len(),
        BOX_LENGTH,
        "centre, half extents, rotation",
    )?;
    multiple("planes", planes.len(), PLANE_LENGTH, "point, normal")?;
    multiple("mesh sizes", mesh_sizes.len(), 2, "vertices, triangles")?;
    let gravity = <[f64; 3]>::try_from(gravity)
        .map_err(|_| format!("gravity must be 3 numbers, got {}", gravity.len()))?;
    let three = |s: &[f64]| [s[0], s[1], s[2]];
    let boxes = boxes
        .chunks_exact(BOX_LENGTH)
        .map(|b| StaticBox {
            center: three(&b[0..3]),
            half_extents: three(&b[3..6]),
            rotation: [b[6], b[7], b[8], b[9]],
        })
        .collect();
    let planes = planes
        .chunks_exact(PLANE_LENGTH)
        .map(|p| Plane {
            point: three(&p[0..3]),
            normal: three(&p[3..6]),
        })
        .collect();
    let (vertex_total, triangle_total) =
        mesh_sizes.chunks_exact(2).fold((0u64, 0u64), |(v, t), s| {
            (v + u64::from(s[0]), t + u64::from(s[1]))
        });
    if 3 * vertex_total != mesh_vertices.len() as u64
        || 3 * triangle_total != mesh_indices.len() as u64
    {
        return Err(format!(
            "the meshes' sizes say {vertex_total} vertices and {triangle_total} triangles, \
             but {} vertex numbers and {} indices were given (3 each)",
            mesh_vertices.len(),
            mesh_indices.len()
        ));
    }
    let (mut v0, mut t0) = (0usize, 0usize);
    let mut meshes = Vec::with_capacity(mesh_sizes.len() / 2);
    for size in mesh_sizes.chunks_exact(2) {
        let (v1, t1) = (v0 + 3 * size[0] as usize, t0 + 3 * size[1] as usize);
        meshes.push(TriangleMesh {
            vertices: mesh_vertices[v0..v1].chunks_exact(3).map(three).collect(),
            indices: mesh_indices[t0..t1]
                .chunks_exact(3)
                .map(|t| [t[0], t[1], t[2]])
                .collect(),
        });
        (v0, t0) = (v1, t1);
    }
    Ok(Environment {
        boxes,
        planes,
        meshes,
        gravity,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn flat_arrays_become_boxes_planes_and_meshes() {
        let boxes = [0., -0.1, 0., 5., 0.1, 5., 0., 0., 0., 1.];
        let planes = [0., 0., 0., 0., 1., 0.];
        let vertices = [
            0., 0., 0., 1., 0., 0., 0., 0., 1., 2., 0., 0., 2., 0., 1., 3., 0., 0.,
        ];
        let indices = [0, 2, 1, 0, 1, 2];
        let env = environment(
            &boxes,
            &planes,
            &vertices,
            &indices,
            &[3, 1, 3, 1],
            &[0., -9.81, 0.],
        )
        .unwrap();
        assert_eq!(env.boxes[0].half_extents, [5., 0.1, 5.]);
        assert_eq!(env.planes[0].normal, [0., 1., 0.]);
        assert_eq!(env.meshes.len(), 2);
        assert_eq!(env.meshes[1].vertices[0], [2., 0., 0.]);
        assert_eq!(env.meshes[1].indices, vec![[0, 1, 2]]);
        assert!(env.validate().is_ok());
    }

    #[test]
    fn wrong_lengths_are_named() {
        let e = environment(&[0.; 9], &[], &[], &[], &[], &[0.; 3]).unwrap_err();
        assert!(e.contains("boxes"), "{e}");
        let e = environment(&[], &[0.; 5], &[], &[], &[], &[0.; 3]).unwrap_err();
        assert!(e.contains("planes"), "{e}");
        let e = environment(&[], &[], &[0.; 9], &[0, 1, 2], &[4, 1], &[0.; 3]).unwrap_err();
        assert!(e.contains("4 vertices"), "{e}");
        let e = environment(&[], &[], &[], &[], &[], &[0.; 2]).unwrap_err();
        assert!(e.contains("gravity"), "{e}");
        assert!(pose(&[0.; 6]).unwrap_err().contains("7 numbers"));
        assert_eq!(
            pose(&[1., 2., 3., 0., 0., 0., 1.]).unwrap(),
            PanePose::at([1., 2., 3.])
        );
    }
}
