//! Panes of any shape: outline validation with named errors, presets,
//! the rectangle unchanged, the attachment rule along the outline, and
//! every glass kind on every preset.

use splitter::{
    is_held, required_contact, Error, Fracture, Glass, Model, OutlineError, Pane, Point, Shape,
    Strike, CHORD_ERROR, MAX_OUTLINE_VERTICES,
};

fn pts(v: &[(f64, f64)]) -> Vec<Point> {
    v.iter().map(|&(x, y)| Point::new(x, y)).collect()
}

fn outline_error(v: &[(f64, f64)]) -> OutlineError {
    match Pane::with_outline(&pts(v), 0.006) {
        Err(Error::Outline(e)) => e,
        other => panic!("expected an outline error, got {other:?}"),
    }
}

#[test]
fn bad_outlines_are_refused_with_the_problem_named() {
    assert_eq!(
        outline_error(&[(0.0, 0.0), (1.0, 0.0)]),
        OutlineError::TooFewVertices { count: 2 }
    );
    // Duplicates merged first: three points of which two are one.
    assert_eq!(
        outline_error(&[(0.0, 0.0), (1.0, 0.0), (1.0, 0.0), (0.0, 0.0)]),
        OutlineError::TooFewVertices { count: 2 }
    );
    assert_eq!(
        outline_error(&[(0.0, 0.0), (1.0, f64::NAN), (0.0, 1.0)]),
        OutlineError::NotFinite { vertex: 1 }
    );
    assert_eq!(
        outline_error(&[(0.0, 0.0), (f64::INFINITY, 0.0), (0.0, 1.0)]),
        OutlineError::NotFinite { vertex: 1 }
    );
    assert_eq!(
        outline_error(&[(0.0, 0.0), (0.5, 0.5), (1.0, 1.0)]),
        OutlineError::ZeroArea
    );
    // A bow tie: edge 0 (0,0)→(1,1) crosses edge 2 (1,0)→(0,1).
    assert_eq!(
        outline_error(&[(0.0, 0.0), (1.0, 1.0), (1.0, 0.0), (0.0, 1.0)]),
        OutlineError::SelfIntersecting {
            first: 0,
            second: 2
        }
    );
    // Touching: vertex 4 lies on edge 1 (its inside), so edges 3 and 4
    // (the two at vertex 4) touch edge 1.
    let touching = outline_error(&[
        (0.0, 0.0),
        (1.0, 0.0),
        (1.0, 1.0),
        (0.5, 1.0),
        (1.0, 0.5),
        (0.0, 1.0),
    ]);
    assert!(
        matches!(
            touching,
            OutlineError::SelfIntersecting {
                first: 1,
                second: 3 | 4
            }
        ),
        "{touching:?}"
    );
    // A spike folding back along itself.
    assert!(matches!(
        outline_error(&[(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (0.5, 0.0), (0.0, 1.0)]),
        OutlineError::SelfIntersecting { .. }
    ));
    // Two vertices 10 nm apart (the tolerance is 0.14 µm here).
    let close = outline_error(&[
        (0.0, 0.0),
        (1.0, 0.0),
        (1.0, 1.0),
        (1.0 - 1e-8, 1.0),
        (0.0, 1.0),
    ]);
    assert!(
        matches!(
            close,
            OutlineError::TooClose {
                vertex: 3,
                edge: 2,
                ..
            }
        ),
        "{close:?}"
    );
    // A vertex 10 nm from an edge it is not on.
    let near = outline_error(&[(0.0, 0.0), (1.0, 0.0), (1.0, 1.0), (0.5, 1e-8), (0.0, 1.0)]);
    assert!(matches!(near, OutlineError::TooClose { .. }), "{near:?}");
    let many: Vec<(f64, f64)> = (0..=MAX_OUTLINE_VERTICES)
        .map(|k| {
            let a = k as f64 / (MAX_OUTLINE_VERTICES + 1) as f64 * std::f64::consts::TAU;
            (a.cos(), a.sin())
        })
        .collect();
    assert_eq!(
        outline_error(&many),
        OutlineError::TooManyVertices {
            count: MAX_OUTLINE_VERTICES + 1
        }
    );
    // Finite, but spanning more than a float holds.
    assert!(matches!(
        outline_error(&[(-1e308, 0.0), (1e308, 0.0), (0.0, 1e308)]),
        OutlineError::NotFinite { .. }
    ));
    // Finite and simple, but larger than a pane may be.
    assert!(matches!(
        Pane::with_outline(&pts(&[(0.0, 0.0), (1e6, 0.0), (0.0, 1e6)]), 0.006),
        Err(Error::OutOfRange { .. })
    ));
    // Messages name the problem.
    let text = Error::Outline(OutlineError::SelfIntersecting {
        first: 0,
        second: 2,
    })
    .to_string();
    assert!(text.contains("edge 0") && text.contains("edge 2"), "{text}");
}

#[test]
fn an_outline_of_4096_vertices_is_accepted_either_way_round() {
    let star: Vec<Point> = (0..MAX_OUTLINE_VERTICES)
        .map(|k| {
            let a = k as f64 / MAX_OUTLINE_VERTICES as f64 * std::f64::consts::TAU;
            let r = if k % 2 == 0 { 1.0 } else { 0.7 };
            Point::new(r * libm::cos(a), r * libm::sin(a))
        })
        .collect();
    let start = std::time::Instant::now();
    let ccw = Pane::with_outline(&star, 0.006).unwrap();
    eprintln!("4096-vertex star validated in {:?}", start.elapsed());
    let mut reversed = star.clone();
    reversed.reverse();
    let cw = Pane::with_outline(&reversed, 0.006).unwrap();
    let (a, b) = (ccw.outline().unwrap(), cw.outline().unwrap());
    assert_eq!(a.points().len(), MAX_OUTLINE_VERTICES);
    assert!((a.area() - b.area()).abs() < 1e-12 * a.area());
    assert!(splitter::ring_area(b.points()) > 0.0, "normalised to CCW");
    // Shifted: the bounding box starts at the origin.
    let min_x = a.points().iter().map(|p| p.x).fold(f64::INFINITY, f64::min);
    let min_y = a.points().iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
    assert_eq!((min_x, min_y), (0.0, 0.0));
    assert_eq!((ccw.width, ccw.height), (a.width(), a.height()));
}

#[test]
fn a_closing_duplicate_is_merged() {
    let pane = Pane::with_outline(
        &pts(&[(0.0, 0.0), (1.0, 0.0), (0.5, 1.0), (0.5, 1.0), (0.0, 0.0)]),
        0.006,
    )
    .unwrap();
    assert_eq!(pane.outline().unwrap().points().len(), 3);
    assert_eq!(pane.area(), 0.5);
}

#[test]
fn the_rectangles_corners_as_an_outline_give_the_default_fracture() {
    let model = Model::splitter_2004();
    let default = Pane::default();
    for corners in [
        [(0.0, 0.0), (1.4, 0.0), (1.4, 1.4), (0.0, 1.4)],
        [(1.4, 1.4), (0.0, 1.4), (0.0, 0.0), (1.4, 0.0)],
        [(0.0, 0.0), (0.0, 1.4), (1.4, 1.4), (1.4, 0.0)], // clockwise
    ] {
        let pane = Pane::with_outline(&pts(&corners), 0.006).unwrap();
        assert!(pane.is_rectangle());
        assert_eq!(pane, default);
        for (at, v, seed) in [(default.center(), 40.0, 1), (Point::new(0.1, 0.2), 20.0, 5)] {
            let strike = Strike::new(at, v, seed);
            let a = Fracture::of(&pane, &strike, &model).unwrap();
            let b = Fracture::of(&default, &strike, &model).unwrap();
            assert_eq!(a.fingerprint(), b.fingerprint());
            assert_eq!(splitter::export::json(&a), splitter::export::json(&b));
        }
    }
}

#[test]
fn a_strike_outside_the_outline_but_inside_its_box_is_refused() {
    let pane = Pane::shaped(Shape::Circle, 1.0, 1.0, 0.006).unwrap();
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
    let corner = fracture.strike(&Strike::new(Point::new(0.05, 0.05), 30.0, 1));
    assert!(
        matches!(corner, Err(Error::StrikeOffOutline { .. })),
        "{corner:?}"
    );
    let off = fracture.strike(&Strike::new(Point::new(1.5, 0.5), 30.0, 1));
    assert!(matches!(off, Err(Error::StrikeOffPane { .. })), "{off:?}");
    assert!(fracture.strikes().is_empty());
    // On the outline itself (a vertex) is on the pane.
    let edge = pane.outline().unwrap().points()[0];
    fracture.strike(&Strike::new(edge, 30.0, 1)).unwrap();
    fracture.validate().unwrap();
}

#[test]
fn presets_fill_their_box_within_the_chord_error() {
    let (w, h) = (1.2, 0.9);
    for shape in Shape::ALL {
        let pane = Pane::shaped(shape, w, h, 0.006).unwrap();
        let Some(outline) = pane.outline() else {
            assert_eq!(shape, Shape::Rectangle);
            continue;
        };
        let fits = |got: f64, want: f64| (got - want).abs() <= CHORD_ERROR;
        let side = if shape == Shape::Circle { h } else { w };
        assert!(fits(pane.width, side), "{shape}: width {}", pane.width);
        assert!(fits(pane.height, h), "{shape}: height {}", pane.height);
        assert!(outline.points().len() <= MAX_OUTLINE_VERTICES);
        // Each vertex of a circle or ellipse lies on its curve, and each
        // edge's middle within the chord error of it.
        if matches!(shape, Shape::Circle | Shape::Ellipse) {
            let (a, b) = (0.5 * pane.width, 0.5 * pane.height);
            let n = outline.points().len();
            for i in 0..n {
                let (p, q) = (outline.points()[i], outline.points()[(i + 1) % n]);
                let m = (p + q) * 0.5;
                let (x, y) = ((m.x - a) / a, (m.y - b) / b);
                let r = (x * x + y * y).sqrt();
                assert!((1.0 - r) * a.min(b) <= CHORD_ERROR, "{shape}: edge {i}");
            }
        }
    }
    let circle = Pane::shaped(Shape::Circle, 1.0, 1.0, 0.006).unwrap();
    let expected = std::f64::consts::PI * 0.25;
    assert!((circle.area() - expected).abs() < 2.0 * CHORD_ERROR * std::f64::consts::PI);
    assert!(matches!(
        Pane::shaped(Shape::Arch, 1.0, 0.4, 0.006),
        Err(Error::OutOfRange { .. })
    ));
}

#[test]
fn the_attachment_rule_measures_contact_along_the_outline() {
    let model = Model::splitter_2004();
    for shape in [Shape::Circle, Shape::Arch, Shape::Car] {
        let pane = Pane::shaped(shape, 1.0, 1.2, 0.006).unwrap();
        let perimeter = pane.perimeter();
        let outline = pane.outline().unwrap();
        let n = outline.points().len();
        let sum: f64 = (0..n)
            .map(|i| outline.points()[i].distance(outline.points()[(i + 1) % n]))
            .sum();
        assert_eq!(perimeter, sum);
        // The whole pane needs its weight share of the outline's length.
        let whole = required_contact(&model, &pane, pane.area());
        assert!(
            (whole - model.weight_contact_share * perimeter).abs() < 1e-12
                || whole == model.min_frame_contact * pane.area().sqrt()
        );
        let mut fracture = Fracture::new(&pane, &model).unwrap();
        let intact = &fracture.fragments()[0];
        assert!((intact.frame_contact - perimeter).abs() < 1e-9 * perimeter);
        assert!(!intact.loose);
        // Strikes near the frame: the frame contact of all pieces still
        // adds up to the perimeter, and each piece is loose exactly when
        // the rule says so.
        let c = pane.center();
        for (k, at) in [Point::new(c.x, 0.05), Point::new(0.08, 0.5 * c.y), c]
            .into_iter()
            .enumerate()
        {
            if pane.contains(at) {
                fracture
                    .strike(&Strike::new(at, 30.0, 20 + k as u64))
                    .unwrap();
                fracture.validate().unwrap();
            }
        }
        let every = fracture.fragments().iter().chain(fracture.fallen());
        let contact: f64 = every.map(|f| f.frame_contact).sum();
        assert!((contact - perimeter).abs() < 1e-9 * perimeter, "{shape}");
        let mut held_on_frame = 0;
        for f in fracture.fragments() {
            assert_eq!(f.loose, !is_held(&model, &pane, f.area, f.frame_contact));
            held_on_frame += (!f.loose) as usize;
        }
        assert!(held_on_frame > 0, "{shape}: nothing held");
        assert!(
            fracture
                .fragments()
                .iter()
                .any(|f| f.loose && f.frame_contact > 0.0)
                || fracture.fragments().iter().any(|f| f.loose),
            "{shape}: nothing loose"
        );
    }
}

#[test]
fn every_preset_breaks_in_every_glass_with_repeated_strikes() {
    let model = Model::splitter_2004();
    for shape in Shape::ALL {
        for glass in [Glass::Annealed, Glass::Tempered, Glass::Laminated] {
            let pane = Pane::shaped(shape, 0.6, 0.5, 0.006)
                .unwrap()
                .with_glass(glass);
            let mut fracture = Fracture::new(&pane, &model).unwrap();
            let c = pane.center();
            let mut broke = 0;
            for (k, (dx, dy, v)) in [(0.0, 0.0, 60.0), (0.2, 0.05, 30.0), (-0.2, -0.15, 80.0)]
                .into_iter()
                .enumerate()
            {
                let at = Point::new(c.x + dx, c.y + dy);
                if !pane.contains(at) {
                    continue;
                }
                let outcome = fracture.strike(&Strike::new(at, v, 7 + k as u64)).unwrap();
                broke += outcome.broke as usize;
                fracture
                    .validate()
                    .unwrap_or_else(|e| panic!("{shape} {glass} strike {k}: {e}"));
            }
            assert!(broke > 0, "{shape} {glass}: nothing broke");
            let area: f64 = fracture
                .fragments()
                .iter()
                .chain(fracture.fallen())
                .map(|f| f.area)
                .sum();
            assert!((area - pane.area()).abs() < 1e-9 * pane.area());
            for shard in fracture.shards() {
                assert!(shard.mass.mass > 0.0);
            }
        }
    }
}
