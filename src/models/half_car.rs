//! Half car (roll plane, thesis §2.2.4, matrices 2.27–2.29): body bounce and roll on a left and
//! a right wheel, with an anti-roll bar on the roll angle. The body point above the left wheel
//! is `z + b1·φ`, above the right wheel `z - b2·φ`.

use crate::model::{Coef, Coordinate, Element, ElementKind, ModelDef, Motion, Road, ParamDef};
use crate::units::Unit;

pub const MODEL: ModelDef = ModelDef {
    name: "HalfCar",
    description: "Half car: body bounce and roll on left and right wheels, with anti-roll bar",
    source: "thesis §2.2.4, matrices 2.27–2.29",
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
            motion: Motion::Roll,
            inertia: "body.rollInertia",
            inertia_default: 820.0,
        },
        Coordinate {
            body: "left.wheel",
            label: "left wheel",
            motion: Motion::Bounce,
            inertia: "left.wheel.mass",
            inertia_default: 40.0,
        },
        Coordinate {
            body: "right.wheel",
            label: "right wheel",
            motion: Motion::Bounce,
            inertia: "right.wheel.mass",
            inertia_default: 40.0,
        },
    ],
    geometry: &[
        ParamDef {
            name: "left.distance",
            unit: Unit::M,
            default: 0.7,
            description: "Lateral distance b1 from the centre of gravity to the left wheel",
        },
        ParamDef {
            name: "right.distance",
            unit: Unit::M,
            default: 0.75,
            description: "Lateral distance b2 from the centre of gravity to the right wheel",
        },
    ],
    roads: &[
        Road { name: "left.road", label: "left wheel", track: 0, position: Coef::Const(0.0) },
        Road { name: "right.road", label: "right wheel", track: 1, position: Coef::Const(0.0) },
    ],
    elements: &[
        Element {
            name: "left.suspension",
            label: "left suspension",
            kind: ElementKind::Suspension,
            geometry: &[
                (0, Coef::Const(1.0)),
                (1, Coef::Scaled(1.0, "left.distance")),
                (2, Coef::Const(-1.0)),
            ],
            road: None,
            stiffness: 10000.0,
        },
        Element {
            name: "right.suspension",
            label: "right suspension",
            kind: ElementKind::Suspension,
            geometry: &[
                (0, Coef::Const(1.0)),
                (1, Coef::Scaled(-1.0, "right.distance")),
                (3, Coef::Const(-1.0)),
            ],
            road: None,
            stiffness: 10000.0,
        },
        Element {
            name: "left.tire",
            label: "left tire",
            kind: ElementKind::Tire,
            geometry: &[(2, Coef::Const(1.0))],
            road: Some(0),
            stiffness: 150000.0,
        },
        Element {
            name: "right.tire",
            label: "right tire",
            kind: ElementKind::Tire,
            geometry: &[(3, Coef::Const(1.0))],
            road: Some(1),
            stiffness: 150000.0,
        },
        Element {
            name: "antiroll",
            label: "anti-roll bar",
            kind: ElementKind::AntiRollBar,
            geometry: &[(1, Coef::Const(1.0))],
            road: None,
            stiffness: 0.0,
        },
    ],
};
