//! Command-line arguments (clap).

use clap::{Args, Parser, Subcommand};
use splitter::{Glass, Pane, Point, Shape};
use std::path::PathBuf;

/// Break glass panes: crack patterns, loose pieces, images and benchmarks.
///
/// Lengths are in metres and velocities in m/s. The origin is the pane's
/// lower-left corner, x to the right, y up.
#[derive(Parser, Debug)]
#[command(name = "splitter", version, about, long_about = None, after_help = LIMITS_AND_EXIT_CODES)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

#[derive(Subcommand, Debug)]
pub enum Command {
    /// Strike a pane (once, or with each --strike in order) and write the fracture (JSON, SVG, PNG or glTF).
    #[command(after_help = LIMITS_AND_EXIT_CODES)]
    Break(BreakArgs),
    /// Draw the report's gallery: patterns at 10, 13, 16, 19, 22, 25, 30 and 40 m/s.
    #[command(after_help = LIMITS_AND_EXIT_CODES)]
    Gallery(GalleryArgs),
    /// Strike a pane as `break` does and let the pieces fall in the room (rapier3d); writes a JSON summary of the fall, or with -o FILE.glb the fall as an animated glTF.
    #[command(after_help = LIMITS_AND_EXIT_CODES)]
    Simulate(SimulateArgs),
    /// Time the pipeline (break decision to triangles) over many strikes; prints one JSON line.
    #[command(after_help = LIMITS_AND_EXIT_CODES)]
    Bench(BenchArgs),
}

/// The limits and exit codes, shown under every command's `--help`.
pub const LIMITS_AND_EXIT_CODES: &str = "\
Limits: pane sides 0.01 to 100 m, the longer at most 100 times the shorter; thickness
0.5 to 100 mm (thinner sheets bend rather than crack as modelled); velocity 0 to 2000
m/s. A strike makes at most 250 000 pieces (tempered dicing coarsens beyond that;
annealed and laminated strikes make a few thousand at most). The slowest strike
measured is a capped tempered pane of aspect 100:1 at the least thickness: about 3 s
(README: Limits).

Exit codes: 0 success; 1 a file could not be written (I/O failure: disk full, no
permission, a closed pipe; no half-written file is left); 2 bad input (one line on
stderr, nothing written).";

/// The pane's size.
#[derive(Args, Debug, Clone)]
pub struct PaneArgs {
    /// Pane width, metres (0.01 to 100; the longer side at most 100 times the shorter).
    #[arg(
        long,
        default_value_t = 1.4,
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub width: f64,
    /// Pane height, metres (0.01 to 100).
    #[arg(
        long,
        default_value_t = 1.4,
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub height: f64,
    /// Pane thickness, metres (0.0005 to 0.1).
    #[arg(
        long,
        default_value_t = 0.006,
        value_name = "M",
        allow_negative_numbers = true
    )]
    pub thickness: f64,
    /// Kind of glass: annealed (the 2004 report's float glass), tempered (dices into small
    /// pieces, all loose) or laminated (pieces stay bonded; a hard hit punches a hole).
    #[arg(long, default_value = "annealed", value_name = "KIND")]
    pub glass: Glass,
    /// The pane's outline, "X,Y X,Y X,Y …" in metres: any simple polygon of 3 to 4096
    /// vertices, either orientation, shifted so that its bounding box starts at the
    /// origin (which sets the width and height). Consecutive duplicate vertices are
    /// merged; a self-intersecting or touching outline, or vertices closer than the
    /// tolerance (1e-7 of the box's diagonal), are refused.
    #[arg(long, value_name = "POINTS", value_parser = parse_outline, allow_hyphen_values = true,
          conflicts_with_all = ["width", "height", "shape"])]
    pub outline: Option<OutlinePoints>,
    /// A preset outline in the --width × --height box: rectangle (the default), circle
    /// (diameter the shorter side), ellipse, arch (a rectangle under a semicircle; height
    /// over half the width), rounded (corner radius an eighth of the shorter side) or car
    /// (a car's side window). Curves are polygons within 0.5 mm of the curve.
    #[arg(long, value_name = "SHAPE")]
    pub shape: Option<Shape>,
}

impl PaneArgs {
    /// The pane: the --outline, the --shape, or the --width × --height rectangle.
    pub fn shaped(&self) -> Result<Pane, splitter::Error> {
        let pane = match (&self.outline, self.shape) {
            (Some(points), _) => Pane::with_outline(&points.0, self.thickness)?,
            (None, Some(shape)) => Pane::shaped(shape, self.width, self.height, self.thickness)?,
            (None, None) => Pane::new(self.width, self.height, self.thickness),
        };
        Ok(pane.with_glass(self.glass))
    }
}

/// The vertices given with --outline, metres (not yet checked).
#[derive(Clone, Debug)]
pub struct OutlinePoints(pub Vec<Point>);

/// Parses "X,Y X,Y …" into points; the outline is checked when the pane is made.
fn parse_outline(s: &str) -> Result<OutlinePoints, String> {
    s.split_whitespace()
        .map(|pair| {
            parse_point(pair).map_err(|_| {
                format!("expected the outline as \"X,Y X,Y X,Y …\" in metres, got '{pair}' in it")
            })
        })
        .collect::<Result<Vec<Point>, String>>()
        .map(OutlinePoints)
}

