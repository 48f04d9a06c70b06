//! Why an outline was refused.

use core::fmt;

/// What is wrong with a pane outline. Vertices and edges are numbered as
/// given (from 0; edge `i` runs from vertex `i` to vertex `i + 1`, the
/// last one back to vertex 0), after consecutive duplicates were merged.
#[derive(Clone, Debug, PartialEq)]
pub enum OutlineError {
    /// Fewer than 3 distinct vertices.
    TooFewVertices {
        /// How many were left.
        count: usize,
    },
    /// More than [`super::MAX_OUTLINE_VERTICES`].
    TooManyVertices {
        /// How many were given.
        count: usize,
    },
    /// A coordinate was NaN or infinite (or so far from the others that
    /// their distance is not a finite number).
    NotFinite {
        /// The vertex's index.
        vertex: usize,
    },
    /// The outline encloses no area (all vertices on one line).
    ZeroArea,
    /// Two edges cross, touch or overlap.
    SelfIntersecting {
        /// The lower edge index.
        first: usize,
        /// The higher edge index.
        second: usize,
    },
    /// A vertex lies closer than the tolerance to another vertex or to an
    /// edge it is not on.
    TooClose {
        /// The vertex's index.
        vertex: usize,
        /// The edge it nearly touches (for two close vertices: the edge
        /// that starts at the other one).
        edge: usize,
        /// Their distance, metres.
        distance: f64,
        /// The tolerance, metres.
        tolerance: f64,
    },
}

impl fmt::Display for OutlineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            OutlineError::TooFewVertices { count } => write!(
                f,
                "the outline has {count} distinct vertices; it needs at least 3"
            ),
            OutlineError::TooManyVertices { count } => write!(
                f,
                "the outline has {count} vertices; at most {} are allowed",
                super::MAX_OUTLINE_VERTICES
            ),
            OutlineError::NotFinite { vertex } => write!(
                f,
                "outline vertex {vertex} has a coordinate that is not a finite number (or lies too far from the others to measure)"
            ),
            OutlineError::ZeroArea => write!(f, "the outline encloses no area"),
            OutlineError::SelfIntersecting { first, second } => write!(
                f,
                "the outline intersects itself: edge {first} (from vertex {first}) and edge {second} (from vertex {second}) cross or touch"
            ),
            OutlineError::TooClose {
                vertex,
                edge,
                distance,
                tolerance,
            } => write!(
                f,
                "outline vertex {vertex} is {distance} m from edge {edge} (from vertex {edge}), closer than the tolerance of {tolerance} m"
            ),
        }
    }
}
