//! Named regression tests for the report's known issues, and for engine
//! bugs found while writing this suite.
//!
//! The bugs found here were fixed; their tests keep the exact inputs that
//! showed them.

use splitter::{
    Arrangement, BroadPhase, EdgeKind, Fracture, Fragment, Hit, Model, Pane, Point, Step, Strike,
    VertexId,
};
use std::collections::{BTreeSet, HashMap};

fn key(p: Point) -> (u64, u64) {
    (p.x.to_bits(), p.y.to_bits())
}

fn segment_key(a: Point, b: Point) -> [(u64, u64); 2] {
    let (a, b) = (key(a), key(b));
    if a <= b {
        [a, b]
    } else {
        [b, a]
    }
}

/// True when `p` is strictly inside `ring` (crossing number; `p` must not
/// lie on the ring).
fn inside(ring: &[Point], p: Point) -> bool {
    let mut odd = false;
    for i in 0..ring.len() {
        let (a, b) = (ring[i], ring[(i + 1) % ring.len()]);
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) {
            odd = !odd;
        }
    }
    odd
}

/// Every side of every ring of every fragment, with the fragment's id.
fn ring_sides(fragments: &[Fragment]) -> HashMap<[(u64, u64); 2], Vec<u32>> {
    let mut sides: HashMap<_, Vec<u32>> = HashMap::new();
    for f in fragments {
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            for i in 0..ring.len() {
                let k = segment_key(ring[i], ring[(i + 1) % ring.len()]);
                sides.entry(k).or_default().push(f.id);
            }
        }
    }
    sides
}

/// How many edges meet at each vertex position.
fn degrees(arrangement: &Arrangement) -> HashMap<(u64, u64), usize> {
    let mut d = HashMap::new();
    for e in arrangement.edges() {
        for v in [e.a, e.b] {
            *d.entry(key(arrangement.position(v))).or_default() += 1;
        }
    }
    d
}

/// Asserts that every vertex and every crack of `f` is on its pane.
fn assert_on_pane(f: &Fracture, what: &str) {
    let pane = f.pane();
    for (i, &p) in f.arrangement().vertices().iter().enumerate() {
        assert!(
            pane.contains(p),
            "{what}: vertex {i} at {p:?} is off the pane"
        );
    }
    for [a, b] in f.cracks() {
        assert!(
            pane.contains(a) && pane.contains(b),
            "{what}: crack {a:?}-{b:?}"
        );
    }
}

// --------------------------------------------------------------------------
// The report's multiples-of-90-degrees bug: axis-aligned cracks slipped
// through each other.

#[test]
fn axis_aligned_radials_and_rings_join_instead_of_slipping_through() {
    let pane = Pane::default();
    let mut arr = Arrangement::new(&pane, 0.08, BroadPhase::Grid).unwrap();
    let centre = pane.center();
    let origin = arr.insert_point(centre).unwrap();
    // Radials at exactly 0°, 90°, 180°, 270°, each with ring vertices at
    // 0.1, 0.2 and 0.3 m, grown the way the engine grows them.
    let dirs = [
        Point::new(1.0, 0.0),
        Point::new(0.0, 1.0),
        Point::new(-1.0, 0.0),
        Point::new(0.0, -1.0),
    ];
    let mut rings: Vec<Vec<VertexId>> = Vec::new();
    for d in dirs {
        let mut at = origin;
        let mut vertices = Vec::new();
        for r in [0.1, 0.2, 0.3] {
            let Step::Open(v) = arr.extend(at, centre + d * r) else {
                panic!("radial {d:?} blocked at {r}")
            };
            assert_eq!(arr.position(v), centre + d * r);
            vertices.push(v);
            at = v;
        }
        rings.push(vertices);
    }
    // Ring chords from each radial to its clockwise neighbour, aimed half
    // as far again: each must stop exactly on the neighbour's ring vertex.
    for i in 0..4 {
        let prev = (i + 3) % 4;
        for (k, (&from, &to)) in rings[i].iter().zip(&rings[prev]).enumerate() {
            let (p, target) = (arr.position(from), arr.position(to));
            let step = arr.extend(from, p + (target - p) * 1.5);
            assert_eq!(step, Step::Joined(to), "chord {i} ring {k}");
        }
    }
    // Axis-aligned cracks across the axis-aligned radials, inside the
    // innermost ring (|dx| + |dy| < 0.1 m): a horizontal crack crosses the
    // downward radial and must stop on it, splitting it exactly there;
    // likewise a vertical one across the rightward radial.
    let a = arr.insert_point(Point::new(0.68, 0.65)).unwrap();
    let Step::Joined(m) = arr.extend(a, Point::new(0.74, 0.65)) else {
        panic!("the horizontal crack slipped through the vertical radial")
    };
    assert_eq!(arr.position(m), Point::new(0.7, 0.65));
    let b = arr.insert_point(Point::new(0.75, 0.68)).unwrap();
    let Step::Joined(m) = arr.extend(b, Point::new(0.75, 0.74)) else {
        panic!("the vertical crack slipped through the horizontal radial")
    };
    assert_eq!(arr.position(m), Point::new(0.75, 0.7));
    // 4 radials × 3 segments, 12 chords, 2 crossings each splitting a
    // radial: 12 + 12 + 2 + 2 edges.
    assert_eq!(arr.crack_count(), 28);
    // Running exactly along an axis-aligned radial is blocked, not doubled.
    assert_eq!(arr.extend(origin, centre + dirs[0] * 0.05), Step::Blocked);
    // A diagonal through the centre joins the centre vertex.
    let c = arr.insert_point(Point::new(0.66, 0.66)).unwrap();
    assert_eq!(arr.extend(c, Point::new(0.74, 0.74)), Step::Joined(origin));
    arr.validate().unwrap();
}

