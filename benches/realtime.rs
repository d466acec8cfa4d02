//! Real-time factor of the engine alone (simulated seconds per wall second, one core).
//!
//! `cargo bench --bench realtime` runs each case side by side in one process and prints tables;
//! ratios between rows are the figures to quote, the absolute numbers depend on the machine.
//! The engine is settled at MCR on the propeller law, then stepped with the governor on through
//! a setpoint step so that every part of the model is exercised.
//!
//! Tables: (1) each cylinder model at 2, 10 and 100 ms communication steps, on the integration
//! grid (`step`) and on the reference scheme that steps to every communication point
//! (`step_exact`, the engine's stepping before the grid); (2) the crank-angle step against
//! the error of p_max from a 0.05 deg reference; (3) the cost per cylinder, and what it makes
//! of 1..6 cylinders; (4) long communication steps; (5) the same engine through the FMU's C
//! functions (`fmi2DoStep` and `fmi2GetReal`, linked from the library), reading the shaft speed
//! or every real variable after each step, beside the engine alone.
//!
//! BENCH_SIM_SECONDS sets the simulated time of table 1 (default 600 s); BENCH_TABLES picks
//! tables (e.g. "14").

use marine_diesel::cylinder::bank::N_CYL;
use marine_diesel::cylinder::CylinderParams;
use marine_diesel::engine_cylinders::{CylinderCoupling, CylinderModel, CylinderQuantity};
use marine_diesel::{Engine, EngineParams};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

struct Case {
    name: &'static str,
    params: EngineParams,
}

fn case(name: &'static str, model: CylinderModel, coupling: CylinderCoupling) -> Case {
    Case {
        name,
        params: EngineParams {
            cylinder_model: model,
            cylinder_coupling: coupling,
            ..EngineParams::default()
        },
    }
}

/// The cylinder models and couplings; BENCH_ONLY (a part of a name) keeps some.
fn cases() -> Vec<Case> {
    use CylinderCoupling::*;
    use CylinderModel::*;
    let only = std::env::var("BENCH_ONLY").unwrap_or_default();
    let all = vec![
        case("mean value", MeanValue, Open),
        case("surrogate", Surrogate, Open),
        case("crank angle, open", CrankAngle, Open),
        case("crank angle, closed", CrankAngle, Closed),
    ];
    all.into_iter().filter(|c| c.name.contains(&only)).collect()
}

/// The FMU's surrogate weights, as shipped.
fn weights() -> Vec<u8> {
    std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/build/resources/pressure.mdnn"
    ))
    .expect("build/resources/pressure.mdnn")
}

/// Wall seconds to simulate `sim_seconds` at communication step `h` (best of `repeats`),
/// on the grid or (`exact`) with the reference scheme.
fn time_engine(e0: &Engine, h: f64, sim_seconds: f64, repeats: usize, exact: bool) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let mut e = e0.clone();
        let n = (sim_seconds / h).round().max(1.0) as usize;
        let start = Instant::now();
        for k in 0..n {
            let rpm = if k * 2 < n { 105.0 } else { 95.5 };
            e.inputs.speed_setpoint = rpm * PI / 30.0;
            if exact {
                e.step_exact(h);
            } else {
                e.step(h);
            }
            black_box(e.outputs().shaft_speed);
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    best
}

fn engine(params: &EngineParams) -> Engine {
    let mut e = Engine::new(params.clone());
    e.load_surrogate(&weights()).expect("surrogate weights");
    e
}

fn table_modes(sim: f64) {
    println!("\n(1) real-time factor, engine alone, {sim} s simulated per run, best of 3");
    println!(
        "{:<44} {:>10} {:>10} {:>10}",
        "mode", "h = 2 ms", "h = 10 ms", "h = 100 ms"
    );
    let schemes: &[bool] = if std::env::var("BENCH_GRID_ONLY").is_ok() {
        &[false]
    } else {
        &[false, true]
    };
    for &exact in schemes {
        for c in cases() {
            let e = engine(&c.params);
            // the reference scheme at 2 ms is slow: a shorter run
            let rtf: Vec<String> = [0.002, 0.01, 0.1]
                .iter()
                .map(|&h| {
                    let s = if exact { sim / 5.0 } else { sim };
                    format!("{:>10.0}", s / time_engine(&e, h, s, 3, exact))
                })
                .collect();
            let scheme = if exact {
                "step_exact (reference)"
            } else {
                "grid"
            };
            println!("{:<44} {}", format!("{}, {scheme}", c.name), rtf.join(" "));
        }
    }
}

