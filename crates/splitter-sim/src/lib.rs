//! Splitter's shards as rigid bodies in a rapier3d room.
//!
//! A [`Room`] sized for the pane (floor, ceiling, walls, and a wall across
//! it holding the framed window), and a [`World`] that simulates it: the
//! glass still held by the frame is one fixed body, rebuilt after each
//! strike ([`World::sync`]); the pieces the engine has knocked out of the
//! pane ([`splitter::Fracture::fallen`]) become falling shards
//! ([`World::drop_fallen`]: only those, e.g. the one loose piece a strike
//! hit; [`World::knock_out`]: every loose piece) stepped at a fixed 1/60 s
//! ([`World::step`]).
//!
//! Frames: the pane frame (metres, x right and y up from the pane's
//! lower-left corner, z through the thickness, +z towards the player) maps
//! into the world frame (metres, y up, floor top at y = 0) by the pure
//! translation [`Room::pane_origin`]. A shard's [`Motion`] and
//! [`World::transforms_into`] map the pane frame, so an unmoved shard has
//! the identity rotation and translation `pane_origin` (to f32 rounding:
//! inside rapier, a body's own origin is its centre of mass, so that its
//! sleep and contact-recycling tests see the shard's own motion).
//!
//! Instead of the room, a [`World`] can be made of the user's own static
//! [`Environment`] (boxes at any rotation, planes, triangle meshes, the
//! gravity) with the pane at any [`PanePose`]
//! ([`World::in_environment`]): the pane frame then maps into the world
//! by that pose, rotation included, and so do the shards' starting poses
//! and the projectile's push.
//!
//! Deterministic per platform: the same calls give bit-identical transforms
//! (rapier's `enhanced-determinism`; no clock, threads or randomness).
#![warn(missing_docs)]

mod clusters;
mod dice;
mod environment;
mod fill;
mod floor;
mod mass;
mod material;
mod overlap;
mod push;
mod room;
mod settings;
mod shape;
mod world;

pub use environment::{
    Environment, EnvironmentError, PanePose, Plane, StaticBox, TriangleMesh, MAX_COORDINATE,
};
pub use material::{
    GLASS_DENSITY, GLASS_FRICTION, GLASS_RESTITUTION, MAX_SPIN, ROOM_FRICTION, ROOM_RESTITUTION,
    TIME_STEP,
};
pub use overlap::Overlaps;
pub use room::{
    BoxKind, FillPrism, Room, RoomBox, FLOOR_THICKNESS, FRAME_HALF_DEPTH, FRAME_WIDTH, SILL_HEIGHT,
    WALL_THICKNESS, WINDOW_WALL_THICKNESS,
};
pub use settings::{Release, Settings};
pub use world::{Body, Motion, World};
