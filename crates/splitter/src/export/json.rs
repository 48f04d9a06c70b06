//! The `splitter.fracture/1` JSON document: the pane, its strikes, every
//! crack segment, the fragments in place and those that fell.
//!
//! One builder for every binding (the CLI's `.json` output, the Python
//! package's `Pane.to_json`), so their bytes are equal by construction.
//! Floats are written in full (shortest round-trip form); object keys in
//! alphabetical order (serde_json's default map).

use crate::fracture::{Fracture, Hit};
use crate::fragments::Fragment;
use crate::geometry::Point;
use serde_json::{json, Value};

fn point(p: Point) -> Value {
    json!([p.x, p.y])
}

fn ring(r: &[Point]) -> Value {
    Value::Array(r.iter().map(|&p| point(p)).collect())
}

fn segment(s: &[Point; 2]) -> Value {
    json!([point(s[0]), point(s[1])])
}

/// The fracture as a JSON value.
fn to_value(fracture: &Fracture) -> Value {
    let pane = fracture.pane();
    let strikes: Vec<Value> = fracture
        .strikes()
        .iter()
        .map(|s| {
            let (hit, fragment) = match s.hit {
                Hit::Glass { fragment } => ("glass", Some(fragment)),
                Hit::Loose { fragment } => ("loose", Some(fragment)),
                Hit::Hole => ("hole", None),
            };
            json!({
                "at": point(s.strike.at),
                "velocity": s.strike.velocity,
                "seed": s.strike.seed,
                "hit": hit,
                "fragment": fragment,
                "missed": s.missed(),
                "broke": s.broke,
                "limit": s.decision.map(|d| d.limit),
            })
        })
        .collect();
    let cracks: Vec<Value> = fracture.cracks().map(|s| segment(&s)).collect();
    let crack_times: Vec<Value> = fracture.crack_times().map(|t| json!(t)).collect();
    let crack_strikes: Vec<u32> = fracture.crack_strikes().collect();
    let fragments: Vec<Value> = fracture.fragments().iter().map(fragment).collect();
    let fallen: Vec<Value> = fracture.fallen().iter().map(fragment).collect();
    let mut pane_value = json!({
        "width": pane.width,
        "height": pane.height,
        "thickness": pane.thickness,
        "glass": pane.glass.name(),
    });
    // Only a shaped pane has an outline: a rectangle's bytes stay as
    // they were before outlines.
    if let Some(outline) = pane.outline() {
        pane_value["outline"] = ring(outline.points());
    }
    json!({
        "schema": "splitter.fracture/1",
        "pane": pane_value,
        "strikes": strikes,
        "cracks": cracks,
        "crack_times": crack_times,
        "crack_strikes": crack_strikes,
        "fragments": fragments,
        "fallen": fallen,
    })
}

fn fragment(f: &Fragment) -> Value {
    json!({
        "id": f.id,
        "outer": ring(&f.outer),
        "holes": Value::Array(f.holes.iter().map(|h| ring(h)).collect()),
        "cracks": Value::Array(f.cracks.iter().map(segment).collect()),
        "area": f.area,
        "frame_contact": f.frame_contact,
        "loose": f.loose,
    })
}

/// The `splitter.fracture/1` JSON text of `fracture` (one line, no
/// trailing newline).
///
/// ```
/// use splitter::{Fracture, Model, Pane, Strike};
/// let pane = Pane::default();
/// let fracture = Fracture::of(&pane, &Strike::new(pane.center(), 20.0, 1), &Model::splitter_2004())?;
/// let text = splitter::export::json(&fracture);
/// let doc: serde_json::Value = serde_json::from_str(&text).unwrap();
/// assert_eq!(doc["schema"], "splitter.fracture/1");
/// assert_eq!(doc["fragments"].as_array().unwrap().len(), fracture.fragments().len());
/// # Ok::<(), splitter::Error>(())
/// ```
pub fn json(fracture: &Fracture) -> String {
    to_value(fracture).to_string()
}
