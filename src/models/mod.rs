//! The shipped ride models, one short data file each.

mod bicycle_car;
mod half_car;
mod quarter_car_1dof;
mod quarter_car_2dof;

use crate::model::ModelDef;

/// Every shipped model, in the order the thesis introduces them.
pub const ALL: [&ModelDef; 4] = [
    &quarter_car_1dof::MODEL,
    &quarter_car_2dof::MODEL,
    &bicycle_car::MODEL,
    &half_car::MODEL,
];
