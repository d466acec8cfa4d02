//! The engine room's view of the engine: the heat balance of the steady propeller law from the
//! mean value model's flows and temperatures (doc/MODEL.md (132)-(139)), its split at MCR
//! beside the published heat balance of a MAN B&W two-stroke, and the cooling circuits'
//! temperatures it gives (140)-(142) beside an MC list's normal values.

mod readme_section;

use marine_diesel::config::{CoolingSupply, ThermalParams};
use marine_diesel::engine::steady_state;
use marine_diesel::physics::gas;
use marine_diesel::physics::thermal::{self, HeatBalance, HeatInputs};
use marine_diesel::{Engine, EngineParams};
use std::f64::consts::PI;

const RPM: f64 = PI / 30.0;
const C0: f64 = 273.15;

/// The heat balance of engine `e` as it stands, from its outputs and data.
fn balance(e: &Engine, p: &ThermalParams) -> HeatBalance {
    let o = e.outputs();
    let s = e.spec();
    let ep = &e.params;
    let t_a = ep.ambient_temperature;
    let phi = o.fuel_mass_flow * s.cylinder.stoich_air_fuel / o.cylinder_air_flow.max(1e-9);
    // the rotor's powers from the enthalpy changes across its wheels
    let cp_c = gas::cp_air(0.5 * (o.compressor_outlet_temperature + t_a));
    let w_c = o.compressor_mass_flow * cp_c * (o.compressor_outlet_temperature - t_a);
    let t_em = o.exhaust_receiver_temperature;
    // the turbine's own outlet: the bypass's gas taken out of the mixture after it
    let (m_t, m_b) = (o.turbine_mass_flow, o.exhaust_bypass_flow);
    let t_to = ((m_t + m_b) * o.turbine_outlet_temperature - m_b * t_em) / m_t;
    let cp_t = gas::exhaust(0.5 * (t_em + t_to), phi).cp;
    let w_t = m_t * cp_t * (t_em - t_to);
    let h = HeatInputs {
        fuel_flow: o.fuel_mass_flow,
        lower_heating_value: s.cylinder.lower_heating_value,
        brake_power: o.brake_power,
        indicated_power: o.indicated_power,
        compressor_power: w_c,
        turbine_power: w_t,
        ambient_temperature: t_a,
        compressor_flow: o.compressor_mass_flow,
        compressor_outlet_temperature: o.compressor_outlet_temperature,
        cooler_outlet_temperature: o.intercooler_outlet_temperature,
        scavenge_wall_heat: s.receivers.scavenge_ua
            * (o.scavenge_temperature - ep.cooling_water_temperature),
        cylinder_air_flow: o.cylinder_air_flow,
        scavenge_temperature: o.scavenge_temperature,
        cylinder_gas_flow: o.exhaust_gas_flow,
        cylinder_exhaust_temperature: o.cylinder_exhaust_temperature,
        exhaust_phi: phi,
        exhaust_wall_heat: s.receivers.exhaust_ua * (t_em - t_a),
        after_tc_flow: m_t + m_b,
        after_tc_temperature: o.turbine_outlet_temperature,
    };
    thermal::heat_balance(&h, p)
}

fn steady(load: f64) -> Engine {
    let n = 105.0 * load.cbrt();
    let (e, r) = steady_state(&EngineParams::default(), n * RPM);
    assert!(r.converged, "no steady state at {load}: {r:?}");
    e
}

/// The heat balance of a MAN B&W two-stroke at nominal MCR, ISO ambient, shares of the fuel
/// energy: shaft, air cooler, exhaust, jacket water, lube oil, radiation. MAN Diesel, "Thermo
/// Efficiency System (TES) for Reduction of Fuel Consumption and CO2 Emission", Fig. 1
/// (12K98ME/MC, standard engine); see doc/sources/engine-room-data.md, 1.1.
const MAN_12K98: [f64; 6] = [0.493, 0.165, 0.255, 0.052, 0.029, 0.006];
const NAMES: [&str; 6] = [
    "brake power",
    "air cooler",
    "exhaust after turbine",
    "jacket water",
    "lube oil",
    "radiation",
];

#[test]
fn the_heat_balance_closes_on_the_propeller_law() {
    let p = ThermalParams::default();
    for load in [0.25, 0.5, 0.75, 1.0] {
        let b = balance(&steady(load), &p);
        let rel = b.unaccounted() / b.fuel;
        let sh = b.shares().map(|x| format!("{:.1}", 100.0 * x));
        eprintln!(
            "{:>3.0} % load: fuel {:.0} kW, shares % [brake, cooler, exhaust, jacket, oil, radiation] {sh:?}, unaccounted {:+.2} %",
            100.0 * load,
            b.fuel / 1e3,
            100.0 * rel
        );
        assert!(rel.abs() < 0.01, "{load}: {rel}");
        assert!(b.shares().iter().all(|&x| x >= 0.0), "{load}: {b:?}");
    }
}

