//! One cylinder: single-zone mass, burnt-gas and energy balance in crank angle,
//! doc/MODEL.md (84), (85), (34), (35), with ports and exhaust valve (92)-(97), double Wiebe
//! combustion (36)-(39), (87)-(89), Woschni wall heat (98)-(101) and the crank torque (82).
//!
//! Heun's method on a fixed crank-angle step (105); flows, work, heats and torque are integrated
//! with the same weights as the state, so the MVEM's mass and energy bookkeeping matches the
//! state exactly. The cylinder's own angle phi runs from BDC (pi) to the next BDC (3 pi), firing
//! TDC at 2 pi; a cycle's results (102)-(104) are complete at each BDC.

use super::boundary::Boundary;
use super::cycle::CycleResult;
use super::flows::InstantFlows;
use super::forces::torque;
use super::gas_exchange::{orifice, port_cda, valve_cda};
use super::gas_props::{enthalpy, props, H_AT_REF, R_GAS};
use super::heat_transfer::{gas_velocity, woschni, woschni_factor};
use super::injection::{ignition_delay, start_of_injection};
use super::record::{CycleRecord, A_HEX, A_HSC, A_MBEX, A_MEX, A_MEXP, A_MSC, A_QF, A_QW};
use super::record::{A_TEX, A_TQ, A_W, M, MB, NACC, NS, NY, SB, SH, SM, T};
use super::trace::Trace;
use super::wiebe::DoubleWiebe;
use crate::config::CylinderParams;
use crate::physics::kinematics::{Geometry, Kin};
use crate::snapshot::{Slots, Snapshot};
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

/// Crank angle over which the port slug's share of an inflow falls to nothing as it empties,
/// rad (doc/MODEL.md (154)): a smooth end within the 1 deg step that keeps it non-negative.
const SLUG_RAMP: f64 = 10.0 * PI / 180.0;
/// The slug's largest mass as a share of the charge: what the ports push out beyond it (in a
/// reversal, reverse scavenging) spills into the scavenge receiver.
const SLUG_MAX_SHARE: f64 = 0.5;

/// Per-advance constants derived from the boundary.
struct Ctx {
    omega: f64,
    omega_true: f64,
    piston_speed: f64,
    p_scav: f64,
    t_scav: f64,
    k_scav: f64,
    h_scav: f64,
    p_exh: f64,
    t_exh: f64,
    k_exh: f64,
    h_exh: f64,
    x_exh: f64,
    woschni_factor: f64,
    /// Valve events' crank-angle shift from the hydraulic lag at this speed, rad.
    valve_shift: f64,
    /// Start of injection in the cycle's angle (VIT at the boundary's rack), rad.
    soi_phi: f64,
}

/// Kinematics at the end of the last step, which is the next step's start: saves one
/// sin/cos and sqrt per step. Keyed by the exact angle; not part of the state (a snapshot
/// visit invalidates it).
#[derive(Debug, Clone, Copy, Default)]
struct KinCache(Option<(f64, Kin)>);

