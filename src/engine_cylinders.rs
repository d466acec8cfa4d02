//! The six crank-angle cylinders inside the mean value engine (paper, section IV: the
//! "comprehensive model"): the MVEM advances in time, the cylinders follow in crank angle,
//! dphi = 6 n dt (MODEL.md (42)).
//!
//! # Modes
//!
//! - [`CylinderModel::MeanValue`]: cylinders not integrated (pure MVEM, fastest). The
//!   per-cylinder outputs read 0.
//! - [`CylinderModel::CrankAngle`] with [`CylinderCoupling::Open`] (the paper's
//!   comprehensive model): the MVEM drives shaft and receivers; after each MVEM sub-step the
//!   bank is advanced over the crank angle the shaft turned, with the boundary (p_scav, T_scav,
//!   p_exh, T_exh, fuel per cycle from the actual rack, speed) frozen at the sub-step's start.
//!   The cylinders give pressure traces and cycle figures; nothing flows back.
//! - [`CylinderModel::CrankAngle`] with [`CylinderCoupling::Closed`]: the cylinders drive the
//!   engine. Scheme per MVEM sub-step h (50 ms):
//!   1. the rack comes from the governor at the sub-step's start; it reads the moving mean of
//!      the speed over the last firing interval (12 shaft steps of ~5 deg), as a governor
//!      filters its pick-up: fed the instantaneous speed it would put the 6th-order ripple
//!      into the rack, in phase with the injections (rack swinging +-0.1 at the default gain,
//!      cylinders fuelled unevenly). A sample-and-hold mean per firing interval was tried and
//!      rejected: its delay (up to ~0.15 s at part load) destabilises the PI loop at the
//!      default gain (crossover ~15 1/s); the moving mean delays by half an interval;
//!   2. the bank and the shaft advance together in shaft steps of 5 deg (12 per firing
//!      interval; the bank splits each into its own steps of at most
//!      `CylinderParams::max_step`, 1.5 deg at MCR): shaft J dω/dt = Σ F_T R (mean over the 5 deg) -
//!      T_f - T_load (explicit Euler per shaft step), receivers frozen. The speed ripple is
//!      real;
//!   3. the bank's mean flows over the sub-step (scavenge air out of the scavenge receiver,
//!      exhaust mass and enthalpy into the exhaust receiver) replace MVEM (1) and (6) in an
//!      RK4 sub-step of the air path (turbocharger, receivers, governor integral) with the shaft
//!      held; the bank's mean torque replaces (5) in the outputs.
//!
//!   Error of the scheme: the receivers see the cylinders' flows one sub-step late (explicit
//!   splitting, first order in h). The fastest air-path eigenvalue that the frozen flows touch is
//!   the scavenge receiver emptying through the cylinders, ~9 1/s at MCR (dm/dp_im ~ 5e-4
//!   kg/(s Pa), kRT/V ~ 1.8e4), so |lambda h| ~ 0.45: stable, and a first-order error of a few
//!   per cent of a transient's receiver pressure change, none in steady state (the frozen
//!   flows are then the cycle means). A finer coupling would cost an RK4 evaluation per crank
//!   step for nothing in steady state; the shaft, which carries the ripple, is the one state
//!   resolved in crank angle. Friction and propeller torque are evaluated at the instantaneous
//!   speed.
//!
//! `Surrogate` is accepted as a value but rejected by `EngineParams::validate` until the
//! neural network lands; an engine built with it anyway runs as `MeanValue`.
//!
//! Nothing here allocates per step; the state (bank and frozen means) is plain data.

use crate::cylinder::{BankFlows, Boundary, CylinderBank, CylinderParams};
use crate::engine::{Engine, RackMode};
use crate::mean_cylinder::CylinderPoint;
use crate::params::*;
use crate::snapshot::{Slots, Snapshot};
use crate::{friction, propeller, shaft};
use std::f64::consts::PI;

