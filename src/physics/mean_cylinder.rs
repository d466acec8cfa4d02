//! The cylinders in the mean, doc/MODEL.md (1)-(6), (45), (46): air flow (1), fuel flow (2),
//! excess air (3), indicated efficiency (4), indicated torque (5), exhaust temperature (6).

use crate::config::Prepared;
use crate::physics::bounds::clamp;
use crate::physics::gas::R_AIR;
use crate::physics::nozzle::flow_function;
use crate::physics::turbine::LINEAR_BAND;

/// Isentropic exponent of the scavenge air through the engine's orifice (155).
const AIR_K: f64 = 1.4;
use std::f64::consts::PI;

/// Mean cylinder quantities at one state.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CylinderPoint {
    /// Air into the cylinders (1), kg/s.
    pub air_flow: f64,
    /// Fuel flow (2), kg/s.
    pub fuel_flow: f64,
    /// Fuel per cylinder per cycle actually burnt, kg.
    pub fuel_per_cycle: f64,
    /// Excess air coefficient (3) (capped at 99 with no fuel).
    pub alpha: f64,
    /// Equivalence ratio of the gas leaving the cylinders (fuel / air x L0 over all air).
    pub exhaust_phi: f64,
    /// Indicated efficiency (4).
    pub eta_i: f64,
    /// Indicated torque (5), N·m.
    pub torque: f64,
    /// Temperature of the gas leaving the cylinders (6), K.
    pub exhaust_temperature: f64,
}

/// Volumetric (delivery) coefficient eta_v of (1) at shaft speed `omega`.
#[inline]
pub fn eta_v(omega: f64, s: &Prepared) -> f64 {
    let d = &s.delivery;
    // the quadratic is held at its peak below the speed where it peaks (about 81 rpm)
    let x = (1.0 - omega.max(0.0) * s.fig.inv_rated_speed).min(s.fig.eta_v_x_peak);
    d.eta_v * (1.0 + d.eta_v_slope * x + d.eta_v_curve * x * x)
}

/// Air per cylinder per cycle, kg: eta_v p_im Vd / (R T_im), (1) without the cycle rate.
#[inline]
pub fn air_per_cycle(omega: f64, p_im: f64, t_im: f64, s: &Prepared) -> f64 {
    eta_v(omega, s) * p_im * (s.fig.swept_volume / R_AIR) / t_im
}

/// Below this share of the rated speed the air per cycle (155) is held at its value there:
/// the flow through the engine falls to zero with the speed (none through a stopped engine).
pub const SCAVENGE_RAMP: f64 = 0.1;

/// Air through the engine per cylinder and cycle, kg, doc/MODEL.md (155): its ports and
/// valves as one orifice of area `scavenge_area` between the scavenge receiver (`p_im`,
/// `t_im`) and the exhaust receiver (`p_em`), the flow shared over the cycles.
#[inline]
pub fn scavenge_air(omega: f64, p_im: f64, t_im: f64, p_em: f64, s: &Prepared) -> f64 {
    let (psi, _) = flow_function(p_em / p_im, AIR_K, LINEAR_BAND);
    let x = 1.0 - omega.max(0.0) * s.fig.inv_rated_speed;
    let d = &s.delivery;
    let area = d.scavenge_area * (1.0 + (d.scavenge_area_slope + d.scavenge_area_curve * x) * x).max(0.1);
    let flow = area * p_im * psi / (R_AIR * t_im).sqrt();
    let rpm = omega.max(SCAVENGE_RAMP * s.rated.speed) * (30.0 / PI);
    flow / (rpm * s.fig.cycles_per_rpm)
}

/// Combustion share 0..1 by speed: no ignition below `ignition_speed`.
#[inline]
pub fn ignition(omega: f64, s: &Prepared) -> f64 {
    let lo = s.combustion.ignition_speed;
    clamp((omega - lo) * s.fig.inv_ignition_span, 0.0, 1.0)
}

/// Speed part of (4), n in rpm.
#[inline]
pub fn eta_i_speed(n: f64, s: &Prepared) -> f64 {
    let f = &s.fig;
    (f.eta_i_a1 + f.eta_i_a2 * n + f.eta_i_a3 * n * n).max(0.05)
}

