//! A tempered pane collapses as clusters of dice that fall, break on the
//! floor and pile up (see `clusters.rs`).

use splitter::{Fracture, Glass, Model, Pane, Strike};
use splitter_sim::World;

/// A 0.6 m tempered pane (about 7 000 dice) struck at its centre at
/// 100 m/s, every die falling at the strike.
fn collapsed(seed: u64) -> (Pane, World) {
    let mut pane = Pane::new(0.6, 0.6, 0.006);
    pane.glass = Glass::Tempered;
    let strike = Strike::new(pane.center(), 100.0, seed);
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    fracture.strike(&strike).unwrap();
    let mut world = World::new(&pane).unwrap();
    let dice = fracture.fragments().len();
    assert_eq!(world.struck(&mut fracture, &strike), dice);
    assert_eq!(world.dice_count(), dice);
    assert_eq!(world.body_count(), 0, "dice are not shards");
    (pane, world)
}

#[test]
fn the_pane_collapses_as_clusters_of_neighbouring_dice() {
    let (_, world) = collapsed(1);
    let sizes = world.cluster_sizes();
    assert_eq!(sizes.iter().sum::<usize>(), world.dice_count());
    assert!(
        sizes.len() > 20 && sizes.len() * 10 < world.dice_count(),
        "{} clusters of {} dice",
        sizes.len(),
        world.dice_count()
    );
    // Every die of a cluster moves with it: its neighbours in the pane
    // (dice of one cluster) share one pose.
    let mut seen = std::collections::HashMap::new();
    for i in 0..world.dice_count() {
        let m = world.die_motion(i).unwrap();
        let key = (m.linvel.map(f32::to_bits), m.angvel.map(f32::to_bits));
        *seen.entry(key).or_insert(0usize) += 1;
    }
    assert_eq!(seen.len(), sizes.len(), "one motion per cluster");
}

#[test]
fn the_dice_end_as_a_heap_on_the_floor_and_hard_hits_broke_clusters() {
    let (pane, mut world) = collapsed(1);
    let first = world.cluster_count();
    for _ in 0..5 * 60 {
        world.step();
    }
    let floor = world.room().inner_min[1];
    let t = pane.thickness;
    let (mut lowest, mut highest, mut raised, mut on_floor) =
        (f64::INFINITY, f64::NEG_INFINITY, 0, 0);
    for i in 0..world.dice_count() {
        let (lo, hi) = world.die_extent(i).unwrap();
        lowest = lowest.min(lo[1] - floor);
        // The heap on the floor (a few dice stay on the sill, 0.85 m up).
        if hi[1] - floor > 0.3 {
            continue;
        }
        on_floor += 1;
        highest = highest.max(hi[1] - floor);
        // Lying on other dice, not on the floor.
        if lo[1] - floor > t {
            raised += 1;
        }
    }
    assert!(
        on_floor * 10 > world.dice_count() * 9,
        "{on_floor} dice on the floor"
    );
    // The floor guard keeps corners within twice its 1 mm limit.
    assert!(lowest > -2.5e-3, "a die {lowest} m under the floor");
    // A heap, not one layer: dice lie on dice, and its top is several
    // dice high (a die lying flat is one thickness high).
    assert!(highest > 3.0 * t, "the heap is {highest} m high");
    assert!(
        raised * 20 > on_floor,
        "{raised} of {on_floor} dice lie on others"
    );
    assert!(world.cluster_breaks() > 0);
    assert!(
        world.cluster_count() > first,
        "{first} → {}",
        world.cluster_count()
    );
    let singles = world.cluster_sizes().iter().filter(|&&s| s == 1).count();
    assert!(singles > 0, "no single die broke off");
    let largest_first = 160;
    assert!(world
        .cluster_sizes()
        .iter()
        .all(|&s| s <= largest_first + 40));
}

#[test]
fn the_same_break_falls_the_same_bit_for_bit() {
    let run = |seed| {
        let (_, mut world) = collapsed(seed);
        for _ in 0..90 {
            world.step();
        }
        let mut out = Vec::new();
        world.dice_transforms_into(&mut out);
        assert_eq!(out.len(), 7 * world.dice_count());
        (
            out.iter().map(|v| v.to_bits()).collect::<Vec<_>>(),
            world.cluster_breaks(),
        )
    };
    let a = run(3);
    assert!(a.1 > 0, "the run should include breaks");
    assert_eq!(a, run(3));
    assert_ne!(a.0, run(4).0, "another seed, another collapse");
}
