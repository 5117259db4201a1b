//! Harmonic base excitation through the packaged FMUs (thesis §3.2) and the transmissibilities.

use std::f64::consts::PI;
use std::path::Path;

use crate::master::fmu_path;
use crate::output::sci;
use ridefmu_core::analysis::harmonic::{Wheel, response};
use ridefmu_core::assembly::StateSpace;
use ridefmu_core::error::Result;

use super::super::harmonic::{self, Excitation};
use super::super::plot::{self, Series};
use super::{AMPLITUDE, BICYCLE_10000, HALF_0, HARMONIC_CASES, QUARTER, SPEED, Section, Table, parameters};

pub fn harmonic_section(fmu_dir: &Path, figures: &Path) -> Result<Section> {
    let mut rows = Vec::new();
    let mut list = Vec::new();
    for (case, wavelength, thesis_figures) in HARMONIC_CASES {
        let (model, assignments, _) = parameters(case)?;
        let excitation = Excitation {
            wavelength,
            speed: SPEED,
            amplitude: AMPLITUDE,
            duration: 10.0,
            step: 0.001,
            wheelbase_delay: false,
            anti_phase: false,
            hold: false,
        };
        let run = harmonic::simulate(&model, &fmu_path(fmu_dir, case.model)?, &assignments, &excitation)?;
        let file = format!("harmonic-{}-{}-L{}.svg", case.model, case.label.replace([' ', '=', '.', '/'], ""), wavelength);
        let title = format!("{} ({}), L = {wavelength} m, ω = {:.3} rad/s", case.model, case.label, excitation.omega());
        harmonic::plot(&figures.join(&file), &title, &run)?;
        list.push((file, format!("{title}: road input and FMU response from rest (thesis figures {thesis_figures})")));
        for t in run
            .outputs
            .iter()
            .filter(|t| t.name == "body.z" || t.name == "body.pitch" || t.name == "body.roll" || t.name.ends_with("wheel.z"))
        {
            rows.push(vec![
                case.model.to_string(),
                case.label.to_string(),
                format!("{wavelength}"),
                format!("{:.3}", excitation.omega()),
                t.name.clone(),
                sci(t.steady.amplitude, 4),
                format!("{:.4}", t.steady.amplitude / AMPLITUDE),
                format!("{:.1}", t.steady.phase.to_degrees()),
            ]);
        }
    }
    Ok(Section {
        title: "Harmonic base excitation (thesis §3.2)".into(),
        text: format!(
            "Road y = Y sin(2π v t / L), Y = {AMPLITUDE} m, v = 50 km/h, all wheels in phase, from rest; each figure is a \
             run of the packaged FMU through its C API with a 1 ms communication step. The table gives the analytic \
             steady state |G(iω)| Y and its phase."
        ),
        tables: vec![Table {
            caption: "Steady-state amplitudes".into(),
            header: ["model", "case", "L (m)", "ω (rad/s)", "output", "amplitude", "amplitude / Y", "phase (deg)"]
                .map(String::from)
                .to_vec(),
            rows,
        }],
        figures: list,
    })
}

pub fn transmissibility_section(figures: &Path) -> Result<Section> {
    let mut list = Vec::new();
    for case in [&QUARTER, &BICYCLE_10000, &HALF_0] {
        let (model, _, parameters) = parameters(case)?;
        let ss = StateSpace::new(&model, &parameters);
        let wheels = vec![Wheel { delay: 0.0, sign: 1.0 }; model.roads.len()];
        let omegas: Vec<f64> = (0..=600).map(|k| 0.5 * 10f64.powf(k as f64 / 200.0)).collect();
        let responses = omegas.iter().map(|&w| response(&model, &ss, w, &wheels)).collect::<Result<Vec<_>>>()?;
        let series = model
            .outputs
            .iter()
            .enumerate()
            .filter(|(_, o)| matches!(o.name.as_str(), "body.z" | "body.pitch" | "body.roll") || o.name.ends_with("wheel.z"))
            .map(|(i, o)| Series { label: o.name.clone(), points: omegas.iter().zip(&responses).map(|(w, g)| (*w, g[i].norm())).collect() })
            .collect::<Vec<_>>();
        let markers: Vec<(f64, String)> = [6.0, 14.85, 15.0, 18.0]
            .iter()
            .filter(|l| case.model == "QuarterCar2DOF" || **l != 14.85 && **l != 18.0)
            .filter(|l| case.model != "QuarterCar2DOF" || **l != 15.0)
            .map(|l| (2.0 * PI * SPEED / l, format!("L={l}")))
            .collect();
        let file = format!("transmissibility-{}.svg", case.model);
        let title = format!("{}: |G(iω)| per unit road amplitude, wheels in phase", case.model);
        plot::transmissibility(&figures.join(&file), &title, "ω (rad/s)", &series, &markers)?;
        list.push((file, format!("{title}; vertical lines: the thesis' excitation frequencies at 50 km/h")));
    }
    Ok(Section {
        title: "Transmissibility".into(),
        text: "Magnitude of the transfer function from road elevation (with its velocity, all wheels in phase) to \
               the body and wheel coordinates (angles in rad per m). The marked frequencies are ω_b = 2π v / L of the thesis' cases."
            .into(),
        tables: Vec::new(),
        figures: list,
    })
}
