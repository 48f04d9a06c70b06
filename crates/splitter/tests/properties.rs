//! Property tests of the whole pipeline: random panes, strikes anywhere
//! (including a few millimetres from the frame, and exactly on its edges and
//! corners), random seeds and velocities. Every fracture must validate, keep
//! the pane's area, keep its cracks on the pane, and triangulate each
//! fragment to its own area.
//!
//! Case counts are chosen so that the whole file runs in well under a
//! minute in a debug build on two cores. Runs are reproducible: the
//! generator starts from a fixed seed, so `cargo test` checks the same cases
//! every time and CI is never flaky. To explore further, set either
//! variable:
//!
//! ```text
//! PROPTEST_RNG_SEED=12345 cargo test -p splitter --test properties
//! PROPTEST_CASES=20000 cargo test --release -p splitter --test properties
//! ```
//!
//! (`PROPTEST_CASES` then sets every property's case count.)

use proptest::prelude::*;
use proptest::test_runner::RngSeed;
use splitter::{EdgeKind, Fracture, Glass, Hit, Model, Pane, Point, Strike};
use std::collections::HashMap;

/// `cases` cases from a fixed seed, unless `PROPTEST_CASES` or
/// `PROPTEST_RNG_SEED` say otherwise.
fn config(cases: u32) -> ProptestConfig {
    // `default()` reads the PROPTEST_* variables.
    let mut config = ProptestConfig::default();
    if std::env::var_os("PROPTEST_CASES").is_none() {
        config.cases = cases;
    }
    if std::env::var_os("PROPTEST_RNG_SEED").is_none() {
        config.rng_seed = RngSeed::Fixed(0x5917_7e12);
    }
    config
}

/// A pane with sides 0.3–3 m and thickness 3–12 mm.
fn pane() -> impl Strategy<Value = Pane> {
    (0.3f64..=3.0, 0.3f64..=3.0, 0.003f64..=0.012).prop_map(|(w, h, t)| Pane::new(w, h, t))
}

/// Where on `pane` a strike lands. The cases the frame makes special are
/// weighted up: a few millimetres from an edge or a corner, and exactly on
/// an edge or a corner.
#[derive(Clone, Copy, Debug)]
enum Spot {
    /// Anywhere: fractions of width and height.
    Anywhere(f64, f64),
    /// `gap` metres (1–5 mm) inside edge `side` (0 left, 1 right, 2 bottom,
    /// 3 top), at fraction `along` of it.
    NearEdge { side: u8, gap: f64, along: f64 },
    /// `gx`, `gy` metres (1–5 mm each) inside corner `corner`.
    NearCorner { corner: u8, gx: f64, gy: f64 },
    /// Exactly on edge `side` at fraction `along`.
    OnEdge { side: u8, along: f64 },
    /// Exactly on corner `corner`.
    OnCorner(u8),
}

fn spot() -> impl Strategy<Value = Spot> {
    let gap = 0.001f64..=0.005;
    prop_oneof![
        4 => (0.0f64..=1.0, 0.0f64..=1.0).prop_map(|(x, y)| Spot::Anywhere(x, y)),
        2 => (0u8..4, gap.clone(), 0.0f64..=1.0)
            .prop_map(|(side, gap, along)| Spot::NearEdge { side, gap, along }),
        1 => (0u8..4, gap.clone(), gap)
            .prop_map(|(corner, gx, gy)| Spot::NearCorner { corner, gx, gy }),
        1 => (0u8..4, 0.0f64..=1.0).prop_map(|(side, along)| Spot::OnEdge { side, along }),
        1 => (0u8..4).prop_map(Spot::OnCorner),
    ]
}

/// The point `spot` names on `pane`.
fn place(pane: &Pane, spot: Spot) -> Point {
    let (w, h) = (pane.width, pane.height);
    let on_side = |side: u8, gap: f64, along: f64| match side {
        0 => Point::new(gap, along * h),
        1 => Point::new(w - gap, along * h),
        2 => Point::new(along * w, gap),
        _ => Point::new(along * w, h - gap),
    };
    let corner = |c: u8, gx: f64, gy: f64| match c {
        0 => Point::new(gx, gy),
        1 => Point::new(w - gx, gy),
        2 => Point::new(w - gx, h - gy),
        _ => Point::new(gx, h - gy),
    };
    match spot {
        Spot::Anywhere(fx, fy) => Point::new(fx * w, fy * h),
        Spot::NearEdge { side, gap, along } => on_side(side, gap, along),
        Spot::NearCorner { corner: c, gx, gy } => corner(c, gx, gy),
        Spot::OnEdge { side, along } => on_side(side, 0.0, along),
        Spot::OnCorner(c) => corner(c, 0.0, 0.0),
    }
}

