//! Indicator diagrams and the Table 2 comparison through the engine.
//!
//! At the engine's settled 50 / 75 / 100 % points on the propeller law (83.3 / 95.5 / 105 rpm,
//! open cylinder coupling) it runs the engine one more second, then follows cylinder 1 over
//! one cycle inside `Engine::step` and writes
//! - `out/indicator.csv`: columns `load_pct, speed_rpm, phi_deg` (crank angle after firing TDC
//!   of cylinder 1, -180..180), `p_bar` (cylinder pressure), `V_m3` (cylinder volume),
//!   `T_K` (mean gas temperature);
//! - `out/table2.md`: paper Table 2 (measured) against the model, with the error, as computed
//!   by this run; the table is printed too.

use marine_diesel::engine_cylinders::{CylinderCoupling, CylinderQuantity as Q};
use marine_diesel::{Engine, EngineParams};
use std::f64::consts::PI;
use std::fmt::Write as _;

const RPM: f64 = PI / 30.0;
/// Paper, Table 2, measured: (load %, speed rpm, p_max MPa, p_comp MPa).
const MEASURED: [(u32, f64, f64, f64); 3] = [
    (50, 83.3, 9.5, 7.4),
    (75, 95.5, 12.5, 10.4),
    (100, 105.0, 14.2, 12.9),
];

fn main() -> std::io::Result<()> {
    let mut csv = String::from("load_pct,speed_rpm,phi_deg,p_bar,V_m3,T_K\n");
    let mut md = String::from(
        "# Table 2 through the engine (open cylinder coupling)\n\n\
         | load | speed rpm | p_max measured MPa | p_max model MPa | error % | \
         p_comp measured MPa | p_comp model MPa | error % | IMEP bar | p_max angle deg |\n\
         |---|---|---|---|---|---|---|---|---|---|\n",
    );
    for (load, rpm, pm, pc) in MEASURED {
        let mut e = Engine::new(EngineParams {
            initial_speed: rpm * RPM,
            cylinder_coupling: CylinderCoupling::Open,
            ..EngineParams::default()
        });
        e.step(1.0);
        // one revolution of cylinder 1 in steps of about 1 deg (a two-stroke cycle)
        let dt = 1.0f64.to_radians() / e.outputs().shaft_speed.max(1.0);
        let mut rows = Vec::new();
        let mut turned = 0.0;
        let mut last = e.cylinders().bank().cylinder(0).crank_angle();
        while turned < 2.0 * PI {
            e.step(dt);
            let c = e.cylinders().bank().cylinder(0);
            let a = c.crank_angle();
            turned += (a - last).rem_euclid(2.0 * PI);
            last = a;
            let phi = ((a + PI).rem_euclid(2.0 * PI) - PI).to_degrees();
            rows.push((phi, c.pressure() / 1e5, c.volume(), c.temperature()));
        }
        rows.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (phi, p, v, t) in rows {
            writeln!(csv, "{load},{rpm},{phi:.3},{p:.4},{v:.6},{t:.1}").unwrap();
        }
        let p_max = e.cylinder_mean(Q::PeakPressure) / 1e6;
        let p_comp = e.cylinder_mean(Q::CompressionPressure) / 1e6;
        writeln!(
            md,
            "| {load} % | {rpm} | {pm:.1} | {p_max:.2} | {:+.2} | {pc:.1} | {p_comp:.2} | {:+.2} | {:.2} | {:.1} |",
            (p_max / pm - 1.0) * 100.0,
            (p_comp / pc - 1.0) * 100.0,
            e.cylinder_mean(Q::Imep) / 1e5,
            e.cylinder_mean(Q::PeakPressureAngle).to_degrees()
        )
        .unwrap();
    }
    std::fs::create_dir_all("out")?;
    std::fs::write("out/indicator.csv", &csv)?;
    std::fs::write("out/table2.md", &md)?;
    print!("{md}");
    println!("\nwrote out/indicator.csv and out/table2.md");
    Ok(())
}
