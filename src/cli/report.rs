//! `ridefmu report`: the thesis' chapter 3 on one page — natural frequencies and harmonic
//! responses from the packaged FMUs, the §3.3 mean squares (modal-diagonal and exact),
//! transmissibilities, and ride on ISO 8608 roads. Everything is built in a temporary folder
//! that replaces the output folder only when complete.

use std::f64::consts::PI;
use std::fmt::Write;
use std::path::{Path, PathBuf};
use std::sync::Arc;

use ridefmu::documentation::escape;
use ridefmu::loader::{Fmu, Instance};
use ridefmu_core::analysis::harmonic::{Wheel, response};
use ridefmu_core::analysis::random::wheel_force_response;
use ridefmu_core::analysis::ride::{self, Rms};
use ridefmu_core::analysis::weighting::comfort;
use ridefmu_core::assembly::{Mechanics, Modes, StateSpace, geometry_vector};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::road::Tracks;

use super::args;
use super::harmonic::{self, Excitation};
use super::plot::{self, Series};
use super::sci;
use super::simulate;

const SPEED: f64 = 50.0 / 3.6;
const AMPLITUDE: f64 = 0.01;
/// The classes the report tabulates, A–E.
const FIVE_CLASSES: &[(char, f64)] = ride::ROAD_CLASSES.split_at(5).0;

/// A thesis case: model, description, parameter overrides.
struct Case {
    model: &'static str,
    label: &'static str,
    overrides: &'static [(&'static str, f64)],
}

const QUARTER: Case = Case { model: "QuarterCar2DOF", label: "defaults", overrides: &[] };
const BICYCLE_8000: Case = Case { model: "BicycleCar", label: "k2 = 8000 N/m", overrides: &[("rear.suspension.stiffness", 8000.0)] };
const BICYCLE_10000: Case = Case { model: "BicycleCar", label: "k2 = 10000 N/m", overrides: &[] };
const HALF_0: Case = Case { model: "HalfCar", label: "k_R = 0", overrides: &[] };
const HALF_10000: Case = Case { model: "HalfCar", label: "k_R = 10000 N.m/rad", overrides: &[("antiroll.stiffness", 10000.0)] };

/// The models of the thesis' chapter 3.
const THESIS_MODELS: [&str; 4] = ["QuarterCar1DOF", "QuarterCar2DOF", "BicycleCar", "HalfCar"];

/// Thesis §3.2 natural frequencies (rad/s), with k_R = 10000 N.m/rad (its misprint 3 fixed).
const THESIS_FREQUENCIES: [(&Case, &[f64]); 5] = [
    (&QUARTER, &[5.877, 63.264]),
    (&BICYCLE_8000, &[5.376, 5.829, 62.861, 63.264]),
    (&BICYCLE_10000, &[5.825, 5.976, 63.264, 63.265]),
    (&HALF_0, &[3.465, 5.879, 63.252, 63.264]),
    (&HALF_10000, &[4.917, 5.881, 63.252, 63.264]),
];

/// Thesis §3.3 mean squares as coefficients of S0/β (body, pitch/roll, wheel 1, wheel 2), with
/// its misprint 5 (swapped quarter-car labels) fixed.
const THESIS_MEAN_SQUARES: [(&Case, &[f64]); 5] = [
    (&QUARTER, &[2.26125e-11, 1.95756e-11]),
    (&BICYCLE_8000, &[1.11877e-11, 5.53626e-12, 1.95762e-11, 2.00560e-11]),
    (&BICYCLE_10000, &[1.13129e-11, 5.49204e-12, 1.95763e-11, 1.95742e-11]),
    (&HALF_0, &[1.13195e-11, 2.12666e-11, 1.95900e-11, 1.95890e-11]),
    (&HALF_10000, &[1.12579e-11, 5.30603e-12, 1.95551e-11, 1.95577e-11]),
];

