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

/// The model file of a chain of `n` masses: a body and `n − 1` more below it, a suspension
/// between each pair, the last on a tire over one road. A large model, of any size, for tests
/// and benchmarks (`n ≥ 2`).
pub fn chain(n: usize) -> String {
    let mut text = format!("name = \"Chain{n}\"\n");
    for i in 0..n {
        let body = if i == 0 { "body".to_string() } else { format!("m{i}") };
        text += &format!(
            "[[coordinates]]\nbody = \"{body}\"\nmotion = \"bounce\"\ninertia = {{ name = \"{body}.mass\", default = {} }}\n",
            40 + i % 7
        );
    }
    text += &format!("[[roads]]\nname = \"road\"\nlabel = \"m{}\"\n", n - 1);
    for i in 0..n - 1 {
        let upper = if i == 0 { "body".to_string() } else { format!("m{i}") };
        text += &format!(
            "[[elements]]\nname = \"s{i}\"\nkind = \"suspension\"\ngeometry = {{ \"{upper}.z\" = 1, \"m{}.z\" = -1 }}\nstiffness = {}\ndamping = {}\n",
            i + 1,
            20000 + 500 * i,
            800 + 40 * i
        );
    }
    text += &format!(
        "[[elements]]\nname = \"tire\"\nkind = \"tire\"\ngeometry = {{ \"m{}.z\" = 1 }}\nroad = \"road\"\nstiffness = 150000\n",
        n - 1
    );
    text
}
