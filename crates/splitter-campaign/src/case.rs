//! The text format of a replayable case: a pane, then strikes and
//! knock-outs in order.
//!
//! ```text
//! # case 1: what went wrong (comment lines start with '#')
//! pane width=0.5 height=0.2 thickness=0.006 glass=laminated
//! strike x=0.1 y=0 v=35 seed=7
//! knock_out_loose
//! strike x=0.1 y=0 v=35 seed=7
//! ```
//!
//! Cases are separated by blank lines. Numbers are printed in Rust's
//! shortest round-trip form, so a case replays bit for bit.

use core::fmt;
use splitter::{Pane, Point, Strike};

/// One action on a pane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Action {
    /// `Fracture::strike`.
    Strike(Strike),
    /// `Fracture::knock_out_loose`.
    KnockOut,
}

/// A pane and what is done to it, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Case {
    /// What the case is about (its comment line without the `#`), if any.
    pub title: String,
    /// The pane.
    pub pane: Pane,
    /// The actions, in order.
    pub actions: Vec<Action>,
}

impl fmt::Display for Case {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if !self.title.is_empty() {
            writeln!(f, "# {}", self.title)?;
        }
        let p = &self.pane;
        writeln!(
            f,
            "pane width={:?} height={:?} thickness={:?} glass={}",
            p.width, p.height, p.thickness, p.glass
        )?;
        for action in &self.actions {
            match action {
                Action::Strike(s) => writeln!(
                    f,
                    "strike x={:?} y={:?} v={:?} seed={}",
                    s.at.x, s.at.y, s.velocity, s.seed
                )?,
                Action::KnockOut => writeln!(f, "knock_out_loose")?,
            }
        }
        Ok(())
    }
}

/// Parses every case in `text`. Errors name the line.
pub fn parse(text: &str) -> Result<Vec<Case>, String> {
    let mut cases = Vec::new();
    let mut title = String::new();
    let mut current: Option<Case> = None;
    for (n, line) in text.lines().enumerate() {
        let line = line.trim();
        let at = |e: String| format!("line {}: {e}", n + 1);
        if line.is_empty() {
            cases.extend(current.take());
            continue;
        }
        if let Some(comment) = line.strip_prefix('#') {
            if current.is_none() {
                title = comment.trim().to_string();
            }
            continue;
        }
        let mut words = line.split_whitespace();
        let head = words.next().unwrap_or_default();
        let fields = fields(words).map_err(at)?;
        match head {
            "pane" => {
                cases.extend(current.take());
                let glass = fields.text("glass").map_err(at)?;
                let pane = Pane::new(
                    fields.number("width").map_err(at)?,
                    fields.number("height").map_err(at)?,
                    fields.number("thickness").map_err(at)?,
                )
                .with_glass(glass.parse().map_err(at)?);
                current = Some(Case {
                    title: std::mem::take(&mut title),
                    pane,
                    actions: Vec::new(),
                });
            }
            "strike" | "knock_out_loose" => {
                let case = current
                    .as_mut()
                    .ok_or_else(|| at(format!("'{head}' before any pane")))?;
                case.actions.push(if head == "strike" {
                    let at_point = Point::new(
                        fields.number("x").map_err(at)?,
                        fields.number("y").map_err(at)?,
                    );
                    let seed = fields.text("seed").map_err(at)?;
                    let seed = seed.parse().map_err(|e| at(format!("seed: {e}")))?;
                    Action::Strike(Strike::new(at_point, fields.number("v").map_err(at)?, seed))
                } else {
                    Action::KnockOut
                });
            }
            other => return Err(at(format!("unknown line '{other}'"))),
        }
    }
    cases.extend(current);
    Ok(cases)
}

/// The `key=value` words of a line.
struct Fields<'a>(Vec<(&'a str, &'a str)>);

fn fields<'a>(words: impl Iterator<Item = &'a str>) -> Result<Fields<'a>, String> {
    words
        .map(|w| {
            w.split_once('=')
                .ok_or_else(|| format!("'{w}' is not key=value"))
        })
        .collect::<Result<_, _>>()
        .map(Fields)
}

impl Fields<'_> {
    fn text(&self, key: &str) -> Result<&str, String> {
        self.0
            .iter()
            .find(|(k, _)| *k == key)
            .map(|(_, v)| *v)
            .ok_or_else(|| format!("no '{key}='"))
    }

    fn number(&self, key: &str) -> Result<f64, String> {
        let text = self.text(key)?;
        text.parse().map_err(|e| format!("{key}={text}: {e}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::Glass;

    #[test]
    fn a_case_prints_and_parses_back_bit_for_bit() {
        let case = Case {
            title: "case 1: an example".into(),
            pane: Pane::new(0.1 + 0.2, 1e-2, 5e-4).with_glass(Glass::Laminated),
            actions: vec![
                Action::Strike(Strike::new(
                    Point::new(5e-324, 0.3),
                    1999.9999999999998,
                    u64::MAX,
                )),
                Action::KnockOut,
                Action::Strike(Strike::new(Point::new(-0.0, 0.0), 20.0, 0)),
            ],
        };
        let text = format!("{case}\n{case}");
        let back = parse(&text).unwrap();
        assert_eq!(back, vec![case.clone(), case.clone()]);
        let Action::Strike(s) = back[0].actions[2] else {
            panic!()
        };
        assert!(s.at.x.is_sign_negative());
    }

    #[test]
    fn malformed_lines_are_named() {
        assert!(parse("strike x=1 y=1 v=1 seed=1")
            .unwrap_err()
            .contains("line 1"));
        let e = parse("pane width=1 height=x thickness=0.006 glass=annealed").unwrap_err();
        assert!(e.contains("height=x"), "{e}");
        assert!(parse("pane width=1 height=1 thickness=0.006 glass=wood").is_err());
        assert!(parse("pane width=1\nfly").unwrap_err().contains("line 1"));
    }
}
