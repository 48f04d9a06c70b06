//! A tempered pane's dice as seen from the [`World`]: how many there are,
//! the clusters they fall in, and where each die is (see
//! [`crate::clusters`] for how they fall).

use crate::clusters::pane_pose;
use crate::world::{Motion, World};

impl World {
    /// How many dice of a tempered pane are falling (or lying): every
    /// piece of a tempered pane that fell ([`World::drop_fallen`],
    /// [`World::knock_out`], [`World::struck`]) is a die in a cluster,
    /// not one of [`World::bodies`].
    pub fn dice_count(&self) -> usize {
        self.dice.count()
    }

    /// How many cluster bodies the dice are in now.
    pub fn cluster_count(&self) -> usize {
        self.dice.cluster_count()
    }

    /// How many dice each cluster body holds, in body order.
    pub fn cluster_sizes(&self) -> Vec<usize> {
        self.dice.cluster_sizes().collect()
    }

    /// How many clusters broke on an impact so far.
    pub fn cluster_breaks(&self) -> usize {
        self.dice.breaks()
    }

    /// How many cluster bodies are at rest: asleep, or still long enough
    /// to have joined the heap as fixed bodies (see `clusters.rs`).
    pub fn clusters_sleeping(&self) -> usize {
        let bodies = &self.physics().bodies;
        self.dice
            .handles()
            .filter(|&h| bodies[h].is_sleeping() || bodies[h].is_fixed())
            .count()
    }

    /// The fragment id of die `index` (in the order the dice fell); `None`
    /// out of range.
    pub fn die_fragment_id(&self, index: usize) -> Option<u32> {
        Some(self.dice.die(index)?.0)
    }

    /// Where die `index` is and how its cluster moves, world frame (the
    /// die's local frame is the pane frame, as a shard's); `None` out of
    /// range.
    pub fn die_motion(&self, index: usize) -> Option<Motion> {
        let (_, handle, origin) = self.dice.die(index)?;
        let rb = &self.physics().bodies[handle];
        let pose = pane_pose(rb.position(), origin);
        Some(Motion {
            translation: pose.translation.to_array(),
            rotation: pose.rotation.to_array(),
            linvel: rb.linvel().to_array(),
            angvel: rb.angvel().to_array(),
            sleeping: rb.is_sleeping() || rb.is_fixed(),
        })
    }

    /// Writes 7 floats per die, in die order, into `out` (cleared first):
    /// `tx, ty, tz, qx, qy, qz, qw`, mapping the die's pane-frame
    /// coordinates (metres) to the world, as [`World::transforms_into`].
    pub fn dice_transforms_into(&self, out: &mut Vec<f32>) {
        out.clear();
        out.reserve(7 * self.dice.count());
        let bodies = &self.physics().bodies;
        for i in 0..self.dice.count() {
            let Some((_, handle, origin)) = self.dice.die(i) else {
                continue;
            };
            let pose = pane_pose(bodies[handle].position(), origin);
            out.extend_from_slice(&pose.translation.to_array());
            out.extend_from_slice(&pose.rotation.to_array());
        }
    }

    /// The lowest and highest world corner of die `index`'s true solid
    /// (its outline at both faces), metres; `None` out of range.
    pub fn die_extent(&self, index: usize) -> Option<([f64; 3], [f64; 3])> {
        let motion = self.die_motion(index)?;
        let h = 0.5 * self.dice.thickness();
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for p in self.dice.ring(index) {
            for z in [-h, h] {
                let w = motion.apply([p.x, p.y, z]);
                for k in 0..3 {
                    lo[k] = lo[k].min(w[k]);
                    hi[k] = hi[k].max(w[k]);
                }
            }
        }
        Some((lo, hi))
    }
}
