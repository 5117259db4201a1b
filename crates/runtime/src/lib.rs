//! The FMU shared library: [`fmu`] describes a unit as FMI sees it (the variable table, which
//! also writes the modelDescription, and the running units over `ridefmu_core`), and [`fmi2`]
//! and [`fmi3`] serve it through the FMI 2.0 and FMI 3.0 C APIs from one library.

mod ffi;
pub mod fmi2;
pub mod fmi3;
pub mod fmu;
mod instance;