/// A cache is not state: two cylinders are equal whatever their caches hold.
impl PartialEq for KinCache {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// One cylinder of the engine.
#[derive(Debug, Clone, PartialEq)]
pub struct Cylinder {
    pub params: CylinderParams,
    geom: Geometry,
    /// Crank angle of this cylinder's firing TDC after cylinder 1's, rad.
    phase: f64,
    /// Own crank angle, rad, in [pi, 3 pi).
    phi: f64,
    /// The charge (mass, temperature, burnt mass) and the port slug (mass, enthalpy, burnt
    /// mass), indexed as in `record`.
    y: [f64; NS],
    /// Volume at phi, m^3 (cached: V(phi) costs a sin/cos and a sqrt).
    vol: f64,
    /// Burnt fraction of the exhaust receiver gas (backflow), from this cylinder's outflow.
    x_exh: f64,
    rec: CycleRecord,
    last: CycleResult,
    cycles: u64,
    /// The cycle under way began mid-cycle (after a reset away from BDC).
    first_partial: bool,
    /// Size of the last integration step, rad.
    last_step: f64,
    /// Woschni's constant factor times `params.woschni_scale` (derived from the parameters).
    woschni_factor: f64,
    kin_cache: KinCache,
    /// This cylinder's injection under the engine's faults (doc/MODEL.md (143), (144)).
    injection: Injection,
}

/// A cylinder's faults: its fuel as a share of what the boundary gives, how much later than
/// the VIT it starts, rad, and the effective area of its exhaust valve's leak, m^2 (Cd A open
/// while the valve is closed, doc/MODEL.md (149)). An input of every advance, not state (a
/// snapshot neither carries nor compares it; the engine sets it before each sub-step).
#[derive(Debug, Clone, Copy)]
struct Injection {
    fuel_share: f64,
    delay: f64,
    leak_cda: f64,
}

impl Default for Injection {
    fn default() -> Self {
        Injection {
            fuel_share: 1.0,
            delay: 0.0,
            leak_cda: 0.0,
        }
    }
}

impl PartialEq for Injection {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// Bring an angle into the cycle window [pi, 3 pi).
fn cycle_angle(a: f64) -> f64 {
    (a - PI).rem_euclid(TWO_PI) + PI
}

/// An inflow `dm` through the ports at state `y`: the share w of it that is the port slug's
/// gas, and that gas's specific enthalpy and burnt fraction (154). The share falls from 1 as
/// the slug holds less than SLUG_RAMP of the inflow, so the slug empties smoothly.
#[inline]
fn slug_share(y: &[f64; NY], dm: f64, h_scav: f64) -> (f64, f64, f64) {
    let m = y[SM];
    if m <= 1e-9 {
        return (0.0, h_scav, 0.0);
    }
    let w = if dm > 0.0 {
        (m / (dm * SLUG_RAMP)).min(1.0)
    } else {
        1.0
    };
    (w, y[SH] / m, (y[SB] / m).clamp(0.0, 1.0))
}

impl Cylinder {
    /// A cylinder whose firing TDC comes `phase` rad of crank angle after cylinder 1's, placed
    /// at crank angle 0 (cylinder 1 at TDC) with a motored charge of MCR scavenge air.
    pub fn new(params: CylinderParams, phase: f64) -> Cylinder {
        let geom = Geometry::new(&params);
        let mut c = Cylinder {
            params,
            geom,
            phase,
            phi: PI,
            y: [0.0; NS],
            vol: 1.0,
            x_exh: 0.5,
            rec: CycleRecord::default(),
            last: CycleResult::default(),
            cycles: 0,
            first_partial: true,
            last_step: 0.0,
            woschni_factor: 0.0,
            kin_cache: KinCache(None),
            injection: Injection::default(),
        };
        c.reset(&super::boundary::representative_boundary(1.0), 0.0);
        c
    }

    /// Whether this cylinder's state is one it can be advanced from: its derived quantities are
    /// those of its parameters and its states lie in the physical envelope. A state restored
    /// from corrupt bytes can fail this (a crank angle of -1e125 rad would never advance).
    pub fn check(&self) -> Result<(), String> {
        let derived = Geometry::new(&self.params) == self.geom
            && self.woschni_factor == self.params.woschni_scale * woschni_factor(self.params.bore);
        if !derived {
            return Err("cylinder geometry does not match its parameters".into());
        }
        // The cycle window [pi, 3 pi) up to the rounding of its wrap.
        let ok = (PI - 1e-6..3.0 * PI + 1e-6).contains(&self.phi)
            && (0.0..TWO_PI).contains(&self.phase)
            && self.y[M] > 0.0
            && self.y[M] < 1e3
            && (100.0..=5000.0).contains(&self.y[T])
            && (0.0..=self.y[M]).contains(&self.y[MB])
            && (0.0..1e3).contains(&self.y[SM])
            && (0.0..=self.y[SM]).contains(&self.y[SB])
            && self.y[SH] >= 0.0
            && self.y[SH] < 1e12
            && self.vol > 0.0
            && self.vol < 10.0
            && (0.0..=1.0).contains(&self.x_exh)
            && (0.0..=0.5).contains(&self.last_step);
        if ok {
            Ok(())
        } else {
            Err(format!(
                "cylinder state outside its envelope (phi {}, m {}, T {})",
                self.phi, self.y[M], self.y[T]
            ))
        }
    }

