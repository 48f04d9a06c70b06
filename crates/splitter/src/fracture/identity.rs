//! Fragment ids that last across strikes.
//!
//! Faces are rebuilt from the arrangement after every strike. A face keeps
//! its [`FaceKey`] while no new crack enters it (see
//! [`crate::fragments::FaceKey`]), so an unchanged fragment is found again
//! by its key, and keeps its id when its area is the same too. Every other
//! face is new and takes the next free id. Faces whose key was knocked out
//! stay out.

use crate::fragments::{FaceKey, Fragment};
use std::collections::BTreeMap;

/// The ids handed out so far, by face key.
#[derive(Clone, Debug, Default)]
pub(super) struct Ids {
    next: u32,
    /// Key → (id, area m²) of every piece in place.
    in_place: BTreeMap<FaceKey, (u32, f64)>,
    /// Key → area m² of every piece knocked out.
    gone: BTreeMap<FaceKey, f64>,
}

/// The faces of a rebuilt arrangement, sorted by [`Ids::assign`].
pub(super) struct Assigned {
    /// Pieces in place, with their ids.
    pub fragments: Vec<Fragment>,
    /// The face key of each piece in place.
    pub keys: Vec<FaceKey>,
    /// The faces of pieces that fell out (their outlines may have gained
    /// vertices where new cracks end on them), by key; ids not yet set.
    pub gone: Vec<(FaceKey, Fragment)>,
}

/// Areas within this share of the pane's area are the same area: splitting
/// an edge moves no vertex, but the split point's rounding changes the
/// ring's area in its last bits.
const SAME_AREA: f64 = 1e-9;

impl Ids {
    /// Gives every freshly built face its id, and sets apart the faces
    /// that were knocked out. `pane_area` in m².
    pub fn assign(&mut self, built: Vec<(FaceKey, Fragment)>, pane_area: f64) -> Assigned {
        let same = |a: f64, b: f64| (a - b).abs() <= SAME_AREA * pane_area;
        // Keys come in ascending order (faces are numbered by key): the map
        // is built in one go from the sorted list.
        let mut in_place = Vec::with_capacity(built.len());
        let mut fragments = Vec::with_capacity(built.len());
        let mut keys = Vec::with_capacity(built.len());
        let mut gone = Vec::new();
        for (key, mut fragment) in built {
            if self.gone.get(&key).is_some_and(|&a| same(a, fragment.area)) {
                gone.push((key, fragment));
                continue;
            }
            fragment.id = match self.in_place.get(&key) {
                Some(&(id, area)) if same(area, fragment.area) => id,
                _ => {
                    self.next += 1;
                    self.next - 1
                }
            };
            in_place.push((key, (fragment.id, fragment.area)));
            fragments.push(fragment);
            keys.push(key);
        }
        self.in_place = in_place.into_iter().collect();
        Assigned {
            fragments,
            keys,
            gone,
        }
    }

    /// Records that the piece of face `key` fell out of the pane.
    pub fn knock_out(&mut self, key: FaceKey) {
        if let Some((_, area)) = self.in_place.remove(&key) {
            self.gone.insert(key, area);
        }
    }
}