/// Every shipped engine from its files, at MCR in the FMU's defaults (mean value model),
/// settled for a minute: (its file's name, the engine).
fn shipped_engines_at_mcr() -> Vec<(&'static str, Engine)> {
    use marine_diesel::config::{file, CylinderModel};
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("engines");
    ["6S60MC", "7S80ME-C9", "8S50MC-C"]
        .into_iter()
        .map(|name| {
            let (_, spec) = file::load(&dir.join(format!("{name}.toml"))).unwrap();
            let params = EngineParams {
                cylinder_model: CylinderModel::MeanValue,
                ..EngineParams::of(&spec)
            };
            let mut e = Engine::with_spec(spec, params).unwrap();
            e.step(60.0);
            (name, e)
        })
        .collect()
}

/// Every shipped engine at MCR in the FMU's defaults (mean value model, settled): the heat
/// balance's split from its outputs beside MAN's published one, printed and held in the README.
/// What the sources grade A or B: about half the fuel energy on the shaft (review in IJMCR 8
/// (2020): 48-51 %), about a quarter in the exhaust (TES paper, text). The 7S80ME-C9.2, whose
/// air and gas path is calibrated to its measured pressures and temperatures, takes every row
/// within 2 points of MAN's figure (the radiation row is matched on the reference by the valve
/// housings' share, doc/MODEL.md (138)); the others, whose exhaust temperatures no measurement
/// fixes, within 4 points, their jacket water and lube oil within a factor of 2.
#[test]
fn the_split_at_mcr_beside_the_published_heat_balance() {
    let mut text = String::from("% of the fuel energy      ");
    let mut rows: Vec<String> = NAMES.iter().map(|n| format!("{n:<26}")).collect();
    for (name, e) in shipped_engines_at_mcr() {
        let (rel, sh) = closure_of_outputs(&e);
        assert!(rel.abs() < 0.01, "{name}: unaccounted {rel}");
        text += &format!("{name:>11}");
        for (i, row) in rows.iter_mut().enumerate() {
            *row += &format!("{:>11.1}", 100.0 * sh[i]);
            let off = (sh[i] - MAN_12K98[i]).abs();
            let tol = if name == "7S80ME-C9" { 0.02 } else { 0.04 };
            assert!(off < tol, "{name} {}: {} of fuel", NAMES[i], sh[i]);
        }
        assert!((0.47..0.52).contains(&sh[0]), "{name} brake {}", sh[0]);
        for i in 3..5 {
            let r = sh[i] / MAN_12K98[i];
            assert!(
                (0.5..2.0).contains(&r),
                "{name} {}: {} of fuel",
                NAMES[i],
                sh[i]
            );
        }
    }
    text += "  MAN 12K98ME/MC\n";
    for (row, man) in rows.iter().zip(MAN_12K98) {
        text += &format!("{row}{:>16.1}\n", 100.0 * man);
    }
    println!("{text}");
    readme_section::hold(
        "heat-split",
        &readme_section::fenced(&text),
        "cargo test --release --test engine_room the_split_at_mcr",
    );
}

#[test]
fn cooling_circuits_at_mcr_read_an_mc_lists_normal_values() {
    let (p, c) = (ThermalParams::default(), CoolingSupply::default());
    let e = steady(1.0);
    let b = balance(&e, &p);
    let n = e.spec().layout.cylinders;
    let q = thermal::cylinder_jacket_heat(&b, 1.0 / n as f64, n, &p);
    let jw = thermal::jacket_steady(q, n, &c) - C0;
    let lo = thermal::lube_oil_steady(b.lube_oil, &c) - C0;
    let cw_in = e.params.cooling_water_temperature;
    let cw = thermal::cooler_water_outlet(cw_in, b.air_cooler, &p) - C0;
    let (tau_jw, tau_lo) = thermal::time_constants(n, &p, &c);
    eprintln!(
        "MCR: jacket water out {jw:.1} degC (list 80-85), lube oil out {lo:.1} degC (list 50-60), \
         cooler water {:.1} -> {cw:.1} degC; time constants jacket {tau_jw:.0} s, oil {tau_lo:.0} s",
        cw_in - C0
    );
    // the MC list's normal values at MCR (Busan Express guidance list, items of jacket water
    // outlet per cylinder and lube oil outlet)
    assert!((80.0..=85.0).contains(&jw), "jacket outlet {jw}");
    assert!((50.0..=60.0).contains(&lo), "lube oil outlet {lo}");
    assert!(
        cw > cw_in - C0 && cw < cw_in - C0 + 20.0,
        "cooler water outlet {cw}"
    );
}

/// The engine's own heat balance outputs at a settled state (engine/room.rs).
fn closure_of_outputs(e: &Engine) -> (f64, [f64; 6]) {
    let o = e.outputs();
    let terms = [
        o.brake_power,
        o.heat_to_air_cooler,
        o.exhaust_energy_flow,
        o.heat_to_jacket_water,
        o.heat_to_lube_oil,
        o.radiation_heat,
    ];
    let f = o.fuel_energy_flow;
    ((f - terms.iter().sum::<f64>()) / f, terms.map(|x| x / f))
}

#[test]
fn the_engines_heat_outputs_close_in_every_cylinder_model() {
    use marine_diesel::config::CylinderModel;
    let mut lines = vec![];
    for model in [
        CylinderModel::MeanValue,
        CylinderModel::CrankAngle,
        CylinderModel::Surrogate,
    ] {
        let p = EngineParams {
            cylinder_model: model,
            ..EngineParams::default()
        };
        let mut e = Engine::new(p);
        if e.validate().is_err() {
            // the surrogate needs its weights (shipped with the FMU)
            continue;
        }
        e.step(20.0);
        let (rel, sh) = closure_of_outputs(&e);
        let line = format!(
            "{model:?}: shares % {:?}, unaccounted {:+.3} %",
            sh.map(|x| (1000.0 * x).round() / 10.0),
            100.0 * rel
        );
        eprintln!("{line}");
        assert!(rel.abs() < 0.01, "{line}");
        lines.push(line);
    }
    assert!(lines.len() >= 2);
}