    /// Restart at crank angle `crank` (cylinder 1's angle, rad) with a motored charge of
    /// scavenge air: p and T polytropic from the scavenge state at BDC. The cycle under way is
    /// not counted (no fuel until the next injection).
    pub fn reset(&mut self, b: &Boundary, crank: f64) {
        self.geom = Geometry::new(&self.params);
        self.kin_cache = KinCache(None);
        self.woschni_factor = self.params.woschni_scale * woschni_factor(self.params.bore);
        self.phi = cycle_angle(crank - self.phase);
        let k = self.geom.at(self.phi);
        let ratio = self.geom.v_bdc() / k.volume;
        let p0 = b.p_scav.max(1e4);
        let t0 = b.t_scav.clamp(200.0, 500.0) + 15.0;
        let temp = t0 * ratio.powf(0.35);
        let p = p0 * ratio.powf(1.35);
        let m = p * k.volume / (R_GAS * temp);
        self.y = [m, temp, 0.0, 0.0, 0.0, 0.0];
        self.vol = k.volume;
        self.x_exh = 0.5;
        self.rec = CycleRecord::default();
        // past the injection point: this cycle runs without fuel
        self.rec.injected = self.phi >= TWO_PI + start_of_injection(&self.params, b.fuel_index);
        self.rec.evc_done = self.phi >= self.params.evc;
        self.rec.p_ref = p0;
        self.rec.v_ref = self.geom.v_bdc();
        self.rec.t_ref = t0;
        self.rec.x_evo = 0.0;
        self.start_cycle_record();
        self.last = CycleResult::default();
        self.cycles = 0;
        self.first_partial = self.phi > PI + 1e-9;
    }

    fn start_cycle_record(&mut self) {
        let m = self.y[M];
        let x = (self.y[MB] / m).clamp(0.0, 1.0);
        self.rec.start_mass = m;
        self.rec.start_energy = m * props(self.y[T], x).u;
        self.rec.acc = [0.0; NACC];
        self.rec.p_max = 0.0;
        self.rec.t_max = 0.0;
        self.rec.c1_done = false;
        self.rec.c2_done = false;
    }

    /// Cylinder pressure, Pa.
    pub fn pressure(&self) -> f64 {
        self.y[M] * R_GAS * self.y[T] / self.vol
    }
    /// Mean gas temperature, K.
    pub fn temperature(&self) -> f64 {
        self.y[T]
    }
    /// Gas mass, kg.
    pub fn mass(&self) -> f64 {
        self.y[M]
    }
    /// Gas held in the ports (the port slug of doc/MODEL.md (154)), kg.
    pub fn port_slug_mass(&self) -> f64 {
        self.y[SM]
    }
    /// Burnt-gas mass fraction of the charge.
    pub fn burnt_fraction(&self) -> f64 {
        (self.y[MB] / self.y[M]).clamp(0.0, 1.0)
    }
    /// Cylinder volume, m^3.
    pub fn volume(&self) -> f64 {
        self.vol
    }
    /// Own crank angle, rad from firing TDC, in [0, 2 pi).
    pub fn crank_angle(&self) -> f64 {
        crate::physics::kinematics::within_turn(self.phi)
    }
    /// Phase of this cylinder's TDC after cylinder 1's, rad.
    pub fn phase(&self) -> f64 {
        self.phase
    }
    /// Geometry (kinematics) of this cylinder.
    pub fn geometry(&self) -> &Geometry {
        &self.geom
    }
    /// Results of the last complete cycle.
    pub fn last_cycle(&self) -> &CycleResult {
        &self.last
    }
    /// Crank angle left to the end of the running cycle (the next BDC), rad, in (0, 2 pi].
    pub fn angle_to_cycle_end(&self) -> f64 {
        3.0 * PI - self.phi
    }
    /// Number of complete cycles since construction or reset.
    pub fn cycles(&self) -> u64 {
        self.cycles
    }

