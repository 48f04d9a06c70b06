//! Splitter: real-time glass fracture.
//!
//! A strike on a glass pane goes through the break decision (Weibull
//! strength, weaker towards the frame), a crack plan (radial cracks, rings),
//! crack growth (straight radials, the spider web of rings, wandering bending
//! cracks that split at air bubbles), a planar [`Arrangement`] that owns all
//! crack geometry, and finally [`Fragment`]s: every piece of the pane with
//! its outline, holes, dead-end cracks, area, whether it is loose, and its
//! triangles.
//!
//! ```
//! use splitter::{Fracture, Model, Pane, Strike};
//! let pane = Pane::default();
//! let strike = Strike::new(pane.center(), 20.0, 1);
//! let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
//! let total: f64 = fracture.fragments().iter().map(|f| f.area).sum();
//! assert!((total - pane.area()).abs() < 1e-9);
//! fracture.validate().unwrap();
//! ```
#![warn(missing_docs)]

mod arrangement;
mod dicing;
mod error;
pub mod export;
mod fracture;
mod fragments;
mod frame_box;
mod geometry;
mod glass;
mod growth;
mod invalid;
mod model;
mod outline;
mod pane;
mod punch;
mod rng;
pub mod solid;
mod tolerance;
mod triangulate;

pub use arrangement::{
    Arrangement, BroadPhase, Edge, EdgeId, EdgeKind, Formation, Front, Step, VertexId,
    RELATIVE_TOLERANCE,
};
pub use error::Error;
pub use fracture::{Fracture, Hit, StrikeOutcome};
pub use fragments::Fragment;
pub use geometry::{orient, ring_area, segments_cross, Point, Segment};
pub use glass::Glass;
pub use invalid::Invalid;
pub use model::{
    break_limit, is_held, required_contact, strength_left, BreakDecision, CrackPlan, Model,
    RadialPlan,
};
pub use outline::{Outline, OutlineError, Shape, CHORD_ERROR, MAX_OUTLINE_VERTICES};
pub use pane::{
    Pane, Strike, MAX_ASPECT_RATIO, MAX_PANE_SIDE, MAX_THICKNESS, MAX_VELOCITY, MIN_PANE_SIDE,
    MIN_THICKNESS,
};
pub use rng::Random;
pub use solid::{convex_parts, MassProperties, Shard, ShardMesh, GLASS_DENSITY};
pub use triangulate::{Triangles, COVERAGE_TOLERANCE};