#[test]
fn axis_aligned_cracks_meeting_end_on_and_at_the_frame_join() {
    let pane = Pane::new(1.0, 1.0, 0.006);
    let mut arr = Arrangement::new(&pane, 0.1, BroadPhase::Grid).unwrap();
    // A vertical crack from the bottom frame up to the middle.
    let bottom = arr.insert_point(Point::new(0.5, 0.0)).unwrap();
    let Step::Open(top) = arr.extend(bottom, Point::new(0.5, 0.5)) else {
        panic!()
    };
    // A horizontal crack ending exactly on it (a T) joins, splitting it.
    let left = arr.insert_point(Point::new(0.2, 0.25)).unwrap();
    let Step::Joined(t) = arr.extend(left, Point::new(0.5, 0.25)) else {
        panic!("the T-junction did not join")
    };
    assert_eq!(arr.position(t), Point::new(0.5, 0.25));
    // A horizontal crack aimed past the frame stops on it, exactly.
    let Step::Joined(f) = arr.extend(top, Point::new(3.0, 0.5)) else {
        panic!()
    };
    assert_eq!(arr.position(f), Point::new(1.0, 0.5));
    // ...and the same with the grid broad phase replaced by all pairs.
    let mut all = Arrangement::new(&pane, 0.1, BroadPhase::AllPairs).unwrap();
    let a = all.insert_point(Point::new(0.5, 0.2)).unwrap();
    assert!(matches!(all.extend(a, Point::new(0.5, 0.8)), Step::Open(_)));
    let b = all.insert_point(Point::new(0.2, 0.5)).unwrap();
    let Step::Joined(m) = all.extend(b, Point::new(0.8, 0.5)) else {
        panic!()
    };
    assert_eq!(all.position(m), Point::new(0.5, 0.5));
    arr.validate().unwrap();
    all.validate().unwrap();
}

// --------------------------------------------------------------------------
// Cracks ran past the frame.

/// Strike points at, and a few millimetres from, every edge and corner.
fn frame_points(pane: &Pane) -> Vec<Point> {
    let (w, h) = (pane.width, pane.height);
    let mut points = Vec::new();
    for gap in [0.0, 0.001, 0.003, 0.005] {
        points.extend([
            Point::new(gap, 0.5 * h),
            Point::new(w - gap, 0.37 * h),
            Point::new(0.61 * w, gap),
            Point::new(0.5 * w, h - gap),
            Point::new(gap, gap),
            Point::new(w - gap, gap),
            Point::new(w - gap, h - gap),
            Point::new(gap, h - gap),
        ]);
    }
    points
}

#[test]
fn cracks_never_run_past_the_frame() {
    let model = Model::splitter_2004();
    for pane in [Pane::default(), Pane::new(2.0, 0.5, 0.004)] {
        for at in frame_points(&pane) {
            for v in [40.0, 2000.0] {
                for seed in 0..3 {
                    let f = Fracture::of(&pane, &Strike::new(at, v, seed), &model).unwrap();
                    let what = format!("{pane:?} at {at:?}, {v} m/s, seed {seed}");
                    f.validate().unwrap_or_else(|e| panic!("{what}: {e}"));
                    assert!(f.strikes()[0].broke, "{what}");
                    assert_on_pane(&f, &what);
                }
            }
        }
    }
}

// --------------------------------------------------------------------------
// Dead ends inside loose pieces.

#[test]
fn a_dead_end_inside_a_loose_piece_is_listed_there_and_drawn_nowhere_else() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    // Loose pieces with a dead end inside are rare (about 1 strike in
    // 250 between 12 and 33 m/s); these inputs had one when this test was
    // written. Should a model change remove them all, search again.
    let cases = [
        (pane.center(), 20.0, 42),
        (pane.center(), 20.0, 90),
        (pane.center(), 16.0, 73),
        (pane.center(), 18.0, 72),
        (Point::new(0.3, 0.4), 20.0, 51),
        (Point::new(0.05, 0.7), 18.0, 66),
    ];
    let mut checked = 0;
    for (at, v, seed) in cases {
        let f = Fracture::of(&pane, &Strike::new(at, v, seed), &model).unwrap();
        f.validate().unwrap();
        let sides = ring_sides(f.fragments());
        let degree = degrees(f.arrangement());
        let listed: Vec<_> = f
            .fragments()
            .iter()
            .flat_map(|fr| {
                fr.cracks
                    .iter()
                    .map(move |&[a, b]| (segment_key(a, b), fr.id))
            })
            .collect();
        for fr in f.fragments().iter().filter(|fr| fr.loose) {
            for &[a, b] in &fr.cracks {
                let dead_end = degree[&key(a)] == 1 || degree[&key(b)] == 1;
                if !dead_end {
                    continue;
                }
                checked += 1;
                let k = segment_key(a, b);
                let what = format!(
                    "{at:?}, {v} m/s, seed {seed}, fragment {}: {a:?}-{b:?}",
                    fr.id
                );
                // Not a side of any ring, in any fragment.
                assert!(
                    !sides.contains_key(&k),
                    "{what} is also drawn as an outline"
                );
                // Listed exactly once, here.
                let owners: Vec<u32> = listed
                    .iter()
                    .filter(|(s, _)| *s == k)
                    .map(|&(_, id)| id)
                    .collect();
                assert_eq!(owners, vec![fr.id], "{what}");
                // And it lies inside this fragment: its midpoint is
                // inside the outline and outside every hole.
                let mid = (a + b) * 0.5;
                assert!(inside(&fr.outer, mid), "{what} lies outside its fragment");
                assert!(
                    fr.holes.iter().all(|h| !inside(h, mid)),
                    "{what} is in a hole"
                );
            }
        }
    }
    assert!(
        checked > 0,
        "no dead end inside a loose piece in the sample"
    );
}

