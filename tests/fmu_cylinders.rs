//! The crank-angle cylinders through the FMU's C ABI: the Enumeration parameters `cylinderModel`
//! and `cylinderCoupling`, the per-cylinder outputs, and the paper's 300 s manoeuvre in closed
//! coupling at the paper's 2 ms communication step.

mod common;
use common::*;
use std::f64::consts::PI;

fn closed_instance(name: &str) -> Inst {
    let i = Inst::new(name);
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_int(&[vr("cylinderCoupling")], &[1]), OK);
    // rack limit above the MCR rack: the bank needs a little more than the mean value model
    assert_eq!(i.set_real(&[vr("fuelIndex")], &[1.1]), OK);
    assert_eq!(i.exit_init(), OK);
    i
}

#[test]
fn paper_manoeuvre_in_closed_coupling_through_the_fmu() {
    let i = closed_instance("closed");
    assert_eq!(i.int("cylinderCoupling"), 1);
    let per_cyl: Vec<u32> = (1..=6)
        .flat_map(|c| {
            ["pressure", "peakPressure", "tangentialForce", "imep"]
                .map(|q| vr(&format!("cylinder[{c}].{q}")))
        })
        .collect();
    let (speed, setpoint) = (vr("shaftSpeed"), vr("speedSetpoint"));
    let dt = 0.002;
    let schedule = [(0.0, 105.0), (60.0, 83.3), (180.0, 95.5)];
    let mut window = [0.0f64; 250]; // 0.5 s mean: the instantaneous speed carries the ripple
    let mut worst_after_30 = [0.0f64; 3];
    for k in 0..(300.0 / dt) as usize {
        let t = k as f64 * dt;
        let seg = schedule.iter().rposition(|&(ts, _)| t >= ts).unwrap();
        let (t_step, n_set) = schedule[seg];
        assert_eq!(i.set_real(&[setpoint], &[n_set * PI / 30.0]), OK);
        assert_eq!(i.step(t, dt), OK, "t = {t}");
        let (s, n) = i.get_real(&[speed]);
        assert_eq!(s, OK);
        window[k % window.len()] = n[0] * 30.0 / PI;
        let mean = window.iter().sum::<f64>() / window.len() as f64;
        if t - t_step > 30.0 {
            worst_after_30[seg] = worst_after_30[seg].max((mean - n_set).abs());
        }
        if k % 500 == 0 {
            let (s, v) = i.get_real(&per_cyl);
            assert_eq!(s, OK);
            assert!(v.iter().all(|x| x.is_finite()), "non-finite at t = {t}");
            assert!(
                v.chunks(4).all(|c| c[0] > 0.5e5 && c[1] > 5e6),
                "t = {t}: {v:?}"
            );
        }
    }
    eprintln!("FMU closed coupling: worst 0.5 s mean speed error 30 s after each step {worst_after_30:?} rpm");
    for w in worst_after_30 {
        assert!(w < 0.5, "{w} rpm");
    }
}

#[test]
fn mean_value_mode_zeroes_cylinder_outputs_and_surrogate_is_rejected() {
    let i = Inst::new("mv");
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_int(&[vr("cylinderModel")], &[2]), OK);
    assert_eq!(i.exit_init(), OK);
    i.run(0.0, 0.1, 10);
    let (s, v) = i.get_real(&[vr("cylinder[1].pressure"), vr("peakPressure")]);
    assert_eq!(s, OK);
    assert_eq!(v, vec![0.0, 0.0]);

    let j = Inst::new("surrogate");
    assert_eq!(j.setup(0.0), OK);
    assert_eq!(j.enter_init(), OK);
    assert_eq!(j.set_int(&[vr("cylinderModel")], &[1]), OK);
    assert_eq!(j.exit_init(), ERROR);
    assert!(j.sink.has(ERROR, "logStatusError", "surrogate"));
}

#[test]
fn surrogate_mode_serves_cylinder_pressure_from_the_shipped_weights() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/build/resources");
    let uri = format!("file://{dir}");
    let (i, _) = Inst::try_new_at("surrogate-on", 1, &common::guid(), true, &uri);
    let i = i.expect("fmi2Instantiate failed");
    assert!(i.sink.has(OK, "logEvents", "surrogate weights loaded"));
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    assert_eq!(i.set_int(&[vr("cylinderModel")], &[1]), OK);
    assert_eq!(i.exit_init(), OK);
    let names = [
        "cylinder[1].pressure",
        "peakPressure",
        "compressionPressure",
    ];
    let vrs: Vec<_> = names.iter().map(|n| vr(n)).collect();
    let mut pressures = Vec::new();
    for k in 0..200 {
        assert_eq!(i.step(k as f64 * 0.01, 0.01), OK);
        let (s, v) = i.get_real(&vrs);
        assert_eq!(s, OK);
        assert!(v.iter().all(|x| x.is_finite()), "{v:?}");
        pressures.push(v[0]);
        if k > 100 {
            // at MCR the surrogate's peak pressure is the paper's 14.2 MPa within 3 %
            assert!((v[1] / 14.2e6 - 1.0).abs() < 0.03, "p_max {}", v[1]);
            assert!(v[2] > 0.8 * 12.9e6 && v[2] < v[1], "p_comp {}", v[2]);
        }
    }
    // the instantaneous pressure follows the crank: it swings between scavenge and firing
    let (lo, hi) = pressures
        .iter()
        .fold((f64::MAX, 0.0f64), |(a, b), &p| (a.min(p), b.max(p)));
    assert!(lo < 5e5 && hi > 5e6, "{lo} .. {hi}");
}

#[test]
fn enumeration_parameters_take_their_items_only() {
    let i = Inst::new("enum");
    assert_eq!(i.setup(0.0), OK);
    assert_eq!(i.enter_init(), OK);
    let (model, coupling) = (vr("cylinderModel"), vr("cylinderCoupling"));
    for bad in [-1, 3, 1_000_000] {
        assert_eq!(i.set_int(&[model], &[bad]), ERROR, "cylinderModel = {bad}");
    }
    assert!(i.sink.has(
        ERROR,
        "logStatusError",
        "0 = crankAngle, 1 = surrogate, 2 = meanValue"
    ));
    // a refused call applies none of its values
    assert_eq!(i.set_int(&[coupling, model], &[1, 7]), ERROR);
    assert_eq!((i.int("cylinderModel"), i.int("cylinderCoupling")), (0, 0));
    assert_eq!(i.set_int(&[coupling, model], &[1, 2]), OK);
    assert_eq!((i.int("cylinderModel"), i.int("cylinderCoupling")), (2, 1));
    assert_eq!(i.set_int(&[vr("fuelIndex")], &[1]), ERROR, "a Real");
    assert_eq!(i.set_int(&[vr("inputSampling")], &[2]), ERROR);
    assert_eq!(i.set_int(&[vr("inputSampling")], &[1]), OK);
    assert_eq!(i.int("inputSampling"), 1);
    assert_eq!(i.exit_init(), OK);
    // fixed parameters: not settable once initialized
    assert_eq!(i.set_int(&[model], &[0]), ERROR);
    assert_eq!(i.int("cylinderModel"), 2);
    i.run(0.0, 0.1, 5);
    assert!(i.real("shaftSpeed").is_finite());
}
