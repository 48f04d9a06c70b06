//! The arrangement's invariants, checked from scratch (no grid involved).

use super::buckets::for_each_candidate;
use super::{Arrangement, EdgeKind, Formation};
use crate::geometry::{closest_on_segment, on_segment, segments_cross, Point};
use crate::invalid::{ensure, Invalid};

impl Arrangement {
    /// Edge `i` (from `p` to `q`) has a formation: the frame's for a frame
    /// edge; for a crack, finite non-negative runs no farther apart than
    /// its length (a front runs along a crack, never faster).
    fn validate_formation(&self, i: usize, p: Point, q: Point) -> Result<(), Invalid> {
        let f = &self.formations[i];
        if self.edges[i].kind == EdgeKind::Frame {
            ensure!(
                *f == Formation::FRAME,
                "frame edge {i} has a crack's formation"
            );
            return Ok(());
        }
        let [r0, r1] = f.run;
        ensure!(
            f.strike != u32::MAX && r0.is_finite() && r1.is_finite() && r0 >= 0.0 && r1 >= 0.0,
            "crack {i} has a bad formation {f:?}"
        );
        let length = p.distance(q);
        ensure!(
            (r1 - r0).abs() <= length * (1.0 + 1e-9) + self.tolerance,
            "crack {i}'s front runs {} m over a {length} m edge",
            (r1 - r0).abs()
        );
        Ok(())
    }

    /// Checks every invariant of the arrangement from scratch, without the
    /// grid: endpoints valid and distinct, vertices on the pane, frame edges
    /// on the border, no duplicate edges, no two edges crossing, no vertex
    /// inside an edge, the cached endpoint positions up to date.
    /// About O(n log n): pairs are tested only where they share a cell
    /// of a grid cut finer where it is crowded.
    pub fn validate(&self) -> Result<(), Invalid> {
        let cracks = self
            .edges
            .iter()
            .filter(|e| e.kind == EdgeKind::Crack)
            .count();
        ensure!(
            cracks == self.cracks,
            "{cracks} crack edges, but the count says {}",
            self.cracks
        );
        let n = self.vertices.len() as u32;
        let (w, h) = (self.pane.width, self.pane.height);
        for (i, p) in self.vertices.iter().enumerate() {
            ensure!(
                p.is_finite() && self.pane.in_box(*p),
                "vertex {i} at {p:?} is off the pane"
            );
        }
        ensure!(
            self.segs.len() == self.edges.len()
                || (self.unlisted.is_some() && self.segs.len() < self.edges.len()),
            "{} cached endpoint pairs for {} edges",
            self.segs.len(),
            self.edges.len()
        );
        ensure!(
            self.formations.len() == self.edges.len(),
            "{} formations for {} edges",
            self.formations.len(),
            self.edges.len()
        );
        let mut pairs = Vec::with_capacity(self.edges.len());
        for (i, e) in self.edges.iter().enumerate() {
            ensure!(e.a.0 < n && e.b.0 < n, "edge {i} has a bad endpoint");
            ensure!(e.a != e.b, "edge {i} is a loop");
            let [p, q] = self.segment(super::EdgeId(i as u32));
            ensure!(p != q, "edge {i} has zero length");
            // A bulk insertion's cracks get theirs on first use.
            ensure!(
                self.segs.get(i).is_none_or(|s| *s == [p, q]),
                "edge {i}'s cached endpoints are stale"
            );
            if let (EdgeKind::Frame, Some(outline)) = (e.kind, self.pane.outline()) {
                // A piece of one outline edge (split points are rounded).
                let on_outline = outline.along_one_edge(p, q, self.tolerance);
                ensure!(on_outline, "frame edge {i} is not on the outline");
            } else if e.kind == EdgeKind::Frame {
                let on_border = (p.x == q.x && (p.x == 0.0 || p.x == w))
                    || (p.y == q.y && (p.y == 0.0 || p.y == h));
                ensure!(on_border, "frame edge {i} is not on the border");
            }
            self.validate_formation(i, p, q)?;
            pairs.push((e.a.min(e.b), e.a.max(e.b)));
        }
        pairs.sort_unstable();
        ensure!(
            pairs.windows(2).all(|w| w[0] != w[1]),
            "two edges join the same vertices"
        );

        // Crossings, vertices inside edges, and (when claimed) vertices
        // closer than half the tolerance to an edge, among the candidates
        // of a broad phase of its own.
        let clearance = if self.separated {
            crate::tolerance::SEPARATION * self.tolerance
        } else {
            0.0
        };
        let segments: Vec<[Point; 2]> = (0..self.edges.len())
            .map(|i| self.segment(super::EdgeId(i as u32)))
            .collect();
        let (mut crossing, mut inside): (Option<String>, Option<String>) = (None, None);
        let corner = Point::new(w, h);
        for_each_candidate(
            Point::default(),
            corner,
            &segments,
            &self.vertices,
            clearance,
            &mut |i, j| {
                let ([p, q], [r, s]) = (segments[i as usize], segments[j as usize]);
                if crossing.is_none() && segments_cross(p, q, r, s) {
                    let (i, j) = (i.min(j), i.max(j));
                    crossing = Some(format!("edges {i} {p:?}-{q:?} and {j} {r:?}-{s:?} cross"));
                }
            },
            &mut |i, v| {
                let e = self.edges[i as usize];
                if inside.is_some() || v == e.a.0 || v == e.b.0 {
                    return;
                }
                let [p, q] = segments[i as usize];
                let r = self.vertices[v as usize];
                if on_segment(p, q, r) {
                    inside = Some(format!("vertex {v} at {r:?} lies inside edge {i}"));
                } else if clearance > 0.0 {
                    let d = closest_on_segment(p, q, r).1;
                    if d < clearance {
                        inside = Some(format!(
                            "vertex {v} at {r:?} is {d:e} m from edge {i}, though the arrangement claims to be well separated"
                        ));
                    }
                }
            },
        );
        if let Some(what) = crossing.or(inside) {
            return Err(Invalid(what));
        }
        Ok(())
    }
}