fn velocity() -> impl Strategy<Value = f64> {
    0.0f64..=40.0
}

/// Exact key of an undirected segment.
fn key(a: Point, b: Point) -> [u64; 4] {
    let p = [a.x.to_bits(), a.y.to_bits()];
    let q = [b.x.to_bits(), b.y.to_bits()];
    let (p, q) = if (a.x, a.y) <= (b.x, b.y) {
        (p, q)
    } else {
        (q, p)
    };
    [p[0], p[1], q[0], q[1]]
}

/// Every property a fracture must have, however it came about.
fn check(fracture: &Fracture) -> Result<(), TestCaseError> {
    let pane = fracture.pane().clone();
    if let Err(e) = fracture.validate() {
        return Err(TestCaseError::fail(format!("validate: {e}")));
    }

    // The pieces, in place and fallen, add up to the pane.
    let pieces = fracture.fragments().iter().chain(fracture.fallen());
    let total: f64 = pieces.map(|f| f.area).sum();
    prop_assert!(
        (total - pane.area()).abs() <= 1e-9 * pane.area(),
        "fragments sum to {total}, pane is {}",
        pane.area()
    );

    // Every crack, and every vertex, is on the pane (a rectangle is convex,
    // so both ends inside means the whole segment is).
    for [a, b] in fracture.cracks() {
        prop_assert!(
            pane.contains(a) && pane.contains(b),
            "crack {a:?}-{b:?} leaves the pane"
        );
    }
    for (i, &p) in fracture.arrangement().vertices().iter().enumerate() {
        prop_assert!(pane.contains(p), "vertex {i} at {p:?} is off the pane");
    }

    // Each piece's triangles cover exactly its area.
    for f in fracture.fragments().iter().chain(fracture.fallen()) {
        let covered = f.triangles.area();
        prop_assert!(
            (covered - f.area).abs() <= 1e-6 * f.area,
            "fragment {}: triangles cover {covered}, area {}",
            f.id,
            f.area
        );
        prop_assert!(
            !f.triangles.is_empty(),
            "fragment {} has no triangles",
            f.id
        );
    }

    // Each arrangement edge is drawn exactly once: a frame edge as one side
    // of one outline; a crack either as a side of two different pieces'
    // rings (it parts them) or in exactly one piece's `cracks` list (a
    // dead end or bridge inside it), never both. Pieces that fell out count:
    // their outlines follow the arrangement too.
    let mut sides: HashMap<[u64; 4], Vec<u32>> = HashMap::new();
    let mut listed: HashMap<[u64; 4], Vec<u32>> = HashMap::new();
    for f in fracture.fragments().iter().chain(fracture.fallen()) {
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            for i in 0..ring.len() {
                let k = key(ring[i], ring[(i + 1) % ring.len()]);
                sides.entry(k).or_default().push(f.id);
            }
        }
        for &[a, b] in &f.cracks {
            listed.entry(key(a, b)).or_default().push(f.id);
        }
    }
    let arrangement = fracture.arrangement();
    let mut edge_keys = 0;
    for (i, e) in arrangement.edges().iter().enumerate() {
        let (a, b) = (arrangement.position(e.a), arrangement.position(e.b));
        let k = key(a, b);
        edge_keys += 1;
        let s = sides.get(&k).map_or(&[][..], |v| &v[..]);
        let l = listed.get(&k).map_or(&[][..], |v| &v[..]);
        match e.kind {
            EdgeKind::Frame => prop_assert!(
                s.len() == 1 && l.is_empty(),
                "frame edge {i} {a:?}-{b:?}: ring sides {s:?}, listed {l:?}"
            ),
            EdgeKind::Crack => prop_assert!(
                (s.len() == 2 && s[0] != s[1] && l.is_empty()) || (s.is_empty() && l.len() == 1),
                "crack edge {i} {a:?}-{b:?}: ring sides in fragments {s:?}, listed in {l:?}"
            ),
        }
    }
    // ...and nothing is drawn that is not an edge.
    let known = sides
        .keys()
        .chain(listed.keys())
        .collect::<std::collections::HashSet<_>>();
    prop_assert_eq!(
        known.len(),
        edge_keys,
        "fragments draw segments that are not edges"
    );
    Ok(())
}

