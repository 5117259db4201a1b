//! Element characteristics: how an element's force depends on its extension (a spring) or its
//! extension rate (a damper). Each is a continuous, piecewise-linear function through the
//! origin whose last slopes continue beyond its end breakpoints; a number is the linear one.
//! The breakpoints are fixed by the model file, the forces and slopes are parameters.

use crate::error::{Error, Result};

/// A characteristic with its parameters by index (see [`super::Model::parameters`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Characteristic {
    /// `f(x) = p x`.
    Linear(usize),
    /// `f(x) = rebound · x` for `x > 0` (extension), `compression · x` for `x < 0`.
    Asymmetric { rebound: usize, compression: usize },
    /// Through `(x_k, f_k)`, the `x_k` strictly increasing with one of them 0, where `f` is 0;
    /// `forces[k]` is the parameter of `f_k`, `None` at the origin.
    Table { x: Vec<f64>, forces: Vec<Option<usize>> },
    /// A bump stop: `contact(x + clearance)` for `x < -clearance`, else 0; `contact` is linear
    /// or a table that ends at the origin (compression from the point of contact).
    Stop { clearance: usize, contact: Box<Characteristic> },
}

/// A characteristic at given parameter values: breakpoints `b_1 < … < b_n` cut the line into
/// segments `0 ..= n` (segment `i` between `b_i` and `b_{i+1}`), on which
/// `f(x) = slopes[i] x + offsets[i]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Curve {
    pub breakpoints: Vec<f64>,
    pub slopes: Vec<f64>,
    pub offsets: Vec<f64>,
}

impl Curve {
    fn linear(slope: f64) -> Curve {
        Curve { breakpoints: Vec::new(), slopes: vec![slope], offsets: vec![0.0] }
    }

    /// Through the points `(x_k, f_k)`, the end slopes continued: the inner points are its
    /// breakpoints.
    fn through(x: &[f64], f: &[f64]) -> Curve {
        let slopes: Vec<f64> = x.windows(2).zip(f.windows(2)).map(|(x, f)| (f[1] - f[0]) / (x[1] - x[0])).collect();
        let offsets = slopes.iter().enumerate().map(|(i, slope)| f[i] - slope * x[i]).collect();
        Curve { breakpoints: x[1..x.len() - 1].to_vec(), slopes, offsets }
    }

    /// The segment that `x` lies in; at a breakpoint, the one above it (both give the same
    /// force: the curve is continuous).
    pub fn segment(&self, x: f64) -> usize {
        self.breakpoints.partition_point(|&b| b <= x)
    }

    pub fn value(&self, x: f64) -> f64 {
        let i = self.segment(x);
        self.slopes[i] * x + self.offsets[i]
    }

    /// The symmetric derivative at 0: the slope there, or the mean of the two slopes where 0 is
    /// a breakpoint (an asymmetric damper's linearization is its mean damping).
    pub fn slope_at_zero(&self) -> f64 {
        let above = self.segment(0.0);
        if above > 0 && self.breakpoints[above - 1] == 0.0 {
            0.5 * (self.slopes[above - 1] + self.slopes[above])
        } else {
            self.slopes[above]
        }
    }
}

/// What a characteristic acts on, for its messages.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Acting {
    Stiffness,
    Damping,
}

impl Characteristic {
    pub fn is_linear(&self) -> bool {
        matches!(self, Characteristic::Linear(_))
    }

    /// The parameters it reads.
    pub fn parameters(&self) -> Vec<usize> {
        match self {
            Characteristic::Linear(p) => vec![*p],
            Characteristic::Asymmetric { rebound, compression } => vec![*rebound, *compression],
            Characteristic::Table { forces, .. } => forces.iter().flatten().copied().collect(),
            Characteristic::Stop { clearance, contact } => std::iter::once(*clearance).chain(contact.parameters()).collect(),
        }
    }