    fn context(&self, b: &Boundary) -> Ctx {
        let omega_true = if b.speed.is_finite() {
            b.speed.max(0.0)
        } else {
            0.0
        };
        let omega = omega_true.max(0.5);
        let t_scav = b.t_scav.clamp(200.0, 1000.0);
        let t_exh = b.t_exh.clamp(200.0, 2000.0);
        let ps = props(t_scav, 0.0);
        let pe = props(t_exh, self.x_exh);
        Ctx {
            omega,
            omega_true,
            piston_speed: self.params.stroke * omega / PI,
            p_scav: b.p_scav.max(1e3),
            t_scav,
            k_scav: ps.kappa,
            h_scav: ps.h(t_scav),
            p_exh: b.p_exh.max(1e3),
            t_exh,
            k_exh: pe.kappa,
            h_exh: pe.h(t_exh),
            x_exh: self.x_exh,
            woschni_factor: self.woschni_factor,
            valve_shift: (self.params.valve_lag * (omega_true - self.params.valve_timing_speed))
                .clamp(-0.5, 0.5),
            soi_phi: TWO_PI + start_of_injection(&self.params, b.fuel_index),
        }
    }

    /// Right-hand side: derivatives per rad of crank angle, and the wall heat transfer
    /// coefficient used. `hw_frozen`: reuse a coefficient (the second Heun stage takes the first
    /// stage's: it varies slowly, and this saves three transcendental calls per step).
    #[inline]
    fn rhs(
        &self,
        phi: f64,
        kin: &Kin,
        y: &[f64; NY],
        c: &Ctx,
        hw_frozen: Option<f64>,
    ) -> ([f64; NY], f64, f64) {
        let p = &self.params;
        let g = &self.geom;
        let m = y[M].max(1e-6);
        let temp = y[T].clamp(150.0, 4000.0);
        let x = (y[MB] / m).clamp(0.0, 1.0);
        let pr = props(temp, x);
        let pres = m * R_GAS * temp / kin.volume;
        let h_cyl = pr.h(temp);
        let inv_omega = 1.0 / c.omega;

        // combustion (36)-(39), limited by the air left in the charge
        let mut dmf = 0.0;
        if self.rec.injected && self.rec.fuel > 0.0 && phi > self.rec.wiebe.theta_z {
            let air = 1.0 - x;
            let o2 = (air / 0.02).min(1.0);
            dmf = self.rec.fuel * self.rec.wiebe.rate(phi) * o2;
        }
        let dqf = p.lower_heating_value * p.combustion_efficiency * dmf;

        // scavenge ports: positive into the cylinder; an inflow takes the port slug back first
        // and an outflow joins it (154)
        let cda_p = port_cda(p, g, kin.x);
        let (mut dm_p, mut h_p, mut x_p) = (0.0, 0.0, 0.0);
        let mut d_slug = [0.0; 3];
        if cda_p > 0.0 {
            dm_p = orifice(cda_p, c.p_scav, c.t_scav, pres, temp, c.k_scav, pr.kappa) * inv_omega;
            if dm_p >= 0.0 {
                let (w, h_s, x_s) = slug_share(y, dm_p, c.h_scav);
                h_p = w * h_s + (1.0 - w) * c.h_scav;
                x_p = w * x_s;
                d_slug = [-w * dm_p, -w * dm_p * h_s, -w * dm_p * x_s];
            } else {
                h_p = h_cyl;
                x_p = x;
                d_slug = [-dm_p, -dm_p * h_cyl, -dm_p * x];
            }
        }
        // exhaust valve: positive into the cylinder (backflow); a leak (149) passes where the
        // valve's own area is the smaller, the charge's mixed gas while the valve is shut
        let cda_valve = valve_cda(p, phi - c.valve_shift);
        let cda_v = cda_valve.max(self.injection.leak_cda);
        let (mut dm_v, mut h_v, mut x_v, mut t_out) = (0.0, 0.0, 0.0, temp);
        if cda_v > 0.0 {
            dm_v = -orifice(cda_v, pres, temp, c.p_exh, c.t_exh, pr.kappa, c.k_exh) * inv_omega;
            if dm_v >= 0.0 {
                h_v = c.h_exh;
                x_v = c.x_exh;
            } else {
                let (xo, to) = if cda_valve > 0.0 {
                    self.outflow_state(x, temp, c.t_scav)
                } else {
                    (x, temp)
                };
                x_v = xo;
                h_v = enthalpy(to, xo);
                t_out = to;
            }
        }

        // wall heat, Woschni; area: cover + piston crown + wetted liner
        let hw = match hw_frozen {
            Some(h) => h,
            None => {
                let gas_exchange = cda_p > 0.0 || cda_valve > 0.0;
                let mut comb_term = 0.0;
                if self.rec.injected && phi > self.rec.wiebe.theta_z && !gas_exchange {
                    let p_mot = self.rec.p_ref
                        * (p.motored_exponent * (self.rec.v_ref / kin.volume).ln()).exp();
                    comb_term = g.swept_volume * self.rec.t_ref / (self.rec.p_ref * self.rec.v_ref)
                        * (pres - p_mot);
                }
                let w = gas_velocity(c.piston_speed, gas_exchange, comb_term);
                woschni(c.woschni_factor, pres, temp, w)
            }
        };
        let area = 2.0 * g.piston_area + PI * p.bore * (kin.x + g.clearance_volume / g.piston_area);
        let dqw = hw * area * (temp - p.wall_temperature) * inv_omega;

        let dm = dm_p + dm_v + dmf;
        let dmb = x_p * dm_p + x_v * dm_v + (1.0 + p.stoich_air_fuel) * dmf;
        let dx = (dmb - x * dm) / m;
        let pdv = pres * kin.dvolume;
        let rhs_e = dqf - dqw - pdv + (h_p - pr.u) * dm_p + (h_v - pr.u) * dm_v
            - pr.u * dmf
            - m * pr.du_dx * dx;
        let dtemp = rhs_e / (m * pr.cv);
        let tq = torque(
            g,
            kin.dx,
            kin.ddx,
            pres,
            c.p_scav,
            c.omega_true,
            p.reciprocating_mass,
        );

        let out = (-dm_v).max(0.0);
        let mut d = [0.0; NY];
        d[M] = dm;
        d[T] = dtemp;
        d[MB] = dmb;
        d[SM] = d_slug[0];
        d[SH] = d_slug[1];
        d[SB] = d_slug[2];
        d[A_MSC] = dm_p;
        d[A_HSC] = h_p * dm_p;
        d[A_MEX] = -dm_v;
        d[A_HEX] = -h_v * dm_v;
        d[A_MBEX] = -x_v * dm_v;
        d[A_MEXP] = out;
        d[A_TEX] = t_out * out;
        d[A_W] = pdv;
        d[A_QW] = dqw;
        d[A_QF] = dqf;
        d[A_TQ] = tq;
        (d, hw, kin.volume)
    }

