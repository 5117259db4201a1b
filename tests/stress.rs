//! A step the exponential cannot be computed for in double precision is refused with a message
//! and changes nothing; the next representable step goes on as usual.

use std::sync::Arc;

use ridefmu_core::models;
use ridefmu_core::simulator::Simulator;

#[test]
fn an_overflowing_step_is_refused_and_changes_nothing() {
    let model = Arc::new(models::load("QuarterCar2DOF").unwrap());
    let mut sim = Simulator::new(model.clone());
    sim.set_parameters(&[(model.parameter("tire.stiffness").unwrap(), 1e9)]).unwrap();
    sim.set_start(0, 0.05).unwrap();
    let before = sim.snapshot();
    // The wheel's rate k_t / m is 2.5e7: e^{A h} needs about 1000 squarings and overflows.
    let why = sim.step(1e300).unwrap_err().to_string();
    assert!(why.contains("1e300 s"), "{why}");
    assert_eq!(sim.snapshot(), before);
    sim.step(1e-3).unwrap();
    assert!(sim.state()[0] != 0.05 && sim.time() == 1e-3);
}
