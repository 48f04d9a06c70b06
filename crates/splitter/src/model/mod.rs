//! The fracture model: its parameters, the break decision and the crack plan.

mod params;
mod plan;
pub(crate) mod strength;

pub use params::Model;
pub use plan::{CrackPlan, RadialPlan};
pub use strength::{break_limit, BreakDecision};
