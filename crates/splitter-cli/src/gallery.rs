//! `splitter gallery`: the report's Appendix A, one labelled image.

use crate::args::GalleryArgs;
use crate::output::{self, png};
use crate::CliError;
use splitter::{Fracture, Model, Strike};

/// The report's velocities, m/s.
pub const VELOCITIES: [f64; 8] = [10.0, 13.0, 16.0, 19.0, 22.0, 25.0, 30.0, 40.0];

/// How many seeds to try for a strike that breaks before giving up.
const MAX_SEEDS: u64 = 10_000;

pub fn run(args: &GalleryArgs) -> Result<(), CliError> {
    if output::Format::from_path(&args.output)? != output::Format::Png {
        return Err(CliError::Input(format!(
            "gallery output '{}' must end in .png",
            args.output.display()
        )));
    }
    let pane = args.pane.shaped()?;
    pane.validate()?;
    let model = Model::splitter_2004();
    let panel = 420.0f32;
    let scale = panel / pane.width.max(pane.height) as f32;
    let (cols, rows) = (4u32, 2u32);
    let gap = 24.0f32;
    let label_height = 34.0f32;
    let cell_w = pane.width as f32 * scale + gap;
    let cell_h = pane.height as f32 * scale + gap + label_height;
    let mut pixmap = png::canvas(
        (cols as f32 * cell_w + gap) as u32,
        (rows as f32 * cell_h + gap) as u32,
    )?;
    for (i, &velocity) in VELOCITIES.iter().enumerate() {
        let (seed, fracture) = first_break(&pane, &model, velocity)?;
        let left = gap + (i as u32 % cols) as f32 * cell_w;
        let top = gap + (i as u32 / cols) as f32 * cell_h;
        let text = format!("{velocity} m/s  seed {seed}");
        png::label(&mut pixmap, &text, left, top, 3.0);
        let at = png::Placement {
            left,
            top: top + label_height,
            scale,
        };
        png::draw(&mut pixmap, &fracture, at);
    }
    output::write_file(&args.output, &png::encode(&pixmap)?)
}

/// The first seed whose centre strike at `velocity` breaks the pane.
fn first_break(
    pane: &splitter::Pane,
    model: &Model,
    velocity: f64,
) -> Result<(u64, Fracture), CliError> {
    for seed in 0..MAX_SEEDS {
        let fracture = Fracture::of(pane, &Strike::new(pane.center(), velocity, seed), model)?;
        if fracture.strikes()[0].broke {
            return Ok((seed, fracture));
        }
    }
    Err(CliError::Input(format!(
        "no seed below {MAX_SEEDS} breaks this pane at {velocity} m/s"
    )))
}
