//! Determinism goldens of the preset shapes: each pins
//! `Fracture::fingerprint()` (every strike, crack, fragment ring and
//! triangle, bit for bit) and the crack and fragment counts for a fixed
//! input, in every glass kind. The rectangle's goldens are in
//! `goldens.rs` and do not change with outlines. Regenerate (only for a
//! deliberate change of the output) with
//!
//! ```text
//! GOLDEN_PRINT=1 cargo test --release -p splitter --test shape_goldens -- --nocapture
//! ```

use splitter::{Fracture, Glass, Model, Pane, Point, Shape, Strike};

/// One pinned input: shape and glass in a `width × height` box, strikes
/// as fractions of the box (x, y), velocity, seed; then the fingerprint
/// and counts.
struct Golden {
    shape: Shape,
    glass: Glass,
    size: (f64, f64),
    hits: &'static [(f64, f64, f64, u64)],
    fingerprint: u64,
    cracks: usize,
    fragments: usize,
}

/// The second strike lands near the top, where every preset is curved.
const TWO: &[(f64, f64, f64, u64)] = &[(0.5, 0.5, 40.0, 1), (0.5, 0.93, 25.0, 2)];
const NEAR_FRAME: &[(f64, f64, f64, u64)] = &[(0.5, 0.04, 30.0, 3)];
const ONE: &[(f64, f64, f64, u64)] = &[(0.45, 0.55, 90.0, 4)];

const GOLDENS: [Golden; 20] = [
    Golden {
        shape: Shape::Circle,
        glass: Glass::Annealed,
        size: (1.2, 1.0),
        hits: TWO,
        fingerprint: 0x0ffa_0015_8439_be8b,
        cracks: 1873,
        fragments: 581,
    },
    Golden {
        shape: Shape::Circle,
        glass: Glass::Annealed,
        size: (1.0, 1.3),
        hits: NEAR_FRAME,
        fingerprint: 0xe19b_52bd_d424_a83f,
        cracks: 751,
        fragments: 230,
    },
    Golden {
        shape: Shape::Circle,
        glass: Glass::Tempered,
        size: (0.5, 0.4),
        hits: ONE,
        fingerprint: 0xe3b2_d4c2_3de9_eb1c,
        cracks: 7750,
        fragments: 2658,
    },
    Golden {
        shape: Shape::Circle,
        glass: Glass::Laminated,
        size: (1.0, 1.2),
        hits: ONE,
        fingerprint: 0x620b_4b2c_d59b_d34b,
        cracks: 946,
        fragments: 302,
    },
    Golden {
        shape: Shape::Ellipse,
        glass: Glass::Annealed,
        size: (1.2, 1.0),
        hits: TWO,
        fingerprint: 0xb972_c8cb_b21e_0715,
        cracks: 1858,
        fragments: 577,
    },
    Golden {
        shape: Shape::Ellipse,
        glass: Glass::Annealed,
        size: (1.0, 1.3),
        hits: NEAR_FRAME,
        fingerprint: 0x247a_d180_e387_188d,
        cracks: 783,
        fragments: 244,
    },
    Golden {
        shape: Shape::Ellipse,
        glass: Glass::Tempered,
        size: (0.5, 0.4),
        hits: ONE,
        fingerprint: 0x4cfa_84ce_8a83_3ec8,
        cracks: 9666,
        fragments: 3306,
    },
    Golden {
        shape: Shape::Ellipse,
        glass: Glass::Laminated,
        size: (1.0, 1.2),
        hits: ONE,
        fingerprint: 0x2f46_f412_b781_e7e2,
        cracks: 946,
        fragments: 302,
    },
    Golden {
        shape: Shape::Arch,
        glass: Glass::Annealed,
        size: (1.2, 1.0),
        hits: TWO,
        fingerprint: 0x2e0a_81c9_ee3e_d8f5,
        cracks: 1856,
        fragments: 577,
    },
    Golden {
        shape: Shape::Arch,
        glass: Glass::Annealed,
        size: (1.0, 1.3),
        hits: NEAR_FRAME,
        fingerprint: 0x9d26_f948_6650_62d8,
        cracks: 830,
        fragments: 253,
    },
    Golden {
        shape: Shape::Arch,
        glass: Glass::Tempered,
        size: (0.5, 0.4),
        hits: ONE,
        fingerprint: 0x6d11_ff37_3942_0ac7,
        cracks: 10595,
        fragments: 3622,
    },
    Golden {
        shape: Shape::Arch,
        glass: Glass::Laminated,
        size: (1.0, 1.2),
        hits: ONE,
        fingerprint: 0xe0a3_4be3_7fc5_9914,
        cracks: 946,
        fragments: 302,
    },
    Golden {
        shape: Shape::Rounded,
        glass: Glass::Annealed,
        size: (1.2, 1.0),
        hits: TWO,
        fingerprint: 0x6819_4698_2149_2189,
        cracks: 1867,
        fragments: 575,
    },
    Golden {
        shape: Shape::Rounded,
        glass: Glass::Annealed,
        size: (1.0, 1.3),
        hits: NEAR_FRAME,
        fingerprint: 0x273a_da72_9222_a54e,
        cracks: 830,
        fragments: 253,
    },
    Golden {
        shape: Shape::Rounded,
        glass: Glass::Tempered,
        size: (0.5, 0.4),
        hits: ONE,
        fingerprint: 0x8124_1e23_945b_92c7,
        cracks: 12017,
        fragments: 4097,
    },
    Golden {
        shape: Shape::Rounded,
        glass: Glass::Laminated,
        size: (1.0, 1.2),
        hits: ONE,
        fingerprint: 0xd3f1_d317_85c6_e3a9,
        cracks: 946,
        fragments: 302,
    },
    Golden {
        shape: Shape::Car,
        glass: Glass::Annealed,
        size: (1.2, 1.0),
        hits: TWO,
        fingerprint: 0xb8a6_748e_55bc_fad4,
        cracks: 1821,
        fragments: 571,
    },
    Golden {
        shape: Shape::Car,
        glass: Glass::Annealed,
        size: (1.0, 1.3),
        hits: NEAR_FRAME,
        fingerprint: 0xb2de_8b03_1289_f6e0,
        cracks: 830,
        fragments: 253,
    },
    Golden {
        shape: Shape::Car,
        glass: Glass::Tempered,
        size: (0.5, 0.4),
        hits: ONE,
        fingerprint: 0x2310_079e_9aaa_52dd,
        cracks: 9324,
        fragments: 3198,
    },
    Golden {
        shape: Shape::Car,
        glass: Glass::Laminated,
        size: (1.0, 1.2),
        hits: ONE,
        fingerprint: 0x90c5_e7d0_ca55_72d7,
        cracks: 946,
        fragments: 302,
    },
];