/// The harmonic cases the thesis plots (figures 3.1–3.27).
const HARMONIC_CASES: [(&Case, f64, &str); 11] = [
    (&QUARTER, 6.0, "3.1"),
    (&QUARTER, 18.0, "3.2"),
    (&QUARTER, 14.85, "3.3"),
    (&BICYCLE_8000, 6.0, "3.4–3.6"),
    (&BICYCLE_10000, 6.0, "3.7–3.9"),
    (&BICYCLE_8000, 15.0, "3.10–3.12"),
    (&BICYCLE_10000, 15.0, "3.13–3.15"),
    (&HALF_0, 6.0, "3.16–3.18"),
    (&HALF_10000, 6.0, "3.19–3.21"),
    (&HALF_0, 15.0, "3.22–3.24"),
    (&HALF_10000, 15.0, "3.25–3.27"),
];

struct Table {
    caption: String,
    header: Vec<String>,
    rows: Vec<Vec<String>>,
}

impl Table {
    fn html(&self) -> String {
        let mut s = format!("<table>\n<caption>{}</caption>\n<tr>", escape(&self.caption));
        for h in &self.header {
            let _ = write!(s, "<th>{}</th>", escape(h));
        }
        s += "</tr>\n";
        for row in &self.rows {
            s += "<tr>";
            for cell in row {
                let _ = write!(s, "<td>{}</td>", escape(cell));
            }
            s += "</tr>\n";
        }
        s + "</table>\n"
    }

    fn markdown(&self) -> String {
        let mut s = format!("*{}*\n\n| {} |\n|{}\n", self.caption, self.header.join(" | "), "---|".repeat(self.header.len()));
        for row in &self.rows {
            let _ = writeln!(s, "| {} |", row.join(" | "));
        }
        s + "\n"
    }
}

struct Section {
    title: String,
    text: String,
    tables: Vec<Table>,
    /// File name under `figures/` and caption.
    figures: Vec<(String, String)>,
}

/// A case's model, its overrides as `--set` assignments, and its full parameter vector.
type CaseParameters = (Arc<Model>, Vec<(String, f64)>, Vec<f64>);

fn parameters(case: &Case) -> Result<CaseParameters> {
    let model = args::model(Some(case.model), None)?.model;
    let assignments: Vec<(String, f64)> = case.overrides.iter().map(|(n, v)| (n.to_string(), *v)).collect();
    let parameters = args::parameters(&model, &assignments, false)?;
    Ok((model, assignments, parameters))
}

fn fmu_path(fmu_dir: &Path, model: &str) -> Result<PathBuf> {
    let path = fmu_dir.join(format!("{model}.fmu"));
    if path.is_file() {
        Ok(path)
    } else {
        Err(Error::Invalid(format!("{} is missing: build the FMUs with `cargo run --release`", path.display())))
    }
}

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