    /// Burnt fraction and temperature of the gas leaving through the valve. Uniflow scavenging
    /// pushes the old charge out ahead of the fresh air: with z the old-charge share of the
    /// cylinder gas (burnt fraction over its value at EVO), the old-charge share of the outflow
    /// is f = 1 - (1 - z)^n (n = 1: perfect mixing). The fresh air is taken to stay near the
    /// scavenge temperature, so the outflow is hotter than the mean: T_out = T_s + f/z (T - T_s).
    /// f/z stays below n, which keeps the explicit integration stable as z goes to 0.
    #[inline]
    fn outflow_state(&self, x: f64, temp: f64, t_scav: f64) -> (f64, f64) {
        let xe = self.rec.x_evo;
        let n = self.params.scavenge_displacement.max(1.0);
        if xe < 1e-6 || n <= 1.0 {
            return (x, temp);
        }
        let z = (x / xe).clamp(0.0, 1.0);
        let fresh = (1.0 - z).max(1e-12);
        // integer shapes (the default 3) without ln/exp: this runs on every valve outflow step
        let f = 1.0
            - if n.fract() == 0.0 && n <= 8.0 {
                fresh.powi(n as i32)
            } else {
                (n * fresh.ln()).exp()
            };
        let ratio = if z > 1e-6 { f / z } else { n };
        let x_out = (xe * f).min(1.0).max(x);
        let t_out = (t_scav + ratio * (temp - t_scav)).clamp(150.0, 4000.0);
        (x_out, t_out)
    }

