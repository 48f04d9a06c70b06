//! What closes the window wall's rectangular opening around a shaped pane:
//! a frame that follows the outline (the band of `frame_width` around it)
//! and, beyond the frame, the wall itself up to the rectangular opening.
//! The band is the outline offset outwards with mitred corners (i_overlay),
//! clipped to the opening; the opening minus the glass is triangulated with
//! the outline's and the band's edges as constraints, and the triangles of
//! each kind merged into convex parts.

use crate::room::BoxKind;
use i_overlay::core::fill_rule::FillRule;
use i_overlay::core::overlay_rule::OverlayRule;
use i_overlay::float::single::SingleFloatOverlay;
use i_overlay::mesh::float::outline::offset::OutlineOffset;
use i_overlay::mesh::float::style::{LineJoin, OutlineStyle};
use spade::{ConstrainedDelaunayTriangulation, Point2, Triangulation};
use splitter::{convex_parts, Outline, Point, Triangles};

/// Corners sharper than this (interior angle, radians) get a bevelled
/// frame instead of a mitre, whose tip would reach far out (30°: at most
/// 3.9 frame widths).
const SHARPEST_MITRE: f64 = std::f64::consts::PI / 6.0;

/// The convex parts (counter-clockwise rings, pane frame, metres) that
/// cover the opening `-frame_width..width + frame_width` ×
/// `-frame_width..height + frame_width` minus the outline, each with its
/// kind: [`BoxKind::Frame`] within `frame_width` of the outline (the band),
/// [`BoxKind::Wall`] beyond it. Their interiors are disjoint and none meets
/// the glass's interior. If the band cannot be built, everything is frame;
/// empty when spade refuses a point or an outline edge (never for a valid
/// outline, whose vertices are finite and whose edges do not cross).
pub(crate) fn fill_parts(
    outline: &Outline,
    width: f64,
    height: f64,
    frame_width: f64,
) -> Vec<(Vec<Point>, BoxKind)> {
    let f = frame_width;
    let (x0, y0, x1, y1) = (-f, -f, width + f, height + f);
    let band = band(outline, [x0, y0, x1, y1], f);
    let mut cdt = ConstrainedDelaunayTriangulation::<Point2<f64>>::new();
    for (x, y) in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        if cdt.insert(Point2::new(x, y)).is_err() {
            return Vec::new();
        }
    }
    if !constrain(&mut cdt, outline.points(), true) {
        return Vec::new();
    }
    for ring in &band {
        // A band edge that spade refuses is left out: the triangles then
        // still split by their centres, only less neatly.
        constrain(&mut cdt, ring, false);
    }
    let vertices: Vec<Point> = cdt
        .vertices()
        .map(|v| Point::new(v.position().x, v.position().y))
        .collect();
    let (mut frame, mut wall) = (Vec::new(), Vec::new());
    for face in cdt.inner_faces() {
        let [a, b, c] = face.vertices().map(|v| v.fix().index() as u32);
        let [pa, pb, pc] = [a, b, c].map(|i| vertices[i as usize]);
        let centre = Point::new((pa.x + pb.x + pc.x) / 3.0, (pa.y + pb.y + pc.y) / 3.0);
        if outline.contains(centre) {
            continue;
        }
        if band.is_empty() || winding(&band, centre) != 0 {
            frame.extend([a, b, c]);
        } else {
            wall.extend([a, b, c]);
        }
    }
    let parts = |indices: Vec<u32>, kind: BoxKind| {
        convex_parts(&Triangles {
            vertices: vertices.clone(),
            indices,
        })
        .into_iter()
        .map(move |ring| (ring, kind))
    };
    parts(frame, BoxKind::Frame)
        .chain(parts(wall, BoxKind::Wall))
        .collect()
}

