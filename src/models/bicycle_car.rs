//! Bicycle car (pitch plane, thesis §2.2.3, matrices 2.18–2.20): body bounce and pitch on a
//! front and a rear axle. The body point above the front axle is `z - a1·θ`, above the rear
//! axle `z + a2·θ`.

use crate::model::{Coef, Coordinate, Element, ElementKind, ModelDef, Motion, Road, ParamDef};
use crate::units::Unit;

pub const MODEL: ModelDef = ModelDef {
    name: "BicycleCar",
    description: "Bicycle car: body bounce and pitch on front and rear wheels",
    source: "thesis §2.2.3, matrices 2.18–2.20",
    coordinates: &[
        Coordinate {
            body: "body",
            label: "body",
            motion: Motion::Bounce,
            inertia: "body.mass",
            inertia_default: 542.5,
        },
        Coordinate {
            body: "body",
            label: "body",
            motion: Motion::Pitch,
            inertia: "body.pitchInertia",
            inertia_default: 1100.0,
        },
        Coordinate {
            body: "front.wheel",
            label: "front wheel",
            motion: Motion::Bounce,
            inertia: "front.wheel.mass",
            inertia_default: 40.0,
        },
        Coordinate {
            body: "rear.wheel",
            label: "rear wheel",
            motion: Motion::Bounce,
            inertia: "rear.wheel.mass",
            inertia_default: 40.0,
        },
    ],
    geometry: &[
        ParamDef {
            name: "front.distance",
            unit: Unit::M,
            default: 1.4,
            description: "Distance a1 from the centre of gravity to the front axle",
        },
        ParamDef {
            name: "rear.distance",
            unit: Unit::M,
            default: 1.47,
            description: "Distance a2 from the centre of gravity to the rear axle",
        },
    ],
    roads: &[
        Road { name: "front.road", label: "front wheel", track: 0, position: Coef::Scaled(1.0, "front.distance") },
        Road { name: "rear.road", label: "rear wheel", track: 0, position: Coef::Scaled(-1.0, "rear.distance") },
    ],
    elements: &[
        Element {
            name: "front.suspension",
            label: "front suspension",
            kind: ElementKind::Suspension,
            geometry: &[
                (0, Coef::Const(1.0)),
                (1, Coef::Scaled(-1.0, "front.distance")),
                (2, Coef::Const(-1.0)),
            ],
            road: None,
            stiffness: 10000.0,
        },
        Element {
            name: "rear.suspension",
            label: "rear suspension",
            kind: ElementKind::Suspension,
            geometry: &[
                (0, Coef::Const(1.0)),
                (1, Coef::Scaled(1.0, "rear.distance")),
                (3, Coef::Const(-1.0)),
            ],
            road: None,
            stiffness: 10000.0,
        },
        Element {
            name: "front.tire",
            label: "front tire",
            kind: ElementKind::Tire,
            geometry: &[(2, Coef::Const(1.0))],
            road: Some(0),
            stiffness: 150000.0,
        },
        Element {
            name: "rear.tire",
            label: "rear tire",
            kind: ElementKind::Tire,
            geometry: &[(3, Coef::Const(1.0))],
            road: Some(1),
            stiffness: 150000.0,
        },
    ],
};
