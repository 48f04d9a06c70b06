//! `StrikeReport`: what one strike did.

use pyo3::prelude::*;
use splitter::{Hit, StrikeOutcome};

/// What one strike did: where it landed, whether the glass broke, and the
/// break decision (all read-only).
#[pyclass(module = "splitter_glass", frozen, get_all, eq)]
#[derive(Clone, Debug, PartialEq)]
pub struct StrikeReport {
    /// Impact point x, metres from the pane's lower-left corner.
    x: f64,
    /// Impact point y, metres.
    y: f64,
    /// Impact velocity, m/s.
    velocity: f64,
    /// The strike's seed.
    seed: u64,
    /// `"glass"` (held glass: it may have broken), `"loose"` (a loose
    /// piece still in place: knocked out, now among the fallen) or
    /// `"hole"` (no glass there: a miss).
    hit: &'static str,
    /// The id of the fragment struck; `None` for a hole.
    fragment: Option<u32>,
    /// True when the glass cracked.
    broke: bool,
    /// True when the strike found no glass (`hit == "hole"`).
    missed: bool,
    /// Number of radial cracks planned (0 when it did not break).
    radials: usize,
    /// The velocity the strike had to exceed there, m/s; `None` unless it
    /// hit held glass.
    limit: Option<f64>,
    /// Crack energy, velocity − limit, m/s (it breaks when > 0); `None`
    /// unless it hit held glass.
    energy: Option<f64>,
}

impl From<&StrikeOutcome> for StrikeReport {
    fn from(outcome: &StrikeOutcome) -> Self {
        let (hit, fragment) = match outcome.hit {
            Hit::Glass { fragment } => ("glass", Some(fragment)),
            Hit::Loose { fragment } => ("loose", Some(fragment)),
            Hit::Hole => ("hole", None),
        };
        StrikeReport {
            x: outcome.strike.at.x,
            y: outcome.strike.at.y,
            velocity: outcome.strike.velocity,
            seed: outcome.strike.seed,
            hit,
            fragment,
            broke: outcome.broke,
            missed: outcome.missed(),
            radials: outcome.radials,
            limit: outcome.decision.map(|d| d.limit),
            energy: outcome.decision.map(|d| d.energy),
        }
    }
}

#[pymethods]
impl StrikeReport {
    fn __repr__(&self) -> String {
        let fragment = self.fragment.map_or("None".to_string(), |f| f.to_string());
        format!(
            "StrikeReport(x={}, y={}, velocity={}, seed={}, hit='{}', fragment={fragment}, broke={}, radials={})",
            self.x,
            self.y,
            self.velocity,
            self.seed,
            self.hit,
            if self.broke { "True" } else { "False" },
            self.radials
        )
    }
}
