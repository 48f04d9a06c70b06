//! When the cracks form: `Fracture::crack_times` against the geometry.
//!
//! The times are checked against what can be computed from the cracks
//! alone: each grown segment takes its length over the crack speed and
//! starts where the crack it continues ended (so the times never decrease
//! along a crack), no point is reached sooner than a straight run from the
//! impact allows (nor sooner than the shortest way along the cracks), and
//! the last time is the longest way along the crack tree over the speed.

use splitter::{Fracture, Glass, Model, Pane, Point, Segment, Strike};
use std::collections::{BTreeMap, BinaryHeap};

/// Relative slack for sums of a few hundred f64 lengths.
const SLACK: f64 = 1e-9;

/// One strike's crack segments with their times and strikes.
struct Timed {
    segments: Vec<Segment>,
    times: Vec<[f64; 2]>,
    strikes: Vec<u32>,
}

fn timed(f: &Fracture) -> Timed {
    let t = Timed {
        segments: f.cracks().collect(),
        times: f.crack_times().collect(),
        strikes: f.crack_strikes().collect(),
    };
    assert_eq!(t.segments.len(), t.times.len(), "one time pair per segment");
    assert_eq!(t.segments.len(), t.strikes.len(), "one strike per segment");
    t
}

fn struck(pane: Pane, hits: &[(Point, f64, u64)]) -> Fracture {
    let mut f = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    for &(at, v, seed) in hits {
        f.strike(&Strike::new(at, v, seed)).unwrap();
    }
    f.validate().unwrap();
    f
}

fn close(a: f64, b: f64, scale: f64) -> bool {
    (a - b).abs() <= SLACK * scale.max(1e-6)
}

/// Grown cracks (annealed, laminated without a punch): every segment
/// starts at the impact at time 0, or where another segment of its strike
/// ends at the same time, and takes its length over the speed. Returns the
/// longest way along the crack tree (metres) to the end of each segment.
fn check_tree(t: &Timed, strike: u32, impact: Point, speed: f64, scale: f64) -> Vec<f64> {
    let mine: Vec<usize> = (0..t.segments.len())
        .filter(|&i| t.strikes[i] == strike)
        .collect();
    assert!(!mine.is_empty(), "strike {strike} grew no cracks");
    // Where each segment ends, to find the one a segment continues.
    let mut ends: BTreeMap<(u64, u64), Vec<usize>> = BTreeMap::new();
    let key = |p: Point| (p.x.to_bits(), p.y.to_bits());
    for &i in &mine {
        ends.entry(key(t.segments[i][1])).or_default().push(i);
    }
    let mut parent = vec![None; t.segments.len()];
    for &i in &mine {
        let [p0, p1] = t.segments[i];
        let [t0, t1] = t.times[i];
        assert!(t1 >= t0, "segment {i}: time runs backwards ({t0} → {t1})");
        let length = p0.distance(p1);
        assert!(
            close(t1 - t0, length / speed, scale / speed),
            "segment {i}: {} s for {length} m at {speed} m/s",
            t1 - t0
        );
        if p0.distance(impact) <= 1e-6 && t0 == 0.0 {
            continue; // a radial, from the impact
        }
        let from = ends.get(&key(p0)).and_then(|c| {
            c.iter()
                .find(|&&j| j != i && close(t.times[j][1], t0, scale / speed))
        });
        let Some(&j) = from else {
            panic!(
                "segment {i} starts at {p0:?} at {t0} s, where no crack of its strike ended then"
            );
        };
        parent[i] = Some(j);
    }
    // The way along the tree to each segment's end.
    let mut way = vec![f64::NAN; t.segments.len()];
    for &i in &mine {
        let mut chain = vec![i];
        while let Some(j) = parent[*chain.last().unwrap()] {
            assert!(chain.len() <= mine.len(), "the cracks' parents make a loop");
            if !way[j].is_nan() {
                break;
            }
            chain.push(j);
        }
        for &k in chain.iter().rev() {
            let before = parent[k].map_or(0.0, |j| way[j]);
            let [p0, p1] = t.segments[k];
            way[k] = before + p0.distance(p1);
        }
    }
    way
}

/// No end of a segment of `strike` is reached before a straight run from
/// `impact` at `speed` could get there.
fn check_straight_line(t: &Timed, strike: u32, impact: Point, speed: f64) {
    for i in (0..t.segments.len()).filter(|&i| t.strikes[i] == strike) {
        for end in 0..2 {
            let p = t.segments[i][end];
            let earliest = p.distance(impact) / speed;
            assert!(
                t.times[i][end] >= earliest * (1.0 - SLACK) - 1e-15,
                "segment {i} end {end} at {p:?}: {} s, before the straight run's {earliest} s",
                t.times[i][end]
            );
        }
    }
}

