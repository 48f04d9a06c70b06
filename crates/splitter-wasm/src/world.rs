//! `World` and `RoomLayout`: the physics of one window (rapier3d via
//! `splitter_sim`).

use crate::args;
use crate::environment;
use crate::error::{self, js_error};
use crate::options;
use crate::pane::Pane;
use splitter::Fracture;
use splitter_sim::{Release, Settings};
use wasm_bindgen::prelude::*;

/// The physics of one window: a room sized for the pane, the glass still
/// held by the frame as one fixed body, and the shards knocked out of it
/// falling under gravity, stepped at a fixed 1/60 s. World frame: metres,
/// y up, floor top at y = 0.
#[wasm_bindgen]
pub struct World {
    /// Made with [`Release::OnKnockOut`] whatever `release` says: this
    /// wrapper knocks the loose pieces out itself in [`World::struck`]
    /// (exactly what `splitter_sim::World::struck` does with
    /// `Release::OnStrike`), so that the mode can change between strikes
    /// without a new rapier world.
    world: splitter_sim::World,
    release: Release,
    pane: splitter::Pane,
    transforms: Vec<f32>,
}

/// The static boxes of the room, world frame, metres: what the renderer
/// draws is exactly what the shards collide with.
#[wasm_bindgen]
pub struct RoomLayout(splitter_sim::Room);

