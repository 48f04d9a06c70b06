//! Every case an independent random campaign found failing (and every case
//! our own campaign finds) replays with `validate()` and correct shards
//! after every strike.
//!
//! Some of the independent cases were found on panes thinner than
//! [`MIN_THICKNESS`], accepted then: such a pane is now refused with a
//! clear error, and its case replays at the least thickness instead (the
//! thickness changes only masses, and the size of tempered dice).

use splitter::{Error, Fracture, Glass, Model, MIN_THICKNESS};
use splitter_campaign::{parse, replay};

#[test]
fn every_recorded_case_validates_after_every_strike_with_correct_masses() {
    let text = include_str!("data/failing-cases.txt");
    let cases = parse(text).unwrap();
    assert!(cases.len() >= 64, "{} cases", cases.len());
    let mut failures = Vec::new();
    let mut thin = 0;
    for case in &cases {
        let mut case = case.clone();
        if case.pane.thickness < MIN_THICKNESS {
            assert_ne!(case.pane.glass, Glass::Tempered, "{}", case.title);
            let refused = Fracture::new(&case.pane, &Model::splitter_2004()).unwrap_err();
            assert!(
                matches!(
                    refused,
                    Error::OutOfRange {
                        what: "pane thickness",
                        ..
                    }
                ),
                "{}: {refused}",
                case.title
            );
            case.pane.thickness = MIN_THICKNESS;
            thin += 1;
        }
        if let Err(f) = replay(&case) {
            failures.push(format!(
                "{}: after action {:?}: {}",
                case.title, f.after, f.what
            ));
        }
    }
    assert!(
        failures.is_empty(),
        "{} of {} cases fail ({thin} replayed at the least thickness):\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