/// Which cylinder model runs inside the engine (FMU `cylinderModel`: 0, 1, 2).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CylinderModel {
    /// Six single-zone crank-angle cylinders (code 0, default).
    #[default]
    CrankAngle,
    /// Neural-network pressure surrogate (code 1): not available yet, rejected by validate.
    Surrogate,
    /// Mean value cylinders only (code 2).
    MeanValue,
}

/// How the crank-angle cylinders are coupled (FMU `cylinderCoupling`: 0, 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CylinderCoupling {
    /// MVEM drives shaft and receivers, cylinders follow (code 0, default).
    #[default]
    Open,
    /// Cylinder torque drives the shaft, cylinder flows drive the receivers (code 1).
    Closed,
}

impl CylinderModel {
    pub fn code(self) -> u64 {
        match self {
            CylinderModel::CrankAngle => 0,
            CylinderModel::Surrogate => 1,
            CylinderModel::MeanValue => 2,
        }
    }
    pub fn from_code(c: u64) -> Option<CylinderModel> {
        match c {
            0 => Some(CylinderModel::CrankAngle),
            1 => Some(CylinderModel::Surrogate),
            2 => Some(CylinderModel::MeanValue),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            CylinderModel::CrankAngle => "crankAngle",
            CylinderModel::Surrogate => "surrogate",
            CylinderModel::MeanValue => "meanValue",
        }
    }
}

impl CylinderCoupling {
    pub fn code(self) -> u64 {
        match self {
            CylinderCoupling::Open => 0,
            CylinderCoupling::Closed => 1,
        }
    }
    pub fn from_code(c: u64) -> Option<CylinderCoupling> {
        match c {
            0 => Some(CylinderCoupling::Open),
            1 => Some(CylinderCoupling::Closed),
            _ => None,
        }
    }
    pub fn name(self) -> &'static str {
        match self {
            CylinderCoupling::Open => "open",
            CylinderCoupling::Closed => "closed",
        }
    }
}

impl Snapshot for CylinderModel {
    fn visit(&mut self, s: &mut dyn Slots) {
        let mut c = self.code();
        s.u64(&mut c);
        *self = CylinderModel::from_code(c).unwrap_or_default();
    }
}

impl Snapshot for CylinderCoupling {
    fn visit(&mut self, s: &mut dyn Slots) {
        let mut c = self.code();
        s.u64(&mut c);
        *self = CylinderCoupling::from_code(c).unwrap_or_default();
    }
}

/// Mean flows of the bank over the last sub-step, fed to the MVEM derivatives in closed mode.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(crate) struct BankMeans {
    /// The air path takes its cylinder flows from here (closed mode, after the first step).
    pub active: bool,
    /// Mean indicated torque, N m.
    pub torque: f64,
    /// Net scavenge air into the cylinders, kg/s.
    pub scav_flow: f64,
    /// Net exhaust gas out of the cylinders, kg/s, and its sensible enthalpy (ref. 298.15 K), W.
    pub exh_flow: f64,
    pub exh_enthalpy: f64,
    /// The governor's speed measurement, rad/s: the moving mean over the last
    /// `SPEED_RING` shaft steps (about one firing interval).
    pub omega_mean: f64,
    /// Speeds of the last `SPEED_RING` shaft steps, and where the next one goes.
    pub ring: [f64; SPEED_RING],
    pub ring_pos: u64,
}

impl Snapshot for BankMeans {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.active.visit(s);
        self.torque.visit(s);
        self.scav_flow.visit(s);
        self.exh_flow.visit(s);
        self.exh_enthalpy.visit(s);
        self.omega_mean.visit(s);
        self.ring.visit(s);
        s.u64(&mut self.ring_pos);
    }
}

/// Reference temperature of the cylinder model's sensible enthalpies, K.
const H_REF_T: f64 = 298.15;
/// Crank angle of one shaft step in closed coupling, rad (5 deg).
const SHAFT_STEP: f64 = 5.0 * PI / 180.0;
/// Shaft steps in the governor's moving mean: 12 x 5 deg, about one firing interval (60 deg).
pub(crate) const SPEED_RING: usize = 12;
/// Revolutions run at a frozen boundary to warm the bank after a settle (cyclic convergence of
/// p_max to < 1e-4 takes 4-6 cycles; see tests/engine_cylinders.rs).
const WARM_REVOLUTIONS: usize = 10;

