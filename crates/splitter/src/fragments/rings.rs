//! One face's outline: internal cracks set aside, the rest walked into
//! simple rings.

use super::faces::Faces;
use super::halfedges::{twin, Half, HalfEdges};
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
            g = halves.next[g as usize];
            if g == first {
                break;
            }
        }
    }
    let mut cracks = Vec::new();
    let mut frame_contact = 0.0;
    s.boundary.clear();
    for &h in &s.halves {
        if faces.face_of[twin(h) as usize] == face {
            if h & 1 == 0 {
                let a = points[halves.origin[h as usize] as usize];
                let b = points[halves.origin[twin(h) as usize] as usize];
                cracks.push([a, b]);
            }
        } else {
            s.boundary.push(h);
            if edges[(h >> 1) as usize].kind == EdgeKind::Frame {
                let a = points[halves.origin[h as usize] as usize];
                let b = points[halves.origin[twin(h) as usize] as usize];
                frame_contact += a.distance(b);
            }
        }
    }

    // The common case, a face bounded by one simple cycle with nothing
    // inside: that cycle is the outer ring.
    if cracks.is_empty() && faces.inner.iter().all(|&(f, _)| f != face) {
        let simple = s.halves.iter().all(|&h| {
            let v = halves.origin[h as usize] as usize;
            std::mem::replace(&mut s.stack_slot[v], 0) == UNSEEN
        });
        for &h in &s.halves {
            s.stack_slot[halves.origin[h as usize] as usize] = UNSEEN;
        }
        if simple {
            let outer: Vec<Point> = s
                .halves
                .iter()
                .map(|&h| points[halves.origin[h as usize] as usize])
                .collect();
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
        |g: Half| faces.face_of[g as usize] == face && faces.face_of[twin(g) as usize] != face;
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
        if s.seen[start as usize] {
            continue;
        }
        s.walk.clear();
        let mut g = start;
        loop {
            s.seen[g as usize] = true;
            s.walk.push(halves.origin[g as usize]);
            let mut c = halves.clockwise(twin(g));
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
        s.seen[h as usize] = false;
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
