//! The neural-network surrogate of cylinder pressure (MODEL.md, "The neural network").
//!
//! A one-hidden-layer tanh network maps crank angle (and, for the product network, the
//! operating point) to cylinder pressure, trained by Levenberg-Marquardt on traces from a
//! [`dataset::PressureSource`]. [`network::Network::predict`] is allocation-free, for the step
//! path; [`format`] reads and writes the weights file.

pub mod dataset;
pub mod experiment;
pub mod format;
pub mod metrics;
pub mod network;
pub mod rng;
pub mod synthetic;
pub mod train;

pub use dataset::{InputSet, PressureSource, Trace, TrainingSet};
pub use network::{AngleFeature, Encoding, Network, Target};
pub use synthetic::SyntheticSource;
pub use train::{train, StopReason, TrainConfig, TrainReport};
