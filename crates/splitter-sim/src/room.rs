//! The room around the window: floor, ceiling, four walls, and an inner wall
//! across the room holding the framed pane. Every piece is an axis-aligned
//! box, so what the renderer draws is exactly what the shards hit. A shaped
//! pane's frame follows its outline and the wall closes in up to the frame:
//! both are convex prisms (see [`Room::fill`]).

use crate::fill::fill_parts;
use splitter::Pane;

/// Height of the pane's lower edge above the floor, metres.
pub const SILL_HEIGHT: f64 = 0.85;
/// Width of a frame bar in the pane's plane, metres.
pub const FRAME_WIDTH: f64 = 0.04;
/// Thickness of the ceiling and outer walls, metres. Thick, so that a
/// small shard that sinks into one on a hard hit is pushed back out on the
/// room's side rather than through (at 0.3 m, pieces of 1–3 g pushed at
/// 8–20 m/s ended outside; `tests/escape.rs`, ARCHITECTURE.md).
pub const WALL_THICKNESS: f64 = 1.0;
/// Thickness of the floor, metres (the floor guard keeps shards above it).
pub const FLOOR_THICKNESS: f64 = 0.3;
/// Thickness of the inner wall that holds the window, metres. Thin, like an
/// interior wall, so that the window's sill is a narrow ledge.
pub const WINDOW_WALL_THICKNESS: f64 = 0.08;
/// How far the frame bars stand out of the window wall on each side, metres.
const FRAME_PROUD: f64 = 0.01;
/// Half the depth of the frame bars and the fill along z, metres: they
/// span z = −`FRAME_HALF_DEPTH`..`FRAME_HALF_DEPTH`.
pub const FRAME_HALF_DEPTH: f64 = 0.5 * WINDOW_WALL_THICKNESS + FRAME_PROUD;

/// What a box of the room is, for the renderer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BoxKind {
    /// The floor (its top at y = 0).
    Floor = 0,
    /// The ceiling.
    Ceiling = 1,
    /// An outer wall or a part of the wall around the window.
    Wall = 2,
    /// A frame bar around the pane.
    Frame = 3,
}

/// One static axis-aligned box of the room, world frame, metres.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RoomBox {
    /// Centre, metres.
    pub center: [f64; 3],
    /// Half the size along x, y and z, metres (all positive).
    pub half_extents: [f64; 3],
    /// What it is.
    pub kind: BoxKind,
}

impl RoomBox {
    fn from_corners(min: [f64; 3], max: [f64; 3], kind: BoxKind) -> RoomBox {
        let center = [0, 1, 2].map(|i| 0.5 * (min[i] + max[i]));
        let half_extents = [0, 1, 2].map(|i| 0.5 * (max[i] - min[i]));
        RoomBox {
            center,
            half_extents,
            kind,
        }
    }

    /// The lowest corner, metres.
    pub fn min(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.center[i] - self.half_extents[i])
    }

    /// The highest corner, metres.
    pub fn max(&self) -> [f64; 3] {
        [0, 1, 2].map(|i| self.center[i] + self.half_extents[i])
    }
}

/// A closed box room sized for a pane, world frame (metres, y up, floor top
/// at y = 0). The window wall stands across the room at z = 0; the player's
/// side is z > 0 and shards pushed out of the pane fall towards z < 0.
///
/// ```
/// use splitter::Pane;
/// use splitter_sim::{BoxKind, Room};
/// let room = Room::for_pane(&Pane::default());
/// assert_eq!(room.pane_origin, [-0.7, 0.85, 0.0]);
/// assert!(room.boxes.iter().any(|b| b.kind == BoxKind::Floor));
/// assert!(room.inner_min[2] < -2.0 && room.inner_max[2] > 2.0);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Room {
    /// Where the pane frame's origin (the pane's lower-left corner, mid
    /// thickness) lies in the world, metres: world = pane + `pane_origin`.
    pub pane_origin: [f64; 3],
    /// Every static box: floor, ceiling, walls, the wall around the window,
    /// frame bars.
    pub boxes: Vec<RoomBox>,
    /// The lowest corner of the room's inside (the air), metres.
    pub inner_min: [f64; 3],
    /// The highest corner of the room's inside, metres.
    pub inner_max: [f64; 3],
    /// A shaped pane's frame and the wall around it: the window wall's
    /// rectangular opening (the bounding box grown by [`FRAME_WIDTH`]) minus
    /// the glass, as convex prisms. The frame is the band within
    /// [`FRAME_WIDTH`] of the outline (mitred at corners), as deep as the
    /// frame bars; the rest is wall, as deep as the wall. A shaped pane has
    /// no frame bars. Empty for a rectangular pane.
    pub fill: Vec<FillPrism>,
}