// --------------------------------------------------------------------------
// Two holes joined by a crack.

/// The hand-built case: two square holes joined corner to corner.
#[test]
fn two_holes_joined_corner_to_corner_build_a_valid_arrangement() {
    // Fragments are built only inside `Fracture` (there is no public way
    // to turn a hand-built `Arrangement` into fragments), so this checks the
    // arrangement alone; `two_webs_bridged_by_a_crack_...` below covers the
    // fragments through real strikes.
    let pane = Pane::default();
    let mut arr = Arrangement::new(&pane, 0.08, BroadPhase::Grid).unwrap();
    let square = |arr: &mut Arrangement, x: f64, y: f64, s: f64| -> Vec<VertexId> {
        let start = arr.insert_point(Point::new(x, y)).unwrap();
        let mut corners = vec![start];
        let mut at = start;
        for p in [
            Point::new(x + s, y),
            Point::new(x + s, y + s),
            Point::new(x, y + s),
        ] {
            let Step::Open(v) = arr.extend(at, p) else {
                panic!("square side to {p:?} blocked")
            };
            corners.push(v);
            at = v;
        }
        assert_eq!(arr.extend(at, Point::new(x, y)), Step::Joined(start));
        corners
    };
    let a = square(&mut arr, 0.3, 0.3, 0.2);
    let b = square(&mut arr, 0.8, 0.8, 0.2);
    // Upper-right corner of A to lower-left corner of B.
    assert_eq!(arr.extend(a[2], arr.position(b[0])), Step::Joined(b[0]));
    assert_eq!(arr.crack_count(), 9);
    // Joining them again is refused: the edge exists.
    assert_eq!(arr.extend(a[2], arr.position(b[0])), Step::Blocked);
    arr.validate().unwrap();
}

fn find(parent: &mut [usize], mut x: usize) -> usize {
    while parent[x] != x {
        parent[x] = parent[parent[x]];
        x = parent[x];
    }
    x
}

/// The most holes of `f` that one connected tree of its internal cracks
/// touches.
fn holes_bridged(f: &Fragment) -> usize {
    let mut index: HashMap<(u64, u64), usize> = HashMap::new();
    let mut pairs = Vec::new();
    for &[a, b] in &f.cracks {
        let n = index.len();
        let i = *index.entry(key(a)).or_insert(n);
        let n = index.len();
        let j = *index.entry(key(b)).or_insert(n);
        pairs.push((i, j));
    }
    let mut parent: Vec<usize> = (0..index.len()).collect();
    for (i, j) in pairs {
        let (a, b) = (find(&mut parent, i), find(&mut parent, j));
        parent[a] = b;
    }
    let mut holes: HashMap<usize, BTreeSet<usize>> = HashMap::new();
    for (h, ring) in f.holes.iter().enumerate() {
        for p in ring {
            if let Some(&i) = index.get(&key(*p)) {
                holes.entry(find(&mut parent, i)).or_default().insert(h);
            }
        }
    }
    holes.values().map(|s| s.len()).max().unwrap_or(0)
}

#[test]
fn two_webs_bridged_by_a_crack_stay_two_holes_of_one_fragment() {
    // Two compact 40 m/s webs (no bending cracks, about 6 cm across) punch
    // two holes in the held pane; a soft strike between them (on the
    // cracked pane, so weaker than intact glass) sends bending
    // cracks into both, so the held fragment has two holes joined by a
    // chain of internal cracks. The bridge must be listed in the fragment's
    // `cracks`, the holes must stay two simple rings (not one ring running
    // along the bridge twice), and the area must still add up.
    let pane = Pane::default();
    let model = Model::splitter_2004();
    let mut bridged = 0;
    for seed in 0..40 {
        let mut f = Fracture::new(&pane, &model).unwrap();
        f.strike(&Strike::new(Point::new(0.55, 0.7), 40.0, 1))
            .unwrap();
        f.strike(&Strike::new(Point::new(0.85, 0.7), 40.0, 2))
            .unwrap();
        // Cracked glass breaks at about half its intact limit: 6 m/s
        // gives a crack energy of a few m/s, so a few bending cracks.
        f.strike(&Strike::new(Point::new(0.7, 0.7), 6.0, seed))
            .unwrap();
        f.validate().unwrap_or_else(|e| panic!("seed {seed}: {e}"));
        let sides = ring_sides(f.fragments());
        for fr in f.fragments() {
            if fr.holes.len() < 2 || holes_bridged(fr) < 2 {
                continue;
            }
            bridged += 1;
            assert!(
                !fr.loose,
                "seed {seed}: the bridged fragment is held by the frame"
            );
            let rings: f64 = splitter::ring_area(&fr.outer)
                + fr.holes.iter().map(|h| splitter::ring_area(h)).sum::<f64>();
            assert!((rings - fr.area).abs() <= 1e-12 * pane.area());
            assert!((fr.triangles.area() - fr.area).abs() <= 1e-6 * fr.area);
            for &[a, b] in &fr.cracks {
                assert!(
                    !sides.contains_key(&segment_key(a, b)),
                    "seed {seed}: bridge drawn twice"
                );
            }
            // The holes do not share a vertex: the bridge is not folded
            // into a ring.
            let mut seen = BTreeSet::new();
            for ring in &fr.holes {
                for p in ring {
                    assert!(seen.insert(key(*p)), "seed {seed}: holes share {p:?}");
                }
            }
        }
    }
    assert!(
        bridged >= 3,
        "only {bridged} bridged configurations in the sample"
    );
}

