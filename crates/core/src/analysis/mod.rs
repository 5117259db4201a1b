//! The thesis' analyses and their extensions, computed from a model's state space: harmonic
//! steady states, the white-noise response (modal-diagonal and exact), and ride comfort on
//! ISO 8608 roads.

mod covariance;
pub mod equivalent;
pub mod harmonic;
mod inter_track;
pub mod optimize;
pub mod quadrature;
pub mod random;
mod resolvent;
pub mod ride;
pub mod sweep;
pub mod weighting;