/// One static convex prism of a shaped pane's frame or of the wall around
/// it, standing across the window wall's plane.
#[derive(Clone, Debug, PartialEq)]
pub struct FillPrism {
    /// Its cross-section: a convex counter-clockwise ring of world x, y,
    /// metres.
    pub ring: Vec<[f64; 2]>,
    /// It spans z from −`half_depth` to +`half_depth`, metres
    /// ([`FRAME_HALF_DEPTH`] for the frame, half the window wall's
    /// thickness for the wall).
    pub half_depth: f64,
    /// [`BoxKind::Frame`] or [`BoxKind::Wall`].
    pub kind: BoxKind,
}

impl Room {
    /// The room for `pane`: the pane centred in x with its sill
    /// [`SILL_HEIGHT`] above the floor, at least 3 m of floor on the
    /// player's side and 2.5 m behind the window, 1 m beside it and 0.4 m
    /// above it; all of it grows with the pane. Meant for a valid pane
    /// ([`Pane::validate`]); never panics.
    pub fn for_pane(pane: &Pane) -> Room {
        let (w, h) = (pane.width, pane.height);
        let top = SILL_HEIGHT + h + FRAME_WIDTH;
        // Room to fly: a shard leaving the pane's top at 2 m/s falls
        // sqrt(2 top / g) seconds; `top` metres of floor covers that and
        // more for every valid pane.
        let front = f64::max(3.0, top + 1.0);
        let back = f64::max(2.5, top + 1.0);
        let side = f64::max(1.0, 0.5 * top);
        let ceiling = f64::max(2.6, top + 0.4);
        let inner_min = [-0.5 * w - FRAME_WIDTH - side, 0.0, -back];
        let inner_max = [0.5 * w + FRAME_WIDTH + side, ceiling, front];
        let pane_origin = [-0.5 * w, SILL_HEIGHT, 0.0];

        let mut boxes = shell(inner_min, inner_max);
        window(&mut boxes, pane, pane_origin, inner_min, inner_max);
        let fill = match pane.outline() {
            Some(outline) => fill_parts(outline, pane.width, pane.height, FRAME_WIDTH)
                .into_iter()
                .map(|(ring, kind)| FillPrism {
                    ring: ring
                        .iter()
                        .map(|p| [pane_origin[0] + p.x, pane_origin[1] + p.y])
                        .collect(),
                    half_depth: match kind {
                        BoxKind::Frame => FRAME_HALF_DEPTH,
                        _ => 0.5 * WINDOW_WALL_THICKNESS,
                    },
                    kind,
                })
                .collect(),
            None => Vec::new(),
        };
        Room {
            pane_origin,
            boxes,
            inner_min,
            inner_max,
            fill,
        }
    }
}

/// Floor, ceiling and four outer walls around the inside `lo`..`hi`.
fn shell(lo: [f64; 3], hi: [f64; 3]) -> Vec<RoomBox> {
    let t = WALL_THICKNESS;
    let (x0, x1, z0, z1) = (lo[0] - t, hi[0] + t, lo[2] - t, hi[2] + t);
    let f = FLOOR_THICKNESS;
    let b = RoomBox::from_corners;
    vec![
        b(
            [lo[0] - f, lo[1] - f, lo[2] - f],
            [hi[0] + f, lo[1], hi[2] + f],
            BoxKind::Floor,
        ),
        b([x0, hi[1], z0], [x1, hi[1] + t, z1], BoxKind::Ceiling),
        b([x0, lo[1], z0], [lo[0], hi[1], z1], BoxKind::Wall),
        b([hi[0], lo[1], z0], [x1, hi[1], z1], BoxKind::Wall),
        b([lo[0], lo[1], z0], [hi[0], hi[1], lo[2]], BoxKind::Wall),
        b([lo[0], lo[1], hi[2]], [hi[0], hi[1], z1], BoxKind::Wall),
    ]
}