fn frequencies_section(fmu_dir: &Path) -> Result<Section> {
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

fn mean_square_section() -> Result<Section> {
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

fn harmonic_section(fmu_dir: &Path, figures: &Path) -> Result<Section> {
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

fn transmissibility_section(figures: &Path) -> Result<Section> {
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

fn ride_section() -> Result<Section> {
    let mut tables = Vec::new();
    let max_frequency = ride::ISO_8608_BAND.1 * SPEED;
    let gds: Vec<f64> = FIVE_CLASSES.iter().map(|(_, gd)| *gd).collect();
    for name in THESIS_MODELS {
        let model = &models::load(name).expect("a shipped model");
        let parameters = model.defaults();
        let mut rows = Vec::new();
        let white = ride::metrics_by_class(model, &parameters, &gds, SPEED, Tracks::Independent, (None, None))?;
        let limited = ride::metrics_by_class(model, &parameters, &gds, SPEED, Tracks::Independent, (None, Some(max_frequency)))?;
        for (((class, _), white), limited) in FIVE_CLASSES.iter().zip(white).zip(limited) {
            let show = |r: Rms| r.value().map_or("unbounded".to_string(), |v| sci(v, 3));
            let body = white.iter().find(|m| m.name == "body.a").expect("every model has body.a");
            let wk = body.rms_wk.and_then(Rms::value);
            let mut row = vec![class.to_string(), show(body.rms), wk.map_or("-".into(), |v| sci(v, 3)), wk.map_or("-".into(), comfort)];
            for m in white.iter().filter(|m| m.name.ends_with("suspension.deflection")) {
                row.push(show(m.rms));
            }
            for m in limited.iter().filter(|m| m.name.ends_with("tire.force")) {
                row.push(show(m.rms));
                row.push(m.liftoff_probability.map_or("-".into(), |p| sci(p, 2)));
            }
            rows.push(row);
        }
        let mut header: Vec<String> = ["class", "body.a RMS (m/s²)", "Wk RMS (m/s²)", "ISO 2631 comfort"].map(String::from).to_vec();
        for o in model.outputs.iter().filter(|o| o.name.ends_with("suspension.deflection")) {
            header.push(format!("{} RMS (m)", o.name));
        }
        for o in model.outputs.iter().filter(|o| o.name.ends_with("tire.force")) {
            header.push(format!("{} RMS (N)*", o.name));
            header.push("P(lift-off)*".into());
        }
        let caption = format!(
            "{} at 50 km/h, thesis defaults: white road velocity, 0 Hz to infinity; * 0 to {} cycles/m ({max_frequency:.1} Hz)",
            model.name,
            ride::ISO_8608_BAND.1
        );
        tables.push(Table { caption, header, rows });
    }
    Ok(Section {
        title: "Ride on ISO 8608 roads".into(),
        text: format!(
            "ISO 8608 roads of classes A–E (waviness 2, so the road velocity is white) at 50 km/h, thesis parameters. \
             Wheels on one track see the same profile, the bicycle car's rear wheel delayed by the wheelbase; the half \
             car's left and right tracks are uncorrelated. Mean squares are frequency-domain integrals by adaptive \
             Gauss–Kronrod quadrature to a relative tolerance of {:e}. With rayleigh.beta = 0.08 s each tire carries a \
             damper of β k_t = 12 kN·s/m on the road, so under white road velocity the dynamic tire load has infinite \
             variance (as does the one-DOF car's body acceleration); columns marked * therefore use the road spectrum \
             up to ISO 8608's highest spatial frequency, {} cycles/m ({max_frequency:.1} Hz at 50 km/h). Mean squares are \
             proportional to Gd(n0): each model is computed once and scaled across classes.",
            ride::RELATIVE_TOLERANCE,
            ride::ISO_8608_BAND.1
        ),
        tables,
        figures: Vec::new(),
    })
}

/// The corners of a model: the points `<corner>.body` above coordinates `<corner>.wheel.z`, with
/// the point's geometry and the wheel's coordinate.
fn corners(model: &Model) -> Vec<(String, usize, usize)> {
    model
        .points
        .iter()
        .enumerate()
        .filter_map(|(p, point)| {
            let corner = point.name.strip_suffix(".body")?;
            let wheel = model.coordinates.iter().position(|c| c.body == format!("{corner}.wheel"))?;
            Some((corner.to_string(), p, wheel))
        })
        .collect()
}

/// The full car: modes drawn at its corners, transmissibilities, and ride on ISO 8608 roads
/// of classes A–E at 30–120 km/h at the driver's seat.
fn full_car_section(figures: &Path) -> Result<Section> {
    let model = Arc::new(models::load("FullCar").expect("a shipped model"));
    let parameters = model.defaults();
    let modes = Modes::new(&Mechanics::assemble(&model, &parameters));
    let corners = corners(&model);
    let short = |c: &str| c.split('.').map(|w| w[..1].to_uppercase()).collect::<String>();
    let mut mode_rows = Vec::new();
    let mut shapes = Vec::new();
    for k in 0..model.dof() {
        let u = modes.shapes.column(k);
        let body: Vec<f64> =
            corners.iter().map(|(_, p, _)| geometry_vector(&model, &model.points[*p].geometry, &parameters).dot(&u)).collect();
        let wheel: Vec<f64> = corners.iter().map(|(_, _, w)| u[*w]).collect();
        let dominant = (0..model.dof())
            .max_by(|&a, &b| {
                (u[a] * u[a] * modes_mass(&model, &parameters, a)).total_cmp(&(u[b] * u[b] * modes_mass(&model, &parameters, b)))
            })
            .expect("a coordinate");
        mode_rows.push(vec![
            format!("{}", k + 1),
            format!("{:.3}", modes.omega[k]),
            format!("{:.3}", modes.omega[k] / (2.0 * PI)),
            format!("{:.3}", modes.zeta[k]),
            model.states[dominant].0.clone(),
        ]);
        shapes.push(plot::CornerShape {
            title: format!("mode {}: {:.2} Hz", k + 1, modes.omega[k] / (2.0 * PI)),
            corners: corners.iter().map(|(c, _, _)| short(c)).collect(),
            body,
            wheel,
        });
    }
    let mut list = Vec::new();
    plot::corner_modes(&figures.join("fullcar-modes.svg"), "FullCar modes at the corners (FL, FR, RL, RR)", &shapes)?;
    list.push((
        "fullcar-modes.svg".to_string(),
        "Mode shapes at the four corners: the body point above each wheel and the wheel, each mode normalized to its largest displacement"
            .to_string(),
    ));

    let ss = StateSpace::new(&model, &parameters);
    let omegas: Vec<f64> = (0..=500).map(|k| 1.0 * 10f64.powf(k as f64 / 200.0)).collect();
    let picked =
        ["body.z", "body.pitch", "body.roll", "front.left.body.z", "rear.right.body.z", "front.left.wheel.z", "rear.right.wheel.z"];
    for (anti_phase, file, what) in
        [(false, "fullcar-transmissibility.svg", "tracks in phase"), (true, "fullcar-transmissibility-anti.svg", "right track opposite")]
    {
        let excitation = Excitation {
            wavelength: 1.0,
            speed: SPEED,
            amplitude: 1.0,
            duration: 1.0,
            step: 1.0,
            wheelbase_delay: true,
            anti_phase,
            hold: false,
        };
        let wheels = harmonic::wheels(&model, &parameters, &excitation);
        let responses = omegas.iter().map(|&w| response(&model, &ss, w, &wheels)).collect::<Result<Vec<_>>>()?;
        let series = picked
            .iter()
            .map(|name| {
                let o = model.output(name).expect("a FullCar output");
                Series { label: name.to_string(), points: omegas.iter().zip(&responses).map(|(w, g)| (*w, g[o].norm())).collect() }
            })
            .collect::<Vec<_>>();
        let title = format!("FullCar: |G(iω)| per unit road amplitude at 50 km/h, rear wheels delayed by the wheelbase, {what}");
        plot::transmissibility(&figures.join(file), &title, "ω (rad/s)", &series, &[])?;
        list.push((file.to_string(), title));
    }

    let with_driver = ride::with_driver(&model, 0.4, 0.35)?;
    let speeds: Vec<f64> = (3..=12).map(|k| 10.0 * k as f64).collect();
    let mut rows = Vec::new();
    let mut curves: Vec<Series> = FIVE_CLASSES.iter().map(|(c, _)| Series { label: format!("class {c}"), points: Vec::new() }).collect();
    for &kmh in &speeds {
        let v = kmh / 3.6;
        let band = ride::ISO_8608_BAND.1 * v;
        let gds: Vec<f64> = FIVE_CLASSES.iter().map(|(_, gd)| *gd).collect();
        let by_class = ride::metrics_by_class(&with_driver, &parameters, &gds, v, Tracks::Independent, (None, Some(band)))?;
        for (k, ((class, _), metrics)) in FIVE_CLASSES.iter().zip(&by_class).enumerate() {
            let value = |name: &str, weighted: bool| {
                let m = metrics.iter().find(|m| m.name == name).expect("a ride metric");
                if weighted { m.rms_wk.and_then(Rms::value) } else { m.rms.value() }.unwrap_or(f64::NAN)
            };
            let largest =
                |suffix: &str| metrics.iter().filter(|m| m.name.ends_with(suffix)).filter_map(|m| m.rms.value()).fold(0.0, f64::max);
            let driver = value(&format!("{}.a", ride::DRIVER), true);
            curves[k].points.push((kmh, driver));
            if [30.0, 50.0, 80.0, 120.0].contains(&kmh) {
                let liftoff = metrics.iter().filter_map(|m| m.liftoff_probability).fold(0.0, f64::max);
                rows.push(vec![
                    class.to_string(),
                    format!("{kmh:.0}"),
                    sci(driver, 3),
                    comfort(driver),
                    sci(value("body.a", false), 3),
                    sci(largest("suspension.deflection"), 3),
                    sci(largest("tire.force"), 3),
                    sci(liftoff, 2),
                ]);
            }
        }
    }
    plot::lines(
        &figures.join("fullcar-ride.svg"),
        "FullCar: Wk-weighted RMS acceleration at the driver's seat",
        "speed (km/h)",
        "driver.a Wk RMS (m/s²)",
        &curves,
    )?;
    list.push(("fullcar-ride.svg".to_string(), "Wk-weighted RMS vertical acceleration at the driver's position (0.4 m ahead, 0.35 m left of the centre of gravity) on ISO 8608 roads, classes A–E".to_string()));
    Ok(Section {
        title: "The full car".into(),
        text: format!(
            "Jazar's full car (7 DOF: body bounce, pitch and roll on four wheels, front anti-roll bar 10 kN·m/rad, physical \
             dampers 5 kN·s/m, no Rayleigh damping). Modes from K u = ω² M u; the figure draws each mode at the four corners. \
             Transmissibilities from a road under all four wheels at 50 km/h, the rear wheels {:.3} s behind the front. Ride on \
             ISO 8608 roads up to {} cycles/m, left and right tracks uncorrelated, the rear \
             wheels on the front ones' profile delayed by the wheelbase; the comfort value is ISO 2631-1's Wk-weighted RMS \
             vertical acceleration at the driver's position. Mean squares are proportional to Gd(n0), so each speed is \
             computed once and scaled across classes.",
            (1.4 + 1.47) / SPEED,
            ride::ISO_8608_BAND.1
        ),
        tables: vec![
            Table {
                caption: "FullCar modes at the defaults".into(),
                header: ["mode", "ω (rad/s)", "f (Hz)", "ζ", "dominant coordinate"].map(String::from).to_vec(),
                rows: mode_rows,
            },
            Table {
                caption: format!("FullCar ride on ISO 8608 roads, road spectrum 0 to {} cycles/m", ride::ISO_8608_BAND.1),
                header: [
                    "class",
                    "km/h",
                    "driver Wk RMS (m/s²)",
                    "ISO 2631 comfort",
                    "body.a RMS (m/s²)",
                    "largest suspension RMS (m)",
                    "largest tire load RMS (N)",
                    "largest P(lift-off)",
                ]
                .map(String::from)
                .to_vec(),
                rows,
            },
        ],
        figures: list,
    })
}

/// The kinetic-energy weight of coordinate `i`: its mass or inertia.
fn modes_mass(model: &Model, parameters: &[f64], i: usize) -> f64 {
    parameters[model.coordinates[i].inertia]
}

/// The road unit's default band of spatial frequencies, cycles/m (ISO 8608's), and its sample spacing, m.
pub const ROAD_BAND: (f64, f64) = ride::ISO_8608_BAND;
const ROAD_SPACING: f64 = 0.01;

/// A road run of `model` for the report: the packaged FMUs through `ridefmu simulate`'s master.
fn road_run(
    fmu_dir: &Path,
    model: &Arc<Model>,
    road: &str,
    duration: f64,
    settle: f64,
    sets: &[&str],
    outputs: &[&str],
) -> Result<simulate::Run> {
    let options = simulate::Options {
        road: road.into(),
        speed: SPEED,
        duration,
        step: None,
        settle,
        sets: sets.iter().map(|s| s.to_string()).collect(),
        out: None,
        plot: None,
        outputs: outputs.iter().map(|s| s.to_string()).collect(),
        fmu_dir: fmu_dir.to_path_buf(),
        car_fmu: None,
        json: false,
        controller: None,
    };
    let run = simulate::execute(model, &options)?;
    // A run cut short by Ctrl-C would put a shorter run's statistics in the report.
    if run.stopped {
        return Err(Error::Invalid("interrupted: the report is not written".into()));
    }
    Ok(run)
}

/// Time histories on a class C road and a bump, and long runs on the class C road against the
/// frequency-domain ride values for the same band, track coherence and wheelbase delay.
fn road_section(fmu_dir: &Path, figures: &Path) -> Result<Section> {
    let bicycle = args::model(Some("BicycleCar"), None)?.model;
    let mut list = Vec::new();
    for (road, duration, outputs, caption) in [
        ("iso8608:C", 10.0, ["front.left.z", "rear.left.z", "body.a", "front.tire.force"], "on an ISO 8608 class C road"),
        ("bump", 3.0, ["front.left.z", "rear.left.z", "body.a", "body.pitch"], "over a half-sine bump 80 mm high, 0.5 m long"),
    ] {
        let run = road_run(fmu_dir, &bicycle, road, duration, 0.0, &[], &outputs)?;
        let file = format!("road-{}.svg", road.replace(':', "-"));
        let title = format!("BicycleCar {caption} at 50 km/h");
        plot::time_histories(&figures.join(&file), &title, &run.panels())?;
        list.push((file, format!("{title}: the Road and BicycleCar FMUs co-simulated by ridefmu simulate")));
    }
    let (settle, duration) = (30.0, 2400.0);
    let (f_min, f_max) = (SPEED * ride::ISO_8608_BAND.0, SPEED * ride::ISO_8608_BAND.1);
    let tracks = Tracks::Isotropic { width: 1.45 };
    // The interpolation between road samples moves a mean square by at most β = (π n Δs)² at
    // the band's top; the Wk filter's interpolation of body.a samples once more.
    let beta = (PI * ride::ISO_8608_BAND.1 * ROAD_SPACING).powi(2);
    let mut rows = Vec::new();
    for model in models::all() {
        let model = Arc::new(model);
        let parameters = model.defaults();
        let run = road_run(fmu_dir, &model, "iso8608:C", duration + settle, settle, &["iso8608.length=40000"], &[])?;
        let summary = run.summary();
        let ride = ride::Ride::new(&model, &parameters, ride::ROAD_CLASSES[2].1, SPEED, tracks, (Some(f_min), Some(f_max)))?;
        for (o, output) in model.outputs.iter().enumerate() {
            let name = output.name.as_str();
            if !(name == "body.a" || name.ends_with("suspension.deflection") || name.ends_with("tire.force")) {
                continue;
            }
            for weighted in [false, true].into_iter().filter(|w| !w || name == "body.a") {
                let key = if weighted { "rms_wk" } else { "rms" };
                let time_rms = summary[name][key].as_f64().unwrap_or(f64::NAN);
                let frequency_rms = ride.rms(o, weighted).value().unwrap_or(f64::NAN);
                // Standard error of a mean square over T: sqrt(∫ G² df / T), one-sided G.
                let grid: Vec<f64> = (0..=20_000).map(|k| f_min + (f_max - f_min) * k as f64 / 20_000.0).collect();
                let squares: Vec<f64> = grid.iter().map(|&f| ride.psd(o, f, weighted).powi(2)).collect();
                let integral = squares.windows(2).map(|w| 0.5 * (w[0] + w[1])).sum::<f64>() * (grid[1] - grid[0]);
                let relative_se = 0.5 * (integral / duration).sqrt() / frequency_rms.powi(2);
                let bound = 0.5 * if weighted { 2.0 } else { 1.0 } * beta + 4.5 * relative_se;
                rows.push(vec![
                    model.name.clone(),
                    if weighted { format!("{name} (Wk)") } else { name.to_string() },
                    sci(time_rms, 4),
                    sci(frequency_rms, 4),
                    format!("{:+.2}%", 100.0 * (time_rms / frequency_rms - 1.0)),
                    format!("{:.2}%", 100.0 * relative_se),
                    format!("{:.2}%", 100.0 * bound),
                ]);
            }
        }
    }
    Ok(Section {
        title: "Time and frequency domain on the road".into(),
        text: format!(
            "Each car on the Road FMU's ISO 8608 class C road (isotropic-surface tracks 1.45 m apart, the bicycle car's \
             rear axle a wheelbase behind), co-simulated at 50 km/h in steps of one road sample ({ROAD_SPACING} m), so \
             that each coupled step is exact; {duration} s after {settle} s of settling. Beside it the frequency-domain \
             RMS of ridefmu ride for the same band, {f_min:.3} to {f_max:.2} Hz (the ISO band {} to {} cycles/m at \
             50 km/h), the same coherence and delay. The standard error of a run's RMS follows from the output's \
             spectrum, sqrt(∫G² df / T) / (2σ²) relative; the bound is 4.5 of them plus the linear interpolation's \
             effect (π n_max Δs)² / 2, twice that for Wk.",
            ride::ISO_8608_BAND.0,
            ride::ISO_8608_BAND.1
        ),
        tables: vec![Table {
            caption: "RMS on a class C road, 50 km/h: time domain against frequency domain".into(),
            header: ["model", "output", "time domain", "frequency domain", "difference", "standard error", "bound"]
                .map(String::from)
                .to_vec(),
            rows,
        }],
        figures: list,
    })
}

fn html(sections: &[Section]) -> String {
    let mut s = String::from(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>Random vibration of a road vehicle — reproduced</title>
<style>
body { font-family: system-ui, sans-serif; max-width: 70em; margin: 2em auto; padding: 0 1em; line-height: 1.45; color: #222; }
table { border-collapse: collapse; margin: 0.8em 0 1.8em; font-size: 0.92em; }
caption { text-align: left; font-weight: 600; padding-bottom: 0.3em; }
th, td { border: 1px solid #ccc; padding: 0.25em 0.6em; text-align: right; }
th { background: #f0f0f0; }
td:first-child, th:first-child { text-align: left; }
figure { margin: 1em 0 2em; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: 0.9em; color: #555; }
</style></head><body>
<h1>Random vibration of a road vehicle — chapter 3 reproduced</h1>
<p>Generated by ridefmu from the packaged FMUs and the models' state space.</p>
"#,
    );
    for section in sections {
        let _ = write!(s, "<h2>{}</h2>\n<p>{}</p>\n", escape(&section.title), escape(&section.text));
        for t in &section.tables {
            s += &t.html();
        }
        for (file, caption) in &section.figures {
            let _ = writeln!(
                s,
                "<figure><img src=\"figures/{file}\" alt=\"{}\"><figcaption>{}</figcaption></figure>",
                escape(caption),
                escape(caption)
            );
        }
    }
    s + "</body></html>\n"
}

fn markdown(sections: &[Section]) -> String {
    let mut s = String::from("# Random vibration of a road vehicle — chapter 3 reproduced\n\n");
    for section in sections {
        let _ = write!(s, "## {}\n\n{}\n\n", section.title, section.text);
        for t in &section.tables {
            s += &t.markdown();
        }
        for (file, caption) in &section.figures {
            let _ = write!(s, "![{caption}](figures/{file})\n\n");
        }
    }
    s
}

/// Writes one file through a temporary name, so a failure leaves no partial file.
pub fn write_atomically(path: &Path, write: impl FnOnce(&Path) -> Result<()>) -> Result<()> {
    let partial = path.with_extension("partial.svg");
    write(&partial).and_then(|()| std::fs::rename(&partial, path).map_err(|e| Error::io(path, e))).inspect_err(|_| {
        let _ = std::fs::remove_file(&partial);
    })
}

pub fn build(out: &Path, fmu_dir: &Path) -> Result<()> {
    let parent = out.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(Path::new("."));
    let name = out.file_name().ok_or_else(|| Error::Invalid(format!("{} is not a folder name", out.display())))?.to_string_lossy();
    let staging = parent.join(format!(".{name}.partial-{}", std::process::id()));
    let built = (|| {
        let figures = staging.join("figures");
        std::fs::create_dir_all(&figures).map_err(|e| Error::io(&figures, e))?;
        let sections = vec![
            frequencies_section(fmu_dir)?,
            mean_square_section()?,
            harmonic_section(fmu_dir, &figures)?,
            transmissibility_section(&figures)?,
            ride_section()?,
            full_car_section(&figures)?,
            road_section(fmu_dir, &figures)?,
        ];
        let write = |file: &str, text: String| std::fs::write(staging.join(file), text).map_err(|e| Error::io(file, e));
        write("index.html", html(&sections))?;
        write("report.md", markdown(&sections))?;
        if out.exists() {
            std::fs::remove_dir_all(out).map_err(|e| Error::io(out, e))?;
        }
        std::fs::rename(&staging, out).map_err(|e| Error::io(out, e))
    })();
    if built.is_err() {
        let _ = std::fs::remove_dir_all(&staging);
    }
    built?;
    println!("{}", out.join("index.html").display());
    Ok(())
}
