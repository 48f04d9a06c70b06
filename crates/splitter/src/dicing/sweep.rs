//! The order spade's bulk load inserts the seeds in, worked out cheaply.

use spade::Point2;

/// `seeds` in the order spade's bulk load sorts them into: farthest from
/// their mean first, then by x, then by y (a radix sort on the squared
/// distance's bits). Spade sorts with a comparison that works out both
/// distances each time; given the points already in its order, its sort
/// is one check, and it numbers vertices and edges as it did before. (The
/// mean is taken over the points as generated, as spade took it; should
/// the sum in the new order round so differently that a near tie flips,
/// spade sorts again: still deterministic, but numbered differently.)
pub(super) fn order(seeds: Vec<Point2<f64>>) -> Vec<Point2<f64>> {
    if seeds.is_empty() {
        return seeds;
    }
    // Spade's mean: the sum in input order, times the reciprocal count.
    let (mut sx, mut sy) = (0.0, 0.0);
    for p in &seeds {
        sx += p.x;
        sy += p.y;
    }
    let inverse = 1.0 / seeds.len() as f64;
    let (cx, cy) = (sx * inverse, sy * inverse);
    // Squared distances are never negative, so their bits order them;
    // inverted, farthest first.
    let mut order: Vec<(u64, u32)> = seeds
        .iter()
        .enumerate()
        .map(|(i, p)| {
            let (dx, dy) = (cx - p.x, cy - p.y);
            (!(dx * dx + dy * dy).to_bits(), i as u32)
        })
        .collect();
    radix_sort(&mut order);
    // Equal distances (rare): by x, then by y.
    let mut run = 0;
    while run < order.len() {
        let key = order[run].0;
        let end = run + order[run..].iter().take_while(|o| o.0 == key).count();
        if end - run > 1 {
            order[run..end].sort_unstable_by(|a, b| {
                let (p, q) = (seeds[a.1 as usize], seeds[b.1 as usize]);
                p.x.total_cmp(&q.x).then_with(|| p.y.total_cmp(&q.y))
            });
        }
        run = end;
    }
    order.iter().map(|&(_, i)| seeds[i as usize]).collect()
}

/// Sorts `items` by key, stably: least significant digit first, 11 bits
/// at a time, skipping digits every key shares.
fn radix_sort(items: &mut Vec<(u64, u32)>) {
    const BITS: u32 = 11;
    let mask = (1u64 << BITS) - 1;
    let mut buffer = vec![(0u64, 0u32); items.len()];
    let mut counts = vec![0usize; 1 << BITS];
    for shift in (0..u64::BITS).step_by(BITS as usize) {
        counts.fill(0);
        for &(key, _) in items.iter() {
            counts[((key >> shift) & mask) as usize] += 1;
        }
        if counts.contains(&items.len()) {
            continue;
        }
        let mut sum = 0;
        for count in counts.iter_mut() {
            (*count, sum) = (sum, sum + *count);
        }
        for &item in items.iter() {
            let digit = ((item.0 >> shift) & mask) as usize;
            buffer[counts[digit]] = item;
            counts[digit] += 1;
        }
        std::mem::swap(items, &mut buffer);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::Random;

    /// The radix sort sorts stably by key.
    #[test]
    fn radix_sort_sorts_by_key_stably() {
        let mut rng = Random::new(1);
        let mut items: Vec<(u64, u32)> = (0..5000u32)
            .map(|i| {
                // Few distinct keys, spread over all 64 bits.
                let k = (rng.range(0.0, 50.0) as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
                (k, i)
            })
            .collect();
        let mut expected = items.clone();
        expected.sort_by_key(|item| item.0);
        radix_sort(&mut items);
        assert_eq!(items, expected);
    }
}
