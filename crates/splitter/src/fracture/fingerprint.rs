//! A bit-exact hash of everything a fracture outputs.

use super::{Fracture, Hit};
use crate::fragments::Fragment;
use crate::geometry::Point;

impl Fracture {
    /// A 64-bit FNV-1a hash of everything the fracture outputs (strikes and
    /// what they hit, cracks, fragments in place and knocked out, their
    /// triangles), bit for bit: equal fingerprints mean equal fractures.
    /// Used by the determinism goldens.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv::default();
        for s in self.strikes() {
            h.point(s.strike.at);
            h.f64(s.strike.velocity);
            h.u64(s.strike.seed);
            h.u64(s.broke as u64);
            match s.hit {
                Hit::Glass { fragment } => h.u64(1 + 4 * fragment as u64),
                Hit::Loose { fragment } => h.u64(2 + 4 * fragment as u64),
                Hit::Hole => h.u64(3),
            }
        }
        for [a, b] in self.cracks() {
            h.point(a);
            h.point(b);
        }
        for f in self.fragments() {
            h.fragment(f);
        }
        for f in self.fallen() {
            h.fragment(f);
        }
        h.0
    }
}

struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    fn u64(&mut self, v: u64) {
        for byte in v.to_le_bytes() {
            self.0 = (self.0 ^ byte as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }

    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }

    fn point(&mut self, p: Point) {
        self.f64(p.x);
        self.f64(p.y);
    }

    fn fragment(&mut self, f: &Fragment) {
        self.u64(f.id as u64);
        self.u64(f.loose as u64);
        self.f64(f.area);
        self.f64(f.frame_contact);
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            self.u64(ring.len() as u64);
            ring.iter().for_each(|&p| self.point(p));
        }
        for [a, b] in &f.cracks {
            self.point(*a);
            self.point(*b);
        }
        f.triangles.vertices.iter().for_each(|&p| self.point(p));
        f.triangles.indices.iter().for_each(|&i| self.u64(i as u64));
    }
}
