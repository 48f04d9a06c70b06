//! `Pane`: a glass pane and its fracture (the engine, no physics).

use crate::args;
use crate::error::{self, js_error};
use crate::mesh::ShardMesh;
use splitter::{Fracture, Glass, Hit, Model, Point, Shard, Strike, StrikeOutcome};
#[cfg(feature = "physics")]
use std::cell::RefMut;
use std::cell::{Ref, RefCell};
use std::rc::Rc;
use wasm_bindgen::prelude::*;

/// A glass pane and every strike it took: wraps the engine's `Fracture`
/// under the default model (`Model::splitter_2004()`).
///
/// Pane frame: metres, x right and y up from the lower-left corner, z
/// through the thickness (front, the player's side, at +thickness/2).
#[wasm_bindgen]
pub struct Pane {
    intact: Fracture,
    /// Shared with the [`PaneHandle`]s that let `World` find it again from
    /// a JS value (see `args::pane`).
    fracture: Rc<RefCell<Fracture>>,
}

/// The fracture of a live [`Pane`], handed out by its hidden
/// `__splitterHandle` getter so that a `World` method given any JS value
/// can check it is a pane (a `TypeError` naming the argument otherwise)
/// and reach its fracture without taking the pane from JS. Internal: not
/// in the TypeScript declarations.
#[cfg(feature = "physics")]
#[wasm_bindgen(skip_typescript)]
pub struct PaneHandle(pub(crate) Rc<RefCell<Fracture>>);

/// What one strike did.
#[wasm_bindgen]
#[derive(Clone, Debug)]
pub struct StrikeReport(StrikeOutcome);

#[wasm_bindgen]
impl StrikeReport {
    /// What the strike landed on: `"glass"` (held glass: it may have
    /// broken), `"loose"` (a loose piece still in place: knocked out, now
    /// among the fallen) or `"hole"` (no glass there: a miss).
    #[wasm_bindgen(getter)]
    pub fn hit(&self) -> String {
        match self.0.hit {
            Hit::Glass { .. } => "glass",
            Hit::Loose { .. } => "loose",
            Hit::Hole => "hole",
        }
        .to_string()
    }

    /// The id of the fragment struck; undefined for a hole.
    #[wasm_bindgen(getter)]
    pub fn fragment(&self) -> Option<u32> {
        match self.0.hit {
            Hit::Glass { fragment } | Hit::Loose { fragment } => Some(fragment),
            Hit::Hole => None,
        }
    }

    /// True when the glass cracked.
    #[wasm_bindgen(getter)]
    pub fn broke(&self) -> bool {
        self.0.broke
    }

    /// Number of radial cracks planned (0 when it did not break).
    #[wasm_bindgen(getter)]
    pub fn radials(&self) -> u32 {
        self.0.radials as u32
    }

    /// The velocity the strike had to exceed there, m/s; NaN unless it hit
    /// held glass.
    #[wasm_bindgen(getter)]
    pub fn limit(&self) -> f64 {
        self.0.decision.map_or(f64::NAN, |d| d.limit)
    }

    /// Crack energy: velocity − limit, m/s (the glass breaks when > 0); NaN
    /// unless it hit held glass.
    #[wasm_bindgen(getter)]
    pub fn energy(&self) -> f64 {
        self.0.decision.map_or(f64::NAN, |d| d.energy)
    }
}

