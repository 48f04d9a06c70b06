//! Does the frame hold a fragment? Contact length against size and weight.
//!
//! A fragment is held when the stretch of its outline that lies on the
//! frame is long enough on two counts:
//! - against its size: at least [`Model::min_frame_contact`] × √area, so a
//!   piece hanging on by a shred (a corner, a sliver of edge) falls;
//! - against its weight: the frame is built to carry the whole pane along
//!   [`Model::weight_contact_share`] of its perimeter (the outline's
//!   length; `2 (width + height)` for the rectangle), so a fragment needs
//!   that length times its share of the pane's weight (its share of the
//!   area: the pane has one thickness).
//!
//! A fragment with no frame contact is always loose; the intact pane is
//! always held.

use super::Model;
use crate::pane::Pane;

/// Least frame contact (metres) that holds a fragment of `area` m² of
/// `pane`.
pub fn required_contact(model: &Model, pane: &Pane, area: f64) -> f64 {
    let area = area.max(0.0);
    let by_size = model.min_frame_contact * area.sqrt();
    let perimeter = pane.perimeter();
    let by_weight = model.weight_contact_share * perimeter * area / pane.area();
    by_size.max(by_weight)
}

/// True when the frame holds a fragment of `area` m² touching it along
/// `contact` metres.
pub fn is_held(model: &Model, pane: &Pane, area: f64, contact: f64) -> bool {
    contact > 0.0 && contact >= required_contact(model, pane, area)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_intact_pane_is_held_and_a_shred_is_not() {
        let model = Model::splitter_2004();
        for pane in [
            Pane::default(),
            Pane::new(0.01, 1.0, 0.1),
            Pane::new(100.0, 1.0, 0.1),
        ] {
            let perimeter = 2.0 * (pane.width + pane.height);
            assert!(is_held(&model, &pane, pane.area(), perimeter), "{pane:?}");
        }
        let pane = Pane::default();
        // A 20 × 20 cm corner piece: 40 cm of frame.
        assert!(is_held(&model, &pane, 0.04, 0.4));
        // The same piece touching the frame along 5 mm falls.
        assert!(!is_held(&model, &pane, 0.04, 0.005));
        assert!(!is_held(&model, &pane, 0.04, 0.0));
    }

    #[test]
    fn half_the_pane_needs_half_the_contact_the_whole_pane_needs_by_weight() {
        let model = Model::splitter_2004();
        let pane = Pane::default();
        let whole = required_contact(&model, &pane, pane.area());
        let half = required_contact(&model, &pane, pane.area() / 2.0);
        assert!((whole - 2.0 * half).abs() < 1e-12, "{whole} {half}");
    }
}
