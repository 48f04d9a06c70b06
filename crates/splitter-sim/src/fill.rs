//! The part of a shaped pane's bounding box that is not glass: what closes
//! the window wall's rectangular opening around a circle, an arch or any
//! outline. Triangulated with the outline's edges as constraints, the
//! triangles outside the outline merged into convex parts.

use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use splitter::{convex_parts, Outline, Point, Triangles};

/// The convex parts (counter-clockwise rings, pane frame, metres) that
/// cover the outline's bounding box `0..width` × `0..height` minus the
/// outline; their interiors are disjoint and none meets the glass's
/// interior. Empty when spade refuses a point or an edge (never for a
/// valid outline, whose vertices are finite and whose edges do not cross).
pub(crate) fn fill_parts(outline: &Outline, width: f64, height: f64) -> Vec<Vec<Point>> {
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
    for (x, y) in [(0.0, 0.0), (width, 0.0), (width, height), (0.0, height)] {
        if cdt.insert(Point2::new(x, y)).is_err() {
            return Vec::new();
        }
    }
    let mut handles = Vec::with_capacity(outline.points().len());
    for p in outline.points() {
        match cdt.insert(Point2::new(p.x, p.y)) {
            Ok(h) => handles.push(h),
            Err(_) => return Vec::new(),
        }
    }
    for (i, &from) in handles.iter().enumerate() {
        let to = handles[(i + 1) % handles.len()];
        if from != to && !cdt.can_add_constraint(from, to) {
            return Vec::new();
        }
        if from != to {
            cdt.add_constraint(from, to);
        }
    }
    let vertices: Vec<Point> = cdt
        .vertices()
        .map(|v| Point::new(v.position().x, v.position().y))
        .collect();
    let mut indices = Vec::new();
    for face in cdt.inner_faces() {
        let [a, b, c] = face.vertices().map(|v| v.fix().index() as u32);
        let [pa, pb, pc] = [a, b, c].map(|i| vertices[i as usize]);
        let centre = Point::new((pa.x + pb.x + pc.x) / 3.0, (pa.y + pb.y + pc.y) / 3.0);
        if !outline.contains(centre) {
            indices.extend([a, b, c]);
        }
    }
    convex_parts(&Triangles { vertices, indices })
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::{ring_area, Pane, Shape};

    #[test]
    fn the_fill_and_the_outline_tile_the_box() {
        for shape in [
            Shape::Circle,
            Shape::Ellipse,
            Shape::Arch,
            Shape::Rounded,
            Shape::Car,
        ] {
            let pane = Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
            let outline = pane.outline().unwrap();
            let parts = fill_parts(outline, pane.width, pane.height);
            assert!(!parts.is_empty(), "{shape:?}");
            let fill: f64 = parts.iter().map(|p| ring_area(p)).sum();
            let box_area = pane.width * pane.height;
            let rel = (fill + outline.area() - box_area).abs() / box_area;
            assert!(
                rel < 1e-12,
                "{shape:?}: fill {fill} + glass {} vs {box_area}",
                outline.area()
            );
            for part in &parts {
                // No part reaches into the glass: its centre is off it.
                let n = part.len() as f64;
                let c = Point::new(
                    part.iter().map(|p| p.x).sum::<f64>() / n,
                    part.iter().map(|p| p.y).sum::<f64>() / n,
                );
                assert!(!outline.contains(c), "{shape:?}: {part:?}");
                assert!(ring_area(part) > 0.0);
            }
        }
    }
}