// --------------------------------------------------------------------------
// Strikes exactly on the edge and exactly on the corner.

#[test]
fn a_strike_exactly_on_an_edge_starts_its_cracks_on_the_frame() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for at in [
        Point::new(0.0, 0.7),
        Point::new(1.4, 0.7),
        Point::new(0.7, 0.0),
        Point::new(0.7, 1.4),
    ] {
        for v in [6.0, 10.0, 16.0, 25.0, 40.0, 2000.0] {
            for seed in 0..4 {
                let f = Fracture::of(&pane, &Strike::new(at, v, seed), &model).unwrap();
                let what = format!("{at:?}, {v} m/s, seed {seed}");
                f.validate().unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_on_pane(&f, &what);
                if !f.strikes()[0].broke {
                    continue;
                }
                // On an edge one radial of every pair points into the pane,
                // so a break always cracks, from the strike point.
                assert!(f.cracks().count() > 0, "{what}: broke without a crack");
                let arr = f.arrangement();
                let frame_here = arr.edges().iter().any(|e| {
                    e.kind == EdgeKind::Frame
                        && (arr.position(e.a) == at || arr.position(e.b) == at)
                });
                assert!(frame_here, "{what}: the frame is not split at the strike");
                assert!(
                    f.cracks().any(|[a, b]| a == at || b == at),
                    "{what}: no crack starts at the strike"
                );
            }
        }
    }
}

#[test]
fn a_strike_exactly_on_a_corner_gives_a_valid_fracture() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for at in pane.corners() {
        for v in [6.0, 10.0, 16.0, 25.0, 40.0, 2000.0] {
            for seed in 0..4 {
                let f = Fracture::of(&pane, &Strike::new(at, v, seed), &model).unwrap();
                let what = format!("{at:?}, {v} m/s, seed {seed}");
                f.validate().unwrap_or_else(|e| panic!("{what}: {e}"));
                assert_on_pane(&f, &what);
                // The corner is the corner vertex, not a new one beside it.
                let at_corner = f.arrangement().vertices().iter().filter(|&&p| p == at);
                assert_eq!(at_corner.count(), 1, "{what}");
                // With many radials some point into the pane.
                if f.strikes()[0].radials >= 8 {
                    assert!(f.cracks().any(|[a, b]| a == at || b == at), "{what}");
                }
            }
        }
    }
}

// --------------------------------------------------------------------------
// Engine bugs found by this suite (fixed).

/// A strike exactly on a corner with a lone pair of radials (crack energy
/// below 2) aims both off the pane about half the time. It used to report
/// `broke: true` with an intact pane; now `broke` means a crack was made.
#[test]
fn a_strike_on_a_corner_whose_cracks_all_miss_the_glass_does_not_break_it() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    // Default pane, (0, 0), 5.5 m/s: seeds 4, 7, 12, 16, 17 and 19 of 0..20
    // have positive crack energy (0.3–2.7) but aim their one pair of
    // radials off the pane. Every strike reports `broke` exactly when it
    // made a crack.
    let mut missed = 0;
    for seed in 0..20 {
        let f = Fracture::of(&pane, &Strike::new(Point::new(0.0, 0.0), 5.5, seed), &model).unwrap();
        let outcome = &f.strikes()[0];
        assert_eq!(outcome.broke, f.cracks().count() > 0, "seed {seed}");
        if outcome.decision.unwrap().energy > 0.0 && !outcome.broke {
            missed += 1;
            assert_eq!(f.fragments().len(), 1);
        }
    }
    assert!(missed >= 6, "expected the known misses, got {missed}");
}

