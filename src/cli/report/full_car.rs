//! The full car: modes at its corners, transmissibilities, and ride at the driver's seat.

use std::f64::consts::PI;
use std::path::Path;
use std::sync::Arc;

use crate::output::sci;
use ridefmu_core::analysis::harmonic::response;
use ridefmu_core::analysis::ride::{self, Rms};
use ridefmu_core::analysis::weighting::comfort;
use ridefmu_core::assembly::{Mechanics, Modes, StateSpace, geometry_vector};
use ridefmu_core::error::Result;
use ridefmu_core::model::Model;
use ridefmu_core::models;
use ridefmu_core::road::Tracks;

use super::super::harmonic::{self, Excitation};
use super::super::plot::{self, Series};
use super::{FIVE_CLASSES, Figure, Rows, SPEED, Section, Table};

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
pub fn full_car_section(figures: &Path) -> Result<Section> {
    let model = Arc::new(models::load("FullCar").expect("a shipped model"));
    let parameters = model.defaults();
    let (mode_rows, modes_figure) = modes(&model, &parameters, figures)?;
    let mut list = vec![modes_figure];
    list.extend(transmissibilities(&model, &parameters, figures)?);
    let (rows, ride_figure) = ride_on_roads(&model, &parameters, figures)?;
    list.push(ride_figure);
    Ok(Section {
        title: "The full car".into(),
        text: format!(
            "Jazar's full car (7 DOF: body bounce, pitch and roll on four wheels, front anti-roll bar 10 kN·m/rad, physical \
             dampers 5 kN·s/m, no Rayleigh damping). Modes from K u = ω² M u; the figure draws each mode at the four corners. \
             Transmissibilities from a road under all four wheels at 50 km/h, the rear wheels {:.3} s behind the front. Ride on \
             ISO 8608 roads up to {} cycles/m, left and right tracks the car's track width apart on an isotropic surface, the rear \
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

/// A table row per mode and a figure of the modes drawn at the corners.
fn modes(model: &Model, parameters: &[f64], figures: &Path) -> Result<(Rows, Figure)> {
    let modes = Modes::new(&Mechanics::assemble(model, parameters));
    let corners = corners(model);
    let short = |c: &str| c.split('.').map(|w| w[..1].to_uppercase()).collect::<String>();
    let mut mode_rows = Vec::new();
    let mut shapes = Vec::new();
    for k in 0..model.dof() {
        let u = modes.shapes.column(k);
        let body: Vec<f64> =
            corners.iter().map(|(_, p, _)| geometry_vector(model, &model.points[*p].geometry, parameters).dot(&u)).collect();
        let wheel: Vec<f64> = corners.iter().map(|(_, _, w)| u[*w]).collect();
        let dominant = (0..model.dof())
            .max_by(|&a, &b| (u[a] * u[a] * modes_mass(model, parameters, a)).total_cmp(&(u[b] * u[b] * modes_mass(model, parameters, b))))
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
    plot::corner_modes(&figures.join("fullcar-modes.svg"), "FullCar modes at the corners (FL, FR, RL, RR)", &shapes)?;
    let figure = (
        "fullcar-modes.svg".to_string(),
        "Mode shapes at the four corners: the body point above each wheel and the wheel, each mode normalized to its largest displacement"
            .to_string(),
    );
    Ok((mode_rows, figure))
}

/// |G(iω)| of the body and wheels from a road under all four wheels, tracks in phase and opposite.
fn transmissibilities(model: &Model, parameters: &[f64], figures: &Path) -> Result<Vec<Figure>> {
    let mut list = Vec::new();
    let ss = StateSpace::new(model, parameters);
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
        let wheels = harmonic::wheels(model, parameters, &excitation);
        let responses = omegas.iter().map(|&w| response(model, &ss, w, &wheels)).collect::<Result<Vec<_>>>()?;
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

    Ok(list)
}

/// Ride at the driver's seat on ISO 8608 roads of classes A–E at 30–120 km/h: table rows and a figure.
fn ride_on_roads(model: &Model, parameters: &[f64], figures: &Path) -> Result<(Rows, Figure)> {
    let with_driver = ride::with_driver(model, 0.4, 0.35)?;
    let speeds: Vec<f64> = (3..=12).map(|k| 10.0 * k as f64).collect();
    let mut rows = Vec::new();
    let mut curves: Vec<Series> = FIVE_CLASSES.iter().map(|(c, _)| Series { label: format!("class {c}"), points: Vec::new() }).collect();
    for &kmh in &speeds {
        let v = kmh / 3.6;
        let band = ride::ISO_8608_BAND.1 * v;
        let gds: Vec<f64> = FIVE_CLASSES.iter().map(|(_, gd)| *gd).collect();
        let tracks = Tracks::Isotropic { width: model.track_width(parameters).unwrap_or(ridefmu_core::road::DEFAULT_TRACK_WIDTH) };
        let by_class = ride::metrics_by_class(&with_driver, parameters, &gds, v, tracks, (None, Some(band)))?;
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
    let figure = ("fullcar-ride.svg".to_string(), "Wk-weighted RMS vertical acceleration at the driver's position (0.4 m ahead, 0.35 m left of the centre of gravity) on ISO 8608 roads, classes A–E".to_string());
    Ok((rows, figure))
}

/// The kinetic-energy weight of coordinate `i`: its mass or inertia.
fn modes_mass(model: &Model, parameters: &[f64], i: usize) -> f64 {
    parameters[model.coordinates[i].inertia]
}
