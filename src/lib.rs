//! MarineDiesel: a mean value engine model of the MAN B&W 6S60MC with crank-angle cylinders,
//! delivered as an FMI 2.0 co-simulation FMU.
//!
//! The physics (everything but `fmi`) knows nothing of FMI; `fmi` is a thin shell around
//! [`engine::Engine`].

pub mod cylinder;
pub mod engine;
pub mod fmi;
pub mod params;
pub mod snapshot;
pub mod surrogate;

pub use engine::{Engine, Inputs, Outputs};
pub use params::EngineParams;
