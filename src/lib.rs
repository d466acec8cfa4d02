//! MarineDiesel: a mean value engine model of the MAN B&W 6S60MC with crank-angle cylinders,
//! delivered as an FMI 2.0 co-simulation FMU.
//!
//! The physics (everything but `fmi`) knows nothing of FMI; `fmi` is a thin shell around
//! [`engine::Engine`].

pub mod blower;
pub mod compressor;
pub mod cylinder;
pub mod engine;
pub mod engine_check;
pub mod engine_cylinders;
pub mod engine_surrogate;
pub mod fmi;
pub mod friction;
pub mod gas;
pub mod governor;
pub mod hermite;
pub mod input_sampling;
pub mod intercooler;
pub mod mean_cylinder;
pub mod params;
pub mod propeller;
pub mod receiver;
pub mod report;
pub mod shaft;
pub mod snapshot;
pub mod starting_air;
pub mod steady;
pub mod surrogate;
pub mod turbine;
pub mod turbocharger;

pub use engine::{Engine, Inputs, Outputs};
pub use params::EngineParams;
