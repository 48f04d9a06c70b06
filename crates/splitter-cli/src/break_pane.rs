//! `splitter break`: one strike, written as JSON, SVG or PNG.

use crate::args::BreakArgs;
use crate::output::{self, Format};
use crate::CliError;
use splitter::{Fracture, Model, Strike};

pub fn run(args: &BreakArgs) -> Result<(), CliError> {
    let format = match &args.output {
        Some(path) => Some(Format::from_path(path)?),
        None => None,
    };
    let pane = args.pane.pane();
    pane.validate()?;
    let strike = Strike::new(
        args.hit.at.unwrap_or(pane.center()),
        args.hit.velocity,
        args.seed,
    );
    let fracture = Fracture::of(&pane, &strike, &Model::splitter_2004())?;
    match (&args.output, format) {
        (Some(path), Some(format)) => output::write_file(path, &output::render(&fracture, format)?),
        _ => output::print_line(&output::json::to_string(&fracture)),
    }
}
