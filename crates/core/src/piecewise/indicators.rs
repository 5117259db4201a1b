//! Model Exchange's event indicators of a nonlinear model: one per breakpoint and per
//! lift-off tire.

use super::{Piecewise, dot};
use crate::si::Unit;

impl Piecewise {
    /// How many event indicators Model Exchange has: one per breakpoint and per lift-off tire.
    pub fn event_indicators(&self) -> usize {
        self.laws
            .iter()
            .map(|l| {
                l.stiffness.breakpoints.len() + l.damping.as_ref().map_or(0, |d| d.breakpoints.len()) + usize::from(l.static_load.is_some())
            })
            .sum()
    }

    /// Each event indicator's name, description and unit, in the order of
    /// [`Piecewise::indicators`].
    pub fn indicator_names(&self) -> Vec<(String, String, Unit)> {
        let mut names = Vec::new();
        for law in &self.laws {
            let element = &self.model.elements[law.element].name;
            let parts = [
                ("stiffness", "extension", "m", Unit::M, Some(&law.stiffness)),
                ("damping", "extension rate", "m/s", Unit::MPerS, law.damping.as_ref()),
            ];
            for (part, argument, symbol, unit, curve) in parts {
                for (k, b) in curve.into_iter().flat_map(|c| &c.breakpoints).enumerate() {
                    names.push((
                        format!("{element}.{part}.kink[{}]", k + 1),
                        format!("{element}'s {argument} minus its {part} breakpoint {} ({b} {symbol} at the default parameters)", k + 1),
                        unit,
                    ));
                }
            }
            if law.static_load.is_some() {
                names.push((
                    format!("{element}.contactMargin"),
                    format!("{element}'s static load minus its force: positive in contact"),
                    Unit::N,
                ));
            }
        }
        names
    }

    /// The event indicators at `z = [x, u]`: each argument minus each of its breakpoints, and
    /// each lift-off tire's static load minus its force (positive in contact).
    pub fn indicators(&self, z: &[f64], out: &mut [f64]) {
        let w = self.widened(z);
        let mut k = 0;
        for law in &self.laws {
            let (e, v) = (dot(&law.extension, &w), dot(&law.rate, &w));
            for (curve, x) in std::iter::once((&law.stiffness, e)).chain(law.damping.as_ref().map(|d| (d, v))) {
                for b in &curve.breakpoints {
                    out[k] = x - b;
                    k += 1;
                }
            }
            if let Some(load) = law.static_load {
                out[k] = load - law.force(e, v);
                k += 1;
            }
        }
    }
}
