//! The shipped ride models: model files like any user's, embedded in the binary.

use crate::error::Result;
use crate::model::{Model, file};

/// Every shipped model file as `(name, text)`: the thesis' models in its order, then the full car.
pub const FILES: [(&str, &str); 5] = [
    ("QuarterCar1DOF", include_str!("QuarterCar1DOF.toml")),
    ("QuarterCar2DOF", include_str!("QuarterCar2DOF.toml")),
    ("BicycleCar", include_str!("BicycleCar.toml")),
    ("HalfCar", include_str!("HalfCar.toml")),
    ("FullCar", include_str!("FullCar.toml")),
];

/// The text of a shipped model file.
pub fn text(name: &str) -> Option<&'static str> {
    FILES.iter().find(|(n, _)| *n == name).map(|(_, t)| *t)
}

/// A shipped model, read from its embedded file.
pub fn load(name: &str) -> Option<Model> {
    text(name).map(|t| parse_shipped(name, t))
}

/// Every shipped model.
pub fn all() -> Vec<Model> {
    FILES.iter().map(|(name, text)| parse_shipped(name, text)).collect()
}

fn parse_shipped(name: &str, text: &str) -> Model {
    parse(&format!("{name}.toml"), text).unwrap_or_else(|e| panic!("the shipped model file {name}.toml is invalid: {e}"))
}

pub fn parse(file_name: &str, text: &str) -> Result<Model> {
    Ok(file::parse(file_name, text)?.model)
}
