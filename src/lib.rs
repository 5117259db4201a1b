//! The ridefmu tool over the core (`ridefmu_core`, the models and analyses) and the FMU runtime
//! (`ridefmu_runtime`): [`package`] writes `.fmu` archives for every [`platform`] (with
//! [`macho`] edits for the Mac library) and their [`documentation`], [`ssp`] writes SSP systems
//! of them, and [`loader`] drives packaged FMUs for the tools.

pub mod documentation;
pub mod loader;
pub mod macho;
pub mod package;
pub mod platform;
pub mod ssp;