#[wasm_bindgen]
impl Pane {
    /// An intact pane, metres, of `glass` (`"annealed"`, the default,
    /// `"tempered"` or `"laminated"`, any case). Throws a `TypeError` when
    /// a size is not a number or the glass not a string (or undefined),
    /// and an `Error` when a size is not finite or out of range (sides
    /// 0.01–100 m, aspect at most 100:1, thickness 0.0005–0.1 m) or the
    /// glass is unknown.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "number")] width: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] height: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] thickness: &JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string | null")] glass: &JsValue,
    ) -> Result<Pane, JsValue> {
        let glass = args::optional_string("glass", glass)?;
        Pane::create(
            args::number("width", width)?,
            args::number("height", height)?,
            args::number("thickness", thickness)?,
            glass.as_deref(),
        )
    }

    /// Strikes the pane at (`x`, `y`) (pane frame, metres) with `velocity`
    /// m/s (0–2000) and `seed` (a non-negative integer ≤ 2^53). It lands on
    /// one piece: held glass may break (new cracks stop at old ones; an
    /// already cracked pane breaks more easily), a loose piece still in
    /// place is knocked out (it moves to the fallen), a hole is a miss.
    /// Throws a `TypeError` when an argument is not a number, an `Error`
    /// on NaN, off the pane, or a bad seed; the pane is unchanged then.
    #[wasm_bindgen(js_name = strike)]
    pub fn strike_js(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "number")] x: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] y: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] velocity: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] seed: &JsValue,
    ) -> Result<StrikeReport, JsValue> {
        let (x, y) = (args::number("x", x)?, args::number("y", y)?);
        let velocity = args::number("velocity", velocity)?;
        self.strike(x, y, velocity, args::number("seed", seed)?)
    }

    /// The intact pane again (same size).
    pub fn reset(&mut self) {
        *self.fracture.borrow_mut() = self.intact.clone();
    }

    /// Width, metres.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> f64 {
        self.fracture.borrow().pane().width
    }

    /// Height, metres.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> f64 {
        self.fracture.borrow().pane().height
    }

    /// Thickness, metres.
    #[wasm_bindgen(getter)]
    pub fn thickness(&self) -> f64 {
        self.fracture.borrow().pane().thickness
    }

    /// The kind of glass: `"annealed"`, `"tempered"` or `"laminated"`.
    #[wasm_bindgen(getter)]
    pub fn glass(&self) -> String {
        self.fracture.borrow().pane().glass.name().to_string()
    }

    /// Number of strikes so far (those that did not break included).
    #[wasm_bindgen(js_name = strikeCount)]
    pub fn strike_count(&self) -> u32 {
        self.fracture.borrow().strikes().len() as u32
    }

    /// Every crack edge once, `x0, y0, x1, y1, …`, pane frame, metres.
    #[wasm_bindgen(js_name = crackSegments)]
    pub fn crack_segments(&self) -> Vec<f32> {
        self.fracture
            .borrow()
            .cracks()
            .flat_map(|[a, b]| [a.x as f32, a.y as f32, b.x as f32, b.y as f32])
            .collect()
    }

    /// When the break's front reached the two ends of every crack edge,
    /// `t0, t1, …` in seconds after the impact of the strike that grew it,
    /// in the order of `crackSegments()` (`t0` at `x0, y0`). The front runs
    /// from the impact along the cracks at the crack speed (1500 m/s), so
    /// a grown crack has `t0 ≤ t1`; tempered dice and a laminated punch
    /// spread straight from the impact (either end first).
    #[wasm_bindgen(js_name = crackTimes)]
    pub fn crack_times(&self) -> Vec<f32> {
        self.fracture
            .borrow()
            .crack_times()
            .flat_map(|[t0, t1]| [t0 as f32, t1 as f32])
            .collect()
    }

    /// The strike that grew each crack edge (0 for the first since the last
    /// reset), in the order of `crackSegments()`.
    #[wasm_bindgen(js_name = crackStrikes)]
    pub fn crack_strikes(&self) -> Vec<u32> {
        self.fracture.borrow().crack_strikes().collect()
    }

    /// The crack speed the times use, m/s.
    #[wasm_bindgen(getter, js_name = crackSpeed)]
    pub fn crack_speed(&self) -> f64 {
        self.fracture.borrow().model().crack_speed
    }

    /// Number of fragments still in place, held or loose (1 while intact).
    #[wasm_bindgen(js_name = fragmentCount)]
    pub fn fragment_count(&self) -> u32 {
        self.fracture.borrow().fragments().len() as u32
    }

    /// Number of loose fragments (no edge held by the frame).
    #[wasm_bindgen(js_name = looseCount)]
    pub fn loose_count(&self) -> u32 {
        self.fracture
            .borrow()
            .fragments()
            .iter()
            .filter(|f| f.loose)
            .count() as u32
    }

    /// The id of each fragment, in fragment order.
    #[wasm_bindgen(js_name = fragmentIds)]
    pub fn fragment_ids(&self) -> Vec<u32> {
        self.fracture
            .borrow()
            .fragments()
            .iter()
            .map(|f| f.id)
            .collect()
    }

    /// 1 where the fragment is loose, 0 where the frame holds it.
    #[wasm_bindgen(js_name = fragmentLoose)]
    pub fn fragment_loose(&self) -> Vec<u8> {
        self.fracture
            .borrow()
            .fragments()
            .iter()
            .map(|f| f.loose as u8)
            .collect()
    }

    /// The area of each fragment, m².
    #[wasm_bindgen(js_name = fragmentAreas)]
    pub fn fragment_areas(&self) -> Vec<f64> {
        self.fracture
            .borrow()
            .fragments()
            .iter()
            .map(|f| f.area)
            .collect()
    }

    /// The solid of fragment `index` (0-based, in fragment order: the
    /// pieces still in place). Throws
    /// when `index` is not an integer in range.
    #[wasm_bindgen(js_name = shardMesh)]
    pub fn shard_mesh_js(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] index: &JsValue,
    ) -> Result<ShardMesh, JsValue> {
        self.shard_mesh(args::number("index", index)?)
    }

    /// Knocks every loose piece still in place out of the pane (they move
    /// to the fallen); returns their ids, in the order they fell.
    #[wasm_bindgen(js_name = knockOutLoose)]
    pub fn knock_out_loose(&mut self) -> Vec<u32> {
        let mut fracture = self.fracture.borrow_mut();
        let fell = fracture.knock_out_loose();
        fell.iter().map(|f| f.id).collect()
    }

    /// Number of pieces knocked out of the pane so far.
    #[wasm_bindgen(js_name = fallenCount)]
    pub fn fallen_count(&self) -> u32 {
        self.fracture.borrow().fallen().len() as u32
    }

    /// The id of each fallen piece, in the order they fell.
    #[wasm_bindgen(js_name = fallenIds)]
    pub fn fallen_ids(&self) -> Vec<u32> {
        self.fracture
            .borrow()
            .fallen()
            .iter()
            .map(|f| f.id)
            .collect()
    }

    /// The solid of fallen piece `index` (0-based, in the order they fell).
    /// Throws when `index` is not an integer in range.
    #[wasm_bindgen(js_name = fallenMesh)]
    pub fn fallen_mesh_js(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] index: &JsValue,
    ) -> Result<ShardMesh, JsValue> {
        self.fallen_mesh(args::number("index", index)?)
    }

    /// Every fragment as a solid shard in one glTF 2.0 binary (`.glb`),
    /// pane frame, metres; one node per fragment named
    /// `fragment-<id>-held` / `fragment-<id>-loose`.
    #[wasm_bindgen(js_name = exportGlb)]
    pub fn export_glb(&self) -> Vec<u8> {
        splitter::export::glb(&self.fracture.borrow())
    }

    /// Internal, for `World` (see `PaneHandle`): a handle on this pane's
    /// fracture. Not in the TypeScript declarations.
    #[cfg(feature = "physics")]
    #[wasm_bindgen(getter, js_name = __splitterHandle, skip_typescript)]
    pub fn splitter_handle(&self) -> PaneHandle {
        self.handle()
    }

    /// The engine's bit-exact fingerprint of the fracture (strikes, cracks,
    /// fragments, triangles) as 16 hex digits: equal on every platform for
    /// the same strikes.
    pub fn fingerprint(&self) -> String {
        format!("{:016x}", self.fracture.borrow().fingerprint())
    }
}

