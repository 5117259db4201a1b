//! The `[[roads]]` of a model file: where each wheel meets the road, along the car and across it.

use super::{Builder, File, Scope, label_of};
use crate::error::Result;
use crate::model::{Expr, Road};

impl Builder<'_> {
    /// The `[[roads]]`, numbering their tracks in order of appearance.
    pub(super) fn roads(&self, file: &File, scope: &Scope, defaults: &[f64]) -> Result<Vec<Road>> {
        let mut tracks: Vec<String> = Vec::new();
        let mut roads = Vec::new();
        for r in &file.roads {
            let name = self.name(&r.name, "road")?;
            let track = tracks.iter().position(|t| *t == r.track).unwrap_or_else(|| {
                tracks.push(r.track.clone());
                tracks.len() - 1
            });
            let position = match &r.position {
                Some(p) => self.dimensioned(p, scope, [0, 1, 0], "a road's position")?,
                None => Expr::Number(0.0),
            };
            let label = r.label.clone().unwrap_or_else(|| label_of(&name));
            let lateral = r.lateral.as_ref().map(|l| self.dimensioned(l, scope, [0, 1, 0], "a road's lateral position")).transpose()?;
            roads.push(Road { name, label, track, position, lateral });
        }
        self.check_laterals(file, &roads, defaults)?;
        Ok(roads)
    }

    /// Lateral positions on every road or on none; one per track (the Road unit and the
    /// analyses have one track width); the left track, the one listed first, left of the other.
    fn check_laterals(&self, file: &File, roads: &[Road], defaults: &[f64]) -> Result<()> {
        let Some(with) = roads.iter().position(|r| r.lateral.is_some()) else {
            return Ok(());
        };
        if let Some(without) = roads.iter().position(|r| r.lateral.is_none()) {
            return self.error(
                file.roads[without].name.span(),
                format!(
                    "road {} has no lateral position and {} has one: give every road a lateral position (m, positive to the left) or none",
                    roads[without].name, roads[with].name
                ),
            );
        }
        let lateral = |k: usize| roads[k].lateral.as_ref().map_or(0.0, |l| l.value(defaults));
        let span = |k: usize| file.roads[k].lateral.as_ref().map_or(file.roads[k].name.span(), |l| l.span());
        for k in 0..roads.len() {
            let first = roads.iter().position(|r| r.track == roads[k].track).unwrap_or(k);
            if lateral(k) != lateral(first) {
                return self.error(
                    span(k),
                    format!(
                        "road {} is at {} m and {} of the same track at {} m: a track has one lateral position (the Road unit and the analyses take one track width)",
                        roads[k].name,
                        lateral(k),
                        roads[first].name,
                        lateral(first)
                    ),
                );
            }
        }
        let track = |t: usize| roads.iter().position(|r| r.track == t);
        if let (Some(left), Some(right)) = (track(0), track(1))
            && lateral(left) <= lateral(right)
        {
            return self.error(
                span(left),
                format!(
                    "track {:?} (listed first, so the left one) is at {} m, not left of track {:?} at {} m: list the left track first (lateral positions are positive to the left)",
                    file.roads[left].track,
                    lateral(left),
                    file.roads[right].track,
                    lateral(right)
                ),
            );
        }
        Ok(())
    }
}
