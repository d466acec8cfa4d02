//! Turbocharger rotor (14): J_tc d(omega_tc)/dt = eta_m Tq_t - Tq_c, written with powers so
//! that it stays defined at standstill, plus a small bearing drag that stops a coasting rotor.

use crate::params::*;

/// d(omega_tc)/dt, rad/s^2, from turbine power `p_t` and compressor power `p_c` (W).
#[inline]
pub fn acceleration(p_t: f64, p_c: f64, omega_tc: f64) -> f64 {
    let w = omega_tc.max(0.0);
    let net_torque = (TC_MECH_EFF * p_t - p_c) / w.max(TC_SPEED_FLOOR) - TC_DRAG * w;
    let a = net_torque / TC_INERTIA;
    // A stopped rotor does not turn backwards.
    if w <= 0.0 {
        a.max(0.0)
    } else {
        a
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn balance_and_standstill() {
        assert!(acceleration(1.0e6, TC_MECH_EFF * 1.0e6, 0.0) == 0.0);
        assert!(acceleration(0.0, 1.0e6, 0.0) == 0.0);
        assert!(acceleration(0.0, 0.0, 1000.0) < 0.0);
        assert!(acceleration(2.0e6, 1.0e6, 1000.0) > 0.0);
    }
}