#[wasm_bindgen]
impl World {
    /// A room sized for `pane` with its held glass fixed in the frame (as
    /// [`World::sync`]), with the physics `options` (a `WorldOptions`
    /// object; undefined or null: every default). Throws a `TypeError`
    /// when `pane` is not a `Pane`, `options` not a plain object, an
    /// option unknown or of the wrong type, and a `RangeError` when an
    /// option is out of range.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorldOptions | null")] options: &JsValue,
    ) -> Result<World, JsValue> {
        let fracture = args::pane("pane", pane)?;
        let settings = options::settings(options)?;
        let fracture = fracture.borrow();
        World::for_fracture(&fracture, settings)
    }

    /// A world made of the user's static environment instead of the room,
    /// with the pane frame (its lower-left corner, mid-thickness) at
    /// `pose` in it (see `splitter_sim::World::in_environment`): `pose` is
    /// 7 numbers, position x y z (metres) and rotation quaternion x y z w;
    /// `boxes` 10 numbers per box (centre x y z, half extents x y z,
    /// metres; rotation x y z w); `planes` 6 per plane (a point, metres;
    /// the normal out of the solid); the meshes' vertices (x y z, metres)
    /// and triangles (3 indices each, local to their mesh, counter-
    /// clockwise seen from the side shards collide with), one mesh after
    /// the other, with a vertex count and a triangle count per mesh in
    /// `meshSizes`; `gravity` x y z, m/s². The floor guard keeps to the
    /// highest plane with normal +y under gravity along −y, and is off
    /// without one. Throws a `TypeError` when `pane` is not a `Pane` or
    /// `options` not a `WorldOptions` object, a `RangeError` for wrong
    /// lengths or a value out of range (the message names it, e.g.
    /// `boxes[1].halfExtents[0]`).
    #[wasm_bindgen(js_name = inEnvironment)]
    #[allow(clippy::too_many_arguments)]
    pub fn in_environment(
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
        pose: &[f64],
        boxes: &[f64],
        planes: &[f64],
        #[wasm_bindgen(js_name = meshVertices)] mesh_vertices: &[f64],
        #[wasm_bindgen(js_name = meshIndices)] mesh_indices: &[u32],
        #[wasm_bindgen(js_name = meshSizes)] mesh_sizes: &[u32],
        gravity: &[f64],
        #[wasm_bindgen(unchecked_optional_param_type = "WorldOptions | null")] options: &JsValue,
    ) -> Result<World, JsValue> {
        let fracture = args::pane("pane", pane)?;
        let settings = options::settings(options)?;
        let pose = environment::pose(pose).map_err(js_error)?;
        let environment = environment::environment(
            boxes,
            planes,
            mesh_vertices,
            mesh_indices,
            mesh_sizes,
            gravity,
        )
        .map_err(js_error)?;
        let fracture = fracture.borrow();
        World::for_fracture_in(&fracture, settings, pose, &environment)
    }

    /// The physics settings this world uses, as a `WorldOptions` object
    /// with every option (the defaults filled in; `release` as it is now).
    #[wasm_bindgen(getter, unchecked_return_type = "Required<WorldOptions>")]
    pub fn options(&self) -> JsValue {
        options::to_js(self.world.settings(), self.release)
    }

    /// When freed pieces fall: `"onStrike"` or `"onKnockOut"`.
    #[wasm_bindgen(getter, unchecked_return_type = "Release")]
    pub fn release(&self) -> String {
        options::release_name(self.release).to_string()
    }

    /// Changes when freed pieces fall, from the next `struck` on; pieces
    /// already falling are left alone. Throws a `TypeError` when `mode`
    /// is not a string, a `RangeError` when it names no mode.
    #[wasm_bindgen(setter)]
    pub fn set_release(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Release")] mode: &JsValue,
    ) -> Result<(), JsValue> {
        self.release = options::release(mode)?;
        Ok(())
    }

    /// Follows the strike just made on `pane` (its last one; call it after
    /// each `pane.strike`, in place of `sync`): the held glass is rebuilt
    /// and, with `release` `"onStrike"`, every loose piece leaves the pane
    /// now (as `pane.knockOutLoose()`); with `"onKnockOut"` only what the
    /// strike itself knocked out (a hit on a loose piece) does. Every
    /// piece that leaves becomes a body pushed by the projectile
    /// (`projectileMass` at the strike's velocity, into the pane, towards
    /// −z world): pieces near the impact hardest, a push off a piece's
    /// centre spins it, far pieces mostly drop; each leaves at 0.5 m/s at
    /// least. Returns how many started to fall. Throws a `TypeError` when
    /// `pane` is not a `Pane`, a `RangeError` when it has not been struck
    /// (since its last reset) or is not of this world's size and glass.
    pub fn struck(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
    ) -> Result<u32, JsValue> {
        let fracture = args::pane("pane", pane)?;
        let mut fracture = fracture.borrow_mut();
        self.struck_fracture(&mut fracture)
    }

    /// The room's layout.
    pub fn room(&self) -> RoomLayout {
        RoomLayout(self.world.room().clone())
    }

    /// Rebuilds the fixed held glass from `pane`; call it after each
    /// strike. Throws a `TypeError` when `pane` is not a `Pane`, an `Error`
    /// when it is not of this world's size and glass.
    pub fn sync(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
    ) -> Result<(), JsValue> {
        let fracture = args::pane("pane", pane)?;
        let fracture = fracture.borrow();
        self.sync_fracture(&fracture)
    }

    /// Knocks every loose piece still in place out of `pane` (as
    /// [`Pane::knock_out_loose`]), so that the pane's fragments are the
    /// glass still in place, and drops every fallen piece not yet falling
    /// (as [`World::drop_fallen`]): pieces a strike knocked out fall now
    /// too. Returns how many started to fall. Throws a `TypeError` when
    /// `pane` is not a `Pane` or a push not a number, an `Error` when a
    /// push is not finite or `pane` is not of this world's size and glass.
    #[wasm_bindgen(js_name = knockOut)]
    pub fn knock_out(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_x: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_y: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_z: &JsValue,
    ) -> Result<u32, JsValue> {
        let fracture = args::pane("pane", pane)?;
        let push = push(push_x, push_y, push_z)?;
        let mut fracture = fracture.borrow_mut();
        self.knock_out_fracture(&mut fracture, push)
    }

    /// Each piece of `pane`'s fallen list (`fallenIds`) that is not a body
    /// yet becomes a dynamic body (appended after the existing ones, in
    /// the order the pieces fell), starting in the pane with the push (m/s,
    /// world frame, each component clamped to ±100) as its velocity. After
    /// a strike on a loose piece (`hit: "loose"`) that is exactly the
    /// struck piece; the loose pieces still in place stay. Returns how many
    /// started to fall. Throws a `TypeError` when `pane` is not a `Pane` or
    /// a push not a number, an `Error` when a push is not finite or `pane`
    /// is not of this world's size and glass. After `pane.reset()`, call
    /// [`World::reset`] too.
    #[wasm_bindgen(js_name = dropFallen)]
    pub fn drop_fallen(
        &mut self,
        #[wasm_bindgen(unchecked_param_type = "Pane")] pane: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_x: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_y: &JsValue,
        #[wasm_bindgen(unchecked_param_type = "number")] push_z: &JsValue,
    ) -> Result<u32, JsValue> {
        let fracture = args::pane("pane", pane)?;
        let push = push(push_x, push_y, push_z)?;
        let fracture = fracture.borrow();
        self.drop_fallen_fracture(&fracture, push)
    }

    /// Advances the simulation by one fixed step of 1/60 s.
    pub fn step(&mut self) {
        self.world.step();
    }

    /// How many shards are falling (or lying).
    #[wasm_bindgen(js_name = bodyCount)]
    pub fn body_count(&self) -> u32 {
        self.world.body_count() as u32
    }

    /// The fragment id of each body, in body order (as the pane numbered
    /// its fragments when the body was knocked out).
    #[wasm_bindgen(js_name = bodyFragmentIds)]
    pub fn body_fragment_ids(&self) -> Vec<u32> {
        self.world.bodies().iter().map(|b| b.fragment_id).collect()
    }

    /// 7 floats per body, in body order: `tx, ty, tz, qx, qy, qz, qw`,
    /// mapping shard-local (= pane frame) coordinates to the world:
    /// `world = rotate(q, local) + t`.
    #[wasm_bindgen(js_name = bodyTransforms)]
    pub fn body_transforms(&mut self) -> Vec<f32> {
        self.world.transforms_into(&mut self.transforms);
        self.transforms.clone()
    }

    /// How many bodies are asleep (at rest).
    #[wasm_bindgen(js_name = sleepingCount)]
    pub fn sleeping_count(&self) -> u32 {
        self.world.sleeping_count() as u32
    }

    /// How many dice of a tempered pane are falling (or lying): a tempered
    /// pane's fallen pieces are dice in clusters, not bodies.
    #[wasm_bindgen(js_name = diceCount)]
    pub fn dice_count(&self) -> u32 {
        self.world.dice_count() as u32
    }

    /// The fragment id of each die, in die order (the order they fell).
    #[wasm_bindgen(js_name = diceFragmentIds)]
    pub fn dice_fragment_ids(&self) -> Vec<u32> {
        (0..self.world.dice_count())
            .filter_map(|i| self.world.die_fragment_id(i))
            .collect()
    }

    /// 7 floats per die, in die order, as `bodyTransforms` (each die moves
    /// with its cluster).
    #[wasm_bindgen(js_name = diceTransforms)]
    pub fn dice_transforms(&mut self) -> Vec<f32> {
        self.world.dice_transforms_into(&mut self.transforms);
        self.transforms.clone()
    }

    /// How many cluster bodies the dice are in now.
    #[wasm_bindgen(js_name = clusterCount)]
    pub fn cluster_count(&self) -> u32 {
        self.world.cluster_count() as u32
    }

    /// How many clusters broke on an impact so far.
    #[wasm_bindgen(js_name = clusterBreaks)]
    pub fn cluster_breaks(&self) -> u32 {
        self.world.cluster_breaks() as u32
    }

    /// How many cluster bodies are at rest (asleep, or joined the heap).
    #[wasm_bindgen(js_name = clustersResting)]
    pub fn clusters_resting(&self) -> u32 {
        self.world.clusters_sleeping() as u32
    }

    /// Removes every falling body; the held glass stays. The next
    /// `dropFallen`/`knockOut` drops every fallen piece of the pane it is
    /// given again (none once the pane is reset too).
    pub fn reset(&mut self) {
        self.world.reset();
    }
}