/// The bank inside the engine and the coupling's state.
#[derive(Debug, Clone, PartialEq)]
pub struct EngineCylinders {
    pub(crate) bank: CylinderBank,
    pub(crate) means: BankMeans,
}

impl Default for EngineCylinders {
    fn default() -> Self {
        EngineCylinders::new(CylinderParams::default())
    }
}

impl EngineCylinders {
    pub fn new(params: CylinderParams) -> EngineCylinders {
        EngineCylinders {
            bank: CylinderBank::new(params),
            means: BankMeans::default(),
        }
    }

    /// The bank (read only).
    pub fn bank(&self) -> &CylinderBank {
        &self.bank
    }

    /// In closed mode, put the bank's mean flows and torque in place of MVEM (1), (5), (6).
    /// Returns the exhaust receiver's inflow as (mass flow, sum m T) with the enthalpy turned
    /// into the receiver's constant-cp form: m T_eq = m 298.15 + H / cp_e.
    pub(crate) fn closed_flows(&self, cyl: &mut CylinderPoint, cp_exh: f64) -> Option<(f64, f64)> {
        if !self.means.active {
            return None;
        }
        let m = &self.means;
        cyl.air_flow = m.scav_flow;
        cyl.torque = m.torque;
        let h_in = m.exh_flow * H_REF_T + m.exh_enthalpy / cp_exh.max(500.0);
        if m.exh_flow > 1e-9 {
            cyl.exhaust_temperature = (h_in / m.exh_flow).clamp(T_MIN, T_MAX);
        }
        let omega = m.omega_mean.max(1e-3);
        cyl.eta_i = if cyl.fuel_flow > 1e-9 {
            (m.torque * omega / (cyl.fuel_flow * H_U)).max(0.0)
        } else {
            0.0
        };
        Some((m.exh_flow, h_in))
    }

    /// Tangential force F_T (28) of cylinder `i` (0-based) now, N.
    pub fn tangential_force(&self, i: usize, p_under: f64, omega: f64) -> f64 {
        let c = self.bank.cylinder(i);
        let f = crate::cylinder::forces::forces(
            c.geometry(),
            c.crank_angle(),
            c.pressure(),
            p_under,
            omega,
            c.params.reciprocating_mass,
        );
        if f.tangential.is_finite() {
            f.tangential
        } else {
            0.0
        }
    }
}

impl Snapshot for EngineCylinders {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.bank.visit(s);
        self.means.visit(s);
    }
}

impl Engine {
    /// The cylinders run in crank angle (model `CrankAngle`).
    pub fn crank_angle_cylinders(&self) -> bool {
        self.params.cylinder_model == CylinderModel::CrankAngle
    }

    /// The engine with other crank-angle cylinder constants (a fresh bank, warmed at the
    /// current state). The bank keeps them through `reinitialize`.
    pub fn with_cylinder_params(mut self, params: CylinderParams) -> Engine {
        self.cyl = EngineCylinders::new(params);
        self.warm_cylinders();
        self
    }

    /// The crank-angle cylinder constants in use.
    pub fn cylinder_params(&self) -> &CylinderParams {
        &self.cyl.bank.cylinder(0).params
    }

    /// The coupling state and bank (read only).
    pub fn cylinders(&self) -> &EngineCylinders {
        &self.cyl
    }

    /// The boundary the cylinders see now (receiver states, speed, actual rack and its fuel).
    pub fn cylinder_boundary(&self) -> Boundary {
        let x = *self.state();
        let (_, a) = self.derivatives(&x, RackMode::Normal);
        self.boundary_now(&x, a.rack, a.cyl.fuel_per_cycle)
    }