/// The engine at MCR after `t` s with the faults and parameters of `set`.
fn run(t: f64, set: impl FnOnce(&mut Engine)) -> Engine {
    let mut e = Engine::new(EngineParams {
        cylinder_model: marine_diesel::config::CylinderModel::MeanValue,
        ..EngineParams::default()
    });
    set(&mut e);
    e.step(t);
    e
}

#[test]
fn a_fouled_cooler_slows_the_engine_down_until_reset() {
    let rated = 105.0 * RPM;
    let mut e = run(0.0, |e| e.inputs.faults.air_cooler_fouling = 1.0);
    let (mut t_alarm, mut t_slow, mut t_max) = (None, None, 0.0f64);
    for k in 1..=60 {
        e.step(0.5);
        let o = e.outputs();
        t_max = t_max.max(o.scavenge_temperature);
        let t = 0.5 * k as f64;
        if o.alarm_scavenge_temperature && t_alarm.is_none() {
            t_alarm = Some(t);
        }
        if o.slowdown && t_slow.is_none() {
            t_slow = Some(t);
        }
    }
    let o = e.outputs();
    eprintln!(
        "air cooler fully fouled at MCR: scavenge air up to {:.1} degC, alarm after {t_alarm:?} s, slowdown after {t_slow:?} s",
        t_max - C0
    );
    let (ta, ts) = (t_alarm.unwrap(), t_slow.unwrap());
    assert!(ta < ts && o.slowdown && !o.shutdown);
    assert!(
        t_max
            > e.params
                .safety
                .scavenge_temperature
                .slowdown
                .unwrap()
                .set_point
    );
    // the slowdown holds the speed at 40 % of MCR speed, the engine's setpoint untouched
    e.step(120.0);
    let n = e.outputs().shaft_speed / rated;
    eprintln!("slowdown: {:.1} % of MCR speed after 150 s", 100.0 * n);
    assert!((n - 0.40).abs() < 0.02, "{n}");
    assert_eq!(e.inputs.speed_setpoint, rated);
    // the cause gone, the slowdown stands until the reset
    e.inputs.faults.air_cooler_fouling = 0.0;
    e.step(60.0);
    let o = e.outputs();
    assert!(!o.alarm_scavenge_temperature && o.slowdown);
    e.inputs.alarm_reset = true;
    e.step(1.0);
    e.inputs.alarm_reset = false;
    assert!(!e.outputs().slowdown);
    e.step(120.0);
    let n = e.outputs().shaft_speed / rated;
    assert!(
        (n - 1.0).abs() < 0.01,
        "back at {n} of MCR speed after the reset"
    );
}

#[test]
fn a_shutdown_stops_the_fuel_until_reset() {
    use marine_diesel::config::Level;
    // the overspeed shutdown's set point brought below the running speed: it trips at once
    // (the engine room is updated each second of engine time)
    let mut e = run(1.1, |e| {
        e.params.safety.overspeed.shutdown = Some(Level::new(0.9, 0.0));
        e.params.safety.overspeed.hysteresis = 0.0;
    });
    let o = e.outputs();
    assert!(o.shutdown);
    assert_eq!(o.fuel_mass_flow, 0.0, "{o:?}");
    assert_eq!(o.fuel_energy_flow, 0.0);
    e.step(0.5);
    let o = e.outputs();
    eprintln!(
        "shutdown set at 90 % of MCR speed: no fuel, {:.1} rpm after 1.6 s",
        o.shaft_speed / RPM
    );
    assert!(o.shutdown && o.fuel_mass_flow == 0.0 && o.shaft_speed < 0.9 * 105.0 * RPM);
    e.inputs.alarm_reset = true;
    e.step(1.0);
    e.inputs.alarm_reset = false;
    e.step(0.2);
    let o = e.outputs();
    assert!(!o.shutdown && o.fuel_mass_flow > 0.0);
}

#[test]
fn a_misfiring_cylinder_runs_cold_while_the_others_run_hot() {
    let healthy = run(30.0, |_| {});
    let mut e = run(30.0, |e| e.inputs.faults.injection_fault[2] = 1.0);
    let t = |e: &Engine, i: usize| e.cylinder_exhaust_temperature(i) - C0;
    eprintln!(
        "cylinder 3 misfiring at MCR (governor on): exhaust cyl 3 {:.0} degC, cyl 1 {:.0} degC (healthy {:.0} degC), rack {:.3} (healthy {:.3})",
        t(&e, 3),
        t(&e, 1),
        t(&healthy, 1),
        e.outputs().fuel_index_actual,
        healthy.outputs().fuel_index_actual
    );
    assert!(t(&e, 3) < t(&healthy, 3) - 100.0);
    assert!(t(&e, 1) > t(&healthy, 1));
    assert!(e.outputs().fuel_index_actual > healthy.outputs().fuel_index_actual);
    assert!(e.outputs().alarm_exhaust_deviation && !e.outputs().slowdown);
    // the deviation's slowdown after its 60 s delay
    e.step(61.0);
    assert!(e.outputs().slowdown);
}

