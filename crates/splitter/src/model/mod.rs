//! The fracture model: its parameters, the break decision and the crack plan.

pub(crate) mod attachment;
mod params;
mod plan;
pub(crate) mod strength;

pub use attachment::{is_held, required_contact};
pub use params::Model;
pub use plan::{CrackPlan, RadialPlan};
pub use strength::{break_limit, strength_left, BreakDecision};