/// After one strike: `check`, plus what the outcome says.
fn check_single(fracture: &Fracture) -> Result<(), TestCaseError> {
    check(fracture)?;
    let pane = fracture.pane().clone();
    let outcome = &fracture.strikes()[fracture.strikes().len() - 1];
    if outcome.broke {
        prop_assert!(outcome.radials >= 2 && outcome.radials % 2 == 0);
        prop_assert!(fracture.cracks().count() > 0, "broke but no cracks");
    } else {
        // No crack energy (no plan), or, exactly on a corner, a plan whose
        // every radial pointed off the pane.
        let on_corner = pane.corners().contains(&outcome.strike.at);
        prop_assert!(
            outcome.radials == 0 || (on_corner && outcome.decision.is_some_and(|d| d.energy > 0.0))
        );
        prop_assert_eq!(fracture.cracks().count(), 0, "unbroken but cracked");
    }
    if fracture.cracks().count() == 0 {
        let fragments = fracture.fragments();
        prop_assert_eq!(fragments.len(), 1, "uncracked pane in several pieces");
        let f = &fragments[0];
        prop_assert!(!f.loose, "uncracked pane is loose");
        prop_assert!(f.holes.is_empty() && f.cracks.is_empty());
        prop_assert!((f.area - pane.area()).abs() <= 1e-12 * pane.area());
        let mut outer = f.outer.clone();
        outer.sort_by(|a, b| (a.x, a.y).partial_cmp(&(b.x, b.y)).unwrap());
        let mut corners = pane.corners().to_vec();
        corners.sort_by(|a, b| (a.x, a.y).partial_cmp(&(b.x, b.y)).unwrap());
        prop_assert_eq!(outer, corners, "uncracked outline is not the pane");
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(3072))]

    /// Any pane, any point, any velocity up to 40 m/s, any seed.
    #[test]
    fn any_strike_gives_a_valid_fracture(
        pane in pane(),
        spot in spot(),
        v in velocity(),
        seed in any::<u64>(),
    ) {
        let strike = Strike::new(place(&pane, spot), v, seed);
        let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        check_single(&fracture)?;
    }
}

proptest! {
    #![proptest_config(config(1024))]

    /// The default pane, hit only close to or on the frame.
    #[test]
    fn strikes_at_the_frame_give_a_valid_fracture(
        spot in spot().prop_filter("near the frame", |s| !matches!(s, Spot::Anywhere(..))),
        v in velocity(),
        seed in any::<u64>(),
    ) {
        let pane = Pane::default();
        let strike = Strike::new(place(&pane, spot), v, seed);
        let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        check_single(&fracture)?;
    }

    /// A pane that does not break stays whole.
    #[test]
    fn an_unbroken_strike_leaves_the_whole_pane(
        pane in pane(),
        spot in spot(),
        seed in any::<u64>(),
    ) {
        // 2 m/s breaks only a pane weaker than a fifth of the mean at its
        // centre, less so at the frame: most of these do not break.
        let strike = Strike::new(place(&pane, spot), 2.0, seed);
        let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
        check_single(&fracture)?;
    }

    /// Two strikes in sequence: the second grows into the first's cracks.
    #[test]
    fn two_strikes_in_sequence_give_a_valid_fracture(
        pane in pane(),
        first in spot(),
        second in spot(),
        v1 in velocity(),
        v2 in velocity(),
        s1 in any::<u64>(),
        s2 in any::<u64>(),
    ) {
        let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
        fracture.strike(&Strike::new(place(&pane, first), v1, s1)).unwrap();
        check(&fracture)?;
        let before = fracture.cracks().count();
        fracture.strike(&Strike::new(place(&pane, second), v2, s2)).unwrap();
        prop_assert_eq!(fracture.strikes().len(), 2);
        check(&fracture)?;
        // Cracks are only ever added (edges split, never removed).
        prop_assert!(fracture.cracks().count() >= before);
    }
}

