//! Expressions in a model file: geometry coefficients and road positions, resolved against the
//! model's parameters and checked against the dimension their place needs.

use toml::Spanned;

use super::{Builder, Coefficient, GeometryEntry, Scope, list};
use crate::error::{Result, quoted};
use crate::model::expr::dimension_name;
use crate::model::{Expr, Geometry, Motion};

impl Builder<'_> {
    /// A geometry coefficient or road position as an expression over the parameters.
    fn expression(&self, c: &Spanned<Coefficient>, scope: &Scope) -> Result<Expr> {
        let names = &scope.parameters;
        match c.get_ref() {
            Coefficient::Number(x) if x.is_finite() => Ok(Expr::Number(*x)),
            Coefficient::Number(x) => self.error(c.span(), format!("{x} is not a finite number")),
            Coefficient::Text(t) => {
                // The span of a string value includes its opening quote.
                let offset = c.span().start + 1;
                Expr::parse(t, &|n| names.iter().position(|k| k == n), &|n| {
                    format!("unknown parameter {} (parameters: {})", quoted(n), list(names))
                })
                .map_err(|e| self.fail(Some(offset + e.span.start..offset + e.span.end), e.message))
            }
        }
    }

    /// [`Builder::expression`], whose dimension from its parameters' units must be `expected`
    /// (exponents of kg, m and s) where it has one: `what` it is, for the message.
    pub(super) fn dimensioned(&self, c: &Spanned<Coefficient>, scope: &Scope, expected: [i32; 3], what: &str) -> Result<Expr> {
        let e = self.expression(c, scope)?;
        let wrong = match e.dimension(&|i| scope.units[i].base().into()) {
            Ok(Some(d)) if d != expected => format!("is in {}", dimension_name(d)),
            Ok(_) => return Ok(e),
            Err(mixed) => mixed,
        };
        let mut read = Vec::new();
        e.parameters(&mut read);
        read.sort_unstable();
        read.dedup();
        let units: Vec<String> = read.iter().map(|&i| format!("{} in {}", scope.parameters[i], scope.units[i].name())).collect();
        self.error(
            c.span(),
            format!("{what} is in {}, but this expression {wrong} ({}): check those units", dimension_name(expected), units.join(", ")),
        )
    }

    /// A geometry table: coefficients by coordinate, in the coordinates' order.
    pub(super) fn geometry(&self, g: &GeometryEntry, scope: &Scope, angular: bool) -> Result<Geometry> {
        let coordinate_names = &scope.coordinates;
        if g.get_ref().is_empty() {
            return self.error(g.span(), "the geometry is empty: give the coefficient of at least one coordinate");
        }
        let mut entries = Vec::new();
        for (key, coefficient) in g.get_ref() {
            let Some(i) = coordinate_names.iter().position(|n| n == key.get_ref()) else {
                return self.error(
                    key.span(),
                    format!("{} is not a coordinate of this model (coordinates: {})", quoted(key.get_ref()), list(coordinate_names)),
                );
            };
            // g·q is the extension, an angle for a torsion spring and a length otherwise; a
            // coefficient is that per unit of the coordinate (radians counting as 1).
            let expected = match (angular, scope.motions[i]) {
                (false, Motion::Bounce) | (true, Motion::Pitch | Motion::Roll) => [0, 0, 0],
                (false, Motion::Pitch | Motion::Roll) => [0, 1, 0],
                (true, Motion::Bounce) => [0, -1, 0],
            };
            let what = format!("the coefficient of {} in {}", key.get_ref(), if angular { "an angle" } else { "a length" });
            entries.push((i, self.dimensioned(coefficient, scope, expected, &what)?));
        }
        entries.sort_by_key(|(i, _)| *i);
        Ok(entries)
    }
}
