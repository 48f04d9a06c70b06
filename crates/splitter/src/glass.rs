//! Kinds of glass.

use core::fmt;
use core::str::FromStr;

/// What the pane is made of: how strong it is and how it breaks.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Glass {
    /// Float glass: the 2004 report's model. Radial cracks, rings of the
    /// spider web, wandering bending cracks; pieces the frame cannot hold
    /// fall.
    #[default]
    Annealed,
    /// Toughened glass: 4–5 times as strong, and once broken the whole pane
    /// dices into small blunt pieces, every one of them loose.
    Tempered,
    /// Two plies bonded by a plastic interlayer: radial and concentric
    /// cracks, but the interlayer holds every piece, except that a hard hit
    /// punches a hole about the projectile's size (beside an old hole, it
    /// enlarges that one).
    Laminated,
}

impl Glass {
    /// Every kind, in a fixed order.
    pub const ALL: [Glass; 3] = [Glass::Annealed, Glass::Tempered, Glass::Laminated];

    /// The kind's lower-case name, as the CLI and JSON spell it.
    pub fn name(self) -> &'static str {
        match self {
            Glass::Annealed => "annealed",
            Glass::Tempered => "tempered",
            Glass::Laminated => "laminated",
        }
    }
}

impl fmt::Display for Glass {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Glass {
    type Err = String;

    /// Parses `annealed`, `tempered` or `laminated` (any case).
    fn from_str(s: &str) -> Result<Self, String> {
        Glass::ALL
            .into_iter()
            .find(|g| g.name().eq_ignore_ascii_case(s.trim()))
            .ok_or_else(|| format!("unknown glass '{s}': expected annealed, tempered or laminated"))
    }
}