proptest! {
    #![proptest_config(config(256))]

    /// Finer bending cracks: half-length steps.
    #[test]
    fn half_steps_give_a_valid_fracture(
        pane in pane(),
        spot in spot(),
        v in velocity(),
        seed in any::<u64>(),
    ) {
        let model = Model::splitter_2004().with_step_scale(0.5);
        let strike = Strike::new(place(&pane, spot), v, seed);
        check_single(&Fracture::of(&pane, &strike, &model).unwrap())?;
    }

    /// Finer still: quarter-length steps.
    #[test]
    fn quarter_steps_give_a_valid_fracture(
        pane in pane(),
        spot in spot(),
        v in velocity(),
        seed in any::<u64>(),
    ) {
        let model = Model::splitter_2004().with_step_scale(0.25);
        let strike = Strike::new(place(&pane, spot), v, seed);
        check_single(&Fracture::of(&pane, &strike, &model).unwrap())?;
    }
}

proptest! {
    #![proptest_config(config(6))]

    /// Tempered panes of any size and thickness, struck anywhere hard
    /// enough to break: the dice tile the pane, all loose, every edge
    /// drawn exactly once. Small panes only in debug builds (each case
    /// validates thousands of pieces).
    #[test]
    fn tempered_dicing_gives_a_valid_fracture(
        pane in pane(),
        spot in spot(),
        seed in any::<u64>(),
    ) {
        let pane = if cfg!(debug_assertions) {
            Pane::new(pane.width.min(0.6), pane.height.min(0.6), pane.thickness)
        } else {
            pane
        }
        .with_glass(splitter::Glass::Tempered);
        let strike = Strike::new(place(&pane, spot), 150.0, seed);
        let fracture = Fracture::of(&pane, &strike, &Model::default()).unwrap();
        prop_assert!(fracture.strikes()[0].broke, "a 150 m/s strike did not break it");
        check(&fracture)?;
        prop_assert!(fracture.fragments().iter().all(|f| f.loose), "a piece is held");
        prop_assert!(fracture.fragments().len() > 100);
    }
}

/// One step of a sequence: a strike, or knocking the loose pieces out.
#[derive(Clone, Copy, Debug)]
enum Action {
    Strike(Spot, f64, u64),
    KnockOut,
}

fn action() -> impl Strategy<Value = Action> {
    prop_oneof![
        6 => (spot(), velocity(), any::<u64>()).prop_map(|(s, v, seed)| Action::Strike(s, v, seed)),
        1 => Just(Action::KnockOut),
    ]
}

/// Distance from `p` to the nearest edge of `f`'s outline, metres.
fn distance_to_outline(f: &splitter::Fragment, p: Point) -> f64 {
    std::iter::once(&f.outer)
        .chain(&f.holes)
        .flat_map(|r| (0..r.len()).map(move |i| (r[i], r[(i + 1) % r.len()])))
        .map(|(a, b)| {
            let ab = b - a;
            let t = ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
            (a + ab * t).distance(p)
        })
        .fold(f64::INFINITY, f64::min)
}

