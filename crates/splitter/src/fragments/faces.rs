//! Boundary cycles grouped into faces.

use super::halfedges::{Half, HalfEdges};
use crate::arrangement::Arrangement;
use crate::geometry::{point_in_ring, Point};

/// "No face": the outside of the pane.
pub(crate) const OUTSIDE: u32 = u32::MAX;

/// Faces of the arrangement inside the pane.
pub(crate) struct Faces {
    /// The face on the left of each half-edge, or [`OUTSIDE`].
    pub face_of: Vec<u32>,
    /// For each face, the first half-edge of its outer boundary cycle.
    pub outer: Vec<Half>,
    /// (face, first half-edge) of every inner cycle: holes and floating
    /// crack trees. Few; listed in cycle order.
    pub inner: Vec<(u32, Half)>,
}

impl Faces {
    pub fn count(&self) -> usize {
        self.outer.len()
    }

    /// The first half-edge of every boundary cycle of `face`, outer first.
    pub fn cycles_of(&self, face: u32) -> impl Iterator<Item = Half> + '_ {
        let inner = self.inner.iter().filter(move |(f, _)| *f == face);
        std::iter::once(self.outer[face as usize]).chain(inner.map(|&(_, h)| h))
    }

    pub fn new(arrangement: &Arrangement, halves: &HalfEdges) -> Self {
        let points = arrangement.vertices();
        let n = halves.len();
        // Label cycles.
        let mut cycle_of = vec![u32::MAX; n];
        let mut firsts: Vec<Half> = Vec::new();
        for h in halves.all() {
            if cycle_of[h.index()] != u32::MAX {
                continue;
            }
            let c = firsts.len() as u32;
            firsts.push(h);
            let mut g = h;
            loop {
                cycle_of[g.index()] = c;
                g = halves.after(g);
                if g == h {
                    break;
                }
            }
        }
        // Classify: the outside (frame edge 0's outer side), faces (positive
        // area), and the rest (holes, floating crack trees).
        let outside_cycle = cycle_of[Half::at(0).twin().index()];
        let mut face_of_cycle = vec![OUTSIDE; firsts.len()];
        let mut cycles: Vec<Half> = Vec::new();
        let mut attached: Vec<(u32, Half)> = Vec::new();
        let mut areas: Vec<f64> = Vec::new();
        let mut boxes: Vec<[f64; 4]> = Vec::new();
        let mut inner: Vec<u32> = Vec::new();
        let position = |g: Half| points[halves.from(g)];
        for (c, &first) in firsts.iter().enumerate() {
            if c as u32 == outside_cycle {
                continue;
            }
            let o = position(first);
            let mut tree = true;
            let mut area2 = 0.0;
            let mut bounds = [o.x, o.y, o.x, o.y];
            let mut g = first;
            loop {
                let next = halves.after(g);
                let (p, q) = (position(g), position(next));
                area2 += (p - o).cross(q - o);
                bounds = [
                    bounds[0].min(p.x),
                    bounds[1].min(p.y),
                    bounds[2].max(p.x),
                    bounds[3].max(p.y),
                ];
                tree &= cycle_of[g.twin().index()] == c as u32;
                g = next;
                if g == first {
                    break;
                }
            }
            if !tree && area2 > 0.0 {
                face_of_cycle[c] = cycles.len() as u32;
                cycles.push(first);
                areas.push(0.5 * area2);
                boxes.push(bounds);
            } else {
                inner.push(c as u32);
            }
        }
        // Each inner cycle belongs to the smallest face ring containing its
        // lowest-left vertex (a vertex of another component is never on
        // that ring, so strict containment is exact).
        let mut ring: Vec<Point> = Vec::new();
        for c in inner {
            let first = firsts[c as usize];
            let mut probe = position(first);
            let mut g = halves.after(first);
            while g != first {
                let p = position(g);
                if (p.x, p.y) < (probe.x, probe.y) {
                    probe = p;
                }
                g = halves.after(g);
            }
            let mut best: Option<usize> = None;
            for f in 0..cycles.len() {
                let [x0, y0, x1, y1] = boxes[f];
                let inside_box = probe.x > x0 && probe.x < x1 && probe.y > y0 && probe.y < y1;
                if !inside_box || best.is_some_and(|b| areas[f] >= areas[b]) {
                    continue;
                }
                ring.clear();
                let start = cycles[f];
                let mut g = start;
                loop {
                    ring.push(position(g));
                    g = halves.after(g);
                    if g == start {
                        break;
                    }
                }
                if point_in_ring(&ring, probe) {
                    best = Some(f);
                }
            }
            // Every crack lies inside the pane, so some face contains it;
            // should none, the cycle is left to the outside (and validation
            // reports the area mismatch).
            if let Some(f) = best {
                face_of_cycle[c as usize] = f as u32;
                attached.push((f as u32, first));
            }
        }
        let face_of = cycle_of
            .iter()
            .map(|&c| face_of_cycle[c as usize])
            .collect();
        Faces {
            face_of,
            outer: cycles,
            inner: attached,
        }
    }
}