impl World {
    /// A room sized for `pane` (the constructor, from a Rust pane), with
    /// the default settings.
    pub fn create(pane: &Pane) -> Result<World, JsValue> {
        World::create_with(pane, Settings::default())
    }

    /// A room sized for `pane` with `settings`.
    pub fn create_with(pane: &Pane, settings: Settings) -> Result<World, JsValue> {
        options::validate(&settings).map_err(js_error)?;
        World::for_fracture(&pane.fracture(), settings)
    }

    /// `struck` from a Rust pane.
    pub fn struck_with(&mut self, pane: &mut Pane) -> Result<u32, JsValue> {
        self.struck_fracture(&mut pane.fracture_mut())
    }

    /// `sync` from a Rust pane.
    pub fn sync_with(&mut self, pane: &Pane) -> Result<(), JsValue> {
        self.sync_fracture(&pane.fracture())
    }

    /// `knockOut` with a push already read (m/s, world frame).
    pub fn knock_out_with(&mut self, pane: &mut Pane, push: [f64; 3]) -> Result<u32, JsValue> {
        self.knock_out_fracture(&mut pane.fracture_mut(), push)
    }

    /// `dropFallen` with a push already read (m/s, world frame).
    pub fn drop_fallen_with(&mut self, pane: &Pane, push: [f64; 3]) -> Result<u32, JsValue> {
        self.drop_fallen_fracture(&pane.fracture(), push)
    }