/// The frame's outer boundary: the outline offset outwards by `f` with
/// mitred corners, clipped to the opening `[x0, y0, x1, y1]`, as rings
/// (outer ones counter-clockwise, holes clockwise). Points within a
/// nanometre-scale distance of the opening's sides are put on them, so
/// that no sliver of wall is left between a straight frame side and the
/// wall. Empty if the offset fails.
fn band(outline: &Outline, [x0, y0, x1, y1]: [f64; 4], f: f64) -> Vec<Vec<Point>> {
    let path: Vec<[f64; 2]> = outline.points().iter().map(|p| [p.x, p.y]).collect();
    let style = OutlineStyle::new(f).line_join(LineJoin::Miter(SHARPEST_MITRE));
    let grown = path.outline(&style);
    let opening = [[x0, y0], [x1, y0], [x1, y1], [x0, y1]];
    let clipped = grown.overlay(&opening, OverlayRule::Intersect, FillRule::NonZero);
    let snap = 1e-7 * f64::max(x1 - x0, y1 - y0);
    let onto = |v: f64, lo: f64, hi: f64| {
        if (v - lo).abs() <= snap {
            lo
        } else if (v - hi).abs() <= snap {
            hi
        } else {
            v.clamp(lo, hi)
        }
    };
    clipped
        .into_iter()
        .flatten()
        .map(|ring| {
            ring.into_iter()
                .map(|[x, y]| Point::new(onto(x, x0, x1), onto(y, y0, y1)))
                .collect::<Vec<_>>()
        })
        .filter(|ring| ring.len() >= 3)
        .collect()
}

/// Inserts `ring`'s vertices and closed edges into `cdt` as constraints.
/// With `strict`, false as soon as a point or an edge is refused (nothing
/// is left half-added that matters: the caller gives up); otherwise a
/// refused edge is skipped.
fn constrain(
    cdt: &mut ConstrainedDelaunayTriangulation<Point2<f64>>,
    ring: &[Point],
    strict: bool,
) -> bool {
    let mut handles = Vec::with_capacity(ring.len());
    for p in ring {
        match cdt.insert(Point2::new(p.x, p.y)) {
            Ok(h) => handles.push(h),
            Err(_) if strict => return false,
            Err(_) => {}
        }
    }
    for (i, &from) in handles.iter().enumerate() {
        let to = handles[(i + 1) % handles.len()];
        if from == to {
            continue;
        }
        if cdt.can_add_constraint(from, to) {
            cdt.add_constraint(from, to);
        } else if strict {
            return false;
        }
    }
    true
}

