//! Prints the steady-state table of the engine on the propeller law.
use marine_diesel::steady::steady_state;
use marine_diesel::EngineParams;
use std::f64::consts::PI;

fn main() {
    let params = EngineParams::default();
    println!(
        "{:>5} {:>7} {:>8} {:>6} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>6} {:>6} {:>6} {:>5} {:>6}",
        "load%",
        "n rpm",
        "P_b kW",
        "bmep",
        "rack",
        "sfoc",
        "p_sc",
        "T_exr",
        "T_turb",
        "TC rpm",
        "lambda",
        "kg/kWh",
        "p_em",
        "blow",
        "steady"
    );
    println!(
        "{:>5} {:>7} {:>8} {:>6} {:>6} {:>6} {:>6} {:>7} {:>7} {:>7} {:>6} {:>6} {:>6} {:>5} {:>6}",
        "", "", "", "bar", "-", "g/kWh", "bar", "degC", "degC", "", "-", "exh", "bar", "", ""
    );
    for load in [25.0, 50.0, 75.0, 100.0, 110.0] {
        let n = 105.0 * (load / 100.0f64).cbrt();
        let (e, r) = steady_state(&params, n * PI / 30.0);
        let o = e.outputs();
        let kw = o.brake_power / 1e3;
        println!(
            "{:>5.0} {:>7.2} {:>8.0} {:>6.2} {:>6.3} {:>6.1} {:>6.3} {:>7.1} {:>7.1} {:>7.0} {:>6.2} {:>6.2} {:>6.3} {:>5} {:>6}",
            load,
            o.shaft_speed * 30.0 / PI,
            kw,
            o.bmep / 1e5,
            o.fuel_index_actual,
            o.sfoc * 3.6e9,
            o.scavenge_pressure / 1e5,
            o.exhaust_receiver_temperature - 273.15,
            o.turbine_outlet_temperature - 273.15,
            o.turbocharger_speed * 30.0 / PI,
            o.excess_air_ratio,
            o.exhaust_gas_flow * 3600.0 / kw.max(1e-9),
            o.exhaust_receiver_pressure / 1e5,
            if o.blower_on { "on" } else { "off" },
            match (r.converged, r.within_limits) {
                (true, true) => "yes",
                (true, false) => "limit",
                _ => "no",
            },
        );
        if std::env::var_os("STEADY_VERBOSE").is_some() {
            println!("      {o:?}");
        }
    }
}
