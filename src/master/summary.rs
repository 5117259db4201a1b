//! The ride summary of a run, gathered step by step: RMS, Wk-weighted RMS, peak and VDV of
//! `body.a`, RMS and peak of suspension deflections and tire forces, tire lift-offs (a linear
//! tire's pull on the road; a lift-off tire's time in the air) and bump-stop contacts.

use std::fmt::Write;

use nalgebra::DMatrix;
use ridefmu_core::analysis::ride::static_loads;
use ridefmu_core::analysis::weighting::wk_state_space;
use ridefmu_core::engine::{Discrete, LANES, panels_for};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::{ElementKind, Model, Quantity};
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
    fn new(h: f64) -> Weighting {
        let (a, b, c, d) = wk_state_space();
        let states = a.nrows();
        Weighting { discrete: Discrete::new(&a, &b, h), c, d, h, z: vec![0.0; states + 1], scratch: vec![[0.0; LANES]; panels_for(states)] }
    }

    /// Advances from the previous sample to `u` and returns the weighted value at `u`.
    fn push(&mut self, u: f64) -> f64 {
        let input = self.z.len() - 1;
        let slope = [(u - self.z[input]) / self.h];
        // A finite sample keeps the stable filter's state finite.
        assert!(self.discrete.advance(&mut self.z, Some(&slope), &mut self.scratch, None), "the Wk filter's state stays finite");
        self.z[input] = u;
        (0..input).map(|k| self.c[(0, k)] * self.z[k]).sum::<f64>() + self.d * u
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

/// The ride summary of a run.
pub struct Summary {
    body: Moments,
    weighted: Moments,
    fourth_power: f64,
    weighting: Weighting,
    /// `(output index, name, moments)` of suspension deflections and tire forces.
    outputs: Vec<(usize, String, Moments)>,
    contacts: Vec<Contact>,
    h: f64,
    body_index: usize,
}

impl Summary {
    pub fn new(model: &Model, names: &[String], parameters: &[f64], h: f64) -> Result<Summary> {
        let index = |name: &str| names.iter().position(|n| n == name);
        let body_index = index("body.a").ok_or_else(|| Error::Invalid(format!("{} has no body.a output", model.name)))?;
        let loads = static_loads(model, parameters);
        let (mut outputs, mut contacts) = (Vec::new(), Vec::new());
        for output in &model.outputs {
            let source = index(&output.name).expect("every output is read");
            match output.quantity {
                Quantity::Deflection(e) if model.elements[e].kind == ElementKind::Suspension => {}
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
                }
                _ => continue,
            }
            outputs.push((source, output.name.clone(), Moments::default()));
        }
        Ok(Summary {
            body: Moments::default(),
            weighted: Moments::default(),
            fourth_power: 0.0,
            weighting: Weighting::new(h),
            outputs,
            contacts,
            h,
            body_index,
        })
    }

    /// One sample of the car's outputs; `counted` once past the settling time.
    pub fn add(&mut self, y: &[f64], counted: bool) {
        let a = y[self.body_index];
        let aw = self.weighting.push(a);
        if !counted {
            return;
        }
        self.body.add(a);
        self.weighted.add(aw);
        self.fourth_power += aw.powi(4) * self.h;
        for (index, _, moments) in &mut self.outputs {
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
    }

    /// `{"body.a": {"rms", "rms_wk", "peak", "vdv"}, ...}`.
    pub fn to_json(&self) -> Value {
        let mut map = Map::new();
        map.insert(
            "body.a".into(),
            json!({"rms": self.body.rms(), "rms_wk": self.weighted.rms(), "peak": self.body.peak, "vdv": self.fourth_power.powf(0.25)}),
        );
        for (k, (_, name, moments)) in self.outputs.iter().enumerate() {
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
        let mut s = format!("{:<30} {:>12} {:>12} {:>12} {:>12}\n", "output", "RMS", "Wk RMS", "peak", "VDV / events");
        let b = &self.body;
        let _ = writeln!(
            s,
            "{:<30} {:>12} {:>12} {:>12} {:>12}",
            "body.a (m/s2)",
            sci(b.rms(), 4),
            sci(self.weighted.rms(), 4),
            sci(b.peak, 4),
            sci(self.fourth_power.powf(0.25), 4)
        );
        for (k, (_, name, m)) in self.outputs.iter().enumerate() {
            let events = self.contacts.iter().find(|c| c.force == k).map_or(String::new(), |c| match c.kind {
                ContactKind::Tension { .. } => c.events.to_string(),
                ContactKind::LiftOff => format!("{} off, {} s", c.events, sci(c.time, 3)),
                ContactKind::BumpStop => format!("{} hits, {} s", c.events, sci(c.time, 3)),
            });
            let _ = writeln!(s, "{:<30} {:>12} {:>12} {:>12} {:>12}", name, sci(m.rms(), 4), "", sci(m.peak, 4), events);
        }
        s
    }
}
