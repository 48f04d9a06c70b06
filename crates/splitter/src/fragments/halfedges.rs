//! Topology only: half-edges around each vertex, sorted by angle, and the
//! `next` links that walk the boundary of each face (face on the left).
//!
//! Each edge of the arrangement is two [`Half`]s, one each way. Outgoing
//! half-edges of a vertex are sorted counter-clockwise by exact comparisons
//! (half-plane, then `orient`).

use crate::arrangement::Arrangement;
use crate::geometry::{orient, Point};
use core::cmp::Ordering;

/// A half-edge: edge `e` run forwards (from its first endpoint to its
/// second) or backwards. Numbered `2e` and `2e + 1`, so that the arrays of
/// [`HalfEdges`] hold both of an edge's halves side by side.
#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub(crate) struct Half(u32);

impl Half {
    /// The half-edge numbered `index` (below `2 × edges`).
    #[inline]
    pub fn at(index: usize) -> Half {
        Half(index as u32)
    }

    /// Its number: the index into every per-half-edge array.
    #[inline]
    pub fn index(self) -> usize {
        self.0 as usize
    }

    /// The same edge, run the other way.
    #[inline]
    pub fn twin(self) -> Half {
        Half(self.0 ^ 1)
    }

    /// The index of its edge in the arrangement.
    #[inline]
    pub fn edge(self) -> usize {
        (self.0 >> 1) as usize
    }

    /// Whether it runs from the edge's first endpoint to its second.
    #[inline]
    pub fn is_forward(self) -> bool {
        self.0 & 1 == 0
    }
}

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
        let dest = |h: Half| origin[h.twin().index()];

        let mut start = vec![0u32; vertices.len() + 1];
        for &o in &origin {
            start[o as usize + 1] += 1;
        }
        for v in 0..vertices.len() {
            start[v + 1] += start[v];
        }
        let mut fill = start.clone();
        let mut around = vec![Half(0); halves];
        for (h, &o) in origin.iter().enumerate() {
            around[fill[o as usize] as usize] = Half::at(h);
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
            slot[h.index()] = i as u32;
        }
        // next(h) for h = u → v: the outgoing half-edge at v just clockwise
        // of v → u, so that the face on h's left continues on its left.
        let mut next = vec![Half(0); halves];
        for (h, next) in next.iter_mut().enumerate() {
            let t = Half::at(h).twin();
            let v = origin[t.index()] as usize;
            let (lo, hi) = (start[v], start[v + 1]);
            let i = slot[t.index()];
            let prev = if i == lo { hi - 1 } else { i - 1 };
            *next = around[prev as usize];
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
        let v = self.origin[h.index()] as usize;
        let (lo, hi) = (self.start[v], self.start[v + 1]);
        let i = self.slot[h.index()];
        self.around[(if i == lo { hi - 1 } else { i - 1 }) as usize]
    }

    /// Number of half-edges.
    pub fn len(&self) -> usize {
        self.origin.len()
    }

    /// Every half-edge, in number order.
    pub fn all(&self) -> impl Iterator<Item = Half> {
        (0..self.len()).map(Half::at)
    }

    /// The vertex `h` starts at.
    #[inline]
    pub fn from(&self, h: Half) -> usize {
        self.origin[h.index()] as usize
    }

    /// The vertex `h` ends at.
    #[inline]
    pub fn to(&self, h: Half) -> usize {
        self.origin[h.twin().index()] as usize
    }

    /// The half-edge after `h` around its face.
    #[inline]
    pub fn after(&self, h: Half) -> Half {
        self.next[h.index()]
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