/// A crack vertex is left closer than the arrangement's tolerance to a frame
/// edge without being put on it (0.06, 0.1 and 0.02 tolerances away; found
/// by `properties.rs` at about 1 case in 100 000). The
/// triangulator's integer grid (tolerance/8) then rounds it onto the frame,
/// so its sliver fragment loses a triangle and `validate()` fails with
/// "triangles cover ... of ...".
///
/// In the first case a ring chord joins the bottom frame at a shallow angle
/// (about 2°); a later chord crosses it 2.9e-7 m (1.75 tolerances) from that
/// junction, too far to snap to the junction vertex, but only 9.7e-9 m from
/// the frame, and the crack is split there.
#[test]
fn no_vertex_is_left_within_the_tolerance_of_the_frame() {
    let cases = [
        // (width, height, x, y, velocity, seed, step scale)
        (
            1.1699281234671683,
            1.200049145264552,
            0.61460764058598,
            0.0017593804201503419,
            34.77960473608393,
            4483698671503069823,
            1.0,
        ),
        (
            2.391482997417717,
            1.4533693230700975,
            2.3876705774005775,
            0.20503984317519433,
            31.09850545594557,
            7900831530894837193,
            0.25,
        ),
        // A bending crack meeting the top frame far from the strike.
        (
            1.6979672080004073,
            2.149085847608756,
            1.694047878702895,
            2.1443749191069625,
            23.14196009640365,
            2631555725850635442,
            1.0,
        ),
    ];
    let mut broken = Vec::new();
    for (w, h, x, y, v, seed, scale) in cases {
        let pane = Pane::new(w, h, 0.003);
        let model = Model::splitter_2004().with_step_scale(scale);
        let f = Fracture::of(&pane, &Strike::new(Point::new(x, y), v, seed), &model).unwrap();
        let what = format!("{w}×{h} at ({x}, {y}), {v} m/s, seed {seed}, step scale {scale}");
        let tol = f.arrangement().tolerance();
        for &p in f.arrangement().vertices() {
            for d in [p.x, w - p.x, p.y, h - p.y] {
                if d != 0.0 && d <= tol {
                    broken.push(format!(
                        "{what}: vertex {p:?} is {d:e} m from the frame (tolerance {tol:e})"
                    ));
                }
            }
        }
        if let Err(e) = f.validate() {
            broken.push(format!("{what}: {e}"));
        }
    }
    assert!(broken.is_empty(), "{}", broken.join("\n"));
}

// The report's open question: a piece that hangs on by a shred.
#[test]
fn a_piece_hanging_by_a_shred_is_loose_and_a_moderate_strike_knocks_it_out() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    let mut shreds = 0;
    for seed in 0..60 {
        let at = Point::new(0.15 + 0.01 * (seed % 10) as f64, 0.5);
        let f = Fracture::of(&pane, &Strike::new(at, 25.0, seed), &model).unwrap();
        for fr in f.fragments() {
            let required = splitter::required_contact(&model, &pane, fr.area);
            // Held exactly when the frame contact is long enough.
            assert_eq!(
                fr.loose,
                fr.frame_contact < required || fr.frame_contact == 0.0
            );
            if !(fr.loose && fr.frame_contact > 0.0) {
                continue;
            }
            shreds += 1;
            // Strike it in the middle of its largest triangle.
            let [a, b, c] = fr
                .triangles
                .iter()
                .max_by(|s, t| area(s).total_cmp(&area(t)))
                .unwrap();
            let inside = (a + b + c) * (1.0 / 3.0);
            let mut g = f.clone();
            let outcome = g.strike(&Strike::new(inside, 5.0, 99)).unwrap().clone();
            assert_eq!(outcome.hit, Hit::Loose { fragment: fr.id });
            assert!(g.fallen().iter().any(|x| x.id == fr.id));
            g.validate().unwrap();
        }
    }
    assert!(shreds >= 3, "only {shreds} shreds in the sample");
}

fn area([a, b, c]: &[Point; 3]) -> f64 {
    0.5 * (*b - *a).cross(*c - *a)
}

// Found by `PROPTEST_CASES=1500 cargo test --release --test properties
// sequences`: two laminated punches at the frame left a vertex 1.2e-7 m
// (under half the tolerance) from an edge while the arrangement still
// claimed to be well separated. The second disc's side crossed a crack
// 0.9 µm before its corner; the last bit, from the crossing to the corner,
// ran at a small angle beside the crack it started from, and `extend`
// never tests the edges at a segment's start. It now notes the clearance
// to them too (`Arrangement::note_fan`).
#[test]
fn two_laminated_punches_at_the_frame_keep_the_separation_claim() {
    let pane = Pane::new(0.966842142101533, 2.978860545335279, 0.003)
        .with_glass(splitter::Glass::Laminated);
    let model = Model::splitter_2004();
    let mut f = Fracture::new(&pane, &model).unwrap();
    let first = Point::new(0.0, 0.5931472106388177 * pane.height);
    f.strike(&Strike::new(first, 32.412209068786716, 270180912200602116))
        .unwrap();
    f.validate().unwrap();
    let second = Point::new(
        0.763615374057476 * pane.width,
        pane.height - 0.0026644243041492608,
    );
    f.strike(&Strike::new(
        second,
        34.97255204338885,
        12100385326390703546,
    ))
    .unwrap();
    f.validate().unwrap();
}

// The flag gates the triangulator's fast path, so noting clearance must
// stay honest without being timid: the benchmark's strikes (the centre of
// the default pane, 20 and 40 m/s, seeds 0..200) all keep the claim.
#[test]
fn ordinary_annealed_strikes_stay_well_separated() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for v in [20.0, 40.0] {
        for seed in 0..200 {
            let f = Fracture::of(&pane, &Strike::new(pane.center(), v, seed), &model).unwrap();
            assert!(
                f.arrangement().is_well_separated(),
                "{v} m/s, seed {seed}: not well separated"
            );
        }
    }
}

