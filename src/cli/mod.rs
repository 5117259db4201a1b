//! The command-line tools on top of the library.

pub mod args;
pub mod harmonic;
pub mod modes;
pub mod plot;
pub mod random;
pub mod report;
pub mod ride;