/// The winding number of `rings` around `p` (non-zero: inside).
fn winding(rings: &[Vec<Point>], p: Point) -> i32 {
    let mut w = 0;
    for ring in rings {
        for (i, a) in ring.iter().enumerate() {
            let b = ring[(i + 1) % ring.len()];
            let side = (b.x - a.x) * (p.y - a.y) - (p.x - a.x) * (b.y - a.y);
            if a.y <= p.y && b.y > p.y && side > 0.0 {
                w += 1;
            } else if a.y > p.y && b.y <= p.y && side < 0.0 {
                w -= 1;
            }
        }
    }
    w
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::{ring_area, Pane, Shape};

    const F: f64 = 0.04;

    /// The shortest distance from `p` to the outline's edges.
    fn distance_to(outline: &Outline, p: Point) -> f64 {
        let pts = outline.points();
        (0..pts.len())
            .map(|i| {
                let (a, b) = (pts[i], pts[(i + 1) % pts.len()]);
                let (dx, dy) = (b.x - a.x, b.y - a.y);
                let t =
                    (((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy)).clamp(0.0, 1.0);
                (p.x - a.x - t * dx).hypot(p.y - a.y - t * dy)
            })
            .fold(f64::INFINITY, f64::min)
    }

    fn shapes() -> Vec<Pane> {
        let mut panes: Vec<Pane> = Shape::ALL
            .iter()
            .filter(|&&s| s != Shape::Rectangle)
            .map(|&s| Pane::shaped(s, 1.2, 1.0, 0.006).unwrap())
            .collect();
        // A comb: notches 2 cm wide (narrower than two frame widths) and
        // 8 cm wide, 60 cm deep, from the top.
        let comb = [
            (0.0, 0.0),
            (1.0, 0.0),
            (1.0, 0.8),
            (0.7, 0.8),
            (0.7, 0.2),
            (0.62, 0.2),
            (0.62, 0.8),
            (0.4, 0.8),
            (0.4, 0.2),
            (0.38, 0.2),
            (0.38, 0.8),
            (0.0, 0.8),
        ];
        let flat: Vec<Point> = comb.iter().map(|&(x, y)| Point::new(x, y)).collect();
        panes.push(Pane::with_outline(&flat, 0.006).unwrap());
        panes
    }

    #[test]
    fn the_fill_the_frame_and_the_outline_tile_the_opening() {
        for pane in shapes() {
            let outline = pane.outline().unwrap();
            let parts = fill_parts(outline, pane.width, pane.height, F);
            let area = |kind| -> f64 {
                parts
                    .iter()
                    .filter(|(_, k)| *k == kind)
                    .map(|(p, _)| ring_area(p))
                    .sum()
            };
            let (frame, wall) = (area(BoxKind::Frame), area(BoxKind::Wall));
            let opening = (pane.width + 2.0 * F) * (pane.height + 2.0 * F);
            let rel = (frame + wall + outline.area() - opening).abs() / opening;
            assert!(
                rel < 1e-12,
                "{:?}: {frame} + {wall} + glass vs {opening}",
                pane.width
            );
            // The band is about perimeter × width (more at convex corners,
            // clipped at the opening's sides, less in narrow notches).
            let band = outline.perimeter() * F;
            assert!(
                frame > 0.5 * band && frame < 1.5 * band,
                "frame {frame} vs {band}"
            );
            for (part, kind) in &parts {
                assert!(ring_area(part) > 0.0);
                let n = part.len() as f64;
                let c = Point::new(
                    part.iter().map(|p| p.x).sum::<f64>() / n,
                    part.iter().map(|p| p.y).sum::<f64>() / n,
                );
                assert!(!outline.contains(c), "{part:?}");
                // Frame parts hug the outline; wall parts stay a frame
                // width away from it (their corners, up to the offset's
                // integer rounding).
                for &p in part {
                    let d = distance_to(outline, p);
                    match kind {
                        BoxKind::Frame => assert!(d <= 3.9 * F + 1e-6, "frame corner {p:?} at {d}"),
                        _ => assert!(d >= F - 1e-6, "wall corner {p:?} at {d}"),
                    }
                }
            }
        }
    }

    #[test]
    fn a_circle_s_frame_is_a_ring_and_its_corners_are_wall() {
        let pane = Pane::shaped(Shape::Circle, 1.0, 1.0, 0.006).unwrap();
        let parts = fill_parts(pane.outline().unwrap(), pane.width, pane.height, F);
        let kind_at = |x: f64, y: f64| {
            parts
                .iter()
                .find(|(ring, _)| winding(std::slice::from_ref(ring), Point::new(x, y)) != 0)
                .map(|(_, k)| *k)
        };
        let r = 0.5 * pane.width;
        let (cx, cy) = (r, 0.5 * pane.height);
        for angle in [0.1_f64, 1.0, 2.5, 4.0, 5.5] {
            let (s, c) = angle.sin_cos();
            // Just outside the glass, and mid-band: frame.
            assert_eq!(
                kind_at(cx + (r + 0.005) * c, cy + (r + 0.005) * s),
                Some(BoxKind::Frame)
            );
            assert_eq!(
                kind_at(cx + (r + 0.5 * F) * c, cy + (r + 0.5 * F) * s),
                Some(BoxKind::Frame)
            );
            // Glass: none.
            assert_eq!(kind_at(cx + 0.9 * r * c, cy + 0.9 * r * s), None);
        }
        // The box's corners are beyond the band: wall.
        assert_eq!(kind_at(0.01, 0.01), Some(BoxKind::Wall));
        assert_eq!(
            kind_at(pane.width - 0.01, pane.height - 0.01),
            Some(BoxKind::Wall)
        );
    }
}
