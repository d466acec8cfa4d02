//! Whether an engine can be stepped as it stands: valid parameters, the surrogate's weights
//! where it is chosen, and states inside the physical envelope. A state restored from bytes
//! (an FMU state from an importer) passes this before it is used: a finite but absurd value
//! (a cylinder at a crank angle of -1e125 rad) would otherwise stall the integrator.

use crate::params::{MCR_SPEED, TC_SPEED_REF};
use crate::Engine;
use std::f64::consts::PI;

/// Envelopes, generous against anything the model reaches itself (overspeed guard, surge,
/// standstill, ambient corners); a value outside is corruption, not operation.
const SPEED_MAX: f64 = 3.0 * MCR_SPEED;
const TC_SPEED_MAX: f64 = 3.0 * TC_SPEED_REF;
const PRESSURE: (f64, f64) = (1.0e3, 5.0e7);
const TEMPERATURE: (f64, f64) = (100.0, 5000.0);

fn within(name: &str, x: f64, (lo, hi): (f64, f64)) -> Result<(), String> {
    if (lo..=hi).contains(&x) {
        Ok(())
    } else {
        Err(format!("{name} = {x} is outside {lo}..{hi}"))
    }
}

impl Engine {
    /// Whether `other` carries the same cylinder calibration. It is fixed per build (no user
    /// parameter sets it), so a restored state with another one is corrupt or from another
    /// version, and could not be stepped sanely.
    pub fn same_calibration(&self, other: &Engine) -> bool {
        let (a, b) = (self.cylinders().bank(), other.cylinders().bank());
        (0..6).all(|i| a.cylinder(i).params == b.cylinder(i).params)
    }

    /// Whether the engine can run as configured and as it stands.
    pub fn validate(&self) -> Result<(), String> {
        self.params.validate()?;
        self.surrogate_ready()?;
        let x = self.state();
        within("shaft speed", x.omega, (0.0, SPEED_MAX))?;
        within("crank angle", x.theta, (0.0, 2.0 * PI))?;
        within("turbocharger speed", x.omega_tc, (0.0, TC_SPEED_MAX))?;
        within("scavenge pressure", x.p_im, PRESSURE)?;
        within("exhaust receiver pressure", x.p_em, PRESSURE)?;
        within("scavenge temperature", x.t_im, TEMPERATURE)?;
        within("exhaust receiver temperature", x.t_em, TEMPERATURE)?;
        for i in 0..6 {
            self.cylinders().bank().cylinder(i).check()?;
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::snapshot::{from_bytes, to_bytes};
    use crate::{Engine, EngineParams};

    #[test]
    fn a_running_engine_is_valid_and_an_absurd_restored_state_is_not() {
        let mut e = Engine::new(EngineParams::default());
        e.step(2.0);
        assert_eq!(e.validate(), Ok(()));
        // the last word of the snapshot belongs to the cylinders or the surrogate's figures;
        // scan the body for words whose corruption the check must catch
        let good = to_bytes(&e);
        let mut caught = 0;
        for k in 0..(good.len() - 20) / 8 {
            let mut b = good.clone();
            b[20 + 8 * k..28 + 8 * k].copy_from_slice(&(-1e125f64).to_bits().to_le_bytes());
            let mut f = e.clone();
            if from_bytes(&mut f, &b).is_ok() && f.validate().is_err() {
                caught += 1;
            }
        }
        assert!(caught > 20, "{caught}");
    }
}
