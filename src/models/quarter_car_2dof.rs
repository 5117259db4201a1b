//! Quarter car with two degrees of freedom (thesis §2.2.2, eq. 2.6–2.12): body and wheel,
//! suspension between them, tire between wheel and road.

use crate::model::{Coef, Coordinate, Element, ElementKind, ModelDef, Motion, Road};

pub const MODEL: ModelDef = ModelDef {
    name: "QuarterCar2DOF",
    description: "Quarter car, two degrees of freedom: body and wheel bounce",
    source: "thesis §2.2.2, eq. 2.6–2.12",
    coordinates: &[
        Coordinate {
            body: "body",
            label: "body",
            motion: Motion::Bounce,
            inertia: "body.mass",
            inertia_default: 271.25,
        },
        Coordinate {
            body: "wheel",
            label: "wheel",
            motion: Motion::Bounce,
            inertia: "wheel.mass",
            inertia_default: 40.0,
        },
    ],
    geometry: &[],
    roads: &[Road { name: "road", label: "wheel", track: 0, position: Coef::Const(0.0) }],
    elements: &[
        Element {
            name: "suspension",
            label: "suspension",
            kind: ElementKind::Suspension,
            geometry: &[(0, Coef::Const(1.0)), (1, Coef::Const(-1.0))],
            road: None,
            stiffness: 10000.0,
        },
        Element {
            name: "tire",
            label: "tire",
            kind: ElementKind::Tire,
            geometry: &[(1, Coef::Const(1.0))],
            road: Some(0),
            stiffness: 150000.0,
        },
    ],
};
