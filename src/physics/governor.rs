//! PI speed governor, doc/MODEL.md (29), with a gain schedule (68), back-calculation
//! anti-windup (69), a scavenge-pressure (smoke) limiter (70), a torque limiter (71) and the
//! overspeed trip (72).
//!
//! P(t) = K_p (e + 1/T_i int e dt), e the speed error relative to MCR speed, K_p scheduled on
//! the speed below `Governor::schedule_speed` (`gain_schedule`). The integral is
//! kept as the state I (in rack units): u = K_p e + I, dI/dt = K_p/T_i e + (r - u)/T_i, where r
//! is u after the limits; the second term bleeds I back to the held rack whenever a limit
//! holds (no windup).

use crate::config::Prepared;
use crate::physics::bounds::clamp;
use crate::physics::mean_cylinder::air_per_cycle;

/// What the governor decides at one state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GovernorPoint {
    /// Rack after governor, limiters and trip.
    pub rack: f64,
    /// dI/dt of the integral state.
    pub integral_rate: f64,
}

/// Upper rack limit of the scavenge-pressure limiter: fuel for alpha = `smoke_alpha`.
#[inline]
pub fn scavenge_limit(omega: f64, p_im: f64, t_im: f64, s: &Prepared) -> f64 {
    let fuel = air_per_cycle(omega, p_im, t_im, s);
    (fuel * s.fig.smoke_rack_per_air).max(s.governor.smoke_floor)
}

/// Upper rack limit of the torque limiter at shaft speed `omega`.
#[inline]
pub fn torque_limit(omega: f64, s: &Prepared) -> f64 {
    let g = &s.governor;
    (g.torque_limit_a + g.torque_limit_b * omega.max(0.0) * s.fig.inv_rated_speed).min(g.rack_max)
}

/// Gain factor at shaft speed `omega`: 1 from `schedule_speed` up, falling with the square
/// of the speed below it. The fuel reaches the shaft only at each cylinder's next injection, up
/// to a firing interval (60 deg) after the rack moves: a delay that grows as 1/n in time, so
/// that with a fixed gain the loop loses its phase margin at low speed (the crank-angle engine
/// in closed coupling hunts; test `closed_coupling_holds_dead_slow_without_hunting`). Marine
/// electronic governors schedule their gain on the speed for this reason (doc/MODEL.md (68)).
/// The same delay, longer against the shaft's acceleration time on some engines than on the
/// reference, takes the engine's gain down with the square of that ratio (`governor_delay_factor`).
#[inline]
pub fn gain_schedule(omega: f64, s: &Prepared) -> f64 {
    let x = clamp(omega * s.fig.inv_schedule_speed, 0.0, 1.0);
    x * x * s.fig.governor_delay_factor
}

/// The governor. `enabled` false: rack = `fuel_index` (clamped), I tracks it (bumpless).
#[allow(clippy::too_many_arguments)]
#[inline]
pub fn governor(
    enabled: bool,
    gain: f64,
    integral_time: f64,
    integral: f64,
    setpoint: f64,
    omega: f64,
    fuel_index: f64,
    p_im: f64,
    t_im: f64,
    tripped: bool,
    s: &Prepared,
) -> GovernorPoint {
    let gv = &s.governor;
    let fuel_index = clamp(fuel_index, 0.0, gv.rack_max);
    let gain = gain * gain_schedule(omega, s);
    let e = (setpoint - omega) * s.fig.inv_rated_speed;
    let u = gain * e + integral;
    if !enabled {
        return GovernorPoint {
            rack: if tripped { 0.0 } else { fuel_index },
            integral_rate: (fuel_index - u) * s.fig.inv_tracking_time,
        };
    }
    let upper = fuel_index
        .min(scavenge_limit(omega, p_im, t_im, s))
        .min(torque_limit(omega, s));
    let r = clamp(u, 0.0, upper);
    // back-calculation with the tracking time equal to the integral time (69): K/T_i e +
    // (r - u)/T_i = (r - I)/T_i, so that a held rack is what the integral keeps
    GovernorPoint {
        rack: if tripped { 0.0 } else { r },
        integral_rate: (r - integral) / integral_time,
    }
}

