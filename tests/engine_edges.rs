//! Physics at the edges of the operating envelope, through the Engine API (and a few through
//! the FMU): load rejection with overspeed trip, stall, fuel cut, start from standstill, the
//! surge region, extreme ambient conditions, starts and reversals. Every output of every step is
//! checked: finite, and physical (pressures > 0, temperatures above the coldest boundary minus a
//! margin, no fuel while the shaft turns against its cams, rack within its limits).

mod common;
mod readme_section;

use marine_diesel::config::{CylinderCoupling, CylinderModel};
use marine_diesel::engine::CylinderQuantity;
use marine_diesel::snapshot::{Slots, Snapshot};
use marine_diesel::{Engine, EngineParams, Outputs};

use marine_diesel::config::EngineSpec;
/// Rated (MCR) speed of the default engine, rad/s.
fn mcr_speed() -> f64 {
    EngineSpec::default().rated.speed
}
/// Rated (MCR) torque of the default engine, N·m.
fn mcr_torque() -> f64 {
    EngineSpec::default().rated_torque()
}
/// Overspeed trip speed of the default engine, rad/s.
fn overspeed_trip() -> f64 {
    EngineSpec::default().overspeed_trip()
}
/// Overspeed reset speed of the default engine, rad/s.
fn overspeed_reset() -> f64 {
    EngineSpec::default().overspeed_reset()
}
/// Rack end stop of the default engine.
fn rack_max() -> f64 {
    EngineSpec::default().governor.rack_max
}

const RPM: f64 = std::f64::consts::PI / 30.0;

/// Every number among the outputs, by visiting them as a snapshot does.
fn numbers(o: &Outputs) -> Vec<f64> {
    struct Collect(Vec<f64>);
    impl Slots for Collect {
        fn f64(&mut self, v: &mut f64) {
            self.0.push(*v);
        }
        fn bool(&mut self, _: &mut bool) {}
        fn u64(&mut self, _: &mut u64) {}
    }
    let mut c = Collect(Vec::new());
    o.clone().visit(&mut c);
    c.0
}

/// Temperatures may not fall more than this below the coldest boundary (ambient air or
/// cooling water); the turbine's outlet may fall further by at most an isentropic expansion
/// from the exhaust receiver's pressure (cool air through the turbine in a run-down).
const T_MARGIN: f64 = 30.0;

/// (p_b / p_em)^((k - 1) / k) of air, the coldest gas the turbine can expand.
fn isentropic_ratio(p_b: f64, p_em: f64) -> f64 {
    (p_b / p_em.max(p_b)).powf(0.4 / 1.4)
}

/// Panics with the time and the offending output unless `o` is finite and physical.
fn check(e: &Engine, what: &str) {
    check_with(e, what, T_MARGIN)
}

fn check_with(e: &Engine, what: &str, t_margin: f64) {
    let o = e.outputs();
    let p = &e.params;
    let t = e.time();
    assert!(
        numbers(&o).iter().all(|x| x.is_finite()),
        "{what}, t = {t}: non-finite output {o:?}"
    );
    let t_low = p.ambient_temperature.min(p.cooling_water_temperature) - t_margin;
    let temps = [
        ("scavenge", o.scavenge_temperature),
        ("exhaust receiver", o.exhaust_receiver_temperature),
        ("turbine outlet", o.turbine_outlet_temperature),
        ("cylinder exhaust", o.cylinder_exhaust_temperature),
        ("compressor outlet", o.compressor_outlet_temperature),
        ("intercooler outlet", o.intercooler_outlet_temperature),
    ];
    for (name, x) in temps {
        let floor = if name == "turbine outlet" {
            t_low * isentropic_ratio(p.ambient_pressure, o.exhaust_receiver_pressure)
        } else {
            t_low
        };
        assert!(x > floor, "{what}, t = {t}: {name} temperature {x} K");
    }
    for (name, x) in [
        ("scavenge", o.scavenge_pressure),
        ("exhaust receiver", o.exhaust_receiver_pressure),
    ] {
        assert!(x > 0.0, "{what}, t = {t}: {name} pressure {x} Pa");
    }
    // the shaft turns the way its cams are set, or stops for a reversal
    let cams = if o.astern { -1.0 } else { 1.0 };
    assert!(
        o.shaft_speed * cams >= 0.0 || o.fuel_mass_flow == 0.0,
        "{what}, t = {t}: shaft {} with fuel against the cams",
        o.shaft_speed
    );
    assert!(o.turbocharger_speed >= 0.0, "{what}, t = {t}: TC speed");
    assert!(
        (0.0..=rack_max()).contains(&o.fuel_index_actual),
        "{what}, t = {t}: rack {}",
        o.fuel_index_actual
    );
    assert!(o.fuel_mass_flow >= 0.0, "{what}, t = {t}: fuel flow");
    assert!(o.compressor_pressure_ratio > 0.0, "{what}, t = {t}: pi_c");
}

