//! Preset outlines sized by a bounding box: circle, ellipse, arch,
//! rounded rectangle, car side window. Curves become polygons whose chord
//! error (the most a chord strays from its arc) is at most
//! [`CHORD_ERROR`], with at most [`super::MAX_OUTLINE_VERTICES`] vertices
//! (an extreme ellipse, 100:1, reaches that cap and is coarser).

use super::{Outline, MAX_OUTLINE_VERTICES};
use crate::error::Error;
use crate::geometry::Point;
use core::f64::consts::PI;
use core::fmt;
use core::str::FromStr;

/// Largest distance between a preset's curve and its polygon, metres.
pub const CHORD_ERROR: f64 = 0.0005;

/// A pane shape, sized by a `width × height` box (metres).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default)]
pub enum Shape {
    /// The full box (the default; no outline).
    #[default]
    Rectangle,
    /// A circle of diameter `min(width, height)`.
    Circle,
    /// The ellipse filling the box.
    Ellipse,
    /// A rectangle under a semicircle of diameter `width`: `height` must
    /// exceed `width / 2`.
    Arch,
    /// The box with its corners rounded, radius `min(width, height) / 8`.
    Rounded,
    /// A car's side window: a quadrilateral (vertical rear edge, slanted
    /// front pillar) with a curved top edge.
    Car,
}

impl Shape {
    /// Every shape, for menus and tests.
    pub const ALL: [Shape; 6] = [
        Shape::Rectangle,
        Shape::Circle,
        Shape::Ellipse,
        Shape::Arch,
        Shape::Rounded,
        Shape::Car,
    ];

    /// The shape's name as the CLI and the wasm API spell it.
    pub fn name(self) -> &'static str {
        match self {
            Shape::Rectangle => "rectangle",
            Shape::Circle => "circle",
            Shape::Ellipse => "ellipse",
            Shape::Arch => "arch",
            Shape::Rounded => "rounded",
            Shape::Car => "car",
        }
    }

    /// The outline of this shape in a `width × height` box (metres);
    /// `None` for the rectangle. Sizes are not range-checked here (the
    /// pane does that), only what the shape needs.
    pub fn outline(self, width: f64, height: f64) -> Result<Option<Outline>, Error> {
        if !(width.is_finite() && height.is_finite() && width > 0.0 && height > 0.0) {
            return Err(Error::OutOfRange {
                what: "shape size",
                value: if width.is_finite() && width > 0.0 {
                    height
                } else {
                    width
                },
                allowed: "a shape's width and height must be positive finite metres",
            });
        }
        let points = match self {
            Shape::Rectangle => return Ok(None),
            Shape::Circle => {
                let r = 0.5 * width.min(height);
                ellipse(r, r)
            }
            Shape::Ellipse => ellipse(0.5 * width, 0.5 * height),
            Shape::Arch => arch(width, height)?,
            Shape::Rounded => rounded(width, height),
            Shape::Car => car(width, height),
        };
        Outline::new(&points).map(Some).map_err(Error::Outline)
    }
}

impl fmt::Display for Shape {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Shape {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Shape::ALL
            .into_iter()
            .find(|shape| shape.name() == s)
            .ok_or_else(|| {
                format!("unknown shape {s:?}: expected rectangle, circle, ellipse, arch, rounded or car")
            })
    }
}

/// Segments for an arc of `angle` radians on a circle of radius `r` so
/// that the chord error is at most [`CHORD_ERROR`] (at least 2).
fn arc_segments(r: f64, angle: f64) -> usize {
    let step = if CHORD_ERROR < r {
        2.0 * libm::acos(1.0 - CHORD_ERROR / r)
    } else {
        PI
    };
    ((angle / step).ceil() as usize).clamp(2, MAX_OUTLINE_VERTICES)
}

/// The ellipse with semi-axes `a` (x) and `b` (y) around (`a`, `b`).
/// Sampled evenly in its parameter: at step `Δ` a chord is at most `aΔ`
/// long (`a ≥ b`) on a curve whose radius of curvature is at least
/// `b²/a`, so its error is at most `a³Δ²/(8b²)`.
fn ellipse(a: f64, b: f64) -> Vec<Point> {
    let (big, small) = (a.max(b), a.min(b));
    let step = (8.0 * small * small * CHORD_ERROR / (big * big * big)).sqrt();
    let n = ((2.0 * PI / step).ceil() as usize).clamp(8, MAX_OUTLINE_VERTICES);
    (0..n)
        .map(|k| {
            let (s, c) = libm::sincos(2.0 * PI * k as f64 / n as f64);
            Point::new(a + a * c, b + b * s)
        })
        .collect()
}

/// The points of an arc around `centre` of radius `r` from angle `from`
/// to `to` (radians, counter-clockwise), both ends included.
fn arc(centre: Point, r: f64, from: f64, to: f64) -> impl Iterator<Item = Point> {
    let n = arc_segments(r, to - from);
    (0..=n).map(move |k| {
        let angle = from + (to - from) * k as f64 / n as f64;
        let (s, c) = libm::sincos(angle);
        Point::new(centre.x + r * c, centre.y + r * s)
    })
}

fn arch(width: f64, height: f64) -> Result<Vec<Point>, Error> {
    let r = 0.5 * width;
    let wall = height - r;
    if wall <= 1e-3 * height {
        return Err(Error::OutOfRange {
            what: "arch height",
            value: height,
            allowed: "an arch's height must exceed half its width (a rectangle under a semicircle)",
        });
    }
    let mut points = vec![Point::new(0.0, 0.0), Point::new(width, 0.0)];
    // The semicircle from the right wall's top to the left's; its ends
    // are exactly the walls' tops.
    let mut top: Vec<Point> = arc(Point::new(r, wall), r, 0.0, PI).collect();
    let last = top.len() - 1;
    top[0] = Point::new(width, wall);
    top[last] = Point::new(0.0, wall);
    points.extend(top);
    Ok(points)
}

fn rounded(width: f64, height: f64) -> Vec<Point> {
    let r = 0.125 * width.min(height);
    let corners = [
        (Point::new(width - r, r), -0.5 * PI),
        (Point::new(width - r, height - r), 0.0),
        (Point::new(r, height - r), 0.5 * PI),
        (Point::new(r, r), PI),
    ];
    corners
        .into_iter()
        .flat_map(|(c, from)| arc(c, r, from, from + 0.5 * PI))
        .collect()
}

/// A front side window of a car, the front to the right: the rear edge
/// rises straight up to 70 % of the height, the bottom edge runs the full
/// width, the front pillar slants back to 60 % of the width at the top,
/// and the roof line is a quadratic Bézier curve from there back down to
/// the rear edge.
fn car(width: f64, height: f64) -> Vec<Point> {
    let top = Point::new(0.6 * width, height);
    let control = Point::new(0.15 * width, height);
    let rear = Point::new(0.0, 0.7 * height);
    // Chord error of n even steps: |P0 − 2C + P2| / (4 n²).
    let bend = (top - control * 2.0 + rear).length();
    let n = ((bend / (4.0 * CHORD_ERROR)).sqrt().ceil() as usize).clamp(2, 1024);
    let mut points = vec![Point::new(0.0, 0.0), Point::new(width, 0.0)];
    points.extend((0..=n).map(|k| {
        let t = k as f64 / n as f64;
        let u = 1.0 - t;
        top * (u * u) + control * (2.0 * u * t) + rear * (t * t)
    }));
    points
}
