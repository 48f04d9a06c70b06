//! Determinism goldens.
//!
//! Each case pins `Fracture::fingerprint()` (an FNV-1a hash of every strike,
//! crack, fragment ring and triangle, bit for bit) for a fixed input, and
//! the cracks' times of formation (`Fracture::crack_times`). The
//! engine promises the same output for the same input on every platform
//! (portable PCG stream, exact predicates, `libm` maths), so these values
//! must only change with a deliberate change of the model or of the
//! geometry. When that happens, regenerate them with
//!
//! ```text
//! GOLDEN_PRINT=1 cargo test -p splitter --test goldens -- --nocapture
//! ```
//!
//! and paste the printed table over `GOLDENS` below, saying in the commit
//! why the output changed.

use splitter::{BroadPhase, Fracture, Glass, Hit, Model, Pane, Point, Strike};

/// One pinned input: a name, the pane, the strike, and the expected
/// fingerprint. The crack and fragment counts are pinned too: when only the
/// fingerprint moves, the geometry kept its shape and something finer
/// changed (a coordinate's last bit, the triangulation, an order).
struct Golden {
    name: &'static str,
    pane: Pane,
    /// Strikes in order: where, how fast (m/s), seed.
    hits: &'static [(Point, f64, u64)],
    /// Knock the loose pieces out after this many strikes.
    knock_out_after: Option<usize>,
    fingerprint: u64,
    cracks: usize,
    fragments: usize,
    /// FNV-1a of every crack's times of formation and strike, bit for bit
    /// (see `times_hash`).
    times: u64,
}

const DEFAULT: Pane = Pane::new(1.4, 1.4, 0.006);
const WIDE: Pane = Pane::new(2.0, 1.0, 0.006);
const CENTRE: Point = Point::new(0.7, 0.7);

const TEMPERED: Pane = Pane::new(0.4, 0.3, 0.006).with_glass(Glass::Tempered);
const LAMINATED: Pane = Pane::new(1.0, 1.2, 0.0068).with_glass(Glass::Laminated);

const GOLDENS: [Golden; 11] = [
    Golden {
        name: "centre_20",
        pane: DEFAULT,
        hits: &[(CENTRE, 20.0, 0)],
        knock_out_after: None,
        fingerprint: 0xf677_f8b3_760a_7da7,
        cracks: 225,
        fragments: 27,
        times: 0x771d_dac4_ae58_0b38,
    },
    Golden {
        name: "centre_40",
        pane: DEFAULT,
        hits: &[(CENTRE, 40.0, 1)],
        knock_out_after: None,
        fingerprint: 0x2292_f9af_457b_d540,
        cracks: 930,
        fragments: 301,
        times: 0x57a1_1390_6664_326b,
    },
    Golden {
        name: "left_edge_3mm_16",
        pane: DEFAULT,
        hits: &[(Point::new(0.003, 0.7), 16.0, 2)],
        knock_out_after: None,
        fingerprint: 0x8d92_d1f1_9807_448c,
        cracks: 143,
        fragments: 22,
        times: 0xf3e8_3bc2_94f9_570f,
    },
    Golden {
        name: "corner_25",
        pane: DEFAULT,
        hits: &[(Point::new(0.0, 0.0), 25.0, 3)],
        knock_out_after: None,
        fingerprint: 0x28c6_3ea7_89d5_7f86,
        cracks: 215,
        fragments: 54,
        times: 0xfa28_6e24_f609_53df,
    },
    Golden {
        name: "off_centre_10_5",
        pane: DEFAULT,
        hits: &[(Point::new(1.0, 0.3), 10.5, 4)],
        knock_out_after: None,
        fingerprint: 0xbf01_54a0_10df_ab2f,
        cracks: 95,
        fragments: 4,
        times: 0x8c0d_1c1a_f021_e69c,
    },
    Golden {
        name: "wide_pane_30",
        pane: WIDE,
        hits: &[(Point::new(1.5, 0.5), 30.0, 5)],
        knock_out_after: None,
        fingerprint: 0x4939_4046_0586_ab1b,
        cracks: 930,
        fragments: 301,
        times: 0x2e62_4253_c85a_b4d4,
    },
    Golden {
        name: "three_strikes",
        pane: DEFAULT,
        hits: &[
            (CENTRE, 30.0, 10),
            (Point::new(0.3, 1.1), 8.0, 11),
            (Point::new(1.2, 0.25), 12.0, 12),
        ],
        knock_out_after: None,
        fingerprint: 0xba4c_ca1c_c7e2_1f9d,
        cracks: 1196,
        fragments: 337,
        times: 0xb502_0788_d8a0_3f9c,
    },
    Golden {
        name: "knock_out_then_strike",
        pane: WIDE,
        hits: &[
            (Point::new(0.6, 0.5), 35.0, 20),
            (Point::new(0.6, 0.5), 35.0, 21),
            (Point::new(1.6, 0.4), 9.0, 22),
        ],
        knock_out_after: Some(1),
        fingerprint: 0x7a8f_b91a_608e_24cb,
        cracks: 1067,
        fragments: 8,
        times: 0xe54b_141e_4f30_a8a9,
    },
    Golden {
        name: "tempered_dice",
        pane: TEMPERED,
        hits: &[
            (Point::new(0.15, 0.1), 100.0, 30),
            (Point::new(0.3, 0.2), 5.0, 31),
        ],
        knock_out_after: None,
        fingerprint: 0x30e3_814f_25a2_38c8,
        cracks: 7294,
        fragments: 2509,
        times: 0x9b98_d802_6f8f_3e69,
    },
    Golden {
        name: "laminated_punch",
        pane: LAMINATED,
        hits: &[
            (Point::new(0.5, 0.6), 45.0, 40),
            (Point::new(0.2, 0.25), 18.0, 41),
        ],
        knock_out_after: None,
        fingerprint: 0xd29d_64d7_10fd_d140,
        cracks: 2088,
        fragments: 621,
        times: 0x010a_7519_775c_f8d4,
    },
    Golden {
        name: "laminated_two_punches",
        pane: LAMINATED,
        hits: &[
            (Point::new(0.5, 0.6), 45.0, 42),
            (Point::new(0.53, 0.62), 50.0, 43),
        ],
        knock_out_after: Some(1),
        fingerprint: 0x11ee_717f_5c33_1176,
        cracks: 1541,
        fragments: 193,
        times: 0xa70a_7ed9_fb74_0350,
    },
];

