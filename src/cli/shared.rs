//! Argument groups several commands take: the model, the speed, the ride's road, and the
//! options of every analysis.

use std::path::PathBuf;

use crate::args::{self, Chosen};
use clap::Args;
use ridefmu_core::error::{Error, Result};
use ridefmu_core::road::Tracks;

use super::ride;

/// A shipped model by name or a model file, as a name or with `--model`.
#[derive(Args)]
pub struct ModelArgs {
    /// A shipped model's name or a model file.
    pub model: Option<String>,
    /// A model file to analyse instead of a shipped model.
    #[arg(long = "model", value_name = "FILE")]
    pub model_file: Option<PathBuf>,
}

impl ModelArgs {
    pub fn chosen(&self) -> Result<Chosen> {
        args::model(self.model.as_deref(), self.model_file.as_deref())
    }

    /// The model for `command`, which drives it over a road: one without roads is refused
    /// (every response would be 0).
    pub fn on_road(&self, command: &str) -> Result<Chosen> {
        let chosen = self.chosen()?;
        if chosen.model.roads.is_empty() {
            return Err(Error::Invalid(format!(
                "{command} drives the car over a road, and {} has no [[roads]] entry for a tire to rest on",
                chosen.model.name
            )));
        }
        Ok(chosen)
    }
}

/// The vehicle speed; a command gives it a default with
/// `#[command(mut_arg("speed", |a| a.default_value(...)))]` on its variant of `cli::Command`
/// (on the command's own `Args` it would come before the flattened group's arguments exist).
#[derive(Args)]
pub struct SpeedArg {
    /// Vehicle speed: 13.9 (m/s), 13.9m/s, 50km/h or 31mph.
    // A leading hyphen reaches the parser, which says why a speed is positive.
    #[arg(long, allow_hyphen_values = true)]
    pub speed: String,
}

impl SpeedArg {
    /// The speed in m/s.
    pub fn value(&self) -> Result<f64> {
        args::speed(&self.speed)
    }
}

/// Where the driver sits: `ride`, `sweep` and `optimize` add the point `driver` there.
#[derive(Args)]
pub struct SeatArg {
    /// The driver's position on the body, m ahead of and m left of the centre of gravity,
    /// where ISO 2631-1's comfort value is taken (as driver.a).
    #[arg(long, value_name = "X,Y", default_value = "0.4,0.35")]
    seat: String,
}

impl SeatArg {
    /// `model` with the driver's seat.
    pub fn on(&self, model: &ridefmu_core::model::Model) -> Result<ridefmu_core::model::Model> {
        let (x, y) = args::point("--seat", &self.seat)?;
        ridefmu_core::analysis::ride::with_driver(model, x, y)
    }
}

/// Options every analysis takes.
#[derive(Args)]
pub struct Common {
    /// Set a parameter, with the FMU's name (repeatable): --set rayleigh.beta=0.05
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Print machine-readable JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

impl Common {
    /// The model's physical parameters with `--set` applied; start values refused.
    pub fn parameters(&self, model: &std::sync::Arc<ridefmu_core::model::Model>) -> Result<Vec<f64>> {
        args::parameters(model, &args::assignments(model, &self.set)?, false)
    }
}

/// The road of `ride` and `sweep`.
#[derive(Args)]
pub struct RoadArgs {
    /// ISO 8608 road class, A to H.
    #[arg(long)]
    road_class: String,
    #[command(flatten)]
    speed: SpeedArg,
    /// Drive the HalfCar's left and right wheels over the same profile (--tracks identical).
    #[arg(long, conflicts_with = "tracks")]
    coherent: bool,
    /// How the left and right tracks relate: isotropic (two lines --track-width apart on an
    /// isotropic surface, as `simulate`'s road has them; the default), independent or
    /// identical.
    #[arg(long, value_parser = ["independent", "identical", "isotropic"])]
    tracks: Option<String>,
    /// Distance between isotropic tracks, m (default: the model's, from its
    /// roads' lateral positions, else 1.45).
    #[arg(long)]
    track_width: Option<f64>,
    /// The idealized road: white road velocity from 0 Hz to infinity (closed forms), instead of
    /// ISO 8608's band of 0.011 to 2.83 cycles/m at the speed.
    #[arg(long)]
    white: bool,
    /// Start the road spectrum at this temporal frequency in Hz (default: 0.011 cycles/m at the
    /// speed; 0 with --white).
    #[arg(long, value_name = "HZ")]
    min_frequency: Option<f64>,
    /// End the road spectrum at this temporal frequency in Hz (default: 2.83 cycles/m at the
    /// speed; infinity with --white).
    #[arg(long, value_name = "HZ")]
    max_frequency: Option<f64>,
}

impl RoadArgs {
    /// The road, on a car whose tracks are `car_track` apart where its model says.
    pub fn road(self, car_track: Option<f64>) -> Result<ride::Road> {
        for (name, f) in [("--min-frequency", self.min_frequency), ("--max-frequency", self.max_frequency)] {
            if let Some(f) = f {
                args::positive(name, f)?;
            }
        }
        if self.track_width.is_some() && (self.coherent || matches!(self.tracks.as_deref(), Some("independent" | "identical"))) {
            return Err(Error::Invalid("--track-width is the distance between isotropic tracks: leave it out, or drop --tracks".into()));
        }
        let tracks = match (self.coherent, self.tracks.as_deref()) {
            (true, _) | (_, Some("identical")) => Tracks::Identical,
            (_, Some("independent")) => Tracks::Independent,
            _ => Tracks::Isotropic {
                width: args::positive("--track-width", self.track_width.or(car_track).unwrap_or(ridefmu_core::road::DEFAULT_TRACK_WIDTH))?,
            },
        };
        let road = ride::Road::new(self.road_class, self.speed.value()?, tracks, self.white, self.min_frequency, self.max_frequency);
        if let (Some(lo), Some(hi)) = (road.min_frequency, road.max_frequency)
            && lo >= hi
        {
            return Err(Error::Invalid(format!(
                "the road spectrum's band {} to {} Hz is empty: --min-frequency must be below --max-frequency",
                ride::short(lo),
                ride::short(hi)
            )));
        }
        Ok(road)
    }
}
