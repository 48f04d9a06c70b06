use splitter::*;
fn main() {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for v in [20.0, 40.0] {
        let t = std::time::Instant::now();
        let mut n = 0;
        for seed in 0..200 {
            let f = Fracture::of(&pane, &Strike::new(pane.center(), v, seed), &model).unwrap();
            n += f.arrangement().edges().len();
        }
        println!(
            "v {v}: {:?} per strike, edges {}",
            t.elapsed() / 200,
            n / 200
        );
    }
}
