//! The crank-angle cylinder model (MODEL.md eqs. 19-28, 34-42), one instance per cylinder.
//!
//! - [`params`]: constants of the 6S60MC cylinder, with sources;
//! - [`kinematics`]: crank-slider, volume (19)-(21), (40)-(41);
//! - [`gas_props`]: air / burnt gas properties;
//! - [`gas_exchange`]: scavenge ports, exhaust valve, orifice flow with psi (11)-(12);
//! - [`wiebe`], [`injection`]: double Wiebe (37)-(39), VIT, ignition delay;
//! - [`heat_transfer`]: Woschni; [`forces`]: (22)-(28);
//! - [`cylinder`]: single-zone state and integrator (34)-(35); [`cycle`]: per-cycle results;
//! - [`bank`]: six cylinders, firing order 1-5-3-4-2-6; [`steady`]: the standalone driver;
//! - [`boundary`]: what the mean value model supplies, and representative values.

pub mod bank;
pub mod boundary;
pub mod cycle;
#[allow(clippy::module_inception)]
pub mod cylinder;
pub mod forces;
pub mod gas_exchange;
pub mod gas_props;
pub mod heat_transfer;
pub mod injection;
pub mod kinematics;
pub mod params;
pub mod steady;
pub mod wiebe;

pub use bank::{BankFlows, CylinderBank};
pub use boundary::{representative_boundary, Boundary};
pub use cycle::CycleResult;
pub use cylinder::{Cylinder, InstantFlows};
pub use params::CylinderParams;
pub use steady::{run_to_steady, SteadyRun, TracePoint};
