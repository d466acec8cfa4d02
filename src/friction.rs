//! Friction (31), (32): MAN B&W's fit p_f = k1 n + k2 n^2 (n in rpm), torque over all
//! cylinders N_cyl Vd p_f / (2 pi Nst).

use crate::params::*;
use std::f64::consts::PI;

/// Friction mean effective pressure, Pa.
#[inline]
pub fn fmep(omega: f64) -> f64 {
    let n = omega.max(0.0) * 30.0 / PI;
    FRICTION_K1 * n + FRICTION_K2 * n * n
}

/// Friction torque (32), N·m (zero at standstill; the shaft holds itself there).
#[inline]
pub fn torque(omega: f64) -> f64 {
    N_CYL * VD * fmep(omega) / (2.0 * PI * NST)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mechanical_efficiency_at_mcr() {
        let eta_m = MCR_TORQUE / (MCR_TORQUE + torque(MCR_SPEED));
        assert!(eta_m > 0.92 && eta_m < 0.96, "{eta_m}");
        assert_eq!(torque(0.0), 0.0);
    }
}
