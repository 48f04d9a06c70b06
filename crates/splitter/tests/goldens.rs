//! Determinism goldens.
//!
//! Each case pins `Fracture::fingerprint()` (an FNV-1a hash of every strike,
//! crack, fragment ring and triangle, bit for bit) for a fixed input. The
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

use splitter::{BroadPhase, Fracture, Model, Pane, Point, Strike};

/// One pinned input: a name, the pane, the strike, and the expected
/// fingerprint. The crack and fragment counts are pinned too: when only the
/// fingerprint moves, the geometry kept its shape and something finer
/// changed (a coordinate's last bit, the triangulation, an order).
struct Golden {
    name: &'static str,
    pane: Pane,
    at: Point,
    velocity: f64,
    seed: u64,
    fingerprint: u64,
    cracks: usize,
    fragments: usize,
}

const DEFAULT: Pane = Pane {
    width: 1.4,
    height: 1.4,
    thickness: 0.006,
};
const WIDE: Pane = Pane {
    width: 2.0,
    height: 1.0,
    thickness: 0.006,
};
const CENTRE: Point = Point::new(0.7, 0.7);

const GOLDENS: [Golden; 6] = [
    Golden {
        name: "centre_20",
        pane: DEFAULT,
        at: CENTRE,
        velocity: 20.0,
        seed: 0,
        fingerprint: 0xefda_58f0_85db_cadc,
        cracks: 225,
        fragments: 27,
    },
    Golden {
        name: "centre_40",
        pane: DEFAULT,
        at: CENTRE,
        velocity: 40.0,
        seed: 1,
        fingerprint: 0xbcd3_2d84_852b_9221,
        cracks: 930,
        fragments: 301,
    },
    Golden {
        name: "left_edge_3mm_16",
        pane: DEFAULT,
        at: Point::new(0.003, 0.7),
        velocity: 16.0,
        seed: 2,
        fingerprint: 0xa8cd_803e_2813_d05c,
        cracks: 143,
        fragments: 22,
    },
    Golden {
        name: "corner_25",
        pane: DEFAULT,
        at: Point::new(0.0, 0.0),
        velocity: 25.0,
        seed: 3,
        fingerprint: 0x54f5_8fe4_58ea_2b3a,
        cracks: 215,
        fragments: 54,
    },
    Golden {
        name: "off_centre_10_5",
        pane: DEFAULT,
        at: Point::new(1.0, 0.3),
        velocity: 10.5,
        seed: 4,
        fingerprint: 0x8e6c_599e_e4a4_77d1,
        cracks: 95,
        fragments: 4,
    },
    Golden {
        name: "wide_pane_30",
        pane: WIDE,
        at: Point::new(1.5, 0.5),
        velocity: 30.0,
        seed: 5,
        fingerprint: 0x5ca1_ec66_79fe_7364,
        cracks: 930,
        fragments: 301,
    },
];

fn fracture(g: &Golden, broad_phase: BroadPhase) -> Fracture {
    let mut f = Fracture::with_broad_phase(&g.pane, &Model::splitter_2004(), broad_phase).unwrap();
    f.strike(&Strike::new(g.at, g.velocity, g.seed)).unwrap();
    f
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
        if print {
            println!(
                "{:<18} fingerprint: 0x{:04x}_{:04x}_{:04x}_{:04x}, cracks: {cracks}, fragments: {fragments},",
                g.name,
                got >> 48,
                (got >> 32) & 0xffff,
                (got >> 16) & 0xffff,
                got & 0xffff,
            );
        }
        if (got, cracks, fragments) != (g.fingerprint, g.cracks, g.fragments) {
            wrong.push(format!(
                "{}: fingerprint 0x{got:016x} (golden 0x{:016x}), {cracks} cracks (golden {}), \
                 {fragments} fragments (golden {})",
                g.name, g.fingerprint, g.cracks, g.fragments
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
        let c = Fracture::of(
            &g.pane,
            &Strike::new(g.at, g.velocity, g.seed),
            &Model::splitter_2004(),
        )
        .unwrap();
        assert_eq!(a.fingerprint(), c.fingerprint(), "{}", g.name);
        // A clone is the same fracture.
        assert_eq!(a.clone().fingerprint(), a.fingerprint(), "{}", g.name);
    }
}

#[test]
fn a_different_seed_gives_a_different_fingerprint() {
    for g in &GOLDENS {
        let a = fracture(g, BroadPhase::Grid).fingerprint();
        let b = fracture(
            &Golden {
                seed: g.seed + 1000,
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
