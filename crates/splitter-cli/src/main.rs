//! `splitter`: break glass panes from the command line.
//!
//! Exit codes: 0 success, 1 an I/O failure (a file or stdout could not be
//! written), 2 bad input (one line on stderr). `--help` says so too.

mod args;
mod bench;
mod break_pane;
mod gallery;
mod output;
mod simulate;

use clap::Parser as _;

/// mimalloc: fragments are many small allocations, and the system
/// allocator is measurably slower at them (see `splitter bench`).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;
use std::process::ExitCode;

fn main() -> ExitCode {
    let cli = match args::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => return usage_error(e),
    };
    let result = match cli.command {
        args::Command::Break(a) => break_pane::run(&a),
        args::Command::Gallery(a) => gallery::run(&a),
        args::Command::Bench(a) => bench::run(&a),
        args::Command::Simulate(a) => simulate::run(&a),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("error: {e}");
            ExitCode::from(e.exit_code())
        }
    }
}

/// Prints clap's verdict on the arguments: help and version as clap
/// renders them (exit 0), a usage error as one line on stderr (exit 2),
/// with clap's tips kept on that line.
fn usage_error(e: clap::Error) -> ExitCode {
    use clap::error::ErrorKind;
    match e.kind() {
        ErrorKind::DisplayHelp | ErrorKind::DisplayVersion => {
            // Help goes to stdout; a closed pipe is not worth a panic.
            let _ = e.print();
            return ExitCode::SUCCESS;
        }
        ErrorKind::DisplayHelpOnMissingArgumentOrSubcommand => {
            eprintln!(
                "error: a command is required: break, simulate, gallery or bench (see 'splitter --help')"
            );
            return ExitCode::from(2);
        }
        _ => {}
    }
    eprintln!("{}", one_line(&e.to_string()));
    ExitCode::from(2)
}

/// clap's multi-line error as one line: the `error:` line and any `tip:`
/// lines, without the usage block, and a pointer to `--help`.
fn one_line(rendered: &str) -> String {
    let mut parts: Vec<&str> = rendered
        .lines()
        .map(str::trim)
        .filter(|l| l.starts_with("error:") || l.starts_with("tip:"))
        .collect();
    if parts.is_empty() {
        parts.push(rendered.lines().next().unwrap_or("error: bad arguments"));
    }
    format!("{} (see --help)", parts.join("; "))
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