/// Shortest way along the cracks of `strike` from `impact` to every vertex
/// (Dijkstra over the segments as a graph).
fn shortest_ways(t: &Timed, strike: u32, impact: Point) -> BTreeMap<(u64, u64), f64> {
    let key = |p: Point| (p.x.to_bits(), p.y.to_bits());
    let mut next: BTreeMap<(u64, u64), Vec<(Point, f64)>> = BTreeMap::new();
    let mut start = None;
    for i in (0..t.segments.len()).filter(|&i| t.strikes[i] == strike) {
        let [p, q] = t.segments[i];
        let d = p.distance(q);
        next.entry(key(p)).or_default().push((q, d));
        next.entry(key(q)).or_default().push((p, d));
        for e in [p, q] {
            if e.distance(impact) <= 1e-6 {
                start = Some(e);
            }
        }
    }
    let start = start.expect("a crack leaves the impact");
    let mut best = BTreeMap::new();
    // Max-heap on negated distance bits (non-negative f64 order = bit order).
    let mut heap = BinaryHeap::new();
    heap.push((std::cmp::Reverse(0u64), key(start)));
    while let Some((std::cmp::Reverse(bits), k)) = heap.pop() {
        let d = f64::from_bits(bits);
        if best.contains_key(&k) {
            continue;
        }
        best.insert(k, d);
        for &(q, len) in next.get(&k).into_iter().flatten() {
            if !best.contains_key(&key(q)) {
                heap.push((std::cmp::Reverse((d + len).to_bits()), key(q)));
            }
        }
    }
    best
}

const CENTRE: Point = Point::new(0.7, 0.7);

#[test]
fn grown_cracks_form_along_the_tree_from_the_impact() {
    let speed = Model::splitter_2004().crack_speed;
    // Bending cracks and bubbles (12-20 m/s), rings (25-40 m/s), off centre.
    for (at, v, seed) in [
        (CENTRE, 12.0, 1),
        (CENTRE, 16.0, 2),
        (CENTRE, 20.0, 3),
        (Point::new(0.3, 1.1), 25.0, 4),
        (CENTRE, 40.0, 5),
        (Point::new(0.02, 0.7), 30.0, 6),
    ] {
        let f = struck(Pane::default(), &[(at, v, seed)]);
        if !f.strikes()[0].broke {
            continue;
        }
        let t = timed(&f);
        let way = check_tree(&t, 0, at, speed, 2.0);
        check_straight_line(&t, 0, at, speed);
        // The last time is the longest way along the tree over the speed.
        let last = t.times.iter().map(|&[_, t1]| t1).fold(0.0, f64::max);
        let longest = way.iter().copied().fold(0.0, f64::max);
        assert!(
            close(last, longest / speed, 2.0 / speed),
            "{v} m/s: last crack at {last} s, longest way {longest} m ({} s)",
            longest / speed
        );
        // And no crack forms before the shortest way along the cracks.
        let shortest = shortest_ways(&t, 0, at);
        for (i, (s, times)) in t.segments.iter().zip(&t.times).enumerate() {
            for (p, time) in s.iter().zip(times) {
                let d = shortest[&(p.x.to_bits(), p.y.to_bits())];
                assert!(
                    time * speed >= d * (1.0 - SLACK) - 1e-12,
                    "{v} m/s, segment {i}: reached at {} m along, the shortest way is {d} m",
                    time * speed
                );
            }
        }
    }
}

#[test]
fn the_whole_break_takes_the_longest_crack_over_the_speed() {
    // A 1.4 m pane hit in the centre breaks in well under a millisecond:
    // its longest crack runs about to the frame and back along a ring.
    let f = struck(Pane::default(), &[(CENTRE, 20.0, 3)]);
    let last = f.crack_times().map(|[_, t1]| t1).fold(0.0, f64::max);
    assert!(
        last > 0.6 / 1500.0 && last < 3.0 / 1500.0,
        "last crack at {last} s"
    );
    // Twice the speed, half the time, same cracks.
    let mut fast = Model::splitter_2004();
    fast.crack_speed *= 2.0;
    let g = Fracture::of(&Pane::default(), &Strike::new(CENTRE, 20.0, 3), &fast).unwrap();
    assert_eq!(g.fingerprint(), f.fingerprint());
    for (a, b) in f.crack_times().zip(g.crack_times()) {
        assert!(close(a[0], 2.0 * b[0], a[0]) && close(a[1], 2.0 * b[1], a[1]));
    }
}