/// The cylinders at speed `omega` (rad/s), rack `rack`, with `air_cyc` kg of air per cylinder
/// and cycle at the scavenge temperature `t_im`.
#[inline]
pub fn cylinders(omega: f64, rack: f64, air_cyc: f64, t_im: f64, s: &Prepared) -> CylinderPoint {
    let (c, l0) = (&s.combustion, s.cylinder.stoich_air_fuel);
    let omega = omega.max(0.0);
    let n = omega * (30.0 / PI);
    // Cycles per second of all cylinders: N_cyl n / (60 Nst).
    let cycles = n * s.fig.cycles_per_rpm;
    let air_cyc = air_cyc.max(1e-9);
    let fuel_cyc = rack.max(0.0) * c.fuel_per_cycle_ref * ignition(omega, s);
    // 1/alpha of (3), defined with no fuel.
    let inv_alpha = fuel_cyc * l0 * s.delivery.scavenging / air_cyc;
    let alpha = if inv_alpha > 1.0 / 99.0 {
        1.0 / inv_alpha
    } else {
        99.0
    };
    // (4) with a5 = -2: (1 - a4 / alpha^2), floored at zero (far past the smoke limit).
    let eta_i = eta_i_speed(n, s) * (1.0 - c.eta_i_a4 * inv_alpha * inv_alpha).max(0.0);
    // (5): T_i = eta_i H_u m_fuel / omega = eta_i H_u m_f N_cyl / (2 pi Nst).
    let torque = eta_i * fuel_cyc * s.fig.torque_per_fuel;
    // (6): T_e = T_im + K / (1 + L0 alpha) = T_im + K inv_alpha / (inv_alpha + L0).
    let exhaust_temperature = t_im + c.exhaust_constant * inv_alpha / (inv_alpha + l0);
    CylinderPoint {
        air_flow: air_cyc * cycles,
        fuel_flow: fuel_cyc * cycles,
        fuel_per_cycle: fuel_cyc,
        alpha,
        exhaust_phi: fuel_cyc * l0 / air_cyc,
        eta_i,
        torque,
        exhaust_temperature,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cylinders(omega: f64, rack: f64, p_im: f64, t_im: f64) -> CylinderPoint {
        let s = Prepared::default();
        super::cylinders(omega, rack, air_per_cycle(omega, p_im, t_im, &s), t_im, &s)
    }

    fn mcr_speed() -> f64 {
        Prepared::default().rated.speed
    }

    fn eta_v(omega: f64) -> f64 {
        super::eta_v(omega, &Prepared::default())
    }

    #[test]
    fn design_point_values() {
        let c = cylinders(mcr_speed(), 1.0, 3.55e5, 313.0);
        assert!(c.air_flow > 27.0 && c.air_flow < 31.0, "air {}", c.air_flow);
        assert!(c.alpha > 1.8 && c.alpha < 2.6, "alpha {}", c.alpha);
        assert!(c.eta_i > 0.48 && c.eta_i < 0.56, "eta_i {}", c.eta_i);
        assert!(c.exhaust_temperature > 600.0 && c.exhaust_temperature < 750.0);
    }

    #[test]
    fn delivery_rises_towards_part_load_and_holds_below_its_peak() {
        let rpm = PI / 30.0;
        let mut last = eta_v(110.0 * rpm);
        for n in (0..=105).rev() {
            let e = eta_v(f64::from(n) * rpm);
            assert!(
                e >= last - 1e-12 && e.is_finite(),
                "{n} rpm: {e} after {last}"
            );
            last = e;
        }
        // held: dead slow and standstill pass as much air per cycle as the peak (~81 rpm)
        assert_eq!(eta_v(0.0), eta_v(60.0 * rpm));
        assert!(eta_v(0.0) > 1.1 * eta_v(mcr_speed()));
    }

    #[test]
    fn efficiency_rises_with_excess_air_and_no_fuel_is_defined() {
        let rich = cylinders(mcr_speed(), 1.0, 2.0e5, 313.0);
        let lean = cylinders(mcr_speed(), 1.0, 4.0e5, 313.0);
        assert!(lean.eta_i > rich.eta_i && lean.alpha > rich.alpha);
        let none = cylinders(mcr_speed(), 0.0, 3.0e5, 313.0);
        assert_eq!(none.torque, 0.0);
        assert_eq!(none.exhaust_temperature, 313.0);
        let stopped = cylinders(0.0, 1.0, 1.0e5, 300.0);
        assert_eq!(stopped.torque, 0.0);
        assert_eq!(stopped.air_flow, 0.0);
    }
}
