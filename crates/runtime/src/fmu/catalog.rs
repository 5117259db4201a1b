//! The units this binary can serve, and how an FMU's resource file picks one.

use std::path::PathBuf;
use std::sync::{Arc, OnceLock};

use super::car::{self, Car};
use super::controller::{self, Controller};
use super::road::{self, Road};
use super::{AnyUnit, Role, Table};
use ridefmu_core::error::{Error, Result};
use ridefmu_core::model::Model;
use ridefmu_core::models;

/// An FMU's definition: its table and how to make running instances of it.
#[derive(Clone)]
pub struct Definition {
    pub table: Arc<Table>,
    kind: Kind,
    /// The FMU's unpacked resources folder, where a unit finds the files it is given.
    resources: Option<PathBuf>,
    /// Which variables depend on which, found once for both editions' descriptions (see
    /// [`super::structure::probe`]).
    pub(crate) found: Arc<OnceLock<Result<super::structure::Found>>>,
}

#[derive(Clone)]
enum Kind {
    Car(Arc<Model>),
    Road,
    Controller,
}

/// A resource file that names a unit instead of describing a car: `unit = "Road"`,
/// `unit = "SuspensionController"`.
#[derive(serde::Deserialize)]
#[serde(deny_unknown_fields)]
struct Named {
    unit: String,
}

impl Definition {
    /// The definition an FMU's resource file describes (`file` names it in messages): a car's
    /// model file, or a file that names another unit.
    pub fn from_resource(file: &str, text: &str) -> Result<Definition> {
        match toml::from_str::<Named>(text) {
            Ok(named) if named.unit == "Road" => Ok(Definition::road(text)),
            Ok(named) if named.unit == "SuspensionController" => Ok(Definition::controller(text)),
            Ok(named) => Err(Error::Invalid(format!(
                "{file}: unknown unit {:?} (this library serves Road, SuspensionController and car model files)",
                named.unit
            ))),
            Err(_) => {
                let model = models::parse(file, text)?;
                Ok(Definition::car(model, text))
            }
        }
    }

    fn car(model: Model, text: &str) -> Definition {
        let model = Arc::new(model);
        let table = Arc::new(car::table(&model, text.to_string()));
        Definition { table, kind: Kind::Car(model), resources: None, found: Arc::default() }
    }

    fn road(text: &str) -> Definition {
        Definition { table: Arc::new(road::table(text.to_string())), kind: Kind::Road, resources: None, found: Arc::default() }
    }

    fn controller(text: &str) -> Definition {
        Definition { table: Arc::new(controller::table(text.to_string())), kind: Kind::Controller, resources: None, found: Arc::default() }
    }

    /// The same definition, for an FMU unpacked with its resources in `folder`.
    pub fn with_resources(self, folder: PathBuf) -> Definition {
        Definition { resources: Some(folder), ..self }
    }

    /// Every unit shipped with ridefmu, in the order they are packaged: the cars, the road, the
    /// controller.
    pub fn shipped() -> Vec<Definition> {
        let cars = models::FILES
            .iter()
            .map(|(name, text)| Definition::from_resource(&format!("{name}.toml"), text).expect("the shipped model files are valid"));
        cars.chain([Definition::road(road::RESOURCE), Definition::controller(controller::RESOURCE)]).collect()
    }

    /// The shipped unit called `name`.
    pub fn find(name: &str) -> Option<Definition> {
        Definition::shipped().into_iter().find(|d| d.name() == name)
    }

    pub fn name(&self) -> &str {
        &self.table.name
    }

    /// The ride model behind the unit, if it is a car.
    pub fn model(&self) -> Option<&Arc<Model>> {
        match &self.kind {
            Kind::Car(model) => Some(model),
            Kind::Road | Kind::Controller => None,
        }
    }

    /// How to use a unit that is not a car, for its documentation page.
    pub fn usage(&self) -> Option<&'static str> {
        match &self.kind {
            Kind::Car(_) => None,
            Kind::Road => Some(road::USE),
            Kind::Controller => Some(controller::USE),
        }
    }

    /// A new running instance, at its defaults.
    pub fn instantiate(&self) -> AnyUnit {
        match &self.kind {
            Kind::Car(model) => Car::new(self.table.clone(), model.clone()).into(),
            Kind::Road => Road::new(self.table.clone(), self.resources.clone()).into(),
            Kind::Controller => Controller::new(self.table.clone()).into(),
        }
    }

    /// A new instance with the Integer values `integers`, then the Real values `reals`, set:
    /// [`Definition::instantiate`] and the sets, with a car's matrices formed once.
    pub fn instantiate_with(&self, integers: &[(Role, i32)], reals: &[(Role, f64)]) -> Result<AnyUnit> {
        match &self.kind {
            Kind::Car(model) if integers.is_empty() => Ok(Car::with(self.table.clone(), model.clone(), reals)?.into()),
            _ => {
                let mut unit = self.instantiate();
                if !integers.is_empty() {
                    unit.set_integers(integers)?;
                }
                unit.set_reals(reals)?;
                Ok(unit)
            }
        }
    }
}
