//! `Pane`: a glass pane and its fracture (the engine, no physics).

use crate::error::{self, js_error};
use splitter::{Fracture, Model, Point, Strike};
use wasm_bindgen::prelude::*;

/// A glass pane and every strike it took: wraps the engine's `Fracture`
/// under the default model (`Model::splitter_2004()`).
///
/// Pane frame: metres, x right and y up from the lower-left corner, z
/// through the thickness (front, the player's side, at +thickness/2).
#[wasm_bindgen]
pub struct Pane {
    intact: Fracture,
    fracture: Fracture,
}

/// What one strike did.
#[wasm_bindgen]
#[derive(Clone, Copy, Debug)]
pub struct StrikeReport {
    /// True when the pane cracked.
    #[wasm_bindgen(readonly)]
    pub broke: bool,
    /// Number of radial cracks planned (0 when it did not break).
    #[wasm_bindgen(readonly)]
    pub radials: u32,
    /// The velocity the strike had to exceed here, m/s.
    #[wasm_bindgen(readonly)]
    pub limit: f64,
    /// Crack energy: velocity − limit, m/s (the pane breaks when > 0).
    #[wasm_bindgen(readonly)]
    pub energy: f64,
}

#[wasm_bindgen]
impl Pane {
    /// An intact pane, metres. Throws when a size is not finite or out of
    /// range (sides 0.01–100 m, aspect at most 100:1, thickness up to 0.1 m).
    #[wasm_bindgen(constructor)]
    pub fn new(width: f64, height: f64, thickness: f64) -> Result<Pane, JsValue> {
        let pane = splitter::Pane::new(width, height, thickness);
        let intact = Fracture::new(&pane, &Model::splitter_2004()).map_err(js_error)?;
        Ok(Pane {
            fracture: intact.clone(),
            intact,
        })
    }

    /// Strikes the pane at (`x`, `y`) (pane frame, metres) with `velocity`
    /// m/s (0–2000) and `seed` (a non-negative integer ≤ 2^53). New cracks
    /// stop at old ones. Throws on NaN, off the pane, or a bad seed; the
    /// pane is unchanged then.
    pub fn strike(
        &mut self,
        x: f64,
        y: f64,
        velocity: f64,
        seed: f64,
    ) -> Result<StrikeReport, JsValue> {
        let seed = error::seed(seed).map_err(js_error)?;
        let strike = Strike::new(Point::new(x, y), velocity, seed);
        let outcome = self.fracture.strike(&strike).map_err(js_error)?;
        Ok(StrikeReport {
            broke: outcome.broke,
            radials: outcome.radials as u32,
            limit: outcome.decision.limit,
            energy: outcome.decision.energy,
        })
    }

    /// The intact pane again (same size).
    pub fn reset(&mut self) {
        self.fracture = self.intact.clone();
    }

    /// Width, metres.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> f64 {
        self.fracture.pane().width
    }

    /// Height, metres.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> f64 {
        self.fracture.pane().height
    }

    /// Thickness, metres.
    #[wasm_bindgen(getter)]
    pub fn thickness(&self) -> f64 {
        self.fracture.pane().thickness
    }

    /// Number of strikes so far (those that did not break included).
    #[wasm_bindgen(js_name = strikeCount)]
    pub fn strike_count(&self) -> u32 {
        self.fracture.strikes().len() as u32
    }

    /// Every crack edge once, `x0, y0, x1, y1, …`, pane frame, metres.
    #[wasm_bindgen(js_name = crackSegments)]
    pub fn crack_segments(&self) -> Vec<f32> {
        self.fracture
            .cracks()
            .flat_map(|[a, b]| [a.x as f32, a.y as f32, b.x as f32, b.y as f32])
            .collect()
    }

    /// Number of fragments (1 while intact).
    #[wasm_bindgen(js_name = fragmentCount)]
    pub fn fragment_count(&self) -> u32 {
        self.fracture.fragments().len() as u32
    }

    /// Number of loose fragments (no edge held by the frame).
    #[wasm_bindgen(js_name = looseCount)]
    pub fn loose_count(&self) -> u32 {
        self.fracture.fragments().iter().filter(|f| f.loose).count() as u32
    }

    /// The id of each fragment, in fragment order.
    #[wasm_bindgen(js_name = fragmentIds)]
    pub fn fragment_ids(&self) -> Vec<u32> {
        self.fracture.fragments().iter().map(|f| f.id).collect()
    }

    /// 1 where the fragment is loose, 0 where the frame holds it.
    #[wasm_bindgen(js_name = fragmentLoose)]
    pub fn fragment_loose(&self) -> Vec<u8> {
        self.fracture
            .fragments()
            .iter()
            .map(|f| f.loose as u8)
            .collect()
    }

    /// The area of each fragment, m².
    #[wasm_bindgen(js_name = fragmentAreas)]
    pub fn fragment_areas(&self) -> Vec<f64> {
        self.fracture.fragments().iter().map(|f| f.area).collect()
    }

    /// The engine's bit-exact fingerprint of the fracture (strikes, cracks,
    /// fragments, triangles) as 16 hex digits: equal on every platform for
    /// the same strikes.
    pub fn fingerprint(&self) -> String {
        format!("{:016x}", self.fracture.fingerprint())
    }
}

impl Pane {
    /// The wrapped fracture.
    pub fn fracture(&self) -> &Fracture {
        &self.fracture
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strikes_break_and_reset_restores() {
        let mut pane = Pane::new(1.4, 1.4, 0.006).unwrap();
        assert_eq!(pane.fragment_count(), 1);
        let report = pane.strike(0.7, 0.7, 20.0, 1.0).unwrap();
        assert!(report.broke && report.radials > 0);
        assert!(pane.fragment_count() > 1);
        assert_eq!(pane.crack_segments().len() % 4, 0);
        let area: f64 = pane.fragment_areas().iter().sum();
        assert!((area - 1.96).abs() < 1e-9);
        pane.reset();
        assert_eq!(pane.fragment_count(), 1);
        assert_eq!(pane.strike_count(), 0);
    }

    #[test]
    fn fingerprint_matches_the_engine() {
        // The native golden `centre_40`.
        let mut pane = Pane::new(1.4, 1.4, 0.006).unwrap();
        pane.strike(0.7, 0.7, 40.0, 1.0).unwrap();
        assert_eq!(pane.fingerprint(), "bcd32d84852b9221");
    }
}
