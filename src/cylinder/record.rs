//! What a cylinder latches and accumulates within its running cycle, and the cycle's results
//! made from them at its end, doc/MODEL.md (102)-(104). The state and accumulator layout of
//! the cylinder's integration is declared here, beside the accumulators it indexes.

use super::cycle::CycleResult;
use super::gas_props::props;
use super::wiebe::DoubleWiebe;
use crate::config::CylinderParams;
use crate::physics::kinematics::Geometry;
use crate::snapshot::{Slots, Snapshot};
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;
// state: the charge, then the port slug (doc/MODEL.md (154)): gas the cylinder pushed out into
// its ports, which its next inflow takes back first
pub(super) const NS: usize = 6;
pub(super) const M: usize = 0;
pub(super) const T: usize = 1;
pub(super) const MB: usize = 2;
pub(super) const SM: usize = 3; // slug mass
pub(super) const SH: usize = 4; // slug enthalpy (h of gas_props)
pub(super) const SB: usize = 5; // slug burnt mass
                                // accumulators (integrated, not fed back)
pub(super) const A_MSC: usize = 6; // mass in through the ports (net)
pub(super) const A_HSC: usize = 7; // enthalpy in through the ports (net)
pub(super) const A_MEX: usize = 8; // mass out through the valve (net)
pub(super) const A_HEX: usize = 9; // enthalpy out through the valve (net)
pub(super) const A_MBEX: usize = 10; // burnt gas out through the valve (net)
pub(super) const A_MEXP: usize = 11; // mass out through the valve (outflow only)
pub(super) const A_TEX: usize = 12; // integral of T dm over the outflow
pub(super) const A_W: usize = 13; // p dV
pub(super) const A_QW: usize = 14; // wall heat
pub(super) const A_QF: usize = 15; // heat release
pub(super) const A_TQ: usize = 16; // torque integral over phi
pub(super) const NY: usize = 17;
pub(super) const NACC: usize = NY - NS;

/// What is latched or recorded within the running cycle.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub(super) struct CycleRecord {
    pub(super) injected: bool,
    pub(super) fuel: f64,
    pub(super) wiebe: DoubleWiebe,
    pub(super) soi: f64,
    pub(super) ignition_delay: f64,
    pub(super) evc_done: bool,
    pub(super) evo_done: bool,
    pub(super) trapped_mass: f64,
    pub(super) trapped_pressure: f64,
    pub(super) trapped_temperature: f64,
    pub(super) trapped_burnt: f64,
    /// Reference state of Woschni's motored pressure (at EVC).
    pub(super) p_ref: f64,
    pub(super) v_ref: f64,
    pub(super) t_ref: f64,
    /// Burnt fraction at exhaust valve opening (the old charge's composition).
    pub(super) x_evo: f64,
    pub(super) p_max: f64,
    pub(super) phi_p_max: f64,
    pub(super) p_before_max: f64,
    pub(super) p_after_max: f64,
    pub(super) t_max: f64,
    pub(super) p_tdc: f64,
    pub(super) p_c1: f64,
    pub(super) v_c1: f64,
    pub(super) p_c2: f64,
    pub(super) v_c2: f64,
    pub(super) c1_done: bool,
    pub(super) c2_done: bool,
    pub(super) start_mass: f64,
    pub(super) start_energy: f64,
    pub(super) acc: [f64; NACC],
}

impl CycleRecord {
    /// Latch the events crossed in the step from (phi0, p0) to (phi1, p1], the state `y` at
    /// its end.
    pub(super) fn latch(
        &mut self,
        (phi0, p0): (f64, f64),
        (phi1, p1): (f64, f64),
        y: &[f64; NS],
        geom: &Geometry,
        params: &CylinderParams,
        valve_shift: f64,
    ) {
        let lerp = |e: f64| p0 + (p1 - p0) * (e - phi0) / (phi1 - phi0);
        let within = |e: f64| e > phi0 && e <= phi1;
        let r = self;
        if !r.evc_done && phi1 >= params.evc + valve_shift {
            r.evc_done = true;
            r.trapped_mass = y[M];
            r.trapped_pressure = p1;
            r.trapped_temperature = y[T];
            r.trapped_burnt = y[MB];
            r.p_ref = p1;
            r.v_ref = geom.at(phi1).volume;
            r.t_ref = y[T];
        }
        if !r.evo_done && phi1 >= TWO_PI + params.evo + valve_shift {
            r.evo_done = true;
            r.x_evo = (y[MB] / y[M]).clamp(0.0, 1.0);
        }
        if within(TWO_PI) {
            r.p_tdc = lerp(TWO_PI);
        }
        if r.injected {
            let e2 = r.wiebe.theta_z;
            let e1 = e2 - 10f64.to_radians();
            if !r.c1_done && phi1 >= e1 {
                r.c1_done = true;
                let e = e1.max(phi0);
                r.p_c1 = lerp(e);
                r.v_c1 = geom.at(e).volume;
            }
            if !r.c2_done && phi1 >= e2 {
                r.c2_done = true;
                let e = e2.max(phi0);
                r.p_c2 = lerp(e);
                r.v_c2 = geom.at(e).volume;
            }
        }
        // peak pressure with its neighbours, for a parabolic refinement
        if p1 > r.p_max {
            r.p_before_max = p0;
            r.p_max = p1;
            r.phi_p_max = phi1;
            r.p_after_max = -1.0;
        } else if r.p_after_max < 0.0 {
            r.p_after_max = p1;
        }
        r.t_max = r.t_max.max(y[T]);
    }

