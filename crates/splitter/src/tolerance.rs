//! Every multiple of the arrangement's length tolerance, with its reason.
//!
//! The tolerance itself is [`crate::RELATIVE_TOLERANCE`] × the pane's
//! diagonal (0.2 µm on the default pane): points closer than one tolerance
//! are one point. Everything below is counted in tolerances.

/// A vertex keeps at least this far from every edge it is not on (the
/// "well separated" claim, [`crate::Arrangement::is_well_separated`]):
/// half, so that rounding to the triangulator's grid (steps of one
/// [`GRID_STEPS`]th of the tolerance) cannot put a vertex on or across an
/// edge.
pub(crate) const SEPARATION: f64 = 0.5;

/// Near enough to be the same place after one snap: a point moved by up
/// to one tolerance onto what it hit, and one to spare. The checks after a
/// hit look this far around its end; a strike this near a piece lands on
/// it; a Voronoi corner this near the frame is moved onto it; a cut or a
/// crack ending this near its aim reached it.
pub(crate) const CLOSE: f64 = 2.0;

/// How far from a new segment candidates are gathered: a hit may move the
/// segment's end by one tolerance, and the checks after it look
/// [`CLOSE`] around that end.
pub(crate) const CANDIDATE_REACH: f64 = 3.0;

/// How far a crowded split point may move to a vertex instead.
pub(crate) const SNAP_REACH: f64 = 8.0;

/// How far from the line a segment was aimed along the end it gets may
/// lie: a split point moved by up to the tolerance onto the edge it ends
/// beside, then snapped to a vertex up to [`SNAP_REACH`] away, and a
/// little to spare. A vertex farther than this from the line is never
/// within [`SEPARATION`] of the new edge.
pub(crate) const FAN_REACH: f64 = SNAP_REACH + 2.0;

/// How near the line of an edge at a segment's start the aimed end may
/// lie before the fan check suspects it: [`SEPARATION`], and a little for
/// rounding.
pub(crate) const FAN_END: f64 = 0.51;

/// The least gap between the vertices a radial gets at its ring distances
/// (and between the last and the radial's end): more than twice
/// [`CLOSE`], so that no two of them are one point for any check.
pub(crate) const RING_GAP: f64 = 4.0;

/// Steps of the triangulator's integer grid per tolerance: fine enough
/// that well-separated vertices stay apart and off the edges when rounded
/// (a step below a sixth of the tolerance).
pub(crate) const GRID_STEPS: f64 = 8.0;