    /// The boundary the cylinders see at state `x` with rack `rack` and fuel per cycle `fuel`.
    fn boundary_now(&self, x: &crate::engine::State, rack: f64, fuel: f64) -> Boundary {
        Boundary {
            p_scav: x.p_im,
            t_scav: x.t_im,
            p_exh: x.p_em,
            t_exh: x.t_em,
            fuel_per_cycle: fuel,
            speed: x.omega,
            fuel_index: rack,
        }
    }

    /// One MVEM sub-step with the cylinders per the parameters.
    pub(crate) fn coupled_sub_step(&mut self, h: f64) {
        match (self.params.cylinder_model, self.params.cylinder_coupling) {
            (CylinderModel::CrankAngle, CylinderCoupling::Open) => self.open_sub_step(h),
            (CylinderModel::CrankAngle, CylinderCoupling::Closed) => self.closed_sub_step(h),
            _ => {
                self.cyl.means.active = false;
                self.sub_step(h, RackMode::Normal);
            }
        }
    }

    fn open_sub_step(&mut self, h: f64) {
        self.cyl.means.active = false;
        let x0 = *self.state();
        let (_, a) = self.derivatives(&x0, RackMode::Normal);
        let mut b = self.boundary_now(&x0, a.rack, a.cyl.fuel_per_cycle);
        self.sub_step(h, RackMode::Normal);
        // the crank angle the shaft turned (< 2 pi in one sub-step: omega h <= 1.5 rad)
        let dtheta = (self.state().theta - x0.theta).rem_euclid(2.0 * PI);
        b.speed = dtheta / h;
        self.cyl.bank.advance(dtheta, &b);
    }

    fn closed_sub_step(&mut self, h: f64) {
        let x0 = *self.state();
        // the governor reads the mean speed of the last sub-step
        let mut xg = x0;
        if self.cyl.means.active {
            xg.omega = self.cyl.means.omega_mean;
        }
        let (_, a) = self.derivatives(&xg, RackMode::Normal);
        let mut b = self.boundary_now(&x0, a.rack, a.cyl.fuel_per_cycle);
        let load_ext = a.load
            - if self.params.propeller_law_load {
                propeller::torque(xg.omega)
            } else {
                0.0
            };
        // shaft steps of 5 deg (12 per firing interval) resolve the 6th-order ripple; the bank
        // splits each into its own crank-angle steps (<= max_step)
        let n = ((x0.omega * h / SHAFT_STEP).ceil() as usize).clamp(1, 100_000);
        let dt = h / n as f64;
        let mut omega = x0.omega;
        let mut sum = BankFlows::default();
        let (mut ring, mut pos) = if self.cyl.means.active {
            (self.cyl.means.ring, self.cyl.means.ring_pos)
        } else {
            ([x0.omega; SPEED_RING], 0)
        };
        for _ in 0..n {
            b.speed = omega;
            let f = self.cyl.bank.advance_time(dt, &b);
            let load = load_ext
                + if self.params.propeller_law_load {
                    propeller::torque(omega)
                } else {
                    0.0
                };
            let acc = shaft::acceleration(omega, f.torque, friction::torque(omega), load);
            let omega1 = (omega + dt * acc).clamp(0.0, SHAFT_SPEED_MAX);
            ring[(pos as usize) % SPEED_RING] = 0.5 * (omega + omega1);
            pos = (pos + 1) % SPEED_RING as u64;
            omega = omega1;
            sum.torque += f.torque * dt;
            sum.scav_mass_in += f.scav_mass_in;
            sum.exh_mass_out += f.exh_mass_out;
            sum.exh_enthalpy_out += f.exh_enthalpy_out;
        }
        let omega_mean = ring.iter().sum::<f64>() / SPEED_RING as f64;
        self.cyl.means = BankMeans {
            active: true,
            torque: sum.torque / h,
            scav_flow: sum.scav_mass_in / h,
            exh_flow: sum.exh_mass_out / h,
            exh_enthalpy: sum.exh_enthalpy_out / h,
            omega_mean,
            ring,
            ring_pos: pos,
        };
        // air path and governor over the sub-step with the shaft held at its mean speed
        self.state_mut().omega = omega_mean;
        self.sub_step(h, RackMode::Normal);
        let theta = self.cyl.bank.crank_angle();
        let x = self.state_mut();
        x.omega = omega;
        x.theta = theta;
    }

