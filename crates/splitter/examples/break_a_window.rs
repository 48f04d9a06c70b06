//! Break the default pane at a few velocities and describe what happens.
//!
//! ```text
//! cargo run --release -p splitter --example break_a_window
//! ```

use splitter::{Fracture, Model, Pane, Strike};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let pane = Pane::default();
    let model = Model::splitter_2004();
    for velocity in [8.0, 12.0, 20.0, 30.0, 40.0] {
        let strike = Strike::new(pane.center(), velocity, 7);
        let fracture = Fracture::of(&pane, &strike, &model)?;
        fracture.validate()?;
        let outcome = &fracture.strikes()[0];
        let limit = outcome.decision.map_or(f64::NAN, |d| d.limit);
        let loose: Vec<_> = fracture.fragments().iter().filter(|f| f.loose).collect();
        let hole = loose.iter().map(|f| f.area).sum::<f64>() + 0.0; // + 0.0: an empty sum is -0
        println!(
            "{velocity:>4} m/s: limit {:.1} m/s, {}; {} radial cracks, {} crack segments, {} pieces ({} loose, {:.0} cm² knocked out)",
            limit,
            if outcome.broke { "breaks" } else { "holds" },
            outcome.radials,
            fracture.cracks().count(),
            fracture.fragments().len(),
            loose.len(),
            hole * 1e4,
        );
    }
    Ok(())
}
