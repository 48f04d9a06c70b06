//! Output formats and safe file writing.

mod font;
pub mod png;
pub mod svg;

use crate::CliError;
use splitter::Fracture;
use std::io::Write;
use std::path::Path;

/// A file format chosen by extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Format {
    Json,
    Svg,
    Png,
    Glb,
}

impl Format {
    /// The format named by `path`'s extension.
    pub fn from_path(path: &Path) -> Result<Format, CliError> {
        let ext = path
            .extension()
            .and_then(|e| e.to_str())
            .map(str::to_ascii_lowercase);
        match ext.as_deref() {
            Some("json") => Ok(Format::Json),
            Some("svg") => Ok(Format::Svg),
            Some("png") => Ok(Format::Png),
            Some("glb") => Ok(Format::Glb),
            _ => Err(CliError::Input(format!(
                "output file '{}' must end in .json, .svg, .png or .glb",
                path.display()
            ))),
        }
    }
}

/// The bytes of `fracture` in `format`.
pub fn render(fracture: &Fracture, format: Format) -> Result<Vec<u8>, CliError> {
    Ok(match format {
        Format::Json => splitter::export::json(fracture).into_bytes(),
        Format::Svg => svg::to_string(fracture).into_bytes(),
        Format::Png => png::single(fracture)?,
        Format::Glb => splitter::export::glb(fracture),
    })
}

/// Writes `text` and a newline to stdout. A reader that went away (a
/// closed pipe, as with `| head`) is not an error.
pub fn print_line(text: &str) -> Result<(), CliError> {
    let mut out = std::io::stdout().lock();
    match writeln!(out, "{text}").and_then(|_| out.flush()) {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            Err(CliError::Io(format!("cannot write to stdout: {e}")))
        }
        _ => Ok(()),
    }
}

/// Writes `bytes` to `path` all at once: into a temporary file beside it,
/// then renamed over it, so a failure never leaves a half-written file.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let io = |e: std::io::Error| CliError::Io(format!("cannot write '{}': {e}", path.display()));
    let name = path
        .file_name()
        .ok_or_else(|| CliError::Input(format!("'{}' is not a file name", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(".partial");
    let tmp = path.with_file_name(tmp_name);
    let result = std::fs::File::create(&tmp)
        .and_then(|mut f| f.write_all(bytes).and_then(|_| f.sync_all()))
        .and_then(|_| std::fs::rename(&tmp, path));
    if result.is_err() {
        let _ = std::fs::remove_file(&tmp);
    }
    result.map_err(io)
}