/// Step `e` for `seconds` in steps of `dt`, checking after each; `f` sees every step.
fn run(e: &mut Engine, seconds: f64, dt: f64, what: &str, mut f: impl FnMut(&Engine)) {
    let n = (seconds / dt).round() as usize;
    for _ in 0..n {
        e.step(dt);
        check(e, what);
        f(e);
    }
}

fn governor_off() -> EngineParams {
    EngineParams {
        governor_enabled: false,
        ..EngineParams::default()
    }
}

/// Every cylinder model and coupling.
const EVERY_MODEL: [(CylinderModel, CylinderCoupling); 4] = [
    (CylinderModel::MeanValue, CylinderCoupling::Open),
    (CylinderModel::Surrogate, CylinderCoupling::Open),
    (CylinderModel::CrankAngle, CylinderCoupling::Open),
    (CylinderModel::CrankAngle, CylinderCoupling::Closed),
];

/// An engine of `p` in `model` and `coupling`, with the shipped surrogate weights loaded.
fn engine_in(model: CylinderModel, coupling: CylinderCoupling, p: EngineParams) -> Engine {
    let mut e = Engine::new(EngineParams {
        cylinder_model: model,
        cylinder_coupling: coupling,
        ..p
    });
    if model == CylinderModel::Surrogate {
        let weights = concat!(env!("CARGO_MANIFEST_DIR"), "/build/resources/pressure.mdnn");
        e.load_surrogate(&std::fs::read(weights).unwrap()).unwrap();
    }
    e
}

#[test]
fn load_rejection_with_the_governor_off_trips_at_107_percent_and_cuts_fuel() {
    let mut e = Engine::new(governor_off());
    check(&e, "start");
    // The propeller leaves the water: only friction is left.
    e.params.propeller_law_load = false;
    let (mut max, mut trips, mut first_trip_speed) = (0.0f64, 0, None);
    let mut was = false;
    run(&mut e, 120.0, 0.05, "load rejection", |e| {
        let o = e.outputs();
        max = max.max(o.shaft_speed);
        if o.overspeed_trip {
            assert_eq!(o.fuel_index_actual, 0.0, "fuel cut while tripped");
            assert_eq!(o.fuel_mass_flow, 0.0);
            if !was {
                trips += 1;
                first_trip_speed.get_or_insert(o.shaft_speed);
            }
        } else {
            assert!(o.shaft_speed <= overspeed_trip() * 1.001 || !was);
        }
        was = o.overspeed_trip;
    });
    let first = first_trip_speed.expect("the overspeed trip acted");
    eprintln!(
        "load rejection, governor off: max {:.1} rpm ({:.1} % MCR), first trip at {:.1} rpm, {trips} trips in 120 s",
        max / RPM,
        100.0 * max / mcr_speed(),
        first / RPM
    );
    // The trip acts where the speed crosses 107 % inside a sub-step; by the sub-step's end the
    // fuel cut has taken back a little of the speed.
    assert!(
        (first - overspeed_trip()).abs() < 0.005 * overspeed_trip(),
        "tripped at {first}"
    );
    assert!(max < 1.12 * mcr_speed(), "overshoot beyond the trip: {max}");
    assert!(trips >= 1);
}