/// Open coupling at MCR with crank-angle step `step`: ((p_max, IMEP) averaged over the
/// cylinders' last cycles after 2 s, real-time factor at 10 ms communication steps).
fn crank_step_case(step_deg: f64, rtf_seconds: f64) -> ((f64, f64), f64) {
    let p = CylinderParams {
        max_step: step_deg.to_radians(),
        ..CylinderParams::default()
    };
    let e0 = Engine::new(EngineParams::default()).with_cylinder_params(p);
    let mut e = e0.clone();
    e.step(2.0);
    let p_max = (
        e.cylinder_mean(CylinderQuantity::PeakPressure),
        e.cylinder_mean(CylinderQuantity::Imep),
    );
    let rtf = if rtf_seconds > 0.0 {
        rtf_seconds / time_engine(&e0, 0.01, rtf_seconds, 1, false)
    } else {
        f64::NAN
    };
    (p_max, rtf)
}

fn table_crank_step() {
    println!("\n(2) crank-angle step against p_max, open coupling at MCR (105 rpm), 10 ms steps");
    let (reference, _) = crank_step_case(0.05, 0.0);
    println!(
        "reference 0.05 deg: p_max {:.4} bar, IMEP {:.4} bar",
        reference.0 / 1e5,
        reference.1 / 1e5
    );
    println!(
        "{:<10} {:>12} {:>14} {:>12} {:>14} {:>12}",
        "max step", "p_max, bar", "p_max err, %", "IMEP, bar", "IMEP err, %", "real-time x"
    );
    for step in [2.0, 1.0, 0.5, 0.25] {
        let (p, rtf) = crank_step_case(step, 60.0);
        println!(
            "{:<10} {:>12.4} {:>14.3} {:>12.4} {:>14.3} {:>12.0}",
            format!("{step} deg"),
            p.0 / 1e5,
            (p.0 / reference.0 - 1.0) * 100.0,
            p.1 / 1e5,
            (p.1 / reference.1 - 1.0) * 100.0,
            rtf
        );
    }
}

fn table_cylinders() {
    println!("\n(3) cost per cylinder (the bank always runs six): open coupling at 10 ms steps");
    let sim = 120.0;
    let mv = EngineParams {
        cylinder_model: CylinderModel::MeanValue,
        ..EngineParams::default()
    };
    let t_mv = time_engine(&engine(&mv), 0.01, sim, 3, false) / sim;
    let t_ca = time_engine(&engine(&EngineParams::default()), 0.01, sim, 3, false) / sim;
    let per_cyl = (t_ca - t_mv) / N_CYL as f64;
    let deg_per_s = 105.0 * 6.0;
    println!(
        "mean value engine {:.1} us per simulated s; one cylinder {:.1} us per simulated s \
         ({:.0} ns per cylinder and degree at 105 rpm)",
        t_mv * 1e6,
        per_cyl * 1e6,
        per_cyl / deg_per_s * 1e9
    );
    println!("{:<12} {:>14}", "cylinders", "real-time x");
    for n in 1..=N_CYL {
        println!("{:<12} {:>14.0}", n, 1.0 / (t_mv + n as f64 * per_cyl));
    }
    println!("(1..5: the measured mean value engine plus n x the measured cost of one cylinder)");
}

fn table_long_steps() {
    println!("\n(4) long communication steps, real-time factor, 600 s simulated");
    println!("{:<28} {:>10} {:>10}", "mode", "h = 1 s", "h = 10 s");
    for c in cases() {
        let e = engine(&c.params);
        let rtf: Vec<String> = [1.0, 10.0]
            .iter()
            .map(|&h| format!("{:>10.0}", 600.0 / time_engine(&e, h, 600.0, 1, false)))
            .collect();
        println!("{:<28} {}", c.name, rtf.join(" "));
    }
}