    /// The wrapped simulation.
    pub fn sim(&self) -> &splitter_sim::World {
        &self.world
    }

    fn for_fracture(fracture: &Fracture, settings: Settings) -> Result<World, JsValue> {
        let sim = Settings {
            release: Release::OnKnockOut,
            ..settings
        };
        let mut world =
            splitter_sim::World::with_settings(fracture.pane(), sim).map_err(js_error)?;
        world.sync(fracture);
        Ok(World {
            world,
            release: settings.release,
            pane: fracture.pane().clone(),
            transforms: Vec::new(),
        })
    }

    /// `inEnvironment` from a Rust fracture and a parsed environment.
    pub fn for_fracture_in(
        fracture: &Fracture,
        settings: Settings,
        pose: splitter_sim::PanePose,
        environment: &splitter_sim::Environment,
    ) -> Result<World, JsValue> {
        let sim = Settings {
            release: Release::OnKnockOut,
            ..settings
        };
        let mut world =
            splitter_sim::World::in_environment(fracture.pane(), pose, environment, sim)
                .map_err(js_error)?;
        world.sync(fracture);
        Ok(World {
            world,
            release: settings.release,
            pane: fracture.pane().clone(),
            transforms: Vec::new(),
        })
    }

    fn struck_fracture(&mut self, fracture: &mut Fracture) -> Result<u32, JsValue> {
        self.check(fracture)?;
        let Some(last) = fracture.strikes().last() else {
            return Err(js_error(
                "this pane has not been struck since it was made or reset: strike it first",
            ));
        };
        let strike = last.strike;
        if self.release == Release::OnStrike {
            fracture.knock_out_loose();
        }
        Ok(self.world.struck(fracture, &strike) as u32)
    }

    fn sync_fracture(&mut self, fracture: &Fracture) -> Result<(), JsValue> {
        self.check(fracture)?;
        self.world.sync(fracture);
        Ok(())
    }

    fn knock_out_fracture(
        &mut self,
        fracture: &mut Fracture,
        push: [f64; 3],
    ) -> Result<u32, JsValue> {
        self.check(fracture)?;
        Ok(self.world.knock_out(fracture, push) as u32)
    }

