//! PNG drawing with tiny-skia.

use super::font;
use crate::CliError;
use splitter::{Fracture, Point};
use tiny_skia::{Color, FillRule, Paint, PathBuilder, Pixmap, Rect, Stroke, Transform};

/// Where a pane is drawn in an image: top-left corner and pixels per metre.
#[derive(Clone, Copy)]
pub struct Placement {
    pub left: f32,
    pub top: f32,
    pub scale: f32,
}

fn paint(r: u8, g: u8, b: u8) -> Paint<'static> {
    let mut p = Paint::default();
    p.set_color_rgba8(r, g, b, 255);
    p.anti_alias = true;
    p
}

/// A blank image of `width` × `height` pixels.
pub fn canvas(width: u32, height: u32) -> Result<Pixmap, CliError> {
    let mut pixmap = Pixmap::new(width, height)
        .ok_or_else(|| CliError::Input(format!("cannot make a {width}×{height} image")))?;
    pixmap.fill(Color::from_rgba8(250, 250, 248, 255));
    Ok(pixmap)
}

/// Draws the pane, its loose fragments shaded, and its cracks.
pub fn draw(pixmap: &mut Pixmap, fracture: &Fracture, at: Placement) {
    let pane = fracture.pane();
    let to_px = |p: Point| {
        (
            at.left + p.x as f32 * at.scale,
            at.top + (pane.height - p.y) as f32 * at.scale,
        )
    };
    let (w, h) = (pane.width as f32 * at.scale, pane.height as f32 * at.scale);
    // A shaped pane's outline as a closed path (the rectangle keeps its
    // rectangle calls, so its images are as before).
    let outline = pane.outline().and_then(|o| {
        let mut path = PathBuilder::new();
        for (i, &p) in o.points().iter().enumerate() {
            let (x, y) = to_px(p);
            if i == 0 {
                path.move_to(x, y);
            } else {
                path.line_to(x, y);
            }
        }
        path.close();
        path.finish()
    });
    match &outline {
        Some(path) => {
            let glass = paint(220, 235, 242);
            pixmap.fill_path(path, &glass, FillRule::Winding, Transform::identity(), None);
        }
        None => {
            if let Some(rect) = Rect::from_xywh(at.left, at.top, w, h) {
                pixmap.fill_rect(rect, &paint(220, 235, 242), Transform::identity(), None);
            }
        }
    }
    let mut loose = PathBuilder::new();
    for f in fracture.fragments().iter().filter(|f| f.loose) {
        for ring in std::iter::once(&f.outer).chain(&f.holes) {
            for (i, &p) in ring.iter().enumerate() {
                let (x, y) = to_px(p);
                if i == 0 {
                    loose.move_to(x, y);
                } else {
                    loose.line_to(x, y);
                }
            }
            loose.close();
        }
    }
    if let Some(path) = loose.finish() {
        let fill = paint(120, 160, 184);
        pixmap.fill_path(&path, &fill, FillRule::EvenOdd, Transform::identity(), None);
    }
    let mut cracks = PathBuilder::new();
    for [a, b] in fracture.cracks() {
        let ((x1, y1), (x2, y2)) = (to_px(a), to_px(b));
        cracks.move_to(x1, y1);
        cracks.line_to(x2, y2);
    }
    let line = |width: f32| Stroke {
        width,
        ..Stroke::default()
    };
    if let Some(path) = cracks.finish() {
        let thin = line((at.scale / 800.0).clamp(0.7, 1.6));
        pixmap.stroke_path(
            &path,
            &paint(27, 42, 51),
            &thin,
            Transform::identity(),
            None,
        );
    }
    let frame =
        outline.or_else(|| Rect::from_xywh(at.left, at.top, w, h).map(PathBuilder::from_rect));
    if let Some(frame) = frame {
        pixmap.stroke_path(
            &frame,
            &paint(60, 60, 60),
            &line(3.0),
            Transform::identity(),
            None,
        );
    }
}

/// Writes `text` with its top-left corner at (`x`, `y`) pixels.
pub fn label(pixmap: &mut Pixmap, text: &str, x: f32, y: f32, scale: f32) {
    let ink = paint(20, 20, 20);
    font::for_each_dot(text, x, y, scale, |px, py| {
        if let Some(r) = Rect::from_xywh(px, py, scale, scale) {
            pixmap.fill_rect(r, &ink, Transform::identity(), None);
        }
    });
}

/// Encodes the image as PNG.
pub fn encode(pixmap: &Pixmap) -> Result<Vec<u8>, CliError> {
    pixmap
        .encode_png()
        .map_err(|e| CliError::Io(format!("PNG encoding failed: {e}")))
}

/// One fracture, 800 pixels on its longer side plus a margin.
pub fn single(fracture: &Fracture) -> Result<Vec<u8>, CliError> {
    let pane = fracture.pane();
    let scale = 800.0 / pane.width.max(pane.height) as f32;
    let margin = 16.0;
    let w = (pane.width as f32 * scale + 2.0 * margin).ceil() as u32;
    let h = (pane.height as f32 * scale + 2.0 * margin).ceil() as u32;
    let mut pixmap = canvas(w, h)?;
    let at = Placement {
        left: margin,
        top: margin,
        scale,
    };
    draw(&mut pixmap, fracture, at);
    encode(&pixmap)
}