// Found by `PROPTEST_CASES=3000 cargo test --release --test properties
// laminated_punches` while making a punch beside an old hole enlarge it:
// the second disc's outline runs along the frame, then two sides lie wholly
// in the first hole (at the corner). The cut carried the vertex it had
// reached over those two sides and went on from it straight across the
// hole, splitting fallen pieces: the pieces in place and those that fell
// overlapped by 0.94 cm².
#[test]
fn a_punch_whose_outline_crosses_an_old_hole_does_not_cut_across_it() {
    let pane = Pane::new(0.3, 0.3, 0.003).with_glass(splitter::Glass::Laminated);
    let mut f = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let first = Point::new(0.001, 0.0020806141450844203);
    f.strike(&Strike::new(first, 30.0, 0)).unwrap();
    f.knock_out_loose();
    let (fallen, old_hole) = (f.fallen().to_vec(), fallen_area(&f));
    let second = first + Point::new(0.024365081329873906, 0.030140821325021327);
    f.strike(&Strike::new(second, 30.0, 0)).unwrap();
    f.validate().unwrap();
    // They may gain vertices where the new cut ends on them, no more.
    assert_eq!(f.fallen().len(), fallen.len());
    for (now, old) in f.fallen().iter().zip(&fallen) {
        assert_eq!(now.id, old.id);
        assert!(
            (now.area - old.area).abs() < 1e-15,
            "fallen piece {} changed",
            old.id
        );
    }
    f.knock_out_loose();
    f.validate().unwrap();
    assert!(fallen_area(&f) > 1.5 * old_hole);
}

fn fallen_area(f: &Fracture) -> f64 {
    f.fallen().iter().map(|p| p.area).sum()
}

// --------------------------------------------------------------------------
// Found by an independent random campaign (issue 15; every case is in
// crates/splitter-campaign/tests/data/failing-cases.txt) and by our own
// (`splitter-campaign`). Panes thinner than half a millimetre were accepted
// then; they are replayed here at 0.5 mm (the thickness changes only
// masses).

/// Strikes `pane` with each `(x, y, velocity, seed)` in order, knocking the
/// loose pieces out after the strikes listed in `knock_out_after`, and
/// validates after every step.
fn replay(pane: Pane, strikes: &[(f64, f64, f64, u64)], knock_out_after: &[usize]) -> Fracture {
    let mut f = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    for (i, &(x, y, v, seed)) in strikes.iter().enumerate() {
        f.strike(&Strike::new(Point::new(x, y), v, seed)).unwrap();
        f.validate()
            .unwrap_or_else(|e| panic!("after strike {i}: {e}"));
        if knock_out_after.contains(&i) {
            f.knock_out_loose();
            f.validate()
                .unwrap_or_else(|e| panic!("after knocking out after strike {i}: {e}"));
        }
    }
    f
}

// A second strike on a crack vertex of the first, with the same seed, grew
// a radial at a hair's angle beside an old one from that vertex: within
// the tolerance of it all along, it could not be told from it, and the
// ring vertices put along it crossed it by rounding. A crack that runs
// along an edge at its start within the tolerance is now refused, as one
// exactly along it always was (`fan_overlaps` in arrangement/clearance.rs).
#[test]
fn a_radial_within_the_tolerance_of_an_old_one_from_the_same_vertex_is_refused() {
    let pane = Pane::new(
        0.052244748381573454,
        0.04577745311394728,
        0.0017706785102342439,
    );
    let seed = 5907123245575655448;
    replay(
        pane,
        &[
            (
                0.02805676908513766,
                0.028845185851066112,
                1846.4657957058164,
                seed,
            ),
            (
                0.02802473812293276,
                0.028856968232772194,
                781.6115283700208,
                seed,
            ),
        ],
        &[],
    );
}

// A crack from a vertex with another vertex 1.006 tolerances beside it
// ran to a vertex it hit 5 tolerances on and crossed that vertex's edge:
// the check that the new edge crosses nothing looked only at edges near
// its far end. It now looks at every edge gathered along it.
#[test]
fn a_crack_from_beside_an_old_vertex_does_not_cross_its_edges() {
    let pane = Pane::new(0.01, 1.0, 0.0006414827724212374);
    replay(
        pane,
        &[
            (0.005, 0.5, 1061.1996578454873, 5259766673066901652),
            (
                0.0051214389465100915,
                0.5000102507076608,
                921.9446108657734,
                3313328365229997004,
            ),
        ],
        &[],
    );
}

// A strike on a pane corner sent a radial down at 1e-8 rad beside the
// frame: its ring vertices lay a twentieth of the tolerance from the frame,
// the triangulator's grid put them on it, and the sliver between lost 1.7 %
// of its area. Ring vertices within half the tolerance of another edge are
// now left out (`Arrangement::subdivide`).
#[test]
fn ring_vertices_are_not_put_beside_an_edge_at_a_small_angle() {
    let side = 1.6772226314148164;
    let pane = Pane::new(side, side, 0.013783527377142885).with_glass(splitter::Glass::Laminated);
    let f = replay(
        pane,
        &[(side, side, 1792.559363030763, 9623760797635796469)],
        &[],
    );
    // The claim holds: nothing sits within half the tolerance of an edge.
    assert!(f.arrangement().is_well_separated());
}

// A laminated punch at 1e-9 m from a pane corner, beside an old hole: a
// vertex of its outline lay 1/18 of a tolerance from the frame, rounding
// to the triangulator's grid made a triangle of the ring degenerate, and
// i_triangle's repair dropped it (the fragment lost 8e-5 of its area). A
// shape the repair would change is now triangulated on a grid of its own.
#[test]
fn a_shape_the_panes_grid_collapses_is_triangulated_on_its_own_grid() {
    let pane = Pane::new(0.04953926527533561, 0.04035507321937084, 0.0005)
        .with_glass(splitter::Glass::Laminated);
    replay(
        pane,
        &[
            (
                0.024769632637667804,
                0.02017753660968542,
                734.7349496319329,
                10955018455746687150,
            ),
            (7.681511546919328e-10, 5e-10, 2000.0, 9954924221379080879),
        ],
        &[0],
    );
}