#[test]
fn overspeed_trip_through_the_fmu() {
    use common::*;
    let i = Inst::new("overspeed");
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(
        i.set_bool(&[vr("governorEnabled"), vr("propellerLawLoad")], &[0, 0]),
        OK
    );
    assert_eq!(i.exit_init(), OK);
    assert_eq!(i.set_real(&[vr("fuelIndex")], &[0.8]), OK);
    let trip = vr("overspeedTrip");
    let (mut tripped_at, mut max, mut reset_at) = (None, 0.0f64, None);
    let mut latched = false;
    for k in 0..1200 {
        assert_eq!(i.step(k as f64 * 0.05, 0.05), OK);
        let n = i.real("shaftSpeed");
        max = max.max(n);
        let (s, b) = i.get_bool(&[trip]);
        assert_eq!(s, OK);
        if b[0] == 1 {
            assert_eq!(i.real("fuelIndexActual"), 0.0, "fuel cut reported");
            tripped_at.get_or_insert(n);
            if n < 0.98 * overspeed_reset() && !latched {
                // still tripped below the reset speed: the handle goes to stop
                latched = true;
                assert_eq!(i.set_real(&[vr("fuelIndex")], &[0.0]), OK);
            }
        } else if tripped_at.is_some() {
            reset_at.get_or_insert(n);
        }
    }
    let n = tripped_at.expect("overspeedTrip output became true");
    // tripped where the speed crossed 107 % (inside a sub-step: the speed reported after it
    // may be a little lower)
    assert!(
        (n - overspeed_trip()).abs() < 0.005 * overspeed_trip() && max < 1.12 * mcr_speed(),
        "{n} {max}"
    );
    // The trip latches below 100 % of MCR until the handle is at stop, then resets.
    assert!(latched, "the trip did not latch");
    let r = reset_at.expect("overspeedTrip reset");
    assert!(r < overspeed_reset(), "reset at {r}");
}

#[test]
fn stall_under_a_load_beyond_the_engine_comes_to_rest_and_stays_there() {
    for (load, what) in [
        (2.0 * mcr_torque(), "2 x MCR torque"),
        (1.0e7, "the FMU's largest load input"),
    ] {
        let mut e = Engine::new(EngineParams::default());
        e.inputs.load_torque = load;
        let mut stopped_at = None;
        run(&mut e, 120.0, 0.1, what, |e| {
            if e.outputs().shaft_speed == 0.0 {
                stopped_at.get_or_insert(e.time());
            }
        });
        let t = stopped_at.unwrap_or_else(|| panic!("{what}: engine did not stop"));
        // At rest it stays at rest: a load does not turn the shaft backwards.
        run(&mut e, 60.0, 0.1, what, |e| {
            assert_eq!(e.outputs().shaft_speed, 0.0, "{what}: moved after stopping");
        });
        eprintln!("stall under {what}: at rest after {t:.1} s");
    }
}

#[test]
fn a_driving_load_overspeeds_the_shaft_to_its_guard_without_nan() {
    // A negative load of the FMU's largest magnitude (the propeller windmilling the engine
    // at 9 x MCR torque): the trip cuts fuel and the speed is held by the state guard.
    // Unfired, the cylinders pump cool air at up to 2.5 x MCR speed through a turbine at a
    // high expansion ratio, whose outlet then lies up to ~35 K below ambient: allow 100 K.
    let mut e = Engine::new(EngineParams::default());
    e.inputs.load_torque = -1.0e7;
    let mut tripped = false;
    for _ in 0..600 {
        e.step(0.1);
        check_with(&e, "driving load", 100.0);
        tripped |= e.outputs().overspeed_trip;
    }
    assert!(tripped);
    assert!(e.outputs().shaft_speed > overspeed_trip());
    e.inputs.load_torque = 0.0;
    for _ in 0..3000 {
        e.step(0.1);
        check_with(&e, "driving load removed", 100.0);
    }
    assert!(e.outputs().shaft_speed < 1.1 * mcr_speed());
}

#[test]
fn fuel_cut_runs_the_engine_down() {
    let mut e = Engine::new(governor_off());
    e.inputs.fuel_index = 0.0;
    let mut last = e.outputs().shaft_speed;
    run(&mut e, 300.0, 0.1, "fuel cut", |e| {
        let o = e.outputs();
        assert_eq!(o.fuel_mass_flow, 0.0);
        assert!(o.shaft_speed <= last + 1e-12, "speed rose without fuel");
        last = o.shaft_speed;
    });
    let o = e.outputs();
    eprintln!(
        "fuel cut: {:.2} rpm, TC {:.0} rpm, scavenge {:.3} bar after 300 s",
        o.shaft_speed / RPM,
        o.turbocharger_speed / RPM,
        o.scavenge_pressure / 1e5
    );
    assert!(o.shaft_speed < 0.2 * mcr_speed());
}

