//! What one strike did.

use crate::model::BreakDecision;
use crate::pane::Strike;

/// What a strike landed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Hit {
    /// Glass held in the frame: fragment `fragment` (its id before the
    /// strike). Whether it broke is [`StrikeOutcome::broke`].
    Glass {
        /// Id of the struck fragment.
        fragment: u32,
    },
    /// A loose piece still in place: the strike knocked it out.
    Loose {
        /// Id of the piece, now among [`crate::Fracture::fallen`].
        fragment: u32,
    },
    /// No glass there (a hole left by a piece that fell, or the edge of
    /// one): a miss.
    Hole,
}

/// What one strike did.
#[derive(Clone, Debug, PartialEq)]
pub struct StrikeOutcome {
    /// The strike as given.
    pub strike: Strike,
    /// What it landed on.
    pub hit: Hit,
    /// The break decision (limit and crack energy); `None` when it did not
    /// land on held glass.
    pub decision: Option<BreakDecision>,
    /// True when the glass cracked: the crack energy was positive and at
    /// least one crack ran into the glass (a strike exactly on a corner can
    /// aim all of its few cracks off the pane).
    pub broke: bool,
    /// Number of radial cracks planned (0 when it did not break).
    pub radials: usize,
}

impl StrikeOutcome {
    /// True when the strike found no glass.
    pub fn missed(&self) -> bool {
        self.hit == Hit::Hole
    }
}