// A second hard strike at the same point and seed on a small laminated
// pane: every radial ran along an old one and the punched disc (larger
// than the pane) only along old cracks and the frame, so nothing new was
// cut, the strike did not count as a break, and the pieces inside the
// disc were never set loose. They now are.
#[test]
fn a_punch_that_cuts_nothing_new_still_lets_its_pieces_fall() {
    let pane = Pane::new(0.010900931860288897, 0.011697677289686948, 0.0005)
        .with_glass(splitter::Glass::Laminated);
    let (x, y, seed) = (
        0.0011967850872228116,
        0.004964697724134354,
        6918014613706040269,
    );
    let f = replay(
        pane,
        &[
            (x, y, 22.87571417529986, seed),
            (x, y, 863.6383108298569, seed),
        ],
        &[],
    );
    assert!(!f.strikes()[1].broke);
    assert!(
        f.fragments().iter().all(|p| p.loose),
        "the disc covers the pane"
    );
}

// Found by our campaign (seed 2, case 418): a punch whose first side was
// refused left its first corner a vertex on no edge. The grid lists only
// edges, so the last side, ending at that very corner, did not see it and
// put a second vertex on top of it. Vertices on no edge are now met like
// any other.
#[test]
fn a_crack_ending_at_a_vertex_on_no_edge_joins_it() {
    let pane = Pane::new(100.0, 31.949636373792977, 0.004005520564641219)
        .with_glass(splitter::Glass::Laminated);
    let (x, y) = (34.83142560454351, 15.161660982616013);
    replay(
        pane,
        &[
            (x, y, 23.461222361251753, 600229935576517793),
            (x, y, 2000.0, 0),
        ],
        &[],
    );
}

// Found by our campaign (seed 2, case 2542): a crack whose first hit was
// crowded was moved onto a vertex four tolerances away, and the edge to it
// passed 4e-19 m from another vertex: a fragment of 4e-23 m² whose one
// triangle's centre fell outside it. An edge that would pass that near a
// vertex is now refused.
#[test]
fn a_crack_moved_onto_a_vertex_does_not_pass_beside_another() {
    let pane = Pane::new(39.25159907067792, 0.3925159907067792, 0.0006491477814069757);
    let f = replay(
        pane,
        &[
            (
                0.0,
                0.3925159907067792,
                23.423151143198766,
                12663771776745507694,
            ),
            (
                0.0,
                0.22617642177628883,
                25.3569162520973,
                11782559747347981193,
            ),
            (
                2.9027362476280313e-5,
                0.22619504470603186,
                26.966042549716782,
                0,
            ),
        ],
        &[],
    );
    let tol = f.arrangement().tolerance();
    let smallest = f
        .fragments()
        .iter()
        .map(|p| p.area)
        .fold(f64::INFINITY, f64::min);
    assert!(smallest > tol * tol, "a sliver of {smallest:e} m²");
}

// The independent campaign's panes went down to 2.2e-308 m thick, giving
// subnormal shard masses and inertias that were not positive definite.
#[test]
fn panes_thinner_than_half_a_millimetre_are_refused() {
    for thickness in [0.000_499_999, 1e-4, 2.2250738585072014e-308, 5e-324] {
        let pane = Pane::new(1.0, 1.0, thickness);
        let e = Fracture::new(&pane, &Model::splitter_2004()).unwrap_err();
        assert!(e.to_string().contains("0.5 to 100 mm"), "{e}");
    }
    let thinnest = Pane::new(0.01, 0.01, splitter::MIN_THICKNESS);
    let f = Fracture::of(
        &thinnest,
        &Strike::new(Point::new(0.005, 0.005), 60.0, 1),
        &Model::splitter_2004(),
    )
    .unwrap();
    f.validate().unwrap();
    assert!(f
        .shards()
        .all(|s| s.mass.mass.is_normal() && s.mass.inertia[2][2].is_normal()));
}

// Tempered dicing aimed its spacing at `max_dice_pieces`, but the denser
// pieces around the origin overshot it by up to a tenth (272 535 pieces on
// a 1 m × 15.8 m × 1.25 mm pane). The cap now holds.
#[test]
fn tempered_dicing_makes_no_more_pieces_than_the_cap() {
    let mut model = Model::splitter_2004();
    model.max_dice_pieces = 2_000;
    let pane = Pane::new(0.3, 0.4, 0.0005).with_glass(splitter::Glass::Tempered);
    let mut f = Fracture::new(&pane, &model).unwrap();
    let outcome = f
        .strike(&Strike::new(Point::new(0.1, 0.1), 150.0, 3))
        .unwrap();
    assert!(outcome.broke);
    f.validate().unwrap();
    let pieces = f.fragments().len();
    assert!((1_500..=2_000).contains(&pieces), "{pieces} pieces");
}

