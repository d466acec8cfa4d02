//! All engine constants and user parameters in one place, SI units.
//!
//! PLACEHOLDER: issue 2 fills this with every constant of MODEL.md, each commented with its
//! source or calibration. The fields below are the ones the FMU exposes; keep their names.

use crate::snapshot::{Slots, Snapshot};

#[derive(Debug, Clone, PartialEq)]
pub struct EngineParams {
    /// Governor on: rack from the PI governor, `fuel_index` input is the upper rack limit.
    pub governor_enabled: bool,
    /// Add the built-in propeller law (33) to the external load torque.
    pub propeller_law_load: bool,
    /// Shaft speed at start, rad/s.
    pub initial_speed: f64,
    /// Ambient (compressor inlet) air temperature, K.
    pub ambient_temperature: f64,
    /// Ambient pressure, Pa.
    pub ambient_pressure: f64,
    /// Intercooler cooling water inlet temperature, K.
    pub cooling_water_temperature: f64,
}

impl Default for EngineParams {
    fn default() -> Self {
        EngineParams {
            governor_enabled: true,
            propeller_law_load: true,
            initial_speed: 105.0 * std::f64::consts::PI / 30.0,
            ambient_temperature: 298.15,
            ambient_pressure: 1.0e5,
            cooling_water_temperature: 298.15,
        }
    }
}

impl EngineParams {
    /// Check the user-settable parameters; the message names the offending field.
    pub fn validate(&self) -> Result<(), String> {
        let finite = [
            ("initial_speed", self.initial_speed),
            ("ambient_temperature", self.ambient_temperature),
            ("ambient_pressure", self.ambient_pressure),
            ("cooling_water_temperature", self.cooling_water_temperature),
        ];
        for (name, v) in finite {
            if !v.is_finite() {
                return Err(format!("{name} = {v} is not finite"));
            }
        }
        Ok(())
    }
}

impl Snapshot for EngineParams {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.governor_enabled.visit(s);
        self.propeller_law_load.visit(s);
        self.initial_speed.visit(s);
        self.ambient_temperature.visit(s);
        self.ambient_pressure.visit(s);
        self.cooling_water_temperature.visit(s);
    }
}
