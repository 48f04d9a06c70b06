//! Shards: each fragment as a solid slab of glass.
//!
//! A fragment's triangles become the front (z = +t/2) and back (z = −t/2)
//! faces; every boundary edge, holes included, becomes a rectangular side
//! wall. Coordinates are in the pane frame: x right and y up from the pane's
//! lower-left corner, z through the thickness, +z towards the front.

mod buffers;
mod convex;
mod convex_buffers;
mod mass;
mod mesh;
#[cfg(test)]
mod reference_fractures;

pub use buffers::ShardBuffers;
pub use convex::convex_parts;
pub use convex_buffers::ConvexParts;
pub use mass::MassProperties;
pub use mesh::ShardMesh;

use crate::fragments::Fragment;
use crate::pane::Pane;

/// Density of soda-lime float glass, kg/m³.
pub const GLASS_DENSITY: f64 = 2500.0;

/// One fragment as a solid: its render mesh and its mass properties.
#[derive(Clone, Debug, PartialEq)]
pub struct Shard {
    /// The fragment's id.
    pub id: u32,
    /// True when the fragment is loose (it falls out of the frame).
    pub loose: bool,
    /// The fragment's area, square metres.
    pub area: f64,
    /// The closed surface of the slab.
    pub mesh: ShardMesh,
    /// Mass, centre of mass and inertia at [`GLASS_DENSITY`].
    pub mass: MassProperties,
}

impl Shard {
    /// The solid of `fragment`, extruded to the thickness of `pane`.
    pub fn of(fragment: &Fragment, pane: &Pane) -> Shard {
        Shard {
            id: fragment.id,
            loose: fragment.loose,
            area: fragment.area,
            mesh: ShardMesh::extrude(fragment, pane),
            mass: mass_of(fragment, pane),
        }
    }

    /// The convex parts of `fragment` (see [`convex_parts`]): what a
    /// collider made of convex pieces extrudes through the thickness.
    pub fn convex_parts(fragment: &Fragment) -> Vec<Vec<crate::geometry::Point>> {
        convex_parts(&fragment.triangles)
    }
}

/// The mass properties of `fragment` as a slab of `pane`'s thickness.
fn mass_of(fragment: &Fragment, pane: &Pane) -> MassProperties {
    MassProperties::of_slab(&fragment.triangles, pane.thickness, GLASS_DENSITY)
}
