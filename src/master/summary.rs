//! The ride summary of a run, gathered step by step: RMS, Wk-weighted RMS, peak and VDV of every
//! vertical acceleration a person may sit on (a body's bounce that no tire carries, every body
//! point's), RMS and peak of the other accelerations (pitch, roll, wheels), of suspension
//! deflections and of tire forces, tire lift-offs (a linear tire's pull on the road; a lift-off
//! tire's time in the air) and bump-stop contacts.

use std::fmt::Write;

use nalgebra::DMatrix;
use ridefmu_core::analysis::ride::static_loads;
use ridefmu_core::analysis::weighting::wk_state_space;
use ridefmu_core::engine::{Discrete, LANES, panels_for};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{ElementKind, Model, Motion, Quantity};
use serde_json::{Map, Value, json};

use crate::output::sci;

/// Running statistics of one output from the settling time on.
#[derive(Default)]
struct Moments {
    count: usize,
    sum_squares: f64,
    peak: f64,
}

impl Moments {
    fn add(&mut self, y: f64) {
        self.count += 1;
        self.sum_squares += y * y;
        self.peak = self.peak.max(y.abs());
    }

    fn rms(&self) -> f64 {
        (self.sum_squares / self.count.max(1) as f64).sqrt()
    }
}

/// ISO 2631-1 `Wk` applied to a sampled signal, exactly for the signal linear between samples.
struct Weighting {
    discrete: Discrete,
    c: DMatrix<f64>,
    d: f64,
    h: f64,
    /// `[x, u]` as the engine steps it: the state, then the last sample.
    z: Vec<f64>,
    scratch: Vec<[f64; LANES]>,
}

impl Weighting {
    fn new(h: f64) -> Result<Weighting> {
        let (a, b, c, d) = wk_state_space();
        let states = a.nrows();
        let discrete = Discrete::try_new(&a, &b, h, 0)?;
        Ok(Weighting { discrete, c, d, h, z: vec![0.0; states + 1], scratch: vec![[0.0; LANES]; panels_for(states)] })
    }

    /// Advances from the previous sample to `u` and returns the weighted value at `u`, `None`
    /// where the filter's state overflows (a sample near the largest double).
    fn push(&mut self, u: f64) -> Option<f64> {
        let input = self.z.len() - 1;
        let slope = [(u - self.z[input]) / self.h];
        if !slope[0].is_finite() || !self.discrete.advance(&mut self.z, Some(&slope), &mut self.scratch, None) {
            return None;
        }
        self.z[input] = u;
        Some((0..input).map(|k| self.c[(0, k)] * self.z[k]).sum::<f64>() + self.d * u).filter(|aw| aw.is_finite())
    }
}

/// A contact an element makes or breaks: a linear tire pulling on the road, a lift-off tire
/// leaving it, a bump stop engaging; counted when it begins.
struct Contact {
    /// Position in `Summary::outputs` of the element's force.
    force: usize,
    /// Where in the outputs read the element's own contact flag or force is.
    source: usize,
    kind: ContactKind,
    events: usize,
    /// Time spent lifted off (a tire) or engaged (a bump stop), s.
    time: f64,
    active: bool,
}

#[derive(Clone, Copy, PartialEq)]
enum ContactKind {
    /// `source` is a linear tire's force: active when its dynamic load takes away more than
    /// the static load.
    Tension { load: f64 },
    /// `source` is `<tire>.contact`: active when 0.
    LiftOff,
    /// `source` is `<stop>.force`: active when positive.
    BumpStop,
}

/// A vertical acceleration a person may feel: its moments plain and Wk-weighted, and the
/// fourth-power dose of its VDV.
struct Exposure {
    index: usize,
    name: String,
    plain: Moments,
    weighted: Moments,
    fourth_power: f64,
    weighting: Weighting,
}

