//! A crack leaving the frame of a shaped pane must go into the glass.

use super::candidates::Near;
use super::{Arrangement, EdgeKind, VertexId};
use crate::geometry::{orient, Point};

impl Arrangement {
    /// True unless `from` (at `a`) lies on the frame and the segment
    /// `a → p` leaves it outwards or along it. Frame edges keep the glass on
    /// their left (counter-clockwise), so at `from` the glass is the
    /// wedge left of the frame edge coming in and of the one going out:
    /// both at a convex corner (or a straight point on an edge), either at
    /// a reflex one. Exact signs. Reads the edges at `from` from `near`
    /// (the candidates gathered along the segment, so it holds them).
    ///
    /// The rectangle does not need this: its segments are clipped to it.
    /// On an outline, a segment from the frame going out would otherwise
    /// cross the first frame edge beyond (or none).
    pub(super) fn points_inward(&self, from: VertexId, a: Point, p: Point, near: &[Near]) -> bool {
        let mut before = None;
        let mut after = None;
        for n in near {
            if n.edge.kind != EdgeKind::Frame {
                continue;
            }
            if n.edge.b == from {
                before = Some(n.u);
            } else if n.edge.a == from {
                after = Some(n.v);
            }
        }
        let (Some(before), Some(after)) = (before, after) else {
            return true; // Not on the frame.
        };
        let left_of_in = orient(before, a, p) > 0.0;
        let left_of_out = orient(a, after, p) > 0.0;
        if orient(before, a, after) >= 0.0 {
            left_of_in && left_of_out
        } else {
            left_of_in || left_of_out
        }
    }
}