impl Pane {
    /// An intact pane (see the constructor), from typed arguments.
    pub fn create(
        width: f64,
        height: f64,
        thickness: f64,
        glass: Option<&str>,
    ) -> Result<Pane, JsValue> {
        let pane = splitter::Pane::new(width, height, thickness).with_glass(Pane::glass_of(glass)?);
        Pane::of(&pane)
    }

    /// The engine's pane (a clone: its outline is shared).
    pub(crate) fn engine_pane(&self) -> splitter::Pane {
        self.fracture.borrow().pane().clone()
    }

    /// The glass named `glass` (any case), or annealed for `None`.
    pub(crate) fn glass_of(glass: Option<&str>) -> Result<Glass, JsValue> {
        match glass {
            Some(name) => name.parse::<Glass>().map_err(js_error),
            None => Ok(Glass::default()),
        }
    }

    /// An intact `pane` (validated here).
    pub(crate) fn of(pane: &splitter::Pane) -> Result<Pane, JsValue> {
        let intact = Fracture::new(pane, &Model::splitter_2004()).map_err(js_error)?;
        Ok(Pane {
            fracture: Rc::new(RefCell::new(intact.clone())),
            intact,
        })
    }

    /// A strike (see `strike`), from typed arguments.
    pub fn strike(
        &mut self,
        x: f64,
        y: f64,
        velocity: f64,
        seed: f64,
    ) -> Result<StrikeReport, JsValue> {
        let seed = error::seed(seed).map_err(js_error)?;
        let strike = Strike::new(Point::new(x, y), velocity, seed);
        let mut fracture = self.fracture.borrow_mut();
        let outcome = fracture.strike(&strike).map_err(js_error)?;
        Ok(StrikeReport(outcome.clone()))
    }

