//! The convex parts of many shards, flat: what a compound collider of
//! convex prisms needs, read out with the rest of a `ShardBuffers`.

use splitter::{convex_parts, Fragment};

/// Each shard's convex parts ([`splitter::convex_parts`] of its
/// triangles), shard after shard, part after part: counter-clockwise rings
/// of corners in the pane's plane (x y, metres), each to be extruded
/// through the thickness (z from −t/2 to +t/2).
///
/// Part `j`'s corners are points `point_offsets[j] .. point_offsets[j + 1]`
/// (in points: two floats each); shard `i`'s parts are
/// `part_offsets[i] .. part_offsets[i + 1]`.
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexParts {
    /// x y per corner, metres (pane frame).
    pub points: Vec<f32>,
    /// Part `j`'s first corner; one more entry than parts, starting at 0.
    pub point_offsets: Vec<u32>,
    /// Shard `i`'s first part; one more entry than shards, starting at 0.
    pub part_offsets: Vec<u32>,
}

impl ConvexParts {
    /// The parts of each of `fragments`, in their order.
    pub fn of(fragments: &[Fragment]) -> ConvexParts {
        let mut parts = ConvexParts {
            points: Vec::new(),
            point_offsets: vec![0],
            part_offsets: Vec::with_capacity(fragments.len() + 1),
        };
        parts.part_offsets.push(0);
        for fragment in fragments {
            for part in convex_parts(&fragment.triangles) {
                for p in &part {
                    parts.points.extend_from_slice(&[p.x as f32, p.y as f32]);
                }
                parts.point_offsets.push((parts.points.len() / 2) as u32);
            }
            parts
                .part_offsets
                .push((parts.point_offsets.len() - 1) as u32);
        }
        parts
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::{Fracture, Glass, Model, Pane, Point, Shard, Strike};

    #[test]
    fn flat_parts_are_each_shards_convex_parts_in_order() {
        let pane = Pane::new(1.0, 1.2, 0.0068).with_glass(Glass::Laminated);
        let strike = Strike::new(Point::new(0.5, 0.6), 45.0, 40);
        let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        let fragments = fracture.fragments();
        let flat = ConvexParts::of(fragments);
        assert_eq!(flat.part_offsets.len(), fragments.len() + 1);
        let mut several = false;
        for (i, fragment) in fragments.iter().enumerate() {
            let own = Shard::convex_parts(fragment);
            let (p0, p1) = (
                flat.part_offsets[i] as usize,
                flat.part_offsets[i + 1] as usize,
            );
            assert_eq!(p1 - p0, own.len());
            several |= own.len() > 1;
            for (j, part) in (p0..p1).zip(&own) {
                let (c0, c1) = (
                    flat.point_offsets[j] as usize,
                    flat.point_offsets[j + 1] as usize,
                );
                let corners: Vec<[f32; 2]> = flat.points[2 * c0..2 * c1]
                    .chunks_exact(2)
                    .map(|c| [c[0], c[1]])
                    .collect();
                let expected: Vec<[f32; 2]> =
                    part.iter().map(|p| [p.x as f32, p.y as f32]).collect();
                assert_eq!(corners, expected);
            }
        }
        assert!(several, "no shard has more than one convex part");
        assert_eq!(
            *flat.point_offsets.last().unwrap() as usize,
            flat.points.len() / 2
        );
    }
}