#[test]
fn a_failed_blower_alarms_at_low_load_and_the_cooling_water_lags_by_minutes() {
    let mut e = Engine::new(EngineParams {
        cylinder_model: marine_diesel::config::CylinderModel::MeanValue,
        initial_speed: 45.0 * RPM,
        ..EngineParams::default()
    });
    assert!(e.outputs().blower_on, "blowers run at dead slow");
    e.inputs.faults.auxiliary_blower_failure = true;
    e.step(10.0);
    let o = e.outputs();
    assert!(!o.blower_on && o.alarm_blower_failure && !o.slowdown);
    // from dead slow to MCR: the jacket water follows with its time constant
    let t0 = o.jacket_water_outlet_temperature;
    e.inputs.faults.auxiliary_blower_failure = false;
    e.inputs.speed_setpoint = 105.0 * RPM;
    e.step(60.0);
    let t1 = e.outputs().jacket_water_outlet_temperature;
    e.step(1200.0);
    let t2 = e.outputs().jacket_water_outlet_temperature;
    eprintln!(
        "jacket water out: {:.1} degC at dead slow, {:.1} after 1 min towards MCR, {:.1} after 21 min",
        t0 - C0,
        t1 - C0,
        t2 - C0
    );
    assert!(t1 > t0 && t1 < t0 + 0.7 * (t2 - t0), "{t0} {t1} {t2}");
    // settled at MCR inside the MC list's normal jacket outlet, 80-85 degC (Busan Express
    // list, doc/sources/engine-room-data.md 1.1)
    assert!((80.0..=85.0).contains(&(t2 - C0)), "{t2}");
}

#[test]
fn every_fault_at_full_severity_stays_finite() {
    use marine_diesel::config::{CylinderCoupling, CylinderModel, Faults};
    // an hour in the mean value model and the crank-angle cylinders in both couplings (the
    // surrogate's hour: tests/surrogate_faults.rs)
    let t = 3600.0;
    for (model, coupling) in [
        (CylinderModel::MeanValue, CylinderCoupling::Open),
        (CylinderModel::CrankAngle, CylinderCoupling::Open),
        (CylinderModel::CrankAngle, CylinderCoupling::Closed),
    ] {
        let mut e = Engine::new(EngineParams {
            cylinder_model: model,
            cylinder_coupling: coupling,
            ..EngineParams::default()
        });
        // cylinder 3 misfires (the injection fault's full severity), every cylinder late and
        // its exhaust valve leaking
        e.inputs.faults = Faults::every_at_full_severity(2);
        // and the engine room's supply at its worst: both pumps at their least flow, the
        // water and the oil at their hottest
        e.inputs.cooling = CoolingSupply {
            jacket_flow: marine_diesel::config::SUPPLY_FLOW.0,
            lube_oil_flow: marine_diesel::config::SUPPLY_FLOW.0,
            jacket_inlet_temperature: marine_diesel::config::SUPPLY_TEMPERATURE.1,
            lube_oil_inlet_temperature: marine_diesel::config::SUPPLY_TEMPERATURE.1,
        };
        let mut worst = 0.0f64;
        let mut slowest = f64::INFINITY;
        let mut k = 0;
        while e.time() < t {
            e.step(1.0);
            let o = e.outputs();
            let mut o2 = o;
            assert!(
                marine_diesel::snapshot::all_finite(&mut o2),
                "{model:?} t = {}: {o:?}",
                e.time()
            );
            worst = worst.max(o.exhaust_receiver_temperature);
            if e.time() > 120.0 {
                slowest = slowest.min(o.shaft_speed);
            }
            k += 1;
            if k % 600 == 0 {
                e.inputs.alarm_reset = !e.inputs.alarm_reset;
            }
        }
        let o = e.outputs();
        eprintln!(
            "{model:?} ({coupling:?}), every fault at full severity for {t} s: {:.1} rpm, alarms {}, slowdown {}, hottest exhaust receiver {:.0} degC",
            o.shaft_speed / RPM,
            o.alarm_count,
            o.slowdown,
            worst - C0
        );
        // the slowdowns set and released by the resets hold the engine running (the governor
        // takes the setpoint's steps bumplessly, doc/MODEL.md (69))
        let slowdown_speed = EngineParams::default().safety.slowdown_speed * 105.0 * RPM;
        assert!(
            slowest > 0.75 * slowdown_speed,
            "{model:?} ({coupling:?}): {:.1} rpm",
            slowest / RPM
        );
    }
}

