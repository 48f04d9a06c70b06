//! Panes of any shape from JS: a preset by name, or an outline.

use crate::args;
use crate::error::js_error;
use crate::pane::Pane;
use splitter::{Point, Shape};
use wasm_bindgen::prelude::*;

#[wasm_bindgen]
impl Pane {
    /// An intact pane of a preset `shape` (`"rectangle"`, `"circle"`,
    /// `"ellipse"`, `"arch"`, `"rounded"` or `"car"`) in a `width × height`
    /// box, metres, `thickness` metres, of `glass` (as the constructor).
    /// Curves are polygons within 0.5 mm of the curve. Throws a
    /// `TypeError` on an argument of the wrong type, an `Error` on an
    /// unknown shape or glass, or sizes out of range (an arch's height
    /// must exceed half its width).
    pub fn shaped(
        #[wasm_bindgen(unchecked_param_type = "string")] shape: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] width: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] thickness: &JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string | null")] glass: &JsValue,
    ) -> Result<Pane, JsValue> {
        let Some(name) = args::optional_string("shape", shape)? else {
            return Err(args::type_error("shape", "a string", shape));
        };
        let (width, height) = (
            args::number("width", width)?,
            args::number("height", height)?,
        );
        let thickness = args::number("thickness", thickness)?;
        let glass = Pane::glass_of(args::optional_string("glass", glass)?.as_deref())?;
        let shape: Shape = name.parse().map_err(js_error)?;
        let pane = splitter::Pane::shaped(shape, width, height, thickness).map_err(js_error)?;
        Pane::of(&pane.with_glass(glass))
    }

    /// An intact pane whose outline is `points`: `[x0, y0, x1, y1, …]`
    /// metres (an `Array` of numbers or a `Float64Array`), any simple
    /// polygon of 3 to 4096 vertices, either orientation, shifted so that
    /// its bounding box starts at the origin. Consecutive duplicate
    /// vertices are merged. Throws a `TypeError` when `points` is not an
    /// array of numbers, an `Error` naming the problem for a bad outline
    /// (an odd count, fewer than 3 vertices, NaN, two edges that cross or
    /// touch, vertices closer than the tolerance, no area, more than 4096
    /// vertices).
    #[wasm_bindgen(js_name = withOutline)]
    pub fn with_outline(
        #[wasm_bindgen(unchecked_param_type = "ArrayLike<number>")] points: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] thickness: &JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string | null")] glass: &JsValue,
    ) -> Result<Pane, JsValue> {
        let flat = numbers("points", points)?;
        let thickness = args::number("thickness", thickness)?;
        let glass = Pane::glass_of(args::optional_string("glass", glass)?.as_deref())?;
        let points = outline_points(&flat).map_err(js_error)?;
        let pane = splitter::Pane::with_outline(&points, thickness).map_err(js_error)?;
        Pane::of(&pane.with_glass(glass))
    }

    /// The outline, `[x0, y0, x1, y1, …]` metres, counter-clockwise, or
    /// `undefined` for a rectangular pane.
    #[wasm_bindgen(getter)]
    pub fn outline(&self) -> Option<Vec<f64>> {
        self.engine_pane()
            .outline()
            .map(|o| o.points().iter().flat_map(|p| [p.x, p.y]).collect())
    }
}

/// `value` as numbers: a `Float64Array`, or an `Array` of JS numbers.
fn numbers(what: &str, value: &JsValue) -> Result<Vec<f64>, JsValue> {
    if let Some(array) = value.dyn_ref::<js_sys::Float64Array>() {
        return Ok(array.to_vec());
    }
    let Some(array) = value.dyn_ref::<js_sys::Array>() else {
        return Err(args::type_error(what, "an array of numbers", value));
    };
    array
        .iter()
        .map(|v| {
            v.as_f64()
                .ok_or_else(|| args::type_error(what, "an array of numbers", &v))
        })
        .collect()
}

/// Pairs of `flat` as points; an odd count is an error.
pub(crate) fn outline_points(flat: &[f64]) -> Result<Vec<Point>, String> {
    if flat.len() % 2 != 0 {
        return Err(format!(
            "an outline is [x0, y0, x1, y1, …]: got {} numbers, an odd count",
            flat.len()
        ));
    }
    Ok(flat.chunks(2).map(|c| Point::new(c[0], c[1])).collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use splitter::{Fracture, Model, Strike};

    /// The wasm API's shaped panes are the engine's: the same fracture bit
    /// for bit (the fingerprint), for each preset and an outline.
    #[test]
    fn shaped_panes_strike_as_the_engine_does() {
        for shape in Shape::ALL {
            let engine = splitter::Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
            let mut pane = Pane::of(&engine).unwrap();
            let at = engine.center();
            pane.strike(at.x, at.y, 35.0, 5.0).unwrap();
            let direct =
                Fracture::of(&engine, &Strike::new(at, 35.0, 5), &Model::splitter_2004()).unwrap();
            assert_eq!(pane.fingerprint(), format!("{:016x}", direct.fingerprint()));
            assert_eq!(pane.outline().is_some(), shape != Shape::Rectangle);
        }
    }

    /// The fingerprints the wasm32 module gave for the same strikes (a
    /// Node run of the wasm-bindgen build, `Pane.shaped(shape, 1.2, 1.0,
    /// 0.006)` struck at the box's centre at 35 m/s, seed 5): native equal
    /// to wasm.
    #[test]
    fn shaped_fingerprints_equal_the_wasm_modules() {
        let wasm = [
            (Shape::Rectangle, "4a10c074e828249d"),
            (Shape::Circle, "c66ccf23a080b015"),
            (Shape::Ellipse, "f545a2cb622d3b60"),
            (Shape::Arch, "049bca6188f96cfb"),
            (Shape::Rounded, "4e3cc4e48b019797"),
            (Shape::Car, "e4918ffb7036a8f1"),
        ];
        for (shape, expected) in wasm {
            let engine = splitter::Pane::shaped(shape, 1.2, 1.0, 0.006).unwrap();
            let mut pane = Pane::of(&engine).unwrap();
            let at = engine.center();
            pane.strike(at.x, at.y, 35.0, 5.0).unwrap();
            assert_eq!(pane.fingerprint(), expected, "{shape}");
        }
    }

    #[test]
    fn an_odd_count_is_refused() {
        assert!(outline_points(&[0.0, 0.0, 1.0, 0.0, 0.5]).is_err());
        let points = outline_points(&[0.0, 0.0, 1.0, 0.0, 0.5, 1.0]).unwrap();
        assert_eq!(points.len(), 3);
        assert!(splitter::Pane::with_outline(&points, 0.006).is_ok());
    }
}