    /// Whether parameter `p` is a force of a table: only values in order are physical. (No list
    /// is made: packaging asks this of every parameter at every probe of the dependencies.)
    pub fn has_table_force(&self, p: usize) -> bool {
        match self {
            Characteristic::Table { forces, .. } => forces.contains(&Some(p)),
            Characteristic::Stop { contact, .. } => contact.has_table_force(p),
            Characteristic::Linear(_) | Characteristic::Asymmetric { .. } => false,
        }
    }

    /// The names of the parameters it reads, joined (of a linear one, its parameter's name).
    pub fn names(&self, parameters: &[super::Parameter]) -> String {
        self.parameters().iter().map(|&p| parameters[p].name.as_str()).collect::<Vec<_>>().join(", ")
    }

    /// The curve at `parameters`.
    pub fn curve(&self, parameters: &[f64]) -> Curve {
        match self {
            Characteristic::Linear(p) => Curve::linear(parameters[*p]),
            Characteristic::Asymmetric { rebound, compression } => {
                Curve { breakpoints: vec![0.0], slopes: vec![parameters[*compression], parameters[*rebound]], offsets: vec![0.0; 2] }
            }
            Characteristic::Table { x, forces } => Curve::through(x, &table_forces(forces, parameters)),
            Characteristic::Stop { clearance, contact } => {
                let c = parameters[*clearance];
                // The contact curve moved to the point of contact, then flat.
                let mut curve = match &**contact {
                    Characteristic::Table { x, forces } => {
                        let shifted: Vec<f64> = x.iter().map(|x| x - c).collect();
                        Curve::through(&shifted, &table_forces(forces, parameters))
                    }
                    linear => {
                        let k = linear.curve(parameters).slopes[0];
                        Curve { breakpoints: Vec::new(), slopes: vec![k], offsets: vec![k * c] }
                    }
                };
                curve.breakpoints.push(-c);
                curve.slopes.push(0.0);
                curve.offsets.push(0.0);
                curve
            }
        }
    }

    /// Checks that the curve at `parameters` is one the element can have: a spring's forces
    /// strictly increasing, a damper's nondecreasing (a passive damper never pushes), slopes
    /// and clearances not negative. `name` is the element's.
    pub fn check(&self, name: &str, acting: Acting, parameters: &[f64], names: &dyn Fn(usize) -> String) -> Result<()> {
        let what = match acting {
            Acting::Stiffness => "stiffness",
            Acting::Damping => "damping",
        };
        match self {
            Characteristic::Linear(_) | Characteristic::Asymmetric { .. } => Ok(()),
            Characteristic::Table { x, forces } => check_table(&format!("{name}.{what}"), acting, x, forces, parameters, names),
            Characteristic::Stop { clearance, contact } => {
                let c = parameters[*clearance];
                if c.is_nan() || c < 0.0 {
                    return Err(Error::Invalid(format!("{} = {c}: a bump stop's clearance is not negative", names(*clearance))));
                }
                contact.check(name, acting, parameters, names)
            }
        }
    }
}

fn table_forces(forces: &[Option<usize>], parameters: &[f64]) -> Vec<f64> {
    forces.iter().map(|f| f.map_or(0.0, |p| parameters[p])).collect()
}

