//! A long random campaign through the engine (the `splitter-campaign`
//! binary), and the case format that keeps what it finds replayable
//! (`tests/data/failing-cases.txt` holds the cases found so far).
//!
//! Every case is a random pane and up to ten strikes aimed where geometry
//! degenerates (see [`generate`]), with knock-outs between some of them.
//! After every action the fracture must pass `Fracture::validate` and
//! [`check_shards`].

mod case;
mod checks;
pub mod generate;

pub use case::{parse, Action, Case};
pub use checks::{check_shards, MASS_TOLERANCE};

use splitter::{Fracture, Model, Random};
use std::time::{Duration, Instant};

/// Where a replay went wrong: after which action, and what broke.
#[derive(Clone, Debug, PartialEq)]
pub struct Failure {
    /// Index of the action after which the check failed (`None`: creating
    /// the fracture).
    pub after: Option<usize>,
    /// What was wrong.
    pub what: String,
}

/// Applies `action` to `fracture`, then checks it.
fn apply(fracture: &mut Fracture, action: &Action, index: usize) -> Result<(), Failure> {
    let fail = |what: String| Failure {
        after: Some(index),
        what,
    };
    match action {
        Action::Strike(s) => {
            fracture
                .strike(s)
                .map_err(|e| fail(format!("strike refused: {e}")))?;
        }
        Action::KnockOut => {
            fracture.knock_out_loose();
        }
    }
    Ok(())
}

/// Both checks: `Fracture::validate`, then [`check_shards`].
fn check(fracture: &Fracture, index: usize) -> Result<(), Failure> {
    let fail = |what: String| Failure {
        after: Some(index),
        what,
    };
    fracture.validate().map_err(|e| fail(e.to_string()))?;
    check_shards(fracture).map_err(fail)
}

/// Replays `case` under the 2004 model, checking `Fracture::validate` and
/// [`check_shards`] after every action. Returns the fracture, or the first
/// failure.
pub fn replay(case: &Case) -> Result<Fracture, Failure> {
    let model = Model::splitter_2004();
    let mut fracture = Fracture::new(&case.pane, &model).map_err(|e| Failure {
        after: None,
        what: e.to_string(),
    })?;
    for (i, action) in case.actions.iter().enumerate() {
        apply(&mut fracture, action, i)?;
        check(&fracture, i)?;
    }
    Ok(fracture)
}

/// The shortest case that still fails: the actions after the failing one
/// dropped, then each earlier action dropped in turn while the case still
/// fails.
pub fn minimise(case: &Case, failure: &Failure) -> Case {
    let mut best = case.clone();
    if let Some(after) = failure.after {
        best.actions.truncate(after + 1);
    }
    let mut i = 0;
    while i < best.actions.len() {
        let mut shorter = best.clone();
        shorter.actions.remove(i);
        if !shorter.actions.is_empty() && replay(&shorter).is_err() {
            best = shorter;
        } else {
            i += 1;
        }
    }
    best
}

/// What running one random case found.
#[derive(Clone, Debug)]
pub struct Run {
    /// The case as played (up to the failure, if any).
    pub case: Case,
    /// Strikes made.
    pub strikes: u64,
    /// The first failure.
    pub failure: Option<Failure>,
    /// The slowest strike and the index of its action.
    pub slowest_strike: (Duration, usize),
    /// The slowest `Fracture::validate` and the index of its action.
    pub slowest_validate: (Duration, usize),
    /// Time spent in strikes and knock-outs, in `Fracture::validate`, and
    /// in [`check_shards`].
    pub spent: [Duration; 3],
}

/// Plays random case number `index` of the campaign seeded `seed`,
/// checking after every action.
pub fn run(seed: u64, index: u64) -> Run {
    let mut rng = Random::new(seed ^ index.wrapping_mul(0x9e37_79b9_7f4a_7c15));
    let (pane, most) = generate::pane(&mut rng);
    let mut run = Run {
        case: Case {
            title: format!("campaign seed {seed} case {index}"),
            pane: pane.clone(),
            actions: Vec::new(),
        },
        strikes: 0,
        failure: None,
        slowest_strike: (Duration::ZERO, 0),
        slowest_validate: (Duration::ZERO, 0),
        spent: [Duration::ZERO; 3],
    };
    let mut fracture = match Fracture::new(&pane, &Model::splitter_2004()) {
        Ok(f) => f,
        Err(e) => {
            run.failure = Some(Failure {
                after: None,
                what: format!("pane refused: {e}"),
            });
            return run;
        }
    };
    let mut earlier = Vec::new();
    for n in 0..1 + rng.below(most) {
        if n > 0 && generate::knock_out(&mut rng) {
            if let Err(failure) = run.play(&mut fracture, Action::KnockOut) {
                run.failure = Some(failure);
                return run;
            }
        }
        let strike = generate::strike(&mut rng, &fracture, &earlier);
        earlier.push(strike);
        if let Err(failure) = run.play(&mut fracture, Action::Strike(strike)) {
            run.failure = Some(failure);
            return run;
        }
    }
    run
}

impl Run {
    /// Records `action`, applies it to `fracture` and checks the result,
    /// timing the action (when a strike) and the validation.
    fn play(&mut self, fracture: &mut Fracture, action: Action) -> Result<(), Failure> {
        let i = self.case.actions.len();
        self.case.actions.push(action);
        let started = Instant::now();
        let applied = apply(fracture, &action, i);
        let took = started.elapsed();
        self.spent[0] += took;
        if let Action::Strike(_) = action {
            self.strikes += 1;
            if took > self.slowest_strike.0 {
                self.slowest_strike = (took, i);
            }
        }
        applied?;
        let started = Instant::now();
        let valid = fracture.validate();
        let took = started.elapsed();
        self.spent[1] += took;
        if took > self.slowest_validate.0 {
            self.slowest_validate = (took, i);
        }
        valid.map_err(|e| Failure {
            after: Some(i),
            what: e.to_string(),
        })?;
        let started = Instant::now();
        let shards = check_shards(fracture);
        self.spent[2] += started.elapsed();
        shards.map_err(|what| Failure {
            after: Some(i),
            what,
        })
    }
}
