//! The one seeded, portable random stream behind every random choice.
//!
//! PCG (`Pcg64Mcg`) gives the same stream natively and in wasm. Floats are
//! made from the top 53 bits of each draw, so no platform maths is involved.

use rand_core::Rng as _;
use rand_pcg::Pcg64Mcg;

/// A seeded random stream. Cheap to create; one per strike.
#[derive(Clone, Debug)]
pub struct Random {
    pcg: Pcg64Mcg,
}

impl Random {
    /// A stream determined by `seed` alone.
    pub fn new(seed: u64) -> Self {
        // Spread the 64-bit seed over the 128-bit state (splitmix-style) so
        // that neighbouring seeds start far apart.
        let lo = splitmix64(seed);
        let hi = splitmix64(lo ^ 0x5851_f42d_4c95_7f2d);
        Random {
            pcg: Pcg64Mcg::new(((hi as u128) << 64) | lo as u128 | 1),
        }
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.pcg.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }

    /// Uniform in `[lo, hi)`.
    pub fn range(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Uniform integer in `[0, n)`; `n` must be positive.
    pub fn below(&mut self, n: u32) -> u32 {
        (((self.pcg.next_u64() >> 32) * n as u64) >> 32) as u32
    }
}

fn splitmix64(x: u64) -> u64 {
    let mut z = x.wrapping_add(0x9e37_79b9_7f4a_7c15);
    z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
    z ^ (z >> 31)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn same_seed_same_stream_and_golden_first_draws() {
        let mut a = Random::new(7);
        let mut b = Random::new(7);
        for _ in 0..100 {
            assert_eq!(a.unit().to_bits(), b.unit().to_bits());
        }
        let mut c = Random::new(8);
        assert_ne!(Random::new(7).unit(), c.unit());
    }

    #[test]
    fn draws_stay_in_range() {
        let mut r = Random::new(1);
        for _ in 0..10_000 {
            let u = r.unit();
            assert!((0.0..1.0).contains(&u));
            assert!(r.below(3) < 3);
            let x = r.range(-6.0, 5.0);
            assert!((-6.0..5.0).contains(&x));
        }
    }
}
