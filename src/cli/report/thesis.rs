//! The thesis' tables: natural frequencies read from the packaged FMUs (§3.2) and mean squares
//! under white-noise wheel forces, modal-diagonal and exact (§3.3).

use std::path::Path;

use crate::loader::{Fmu, Instance};
use crate::master::fmu_path;
use crate::output::sci;
use ridefmu_core::analysis::random::wheel_force_response;
use ridefmu_core::error::Result;

use super::{Case, Section, THESIS_FREQUENCIES, THESIS_MEAN_SQUARES, Table, parameters};

/// `modal.omega[k]` as the packaged FMU reports it.
fn fmu_frequencies(fmu_dir: &Path, case: &Case) -> Result<Vec<f64>> {
    let (model, assignments, _) = parameters(case)?;
    let fmu = Fmu::open(&fmu_path(fmu_dir, case.model)?)?;
    let instance = Instance::new(&fmu, "report")?;
    instance.setup(0.0, None)?;
    for (name, value) in &assignments {
        instance.set_real(&[fmu.value_reference(name)?], &[*value])?;
    }
    instance.enter_initialization_mode()?;
    instance.exit_initialization_mode()?;
    let vrs = (1..=model.dof()).map(|k| fmu.value_reference(&format!("modal.omega[{k}]"))).collect::<Result<Vec<_>>>()?;
    let mut omega = vec![0.0; vrs.len()];
    instance.get_real(&vrs, &mut omega)?;
    Ok(omega)
}

pub fn frequencies_section(fmu_dir: &Path) -> Result<Section> {
    let mut rows = Vec::new();
    for (case, thesis) in THESIS_FREQUENCIES {
        let computed = fmu_frequencies(fmu_dir, case)?;
        for (k, (t, c)) in thesis.iter().zip(&computed).enumerate() {
            rows.push(vec![
                case.model.to_string(),
                case.label.to_string(),
                format!("ω{}", k + 1),
                format!("{t:.3}"),
                format!("{c:.4}"),
                format!("{:+.4}", c - t),
            ]);
        }
    }
    Ok(Section {
        title: "Natural frequencies (thesis §3.2)".into(),
        text: "Undamped natural frequencies from det(K − ω² M) = 0, read from each packaged FMU's \
               modal.omega[k] calculated parameters. The thesis prints three decimals; the half car's second case \
               is k_R = 10000 N·m/rad (the thesis text says 100000 N/m, its figures and frequencies belong to 10000)."
            .into(),
        tables: vec![Table {
            caption: "Natural frequencies, rad/s".into(),
            header: ["model", "case", "mode", "thesis", "computed", "difference"].map(String::from).to_vec(),
            rows,
        }],
        figures: Vec::new(),
    })
}

pub fn mean_square_section() -> Result<Section> {
    let mut rows = Vec::new();
    for (case, thesis) in THESIS_MEAN_SQUARES {
        let (model, _, parameters) = parameters(case)?;
        let beta = parameters[model.beta];
        for (r, t) in wheel_force_response(&model, &parameters, 1.0)?.iter().zip(thesis.iter()) {
            // The thesis' cases have no rigid-body mode.
            let (modal, exact) = (r.modal_diagonal.expect("bounded"), r.exact.expect("bounded"));
            rows.push(vec![
                case.model.to_string(),
                case.label.to_string(),
                r.coordinate.clone(),
                sci(*t, 5),
                sci(modal * beta, 5),
                sci(exact * beta, 5),
                format!("{:+.2}%", 100.0 * (modal / exact - 1.0)),
            ]);
        }
    }
    Ok(Section {
        title: "Mean squares under white-noise wheel forces (thesis §3.3)".into(),
        text: "White-noise forces of level S0 (two-sided, rad/s) on every wheel, uncorrelated, C = βK with β = 0.08 s. \
               Values are coefficients of S0/β. 'Modal-diagonal' is the thesis' method (off-diagonal terms of uᵀ S_F u \
               neglected), 'exact' the stationary covariance from the Lyapunov equation A P + P Aᵀ + B S0 Bᵀ = 0; their \
               difference is the thesis' approximation error. The thesis' quarter-car labels are swapped (misprint 5)."
            .into(),
        tables: vec![Table {
            caption: "Mean square, coefficient of S0/β".into(),
            header: ["model", "case", "coordinate", "thesis", "modal-diagonal", "exact", "approximation error"].map(String::from).to_vec(),
            rows,
        }],
        figures: Vec::new(),
    })
}
