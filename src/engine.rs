//! The whole engine: mean value model (and, later, the crank-angle cylinders) advanced in time.
//!
//! PLACEHOLDER BODY: the public API below is the contract the FMI layer, the tests and the
//! benchmarks are written against. The physics behind it is being written (issue 2); keep every
//! public name and signature here stable.

use crate::params::EngineParams;
use crate::snapshot::{Slots, Snapshot};

/// What the user drives: SI units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inputs {
    /// Fuel index (rack), 0..1.1; 1.0 = fuel per cycle giving 12 240 kW at 105 rpm.
    /// With the governor on it is the upper rack limit.
    pub fuel_index: f64,
    /// External load torque on the shaft, N·m (added to the built-in propeller law if enabled).
    pub load_torque: f64,
    /// Governor speed setpoint, rad/s.
    pub speed_setpoint: f64,
}

impl Default for Inputs {
    fn default() -> Self {
        Inputs {
            fuel_index: 1.0,
            load_torque: 0.0,
            speed_setpoint: 105.0 * std::f64::consts::PI / 30.0,
        }
    }
}

/// Everything the engine reports, SI units, refreshed at the end of every `step`.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Outputs {
    pub shaft_speed: f64,                  // rad/s
    pub brake_torque: f64,                 // N·m
    pub brake_power: f64,                  // W
    pub indicated_power: f64,              // W
    pub indicated_torque: f64,             // N·m
    pub friction_torque: f64,              // N·m
    pub load_torque_total: f64,            // N·m, external + propeller law
    pub bmep: f64,                         // Pa
    pub fuel_mass_flow: f64,               // kg/s
    pub fuel_per_cycle: f64,               // kg per cylinder per cycle
    pub sfoc: f64,                         // kg/J (g/kWh at the edges)
    pub fuel_index_actual: f64,            // rack after governor and limiters, -
    pub scavenge_pressure: f64,            // Pa
    pub scavenge_temperature: f64,         // K
    pub exhaust_receiver_pressure: f64,    // Pa
    pub exhaust_receiver_temperature: f64, // K
    pub turbine_outlet_temperature: f64,   // K
    pub turbocharger_speed: f64,           // rad/s
    pub compressor_pressure_ratio: f64,    // -
    pub compressor_mass_flow: f64,         // kg/s
    pub compressor_efficiency: f64,        // -
    pub turbine_mass_flow: f64,            // kg/s
    pub cylinder_air_flow: f64,            // kg/s
    pub excess_air_ratio: f64,             // -
    pub indicated_efficiency: f64,         // -
    pub crank_angle: f64,                  // rad, 0..2π, cylinder 1 TDC = 0
    pub blower_on: bool,
    pub surge: bool,          // compressor operating left of the surge line (clamped)
    pub overspeed_trip: bool, // fuel cut by the overspeed protection
}

/// The engine: parameters, inputs, states. Plain data: `Clone` is a complete copy of the state.
#[derive(Debug, Clone)]
pub struct Engine {
    pub params: EngineParams,
    pub inputs: Inputs,
    time: f64,
    omega: f64,
    outputs: Outputs,
}

impl Engine {
    /// A new engine in steady state at `params.initial_speed` on the propeller law.
    pub fn new(params: EngineParams) -> Engine {
        let mut e = Engine {
            omega: params.initial_speed,
            params,
            inputs: Inputs::default(),
            time: 0.0,
            outputs: Outputs::default(),
        };
        e.inputs.speed_setpoint = e.params.initial_speed;
        e.refresh_outputs();
        e
    }

    /// Rebuild the state from the (possibly changed) parameters, keeping the inputs and time.
    pub fn reinitialize(&mut self) {
        let inputs = self.inputs;
        let time = self.time;
        *self = Engine::new(self.params.clone());
        self.inputs = inputs;
        self.time = time;
    }

    /// Advance by `dt` seconds (any dt > 0) with fixed internal sub-steps.
    pub fn step(&mut self, dt: f64) {
        self.time += dt;
        self.refresh_outputs();
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    pub fn outputs(&self) -> &Outputs {
        &self.outputs
    }

    fn refresh_outputs(&mut self) {
        self.outputs.shaft_speed = self.omega;
    }
}

impl Snapshot for Engine {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.params.visit(s);
        self.inputs.fuel_index.visit(s);
        self.inputs.load_torque.visit(s);
        self.inputs.speed_setpoint.visit(s);
        self.time.visit(s);
        self.omega.visit(s);
    }
}