/// The change of the integral that keeps the governor's output where it is when its
/// setpoint falls by `drop` (rad/s) at shaft speed `omega` (bumpless transfer, (69)).
#[inline]
pub fn setpoint_step(gain: f64, omega: f64, drop: f64, s: &Prepared) -> f64 {
    gain * gain_schedule(omega, s) * drop * s.fig.inv_rated_speed
}

/// Overspeed shutdown: trips above `EngineSpec::overspeed_trip` and latches, as on the engine's
/// safety system, until the speed is below `overspeed_reset` and the fuel demand `demand` has
/// been brought to stop (at or below `Governor::trip_reset_demand`); a self-resetting trip
/// would refire the engine into the next overspeed.
#[inline]
pub fn overspeed(tripped: bool, omega: f64, demand: f64, s: &Prepared) -> bool {
    if tripped {
        omega >= s.fig.overspeed_reset || demand > s.governor.trip_reset_demand
    } else {
        omega > s.fig.overspeed_trip
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_setpoint_step_taken_up_by_the_integral_leaves_the_rack() {
        let s = Prepared::default();
        let (w, before, after) = (
            0.5 * s.rated.speed,
            0.9 * s.rated.speed,
            0.4 * s.rated.speed,
        );
        let at = |integral: f64, setpoint: f64| {
            governor(
                true, 6.0, 2.0, integral, setpoint, w, 1.1, 3.5e5, 313.0, false, &s,
            )
            .rack
        };
        let shifted = 0.1 + setpoint_step(6.0, w, before - after, &s);
        assert!((at(shifted, after) - at(0.1, before)).abs() < 1e-12);
        // taken as it comes, the step leaves the rack at zero
        assert_eq!(at(0.1, after), 0.0);
    }

    #[test]
    fn a_held_rack_is_where_the_integral_settles() {
        let s = Prepared::default();
        let at = |integral: f64| {
            governor(
                true,
                6.0,
                2.0,
                integral,
                s.rated.speed,
                0.5 * s.rated.speed,
                0.6,
                3.5e5,
                313.0,
                false,
                &s,
            )
        };
        // a large error: a limit holds the rack, the integral moves to it and stays there
        let held = at(0.1).rack;
        assert!(held > 0.1 && held <= 0.6);
        assert!(at(0.1).integral_rate > 0.0 && at(held + 0.2).integral_rate < 0.0);
        assert!(at(held).integral_rate.abs() < 1e-12);
        assert_eq!(at(held).rack, held);
    }

    #[test]
    fn limits_and_anti_windup() {
        let s = Prepared::default();
        let mcr_speed = s.rated.speed;
        // Large positive error: rack at the fuel index limit, integral bleeds towards it.
        let g = governor(
            true,
            6.0,
            2.0,
            5.0,
            mcr_speed,
            0.5 * mcr_speed,
            0.8,
            3.5e5,
            313.0,
            false,
            &s,
        );
        assert_eq!(g.rack, 0.8);
        assert!(g.integral_rate < 0.0);
        // Low boost: the scavenge limiter holds.
        let g = governor(
            true,
            6.0,
            2.0,
            1.0,
            mcr_speed,
            0.9 * mcr_speed,
            1.1,
            1.2e5,
            310.0,
            false,
            &s,
        );
        assert!(
            (g.rack - scavenge_limit(0.9 * mcr_speed, 1.2e5, 310.0, &s)).abs() < 1e-12
                && g.rack < 1.0
        );
        // Trip cuts the fuel, even with the governor off.
        assert_eq!(
            governor(false, 6.0, 2.0, 0.0, 0.0, 0.0, 1.0, 1e5, 300.0, true, &s).rack,
            0.0
        );
        assert!(overspeed(false, 1.08 * mcr_speed, 1.0, &s));
        assert!(!overspeed(false, 1.06 * mcr_speed, 1.0, &s));
        assert!(overspeed(true, 1.02 * mcr_speed, 0.0, &s));
        // latched while the handle still asks for fuel, reset with the handle at stop
        assert!(overspeed(true, 0.99 * mcr_speed, 0.6, &s));
        assert!(!overspeed(true, 0.99 * mcr_speed, 0.0, &s));
        assert!(torque_limit(0.0, &s) < torque_limit(mcr_speed, &s));
    }
}