/// After a fuel cut the engine comes to rest and the scavenge receiver vents back through the
/// surging compressor, slowly (0.27 bar above ambient 50 s after the cut, 0.02 bar after 10 min):
/// with the shaft at rest no air leaves through the cylinders in the mean value model, where a
/// real receiver also vents within seconds through the ports of cylinders stopped with their
/// exhaust valve open.
#[test]
fn scavenge_receiver_vents_to_ambient_at_standstill() {
    let mut e = Engine::new(governor_off());
    e.inputs.fuel_index = 0.0;
    run(&mut e, 600.0, 0.1, "fuel cut to standstill", |_| {});
    let o = e.outputs();
    assert_eq!(o.shaft_speed, 0.0);
    let excess = o.scavenge_pressure - e.params.ambient_pressure;
    assert!(
        excess.abs() < 0.05e5,
        "scavenge receiver {:.3} bar above ambient after 10 min at rest",
        excess / 1e5
    );
}

/// Below the ignition speed no fuel is injected: with the starting air valve closed an engine
/// at rest stays at rest whatever the fuel index or governor demand.
#[test]
fn no_restart_from_standstill_with_the_starting_air_closed() {
    for governor in [false, true] {
        let mut p = EngineParams {
            governor_enabled: governor,
            initial_speed: 0.0,
            ..EngineParams::default()
        };
        p.propeller_law_load = true;
        let mut e = Engine::new(p);
        check(&e, "at rest");
        e.inputs.fuel_index = if governor { 1.0 } else { 0.3 };
        e.inputs.speed_setpoint = 105.0 * RPM;
        run(&mut e, 60.0, 0.1, "start attempt", |e| {
            let o = e.outputs();
            assert_eq!(o.shaft_speed, 0.0, "governor {governor}");
            assert_eq!(o.fuel_mass_flow, 0.0);
            assert_eq!(o.starting_air_mass_flow, 0.0);
        });
    }
}

/// A start as on the engine: from rest with the starting air valve open and the governor set
/// to dead slow, the air turns the engine to its cut-out speed, the fuel takes over (combustion
/// is fully in at 16 rpm) and the governor holds the setpoint; the air stops at the cut-out.
/// In every cylinder model. Printed: time to the cut-out speed and the air used.
#[test]
fn starts_from_rest_on_starting_air() {
    let mut quoted = String::new();
    for (model, coupling) in EVERY_MODEL {
        let at_rest = EngineParams {
            initial_speed: 0.0,
            ..EngineParams::default()
        };
        let mut e = engine_in(model, coupling, at_rest);
        let cut_out = e.params.starting_air_cut_out_speed;
        e.inputs.speed_setpoint = 40.0 * RPM;
        e.inputs.starting_air_valve = 1.0;
        let (mut air, mut t_cut, mut fired) = (0.0, f64::NAN, false);
        let what = format!("start, {model:?} {coupling:?}");
        let (dt, steps) = (0.02, 3000);
        let mut last_3_s = 0.0;
        for k in 0..steps {
            e.step(dt);
            check(&e, &what);
            for i in 1..=6 {
                let p = e.cylinder_output(i, marine_diesel::engine::CylinderQuantity::Pressure);
                assert!(
                    p.is_finite() && p >= 0.0,
                    "{what}: cylinder {i} pressure {p}"
                );
            }
            let o = e.outputs();
            air += o.starting_air_mass_flow * dt;
            if t_cut.is_nan() && o.shaft_speed >= cut_out {
                t_cut = e.time();
            }
            fired |= o.fuel_mass_flow > 0.0;
            if o.shaft_speed > cut_out + 1.5 * RPM {
                assert_eq!(
                    o.starting_air_mass_flow, 0.0,
                    "{what}: air above the cut-out"
                );
            }
            if k >= steps - 150 {
                last_3_s += o.shaft_speed / 150.0;
            }
        }
        let line = format!(
            "{what}: cut-out speed {:.0} rpm after {t_cut:.2} s, {air:.1} kg of air; \
             {:.2} rpm over the last 3 of 60 s",
            cut_out / RPM,
            last_3_s / RPM
        );
        println!("{line}");
        quoted.push_str(&line);
        quoted.push('\n');
        assert!(fired && t_cut < 5.0, "{what}: cut-out reached at {t_cut} s");
        assert!(air > 0.0 && air < 50.0, "{what}: {air} kg of air");
        assert!(
            (last_3_s / (40.0 * RPM) - 1.0).abs() < 0.01,
            "{what}: {} rpm",
            last_3_s / RPM
        );
        let o = e.outputs();
        assert_eq!(o.starting_air_mass_flow, 0.0);
    }
    readme_section::hold(
        "start",
        &readme_section::fenced(&quoted),
        "cargo test --release --test engine_edges starts_from_rest",
    );
}

