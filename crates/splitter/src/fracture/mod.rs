//! The pipeline's front door: a pane, its strikes, its fragments.

mod fingerprint;
mod identity;
mod locate;
mod outcome;
mod times;

pub use outcome::{Hit, StrikeOutcome};

use crate::arrangement::{Arrangement, BroadPhase, EdgeKind};
use crate::error::Error;
use crate::fragments::{self, FaceKey, Faces, Fragment};
use crate::geometry::{Point, Segment};
use crate::glass::Glass;
use crate::invalid::{ensure, Invalid};
use crate::model::{is_held, strength, BreakDecision, CrackPlan, Model};
use crate::pane::{Pane, Strike};
use crate::rng::Random;
use crate::solid::Shard;
use crate::triangulate::Triangulator;
use crate::{dicing, growth, punch};
use identity::Ids;
use std::collections::BTreeMap;

/// A pane, the strikes it took, and the pieces they made.
///
/// Strikes accumulate. Each lands on one piece: held glass breaks (more
/// easily once cracked, see [`crate::strength_left`]) and its new cracks
/// stop at the cracks around it; a loose piece still in place is knocked
/// out; a hole is a miss. Fragments that a strike leaves alone keep their
/// ids.
///
/// ```
/// use splitter::{Fracture, Hit, Model, Pane, Point, Strike};
/// let pane = Pane::default();
/// let mut fracture = Fracture::new(&pane, &Model::splitter_2004()).unwrap();
/// assert_eq!(fracture.fragments().len(), 1); // intact
/// let outcome = fracture.strike(&Strike::new(Point::new(0.7, 0.7), 40.0, 3)).unwrap();
/// assert!(outcome.broke);
/// assert!(fracture.fragments().iter().any(|f| f.loose));
/// let fell = fracture.knock_out_loose();
/// assert!(!fell.is_empty());
/// // The centre fell out: a second strike there finds a hole.
/// let again = fracture.strike(&Strike::new(Point::new(0.7, 0.7), 40.0, 4)).unwrap();
/// assert_eq!(again.hit, Hit::Hole);
/// ```
#[derive(Clone, Debug)]
pub struct Fracture {
    model: Model,
    arrangement: Arrangement,
    strikes: Vec<StrikeOutcome>,
    /// Pieces in place, held or loose.
    fragments: Vec<Fragment>,
    /// Face key of each piece in place.
    keys: Vec<FaceKey>,
    /// Pieces knocked out of the pane, in the order they fell.
    fallen: Vec<Fragment>,
    /// Face key → index in `fallen`.
    fallen_by_key: BTreeMap<FaceKey, usize>,
    /// Laminated glass: the polygons punched through the interlayer.
    punched: Vec<Vec<Point>>,
    ids: Ids,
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
            keys: Vec::new(),
            fallen: Vec::new(),
            fallen_by_key: BTreeMap::new(),
            punched: Vec::new(),
            ids: Ids::default(),
        };
        fracture.rebuild_fragments(None);
        Ok(fracture)
    }

    /// `pane` after one `strike`, under `model`.
    pub fn of(pane: &Pane, strike: &Strike, model: &Model) -> Result<Self, Error> {
        let mut fracture = Self::new(pane, model)?;
        fracture.strike(strike)?;
        Ok(fracture)
    }

    /// Applies a strike to the piece it lands on: held glass may break (its
    /// cracks stop at existing cracks, and the fragments are rebuilt), a
    /// loose piece is knocked out, a hole is a miss.
    pub fn strike(&mut self, strike: &Strike) -> Result<&StrikeOutcome, Error> {
        let pane = self.arrangement.pane().clone();
        strike.validate(&pane)?;
        let reach = crate::tolerance::CLOSE * self.arrangement.tolerance();
        let target = locate::locate(&self.fragments, &self.fallen, strike.at, reach);
        let mut outcome = StrikeOutcome {
            strike: *strike,
            hit: Hit::Hole,
            decision: None,
            broke: false,
            radials: 0,
        };
        match target {
            None => {}
            Some(index) if self.fragments[index].loose => {
                outcome.hit = Hit::Loose {
                    fragment: self.fragments[index].id,
                };
                self.knock_out(index);
            }
            Some(index) => {
                let fragment = &self.fragments[index];
                outcome.hit = Hit::Glass {
                    fragment: fragment.id,
                };
                let cracked = self.is_cracked().then(|| fragment.area / pane.area());
                let punches = self.punched.len();
                let (decision, radials, broke, built) = self.break_glass(strike, cracked)?;
                outcome.decision = Some(decision);
                outcome.radials = radials;
                outcome.broke = broke;
                if broke {
                    self.rebuild_fragments(built);
                } else if self.punched.len() > punches {
                    // A punch over glass cracked before, whose outline
                    // runs only along old cracks and the frame, cuts
                    // nothing new, but the pieces inside it fall.
                    self.update_loose();
                }
            }
        }
        self.strikes.push(outcome);
        Ok(self.strikes.last().expect("just pushed"))
    }

    /// Knocks every loose piece still in place out of the pane; returns
    /// them: the newest part of [`Fracture::fallen`].
    pub fn knock_out_loose(&mut self) -> &[Fragment] {
        let first = self.fallen.len();
        // One pass: the held pieces stay in order, the loose ones fall in
        // order (a diced tempered pane has tens of thousands).
        let fragments = std::mem::take(&mut self.fragments);
        let keys = std::mem::take(&mut self.keys);
        for (piece, key) in fragments.into_iter().zip(keys) {
            if piece.loose {
                self.fall(piece, key);
            } else {
                self.fragments.push(piece);
                self.keys.push(key);
            }
        }
        &self.fallen[first..]
    }

    /// True once any strike has cracked the pane.
    pub fn is_cracked(&self) -> bool {
        self.arrangement.crack_count() > 0
    }

    /// Decides and, if it breaks, grows the strike's cracks. Returns the
    /// decision, the number of radials planned, whether cracks were added,
    /// and the new faces when the growth built them itself (tempered
    /// dicing: the same faces [`fragments::build`] would find).
    #[allow(clippy::type_complexity)]
    fn break_glass(
        &mut self,
        strike: &Strike,
        cracked: Option<f64>,
    ) -> Result<(BreakDecision, usize, bool, Option<Faces>), Error> {
        let pane = self.arrangement.pane().clone();
        let model = &self.model;
        let mut rng = Random::new(strike.seed);
        let decision =
            strength::decide(model, &pane, strike.at, strike.velocity, cracked, &mut rng);
        if !decision.broke() {
            return Ok((decision, 0, false, None));
        }
        let off_pane = Error::StrikeOffPane {
            x: strike.at.x,
            y: strike.at.y,
            width: pane.width,
            height: pane.height,
        };
        let before = self.arrangement.crack_count();
        let mut radials = 0;
        let mut built = None;
        // This strike's number: its cracks' fronts carry it.
        let index = self.strikes.len() as u32;
        match pane.glass {
            Glass::Tempered => {
                let origin = (index, strike.at);
                built = dicing::dice(&mut self.arrangement, origin, model, &mut rng);
            }
            Glass::Annealed | Glass::Laminated => {
                let origin = self.arrangement.insert_point(strike.at).ok_or(off_pane)?;
                let model = model.for_glass(pane.glass);
                let plan = CrackPlan::new(&model, decision.energy, &mut rng);
                radials = plan.radials.len();
                let unit = model.unit_length(&pane);
                self.arrangement.refine_grid(plan.grid_cell(&model) * unit);
                let arrangement = &mut self.arrangement;
                growth::grow(arrangement, (index, origin), &plan, &model, unit, &mut rng);
                let radius = model.projectile_radius;
                if pane.glass == Glass::Laminated && strike.velocity >= model.punch_velocity {
                    let ring = punch::polygon(&self.arrangement, strike.at, radius);
                    let impact = (index, strike.at);
                    punch::cut(&mut self.arrangement, &ring, &self.fallen, impact);
                    self.punched.push(ring);
                }
            }
        }
        // A strike exactly on a corner can aim every crack off the pane.
        let broke = self.arrangement.crack_count() > before;
        Ok((decision, radials, broke, built))
    }

    /// Moves piece `index` from the pane to [`Fracture::fallen`].
    fn knock_out(&mut self, index: usize) {
        let piece = self.fragments.remove(index);
        let key = self.keys.remove(index);
        self.fall(piece, key);
    }

    /// Records `piece` (face `key`), already out of `fragments`, as fallen.
    fn fall(&mut self, mut piece: Fragment, key: FaceKey) {
        self.ids.knock_out(key);
        piece.loose = true;
        self.fallen_by_key.insert(key, self.fallen.len());
        self.fallen.push(piece);
    }

    /// Rebuilds the pieces from the arrangement, or takes `built` (faces
    /// made together with the cracks, identical to what
    /// [`fragments::build`] finds).
    fn rebuild_fragments(&mut self, built: Option<Faces>) {
        let pane = self.arrangement.pane().clone();
        let built = built.unwrap_or_else(|| fragments::build(&self.arrangement));
        let assigned = self.ids.assign(built, pane.area());
        let (mut fragments, keys) = (assigned.fragments, assigned.keys);
        let mut triangulator = Triangulator::new(self.quantum());
        let separated = self.arrangement.is_well_separated();
        for f in &mut fragments {
            triangulator.triangulate(f, separated);
            f.loose = self.falls(f);
        }
        self.fragments = fragments;
        self.keys = keys;
        // A fallen piece's outline gains a vertex where a new crack ends
        // on it: keep its record in step with the arrangement.
        for (key, mut face) in assigned.gone {
            let Some(&i) = self.fallen_by_key.get(&key) else {
                continue;
            };
            let old = &self.fallen[i];
            if face.outer != old.outer || face.holes != old.holes {
                face.id = old.id;
                face.loose = true;
                triangulator.triangulate(&mut face, separated);
                self.fallen[i] = face;
            }
        }
    }

    /// Sets each piece in place loose by its glass's rule again.
    fn update_loose(&mut self) {
        let loose: Vec<bool> = self.fragments.iter().map(|f| self.falls(f)).collect();
        for (f, loose) in self.fragments.iter_mut().zip(loose) {
            f.loose = loose;
        }
    }

    /// True when `f` (triangulated) cannot stay in the pane: annealed glass
    /// keeps what the frame can hold ([`is_held`]); broken tempered glass
    /// keeps nothing; laminated glass keeps everything its interlayer
    /// holds, which is all but the punched discs.
    fn falls(&self, f: &Fragment) -> bool {
        let pane = self.pane();
        match pane.glass {
            Glass::Annealed => !is_held(&self.model, pane, f.area, f.frame_contact),
            Glass::Tempered => self.is_cracked(),
            Glass::Laminated => punch::is_punched(f, &self.punched),
        }
    }

    /// The triangulator's integer grid step, metres.
    fn quantum(&self) -> f64 {
        self.arrangement.tolerance() / crate::tolerance::GRID_STEPS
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

    /// Every piece still in the pane, held or loose; one held fragment when
    /// intact.
    pub fn fragments(&self) -> &[Fragment] {
        &self.fragments
    }

    /// Every piece knocked out of the pane (by a strike or by
    /// [`Fracture::knock_out_loose`]), in the order they fell.
    pub fn fallen(&self) -> &[Fragment] {
        &self.fallen
    }

    /// The arrangement holding all crack geometry.
    pub fn arrangement(&self) -> &Arrangement {
        &self.arrangement
    }

    /// Every fragment in place as a solid shard (mesh and mass properties).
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

    /// Checks every invariant of the arrangement and the fragments: the
    /// pieces in place and those that fell tile the pane, ids are unique,
    /// and each piece in place is loose exactly when its glass's rule says
    /// it falls.
    pub fn validate(&self) -> Result<(), Invalid> {
        self.arrangement.validate()?;
        let every: Vec<&Fragment> = self.fragments.iter().chain(&self.fallen).collect();
        fragments::validate(self.pane(), &every, self.quantum())?;
        let internal: usize = self.fragments.iter().map(|f| f.cracks.len()).sum();
        ensure!(
            internal <= self.arrangement.crack_count(),
            "fragments list more internal cracks than there are cracks"
        );
        for f in &self.fragments {
            ensure!(
                f.loose == self.falls(f),
                "fragment {}: loose is {} but the {} glass rule says {}",
                f.id,
                f.loose,
                self.pane().glass,
                !f.loose
            );
        }
        Ok(())
    }
}