    /// Latch injection: fuel, VIT timing, ignition delay and the Wiebe law of this cycle.
    fn inject(&mut self, b: &Boundary, c: &Ctx, p_soi: f64, t_soi: f64) {
        let p = &self.params;
        let j = self.injection;
        let soi = start_of_injection(p, b.fuel_index) + j.delay;
        let fuel = if b.fuel_per_cycle.is_finite() {
            b.fuel_per_cycle.max(0.0) * j.fuel_share
        } else {
            0.0
        };
        let id = ignition_delay(p, p_soi, t_soi, c.piston_speed);
        let ratio = (fuel / p.fuel_ref).max(0.05);
        self.rec.injected = true;
        self.rec.fuel = fuel;
        self.rec.soi = soi;
        self.rec.ignition_delay = id;
        self.rec.wiebe = DoubleWiebe {
            theta_z: TWO_PI + soi + id,
            tau: p.wiebe_tau,
            m1: p.wiebe_m1,
            phi_zd: p.wiebe_phi_zd * ratio.powf(p.phi_zd_fuel_exponent),
            m2: p.wiebe_m2,
            qd: p.wiebe_qd,
        };
    }

    /// Set this cylinder's injection faults from its next injection on: its fuel as a share of
    /// the boundary's (0..), and its start that much later, rad (0..).
    pub fn set_injection(&mut self, fuel_share: f64, delay: f64) {
        self.injection = Injection {
            fuel_share: fuel_share.max(0.0),
            delay: delay.max(0.0),
            ..self.injection
        };
    }

    /// Set this cylinder's exhaust valve leak, doc/MODEL.md (149): `share` (0..1) of the
    /// valve's seat flow area Cd pi d^2 / 4 open while the valve is shut.
    pub fn set_valve_leak(&mut self, share: f64) {
        let p = &self.params;
        let seat = p.valve_cd * PI / 4.0 * p.valve_diameter * p.valve_diameter;
        self.injection.leak_cda = seat * share.clamp(0.0, 1.0);
    }

    /// Advance by `dphi` rad of crank angle at the boundary `b`, in equal steps no larger than
    /// `params.max_step` (a step is split where a cycle ends). Returns what crossed the walls.
    pub fn advance(&mut self, dphi: f64, b: &Boundary) -> InstantFlows {
        self.advance_traced(dphi, b, None)
    }

