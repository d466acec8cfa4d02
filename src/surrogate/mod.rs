//! The neural-network surrogate of cylinder pressure (MODEL.md, "The neural network").
//!
//! A one-hidden-layer tanh network maps crank angle (and, for the product network, the
//! operating point) to cylinder pressure, trained by Levenberg-Marquardt on traces from a
//! [`dataset::PressureSource`]. [`network::Network::predict`] is allocation-free, for the step
//! path; [`format`] reads and writes the weights file.
//!
//! In the step path, with a network read once at start-up:
//!
//! ```
//! use marine_diesel::surrogate::{format, Network};
//! fn cylinder_pressure(net: &Network, phi: f64, fuel: f64, p_scav: f64, omega: f64) -> f64 {
//!     // inputs in the order the training source gave them (SyntheticSource and the
//!     // cylinder model: fuel per cycle kg, scavenge pressure Pa, speed rad/s)
//!     net.predict(&[phi, fuel, p_scav, omega])
//! }
//! let bytes = std::fs::read("target/surrogate/pressure.mdnn").unwrap_or_default();
//! if let Ok(net) = format::from_bytes(&bytes) {
//!     let p = cylinder_pressure(&net, 0.1, 0.055, 3.6e5, 11.0);
//!     assert!(p.is_finite());
//! }
//! ```

pub mod cylinder_source;
pub mod dataset;
pub mod experiment;
pub mod format;
pub mod metrics;
pub mod network;
pub mod rng;
pub mod runtime;
pub mod synthetic;
pub mod train;

pub use cylinder_source::CylinderSource;
pub use dataset::{FnSource, InputSet, PressureSource, Trace, TrainingSet};
pub use network::{AngleFeature, Encoding, Network, Target};
pub use runtime::{SurrogateCycle, SurrogatePressure};
pub use synthetic::SyntheticSource;
pub use train::{train, StopReason, TrainConfig, TrainReport};