fn fracture(g: &Golden, broad_phase: BroadPhase) -> Fracture {
    let mut f = Fracture::with_broad_phase(&g.pane, &Model::splitter_2004(), broad_phase).unwrap();
    for (i, &(at, velocity, seed)) in g.hits.iter().enumerate() {
        if g.knock_out_after == Some(i) {
            f.knock_out_loose();
        }
        f.strike(&Strike::new(at, velocity, seed)).unwrap();
        f.validate()
            .unwrap_or_else(|e| panic!("{} after strike {i}: {e}", g.name));
    }
    f
}

/// `0x1234_5678_9abc_def0`, as the table writes it.
fn hex(v: u64) -> String {
    format!(
        "0x{:04x}_{:04x}_{:04x}_{:04x}",
        v >> 48,
        (v >> 32) & 0xffff,
        (v >> 16) & 0xffff,
        v & 0xffff
    )
}

/// FNV-1a over the bits of every crack's `[t0, t1]` and strike, in order.
fn times_hash(f: &Fracture) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    let mut eat = |v: u64| {
        for byte in v.to_le_bytes() {
            h = (h ^ byte as u64).wrapping_mul(0x0100_0000_01b3);
        }
    };
    for ([t0, t1], strike) in f.crack_times().zip(f.crack_strikes()) {
        eat(t0.to_bits());
        eat(t1.to_bits());
        eat(strike as u64);
    }
    h
}

