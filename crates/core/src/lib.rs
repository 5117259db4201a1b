//! Road-vehicle ride models and the thesis' analyses, with nothing of FMI: a model is data
//! ([`model`], read from model files; the shipped ones in [`models`]), [`assembly`] assembles its
//! matrices, [`engine`] discretizes exactly, [`piecewise`] steps nonlinear models exactly across their
//! breakpoints, [`simulator`] runs it and [`analysis`] holds the
//! thesis' analyses; [`road`] holds the road profiles a car drives over and [`control`] the
//! suspension control laws.

pub mod analysis;
pub mod assembly;
pub mod control;
pub mod engine;
pub mod error;
pub mod model;
pub mod models;
pub mod piecewise;
pub mod road;
pub mod si;
pub mod simulator;

pub use error::{Error, Result};