    fn drop_fallen_fracture(
        &mut self,
        fracture: &Fracture,
        push: [f64; 3],
    ) -> Result<u32, JsValue> {
        self.check(fracture)?;
        Ok(self.world.drop_fallen(fracture, push) as u32)
    }

    fn check(&self, fracture: &Fracture) -> Result<(), JsValue> {
        let other = fracture.pane();
        if *other != self.pane {
            return Err(js_error(format!(
                "this pane is {} × {} × {} m of {} glass but the world was made for a {} × {} × {} m pane of {} glass",
                other.width,
                other.height,
                other.thickness,
                other.glass,
                self.pane.width,
                self.pane.height,
                self.pane.thickness,
                self.pane.glass
            )));
        }
        Ok(())
    }
}

/// A push from JS values: three numbers (else a `TypeError`), each
/// finite (else an `Error`).
fn push(x: &JsValue, y: &JsValue, z: &JsValue) -> Result<[f64; 3], JsValue> {
    let mut push = [0.0; 3];
    for ((slot, value), what) in push
        .iter_mut()
        .zip([x, y, z])
        .zip(["push x", "push y", "push z"])
    {
        *slot = error::finite(what, args::number(what, value)?).map_err(js_error)?;
    }
    Ok(push)
}

#[wasm_bindgen]
impl RoomLayout {
    /// Where the pane frame's origin lies in the world, x y z, metres:
    /// `world = pane + paneOrigin`.
    #[wasm_bindgen(getter, js_name = paneOrigin)]
    pub fn pane_origin(&self) -> Vec<f64> {
        self.0.pane_origin.to_vec()
    }

    /// 7 numbers per static box: `cx, cy, cz, hx, hy, hz, kind` (centre and
    /// half extents, metres; kind 0 floor, 1 ceiling, 2 wall, 3 frame).
    #[wasm_bindgen(getter)]
    pub fn boxes(&self) -> Vec<f64> {
        self.0
            .boxes
            .iter()
            .flat_map(|b| {
                let [cx, cy, cz] = b.center;
                let [hx, hy, hz] = b.half_extents;
                [cx, cy, cz, hx, hy, hz, b.kind as u8 as f64]
            })
            .collect()
    }

    /// A shaped pane's frame and the wall around it (the wall's opening
    /// minus the glass; a shaped pane has no frame bars), 8 numbers per
    /// triangle: `x0, y0, x1, y1, x2, y2, halfDepth, kind`, world x and y,
    /// metres, counter-clockwise seen from +z; each triangle is a prism from
    /// z = −halfDepth to +halfDepth, kind 3 frame (the band along the
    /// outline) or 2 wall. Empty for a rectangular pane.
    #[wasm_bindgen(getter)]
    pub fn fill(&self) -> Vec<f64> {
        self.0
            .fill
            .iter()
            .flat_map(|part| {
                let ring = &part.ring;
                let tail = [part.half_depth, part.kind as u8 as f64];
                (1..ring.len().saturating_sub(1)).flat_map(move |i| {
                    [ring[0], ring[i], ring[i + 1]]
                        .into_iter()
                        .flatten()
                        .chain(tail)
                })
            })
            .collect()
    }

    /// The lowest corner of the room's inside (the air), x y z, metres.
    #[wasm_bindgen(getter, js_name = innerMin)]
    pub fn inner_min(&self) -> Vec<f64> {
        self.0.inner_min.to_vec()
    }