    /// The solid of fragment `index` (see `shardMesh`).
    pub fn shard_mesh(&self, index: f64) -> Result<ShardMesh, JsValue> {
        let fracture = self.fracture.borrow();
        let fragments = fracture.fragments();
        let i = error::index("shard index", index, fragments.len()).map_err(js_error)?;
        Ok(ShardMesh::new(Shard::of(&fragments[i], fracture.pane())))
    }

    /// The solid of fallen piece `index` (see `fallenMesh`).
    pub fn fallen_mesh(&self, index: f64) -> Result<ShardMesh, JsValue> {
        let fracture = self.fracture.borrow();
        let fallen = fracture.fallen();
        let i = error::index("fallen index", index, fallen.len()).map_err(js_error)?;
        Ok(ShardMesh::new(Shard::of(&fallen[i], fracture.pane())))
    }

    /// The wrapped fracture.
    pub fn fracture(&self) -> Ref<'_, Fracture> {
        self.fracture.borrow()
    }

    /// The wrapped fracture, to knock pieces out of.
    #[cfg(feature = "physics")]
    pub(crate) fn fracture_mut(&mut self) -> RefMut<'_, Fracture> {
        self.fracture.borrow_mut()
    }

    /// A handle on the fracture (see [`PaneHandle`]).
    #[cfg(feature = "physics")]
    pub(crate) fn handle(&self) -> PaneHandle {
        PaneHandle(Rc::clone(&self.fracture))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn strikes_break_and_reset_restores() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        assert_eq!(pane.fragment_count(), 1);
        let report = pane.strike(0.7, 0.7, 20.0, 1.0).unwrap();
        assert!(report.broke() && report.radials() > 0);
        assert_eq!(report.hit(), "glass");
        assert_eq!(report.fragment(), Some(0));
        assert!(pane.fragment_count() > 1);
        assert_eq!(pane.crack_segments().len() % 4, 0);
        assert_eq!(pane.crack_times().len(), pane.crack_segments().len() / 2);
        assert_eq!(pane.crack_strikes().len(), pane.crack_segments().len() / 4);
        let area: f64 = pane.fragment_areas().iter().sum();
        assert!((area - 1.96).abs() < 1e-9);
        for i in 0..pane.fragment_count() {
            let mesh = pane.shard_mesh(i as f64).unwrap();
            assert_eq!(mesh.positions().len(), mesh.normals().len());
            assert!(mesh
                .indices()
                .iter()
                .all(|&k| (k as usize) < mesh.uvs().len() / 2));
        }
        assert_eq!(&pane.export_glb()[..4], b"glTF");
        pane.reset();
        assert_eq!(pane.fragment_count(), 1);
        assert_eq!(pane.strike_count(), 0);
    }

    #[test]
    fn fingerprint_matches_the_engine() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        pane.strike(0.7, 0.7, 40.0, 1.0).unwrap();
        let native = Fracture::of(
            &splitter::Pane::default(),
            &Strike::new(Point::new(0.7, 0.7), 40.0, 1),
            &Model::splitter_2004(),
        )
        .unwrap();
        assert_eq!(pane.fingerprint(), format!("{:016x}", native.fingerprint()));
    }
}