/// Turning on air with no fuel (as before a start, to blow the cylinders through): the engine
/// runs up to the starting air's cut-out and hovers there, and comes to rest once the valve is
/// closed.
#[test]
fn air_run_hovers_at_the_cut_out_and_stops_when_the_valve_closes() {
    let mut e = Engine::new(EngineParams {
        initial_speed: 0.0,
        cylinder_model: CylinderModel::MeanValue,
        ..EngineParams::default()
    });
    let cut_out = e.params.starting_air_cut_out_speed;
    e.inputs.fuel_index = 0.0;
    e.inputs.starting_air_valve = 1.0;
    run(&mut e, 30.0, 0.05, "air run", |_| {});
    let n = e.outputs().shaft_speed;
    let line = format!(
        "air run: {:.2} rpm (cut-out {:.0} rpm)",
        n / RPM,
        cut_out / RPM
    );
    println!("{line}");
    assert!(n > cut_out && n < cut_out + 1.0 * RPM, "{} rpm", n / RPM);
    assert_eq!(e.outputs().fuel_mass_flow, 0.0);
    e.inputs.starting_air_valve = 0.0;
    run(&mut e, 120.0, 0.05, "valve closed", |_| {});
    assert_eq!(e.outputs().shaft_speed, 0.0);
    readme_section::hold(
        "air-run",
        &readme_section::fenced(&line),
        "cargo test --release --test engine_edges air_run",
    );
}

#[test]
fn surge_region_on_fuel_steps_and_load_rejection_stays_finite() {
    let mut surged = 0usize;
    // Fuel step down from MCR, governor off.
    let mut e = Engine::new(governor_off());
    e.inputs.fuel_index = 0.2;
    run(&mut e, 60.0, 0.02, "fuel step 1.0 -> 0.2", |e| {
        surged += usize::from(e.outputs().surge);
    });
    // And straight back up.
    e.inputs.fuel_index = 1.1;
    run(&mut e, 60.0, 0.02, "fuel step 0.2 -> 1.1", |e| {
        surged += usize::from(e.outputs().surge);
    });
    // Full load rejection with the governor on.
    let mut e = Engine::new(EngineParams::default());
    e.params.propeller_law_load = false;
    run(&mut e, 60.0, 0.02, "load rejection, governor on", |e| {
        surged += usize::from(e.outputs().surge);
    });
    eprintln!("surge region: {surged} steps of 20 ms flagged surge in 180 s of steps");
}

/// The corners of the ambient parameter ranges of the FMU's variable table.
fn corners() -> Vec<(f64, f64, f64)> {
    use marine_diesel::fmu::table;
    let range = |n: &str| {
        let (lo, hi) = table().by_name(n).unwrap().range();
        [lo.unwrap(), hi.unwrap()]
    };
    let mut out = Vec::new();
    for ta in range("ambientTemperature") {
        for pa in range("ambientPressure") {
            for tw in range("coolingWaterTemperature") {
                out.push((ta, pa, tw));
            }
        }
    }
    out
}

