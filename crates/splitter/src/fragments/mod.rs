//! Fragments: every face of the pane as cut by the cracks.
//!
//! Built from the arrangement in three passes:
//! 1. [`halfedges`]: angle-sorted half-edges and their `next` links;
//! 2. [`faces`]: boundary cycles grouped into faces (holes and floating
//!    crack trees assigned to the face that contains them);
//! 3. [`rings`]: per face, the cracks with the face on both sides are set
//!    aside as its internal cracks, and the rest of its boundary is walked
//!    again into simple rings: one outer (counter-clockwise), holes
//!    (clockwise).

mod faces;
mod halfedges;
mod rings;
mod validate;

pub(crate) use validate::validate;

use crate::arrangement::Arrangement;
use crate::geometry::{Point, Segment};
use crate::triangulate::Triangles;

/// One piece of the pane: a face of the crack arrangement.
#[derive(Clone, Debug, PartialEq)]
pub struct Fragment {
    /// Identifier, unique within its fracture.
    pub id: u32,
    /// Outer ring, counter-clockwise, not closed (last ≠ first), metres.
    pub outer: Vec<Point>,
    /// Holes, each a clockwise ring, not closed, metres.
    pub holes: Vec<Vec<Point>>,
    /// Cracks inside the fragment that do not cut it apart: dead ends, and
    /// bridges between its holes or between a hole and its outline.
    pub cracks: Vec<Segment>,
    /// Area, square metres (outer minus holes).
    pub area: f64,
    /// Length of its outline that lies on the frame, metres.
    pub frame_contact: f64,
    /// True when the frame does not hold it: it falls out of the pane (see
    /// [`crate::is_held`]; a fragment off the frame is always loose).
    pub loose: bool,
    /// Triangles covering the fragment.
    pub triangles: Triangles,
}

/// A face's identity across rebuilds: the lowest half-edge of its outer
/// cycle. Splitting an edge keeps its index on the first half and gives
/// the second a new, higher one, so a face that no new crack entered keeps
/// its key.
pub(crate) type FaceKey = u32;

/// Every face of an arrangement: its fragment and its key, side by side,
/// in key order.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Faces {
    /// The key of each face.
    pub keys: Vec<FaceKey>,
    /// The fragment of each face.
    pub fragments: Vec<Fragment>,
}

/// Builds every fragment of `arrangement` (triangles not yet filled; `id`
/// is the face's index, `loose` means "off the frame") and its key.
pub(crate) fn build(arrangement: &Arrangement) -> Faces {
    let halves = halfedges::HalfEdges::new(arrangement);
    let faces = faces::Faces::new(arrangement, &halves);
    let mut scratch = rings::Scratch::default();
    let (keys, fragments) = (0..faces.count() as u32)
        .map(|face| {
            let fragment = rings::fragment(arrangement, &halves, &faces, face, &mut scratch);
            (faces.outer[face as usize].index() as FaceKey, fragment)
        })
        .unzip();
    Faces { keys, fragments }
}
