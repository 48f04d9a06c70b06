//! When each crack formed: the slow-motion view of a break.

use super::Fracture;
use crate::arrangement::EdgeKind;

impl Fracture {
    /// When the break's front reached the two ends of each crack segment,
    /// seconds after the impact of the strike that grew it, in the order of
    /// [`Fracture::cracks`] and of each segment's points: `[t0, t1]` for
    /// `[p0, p1]`.
    ///
    /// The front runs from the impact along the crack tree at
    /// [`crate::Model::crack_speed`]: radials from the impact, each ring
    /// from where its radial passed, bending cracks from where their radial
    /// ended, a bubble's branches from the bubble. A grown crack runs from
    /// its first point (`t0 ≤ t1`, `t1 − t0` = its length over the speed).
    /// Tempered dicing and a laminated punch spread straight out from the
    /// impact: each end at its distance over the speed, either end first.
    /// A crack cut by a later one keeps its times (the pieces split them).
    ///
    /// ```
    /// use splitter::{Fracture, Model, Pane, Strike};
    /// let pane = Pane::default();
    /// let model = Model::splitter_2004();
    /// let fracture = Fracture::of(&pane, &Strike::new(pane.center(), 25.0, 7), &model).unwrap();
    /// let last = fracture.crack_times().map(|[t0, t1]| t0.max(t1)).fold(0.0, f64::max);
    /// assert!(last > 1e-4 && last < 2e-3); // well under a millisecond or two
    /// ```
    pub fn crack_times(&self) -> impl Iterator<Item = [f64; 2]> + '_ {
        let speed = self.model.crack_speed;
        self.crack_formations()
            .map(move |f| [f.run[0] / speed, f.run[1] / speed])
    }

    /// The strike that grew each crack segment (its index in
    /// [`Fracture::strikes`]), in the order of [`Fracture::cracks`]: the
    /// strike whose impact [`Fracture::crack_times`] counts from.
    pub fn crack_strikes(&self) -> impl Iterator<Item = u32> + '_ {
        self.crack_formations().map(|f| f.strike)
    }

    fn crack_formations(&self) -> impl Iterator<Item = &crate::Formation> + '_ {
        let arrangement = &self.arrangement;
        arrangement
            .edges()
            .iter()
            .zip(arrangement.formations())
            .filter(|(e, _)| e.kind == EdgeKind::Crack)
            .map(|(_, f)| f)
    }
}