/// The injection faults act inside the crank-angle cylinders of the faulty cylinder, in both
/// couplings: cylinder 3 misfiring fires no more (its peak pressure falls to about its
/// compression pressure) while the others fire on; cylinder 5 injecting 6 deg late peaks lower
/// than cylinder 1 (its compression peak stands above its late firing peak) and works less.
#[test]
fn injection_faults_act_in_the_crank_angle_cylinders_of_that_cylinder() {
    use marine_diesel::config::CylinderCoupling;
    use marine_diesel::engine::CylinderQuantity as Q;
    for coupling in [CylinderCoupling::Open, CylinderCoupling::Closed] {
        let mut e = Engine::new(EngineParams {
            cylinder_coupling: coupling,
            safety: marine_diesel::config::SafetyParams {
                enabled: false,
                ..Default::default()
            },
            ..EngineParams::default()
        });
        e.inputs.faults.injection_fault[2] = 1.0;
        e.inputs.faults.injection_delay[4] = 6f64.to_radians();
        e.step(5.0);
        let q = |i: usize, what: Q| e.cylinder_output(i, what) / 1e5;
        let (p3, c3) = (q(3, Q::PeakPressure), q(3, Q::CompressionPressure));
        let (p1, p5) = (q(1, Q::PeakPressure), q(5, Q::PeakPressure));
        let (w1, w5) = (q(1, Q::Imep), q(5, Q::Imep));
        eprintln!(
            "{coupling:?}: p_max cyl 1 {p1:.1} bar, cyl 3 (misfiring) {p3:.1} bar (p_comp {c3:.1}), \
             cyl 5 (6 deg late) {p5:.1} bar; IMEP cyl 1 {w1:.2} bar, cyl 5 {w5:.2} bar"
        );
        assert!(p3 < c3 * 1.05 && p1 > p3 + 10.0, "{coupling:?}");
        assert!(p5 < p1 - 2.0 && w5 < w1, "{coupling:?}");
    }
}

/// The six exhaust temperatures of engine `e`, K.
fn exhaust_temperatures(e: &Engine) -> [f64; 6] {
    std::array::from_fn(|i| e.cylinder_exhaust_temperature(i + 1))
}

/// In the crank-angle cylinders each cylinder's exhaust temperature is its last cycle's
/// mass-averaged valve outflow (back flow excluded). The readings stand below the receiver,
/// as after-valve readings of a two-stroke stand below its turbine inlet, here mostly for the
/// known error of doc/MODEL.md (109) (the gas blown back into the ports returns as fresh air).
/// The band asserted: within 100 K below the mean value engine's receiver. A misfiring
/// cylinder runs cold, the others hotter as the governor adds fuel (in closed coupling but the
/// cylinder firing next, see below); the safety system reads the cycles' figures.
#[test]
fn crank_angle_exhaust_temperatures_are_the_cycles_outflow() {
    use marine_diesel::config::{CylinderCoupling, CylinderModel, Level};
    let mv = run(0.0, |_| {});
    let t_rec = mv.outputs().exhaust_receiver_temperature;
    let estimate = mv.cylinder_exhaust_temperature(1);
    let c = |t: f64| (10.0 * (t - C0)).round() / 10.0;
    for coupling in [CylinderCoupling::Open, CylinderCoupling::Closed] {
        let engine = |set: &dyn Fn(&mut Engine)| {
            let mut e = Engine::new(EngineParams {
                cylinder_model: CylinderModel::CrankAngle,
                cylinder_coupling: coupling,
                ..EngineParams::default()
            });
            set(&mut e);
            e.step(30.0);
            e
        };
        let healthy = engine(&|_| {});
        let misfire = engine(&|e| e.inputs.faults.injection_fault[2] = 1.0);
        let (h, m) = (
            exhaust_temperatures(&healthy),
            exhaust_temperatures(&misfire),
        );
        eprintln!(
            "{coupling:?} at MCR, cycles' outflow degC: healthy {:?}, cylinder 3 misfiring {:?}; \
             mean value engine: receiver {:.1}, per-cylinder estimate {:.1}",
            h.map(c),
            m.map(c),
            t_rec - C0,
            estimate - C0
        );
        let mut risen = 0;
        for (i, (&th, &tm)) in h.iter().zip(&m).enumerate() {
            assert!(
                th.is_finite() && th < t_rec && th > t_rec - 100.0,
                "{coupling:?} {i}"
            );
            if i == 2 {
                assert!(tm < th - 150.0, "{coupling:?}");
            } else if tm > th {
                risen += 1;
            }
        }
        let others = |t: &[f64; 6]| (t.iter().sum::<f64>() - t[2]) / 5.0;
        assert!(others(&m) > others(&h) + 10.0, "{coupling:?}");
        // in closed coupling the cylinder firing after the misfiring one (cylinder 4 of
        // 1-5-3-4-2-6) alternates from cycle to cycle about its healthy figure
        let all = if coupling == CylinderCoupling::Open {
            5
        } else {
            4
        };
        assert!(risen >= all, "{coupling:?}: {risen} of the others rose");
        assert!(misfire.outputs().alarm_exhaust_deviation, "{coupling:?}");
        // an exhaust alarm set between the cycles' figures and the mean value estimate stays
        // off in the crank-angle engine and raises in the mean value one
        let hottest = h.iter().fold(0.0f64, |a, &b| a.max(b));
        assert!(estimate > hottest + 20.0, "{estimate} {hottest}");
        let set_point = 0.5 * (estimate + hottest);
        let set = |e: &mut Engine| {
            e.params.safety.exhaust_temperature.alarm = Some(Level::new(set_point, 0.0));
        };
        let ca = engine(&|e| set(e));
        let mv = run(3.0, set);
        assert!(!ca.outputs().alarm_exhaust_temperature, "{coupling:?}");
        assert!(mv.outputs().alarm_exhaust_temperature);
    }
}

