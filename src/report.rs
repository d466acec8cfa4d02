//! Text reports computed by the model: the steady-state table that the `steady-table` command
//! prints and the README quotes (a test keeps the README's copy equal to it).

use crate::steady::steady_state;
use crate::EngineParams;
use std::f64::consts::PI;
use std::fmt::Write;

/// Loads of the steady table, % of MCR, each at its propeller-law speed n = 105 rpm (P/MCR)^(1/3).
pub const TABLE_LOADS: [f64; 5] = [25.0, 50.0, 75.0, 100.0, 110.0];

/// The steady-state table on the propeller law, one row per load of [`TABLE_LOADS`].
pub fn steady_table(params: &EngineParams) -> String {
    let mut out = String::new();
    let head = [
        ("load%", ""),
        ("n rpm", ""),
        ("P_b kW", ""),
        ("bmep", "bar"),
        ("rack", "-"),
        ("sfoc", "g/kWh"),
        ("p_sc", "bar"),
        ("T_exr", "degC"),
        ("T_turb", "degC"),
        ("TC rpm", ""),
        ("lambda", "-"),
        ("kg/kWh", "exh"),
        ("p_em", "bar"),
        ("blow", ""),
        ("steady", ""),
    ];
    for row in [0, 1] {
        let cells: Vec<String> = head
            .iter()
            .map(|h| format!("{:>7}", if row == 0 { h.0 } else { h.1 }))
            .collect();
        writeln!(out, "{}", cells.join(" ").trim_end()).unwrap();
    }
    for load in TABLE_LOADS {
        let n = 105.0 * (load / 100.0f64).cbrt();
        let (e, r) = steady_state(params, n * PI / 30.0);
        let o = e.outputs();
        let kw = o.brake_power / 1e3;
        let steady = match (r.converged, r.within_limits) {
            (true, true) => "yes",
            (true, false) => "limit",
            _ => "no",
        };
        let cells = [
            format!("{load:>7.0}"),
            format!("{:>7.2}", o.shaft_speed * 30.0 / PI),
            format!("{kw:>7.0}"),
            format!("{:>7.2}", o.bmep / 1e5),
            format!("{:>7.3}", o.fuel_index_actual),
            format!("{:>7.1}", o.sfoc * 3.6e9),
            format!("{:>7.3}", o.scavenge_pressure / 1e5),
            format!("{:>7.1}", o.exhaust_receiver_temperature - 273.15),
            format!("{:>7.1}", o.turbine_outlet_temperature - 273.15),
            format!("{:>7.0}", o.turbocharger_speed * 30.0 / PI),
            format!("{:>7.2}", o.excess_air_ratio),
            format!("{:>7.2}", o.exhaust_gas_flow * 3600.0 / kw.max(1e-9)),
            format!("{:>7.3}", o.exhaust_receiver_pressure / 1e5),
            format!("{:>7}", if o.blower_on { "on" } else { "off" }),
            format!("{steady:>7}"),
        ];
        writeln!(out, "{}", cells.join(" ")).unwrap();
    }
    out
}
