//! Topology only: half-edges around each vertex, sorted by angle, and the
//! `next` links that walk the boundary of each face (face on the left).
//!
//! Half-edge `2e` runs along edge `e` from its first endpoint to its second,
//! `2e + 1` the other way. Outgoing half-edges of a vertex are sorted
//! counter-clockwise by exact comparisons (half-plane, then `orient`).

use crate::arrangement::Arrangement;
use crate::geometry::{orient, Point};
use core::cmp::Ordering;

/// Index of a half-edge.
pub(crate) type Half = u32;

/// The half-edge structure of an arrangement.
pub(crate) struct HalfEdges {
    /// Origin vertex of each half-edge.
    pub origin: Vec<u32>,
    /// The half-edge that follows each one around its face.
    pub next: Vec<Half>,
    /// Outgoing half-edges of every vertex, counter-clockwise, in CSR form.
    pub around: Vec<Half>,
    /// `around[start[v]..start[v + 1]]` belong to vertex `v`.
    pub start: Vec<u32>,
    /// Position of each half-edge in `around`.
    pub slot: Vec<u32>,
}

#[inline]
pub(crate) fn twin(h: Half) -> Half {
    h ^ 1
}

impl HalfEdges {
    /// Builds the half-edges of `arrangement`.
    pub fn new(arrangement: &Arrangement) -> Self {
        let vertices = arrangement.vertices();
        let edges = arrangement.edges();
        let halves = 2 * edges.len();
        let mut origin = Vec::with_capacity(halves);
        for e in edges {
            origin.push(e.a.0);
            origin.push(e.b.0);
        }
        let dest = |h: Half| origin[twin(h) as usize];

        let mut start = vec![0u32; vertices.len() + 1];
        for &o in &origin {
            start[o as usize + 1] += 1;
        }
        for v in 0..vertices.len() {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut around = vec![0 as Half; halves];
        for (h, &o) in origin.iter().enumerate() {
            around[fill[o as usize] as usize] = h as Half;
            fill[o as usize] += 1;
        }
        for v in 0..vertices.len() {
            let o = vertices[v];
            let slice = &mut around[start[v] as usize..start[v + 1] as usize];
            slice.sort_unstable_by(|&g, &h| {
                ccw_order(o, vertices[dest(g) as usize], vertices[dest(h) as usize])
            });
        }
        let mut slot = vec![0u32; halves];
        for (i, &h) in around.iter().enumerate() {
            slot[h as usize] = i as u32;
        }
        // next(h) for h = u → v: the outgoing half-edge at v just clockwise
        // of v → u, so that the face on h's left continues on its left.
        let mut next = vec![0 as Half; halves];
        for h in 0..halves as Half {
            let t = twin(h);
            let v = origin[t as usize] as usize;
            let (lo, hi) = (start[v], start[v + 1]);
            let i = slot[t as usize];
            let prev = if i == lo { hi - 1 } else { i - 1 };
            next[h as usize] = around[prev as usize];
        }
        HalfEdges {
            origin,
            next,
            around,
            start,
            slot,
        }
    }

    /// The outgoing half-edge at `h`'s origin just clockwise of `h`.
    pub fn clockwise(&self, h: Half) -> Half {
        let v = self.origin[h as usize] as usize;
        let (lo, hi) = (self.start[v], self.start[v + 1]);
        let i = self.slot[h as usize];
        self.around[(if i == lo { hi - 1 } else { i - 1 }) as usize]
    }

    /// Number of half-edges.
    pub fn len(&self) -> usize {
        self.origin.len()
    }
}

/// Orders directions `o → p` and `o → q` counter-clockwise from +x, exactly.
fn ccw_order(o: Point, p: Point, q: Point) -> Ordering {
    let upper = |d: Point| d.y > 0.0 || (d.y == 0.0 && d.x > 0.0);
    let (up, uq) = (upper(p - o), upper(q - o));
    if up != uq {
        return if up {
            Ordering::Less
        } else {
            Ordering::Greater
        };
    }
    let s = orient(o, p, q);
    if s > 0.0 {
        Ordering::Less
    } else if s < 0.0 {
        Ordering::Greater
    } else {
        Ordering::Equal
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn directions_sort_counter_clockwise_from_east() {
        let o = Point::new(0.0, 0.0);
        let mut dirs = [
            Point::new(0.0, -1.0),
            Point::new(-1.0, 0.0),
            Point::new(1.0, 0.0),
            Point::new(0.0, 1.0),
            Point::new(1.0, -1e-300),
        ];
        dirs.sort_by(|&p, &q| ccw_order(o, p, q));
        assert_eq!(dirs[0], Point::new(1.0, 0.0));
        assert_eq!(dirs[1], Point::new(0.0, 1.0));
        assert_eq!(dirs[2], Point::new(-1.0, 0.0));
        assert_eq!(dirs[3], Point::new(0.0, -1.0));
        assert_eq!(dirs[4], Point::new(1.0, -1e-300));
    }
}