#[test]
fn fingerprints_match_the_goldens() {
    let print = std::env::var_os("GOLDEN_PRINT").is_some();
    let mut wrong = Vec::new();
    for g in &GOLDENS {
        let f = fracture(g, BroadPhase::Grid);
        f.validate()
            .unwrap_or_else(|e| panic!("{}: the golden input does not validate: {e}", g.name));
        let got = f.fingerprint();
        let (cracks, fragments) = (f.cracks().count(), f.fragments().len());
        let times = times_hash(&f);
        if print {
            println!(
                "{:<18} fingerprint: {}, cracks: {cracks}, fragments: {fragments}, times: {},",
                g.name,
                hex(got),
                hex(times),
            );
        }
        if (got, cracks, fragments, times) != (g.fingerprint, g.cracks, g.fragments, g.times) {
            wrong.push(format!(
                "{}: fingerprint 0x{got:016x} (golden 0x{:016x}), {cracks} cracks (golden {}), \
                 {fragments} fragments (golden {}), times 0x{times:016x} (golden 0x{:016x})",
                g.name, g.fingerprint, g.cracks, g.fragments, g.times
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "the output changed bit for bit (if deliberate, regenerate with \
         GOLDEN_PRINT=1 cargo test -p splitter --test goldens -- --nocapture):\n{}",
        wrong.join("\n")
    );
}

#[test]
fn the_goldens_break_the_pane_as_intended() {
    // Guards that the inputs still exercise what they were chosen for.
    for g in &GOLDENS {
        let f = fracture(g, BroadPhase::Grid);
        assert!(f.strikes()[0].broke, "{} no longer breaks", g.name);
        let strikes = f.strikes();
        match g.name {
            "three_strikes" => assert!(
                strikes[1..]
                    .iter()
                    .all(|s| matches!(s.hit, Hit::Glass { .. }) && s.broke),
                "the later strikes no longer break cracked glass: {strikes:?}"
            ),
            "knock_out_then_strike" => {
                assert!(
                    strikes[1].missed(),
                    "the second strike no longer finds the hole"
                );
                assert!(strikes[2].broke, "the third strike no longer breaks");
            }
            "laminated_punch" => {
                assert!(
                    f.fragments().iter().any(|fr| fr.loose),
                    "the first strike no longer punches a hole"
                );
                assert!(strikes[1].broke, "the second strike no longer cracks");
            }
            "laminated_two_punches" => {
                assert!(
                    matches!(strikes[1].hit, Hit::Glass { .. }) && strikes[1].broke,
                    "the second strike no longer lands on glass beside the hole: {strikes:?}"
                );
                assert!(
                    f.fragments().iter().any(|fr| fr.loose),
                    "the second punch no longer enlarges the hole"
                );
            }
            _ => {}
        }
        assert!(f.cracks().count() > 0, "{} has no cracks", g.name);
    }
}

#[test]
fn the_same_input_gives_the_same_fingerprint() {
    for g in &GOLDENS {
        let a = fracture(g, BroadPhase::Grid);
        let b = fracture(g, BroadPhase::Grid);
        assert_eq!(a.fingerprint(), b.fingerprint(), "{}", g.name);
        // `Fracture::of` is the same pipeline.
        if let [(at, velocity, seed)] = *g.hits {
            let c = Fracture::of(
                &g.pane,
                &Strike::new(at, velocity, seed),
                &Model::splitter_2004(),
            )
            .unwrap();
            assert_eq!(a.fingerprint(), c.fingerprint(), "{}", g.name);
        }
        // A clone is the same fracture.
        assert_eq!(a.clone().fingerprint(), a.fingerprint(), "{}", g.name);
    }
}

#[test]
fn a_different_seed_gives_a_different_fingerprint() {
    for g in &GOLDENS {
        let a = fracture(g, BroadPhase::Grid).fingerprint();
        let reseeded: Vec<_> = g.hits.iter().map(|&(p, v, s)| (p, v, s + 1000)).collect();
        let reseeded: &'static [(Point, f64, u64)] = Box::leak(reseeded.into_boxed_slice());
        let b = fracture(
            &Golden {
                hits: reseeded,
                pane: g.pane.clone(),
                ..*g
            },
            BroadPhase::Grid,
        )
        .fingerprint();
        assert_ne!(a, b, "{}", g.name);
    }
}

#[test]
fn the_broad_phase_does_not_change_the_output() {
    // The grid only narrows the candidate edges; the all-pairs baseline
    // must build the very same fracture.
    for g in &GOLDENS {
        let grid = fracture(g, BroadPhase::Grid);
        let all = fracture(g, BroadPhase::AllPairs);
        assert_eq!(grid.fingerprint(), all.fingerprint(), "{}", g.name);
    }
}

#[test]
fn an_intact_pane_has_a_stable_fingerprint() {
    let f = Fracture::new(&DEFAULT, &Model::splitter_2004()).unwrap();
    let g = Fracture::new(&DEFAULT, &Model::splitter_2004()).unwrap();
    assert_eq!(f.fingerprint(), g.fingerprint());
    // A strike that does not break the pane still changes the fingerprint
    // (strikes are part of the output), but not the fragments.
    let mut h = f.clone();
    let outcome = h.strike(&Strike::new(CENTRE, 0.0, 7)).unwrap();
    assert!(!outcome.broke);
    assert_ne!(h.fingerprint(), f.fingerprint());
    assert_eq!(h.fragments(), f.fragments());
}
