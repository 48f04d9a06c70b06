//! Physical constants of the glass and the room.

/// Density of float glass, kg/m³.
pub const GLASS_DENSITY: f64 = 2500.0;
/// Friction coefficient of glass (against glass or the room; rapier
/// averages the two sides).
pub const GLASS_FRICTION: f64 = 0.6;
/// Restitution of glass: it bounces a little.
pub const GLASS_RESTITUTION: f64 = 0.2;
/// Friction coefficient of the floor, walls and frame.
pub const ROOM_FRICTION: f64 = 0.7;
/// Restitution of the floor, walls and frame.
pub const ROOM_RESTITUTION: f64 = 0.1;
/// The fixed time step, seconds.
pub const TIME_STEP: f64 = 1.0 / 60.0;
/// Largest spin given to a knocked-out shard about each of the pane's
/// in-plane axes, rad/s (none about its normal).
pub const MAX_SPIN: f64 = 1.5;
