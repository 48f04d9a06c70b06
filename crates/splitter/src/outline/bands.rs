//! Horizontal bands of an outline's edges: containment and segment spans
//! look only at the edges whose height range meets theirs.

use crate::geometry::{on_segment, orient, Point};

/// The outline's edges listed by horizontal band (each band `height /
/// count` metres tall; an edge is listed in every band its y-range meets).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Bands {
    /// Band height, metres.
    step: f64,
    /// `start[b]..start[b + 1]` indexes `edges` for band `b`.
    start: Vec<u32>,
    /// Edge indices, band by band, each band's in increasing order.
    edges: Vec<u32>,
}

impl Bands {
    /// Bands over `[0, height]` for the closed ring `points`: about one
    /// band per vertex, at most 1024.
    pub(super) fn new(points: &[Point], height: f64) -> Self {
        let n = points.len();
        let count = n.clamp(1, 1024);
        let step = height / count as f64;
        let band = |y: f64| ((y / step) as usize).min(count - 1);
        let mut lists: Vec<Vec<u32>> = vec![Vec::new(); count];
        for i in 0..n {
            let (a, b) = (points[i], points[(i + 1) % n]);
            for list in &mut lists[band(a.y.min(b.y))..=band(a.y.max(b.y))] {
                list.push(i as u32);
            }
        }
        let mut start = Vec::with_capacity(count + 1);
        let mut edges = Vec::new();
        for list in lists {
            start.push(edges.len() as u32);
            edges.extend(list);
        }
        start.push(edges.len() as u32);
        Bands { step, start, edges }
    }

    fn band(&self, y: f64) -> usize {
        let count = self.start.len() - 1;
        if y <= 0.0 {
            return 0;
        }
        ((y / self.step) as usize).min(count - 1)
    }

    /// The edges of the bands from height `y0` to `y1`, once each, in
    /// increasing order.
    pub(super) fn edges_between(&self, y0: f64, y1: f64) -> Vec<u32> {
        let (b0, b1) = (self.band(y0.min(y1)), self.band(y0.max(y1)));
        let mut out: Vec<u32> =
            self.edges[self.start[b0] as usize..self.start[b1 + 1] as usize].to_vec();
        if b1 > b0 {
            out.sort_unstable();
            out.dedup();
        }
        out
    }

    /// Where `p` lies against the ring `points` (exact): inside, on its
    /// edge, or outside.
    pub(super) fn locate(&self, points: &[Point], p: Point) -> Place {
        let n = points.len();
        let band = self.band(p.y);
        let mut winding = 0i32;
        for &i in &self.edges[self.start[band] as usize..self.start[band + 1] as usize] {
            let (a, b) = (points[i as usize], points[(i as usize + 1) % n]);
            if on_segment(a, b, p) {
                return Place::OnEdge;
            }
            if a.y <= p.y {
                if b.y > p.y && orient(a, b, p) > 0.0 {
                    winding += 1;
                }
            } else if b.y <= p.y && orient(a, b, p) < 0.0 {
                winding -= 1;
            }
        }
        if winding != 0 {
            Place::Inside
        } else {
            Place::Outside
        }
    }
}

/// Where a point lies against an outline.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Place {
    /// Strictly inside.
    Inside,
    /// On one of its edges (a vertex included).
    OnEdge,
    /// Strictly outside.
    Outside,
}
