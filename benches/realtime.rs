//! Real-time factor of the engine alone (simulated seconds per wall second, one core).
//!
//! `cargo bench --bench realtime` runs each case side by side in one process and prints a table;
//! ratios between rows are the figures to quote, the absolute numbers depend on the machine.
//! The engine is settled at MCR on the propeller law, then stepped with the governor on through
//! a setpoint step so that every part of the model is exercised.

use marine_diesel::engine_cylinders::{CylinderCoupling, CylinderModel};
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

fn cases() -> Vec<Case> {
    use CylinderCoupling::*;
    use CylinderModel::*;
    vec![
        case("mean value", MeanValue, Open),
        case("surrogate", Surrogate, Open),
        case("crank angle, open", CrankAngle, Open),
        case("crank angle, closed", CrankAngle, Closed),
    ]
}

/// The FMU's surrogate weights, as shipped.
fn weights() -> Vec<u8> {
    std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/build/resources/pressure.mdnn"
    ))
    .expect("build/resources/pressure.mdnn")
}

/// Wall seconds to simulate `sim_seconds` at communication step `h` (best of `repeats`).
fn time_run(params: &EngineParams, h: f64, sim_seconds: f64, repeats: usize) -> f64 {
    let mut best = f64::INFINITY;
    for _ in 0..repeats {
        let mut e = Engine::new(params.clone());
        e.load_surrogate(&weights()).expect("surrogate weights");
        let n = (sim_seconds / h).round() as usize;
        let start = Instant::now();
        for k in 0..n {
            let rpm = if k * 2 < n { 105.0 } else { 95.5 };
            e.inputs.speed_setpoint = rpm * PI / 30.0;
            e.step(h);
            black_box(e.outputs().shaft_speed);
        }
        best = best.min(start.elapsed().as_secs_f64());
    }
    best
}

fn main() {
    let sim = std::env::var("BENCH_SIM_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(600.0);
    println!("real-time factor, engine alone, {sim} s simulated per run, best of 3");
    println!(
        "{:<28} {:>12} {:>12} {:>12}",
        "mode", "h = 2 ms", "h = 10 ms", "h = 100 ms"
    );
    for c in cases() {
        let rtf: Vec<String> = [0.002, 0.01, 0.1]
            .iter()
            .map(|&h| format!("{:>12.0}", sim / time_run(&c.params, h, sim, 3)))
            .collect();
        println!("{:<28} {}", c.name, rtf.join(" "));
    }
}
