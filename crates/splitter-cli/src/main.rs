//! `splitter`: break glass panes from the command line.
//!
//! Exit codes: 0 success, 1 an I/O failure, 2 bad input (one line on stderr).

mod args;
mod bench;
mod break_pane;
mod gallery;
mod output;

use clap::Parser;

/// mimalloc: fragments are many small allocations, and the system
/// allocator is measurably slower at them (see `splitter bench`).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = args::Cli::parse();
    let result = match cli.command {
        args::Command::Break(a) => break_pane::run(&a),
        args::Command::Gallery(a) => gallery::run(&a),
        args::Command::Bench(a) => bench::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// A command's failure: bad input (exit 2) or failed I/O (exit 1).
#[derive(Debug)]
pub enum CliError {
    /// The input was rejected; nothing was written.
    Input(String),
    /// Reading or writing failed.
    Io(String),
}

impl CliError {
    fn exit_code(&self) -> u8 {
        match self {
            CliError::Input(_) => 2,
            CliError::Io(_) => 1,
        }
    }
}

impl std::fmt::Display for CliError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            CliError::Input(m) | CliError::Io(m) => f.write_str(m),
        }
    }
}

impl From<splitter::Error> for CliError {
    fn from(e: splitter::Error) -> Self {
        CliError::Input(e.to_string())
    }
}
