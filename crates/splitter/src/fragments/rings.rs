//! One face's outline: internal cracks set aside, the rest walked into
//! simple rings.

use super::faces::Faces;
use super::halfedges::{Half, HalfEdges};
use super::Fragment;
use crate::arrangement::{Arrangement, EdgeKind};
use crate::geometry::{ring_area, Point};
use crate::triangulate::Triangles;

const UNSEEN: u32 = u32::MAX;

/// Buffers reused from face to face.
#[derive(Default)]
pub(crate) struct Scratch {
    halves: Vec<Half>,
    boundary: Vec<Half>,
    seen: Vec<bool>,
    stack_slot: Vec<u32>,
    walk: Vec<u32>,
    stack: Vec<u32>,
}

/// Builds fragment `face` (its triangles are filled in later).
pub(crate) fn fragment(
    arrangement: &Arrangement,
    halves: &HalfEdges,
    faces: &Faces,
    face: u32,
    s: &mut Scratch,
) -> Fragment {
    let points = arrangement.vertices();
    let edges = arrangement.edges();
    if s.seen.len() < halves.len() {
        s.seen.resize(halves.len(), false);
    }
    if s.stack_slot.len() < points.len() {
        s.stack_slot.resize(points.len(), UNSEEN);
    }

    // All half-edges of the face, split into internal and boundary ones.
    s.halves.clear();
    for first in faces.cycles_of(face) {
        let mut g = first;
        loop {
            s.halves.push(g);
            g = halves.after(g);
            if g == first {
                break;
            }
        }
    }
    let mut cracks = Vec::new();
    let mut frame_contact = 0.0;
    s.boundary.clear();
    for &h in &s.halves {
        if faces.face_of[h.twin().index()] == face {
            if h.is_forward() {
                cracks.push([points[halves.from(h)], points[halves.to(h)]]);
            }
        } else {
            s.boundary.push(h);
            if edges[h.edge()].kind == EdgeKind::Frame {
                frame_contact += points[halves.from(h)].distance(points[halves.to(h)]);
            }
        }
    }

    // The common case, a face bounded by one simple cycle with nothing
    // inside: that cycle is the outer ring.
    if cracks.is_empty() && faces.inner.iter().all(|&(f, _)| f != face) {
        let simple = s
            .halves
            .iter()
            .all(|&h| std::mem::replace(&mut s.stack_slot[halves.from(h)], 0) == UNSEEN);
        for &h in &s.halves {
            s.stack_slot[halves.from(h)] = UNSEEN;
        }
        if simple {
            let outer: Vec<Point> = s.halves.iter().map(|&h| points[halves.from(h)]).collect();
            let area = ring_area(&outer);
            return Fragment {
                id: face,
                outer,
                holes: Vec::new(),
                cracks,
                area,
                frame_contact,
                loose: frame_contact == 0.0,
                triangles: Triangles::default(),
            };
        }
    }

    // Walk the boundary with the internal cracks removed: at each vertex
    // turn clockwise past them to the next boundary half-edge of the face.
    let on_boundary =
        |g: Half| faces.face_of[g.index()] == face && faces.face_of[g.twin().index()] != face;
    let mut outer: Vec<Point> = Vec::new();
    let mut holes: Vec<Vec<Point>> = Vec::new();
    let mut emit = |ring: Vec<Point>| {
        let area = ring_area(&ring);
        if area > 0.0 && (outer.is_empty() || area > ring_area(&outer)) {
            let previous = std::mem::replace(&mut outer, ring);
            if !previous.is_empty() {
                holes.push(previous);
            }
        } else if area != 0.0 {
            holes.push(ring);
        }
    };
    for i in 0..s.boundary.len() {
        let start = s.boundary[i];
        if s.seen[start.index()] {
            continue;
        }
        s.walk.clear();
        let mut g = start;
        loop {
            s.seen[g.index()] = true;
            s.walk.push(halves.from(g) as u32);
            let mut c = halves.clockwise(g.twin());
            while !on_boundary(c) {
                c = halves.clockwise(c);
            }
            g = c;
            if g == start {
                break;
            }
        }
        // Split the walk at repeated vertices into simple rings.
        s.stack.clear();
        for &v in &s.walk {
            let slot = s.stack_slot[v as usize];
            if slot == UNSEEN {
                s.stack_slot[v as usize] = s.stack.len() as u32;
                s.stack.push(v);
            } else {
                let ring: Vec<Point> = s.stack[slot as usize..]
                    .iter()
                    .map(|&w| points[w as usize])
                    .collect();
                for &w in &s.stack[slot as usize + 1..] {
                    s.stack_slot[w as usize] = UNSEEN;
                }
                s.stack.truncate(slot as usize + 1);
                emit(ring);
            }
        }
        let ring: Vec<Point> = s.stack.iter().map(|&w| points[w as usize]).collect();
        for &w in &s.stack {
            s.stack_slot[w as usize] = UNSEEN;
        }
        emit(ring);
    }
    for &h in &s.boundary {
        s.seen[h.index()] = false;
    }

    let area = ring_area(&outer) + holes.iter().map(|h| ring_area(h)).sum::<f64>();
    Fragment {
        id: face,
        outer,
        holes,
        cracks,
        area,
        frame_contact,
        loose: frame_contact == 0.0,
        triangles: Triangles::default(),
    }
}