#[test]
fn extreme_ambient_conditions_stay_physical() {
    for (ta, pa, tw) in corners() {
        let what = format!("T_amb {ta} K, p_amb {pa} Pa, T_cw {tw} K");
        let p = EngineParams {
            ambient_temperature: ta,
            ambient_pressure: pa,
            cooling_water_temperature: tw,
            ..EngineParams::default()
        };
        let mut e = Engine::new(p.clone());
        check(&e, &what);
        for n in [105.0, 60.0, 30.0, 105.0] {
            e.inputs.speed_setpoint = n * RPM;
            run(&mut e, 60.0, 0.1, &what, |_| {});
        }
        e.params.propeller_law_load = false;
        run(&mut e, 30.0, 0.1, &what, |_| {});
        let mut g = Engine::new(EngineParams {
            governor_enabled: false,
            ..p
        });
        g.inputs.fuel_index = 0.0;
        run(&mut g, 30.0, 0.1, &what, |_| {});
        g.inputs.fuel_index = 1.1;
        run(&mut g, 60.0, 0.1, &what, |_| {});
    }
}

#[test]
fn extreme_ambient_conditions_through_the_fmu() {
    use common::*;
    for (ta, pa, tw) in corners() {
        let i = Inst::new("ambient");
        assert_eq!(i.setup(0.0), OK);
        assert_eq!(i.enter_init(), OK);
        let vrs = [
            vr("ambientTemperature"),
            vr("ambientPressure"),
            vr("coolingWaterTemperature"),
        ];
        assert_eq!(i.set_real(&vrs, &[ta, pa, tw]), OK);
        assert_eq!(i.exit_init(), OK, "{ta} {pa} {tw}");
        assert_eq!(i.set_real(&[vr("speedSetpoint")], &[6.0]), OK);
        i.run(0.0, 0.5, 60);
        let (s, v) = i.get_real(&output_vrs(true));
        assert_eq!(s, OK);
        assert!(v.iter().all(|x| x.is_finite()), "{ta} {pa} {tw}: {v:?}");
    }
}

/// Crash stop and back: at MCR the telegraph goes to half astern (-50 rpm) with the starting
/// air valve open. The reversing gear shifts at once and fuel stops (the shaft turns against
/// the cams), the propeller and friction slow the shaft, below the cut-out the starting air
/// brakes it, turns it astern and fuel takes over astern; then the same back to 50 rpm ahead.
/// In every cylinder model. Printed: the times and the air used.
#[test]
fn crash_stop_to_astern_and_back_ahead() {
    let mut quoted = String::new();
    for (model, coupling) in EVERY_MODEL {
        let mut e = engine_in(model, coupling, EngineParams::default());
        let what = format!("crash stop, {model:?} {coupling:?}");
        e.inputs.starting_air_valve = 1.0;
        let dt = 0.02;
        for (set, label) in [(-50.0, "astern"), (50.0, "ahead")] {
            e.inputs.speed_setpoint = set * RPM;
            let t0 = e.time();
            let (mut t_stop, mut t_fuel, mut air) = (f64::NAN, f64::NAN, 0.0);
            let (mut last_5_s, mut power_5_s) = (0.0, 0.0);
            let steps = 4000;
            for k in 0..steps {
                e.step(dt);
                check(&e, &what);
                let o = e.outputs();
                if e.time() - t0 > 0.1 {
                    // the gear follows the telegraph from the next grid point (50 ms)
                    assert_eq!(o.astern, set < 0.0, "{what}: reversing gear");
                }
                let along = o.shaft_speed * set.signum();
                if t_stop.is_nan() && along >= 0.0 {
                    t_stop = e.time() - t0;
                }
                if t_stop.is_nan() && e.time() - t0 > 0.1 {
                    assert_eq!(o.fuel_mass_flow, 0.0, "{what}: fuel against the cams");
                }
                if t_fuel.is_nan() && !t_stop.is_nan() && o.fuel_mass_flow > 0.0 {
                    t_fuel = e.time() - t0;
                }
                air += o.starting_air_mass_flow * dt;
                for i in 1..=6 {
                    let p = e.cylinder_output(i, CylinderQuantity::Pressure);
                    assert!(
                        p.is_finite() && p >= 0.0,
                        "{what}: cylinder {i} pressure {p}"
                    );
                }
                if k >= steps - 250 {
                    last_5_s += o.shaft_speed / 250.0;
                    power_5_s += o.brake_power / 250.0;
                }
            }
            let o = e.outputs();
            let line = format!(
                "{what}, to {label} {set} rpm: stopped after {t_stop:.1} s, fuel from {t_fuel:.1} s, \
                 {air:.1} kg of air; {:.2} rpm and {:.0} kW over the last 5 of 80 s",
                last_5_s / RPM,
                power_5_s / 1e3
            );
            println!("{line}");
            quoted.push_str(&line);
            quoted.push('\n');
            assert!(
                t_stop < 30.0 && t_fuel < t_stop + 5.0,
                "{what}: {t_stop} s, {t_fuel} s"
            );
            assert!(
                (last_5_s / (set * RPM) - 1.0).abs() < 0.01,
                "{what}: {} rpm",
                last_5_s / RPM
            );
            assert!(o.brake_power > 0.0 && o.sfoc > 0.0, "{what}: {o:?}");
        }
    }
    readme_section::hold(
        "crash-stop",
        &readme_section::fenced(&quoted),
        "cargo test --release --test engine_edges crash_stop",
    );
}

