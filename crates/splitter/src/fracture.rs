//! The pipeline's front door: a pane, its strikes, its fragments.

use crate::arrangement::{Arrangement, BroadPhase, EdgeKind};
use crate::error::Error;
use crate::fragments::{self, Fragment};
use crate::geometry::Segment;
use crate::growth;
use crate::invalid::Invalid;
use crate::model::{strength, BreakDecision, CrackPlan, Model};
use crate::pane::{Pane, Strike};
use crate::rng::Random;
use crate::solid::Shard;
use crate::triangulate::Triangulator;

/// What one strike did.
#[derive(Clone, Debug, PartialEq)]
pub struct StrikeOutcome {
    /// The strike as given.
    pub strike: Strike,
    /// The break decision: limit and crack energy.
    pub decision: BreakDecision,
    /// True when the pane cracked: the crack energy was positive and at
    /// least one crack ran into the glass (a strike exactly on a corner can
    /// aim all of its few cracks off the pane).
    pub broke: bool,
    /// Number of radial cracks planned (0 when it did not break).
    pub radials: usize,
}

/// A pane, the strikes it took, and the pieces they made.
///
/// ```
/// use splitter::{Fracture, Model, Pane, Point, Strike};
/// let pane = Pane::default();
/// let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
/// assert_eq!(fracture.fragments().len(), 1); // intact
/// let outcome = fracture.strike(&Strike::new(Point::new(0.7, 0.7), 40.0, 3)).unwrap();
/// assert!(outcome.broke);
/// assert!(fracture.fragments().iter().any(|f| f.loose));
/// ```
#[derive(Clone, Debug)]
pub struct Fracture {
    model: Model,
    arrangement: Arrangement,
    strikes: Vec<StrikeOutcome>,
    fragments: Vec<Fragment>,
}

impl Fracture {
    /// An intact `pane` under `model`, using the grid broad phase.
    pub fn new(pane: &Pane, model: &Model) -> Result<Self, Error> {
        Self::with_broad_phase(pane, model, BroadPhase::Grid)
    }

    /// An intact `pane` under `model`, with the given broad phase
    /// ([`BroadPhase::AllPairs`] exists for benchmarks).
    pub fn with_broad_phase(
        pane: &Pane,
        model: &Model,
        broad_phase: BroadPhase,
    ) -> Result<Self, Error> {
        pane.validate()?;
        model.validate()?;
        let cell = 2.0 * model.step_length * model.unit_length(pane);
        let arrangement = Arrangement::new(pane, cell, broad_phase)?;
        let mut fracture = Fracture {
            model: model.clone(),
            arrangement,
            strikes: Vec::new(),
            fragments: Vec::new(),
        };
        fracture.rebuild_fragments();
        Ok(fracture)
    }

    /// `pane` after one `strike`, under `model`.
    pub fn of(pane: &Pane, strike: &Strike, model: &Model) -> Result<Self, Error> {
        let mut fracture = Self::new(pane, model)?;
        fracture.strike(strike)?;
        Ok(fracture)
    }

    /// Applies a strike: decides whether it breaks the glass and, if so,
    /// grows its cracks (stopping at existing cracks) and rebuilds the
    /// fragments. The break decision does not yet account for earlier
    /// cracks.
    pub fn strike(&mut self, strike: &Strike) -> Result<&StrikeOutcome, Error> {
        let pane = *self.arrangement.pane();
        strike.validate(&pane)?;
        let model = &self.model;
        let mut rng = Random::new(strike.seed);
        let decision = strength::decide(model, &pane, strike.at, strike.velocity, &mut rng);
        let mut radials = 0;
        let mut broke = false;
        if decision.broke() {
            let plan = CrackPlan::new(model, decision.energy, &mut rng);
            radials = plan.radials.len();
            let off_pane = || Error::StrikeOffPane {
                x: strike.at.x,
                y: strike.at.y,
                width: pane.width,
                height: pane.height,
            };
            let origin = self
                .arrangement
                .insert_point(strike.at)
                .ok_or_else(off_pane)?;
            let unit = model.unit_length(&pane);
            self.arrangement.refine_grid(plan.grid_cell(model) * unit);
            let before = self.arrangement.crack_count();
            growth::grow(&mut self.arrangement, origin, &plan, model, unit, &mut rng);
            // A strike exactly on a corner can aim every crack off the pane.
            broke = self.arrangement.crack_count() > before;
            if broke {
                self.rebuild_fragments();
            }
        }
        self.strikes.push(StrikeOutcome {
            strike: *strike,
            decision,
            broke,
            radials,
        });
        Ok(self.strikes.last().expect("just pushed"))
    }

