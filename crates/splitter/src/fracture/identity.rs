//! Fragment ids that last across strikes.
//!
//! Faces are rebuilt from the arrangement after every strike. A face keeps
//! its [`FaceKey`] while no new crack enters it (see
//! [`crate::fragments::FaceKey`]), so an unchanged fragment is found again
//! by its key, and keeps its id when its area is the same too. Every other
//! face is new and takes the next free id. Faces whose key was knocked out
//! stay out.

use crate::fragments::{FaceKey, Faces, Fragment};
use std::collections::BTreeMap;

/// The ids handed out so far, by face key.
#[derive(Clone, Debug, Default)]
pub(super) struct Ids {
    next: u32,
    /// (key, (id, area m²)) of every piece in place, by key; a piece
    /// knocked out since the last rebuild keeps its slot, emptied. (A sorted
    /// vector: a diced pane puts 40 000 pieces in at once.)
    in_place: Vec<(FaceKey, Option<(u32, f64)>)>,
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
    pub fn assign(&mut self, built: Faces, pane_area: f64) -> Assigned {
        let same = |a: f64, b: f64| (a - b).abs() <= SAME_AREA * pane_area;
        let Faces {
            mut keys,
            mut fragments,
        } = built;
        // Set apart the faces of pieces knocked out; the rest stay in order
        // and in place (a diced pane has tens of thousands).
        let mut gone = Vec::new();
        if !self.gone.is_empty() {
            let is_gone =
                |key: &FaceKey, f: &Fragment| self.gone.get(key).is_some_and(|&a| same(a, f.area));
            let mut kept = (Vec::with_capacity(keys.len()), Vec::new());
            kept.1.reserve(fragments.len());
            for (key, fragment) in keys.into_iter().zip(fragments) {
                if is_gone(&key, &fragment) {
                    gone.push((key, fragment));
                } else {
                    kept.0.push(key);
                    kept.1.push(fragment);
                }
            }
            (keys, fragments) = kept;
        }
        for (key, fragment) in keys.iter().zip(&mut fragments) {
            fragment.id = match self.placed(*key) {
                Some((id, area)) if same(area, fragment.area) => id,
                _ => {
                    self.next += 1;
                    self.next - 1
                }
            };
        }
        // Keys come in ascending order (faces are numbered by key).
        self.in_place = keys
            .iter()
            .zip(&fragments)
            .map(|(&key, f)| (key, Some((f.id, f.area))))
            .collect();
        if !self.in_place.is_sorted_by_key(|e| e.0) {
            self.in_place.sort_by_key(|e| e.0);
        }
        Assigned {
            fragments,
            keys,
            gone,
        }
    }

    /// Records that the piece of face `key` fell out of the pane.
    pub fn knock_out(&mut self, key: FaceKey) {
        let Ok(i) = self.in_place.binary_search_by_key(&key, |e| e.0) else {
            return;
        };
        if let Some((_, area)) = self.in_place[i].1.take() {
            self.gone.insert(key, area);
        }
    }

    /// The id and area (m²) of the piece in place with face `key`.
    fn placed(&self, key: FaceKey) -> Option<(u32, f64)> {
        let i = self.in_place.binary_search_by_key(&key, |e| e.0).ok()?;
        self.in_place[i].1
    }
}