#[test]
fn later_strikes_count_from_their_own_impact_and_old_cracks_keep_their_times() {
    let speed = Model::splitter_2004().crack_speed;
    let hits = [
        (CENTRE, 30.0, 10),
        (Point::new(0.3, 1.1), 8.0, 11),
        (Point::new(1.2, 0.25), 12.0, 12),
    ];
    let first = struck(Pane::default(), &hits[..1]);
    let all = struck(Pane::default(), &hits);
    assert!(all.strikes().iter().all(|s| s.broke));
    let t = timed(&all);
    for (k, &(at, _, _)) in hits.iter().enumerate() {
        check_tree(&t, k as u32, at, speed, 2.0);
        check_straight_line(&t, k as u32, at, speed);
    }
    // The first strike's cracks, cut by the later ones, span the same
    // times: the latest of them is unchanged.
    let latest = |t: &Timed, k: u32| {
        (0..t.times.len())
            .filter(|&i| t.strikes[i] == k)
            .map(|i| t.times[i][1])
            .fold(0.0, f64::max)
    };
    assert_eq!(latest(&timed(&first), 0), latest(&t, 0));
}

#[test]
fn tempered_dicing_spreads_straight_from_the_origin() {
    let speed = Model::splitter_2004().crack_speed;
    let pane = Pane::new(0.4, 0.3, 0.006).with_glass(Glass::Tempered);
    let at = Point::new(0.15, 0.1);
    let f = struck(pane.clone(), &[(at, 100.0, 30)]);
    let t = timed(&f);
    assert!(t.segments.len() > 5000);
    check_straight_line(&t, 0, at, speed);
    // Each corner is reached when the front's circle gets to it.
    for (s, times) in t.segments.iter().zip(&t.times) {
        for end in 0..2 {
            let expected = s[end].distance(at) / speed;
            assert!(
                close(times[end], expected, 1.0 / speed),
                "{times:?} for {s:?}"
            );
        }
    }
    // The last die forms when the front reaches the farthest corner (the
    // cracks end on the frame within a die or two of it).
    let last = t.times.iter().flatten().copied().fold(0.0, f64::max);
    let far = pane
        .corners()
        .iter()
        .map(|c| c.distance(at))
        .fold(0.0, f64::max);
    let die = Model::splitter_2004().dice_size * pane.thickness;
    assert!(
        last <= far / speed && last >= (far - 2.0 * die) / speed,
        "{last} s, corner at {far} m"
    );
}

#[test]
fn a_laminated_punch_tears_from_the_impact_out() {
    let speed = Model::splitter_2004().crack_speed;
    let pane = Pane::new(1.0, 1.2, 0.0068).with_glass(Glass::Laminated);
    let at = Point::new(0.5, 0.6);
    let f = struck(pane, &[(at, 45.0, 40)]);
    assert!(f.fragments().iter().any(|p| p.loose), "no punch");
    let t = timed(&f);
    check_straight_line(&t, 0, at, speed);
    // The disc's outline (a 16-gon in the projectile's circle) tears from
    // each corner, reached straight from the impact, along its side: all
    // of it by a radius and a side over the speed.
    let radius = Model::splitter_2004().projectile_radius;
    let corners: Vec<Point> = (0..16)
        .map(|k| at + Point::from_angle(std::f64::consts::PI * k as f64 / 8.0) * radius)
        .collect();
    let on_rim = |p: Point| {
        (0..16).any(|k| {
            let (a, b) = (corners[k], corners[(k + 1) % 16]);
            let ab = b - a;
            let t = ((p - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
            p.distance(a + ab * t) < 1e-7
        })
    };
    let rim: Vec<usize> = (0..t.segments.len())
        .filter(|&i| t.segments[i].iter().all(|&p| on_rim(p)))
        .collect();
    assert!(rim.len() >= 16, "{} rim segments", rim.len());
    let side = corners[0].distance(corners[1]);
    for i in rim {
        for end in 0..2 {
            let time = t.times[i][end];
            assert!(
                time <= (radius + side) / speed * (1.0 + SLACK),
                "{:?}",
                t.times[i]
            );
        }
    }
}

#[test]
fn crack_times_are_deterministic() {
    let hits = [(CENTRE, 20.0, 3), (Point::new(0.3, 0.3), 9.0, 4)];
    let a = struck(Pane::default(), &hits);
    let b = struck(Pane::default(), &hits);
    let bits = |f: &Fracture| -> Vec<[u64; 2]> {
        f.crack_times()
            .map(|[t0, t1]| [t0.to_bits(), t1.to_bits()])
            .collect()
    };
    assert_eq!(bits(&a), bits(&b));
    assert_eq!(
        a.crack_strikes().collect::<Vec<_>>(),
        b.crack_strikes().collect::<Vec<_>>()
    );
    assert_eq!(bits(&a.clone()), bits(&a));
}