/// A table's forces in order: strictly increasing for a spring, nondecreasing for a damper.
fn check_table(
    table: &str,
    acting: Acting,
    x: &[f64],
    forces: &[Option<usize>],
    parameters: &[f64],
    names: &dyn Fn(usize) -> String,
) -> Result<()> {
    let f = table_forces(forces, parameters);
    for k in 1..f.len() {
        let (rising, needed) = match acting {
            Acting::Stiffness => (f[k] > f[k - 1], "strictly increasing (a spring's force grows with its extension)"),
            Acting::Damping => (f[k] >= f[k - 1], "nondecreasing (a passive damper never pushes)"),
        };
        if !rising {
            let name = |k: usize| forces[k].map_or_else(|| format!("the force at {table} extension 0"), names);
            return Err(Error::Invalid(format!(
                "{table}: the force {} at {} and {} at {} are not {needed}; {} = {}, {} = {}",
                f[k - 1],
                x[k - 1],
                f[k],
                x[k],
                name(k - 1),
                f[k - 1],
                name(k),
                f[k]
            )));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_table_is_interpolated_and_its_end_slopes_continue() {
        let table = Characteristic::Table { x: vec![-1.0, -0.1, 0.0, 0.1, 1.0], forces: vec![Some(0), Some(1), None, Some(2), Some(3)] };
        let parameters = [-1500.0, -600.0, 1500.0, 3500.0];
        let curve = table.curve(&parameters);
        // The points themselves, midpoints, and beyond both ends.
        for (x, f) in [(-1.0, -1500.0), (-0.1, -600.0), (0.0, 0.0), (0.1, 1500.0), (1.0, 3500.0), (0.55, 2500.0), (-0.05, -300.0)] {
            assert!((curve.value(x) - f).abs() <= 1e-12 * f64::abs(f).max(1.0), "f({x}) = {} ≠ {f}", curve.value(x));
        }
        let end_slope = (3500.0 - 1500.0) / 0.9;
        assert!((curve.value(2.0) - (3500.0 + end_slope)).abs() < 1e-9);
        let first_slope = (-600.0 + 1500.0) / 0.9;
        assert!((curve.value(-2.0) - (-1500.0 - first_slope)).abs() < 1e-9);
        assert_eq!(curve.slope_at_zero(), 0.5 * (6000.0 + 15000.0));
    }

    #[test]
    fn a_bump_stop_acts_only_beyond_its_clearance() {
        let linear = Characteristic::Stop { clearance: 0, contact: Box::new(Characteristic::Linear(1)) };
        let curve = linear.curve(&[0.03, 200_000.0]);
        assert_eq!(curve.breakpoints, [-0.03]);
        assert_eq!(curve.value(0.1), 0.0);
        assert_eq!(curve.value(-0.02), 0.0);
        assert!((curve.value(-0.05) - 200_000.0 * -0.02).abs() < 1e-9);
        assert_eq!(curve.slope_at_zero(), 0.0);
        let table = Characteristic::Stop {
            clearance: 0,
            contact: Box::new(Characteristic::Table { x: vec![-0.02, -0.01, 0.0], forces: vec![Some(1), Some(2), None] }),
        };
        let curve = table.curve(&[0.01, -9000.0, -2000.0]);
        assert_eq!(curve.breakpoints, [-0.02, -0.01]);
        for (x, f) in [(0.0, 0.0), (-0.01, 0.0), (-0.015, -1000.0), (-0.02, -2000.0), (-0.03, -9000.0), (-0.04, -16000.0)] {
            assert!((curve.value(x) - f).abs() < 1e-9, "f({x}) = {} ≠ {f}", curve.value(x));
        }
    }

    #[test]
    fn an_asymmetric_damper_has_one_slope_per_side() {
        let damper = Characteristic::Asymmetric { rebound: 0, compression: 1 };
        let curve = damper.curve(&[3000.0, 1000.0]);
        assert_eq!((curve.value(0.2), curve.value(-0.2)), (600.0, -200.0));
        assert_eq!(curve.slope_at_zero(), 2000.0);
    }

    #[test]
    fn tables_that_fall_are_refused_by_name() {
        let spring = Characteristic::Table { x: vec![-0.08, 0.0, 0.08], forces: vec![Some(0), None, Some(1)] };
        let names = |p: usize| format!("s.stiffness.force[{}]", [1, 3][p]);
        assert!(spring.check("s", Acting::Stiffness, &[-2400.0, 1600.0], &names).is_ok());
        let message = spring.check("s", Acting::Stiffness, &[-2400.0, 0.0], &names).unwrap_err().to_string();
        assert!(message.contains("s.stiffness.force[3] = 0") && message.contains("strictly increasing"), "{message}");
        let damper = Characteristic::Table { x: vec![-1.0, 0.0, 1.0], forces: vec![Some(0), None, Some(1)] };
        assert!(damper.check("d", Acting::Damping, &[0.0, 0.0], &names).is_ok());
        assert!(damper.check("d", Acting::Damping, &[10.0, 0.0], &names).is_err());
    }
}