fn main() {
    let sim = std::env::var("BENCH_SIM_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(600.0);
    let tables = std::env::var("BENCH_TABLES").unwrap_or_else(|_| "12345".to_string());
    if tables.contains('1') {
        table_modes(sim);
    }
    if tables.contains('2') {
        table_crank_step();
    }
    if tables.contains('3') {
        table_cylinders();
    }
    if tables.contains('4') {
        table_long_steps();
    }
    if tables.contains('5') {
        table_fmu(sim / 5.0);
    }
}

/// Wall seconds to simulate `sim_seconds` through the C functions at step `h` (best of 3),
/// reading `reads` after each step, the setpoint stepped as in `time_engine`; `settings`:
/// (value reference, value) of the Integer (enumeration) parameters.
fn time_fmu(settings: &[(u32, i32)], h: f64, sim_seconds: f64, reads: &[u32]) -> f64 {
    use marine_diesel::fmi::ffi::*;
    use marine_diesel::fmi::types::Fmi2CallbackFunctions;
    use marine_diesel::fmi::variables::table;
    use std::ffi::CString;
    let cb = Fmi2CallbackFunctions {
        logger: None,
        allocate_memory: None,
        free_memory: None,
        step_finished: None,
        component_environment: std::ptr::null_mut(),
    };
    let name = CString::new("bench").unwrap();
    let guid = CString::new(marine_diesel::fmi::guid()).unwrap();
    let res = CString::new(concat!(
        "file://",
        env!("CARGO_MANIFEST_DIR"),
        "/build/resources"
    ));
    let res = res.unwrap();
    let mut out = vec![0.0; reads.len()];
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        // SAFETY: the FMI calling sequence with valid pointers, one instance, freed at the end
        unsafe {
            let c = fmi2Instantiate(name.as_ptr(), 1, guid.as_ptr(), res.as_ptr(), &cb, 0, 0);
            assert!(!c.is_null());
            fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0);
            fmi2EnterInitializationMode(c);
            for &(vr, v) in settings {
                fmi2SetInteger(c, &vr, 1, &v);
            }
            fmi2ExitInitializationMode(c);
            let n = (sim_seconds / h).round().max(1.0) as usize;
            let set = table().by_name("speedSetpoint").unwrap().vr;
            let start = Instant::now();
            let mut t = 0.0;
            for k in 0..n {
                if k * 2 == n || k == 0 {
                    let rpm = if k == 0 { 105.0 } else { 95.5 };
                    fmi2SetReal(c, &set, 1, &(rpm * PI / 30.0));
                }
                fmi2DoStep(c, t, h, 1);
                t += h;
                fmi2GetReal(c, reads.as_ptr(), reads.len(), out.as_mut_ptr());
                black_box(&out);
            }
            best = best.min(start.elapsed().as_secs_f64());
            fmi2FreeInstance(c);
        }
    }
    best
}

fn table_fmu(sim: f64) {
    use marine_diesel::fmi::variables::table;
    let vr = |n: &str| table().by_name(n).expect(n).vr;
    let all: Vec<u32> = table()
        .variables()
        .iter()
        .filter(|v| v.is_real())
        .map(|v| v.vr)
        .collect();
    println!("\n(5) through the FMU's C functions, real-time factor, {sim} s simulated, best of 3");
    println!(
        "{:<44} {:>10} {:>10}",
        "mode, what is read after each fmi2DoStep", "h = 2 ms", "h = 10 ms"
    );
    for c in cases() {
        let settings = [
            (vr("cylinderModel"), c.params.cylinder_model.code() as i32),
            (
                vr("cylinderCoupling"),
                c.params.cylinder_coupling.code() as i32,
            ),
        ];
        let e = engine(&c.params);
        let alone: Vec<String> = [0.002, 0.01]
            .iter()
            .map(|&h| format!("{:>10.0}", sim / time_engine(&e, h, sim, 3, false)))
            .collect();
        println!(
            "{:<44} {}",
            format!("{}, engine alone", c.name),
            alone.join(" ")
        );
        let reads: [(&str, Vec<u32>); 2] = [
            ("shaftSpeed", vec![vr("shaftSpeed")]),
            ("every real", all.clone()),
        ];
        for (what, r) in &reads {
            let rtf: Vec<String> = [0.002, 0.01]
                .iter()
                .map(|&h| format!("{:>10.0}", sim / time_fmu(&settings, h, sim, r)))
                .collect();
            let label = format!("{}, fmi, {what} ({})", c.name, r.len());
            println!("{label:<44} {}", rtf.join(" "));
        }
    }
}
