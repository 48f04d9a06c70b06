//! The last resort: a constrained Delaunay triangulation (`spade`) of a
//! fragment's exact vertices, for the rare shape that no integer grid keeps
//! simple.
//!
//! A narrow wedge at a corner puts the next vertex along one side closer to
//! the other side than a grid step: on any grid coarse enough for the
//! integer triangulator over a large fragment, that vertex lands on the
//! other side and the sliver between them is lost. `spade` works on the
//! `f64` coordinates with exact predicates, so nothing collapses.

use crate::fragments::Fragment;
use crate::geometry::Point;
use crate::triangulate::Triangles;
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};

/// Triangles covering `fragment`, on its exact vertices: every ring's edges
/// are constraints, and a triangle is kept when reaching it from outside the
/// triangulation's hull crosses an odd number of them. `None` when the rings
/// are not simple in exact arithmetic (two constraint edges cross or
/// overlap) or `spade` refuses a coordinate.
pub(super) fn constrained_triangles(fragment: &Fragment) -> Option<Triangles> {
    let rings = std::iter::once(&fragment.outer).chain(&fragment.holes);
    let total = rings.clone().map(Vec::len).sum();
    let mut points = Vec::with_capacity(total);
    let mut edges = Vec::with_capacity(total);
    for ring in rings {
        let start = points.len();
        let n = ring.len();
        for (i, p) in ring.iter().enumerate() {
            points.push(Point2::new(p.x, p.y));
            edges.push([start + i, start + (i + 1) % n]);
        }
    }
    let mut conflict = false;
    let cdt =
        ConstrainedDelaunayTriangulation::<Point2<f64>>::try_bulk_load_cdt(points, edges, |_| {
            conflict = true
        })
        .ok()?;
    if conflict {
        return None;
    }
    // Inside or outside per face, flooded from the hull: crossing a
    // constraint edge (a ring's edge) toggles it.
    let mut inside: Vec<Option<bool>> = vec![None; cdt.num_all_faces()];
    let mut stack = Vec::new();
    for edge in cdt.convex_hull() {
        for side in [edge, edge.rev()] {
            if let Some(face) = side.face().as_inner() {
                let index = face.fix().index();
                if inside[index].is_none() {
                    inside[index] = Some(side.is_constraint_edge());
                    stack.push(face);
                }
            }
        }
    }
    while let Some(face) = stack.pop() {
        let here = inside[face.fix().index()] == Some(true);
        for edge in face.adjacent_edges() {
            if let Some(next) = edge.rev().face().as_inner() {
                let index = next.fix().index();
                if inside[index].is_none() {
                    inside[index] = Some(here != edge.is_constraint_edge());
                    stack.push(next);
                }
            }
        }
    }
    let vertices = cdt
        .vertices()
        .map(|v| Point::new(v.position().x, v.position().y))
        .collect();
    let indices = cdt
        .inner_faces()
        .filter(|f| inside[f.fix().index()] == Some(true))
        .flat_map(|f| f.vertices().map(|v| v.fix().index() as u32))
        .collect();
    Some(Triangles { vertices, indices })
}
