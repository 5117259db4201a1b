//! The ridefmu tool over the core (`ridefmu_core`, the models and analyses) and the FMU runtime
//! (`ridefmu_runtime`): [`package`] writes `.fmu` archives for every [`platform`] (with
//! [`macho`] edits for the Mac library) and their [`documentation`], [`ssp`] writes SSP systems
//! of them, [`loader`] drives packaged FMUs and [`master`] co-simulates them (road, car and
//! controllers); [`args`] reads the values users type and [`output`] writes results.

pub mod args;
pub mod cli;
pub mod documentation;
pub mod loader;
pub mod macho;
pub mod master;
pub mod output;
pub mod package;
pub mod platform;
pub mod shipped;
pub mod ssp;