    /// The cycle's results at its end (BDC), the state `y` there; `complete`: it ran from its
    /// start; `last_step`: the integration step, rad (the peak's refinement).
    pub(super) fn result(
        &self,
        y: &[f64; NS],
        geom: &Geometry,
        params: &CylinderParams,
        complete: bool,
        last_step: f64,
    ) -> CycleResult {
        let (p, r) = (params, self);
        let a = |i: usize| r.acc[i - NS];
        let vd = geom.swept_volume;
        let fuel = a(A_QF) / (p.lower_heating_value * p.combustion_efficiency);
        let m = y[M];
        let x = (y[MB] / m).clamp(0.0, 1.0);
        let u_end = m * props(y[T], x).u;
        // parabolic refinement of the peak from three equally spaced samples
        let (pm, p0, pp) = (r.p_before_max, r.p_max, r.p_after_max);
        let (mut p_max, mut phi_max) = (p0, r.phi_p_max);
        let den = pm - 2.0 * p0 + pp;
        if pp >= 0.0 && den < 0.0 {
            let d = (0.5 * (pm - pp) / den).clamp(-0.5, 0.5);
            p_max = p0 - 0.25 * (pm - pp) * d;
            phi_max += d * last_step;
        }
        let p_comp = if r.injected && r.c1_done && r.c2_done && r.wiebe.theta_z < TWO_PI {
            let n = (r.p_c2 / r.p_c1).ln() / (r.v_c1 / r.v_c2).ln().max(1e-9);
            r.p_c2 * (r.v_c2 / geom.clearance_volume).powf(n.clamp(1.0, 1.6))
        } else {
            r.p_tdc
        };
        let air = r.trapped_mass - r.trapped_burnt;
        let stoich = p.stoich_air_fuel * r.fuel;
        let work = a(A_W);
        let energy_in = a(A_QF) - a(A_QW) - work + a(A_HSC) - a(A_HEX);
        CycleResult {
            complete,
            p_max,
            angle_p_max: phi_max - TWO_PI,
            p_comp,
            imep: work / vd,
            work,
            eta_indicated: if fuel > 0.0 {
                work / (fuel * p.lower_heating_value)
            } else {
                0.0
            },
            trapped_mass: r.trapped_mass,
            trapped_pressure: r.trapped_pressure,
            trapped_temperature: r.trapped_temperature,
            trapped_air: air,
            lambda_trapped: if stoich > 0.0 { air / stoich } else { 0.0 },
            residual_fraction: if r.x_evo > 1e-9 {
                (r.trapped_burnt / r.trapped_mass.max(1e-9) / r.x_evo).clamp(0.0, 1.0)
            } else {
                0.0
            },
            t_max: r.t_max,
            scavenge_mass_in: a(A_MSC),
            exhaust_mass_out: a(A_MEX),
            fuel_mass: fuel,
            exhaust_temperature: if a(A_MEXP) > 0.0 {
                a(A_TEX) / a(A_MEXP)
            } else {
                0.0
            },
            mean_torque: a(A_TQ) / TWO_PI,
            wall_heat: a(A_QW),
            heat_release: a(A_QF),
            soi: r.soi,
            ignition_delay: r.ignition_delay,
            start_of_combustion: r.wiebe.theta_z - TWO_PI,
            mass_change: r.start_mass - m,
            energy_defect: u_end - r.start_energy - energy_in,
        }
    }

    /// A fresh record for the next cycle, keeping Woschni's reference state and the old
    /// charge's composition.
    pub(super) fn next(&self) -> CycleRecord {
        CycleRecord {
            p_ref: self.p_ref,
            v_ref: self.v_ref,
            t_ref: self.t_ref,
            x_evo: self.x_evo,
            ..CycleRecord::default()
        }
    }
}

impl Snapshot for CycleRecord {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.injected.visit(s);
        self.fuel.visit(s);
        let w = &mut self.wiebe;
        for v in [
            &mut w.theta_z,
            &mut w.tau,
            &mut w.m1,
            &mut w.phi_zd,
            &mut w.m2,
            &mut w.qd,
        ] {
            v.visit(s);
        }
        self.soi.visit(s);
        self.ignition_delay.visit(s);
        self.evc_done.visit(s);
        self.evo_done.visit(s);
        for v in [
            &mut self.trapped_mass,
            &mut self.trapped_pressure,
            &mut self.trapped_temperature,
            &mut self.trapped_burnt,
            &mut self.p_ref,
            &mut self.v_ref,
            &mut self.t_ref,
            &mut self.x_evo,
            &mut self.p_max,
            &mut self.phi_p_max,
            &mut self.p_before_max,
            &mut self.p_after_max,
            &mut self.t_max,
            &mut self.p_tdc,
            &mut self.p_c1,
            &mut self.v_c1,
            &mut self.p_c2,
            &mut self.v_c2,
        ] {
            v.visit(s);
        }
        self.c1_done.visit(s);
        self.c2_done.visit(s);
        self.start_mass.visit(s);
        self.start_energy.visit(s);
        self.acc.visit(s);
    }
}
