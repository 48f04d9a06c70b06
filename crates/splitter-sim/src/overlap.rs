//! How far the shards overlap each other and the room, measured from the
//! bodies' poses and the exact collider geometry (parry's contact query on
//! each pair, not the solver's contact list), and how deep any true shard
//! corner is under the floor.

use rapier3d::parry::bounding_volume::BoundingVolume;
use rapier3d::parry::query;
use rapier3d::prelude::{Collider, Pose};

use crate::room::BoxKind;
use crate::world::World;

/// The deepest overlaps in a [`World`] at one moment, metres (0 when
/// nothing overlaps).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Overlaps {
    /// Deepest overlap of two shards' colliders.
    pub shard: f64,
    /// Deepest true corner of a shard (its outline at both faces, not the
    /// collider drawn in by 0.2 mm) under the floor's top.
    pub floor: f64,
    /// Deepest overlap of a shard's collider with a wall, the ceiling or
    /// the window wall around the pane (the sill among it).
    pub wall: f64,
    /// Deepest overlap of a shard's collider with a frame bar.
    pub frame: f64,
    /// Deepest overlap of a shard's collider with the held glass.
    pub held: f64,
    /// The pair of bodies (indices) that overlap deepest, if any overlap.
    pub deepest_pair: Option<(usize, usize)>,
}

impl Overlaps {
    /// The largest of all of them but the floor's.
    pub fn worst_collider(&self) -> f64 {
        self.shard.max(self.wall).max(self.frame).max(self.held)
    }
}

/// How deep `a` at `pa` and `b` at `pb` overlap, metres (0 when they do
/// not).
fn depth(pa: &Pose, a: &Collider, pb: &Pose, b: &Collider) -> f64 {
    match query::contact(pa, a.shape(), pb, b.shape(), 0.0) {
        Ok(Some(c)) if c.dist < 0.0 => f64::from(-c.dist),
        _ => 0.0,
    }
}

impl World {
    /// The deepest overlaps now, from the poses and colliders.
    pub fn overlaps(&self) -> Overlaps {
        let physics = self.physics();
        let colliders = &physics.colliders;
        let shards: Vec<&Collider> = self
            .bodies()
            .iter()
            .map(|b| &colliders[b.collider])
            .collect();
        let mut boxes: Vec<&Collider> = self
            .room_colliders()
            .iter()
            .map(|&h| &colliders[h])
            .collect();
        // The bodies' poses: the floor guard may have moved a body since
        // its collider was last synced (its collider sits at its origin).
        let poses: Vec<Pose> = self
            .bodies()
            .iter()
            .map(|b| *physics.bodies[b.handle].position())
            .collect();
        let aabbs: Vec<_> = shards
            .iter()
            .zip(&poses)
            .map(|(c, p)| c.shape().compute_aabb(p))
            .collect();
        let mut out = Overlaps::default();
        // Shard pairs whose boxes meet, sorted by their lowest x.
        let mut order: Vec<usize> = (0..shards.len()).collect();
        order.sort_by(|&i, &j| aabbs[i].mins.x.total_cmp(&aabbs[j].mins.x));
        for (k, &i) in order.iter().enumerate() {
            for &j in &order[k + 1..] {
                if aabbs[j].mins.x > aabbs[i].maxs.x {
                    break;
                }
                if !aabbs[i].intersects(&aabbs[j]) {
                    continue;
                }
                let d = depth(&poses[i], shards[i], &poses[j], shards[j]);
                if d > out.shard {
                    out.shard = d;
                    out.deepest_pair = Some((i.min(j), i.max(j)));
                }
            }
        }
        let mut kinds: Vec<BoxKind> = self.room().boxes.iter().map(|b| b.kind).collect();
        // A shaped pane's frame and the wall around it.
        kinds.extend(self.fill_colliders().iter().map(|&(_, kind)| kind));
        boxes.extend(self.fill_colliders().iter().map(|&(h, _)| &colliders[h]));
        for (i, shard) in shards.iter().enumerate() {
            for (b, kind) in boxes.iter().zip(&kinds) {
                if !aabbs[i].intersects(&b.compute_aabb()) {
                    continue;
                }
                let d = depth(&poses[i], shard, b.position(), b);
                match kind {
                    BoxKind::Floor => {}
                    BoxKind::Frame => out.frame = out.frame.max(d),
                    BoxKind::Wall | BoxKind::Ceiling => out.wall = out.wall.max(d),
                }
            }
            if let Some(held) = self.held_collider() {
                let held = &colliders[held];
                out.held = out.held.max(depth(&poses[i], shard, held.position(), held));
            }
            let pose = &poses[i];
            let floor = self.room().inner_min[1];
            for &c in self.outline(i) {
                let y = f64::from(pose.transform_point(c).y);
                out.floor = out.floor.max(floor - y);
            }
        }
        out
    }
}