/// Astern the crank turns back and the cylinders fire in the reverse order, 1-6-2-4-3-5
/// (ahead 1-5-3-4-2-6): the order in which the six cylinder pressures peak over a revolution,
/// in the crank-angle and the surrogate models.
#[test]
fn astern_the_cylinders_fire_in_the_reverse_order() {
    let order = |e: &mut Engine| {
        let mut peak = [(0.0f64, 0.0f64); 6];
        let dt = 0.002;
        let rev = 2.0 * std::f64::consts::PI / e.outputs().shaft_speed.abs();
        for _ in 0..(rev / dt) as usize {
            e.step(dt);
            for (i, p) in peak.iter_mut().enumerate() {
                let v = e.cylinder_output(i + 1, CylinderQuantity::Pressure);
                if v > p.0 {
                    *p = (v, e.time());
                }
            }
        }
        let mut cyl: Vec<usize> = (1..=6).collect();
        cyl.sort_by(|a, b| peak[a - 1].1.total_cmp(&peak[b - 1].1));
        // rotated to start at cylinder 1
        let k = cyl.iter().position(|&c| c == 1).unwrap();
        cyl.rotate_left(k);
        cyl
    };
    for model in [CylinderModel::CrankAngle, CylinderModel::Surrogate] {
        let slow = EngineParams {
            initial_speed: 50.0 * RPM,
            ..EngineParams::default()
        };
        let mut e = engine_in(model, CylinderCoupling::Open, slow);
        assert_eq!(order(&mut e), [1, 5, 3, 4, 2, 6], "{model:?} ahead");
        e.inputs.starting_air_valve = 1.0;
        e.inputs.speed_setpoint = -50.0 * RPM;
        e.step(60.0);
        assert!((e.outputs().shaft_speed / (-50.0 * RPM) - 1.0).abs() < 0.02);
        assert_eq!(order(&mut e), [1, 6, 2, 4, 3, 5], "{model:?} astern");
    }
}

/// `cylinder_samples` (every quantity of every cylinder, each cylinder computed once) gives
/// what `cylinder_output` gives value by value, bit for bit, between grid points and at them,
/// ahead and astern, in every model.
#[test]
fn cylinder_samples_equal_the_values_read_one_by_one() {
    for (model, coupling) in EVERY_MODEL {
        let mut e = engine_in(model, coupling, EngineParams::default());
        let mut samples = [[0.0; CylinderQuantity::COUNT]; 7];
        for k in 0..400 {
            if k == 200 {
                e.inputs.starting_air_valve = 1.0;
                e.inputs.speed_setpoint = -50.0 * RPM;
            }
            e.step(0.013);
            e.cylinder_samples(&mut samples);
            for (n, s) in samples.iter().enumerate() {
                for q in CylinderQuantity::ALL {
                    let one = e.cylinder_output(n + 1, q);
                    assert_eq!(
                        s[q as usize].to_bits(),
                        one.to_bits(),
                        "{model:?} {coupling:?} step {k} cylinder {} {q:?}",
                        n + 1
                    );
                }
            }
        }
    }
}