/// The alarm list, the circuits' data and the faults' maxima travel with the state as every
/// other parameter: an engine restored into a default one runs on bit for bit; a state of
/// another format version is refused, saying which.
#[test]
fn the_alarm_list_and_the_circuits_data_travel_with_the_state() {
    use marine_diesel::config::Level;
    use marine_diesel::snapshot::{from_bytes, to_bytes, SnapshotError, FORMAT_VERSION};
    let mut a = Engine::new(EngineParams::default());
    // an exhaust alarm below the healthy readings, a slowdown taken off, other circuits and
    // a milder turbine fouling; faults and alarms active when the state is taken
    a.params.safety.exhaust_temperature.alarm = Some(Level::new(C0 + 300.0, 2.0));
    a.params.safety.jacket_water_outlet.slowdown = None;
    a.params.thermal.jacket_capacity *= 0.5;
    a.inputs.cooling.jacket_flow *= 0.5;
    a.params.fault_limits.turbine_efficiency_loss *= 0.5;
    a.inputs.faults.turbocharger_fouling = 0.5;
    a.inputs.faults.injection_fault[2] = 1.0;
    a.step(5.0);
    assert!(a.outputs().alarm_exhaust_temperature && a.outputs().alarm_exhaust_deviation);
    let bytes = to_bytes(&a);
    a.step(10.0);
    let mut b = Engine::new(EngineParams::default());
    from_bytes(&mut b, &bytes).unwrap();
    assert_eq!(b.params.safety, a.params.safety);
    assert_eq!(b.params.thermal, a.params.thermal);
    assert_eq!(b.inputs.cooling, a.inputs.cooling);
    assert_eq!(b.params.fault_limits, a.params.fault_limits);
    b.step(10.0);
    assert!(
        to_bytes(&a) == to_bytes(&b),
        "the restored engine ran on otherwise"
    );
    let mut old = bytes.clone();
    old[8..12].copy_from_slice(&(FORMAT_VERSION - 1).to_le_bytes());
    let e = from_bytes(&mut b, &old).unwrap_err();
    assert_eq!(e, SnapshotError::WrongVersion(FORMAT_VERSION - 1));
    eprintln!("a state of the previous format: {e}");
    assert!(e
        .to_string()
        .contains(&format!("expected {FORMAT_VERSION}")));
}

/// Cylinder 3's exhaust valve leaking at full severity (doc/MODEL.md (149)): in the crank-angle
/// cylinders, both couplings, its compression and peak pressures fall and its exhaust runs
/// hotter, the signature of the fault-symptom matrix's leaking exhaust valve
/// (doc/sources/engine-room-data.md, 3.2); in open coupling its IMEP on the same fuel falls by
/// about the mean value model's loss (149), and the mean value model shows the same cylinder
/// hotter, the others too as the governor adds fuel.
#[test]
fn a_leaking_exhaust_valve_loses_compression_and_runs_hot() {
    use marine_diesel::config::CylinderCoupling;
    use marine_diesel::engine::CylinderQuantity as Q;
    let lim = marine_diesel::config::FaultLimits::default();
    for coupling in [CylinderCoupling::Open, CylinderCoupling::Closed] {
        let engine = |leak: f64| {
            let mut e = Engine::new(EngineParams {
                cylinder_coupling: coupling,
                ..EngineParams::default()
            });
            e.inputs.faults.exhaust_valve_leak[2] = leak;
            e.step(20.0);
            e
        };
        let (h, l) = (engine(0.0), engine(1.0));
        let q = |e: &Engine, i: usize, w: Q| e.cylinder_output(i, w) / 1e5;
        let (pc_h, pc_l) = (
            q(&h, 3, Q::CompressionPressure),
            q(&l, 3, Q::CompressionPressure),
        );
        let (pm_h, pm_l) = (q(&h, 3, Q::PeakPressure), q(&l, 3, Q::PeakPressure));
        let (t_h, t_l) = (exhaust_temperatures(&h), exhaust_temperatures(&l));
        // the cylinders burn the same fuel per cycle: the leak's lost work is its IMEP's
        let loss = 1.0 - q(&l, 3, Q::Imep) / q(&l, 1, Q::Imep);
        eprintln!(
            "{coupling:?}, cylinder 3's exhaust valve leaking at MCR: p_comp {pc_h:.1} -> {pc_l:.1} bar, \
             p_max {pm_h:.1} -> {pm_l:.1} bar, exhaust {:.1} -> {:.1} degC (cylinder 1 {:.1} -> {:.1}), \
             IMEP {:.1} % below cylinder 1's (mean value model: {:.1} %)",
            t_h[2] - C0,
            t_l[2] - C0,
            t_h[0] - C0,
            t_l[0] - C0,
            100.0 * loss,
            100.0 * lim.leak_efficiency_loss
        );
        assert!(pc_l < 0.95 * pc_h && pm_l < 0.95 * pm_h, "{coupling:?}");
        if coupling == CylinderCoupling::Open {
            assert!(t_l[2] > t_h[2] + 30.0 && t_l[2] > t_l[0] + 30.0);
            assert!((loss - lim.leak_efficiency_loss).abs() < 0.03, "{loss}");
        } else {
            // in closed coupling a weak cylinder spreads the others by their place in the
            // firing order (the shaft's ripple): the leaking one runs hotter than it did
            // healthy, not hotter than every other
            assert!(t_l[2] > t_h[2] + 5.0 && loss > lim.leak_efficiency_loss);
        }
    }
    let h = run(30.0, |_| {});
    let l = run(30.0, |e| e.inputs.faults.exhaust_valve_leak[2] = 1.0);
    let (t_h, t_l) = (exhaust_temperatures(&h), exhaust_temperatures(&l));
    let (oh, ol) = (h.outputs(), l.outputs());
    eprintln!(
        "mean value model: exhaust cylinder 3 {:.1} -> {:.1} degC, cylinder 1 {:.1} -> {:.1} degC, \
         scavenge {:.3} -> {:.3} bar, turbocharger {:.0} -> {:.0} rpm, rack {:.3} -> {:.3}",
        t_h[2] - C0,
        t_l[2] - C0,
        t_h[0] - C0,
        t_l[0] - C0,
        oh.scavenge_pressure / 1e5,
        ol.scavenge_pressure / 1e5,
        oh.turbocharger_speed / RPM,
        ol.turbocharger_speed / RPM,
        oh.fuel_index_actual,
        ol.fuel_index_actual
    );
    // the matrix's signs: exhaust temperature, scavenge pressure and turbocharger speed up
    assert!(t_l[2] > t_h[2] + 30.0 && ol.fuel_index_actual > oh.fuel_index_actual);
    assert!(ol.scavenge_pressure > oh.scavenge_pressure);
    assert!(ol.turbocharger_speed > oh.turbocharger_speed);
}