    /// The highest corner of the room's inside, x y z, metres.
    #[wasm_bindgen(getter, js_name = innerMax)]
    pub fn inner_max(&self) -> Vec<f64> {
        self.0.inner_max.to_vec()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn knocked_out_shards_fall() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        pane.strike(0.7, 0.7, 30.0, 1.0).unwrap();
        let mut world = World::create(&pane).unwrap();
        world.sync_with(&pane).unwrap();
        let loose = pane.loose_count();
        // A strike on a loose piece knocks it out of the pane.
        let (piece_id, at) = {
            let fracture = pane.fracture();
            let piece = fracture.fragments().iter().find(|f| f.loose).unwrap();
            let inside = piece.triangles.iter().next().unwrap();
            (piece.id, (inside[0] + inside[1] + inside[2]) * (1.0 / 3.0))
        };
        let report = pane.strike(at.x, at.y, 20.0, 2.0).unwrap();
        assert_eq!(report.hit(), "loose");
        // Only it falls at a drop; the others stay in place.
        assert_eq!(world.drop_fallen_with(&pane, [0.0, 0.0, -1.5]).unwrap(), 1);
        assert_eq!(world.body_fragment_ids(), vec![piece_id]);
        assert_eq!(pane.loose_count(), loose - 1);
        assert_eq!(world.drop_fallen_with(&pane, [0.0, 0.0, -1.5]).unwrap(), 0);
        let n = 1 + world.knock_out_with(&mut pane, [0.0, 0.0, -1.5]).unwrap();
        assert_eq!(n, loose);
        assert_eq!(pane.loose_count(), 0);
        assert_eq!(pane.fallen_count(), loose);
        assert_eq!(
            world.knock_out_with(&mut pane, [0.0, 0.0, -1.5]).unwrap(),
            0
        );
        assert_eq!(world.body_count(), n);
        assert_eq!(world.body_fragment_ids().len(), n as usize);
        let before = world.body_transforms();
        for _ in 0..120 {
            world.step();
        }
        let after = world.body_transforms();
        assert_eq!(after.len(), 7 * n as usize);
        assert!((0..n as usize).any(|i| after[7 * i + 1] < before[7 * i + 1] - 0.1));
        let room = world.room();
        assert_eq!(room.boxes().len() % 7, 0);
        assert_eq!(room.pane_origin(), vec![-0.7, 0.85, 0.0]);
        world.reset();
        assert_eq!(world.body_count(), 0);
    }

    #[test]
    fn the_room_of_a_shaped_pane_has_a_fill_and_a_rectangle_none() {
        let rectangle = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        assert!(World::create(&rectangle).unwrap().room().fill().is_empty());
        let pane = splitter::Pane::shaped(splitter::Shape::Circle, 1.2, 1.0, 0.006).unwrap();
        let circle = Pane::of(&pane).unwrap();
        let room = World::create(&circle).unwrap().room();
        let fill = room.fill();
        assert!(!fill.is_empty() && fill.len() % 8 == 0);
        // The triangles cover the wall's opening (the box grown by a frame
        // width) minus the circle; the frame as deep as the frame bars,
        // the wall as the wall.
        let o = room.pane_origin();
        let f = splitter_sim::FRAME_WIDTH;
        let mut area = [0.0; 2];
        for t in fill.chunks_exact(8) {
            let a = 0.5 * ((t[2] - t[0]) * (t[5] - t[1]) - (t[4] - t[0]) * (t[3] - t[1]));
            assert!(a > 0.0, "{t:?}");
            let (half, kind) = (t[6], t[7]);
            match kind as u8 {
                3 => assert_eq!(half, splitter_sim::FRAME_HALF_DEPTH),
                2 => assert_eq!(half, 0.5 * splitter_sim::WINDOW_WALL_THICKNESS),
                _ => panic!("kind {kind}"),
            }
            area[usize::from(kind == 3.0)] += a;
            for v in t[..6].chunks_exact(2) {
                assert!(v[0] >= o[0] - f && v[0] <= o[0] + pane.width + f, "{v:?}");
                assert!(v[1] >= o[1] - f && v[1] <= o[1] + pane.height + f, "{v:?}");
            }
        }
        let expected = (pane.width + 2.0 * f) * (pane.height + 2.0 * f) - pane.area();
        let total = area[0] + area[1];
        assert!(
            (total - expected).abs() < 1e-9 * expected,
            "{total} vs {expected}"
        );
        // The frame is a band a frame width wide around the circle.
        let band = pane.perimeter() * f;
        assert!((area[1] - band).abs() < 0.1 * band, "{} vs {band}", area[1]);
        assert!(area[0] > 0.0);
    }

