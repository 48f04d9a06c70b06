//! Exact vertices found again by their quantised coordinates.

use crate::geometry::Point;
use i_triangle::i_overlay::i_float::int::point::IntPoint;

const EMPTY: u32 = u32::MAX;

/// A small open-addressing hash table from grid points to the exact points
/// they were made from, rebuilt per fragment: O(1) per insert and lookup.
/// Only looked up, never iterated, so its order cannot leak into output.
#[derive(Default)]
pub(super) struct PointTable {
    slots: Vec<(i32, i32, u32)>,
    points: Vec<Point>,
    mask: usize,
}

impl PointTable {
    /// Empties the table, sized for `n` points.
    pub fn reset(&mut self, n: usize) {
        let capacity = (2 * n).next_power_of_two().max(16);
        self.slots.clear();
        self.slots.resize(capacity, (0, 0, EMPTY));
        self.mask = capacity - 1;
        self.points.clear();
    }

    fn start(&self, q: IntPoint<i32>) -> usize {
        let h = (q.x as u32 as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)
            ^ (q.y as u32 as u64).wrapping_mul(0xc2b2_ae3d_27d4_eb4f);
        (h >> 32) as usize & self.mask
    }

    /// Remembers that `q` stands for `p` (the first `p` given for a `q`).
    pub fn insert(&mut self, q: IntPoint<i32>, p: Point) {
        let mut i = self.start(q);
        loop {
            let (x, y, slot) = self.slots[i];
            if slot == EMPTY {
                self.slots[i] = (q.x, q.y, self.points.len() as u32);
                self.points.push(p);
                return;
            }
            if (x, y) == (q.x, q.y) {
                return;
            }
            i = (i + 1) & self.mask;
        }
    }

    /// The exact point `q` stands for, if one was inserted.
    pub fn get(&self, q: IntPoint<i32>) -> Option<Point> {
        let mut i = self.start(q);
        loop {
            let (x, y, slot) = self.slots[i];
            if slot == EMPTY {
                return None;
            }
            if (x, y) == (q.x, q.y) {
                return Some(self.points[slot as usize]);
            }
            i = (i + 1) & self.mask;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_what_was_put_in_and_nothing_else() {
        let mut t = PointTable::default();
        t.reset(100);
        for i in 0..100 {
            t.insert(IntPoint::new(i, -i), Point::new(i as f64, 0.5));
        }
        t.insert(IntPoint::new(3, -3), Point::new(99.0, 99.0)); // first one wins
        assert_eq!(t.get(IntPoint::new(3, -3)), Some(Point::new(3.0, 0.5)));
        assert_eq!(t.get(IntPoint::new(99, -99)), Some(Point::new(99.0, 0.5)));
        assert_eq!(t.get(IntPoint::new(3, 3)), None);
        t.reset(1);
        assert_eq!(t.get(IntPoint::new(3, -3)), None);
    }
}
