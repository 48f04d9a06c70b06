use splitter::*;
fn main() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    let mut bad = 0;
    let mut n = 0;
    for v in [10.0, 13.0, 16.0, 20.0, 25.0, 30.0, 40.0, 100.0, 2000.0] {
        for seed in 0..200u64 {
            for at in [
                pane.center(),
                Point::new(0.003, 0.7),
                Point::new(0.002, 0.002),
                Point::new(0.0, 0.5),
                Point::new(1.4, 1.4),
                Point::new(0.3, 1.1),
            ] {
                let f = Fracture::of(&pane, &Strike::new(at, v, seed), &model).unwrap();
                n += 1;
                if let Err(e) = f.validate() {
                    bad += 1;
                    if bad < 10 {
                        println!("v={v} seed={seed} at={at:?}: {e}");
                    }
                }
            }
        }
        let f = Fracture::of(&pane, &Strike::new(pane.center(), v, 1), &model).unwrap();
        println!(
            "v={v}: cracks {} fragments {} loose {}",
            f.cracks().count(),
            f.fragments().len(),
            f.fragments().iter().filter(|f| f.loose).count()
        );
    }
    println!("{bad} bad of {n}");
}