/// Where and how hard the pane is hit.
#[derive(Args, Debug, Clone)]
pub struct HitArgs {
    /// Impact point "X,Y", metres from the lower-left corner (default: the pane's centre).
    #[arg(long, value_name = "X,Y", value_parser = parse_point, allow_hyphen_values = true)]
    pub at: Option<Point>,
    /// Impact velocity, m/s (0 to 2000; about 10 breaks the default pane at its centre).
    #[arg(
        long,
        default_value_t = 20.0,
        value_name = "V",
        allow_negative_numbers = true
    )]
    pub velocity: f64,
}

#[derive(Args, Debug)]
pub struct BreakArgs {
    #[command(flatten)]
    pub pane: PaneArgs,
    #[command(flatten)]
    pub hit: HitArgs,
    /// A strike "X,Y,V" (metres, metres, m/s); repeat it for several strikes, applied in
    /// order (they replace --at and --velocity). Each lands on one piece: held glass may
    /// break, a loose piece is knocked out, a hole is a miss.
    #[arg(long = "strike", value_name = "X,Y,V", value_parser = parse_strike, allow_hyphen_values = true)]
    pub strikes: Vec<(Point, f64)>,
    /// Seed of the strikes' randomness (same seed, same fracture); strike i uses N + i.
    #[arg(long, default_value_t = 0, value_name = "N")]
    pub seed: u64,
    /// Output file; its extension picks the format: .json, .svg, .png or
    /// .glb (glTF 2.0 binary of the shards).
    /// Without it, JSON goes to stdout.
    #[arg(short = 'o', long = "output", value_name = "FILE")]
    pub output: Option<PathBuf>,
}

/// When the pieces a strike frees fall.
#[derive(clap::ValueEnum, Clone, Copy, Debug, PartialEq, Eq)]
pub enum ReleaseArg {
    /// Right after the strike, pushed by the projectile.
    OnStrike,
    /// They wait in the pane; every loose piece is knocked out after the last strike.
    OnKnockOut,
}

#[derive(Args, Debug)]
pub struct SimulateArgs {
    #[command(flatten)]
    pub strike: BreakArgs,
    /// Simulated time after the last strike, seconds (0.1 to 600; at most 60 for a .glb).
    #[arg(
        long,
        default_value_t = 10.0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub seconds: f64,
    /// When freed pieces fall.
    #[arg(long, default_value = "on-strike", value_name = "WHEN")]
    pub release: ReleaseArg,
    /// Mass of the projectile, kg (0 to 1000); its momentum pushes the freed pieces.
    #[arg(
        long,
        default_value_t = 0.1,
        value_name = "KG",
        allow_negative_numbers = true
    )]
    pub projectile_mass: f64,
    /// Shards collide with each other too (slower; see ARCHITECTURE.md).
    #[arg(long)]
    pub shard_contacts: bool,
    /// Each shard collides as its convex parts, not its convex hull.
    #[arg(long)]
    pub convex_parts: bool,
}

#[derive(Args, Debug)]
pub struct GalleryArgs {
    #[command(flatten)]
    pub pane: PaneArgs,
    /// Output PNG file.
    #[arg(short = 'o', long = "output", value_name = "FILE.png")]
    pub output: PathBuf,
}

#[derive(Args, Debug)]
pub struct BenchArgs {
    #[command(flatten)]
    pub pane: PaneArgs,
    #[command(flatten)]
    pub hit: HitArgs,
    /// Number of strikes, seeds 0 to N-1 (1 to 1000000).
    #[arg(long, default_value_t = 200, value_name = "N")]
    pub strikes: u32,
    /// Scale of the bending-crack step length (0.5: finer cracks, about twice the segments).
    /// Between 0.01 and 10.
    #[arg(
        long,
        default_value_t = 1.0,
        value_name = "S",
        allow_negative_numbers = true
    )]
    pub step_scale: f64,
    /// Test every new segment against all edges instead of using the grid (baseline).
    #[arg(long)]
    pub all_pairs: bool,
}

/// Parses "X,Y" into a point; the numbers are checked later against the pane.
fn parse_point(s: &str) -> Result<Point, String> {
    let (x, y) = s
        .split_once(',')
        .ok_or_else(|| format!("expected X,Y in metres (e.g. 0.7,0.7), got '{s}'"))?;
    let num = |t: &str| {
        t.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{}' is not a number (expected X,Y in metres)", t.trim()))
    };
    Ok(Point::new(num(x)?, num(y)?))
}

/// Parses "X,Y,V" into a point and a velocity; checked later like --at.
fn parse_strike(s: &str) -> Result<(Point, f64), String> {
    let usage = || format!("expected X,Y,V (metres, metres, m/s; e.g. 0.7,0.7,25), got '{s}'");
    let mut parts = s.split(',');
    let (Some(x), Some(y), Some(v), None) =
        (parts.next(), parts.next(), parts.next(), parts.next())
    else {
        return Err(usage());
    };
    let num = |t: &str| t.trim().parse::<f64>().map_err(|_| usage());
    Ok((Point::new(num(x)?, num(y)?), num(v)?))
}
