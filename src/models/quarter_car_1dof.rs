//! Quarter car with one degree of freedom (thesis §2.2.1, eq. 2.4–2.5): the body on a
//! suspension that rests directly on the road.

use crate::model::{Coef, Coordinate, Element, ElementKind, ModelDef, Motion, Road};

pub const MODEL: ModelDef = ModelDef {
    name: "QuarterCar1DOF",
    description: "Quarter car, one degree of freedom: body bounce on a suspension resting on the road",
    source: "thesis §2.2.1, eq. 2.4–2.5",
    coordinates: &[Coordinate {
        body: "body",
        label: "body",
        motion: Motion::Bounce,
        inertia: "body.mass",
        inertia_default: 271.25,
    }],
    geometry: &[],
    roads: &[Road { name: "road", label: "car", track: 0, position: Coef::Const(0.0) }],
    elements: &[Element {
        name: "suspension",
        label: "suspension",
        kind: ElementKind::Suspension,
        geometry: &[(0, Coef::Const(1.0))],
        road: Some(0),
        stiffness: 10000.0,
    }],
};