    fn rebuild_fragments(&mut self) {
        self.fragments = fragments::build(&self.arrangement);
        let mut triangulator = Triangulator::new(self.quantum());
        let separated = self.arrangement.is_well_separated();
        for f in &mut self.fragments {
            triangulator.triangulate(f, separated);
        }
    }

    /// The triangulator's integer grid step, metres.
    fn quantum(&self) -> f64 {
        self.arrangement.tolerance() / 8.0
    }

    /// The pane.
    pub fn pane(&self) -> &Pane {
        self.arrangement.pane()
    }

    /// The model in use.
    pub fn model(&self) -> &Model {
        &self.model
    }

    /// Every strike so far, in order.
    pub fn strikes(&self) -> &[StrikeOutcome] {
        &self.strikes
    }

    /// Every fragment of the pane; one held fragment when intact.
    pub fn fragments(&self) -> &[Fragment] {
        &self.fragments
    }

    /// The arrangement holding all crack geometry.
    pub fn arrangement(&self) -> &Arrangement {
        &self.arrangement
    }

    /// Every fragment as a solid shard (mesh and mass properties).
    pub fn shards(&self) -> impl Iterator<Item = Shard> + '_ {
        let pane = self.pane();
        self.fragments.iter().map(move |f| Shard::of(f, pane))
    }

    /// Every crack segment once, split at every junction, metres.
    pub fn cracks(&self) -> impl Iterator<Item = Segment> + '_ {
        let arrangement = &self.arrangement;
        arrangement
            .edges()
            .iter()
            .filter(|e| e.kind == EdgeKind::Crack)
            .map(move |e| [arrangement.position(e.a), arrangement.position(e.b)])
    }

    /// Checks every invariant of the arrangement and the fragments.
    pub fn validate(&self) -> Result<(), Invalid> {
        self.arrangement.validate()?;
        fragments::validate(self.pane(), &self.fragments, self.quantum())?;
        let internal: usize = self.fragments.iter().map(|f| f.cracks.len()).sum();
        crate::invalid::ensure!(
            internal <= self.arrangement.crack_count(),
            "fragments list more internal cracks than there are cracks"
        );
        Ok(())
    }

    /// A 64-bit FNV-1a hash of everything the fracture outputs (strikes,
    /// cracks, fragments, triangles), bit for bit: equal fingerprints mean
    /// equal fractures. Used by the determinism goldens.
    pub fn fingerprint(&self) -> u64 {
        let mut h = Fnv::default();
        for s in &self.strikes {
            h.f64(s.strike.at.x);
            h.f64(s.strike.at.y);
            h.f64(s.strike.velocity);
            h.u64(s.strike.seed);
            h.u64(s.broke as u64);
        }
        for [a, b] in self.cracks() {
            h.point(a);
            h.point(b);
        }
        for f in &self.fragments {
            h.u64(f.id as u64);
            h.u64(f.loose as u64);
            h.f64(f.area);
            for ring in std::iter::once(&f.outer).chain(&f.holes) {
                h.u64(ring.len() as u64);
                ring.iter().for_each(|&p| h.point(p));
            }
            for [a, b] in &f.cracks {
                h.point(*a);
                h.point(*b);
            }
            f.triangles.vertices.iter().for_each(|&p| h.point(p));
            f.triangles.indices.iter().for_each(|&i| h.u64(i as u64));
        }
        h.0
    }
}

struct Fnv(u64);

impl Default for Fnv {
    fn default() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }
}

impl Fnv {
    fn u64(&mut self, v: u64) {
        for byte in v.to_le_bytes() {
            self.0 = (self.0 ^ byte as u64).wrapping_mul(0x0100_0000_01b3);
        }
    }
    fn f64(&mut self, v: f64) {
        self.u64(v.to_bits());
    }
    fn point(&mut self, p: crate::geometry::Point) {
        self.f64(p.x);
        self.f64(p.y);
    }
}