/// The window wall at z = 0 with its opening and, for a rectangular pane,
/// the four frame bars that fill the opening around it (a shaped pane's
/// frame is in [`Room::fill`]).
fn window(boxes: &mut Vec<RoomBox>, pane: &Pane, origin: [f64; 3], lo: [f64; 3], hi: [f64; 3]) {
    let b = RoomBox::from_corners;
    let wz = 0.5 * WINDOW_WALL_THICKNESS;
    let fz = FRAME_HALF_DEPTH;
    // The pane's rectangle and the opening around it, world frame.
    let (px0, py0) = (origin[0], origin[1]);
    let (px1, py1) = (px0 + pane.width, py0 + pane.height);
    let f = FRAME_WIDTH;
    let (ox0, oy0, ox1, oy1) = (px0 - f, py0 - f, px1 + f, py1 + f);
    boxes.extend([
        b([lo[0], lo[1], -wz], [ox0, hi[1], wz], BoxKind::Wall),
        b([ox1, lo[1], -wz], [hi[0], hi[1], wz], BoxKind::Wall),
        b([ox0, lo[1], -wz], [ox1, oy0, wz], BoxKind::Wall),
        b([ox0, oy1, -wz], [ox1, hi[1], wz], BoxKind::Wall),
    ]);
    if pane.outline().is_some() {
        return;
    }
    boxes.extend([
        b([ox0, oy0, -fz], [px0, oy1, fz], BoxKind::Frame),
        b([px1, oy0, -fz], [ox1, oy1, fz], BoxKind::Frame),
        b([px0, oy0, -fz], [px1, py0, fz], BoxKind::Frame),
        b([px0, py1, -fz], [px1, oy1, fz], BoxKind::Frame),
    ]);
}

#[cfg(test)]
mod tests {
    use super::*;

    fn overlap(a: &RoomBox, b: &RoomBox) -> bool {
        let (a0, a1, b0, b1) = (a.min(), a.max(), b.min(), b.max());
        (0..3).all(|i| a0[i] < b1[i] - 1e-12 && b0[i] < a1[i] - 1e-12)
    }

    #[test]
    fn boxes_are_positive_and_do_not_overlap_for_every_pane_size() {
        for (w, h) in [
            (0.01, 0.01),
            (1.4, 1.4),
            (0.3, 2.0),
            (100.0, 1.0),
            (100.0, 100.0),
        ] {
            let room = Room::for_pane(&Pane::new(w, h, 0.006));
            assert_eq!(room.boxes.len(), 14);
            for (i, a) in room.boxes.iter().enumerate() {
                assert!(a.half_extents.iter().all(|&e| e > 0.0), "{w}x{h}: {a:?}");
                for b in &room.boxes[i + 1..] {
                    assert!(!overlap(a, b), "{w}x{h}: {a:?} overlaps {b:?}");
                }
            }
            // The pane lies inside the room, its sill in range.
            let o = room.pane_origin;
            assert!(o[0] > room.inner_min[0] && o[0] + w < room.inner_max[0]);
            assert!(o[1] + h < room.inner_max[1]);
            assert!((0.8..=0.9).contains(&o[1]));
            assert!(room.inner_min[2] <= -2.5 && room.inner_max[2] >= 3.0);
        }
    }

    #[test]
    fn frame_bars_touch_the_pane_edges() {
        let pane = Pane::default();
        let room = Room::for_pane(&pane);
        let frames: Vec<_> = room
            .boxes
            .iter()
            .filter(|b| b.kind == BoxKind::Frame)
            .collect();
        assert_eq!(frames.len(), 4);
        let o = room.pane_origin;
        let touching = |x: f64, y: f64| {
            frames.iter().any(|b| {
                let (lo, hi) = (b.min(), b.max());
                x >= lo[0] - 1e-12 && x <= hi[0] + 1e-12 && y >= lo[1] - 1e-12 && y <= hi[1] + 1e-12
            })
        };
        for (x, y) in [(0.7, 0.0), (0.7, 1.4), (0.0, 0.7), (1.4, 0.7)] {
            assert!(touching(o[0] + x, o[1] + y), "edge point ({x}, {y})");
        }
        assert!(!touching(o[0] + 0.7, o[1] + 0.7));
    }
}
