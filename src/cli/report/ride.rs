//! Ride of the thesis' models on ISO 8608 roads, frequency domain.

use crate::output::sci;
use ridefmu_core::analysis::ride::{self, Rms};
use ridefmu_core::analysis::weighting::comfort;
use ridefmu_core::error::Result;
use ridefmu_core::models;
use ridefmu_core::road::Tracks;

use super::{FIVE_CLASSES, SPEED, Section, THESIS_MODELS, Table};

pub fn ride_section() -> Result<Section> {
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
