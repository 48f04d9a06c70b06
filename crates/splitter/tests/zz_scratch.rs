use splitter::*;
#[test]
fn repro() {
    let pane = Pane::new(1.1699281234671683, 1.200049145264552, 0.003);
    let at = Point::new(
        0.5253379487660703 * 1.1699281234671683,
        0.0017593804201503419,
    );
    let s = Strike::new(at, 34.77960473608393, 4483698671503069823);
    let f = Fracture::of(&pane, &s, &Model::splitter_2004()).unwrap();
    let arr = f.arrangement();
    let vs = arr.vertices();
    for (i, p) in vs.iter().enumerate() {
        if (p.x - 0.66809).abs() < 1e-3 && p.y < 1e-4 {
            println!("v{i} {p:?} dist to centre {}", p.distance(at));
        }
    }
    for (i, e) in arr.edges().iter().enumerate() {
        let [a, b] = arr.segment(EdgeId(i as u32));
        if ((a.x - 0.66809).abs() < 1e-3 && a.y < 1e-4)
            || ((b.x - 0.66809).abs() < 1e-3 && b.y < 1e-4)
        {
            println!("e{i} {:?}: v{} {a:?} -> v{} {b:?}", e.kind, e.a.0, e.b.0);
        }
    }
}
