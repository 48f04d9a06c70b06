//! The fractures the solid module's reference tests build on: an annealed
//! web, a laminated pane whose pieces have holes, and a tempered pane's
//! dice (the 2004 model).

use crate::{Fracture, Glass, Model, Pane, Point, Strike};

/// Each case's pane and its fracture.
pub(super) fn reference_fractures() -> Vec<(Pane, Fracture)> {
    let cases = [
        (Pane::default(), Point::new(0.7, 0.7), 30.0, 3),
        (
            Pane::new(1.0, 1.2, 0.0068).with_glass(Glass::Laminated),
            Point::new(0.5, 0.6),
            45.0,
            40,
        ),
        (
            Pane::new(0.4, 0.3, 0.006).with_glass(Glass::Tempered),
            Point::new(0.15, 0.1),
            100.0,
            30,
        ),
    ];
    cases
        .into_iter()
        .map(|(pane, at, velocity, seed)| {
            let strike = Strike::new(at, velocity, seed);
            let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004()).unwrap();
            (pane, fracture)
        })
        .collect()
}