// Found by our campaign (seed 16, case 8893): a hard laminated strike
// 1.03 tolerances from an old crack vertex. A radial from the new origin
// passed 0.41 tolerances beside that vertex, too near its start along the
// segment to count as its hit, and was added as clear, while the
// arrangement kept claiming to be well separated. `extend` now drops the
// claim there (the triangles then go through i_triangle's repair).
#[test]
fn a_strike_just_over_the_tolerance_from_a_crack_vertex_keeps_the_separation_claim() {
    let side = 1.432175346372299;
    let pane = Pane::new(side, side, 0.1).with_glass(splitter::Glass::Laminated);
    replay(
        pane,
        &[
            (side, 0.7820884911106029, 13.394406567525396, 0),
            (
                0.6270493566606908,
                1.1757453705679417,
                43.41752678558002,
                u64::MAX,
            ),
        ],
        &[],
    );
}

// Found by our campaign (seed 16, cases 43808 and 57721; seed 17, cases
// 7214 and 14377; seed 16, case 73061): a laminated punch at or within
// 1e-8 m of a corner or an edge of a small pane, after an earlier punch
// whose piece fell. The disc's corners off the pane are moved onto the
// frame, so some of its sides lie along the frame. Each side's cut starts
// from the vertex the last one reached, which may be up to the reach (two
// tolerances) off this side's start: from a corner just off the frame, the
// tear along a side on the frame ran a few nanometres inside the pane for
// the whole side, through the fallen piece lying along the frame, and cut
// slivers off it. The hole's face then changed, was taken for a new piece
// in place, and its area counted twice. A side along the frame now cuts
// nothing (`punch::cut`).
#[test]
fn a_punch_side_along_the_frame_cuts_nothing_even_from_a_corner_just_off_it() {
    let laminated =
        |w: f64, h: f64, t: f64| Pane::new(w, h, t).with_glass(splitter::Glass::Laminated);
    let side = 0.033043982544196354;
    let cases = [
        // Along the top edge, from 8.2e-9 m below the top right corner.
        (
            laminated(0.03907896878490954, 0.02748891934899439, 0.0005),
            vec![
                (
                    0.0020264871209057112,
                    0.025838809503877076,
                    41.544015945351276,
                    673919935593021260,
                ),
                (
                    0.03907896862666985,
                    0.027488911163946635,
                    48.702676756256935,
                    0,
                ),
            ],
            vec![0],
        ),
        // Across the bottom left corner, from 8.0e-9 m above it.
        (
            laminated(side, side, 0.0013861835513355606),
            vec![
                (
                    0.0,
                    0.02444100165983986,
                    701.7961133446489,
                    15497156786986852418,
                ),
                (0.013635101972875529, 0.003969088235719047, 2000.0, u64::MAX),
                (
                    0.025179806980927484,
                    8.03442652244442e-9,
                    32.81985176754605,
                    u64::MAX,
                ),
            ],
            vec![],
        ),
    ];
    for (pane, strikes, knock_out_after) in cases {
        let (last, earlier) = strikes.split_last().unwrap();
        let mut f = replay(pane.clone(), earlier, &knock_out_after);
        let hole: f64 = f.fallen().iter().map(|p| p.area).sum();
        assert!(hole > 0.5 * pane.area(), "the earlier punch's piece fell");
        let (x, y, v, seed) = *last;
        let outcome = f.strike(&Strike::new(Point::new(x, y), v, seed)).unwrap();
        assert!(
            matches!(outcome.hit, Hit::Glass { .. }),
            "{:?}",
            outcome.hit
        );
        f.validate().unwrap();
        let still: f64 = f.fallen().iter().map(|p| p.area).sum();
        assert!(
            (still - hole).abs() <= 1e-9 * pane.area(),
            "the hole's pieces lost {:e} m²",
            hole - still
        );
        let in_place: f64 = f.fragments().iter().map(|p| p.area).sum();
        assert!((in_place + still - pane.area()).abs() <= 1e-9 * pane.area());
    }
}

// Two strikes within 2.4e-7 m of the corner of a 1.64 × 1.07 m annealed
// pane (seed-18 campaign case 2627): a radial left the corner at 2.6° to
// the left side, and its first vertex, 2.4e-7 m up it, lay 1.1e-8 m from
// that side: less than a grid step of the triangulator (2.5e-8 m here), so
// on the grid it fell on the side, and the sliver between side and crack
// (6e-9 m²) was dropped. A fragment as large as the pane has no finer grid
// of its own: such a shape is now triangulated on its exact vertices.
#[test]
fn a_narrow_corner_of_a_large_fragment_keeps_its_sliver() {
    let pane = Pane::new(1.6425345864593226, 1.0722776275476225, 0.1);
    let f = replay(
        pane,
        &[
            (
                4.3718526289275883e-8,
                4.777762127835734e-9,
                363.08282198807103,
                u64::MAX,
            ),
            (
                8.466020773136674e-9,
                2.4019887887503146e-7,
                7.812776685256246,
                15637230510470553057,
            ),
        ],
        &[],
    );
    // The case still has what made it fail: a ring vertex off the left
    // side by less than the triangulator's grid step (an eighth of the
    // tolerance), beside the corner.
    let step = f.arrangement().tolerance() / 8.0;
    let wedge = f.fragments().iter().find(|fr| {
        fr.outer
            .iter()
            .any(|p| p.x > 0.0 && p.x < 0.5 * step && p.y < 20.0 * step)
    });
    let wedge = wedge.expect("a ring vertex within half a grid step of the left side");
    let covered = wedge.triangles.area();
    assert!(
        (covered - wedge.area).abs() <= 1e-12 * wedge.area,
        "triangles cover {covered} of {} m²",
        wedge.area
    );
}
