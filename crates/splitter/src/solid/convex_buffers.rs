//! The convex parts of many shards in flat arrays: what a compound
//! collider of convex prisms needs, built alongside a [`super::ShardBuffers`]
//! (the bulk layout of `docs/bulk-shards.md`).

use super::convex_parts;
use crate::fragments::Fragment;
use crate::geometry::{orient, Point};

/// Each shard's convex parts, shard after shard, part after part:
/// counter-clockwise rings of corners in the pane's plane (x y, metres,
/// pane frame), each to be extruded through the thickness (z from −t/2 to
/// +t/2). A shard whose face is convex already (no holes, and every corner
/// turning left or going straight on, decided exactly; most shards: every
/// die of tempered glass) is one part, its outline; any other has
/// [`convex_parts`] of its triangles (Hertel–Mehlhorn).
///
/// Part `j`'s corners are points `point_offsets[j] .. point_offsets[j + 1]`
/// (in points: two floats each); shard `i`'s parts are
/// `part_offsets[i] .. part_offsets[i + 1]`.
///
/// ```
/// use splitter::{Fracture, Model, Pane, Strike, solid::{ConvexParts, ShardBuffers}};
/// let pane = Pane::default();
/// let fracture = Fracture::of(&pane, &Strike::new(pane.center(), 25.0, 7), &Model::splitter_2004())?;
/// let (bulk, parts) = ShardBuffers::with_convex_parts(fracture.fragments(), &pane);
/// assert_eq!(bulk, ShardBuffers::of(fracture.fragments(), &pane));
/// assert_eq!(parts, ConvexParts::of(fracture.fragments()));
/// assert_eq!(parts.len(), bulk.len());
/// assert!(parts.part_count() >= parts.len());
/// # Ok::<(), splitter::Error>(())
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct ConvexParts {
    /// x y per corner, metres (pane frame).
    pub points: Vec<f32>,
    /// Part `j`'s first corner; one more entry than parts, starting at 0.
    pub point_offsets: Vec<u32>,
    /// Shard `i`'s first part; one more entry than shards, starting at 0.
    pub part_offsets: Vec<u32>,
}

impl Default for ConvexParts {
    fn default() -> Self {
        ConvexParts {
            points: Vec::new(),
            point_offsets: vec![0],
            part_offsets: vec![0],
        }
    }
}

impl ConvexParts {
    /// The parts of each of `fragments`, in their order.
    pub fn of(fragments: &[Fragment]) -> ConvexParts {
        let mut parts = ConvexParts::default();
        parts.part_offsets.reserve(fragments.len());
        for fragment in fragments {
            parts.push(fragment);
        }
        parts
    }

    /// Appends the parts of `fragment`, one more shard. Counts are kept in
    /// `u32`, as the other offsets of the bulk form.
    pub fn push(&mut self, fragment: &Fragment) {
        if let Some(outline) = convex_outline(fragment) {
            self.push_part(outline);
        } else {
            for part in convex_parts(&fragment.triangles) {
                self.push_part(&part);
            }
        }
        self.part_offsets.push(self.part_count() as u32);
    }

    /// Number of shards.
    pub fn len(&self) -> usize {
        self.part_offsets.len() - 1
    }

    /// True when there are no shards.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// Number of parts, of all shards.
    pub fn part_count(&self) -> usize {
        self.point_offsets.len() - 1
    }

    /// Appends one part.
    fn push_part(&mut self, corners: &[Point]) {
        for p in corners {
            self.points.extend_from_slice(&[p.x as f32, p.y as f32]);
        }
        self.point_offsets.push((self.points.len() / 2) as u32);
    }
}

/// The fragment's outline when its face is one convex part: no holes, and
/// every corner of the outline turns left or goes straight on (exactly,
/// by [`orient`]), some turning left. Outlines are simple and
/// counter-clockwise, so such an outline is a convex polygon.
fn convex_outline(fragment: &Fragment) -> Option<&[Point]> {
    let ring = &fragment.outer;
    let n = ring.len();
    if !fragment.holes.is_empty() || n < 3 {
        return None;
    }
    let mut turns_left = false;
    for i in 0..n {
        let (a, b, c) = (ring[i], ring[(i + 1) % n], ring[(i + 2) % n]);
        let turn = orient(a, b, c);
        // Straight on, not back: b between a and c.
        let ahead = (b.x - a.x) * (c.x - b.x) + (b.y - a.y) * (c.y - b.y) > 0.0;
        if turn < 0.0 || (turn == 0.0 && !ahead) {
            return None;
        }
        turns_left |= turn > 0.0;
    }
    turns_left.then_some(ring.as_slice())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{Fracture, Glass, Model, Pane, Shard, Strike, Triangles};

    #[test]
    fn flat_parts_are_the_outline_of_convex_shards_and_the_convex_parts_of_the_others() {
        let pane = Pane::new(1.0, 1.2, 0.0068).with_glass(Glass::Laminated);
        let strike = Strike::new(Point::new(0.5, 0.6), 45.0, 40);
        let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        let fragments = fracture.fragments();
        let flat = ConvexParts::of(fragments);
        assert_eq!(flat.part_offsets.len(), fragments.len() + 1);
        assert_eq!(flat.len(), fragments.len());
        let (mut several, mut outlines) = (false, 0);
        for (i, fragment) in fragments.iter().enumerate() {
            let own = match convex_outline(fragment) {
                Some(outline) => {
                    outlines += 1;
                    vec![outline.to_vec()]
                }
                None => Shard::convex_parts(fragment),
            };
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
        assert!(outlines > 0, "no shard is convex");
        assert_eq!(
            *flat.point_offsets.last().unwrap() as usize,
            flat.points.len() / 2
        );
        assert_eq!(ConvexParts::of(&[]), ConvexParts::default());
        assert!(ConvexParts::default().is_empty());
    }

    #[test]
    fn convex_outlines_are_told_from_the_others_exactly() {
        let ring = |points: &[(f64, f64)]| Fragment {
            id: 0,
            outer: points.iter().map(|&(x, y)| Point::new(x, y)).collect(),
            holes: Vec::new(),
            cracks: Vec::new(),
            area: 0.0,
            frame_contact: 0.0,
            loose: false,
            triangles: Triangles::default(),
        };
        let square = ring(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert!(convex_outline(&square).is_some());
        // A corner going straight on is still convex.
        let straight = ring(&[(0.0, 0.0), (0.5, 0.0), (1.0, 0.0), (1.0, 1.0), (0.0, 1.0)]);
        assert!(convex_outline(&straight).is_some());
        // A notch, clockwise, a spike back along an edge, a flat ring: not.
        let notch = ring(&[(0.0, 0.0), (1.0, 0.0), (0.5, 0.2), (1.0, 1.0), (0.0, 1.0)]);
        let clockwise = ring(&[(0.0, 0.0), (0.0, 1.0), (1.0, 1.0), (1.0, 0.0)]);
        let spike = ring(&[(0.0, 0.0), (1.0, 0.0), (1.5, 0.0), (1.0, 0.0), (1.0, 1.0)]);
        let flat = ring(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0)]);
        for f in [&notch, &clockwise, &spike, &flat] {
            assert!(convex_outline(f).is_none(), "{:?}", f.outer);
        }
    }
}