    /// `advance`, recording pressure and temperature after every step in `trace` at the angle
    /// advanced plus the offset given with it.
    pub fn advance_traced(
        &mut self,
        dphi: f64,
        b: &Boundary,
        mut trace: Option<(&mut Trace, f64)>,
    ) -> InstantFlows {
        let mut fl = InstantFlows::default();
        if !(dphi.is_finite() && dphi > 0.0) {
            return fl;
        }
        let c = self.context(b);
        let n = (dphi / self.step_at(c.omega_true)).ceil().max(1.0);
        let h0 = dphi / n;
        // Between exhaust valve closing and opening (ports closed too) nothing flows: the step
        // may be `closed_step_factor` longer there.
        let closed_from = self.params.evc + c.valve_shift;
        let closed_to = TWO_PI + self.params.evo + c.valve_shift;
        let coarse = h0 * self.params.closed_step_factor.clamp(1.0, 3.0);
        let mut acc = [0.0; NACC];
        let slug0 = (self.y[SM], self.y[SH]);
        let mut left = dphi;
        while left > 1e-12 {
            let hmax = if self.phi >= closed_from
                && self.phi + coarse <= closed_to
                && !self.in_main_combustion(coarse)
            {
                coarse
            } else {
                h0
            };
            let h = hmax.min(left).min(3.0 * PI - self.phi).max(1e-12);
            if self.in_main_combustion(h) {
                // half steps where the heat release rate is steep
                self.step(0.5 * h, b, &c, &mut acc);
                if let Some((tr, off)) = trace.as_mut() {
                    tr.push(*off + dphi - left + 0.5 * h, self.pressure(), self.y[T]);
                }
                self.step(0.5 * h, b, &c, &mut acc);
            } else {
                self.step(h, b, &c, &mut acc);
            }
            left -= h;
            if let Some((tr, off)) = trace.as_mut() {
                tr.push(*off + dphi - left, self.pressure(), self.y[T]);
            }
            if self.phi >= 3.0 * PI - 1e-9 {
                self.finish_cycle();
            }
        }
        fl.dphi = dphi;
        fl.dt = dphi / c.omega;
        // what came from the scavenge receiver: the ports' net flow and what the slug kept;
        // enthalpies sensible, referred to 298.15 K (h of gas_props is not zero there)
        let a = |i: usize| acc[i - NS];
        fl.scav_mass_in = a(A_MSC) + self.y[SM] - slug0.0;
        fl.scav_enthalpy_in = a(A_HSC) + self.y[SH] - slug0.1 - H_AT_REF * fl.scav_mass_in;
        fl.exh_mass_out = a(A_MEX);
        fl.exh_enthalpy_out = a(A_HEX) - H_AT_REF * fl.exh_mass_out;
        fl.exh_outflow = a(A_MEXP);
        fl.exh_temperature = if fl.exh_outflow > 1e-12 {
            a(A_TEX) / fl.exh_outflow
        } else {
            self.y[T]
        };
        fl.torque = a(A_TQ) / dphi;
        fl.work = a(A_W);
        fl.fuel_mass =
            a(A_QF) / (self.params.lower_heating_value * self.params.combustion_efficiency);
        fl
    }

    /// Largest crank-angle step at speed `omega`, rad (see `CylinderParams::max_step`).
    pub fn step_at(&self, omega: f64) -> f64 {
        let p = &self.params;
        let s = (omega / p.step_reference_speed.max(1e-3)).clamp(0.5, 1.0);
        (p.max_step * s).max(1e-4)
    }

    /// The step (phi, phi + h] overlaps the start and first half of the diffusion burn.
    fn in_main_combustion(&self, h: f64) -> bool {
        let w = &self.rec.wiebe;
        self.rec.injected
            && self.rec.fuel > 0.0
            && self.phi + h > w.theta_z
            && self.phi < w.theta_z + w.tau.max(0.5 * w.phi_zd)
    }