/// The ride summary of a run.
pub struct Summary {
    exposures: Vec<Exposure>,
    /// `(output index, name, unit, moments)` of the other accelerations, suspension deflections
    /// and tire forces.
    outputs: Vec<(usize, String, &'static str, Moments)>,
    contacts: Vec<Contact>,
    h: f64,
}

impl Summary {
    pub fn new(model: &Model, names: &[String], parameters: &[f64], h: f64) -> Result<Summary> {
        let index = |name: &str| names.iter().position(|n| n == name);
        let loads = static_loads(model, parameters);
        // A wheel is a coordinate a tire acts on: its acceleration is no one's seat.
        let carried_by_a_tire =
            |i: usize| model.elements.iter().any(|e| e.kind == ElementKind::Tire && e.geometry.iter().any(|(c, _)| *c == i));
        let (mut exposures, mut outputs, mut contacts) = (Vec::new(), Vec::new(), Vec::new());
        for output in &model.outputs {
            let source = index(&output.name).expect("every output is read");
            let unit = match output.quantity {
                Quantity::Acceleration(i) if model.coordinates[i].motion == Motion::Bounce && !carried_by_a_tire(i) => None,
                Quantity::Point(_, 2) => None,
                Quantity::Acceleration(i) if model.coordinates[i].motion == Motion::Bounce => Some("m/s2"),
                Quantity::Acceleration(_) => Some("rad/s2"),
                Quantity::Deflection(e) if model.elements[e].kind == ElementKind::Suspension => Some("m"),
                Quantity::TireForce(e) => {
                    let element = &model.elements[e];
                    let (kind, source) = match (element.kind, element.liftoff) {
                        (ElementKind::BumpStop, _) => (ContactKind::BumpStop, source),
                        // The model gives every lift-off tire its contact output.
                        (_, Some(_)) => (ContactKind::LiftOff, index(&format!("{}.contact", element.name)).expect("every output is read")),
                        (_, None) => {
                            let load = loads.iter().find(|(i, _)| *i == e).map_or(f64::INFINITY, |l| l.1);
                            (ContactKind::Tension { load }, source)
                        }
                    };
                    contacts.push(Contact { force: outputs.len(), source, kind, events: 0, time: 0.0, active: false });
                    Some("N")
                }
                _ => continue,
            };
            match unit {
                None => exposures.push(Exposure {
                    index: source,
                    name: output.name.clone(),
                    plain: Moments::default(),
                    weighted: Moments::default(),
                    fourth_power: 0.0,
                    weighting: Weighting::new(h)?,
                }),
                Some(unit) => outputs.push((source, output.name.clone(), unit, Moments::default())),
            }
        }
        Ok(Summary { exposures, outputs, contacts, h })
    }

    /// One sample of the car's outputs at `t`; `counted` once past the settling time. An
    /// acceleration out of double precision's range ends the run.
    pub fn add(&mut self, y: &[f64], t: f64, counted: bool) -> Result<()> {
        for e in &mut self.exposures {
            let a = y[e.index];
            // The filter runs from the start, so that the settling time settles it too.
            let aw = e.weighting.push(a).ok_or_else(|| {
                Error::Step(format!(
                    "at t = {t} s {} = {a:e} m/s2 and its Wk weighting overflow double precision: a road or a parameter far out of scale",
                    e.name
                ))
            })?;
            if counted {
                e.plain.add(a);
                e.weighted.add(aw);
                e.fourth_power += aw.powi(4) * self.h;
            }
        }
        if !counted {
            return Ok(());
        }
        for (index, _, _, moments) in &mut self.outputs {
            moments.add(y[*index]);
        }
        for c in &mut self.contacts {
            let y = y[c.source];
            let active = match c.kind {
                ContactKind::Tension { load } => y < -load,
                ContactKind::LiftOff => y == 0.0,
                ContactKind::BumpStop => y > 0.0,
            };
            if active {
                c.events += usize::from(!c.active);
                c.time += self.h;
            }
            c.active = active;
        }
        Ok(())
    }

