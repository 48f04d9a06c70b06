//! `splitter break`: one or more strikes, written as JSON, SVG, PNG or glTF.

use crate::args::BreakArgs;
use crate::output::{self, Format};
use crate::CliError;
use splitter::{Fracture, Model, Strike};

pub fn run(args: &BreakArgs) -> Result<(), CliError> {
    let format = match &args.output {
        Some(path) => Some(Format::from_path(path)?),
        None => None,
    };
    let pane = args.pane.shaped()?;
    pane.validate()?;
    let hits = if args.strikes.is_empty() {
        vec![(args.hit.at.unwrap_or(pane.center()), args.hit.velocity)]
    } else {
        args.strikes.clone()
    };
    let mut fracture = Fracture::new(&pane, &Model::splitter_2004())?;
    for (i, &(at, velocity)) in hits.iter().enumerate() {
        let strike = Strike::new(at, velocity, args.seed.wrapping_add(i as u64));
        fracture.strike(&strike)?;
    }
    match (&args.output, format) {
        (Some(path), Some(format)) => output::write_file(path, &output::render(&fracture, format)?),
        _ => output::print_line(&splitter::export::json(&fracture)),
    }
}