    /// One Heun (RK2) step of `h` rad, with the events of the cycle recorded at its end.
    fn step(&mut self, h: f64, b: &Boundary, c: &Ctx, acc: &mut [f64; NACC]) {
        let phi0 = self.phi;
        let p0 = self.pressure();
        let t0 = self.y[T];
        let mut y0 = [0.0; NY];
        y0[..NS].copy_from_slice(&self.y);
        let kin0 = match self.kin_cache.0 {
            Some((phi, k)) if phi.to_bits() == phi0.to_bits() => k,
            _ => self.geom.at(phi0),
        };
        let (k1, hw, _) = self.rhs(phi0, &kin0, &y0, c, None);
        let mut y1 = y0;
        for i in 0..NY {
            y1[i] += h * k1[i];
        }
        y1[M] = y1[M].max(1e-6);
        y1[MB] = y1[MB].clamp(0.0, y1[M]);
        let kin1 = self.geom.at(phi0 + h);
        let (k2, _, v1) = self.rhs(phi0 + h, &kin1, &y1, c, Some(hw));
        for i in 0..NS {
            self.y[i] += 0.5 * h * (k1[i] + k2[i]);
        }
        self.y[M] = self.y[M].max(1e-6);
        self.y[T] = self.y[T].clamp(150.0, 4000.0);
        self.y[MB] = self.y[MB].clamp(0.0, self.y[M]);
        self.bound_slug();
        for i in 0..NACC {
            let d = 0.5 * h * (k1[i + NS] + k2[i + NS]);
            acc[i] += d;
            self.rec.acc[i] += d;
        }
        self.phi = phi0 + h;
        self.vol = v1;
        self.kin_cache = KinCache(Some((self.phi, kin1)));
        // injection starts within this step: latch it with p, T interpolated to the start
        let soi_phi = c.soi_phi;
        if !self.rec.injected && self.phi >= soi_phi {
            let s = ((soi_phi - phi0) / h).clamp(0.0, 1.0);
            let p_soi = p0 + s * (self.pressure() - p0);
            let t_soi = t0 + s * (self.y[T] - t0);
            self.inject(b, c, p_soi, t_soi);
        }
        self.last_step = h;
        let end = (self.phi, self.pressure());
        let (y, g, p) = (&self.y, &self.geom, &self.params);
        self.rec.latch((phi0, p0), end, y, g, p, c.valve_shift);
    }

    /// Keep the port slug physical after a step: nothing below a microgram, its burnt mass
    /// within its mass, and what exceeds SLUG_MAX_SHARE of the charge spilled into the
    /// scavenge receiver (the advance's fresh flow counts it as flowing back there).
    fn bound_slug(&mut self) {
        let y = &mut self.y;
        if y[SM] < 1e-9 {
            (y[SM], y[SH], y[SB]) = (0.0, 0.0, 0.0);
            return;
        }
        let cap = SLUG_MAX_SHARE * y[M];
        if y[SM] > cap {
            let keep = cap / y[SM];
            (y[SM], y[SH], y[SB]) = (cap, y[SH] * keep, y[SB] * keep);
        }
        y[SH] = y[SH].max(0.0);
        y[SB] = y[SB].clamp(0.0, y[SM]);
    }

    /// Close the cycle at BDC: results, composition memory, a fresh record.
    fn finish_cycle(&mut self) {
        let complete = self.cycles > 0 || !self.first_partial;
        let (y, g, p) = (&self.y, &self.geom, &self.params);
        self.last = self.rec.result(y, g, p, complete, self.last_step);
        let a = |i: usize| self.rec.acc[i - NS];
        if a(A_MEX) > 1e-9 {
            self.x_exh = (a(A_MBEX) / a(A_MEX)).clamp(0.0, 1.0);
        }
        self.cycles += 1;
        self.phi -= TWO_PI;
        self.rec = self.rec.next();
        self.start_cycle_record();
    }
}

impl Snapshot for Cylinder {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.params.visit(s);
        let g = &mut self.geom;
        for v in [
            &mut g.radius,
            &mut g.lambda,
            &mut g.piston_area,
            &mut g.clearance_volume,
            &mut g.swept_volume,
        ] {
            v.visit(s);
        }
        self.phase.visit(s);
        self.phi.visit(s);
        self.y.visit(s);
        self.vol.visit(s);
        self.x_exh.visit(s);
        self.rec.visit(s);
        self.last.visit(s);
        s.u64(&mut self.cycles);
        self.first_partial.visit(s);
        self.last_step.visit(s);
        self.woschni_factor.visit(s);
        self.kin_cache = KinCache(None);
    }
}