    /// After a settle: restart the bank at the settled state and run it at that frozen
    /// boundary until its cycle repeats; in closed mode the means then start from the bank's
    /// last revolution.
    pub(crate) fn warm_cylinders(&mut self) {
        self.cyl.means = BankMeans::default();
        if !self.crank_angle_cylinders() {
            return;
        }
        let x = *self.state();
        let (_, a) = self.derivatives(&x, RackMode::Normal);
        let b = self.boundary_now(&x, a.rack, a.cyl.fuel_per_cycle);
        self.cyl.bank.reset(&b, x.theta);
        let step = self.cyl.bank.cylinder(0).params.max_step.max(1e-3);
        let n = (2.0 * PI / step).ceil() as usize;
        let h = 2.0 * PI / n as f64;
        let mut rev = BankFlows::default();
        for r in 0..WARM_REVOLUTIONS {
            for _ in 0..n {
                let f = self.cyl.bank.advance(h, &b);
                if r + 1 == WARM_REVOLUTIONS {
                    rev.torque += f.torque * h;
                    rev.scav_mass_in += f.scav_mass_in;
                    rev.exh_mass_out += f.exh_mass_out;
                    rev.exh_enthalpy_out += f.exh_enthalpy_out;
                }
            }
        }
        self.state_mut().theta = self.cyl.bank.crank_angle();
        if self.params.cylinder_coupling == CylinderCoupling::Closed && x.omega > 0.0 {
            let period = 2.0 * PI / x.omega;
            self.cyl.means = BankMeans {
                active: true,
                torque: rev.torque / (2.0 * PI),
                scav_flow: rev.scav_mass_in / period,
                exh_flow: rev.exh_mass_out / period,
                exh_enthalpy: rev.exh_enthalpy_out / period,
                omega_mean: x.omega,
                ring: [x.omega; SPEED_RING],
                ring_pos: 0,
            };
        }
        self.refresh_outputs();
    }

    /// Cylinder `i` (1-based, 1..=6) figures for the outputs: 0 when the crank-angle cylinders
    /// are not running or `i` is out of range.
    pub fn cylinder_output(&self, i: usize, what: CylinderQuantity) -> f64 {
        if !self.crank_angle_cylinders() || i == 0 || i > 6 {
            return 0.0;
        }
        let c = self.cyl.bank.cylinder(i - 1);
        let last = c.last_cycle();
        let v = match what {
            CylinderQuantity::Pressure => c.pressure(),
            CylinderQuantity::Temperature => c.temperature(),
            CylinderQuantity::PeakPressure => last.p_max,
            CylinderQuantity::CompressionPressure => last.p_comp,
            CylinderQuantity::Imep => last.imep,
            CylinderQuantity::PeakPressureAngle => last.angle_p_max,
            CylinderQuantity::TangentialForce => {
                self.cyl
                    .tangential_force(i - 1, self.state().p_im, self.state().omega)
            }
        };
        if v.is_finite() {
            v
        } else {
            0.0
        }
    }

    /// Mean over the six cylinders of a last-cycle figure (0 when not running).
    pub fn cylinder_mean(&self, what: CylinderQuantity) -> f64 {
        (1..=6).map(|i| self.cylinder_output(i, what)).sum::<f64>() / 6.0
    }
}

/// Per-cylinder quantities the engine reports.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CylinderQuantity {
    /// Instantaneous cylinder pressure, Pa.
    Pressure,
    /// Instantaneous mean gas temperature, K.
    Temperature,
    /// Last complete cycle: peak pressure, Pa.
    PeakPressure,
    /// Last complete cycle: compression pressure, Pa.
    CompressionPressure,
    /// Last complete cycle: indicated mean effective pressure, Pa.
    Imep,
    /// Last complete cycle: crank angle of the peak pressure, rad ATDC.
    PeakPressureAngle,
    /// Instantaneous tangential force F_T on the crank pin (28), N.
    TangentialForce,
}