    #[test]
    fn struck_releases_the_freed_pieces_as_the_simulation_does() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        let mut world = World::create(&pane).unwrap();
        pane.strike(0.7, 0.7, 30.0, 1.0).unwrap();
        let loose = pane.loose_count();
        assert!(loose > 0);
        assert_eq!(world.struck_with(&mut pane).unwrap(), loose);
        assert_eq!(pane.loose_count(), 0);
        // The same as splitter-sim's own `struck` with `Release::OnStrike`.
        let mut fracture = splitter::Fracture::new(
            &splitter::Pane::default(),
            &splitter::Model::splitter_2004(),
        )
        .unwrap();
        let strike = splitter::Strike::new(splitter::Point::new(0.7, 0.7), 30.0, 1);
        fracture.strike(&strike).unwrap();
        let mut sim = splitter_sim::World::new(fracture.pane()).unwrap();
        assert_eq!(sim.struck(&mut fracture, &strike), loose as usize);
        assert_same_after_steps(&mut world, &mut sim);
        // Nothing new to release: nothing more falls.
        assert_eq!(world.struck_with(&mut pane).unwrap(), 0);
    }

    /// Steps `world` and splitter-sim's `sim` 30 times each and checks that
    /// their body transforms are the same bit for bit.
    fn assert_same_after_steps(world: &mut World, sim: &mut splitter_sim::World) {
        for _ in 0..30 {
            world.step();
            sim.step();
        }
        let mut expected = Vec::new();
        sim.transforms_into(&mut expected);
        assert_eq!(world.body_transforms(), expected);
    }

    #[test]
    fn on_knock_out_the_loose_pieces_wait_in_the_pane() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        let settings = Settings {
            release: Release::OnKnockOut,
            ..Settings::default()
        };
        let mut world = World::create_with(&pane, settings).unwrap();
        pane.strike(0.7, 0.7, 30.0, 1.0).unwrap();
        let loose = pane.loose_count();
        assert_eq!(world.struck_with(&mut pane).unwrap(), 0);
        assert_eq!(pane.loose_count(), loose);
        assert_eq!(
            world.knock_out_with(&mut pane, [0.0, 0.0, -1.0]).unwrap(),
            loose
        );
    }

    #[test]
    fn a_world_in_an_environment_follows_the_pane_like_splitter_sim() {
        let mut pane = Pane::create(1.4, 1.4, 0.006, None).unwrap();
        let h = 0.5 * 0.4f64;
        let pose = environment::pose(&[-0.7, 1.0, 0.0, h.sin(), 0.0, 0.0, h.cos()]).unwrap();
        let env = environment::environment(
            &[0.0, -0.1, 0.0, 3.0, 0.1, 3.0, 0.0, 0.0, 0.0, 1.0],
            &[0.0, -0.5, 0.0, 0.0, 1.0, 0.0],
            &[],
            &[],
            &[],
            &[0.0, -9.81, 0.0],
        )
        .unwrap();
        let mut world =
            World::for_fracture_in(&pane.fracture(), Settings::default(), pose, &env).unwrap();
        assert!(world.room().boxes().is_empty());
        let mut sim = splitter_sim::World::in_environment(
            &pane.fracture().pane().clone(),
            pose,
            &env,
            Settings::default(),
        )
        .unwrap();
        pane.strike(0.7, 0.7, 30.0, 1.0).unwrap();
        let mut fracture = pane.fracture().clone();
        let strike = fracture.strikes().last().unwrap().strike;
        let n = world.struck_with(&mut pane).unwrap();
        assert!(n > 10, "{n}");
        assert_eq!(sim.struck(&mut fracture, &strike), n as usize);
        assert_same_after_steps(&mut world, &mut sim);
    }
}
