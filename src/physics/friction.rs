//! Friction, doc/MODEL.md (31), (32): MAN B&W's fit p_f = k1 n + k2 n^2 (n in rpm) plus a small Coulomb
//! part, torque over all cylinders N_cyl Vd p_f / (2 pi Nst).

use crate::config::Prepared;
use std::f64::consts::PI;

/// Friction mean effective pressure, Pa.
#[inline]
pub fn fmep(omega: f64, s: &Prepared) -> f64 {
    let f = &s.friction;
    let omega = omega.max(0.0);
    let n = omega * (30.0 / PI);
    f.p0 * (omega * s.fig.inv_friction_ramp).min(1.0)
        + s.fig.friction_k1 * n
        + s.fig.friction_k2 * n * n
}

/// Friction torque (32), N·m (zero at standstill; the shaft holds itself there).
#[inline]
pub fn torque(omega: f64, s: &Prepared) -> f64 {
    fmep(omega, s) * s.fig.friction_torque_per_fmep
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mechanical_efficiency_at_mcr() {
        let s = Prepared::default();
        let (tq, w) = (s.rated_torque(), s.rated.speed);
        let eta_m = tq / (tq + torque(w, &s));
        assert!(eta_m > 0.92 && eta_m < 0.96, "{eta_m}");
        assert_eq!(torque(0.0, &s), 0.0);
        // The Coulomb part: friction does not vanish with the speed.
        assert!(fmep(s.friction.ramp_speed, &s) >= s.friction.p0);
        let p105 = fmep(w, &s);
        assert!((p105 - s.friction.rated_fmep).abs() < 1.0, "{p105}");
    }
}