    /// That every statistic is a number: a sum of squares (or of fourth powers) past double
    /// precision's range is refused by name, not printed as infinite.
    pub fn check_finite(&self) -> Result<()> {
        let exposures = self.exposures.iter().map(|e| (&e.name, e.plain.peak, [e.plain.rms(), e.weighted.rms(), e.fourth_power]));
        let others = self.outputs.iter().map(|(_, name, _, m)| (name, m.peak, [m.rms(), 0.0, 0.0]));
        match exposures.chain(others).find(|(_, _, statistics)| !statistics.iter().all(|v| v.is_finite())) {
            Some((name, peak, _)) => Err(Error::Step(format!(
                "{name}'s RMS or VDV overflows double precision (its peak is {peak:e}): a road or a parameter far out of scale"
            ))),
            None => Ok(()),
        }
    }

    /// `{"body.a": {"rms", "rms_wk", "peak", "vdv"}, …, "body.pitchAcc": {"rms", "peak"}, …}`.
    pub fn to_json(&self) -> Value {
        let mut map = Map::new();
        for e in &self.exposures {
            let vdv = e.fourth_power.powf(0.25);
            map.insert(e.name.clone(), json!({"rms": e.plain.rms(), "rms_wk": e.weighted.rms(), "peak": e.plain.peak, "vdv": vdv}));
        }
        for (k, (_, name, _, moments)) in self.outputs.iter().enumerate() {
            let mut entry = Map::new();
            entry.insert("rms".into(), moments.rms().into());
            entry.insert("peak".into(), moments.peak.into());
            if let Some(c) = self.contacts.iter().find(|c| c.force == k) {
                let (count, time) = match c.kind {
                    ContactKind::Tension { load } => {
                        entry.insert("static_load".into(), load.into());
                        ("liftoff_count", None)
                    }
                    ContactKind::LiftOff => ("liftoff_count", Some("airborne_time")),
                    ContactKind::BumpStop => ("contact_count", Some("contact_time")),
                };
                entry.insert(count.into(), c.events.into());
                if let Some(time) = time {
                    entry.insert(time.into(), c.time.into());
                }
            }
            map.insert(name.clone(), Value::Object(entry));
        }
        Value::Object(map)
    }

    /// The summary as the table `ridefmu simulate` prints.
    pub fn table(&self) -> String {
        let labels: Vec<String> = self
            .exposures
            .iter()
            .map(|e| format!("{} (m/s2)", e.name))
            .chain(self.outputs.iter().map(|(_, name, unit, _)| format!("{name} ({unit})")))
            .collect();
        let width = labels.iter().map(|l| l.chars().count()).max().unwrap_or(0).max(30);
        let mut s = format!("{:<width$} {:>12} {:>12} {:>12} {:>12}\n", "output", "RMS", "Wk RMS", "peak", "VDV / events");
        for (e, label) in self.exposures.iter().zip(&labels) {
            let (rms, wk, peak, vdv) = (e.plain.rms(), e.weighted.rms(), e.plain.peak, e.fourth_power.powf(0.25));
            let _ = writeln!(s, "{label:<width$} {:>12} {:>12} {:>12} {:>12}", sci(rms, 4), sci(wk, 4), sci(peak, 4), sci(vdv, 4));
        }
        for (k, ((_, _, _, m), label)) in self.outputs.iter().zip(&labels[self.exposures.len()..]).enumerate() {
            let events = self.contacts.iter().find(|c| c.force == k).map_or(String::new(), |c| match c.kind {
                ContactKind::Tension { .. } => c.events.to_string(),
                ContactKind::LiftOff => format!("{} off, {} s", c.events, sci(c.time, 3)),
                ContactKind::BumpStop => format!("{} hits, {} s", c.events, sci(c.time, 3)),
            });
            let _ = writeln!(s, "{label:<width$} {:>12} {:>12} {:>12} {:>12}", sci(m.rms(), 4), "", sci(m.peak, 4), events);
        }
        s
    }
}
