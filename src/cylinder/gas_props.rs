//! Gas properties of the cylinder charge: a mixture of air and stoichiometric combustion products
//! of a CH1.8 fuel, described by the burnt-gas mass fraction x (0 = air, 1 = products),
//! doc/MODEL.md (86).
//!
//! cp(T) of each is a quadratic in T fitted to JANAF-based tables at 300, 1000 and 2000 K
//! (air 1005 / 1142 / 1249, products 1080 / 1260 / 1410 J/(kg K); frozen composition, no
//! dissociation), within about 2 % over 300-2500 K. Both have the gas constant of air
//! (`physics::gas::R_AIR`): the molar mass of stoichiometric CH1.8 products
//! (CO2 + 0.9 H2O + 5.45 N2) is 28.96 g/mol, as for air.
//! Internal energies are sensible, referred to 298.15 K, the reference of the heating value.

/// Gas constant of air and of the products, J/(kg K): the mean value engine's air.
pub use crate::physics::gas::R_AIR as R_GAS;
const T_REF: f64 = 298.15;
/// Specific enthalpy at 298.15 K, J/kg: u is zero there, h = u + R T is not; subtracted where
/// an enthalpy flow leaves for the receivers, whose energy is sensible from 298.15 K.
pub const H_AT_REF: f64 = R_GAS * T_REF;

// cp = a + b t + c t^2 with t = T / 1000 K
const AIR: [f64; 3] = [930.6, 263.6, -52.2];
const BURNT: [f64; 3] = [983.9, 339.1, -63.0];

#[inline]
fn cp_of(k: &[f64; 3], t: f64) -> f64 {
    k[0] + t * (k[1] + t * k[2])
}

/// Sensible internal energy from T_REF, J/kg: integral of cv = cp - R.
#[inline]
fn u_of(k: &[f64; 3], temp: f64) -> f64 {
    let prim = |tt: f64| {
        let t = tt * 1e-3;
        1e3 * t * ((k[0] - R_GAS) + t * (k[1] / 2.0 + t * k[2] / 3.0))
    };
    prim(temp) - prim(T_REF)
}

/// Properties of the charge at one temperature and composition.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Props {
    /// cv, J/(kg K).
    pub cv: f64,
    /// Sensible internal energy, J/kg.
    pub u: f64,
    /// u_products - u_air at this temperature, J/kg (du/dx).
    pub du_dx: f64,
    /// Ratio of specific heats.
    pub kappa: f64,
}

impl Props {
    /// Specific enthalpy, J/kg.
    #[inline]
    pub fn h(&self, temp: f64) -> f64 {
        self.u + R_GAS * temp
    }
}

/// Properties at temperature `temp` (K, clamped to 200-3500 K) and burnt fraction `x`.
#[inline]
pub fn props(temp: f64, x: f64) -> Props {
    let temp = temp.clamp(200.0, 3500.0);
    let x = x.clamp(0.0, 1.0);
    let t = temp * 1e-3;
    let cp = (1.0 - x) * cp_of(&AIR, t) + x * cp_of(&BURNT, t);
    let ua = u_of(&AIR, temp);
    let ub = u_of(&BURNT, temp);
    let cv = cp - R_GAS;
    Props {
        cv,
        u: ua + x * (ub - ua),
        du_dx: ub - ua,
        kappa: cp / cv,
    }
}

/// Specific enthalpy of a gas at `temp` and burnt fraction `x`, J/kg.
#[inline]
pub fn enthalpy(temp: f64, x: f64) -> f64 {
    props(temp, x).h(temp.clamp(200.0, 3500.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn air_values_and_consistency() {
        let p = props(300.0, 0.0);
        assert!((p.kappa - 1.40).abs() < 0.01, "{}", p.kappa);
        let p = props(1500.0, 1.0);
        assert!(p.kappa > 1.25 && p.kappa < 1.32, "{}", p.kappa);
        // cv is du/dT
        for &x in &[0.0, 0.4, 1.0] {
            let t = 900.0;
            let d = (props(t + 0.5, x).u - props(t - 0.5, x).u) / 1.0;
            assert!((d - props(t, x).cv).abs() < 1e-3);
        }
        assert!(props(T_REF, 0.3).u.abs() < 1e-9);
    }
}