fn fracture(g: &Golden) -> Fracture {
    let pane = Pane::shaped(g.shape, g.size.0, g.size.1, 0.006)
        .unwrap()
        .with_glass(g.glass);
    let mut f = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    for &(fx, fy, v, seed) in g.hits {
        let at = Point::new(fx * pane.width, fy * pane.height);
        f.strike(&Strike::new(at, v, seed)).unwrap();
        f.validate().unwrap();
    }
    f
}

#[test]
fn preset_fingerprints_match_the_goldens() {
    let print = std::env::var_os("GOLDEN_PRINT").is_some();
    let mut wrong = Vec::new();
    for g in &GOLDENS {
        let f = fracture(g);
        let got = (f.fingerprint(), f.cracks().count(), f.fragments().len());
        if print {
            println!(
                "{} {} fingerprint: 0x{:016x}, cracks: {}, fragments: {},",
                g.shape, g.glass, got.0, got.1, got.2
            );
        }
        if got != (g.fingerprint, g.cracks, g.fragments) {
            wrong.push(format!(
                "{} {}: got 0x{:016x} {} {}, golden 0x{:016x} {} {}",
                g.shape, g.glass, got.0, got.1, got.2, g.fingerprint, g.cracks, g.fragments
            ));
        }
    }
    assert!(
        wrong.is_empty(),
        "the output changed:\n{}",
        wrong.join("\n")
    );
}

#[test]
fn every_preset_has_goldens_that_break_it() {
    for shape in Shape::ALL.into_iter().filter(|&s| s != Shape::Rectangle) {
        assert!(
            GOLDENS.iter().filter(|g| g.shape == shape).count() >= 3,
            "{shape} lacks goldens"
        );
    }
    for g in &GOLDENS {
        let f = fracture(g);
        assert!(
            f.strikes()[0].broke,
            "{} {} no longer breaks",
            g.shape,
            g.glass
        );
        assert!(f.fragments().len() > 1);
    }
}
