//! The FMI 2.0 co-simulation shell around [`crate::Engine`].
//!
//! The interface is described once, in [`variables`]; the model description, the GUID and the
//! getters/setters are all derived from that table. [`ffi`] holds the exported C functions, each
//! a thin wrapper that catches panics and forwards to [`instance::Instance`].
//!
//! Build the FMU: `scripts/build-fmu` (writes `target/fmu/MarineDiesel.fmu`). After changing
//! the table, regenerate the committed description with
//! `cargo run --bin package-fmu -- --write-model-description`. `scripts/validate-fmu` adds the
//! exported-symbol count and, where fmpy is installed, `fmpy validate` and a 300 s run.

pub mod clock;
pub mod docs;
pub mod ffi;
pub mod guid;
pub mod instance;
pub mod logger;
pub mod model_description;
pub mod osp;
pub mod resource;
pub mod state;
pub mod types;
pub mod units;
pub mod variables;

/// The FMU's model identifier: file name of the binary and of the archive.
pub const MODEL_IDENTIFIER: &str = "MarineDiesel";

/// The GUID of this build's interface (see [`guid`]).
pub fn guid() -> String {
    guid::format_uuid(guid::interface_hash(MODEL_IDENTIFIER, variables::table()))
}
