//! SVG drawing: the pane (its rectangle or outline), loose fragments shaded, the cracks.

use splitter::{Fracture, Point};
use std::fmt::Write;

/// The fracture as an SVG document, 1 user unit = 1 mm, y up.
pub fn to_string(fracture: &Fracture) -> String {
    let pane = fracture.pane();
    let (w, h) = (pane.width * 1000.0, pane.height * 1000.0);
    let xy = |p: Point| (p.x * 1000.0, h - p.y * 1000.0);
    let mut s = String::new();
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="-10 -10 {} {}" width="{}mm" height="{}mm">"#,
        w + 20.0,
        h + 20.0,
        w + 20.0,
        h + 20.0
    );
    match pane.outline() {
        None => {
            let _ = writeln!(
                s,
                r##"<rect x="0" y="0" width="{w}" height="{h}" fill="#dcebf2" stroke="#444" stroke-width="6"/>"##
            );
        }
        Some(outline) => {
            let points: Vec<String> = outline
                .points()
                .iter()
                .map(|&p| {
                    let (x, y) = xy(p);
                    format!("{x:.3},{y:.3}")
                })
                .collect();
            let _ = writeln!(
                s,
                r##"<polygon points="{}" fill="#dcebf2" stroke="#444" stroke-width="6"/>"##,
                points.join(" ")
            );
        }
    }
    for f in fracture.fragments().iter().filter(|f| f.loose) {
        let mut d = String::new();
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            for (i, &p) in ring.iter().enumerate() {
                let (x, y) = xy(p);
                let _ = write!(d, "{}{x:.3} {y:.3} ", if i == 0 { "M" } else { "L" });
            }
            d.push_str("Z ");
        }
        let _ = writeln!(
            s,
            r##"<path d="{}" fill="#7fa7bd" fill-rule="evenodd" data-fragment="{}"/>"##,
            d.trim_end(),
            f.id
        );
    }
    let mut d = String::new();
    for [a, b] in fracture.cracks() {
        let ((x1, y1), (x2, y2)) = (xy(a), xy(b));
        let _ = write!(d, "M{x1:.3} {y1:.3}L{x2:.3} {y2:.3}");
    }
    let _ = writeln!(
        s,
        r##"<path d="{d}" fill="none" stroke="#1b2a33" stroke-width="1.2" stroke-linecap="round"/>"##
    );
    s.push_str("</svg>\n");
    s
}