/// What one strike on a cracked pane must do to the pieces it did not hit.
fn check_strike(
    before: &[splitter::Fragment],
    fallen_before: usize,
    fracture: &Fracture,
) -> Result<(), TestCaseError> {
    let outcome = fracture.strikes().last().unwrap();
    let pane_area = fracture.pane().area();
    match outcome.hit {
        Hit::Hole => {
            prop_assert_eq!(fracture.fragments(), before, "a miss changed the pane");
            prop_assert!(!outcome.broke);
        }
        Hit::Loose { fragment } => {
            prop_assert!(before.iter().any(|f| f.id == fragment && f.loose));
            prop_assert!(fracture.fragments().iter().all(|f| f.id != fragment));
            prop_assert_eq!(fracture.fallen().len(), fallen_before + 1);
            prop_assert_eq!(fracture.fallen().last().unwrap().id, fragment);
        }
        Hit::Glass { fragment } => {
            prop_assert!(before.iter().any(|f| f.id == fragment && !f.loose));
            // Every other piece keeps its id and area, unless the strike
            // point was within snapping reach of its outline, or within a
            // laminated punch's disc (the projectile goes through whatever
            // lies under it).
            let model = fracture.model();
            let punched = fracture.pane().glass == Glass::Laminated
                && outcome.strike.velocity >= model.punch_velocity;
            let reach = if punched {
                model.projectile_radius + 1e-6
            } else {
                1e-6
            };
            for old in before.iter().filter(|f| f.id != fragment) {
                if distance_to_outline(old, outcome.strike.at) < reach {
                    continue;
                }
                let now = fracture.fragments().iter().find(|f| f.id == old.id);
                prop_assert!(now.is_some(), "fragment {} lost its id", old.id);
                let now = now.unwrap();
                prop_assert!(
                    (now.area - old.area).abs() <= 1e-9 * pane_area,
                    "fragment {} changed area from {} to {}",
                    old.id,
                    old.area,
                    now.area
                );
            }
            if !outcome.broke {
                prop_assert_eq!(fracture.fragments(), before);
            }
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(128))]

    /// Sequences of 1-10 strikes (and knock-outs) on one pane: every
    /// invariant holds after each step, misses change nothing, a loose
    /// piece struck falls out, and pieces a strike did not land on keep
    /// their ids.
    #[test]
    fn strike_sequences_keep_every_invariant(
        pane in pane(),
        glass in prop_oneof![Just(Glass::Annealed), Just(Glass::Laminated)],
        actions in prop::collection::vec(action(), 1..=10),
    ) {
        let pane = pane.with_glass(glass);
        run_sequence(&pane, &actions)?;
    }

    /// The same for tempered glass, on small panes (a diced pane has
    /// 18 000 pieces per square metre) and at velocities up to 120 m/s
    /// (it is 4.5 times as strong).
    #[test]
    fn tempered_strike_sequences_keep_every_invariant(
        (w, h, t) in (0.1f64..=0.35, 0.1f64..=0.35, 0.004f64..=0.012),
        actions in prop::collection::vec(tempered_action(), 1..=6),
    ) {
        let pane = Pane::new(w, h, t).with_glass(Glass::Tempered);
        run_sequence(&pane, &actions)?;
    }
}

fn tempered_action() -> impl Strategy<Value = Action> {
    prop_oneof![
        6 => (spot(), 0.0f64..=120.0, any::<u64>()).prop_map(|(s, v, seed)| Action::Strike(s, v, seed)),
        1 => Just(Action::KnockOut),
    ]
}

/// Applies `actions` to a fresh `pane`, checking every invariant after
/// each.
fn run_sequence(pane: &Pane, actions: &[Action]) -> Result<(), TestCaseError> {
    {
        let pane = pane.clone();
        let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
        for &action in actions {
            match action {
                Action::KnockOut => {
                    let fell = fracture.knock_out_loose();
                    prop_assert!(fell.iter().all(|f| f.loose));
                    prop_assert!(fracture.fragments().iter().all(|f| !f.loose));
                }
                Action::Strike(spot, v, seed) => {
                    let before = fracture.fragments().to_vec();
                    let fallen_before = fracture.fallen().len();
                    fracture
                        .strike(&Strike::new(place(&pane, spot), v, seed))
                        .unwrap();
                    check_strike(&before, fallen_before, &fracture)?;
                }
            }
            check(&fracture)?;
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(config(64))]

    /// Laminated glass punched again and again close to one spot (within
    /// 6 cm, so discs of 3.5 cm overlap old holes, often at the frame),
    /// with knock-outs between: a punch beside an old hole enlarges it, and
    /// every invariant holds after each step.
    #[test]
    fn laminated_punches_beside_old_holes_keep_every_invariant(
        pane in pane(),
        centre in spot(),
        hits in prop::collection::vec(
            ((-0.06f64..=0.06, -0.06f64..=0.06), 30.0f64..=40.0, any::<u64>(), any::<bool>()),
            1..=6,
        ),
    ) {
        let pane = pane.with_glass(Glass::Laminated);
        let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
        let c = place(&pane, centre);
        for ((dx, dy), v, seed, knock) in hits {
            let at = Point::new((c.x + dx).clamp(0.0, pane.width), (c.y + dy).clamp(0.0, pane.height));
            let before = fracture.fragments().to_vec();
            let fallen_before = fracture.fallen().len();
            let fallen_area: f64 = fracture.fallen().iter().map(|f| f.area).sum();
            fracture.strike(&Strike::new(at, v, seed)).unwrap();
            check_strike(&before, fallen_before, &fracture)?;
            check(&fracture)?;
            // What fell stays fallen, with its area.
            let now: f64 = fracture.fallen().iter().take(fallen_before).map(|f| f.area).sum();
            prop_assert!((now - fallen_area).abs() <= 1e-9 * pane.area());
            if knock {
                fracture.knock_out_loose();
                check(&fracture)?;
            }
        }
    }
}