/// Every shipped engine's cooling circuits, scaled to its size (doc/MODEL.md (154)), at MCR
/// in the FMU's defaults: the outlets inside the MC list's normal values (jacket water 80-85
/// degC per cylinder, lube oil 50-60 degC; 2 K of margin for the engines whose wall heat per
/// kW differs from the reference's), the cooler water rising less than 20 K, no alarm.
#[test]
fn every_engines_circuits_at_mcr_read_the_lists_normal_values() {
    for (name, e) in shipped_engines_at_mcr() {
        let o = e.outputs();
        let jw = o.jacket_water_outlet_temperature - C0;
        let lo = o.lube_oil_outlet_temperature - C0;
        let cw_in = e.params.cooling_water_temperature - C0;
        let cw = o.cooler_water_outlet_temperature - C0;
        eprintln!(
            "{name} at {:.0} kW: jacket water out {jw:.1} degC, lube oil out {lo:.1} degC, \
             cooler water {cw_in:.1} -> {cw:.1} degC, {} alarms",
            o.brake_power / 1e3,
            o.alarm_count
        );
        assert!((78.0..=87.0).contains(&jw), "{name}: jacket outlet {jw}");
        assert!((48.0..=62.0).contains(&lo), "{name}: lube oil outlet {lo}");
        assert!(cw > cw_in && cw < cw_in + 20.0, "{name}: cooler water {cw}");
        assert_eq!(o.alarm_count, 0.0, "{name}");
    }
}

/// The cooling supply as inputs (doc/MODEL.md (140), (141)): at MCR the jacket water pump
/// fails (its flow to a tenth); the outlets climb over minutes, the jacket water alarm and
/// then the slowdown follow at their set points; with the flow back the outlets fall below
/// the alarm's hysteresis and the reset releases the slowdown. A lube oil inlet above its
/// alarm set point raises the lube oil alarm, one above its slowdown point the slowdown.
#[test]
fn a_failed_jacket_water_pump_and_a_hot_oil_supply_raise_their_alarms() {
    use marine_diesel::config::CylinderModel;
    let params = EngineParams {
        cylinder_model: CylinderModel::MeanValue,
        ..EngineParams::default()
    };
    let mut e = Engine::new(params);
    let healthy = e.inputs.cooling;
    let t0 = e.outputs().jacket_water_outlet_temperature;
    e.inputs.cooling.jacket_flow = 0.1 * healthy.jacket_flow;
    let (mut alarm_at, mut slowdown_at) = (None, None);
    for k in 1..=900 {
        e.step(1.0);
        let o = e.outputs();
        assert!(o.jacket_water_outlet_temperature.is_finite());
        if o.alarm_jacket_water && alarm_at.is_none() {
            alarm_at = Some((k, o.jacket_water_outlet_temperature - C0));
        }
        if o.slowdown && slowdown_at.is_none() {
            slowdown_at = Some((k, o.jacket_water_outlet_temperature - C0));
        }
    }
    let o = e.outputs();
    eprintln!(
        "jacket water pump at a tenth from MCR: outlet {:.1} -> {:.1} degC in 900 s; alarm at \
         {alarm_at:?} (s, degC), slowdown at {slowdown_at:?}, speed then {:.1} rpm",
        t0 - C0,
        o.jacket_water_outlet_temperature - C0,
        o.shaft_speed * 30.0 / PI
    );
    let (ta, ja) = alarm_at.expect("no jacket water alarm");
    let (ts, js) = slowdown_at.expect("no slowdown");
    assert!(ja >= 90.0 && js >= 95.0 && ts > ta, "{ja} {js}");
    // the jacket's water and metal lag: the outlet's margin to the alarm (some 6 K at MCR,
    // where the heat balance leaves the cylinders' walls) takes about a minute at a tenth of the
    // flow, and the slowdown's 5 K more half a minute after it
    assert!(
        ta > 30 && ts > ta + 20,
        "the jacket lags: alarm after {ta} s, slowdown {ts} s"
    );
    assert!(o.shaft_speed < 0.5 * e.spec().rated.speed, "slowed down");
    // the pump back: the outlets fall below the alarm's hysteresis, the reset releases
    e.inputs.cooling = healthy;
    e.step(1800.0);
    let cold = e.outputs().jacket_water_outlet_temperature - C0;
    assert!(cold < 85.0 && !e.outputs().alarm_jacket_water, "{cold}");
    e.inputs.alarm_reset = true;
    e.step(2.0);
    e.inputs.alarm_reset = false;
    assert!(!e.outputs().slowdown, "released after the reset");
    // the oil supply too hot: 57 degC raises the alarm only, 62 degC the slowdown
    for (inlet, slowdown) in [(57.0, false), (62.0, true)] {
        e.inputs.cooling.lube_oil_inlet_temperature = C0 + inlet;
        e.step(120.0);
        let o = e.outputs();
        assert!(o.alarm_lube_oil, "lube oil inlet {inlet} degC");
        assert_eq!(o.slowdown, slowdown, "lube oil inlet {inlet} degC");
    }
}

