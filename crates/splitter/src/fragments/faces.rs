//! Boundary cycles grouped into faces.

use super::halfedges::{twin, Half, HalfEdges};
use crate::arrangement::Arrangement;
use crate::geometry::{point_in_ring, Point};

/// "No face": the outside of the pane.
pub(crate) const OUTSIDE: u32 = u32::MAX;

/// Faces of the arrangement inside the pane.
pub(crate) struct Faces {
    /// The face on the left of each half-edge, or [`OUTSIDE`].
    pub face_of: Vec<u32>,
    /// For each face, the first half-edge of each of its boundary cycles
    /// (outer first).
    pub cycles: Vec<Vec<Half>>,
}

impl Faces {
    pub fn count(&self) -> usize {
        self.cycles.len()
    }

    pub fn new(arrangement: &Arrangement, halves: &HalfEdges) -> Self {
        let points = arrangement.vertices();
        let n = halves.len();
        // Label cycles.
        let mut cycle_of = vec![u32::MAX; n];
        let mut firsts: Vec<Half> = Vec::new();
        for h in 0..n as Half {
            if cycle_of[h as usize] != u32::MAX {
                continue;
            }
            let c = firsts.len() as u32;
            firsts.push(h);
            let mut g = h;
            loop {
                cycle_of[g as usize] = c;
                g = halves.next[g as usize];
                if g == h {
                    break;
                }
            }
        }
        // Classify: the outside (frame edge 0's outer side), faces (positive
        // area), and the rest (holes, floating crack trees).
        let outside_cycle = cycle_of[1];
        let mut face_of_cycle = vec![OUTSIDE; firsts.len()];
        let mut cycles: Vec<Vec<Half>> = Vec::new();
        let mut rings: Vec<Vec<Point>> = Vec::new();
        let mut inner: Vec<u32> = Vec::new();
        let mut ring = Vec::new();
        for (c, &first) in firsts.iter().enumerate() {
            if c as u32 == outside_cycle {
                continue;
            }
            ring.clear();
            let mut tree = true;
            let mut g = first;
            loop {
                ring.push(points[halves.origin[g as usize] as usize]);
                tree &= cycle_of[twin(g) as usize] == c as u32;
                g = halves.next[g as usize];
                if g == first {
                    break;
                }
            }
            if !tree && crate::geometry::ring_area2(&ring) > 0.0 {
                face_of_cycle[c] = cycles.len() as u32;
                cycles.push(vec![first]);
                rings.push(ring.clone());
            } else {
                inner.push(c as u32);
            }
        }
        // Each inner cycle belongs to the smallest face ring containing its
        // lowest-left vertex (a vertex of another component is never on
        // that ring, so strict containment is exact).
        let areas: Vec<f64> = rings
            .iter()
            .map(|r| crate::geometry::ring_area(r))
            .collect();
        let boxes: Vec<[f64; 4]> = rings.iter().map(|r| bounds(r)).collect();
        for c in inner {
            let first = firsts[c as usize];
            let mut probe = points[halves.origin[first as usize] as usize];
            let mut g = halves.next[first as usize];
            while g != first {
                let p = points[halves.origin[g as usize] as usize];
                if (p.x, p.y) < (probe.x, probe.y) {
                    probe = p;
                }
                g = halves.next[g as usize];
            }
            let mut best: Option<usize> = None;
            for (f, ring) in rings.iter().enumerate() {
                let [x0, y0, x1, y1] = boxes[f];
                let inside_box = probe.x > x0 && probe.x < x1 && probe.y > y0 && probe.y < y1;
                if inside_box
                    && best.is_none_or(|b| areas[f] < areas[b])
                    && point_in_ring(ring, probe)
                {
                    best = Some(f);
                }
            }
            // Every crack lies inside the pane, so some face contains it;
            // should none, the cycle is left to the outside (and validation
            // reports the area mismatch).
            if let Some(f) = best {
                face_of_cycle[c as usize] = f as u32;
                cycles[f].push(first);
            }
        }
        let face_of = cycle_of
            .iter()
            .map(|&c| face_of_cycle[c as usize])
            .collect();
        Faces { face_of, cycles }
    }
}

fn bounds(ring: &[Point]) -> [f64; 4] {
    let mut b = [
        f64::INFINITY,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NEG_INFINITY,
    ];
    for p in ring {
        b[0] = b[0].min(p.x);
        b[1] = b[1].min(p.y);
        b[2] = b[2].max(p.x);
        b[3] = b[3].max(p.y);
    }
    b
}