/// A level as the README's alarm list shows it: the set point in the signal's display unit
/// and its delay.
fn level_text(field: &str, l: Option<marine_diesel::config::Level>) -> String {
    let Some(l) = l else {
        return "-".into();
    };
    let v = l.set_point;
    let point = match field {
        "exhaust_deviation" => format!("{v:.0} K"),
        "scavenge_pressure" => format!("{:.1} bar gauge", v * 1e-5),
        "overspeed" => format!("{:.0} % of MCR speed", v * 100.0),
        "blower_failure" => "demanded, not running".into(),
        _ => format!("{:.0} degC", v - C0),
    };
    format!("{point} after {:.0} s", l.delay)
}

/// The README's alarm list is the engine's: every signal's levels from the defaults, the FMU
/// parameters that set them (found in the variable table by what the signal watches) and the
/// source of each.
#[test]
fn the_readme_alarm_list_is_the_engines() {
    use marine_diesel::config::{SafetyParams, SIGNALS};
    let table = marine_diesel::fmu::table();
    let defaults = SafetyParams::default();
    let mut text = String::from(
        "| signal | alarm | slowdown | shutdown | FMU parameters | source |\n|---|---|---|---|---|---|\n",
    );
    for (signal, (_, limit)) in SIGNALS.iter().zip(defaults.limits()) {
        let parameters = table
            .variables()
            .iter()
            .find(|v| v.name.starts_with("safety.") && v.description.contains(signal.what))
            .and_then(|v| v.name.rsplit_once('.'))
            .map_or("none (fixed)".to_string(), |(stem, _)| {
                format!("`{stem}.*`")
            });
        let [alarm, slowdown, shutdown] = limit.levels().map(|l| level_text(signal.field, l));
        text += &format!(
            "| {} | {alarm} | {slowdown} | {shutdown} | {parameters} | {} |\n",
            signal.what, signal.source
        );
    }
    println!("{text}");
    assert!(text.contains("`safety.jacketWaterOutlet.*`"), "{text}");
    readme_section::hold(
        "alarm-list",
        &text,
        "cargo test --release --test engine_room the_readme_alarm_list",
    );
}

/// The exhaust system's back pressure (doc/MODEL.md (66)) is an input: raised before a
/// settle, the engine is the one whose spec has it, and a fouling boiler's rise shows as
/// MAN's corrections have it (the README's ambient section): less air, a hotter gas after the
/// turbine, a lower scavenge pressure.
#[test]
fn the_exhaust_back_pressure_is_an_input() {
    let base = marine_diesel::config::EngineSpec::default();
    let speed = base.rated.speed;
    let raised = 3.0 * base.turbine.rated_back_pressure;
    let (healthy, _) = steady_state(&EngineParams::default(), speed);
    let mut by_input = healthy.clone();
    by_input.inputs.exhaust_back_pressure = raised;
    assert!(by_input.settle_at(speed).converged);
    let mut spec = base.clone();
    spec.turbine.rated_back_pressure = raised;
    let (by_spec, _) =
        marine_diesel::engine::steady_state_of(&spec, &EngineParams::default(), speed).unwrap();
    let (h, i, s) = (healthy.outputs(), by_input.outputs(), by_spec.outputs());
    for (a, b, what) in [
        (i.exhaust_gas_flow, s.exhaust_gas_flow, "exhaust gas flow"),
        (
            i.turbine_outlet_temperature,
            s.turbine_outlet_temperature,
            "after the turbine",
        ),
        (
            i.scavenge_pressure,
            s.scavenge_pressure,
            "scavenge pressure",
        ),
    ] {
        assert!((a / b - 1.0).abs() < 1e-6, "{what}: input {a}, spec {b}");
    }
    assert!(i.exhaust_gas_flow < h.exhaust_gas_flow);
    assert!(i.turbine_outlet_temperature > h.turbine_outlet_temperature + 5.0);
    assert!(i.scavenge_pressure < h.scavenge_pressure);
}
