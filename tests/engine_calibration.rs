//! The calibration (scripts/calibrate, src/tooling/calibrate): the fitter recovers known
//! constants, on a small synthetic problem and on engine data made by the model itself; the
//! calibration file's writer reads back to the same bits; bad input is refused with what is
//! wrong named; the calibrated 7S80ME-C9.2 and 8S50MC-C, reloaded from their files (no
//! refit), give the residual tables the README shows, fitted on both points and with each held
//! out. The 7S80ME-C9.2's refit that reproduces its shipped files is ignored here (scripts/run
//! runs it); the 8S50MC-C's, one constant, runs here.

mod readme_section;

use marine_diesel::config::file::{load, Calibration, EngineFile};
use marine_diesel::config::EngineSpec;
use marine_diesel::tooling::calibrate::{
    cli, fit, free, lm, model, residuals, table, targets, write,
};
use std::path::{Path, PathBuf};

fn engines(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("engines")
        .join(name)
}

const SHEET: &str = "7S80ME-C9.toml";
/// The held-out calibrations: load held out, file.
const HELD_OUT: [(f64, &str); 2] = [
    (80.0, "held-out/7S80ME-C9.hold-out-80.calibration.toml"),
    (100.0, "held-out/7S80ME-C9.hold-out-100.calibration.toml"),
];
/// The reference engine (the paper's 6S60MC with the MC project guide's part-load changes) and
/// its held-out calibration.
const REFERENCE_SHEET: &str = "6S60MC.toml";
const REFERENCE_HELD_OUT: [(f64, &str); 1] =
    [(75.0, "held-out/6S60MC.hold-out-75.calibration.toml")];
/// The engine from project-guide data alone, and its held-out calibrations.
const GUIDE_SHEET: &str = "8S50MC-C.toml";
const GUIDE_HELD_OUT: [(f64, &str); 2] = [
    (80.0, "held-out/8S50MC-C.hold-out-80.calibration.toml"),
    (100.0, "held-out/8S50MC-C.hold-out-100.calibration.toml"),
];

fn options(n: usize, lower: f64, upper: f64) -> lm::Options {
    lm::Options {
        max_iterations: 50,
        fd_step: 1e-7,
        lower: vec![lower; n],
        upper: vec![upper; n],
        cost_tolerance: 1e-14,
    }
}

/// y = a exp(-b t) + c t on 41 points from known a, b, c: Levenberg-Marquardt from far away
/// finds them; with b bounded below its true value, it ends on the bound.
#[test]
fn the_fitter_recovers_known_constants() {
    let truth = [2.5, 0.7, 0.3];
    let model = |x: &[f64], t: f64| x[0] * (-x[1] * t).exp() + x[2] * t;
    let ts: Vec<f64> = (0..41).map(|k| k as f64 * 0.5).collect();
    let data: Vec<f64> = ts.iter().map(|&t| model(&truth, t)).collect();
    let residuals = |x: &[f64]| -> Result<Vec<f64>, String> {
        Ok(ts
            .iter()
            .zip(&data)
            .map(|(&t, d)| model(x, t) - d)
            .collect())
    };
    let mut lines = 0;
    let fit = lm::levenberg_marquardt(
        residuals,
        &[1.0, 0.1, 0.0],
        &options(3, -10.0, 10.0),
        |_| lines += 1,
    )
    .unwrap();
    println!(
        "x {:?}, cost {:e}, {} iterations",
        fit.x, fit.cost, fit.iterations
    );
    assert!(fit.converged);
    assert_eq!(lines, fit.iterations + 1, "a progress line per iteration");
    for (x, t) in fit.x.iter().zip(truth) {
        assert!((x - t).abs() < 1e-6, "{x} against {t}");
    }
    let mut o = options(3, -10.0, 10.0);
    o.upper[1] = 0.5;
    let bounded = lm::levenberg_marquardt(residuals, &[1.0, 0.1, 0.0], &o, |_| {}).unwrap();
    assert_eq!(bounded.x[1], 0.5, "{:?}", bounded.x);
    assert!(bounded.cost > 1e-6);
}

/// The engine's fit on "measurements" the model made with known constants (the 7S80ME-C9.2
/// with its scaled turbocharger and combustion constants moved by a few %): the fitter finds
/// them again.
#[test]
fn the_engine_fit_recovers_constants_the_model_measured() {
    let (mut file, _) = load(&engines(SHEET)).unwrap();
    let truth: [(&str, f64); 7] = [
        ("combustion.eta_i_peak", 1.04),
        ("combustion.eta_i_curvature", 0.8),
        ("combustion.exhaust_constant_K", 1.06),
        ("compressor.h_max", 0.93),
        ("compressor.eta_max", 0.97),
        ("turbine.area_m2", 0.95),
        ("turbine.eta_max", 1.03),
    ];
    let scaled = file.spec(None).unwrap();
    let frees: Vec<_> = truth
        .iter()
        .map(|(k, _)| free::by_key(k).unwrap_or_else(|| panic!("{k} is not a free constant")))
        .collect();
    let mut cal = Calibration::default();
    for (f, (_, m)) in frees.iter().zip(truth) {
        (f.set)(&mut cal, &scaled, (f.get)(&scaled) * m);
    }
    let true_spec = file.spec(Some(&cal)).unwrap();
    // every mean value quantity the fit uses at its points, the SFOC and its changes against
    // MCR (no p_max: the delivery law and the VIT stay as scaled)
    for m in file.measured.iter_mut() {
        m.p_max_bar = None;
        m.sfoc_g_kwh = Some(1.0);
    }
    let targets = targets::targets(&file);
    let values = model::evaluate(&file, &true_spec, &targets).unwrap();
    for (t, v) in targets.iter().zip(values) {
        let m = &mut file.measured[t.point];
        match t.key {
            "sfoc_g_kWh" => m.sfoc_g_kwh = Some(v),
            "scavenge_pressure_bar" => m.scavenge_pressure_bar = Some(v),
            "exhaust_receiver_pressure_bar" => m.exhaust_receiver_pressure_bar = Some(v),
            "exhaust_receiver_temperature_K" => m.exhaust_receiver_temperature_k = Some(v),
            "after_turbine_temperature_K" => m.after_turbine_temperature_k = Some(v),
            "tc_speed_rpm" => m.tc_speed_rpm = Some(v),
            "sfoc_change_percent" => m.sfoc_change_percent = Some(v),
            _ => {}
        }
    }
    let mut lines = Vec::new();
    // without the pull towards the start, which would bias what the data pin only together
    // (the delivery coefficient against the exhaust constant)
    let settings = fit::Settings {
        prior_weight: 0.0,
        ..fit::Settings::default()
    };
    let out = fit::calibrate(&file, &Calibration::default(), None, settings, |l| {
        lines.push(l.to_string())
    })
    .unwrap();
    println!("{}", lines.join("\n"));
    println!("{}", table::constants(&out.freed));
    for (f, (k, m)) in frees.iter().zip(truth) {
        let got = out
            .freed
            .iter()
            .find(|x| x.free.key == k)
            .unwrap_or_else(|| panic!("{k} not freed"));
        let want = (f.get)(&scaled) * m;
        println!("{k}: fitted {} against {want}", got.fitted);
        assert!(
            (got.fitted / want - 1.0).abs() < 2e-3,
            "{k}: fitted {} against {want}",
            got.fitted
        );
    }
    for (t, a) in out.targets.iter().zip(&out.after) {
        if t.fits(None) {
            assert!((a / t.measured - 1.0).abs() < 0.005, "{t:?}: {a}");
        }
    }
}

/// The writer's text reads back to the same calibration, bit for bit (the 6S60MC's, every
/// constant of it).
#[test]
fn a_written_calibration_reads_back_to_the_same_bits() {
    let text = std::fs::read_to_string(engines("6S60MC.calibration.toml")).unwrap();
    let c = Calibration::parse(&text).unwrap();
    let written = write::calibration_toml(&c, "a comment\nover two lines");
    let back = Calibration::parse(&written).unwrap();
    assert_eq!(back, c);
    assert_eq!(format!("{back:?}"), format!("{c:?}"));
    let (file, _) = load(&engines("6S60MC.toml")).unwrap();
    assert_eq!(file.spec(Some(&back)).unwrap(), EngineSpec::default());
}

fn says(e: &str, parts: &[&str]) {
    for p in parts {
        assert!(e.contains(p), "{e:?} does not say {p:?}");
    }
}

fn run(args: &[&str]) -> Result<(), String> {
    let a: Vec<String> = args.iter().map(|s| s.to_string()).collect();
    cli::parse_args(&a).and_then(|a| cli::run(&a, |_| {}))
}

/// Bad input is refused before any fit, naming the key, the option or the file.
#[test]
fn bad_input_is_named() {
    let dir = std::env::temp_dir().join(format!("engine_calibration_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let sheet = std::fs::read_to_string(engines(SHEET)).unwrap();
    let x = dir.join("X.toml");
    let xs = x.to_str().unwrap();
    // an unknown key in the data sheet
    std::fs::write(&x, sheet.replace("bore_m = 0.800", "bore_mm = 800.0")).unwrap();
    let e = run(&[xs]).unwrap_err();
    println!("{e}");
    says(&e, &["X.toml", "bore_mm"]);
    // no measured points
    let cut = sheet.find("[[measured]]").unwrap();
    std::fs::write(&x, &sheet[..cut]).unwrap();
    let e = run(&[xs]).unwrap_err();
    println!("{e}");
    says(&e, &["X.toml", "[[measured]]"]);
    // a held-out load that is not a point, and an unknown option
    std::fs::write(&x, &sheet).unwrap();
    let e = run(&[xs, "--hold-out", "90"]).unwrap_err();
    println!("{e}");
    says(&e, &["--hold-out 90", "80, 100"]);
    let e = run(&[xs, "--hold-out", "ninety"]).unwrap_err();
    says(&e, &["--hold-out ninety", "not a number"]);
    let e = run(&[xs, "--fast"]).unwrap_err();
    says(&e, &["unknown option --fast", "usage"]);
    // a bad companion calibration names its file and key
    std::fs::write(dir.join("X.calibration.toml"), "[turbine]\narea = 0.1\n").unwrap();
    let e = run(&[xs]).unwrap_err();
    println!("{e}");
    says(&e, &["X.calibration.toml", "area"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The residual table of the calibration in `cal` (None: the companion), against the scaled
/// engine, for the README.
fn reloaded(file: &EngineFile, cal: &Calibration, held_out: Option<f64>) -> String {
    let before = file.spec(None).unwrap();
    let after = file.spec(Some(cal)).unwrap();
    table::report(file, &before, &after, held_out).unwrap()
}

/// Error, %, of the reloaded calibration's model at `load` for `key` served by `served`.
fn err_at(
    file: &EngineFile,
    spec: &EngineSpec,
    load_pct: f64,
    key: &str,
    served: targets::Served,
) -> f64 {
    let t: Vec<_> = targets::targets(file)
        .into_iter()
        .filter(|t| t.load_percent == load_pct && t.key == key && t.served == served)
        .collect();
    assert_eq!(t.len(), 1, "{key} at {load_pct} %");
    let v = model::evaluate(file, spec, &t).unwrap()[0];
    (v / t[0].measured - 1.0) * 100.0
}

/// The README's tables of an engine: fitted on all its points with `companion`, and with each
/// load of `held_out` held out with the calibration file given there.
fn readme_tables(file: &EngineFile, companion: &Calibration, held_out: &[(f64, &str)]) -> String {
    let fitted = reloaded(file, companion, None);
    println!("{fitted}");
    let what = if file.measured.iter().any(|m| m.validation) {
        "all its measured points but its validation points"
    } else {
        "all its measured points"
    };
    let mut text = format!("{} fitted on {what}:\n{fitted}", file.engine.name);
    for &(load_pct, name) in held_out {
        let c = Calibration::parse(&std::fs::read_to_string(engines(name)).unwrap()).unwrap();
        let t = reloaded(file, &c, Some(load_pct));
        println!("{t}");
        text += &format!("\nwith {load_pct} % load held out:\n{t}");
    }
    text
}

/// The calibrated 7S80ME-C9.2 from its files (no refit): the README's tables, fitted on both
/// points and with each held out, are what the shipped calibrations give; fitted, it meets
/// the SFOC and p_max at MCR in both couplings within 1 % and every fitted quantity within 5 %,
/// where the scaled engine was up to 18 % off.
#[test]
fn the_calibrated_7s80mec9_meets_its_readme_tables() {
    use targets::Served::*;
    let path = engines(SHEET);
    let (file, spec) = load(&path).unwrap();
    let (_, companion) = cli::load_start(&path).unwrap();
    assert!(companion.source.is_some(), "no companion calibration");
    let text = readme_tables(&file, &companion, &HELD_OUT);
    for (key, served) in [
        ("sfoc_g_kWh", MeanValue),
        ("p_max_bar", Open),
        ("p_max_bar", Closed),
    ] {
        let e = err_at(&file, &spec, 100.0, key, served);
        assert!(e.abs() < 1.0, "{key} ({}) at MCR: {e:+.2} %", served.name());
    }
    let targets = targets::targets(&file);
    let after = model::evaluate(&file, &spec, &targets).unwrap();
    let before = model::evaluate(&file, &file.spec(None).unwrap(), &targets).unwrap();
    let worst = |v: &[f64]| {
        targets
            .iter()
            .zip(v)
            .filter(|(t, _)| t.fits(None))
            .map(|(t, &m)| t.error(m).abs())
            .fold(0.0, f64::max)
    };
    let (wb, wa) = (worst(&before), worst(&after));
    println!("worst fitted residual: scaled {wb:.2} %, calibrated {wa:.2} %");
    assert!(
        wa < 5.0 && wb > 3.0 * wa,
        "scaled {wb} %, calibrated {wa} %"
    );
    readme_section::hold(
        "calibration-7S80ME-C9",
        &readme_section::fenced(&text),
        "cargo test --release --test engine_calibration",
    );
}

/// The residual table of the calibration `cal` of `file` alone (the reference engine has no
/// scaled engine before its calibration: scaled, it is itself) and what it does not meet.
fn residuals_alone(file: &EngineFile, cal: &Calibration, held_out: Option<f64>) -> String {
    let t = targets::targets(file);
    let a = model::evaluate(file, &file.spec(Some(cal)).unwrap(), &t).unwrap();
    table::residuals(&t, None, &a, held_out) + &table::unmet(&t, &a, held_out)
}

/// The calibrated 6S60MC from its files: the paper's Table 2 within 1 % in both couplings at
/// every load, the project guide's part-load changes of the exhaust amount and temperature
/// within its tolerances; the README's tables (fitted, and with 75 % held out) are what the shipped
/// calibrations give.
#[test]
fn the_calibrated_6s60mc_meets_table_2_and_its_readme_tables() {
    use targets::Served::*;
    let path = engines(REFERENCE_SHEET);
    let (file, spec) = load(&path).unwrap();
    let (_, companion) = cli::load_start(&path).unwrap();
    for load_pct in [50.0, 75.0, 100.0] {
        for key in ["p_max_bar", "p_comp_bar"] {
            for served in [Open, Closed] {
                let e = err_at(&file, &spec, load_pct, key, served);
                println!("{load_pct} % {key} ({}): {e:+.2} %", served.name());
                assert!(
                    e.abs() < 1.0,
                    "{key} ({}) at {load_pct} %: {e:+.2} %",
                    served.name()
                );
            }
        }
    }
    // the project guide's part-load changes within the guide's tolerances
    let targets = targets::targets(&file);
    let values = model::evaluate(&file, &spec, &targets).unwrap();
    for (t, &v) in targets.iter().zip(&values) {
        if !targets::against_mcr(t.key) {
            continue;
        }
        let (e, tol) = (t.error(v), t.tolerance(targets::FITTED_TOL));
        println!(
            "{} % {}: {e:+.2} {} (tolerance {tol})",
            t.load_percent,
            t.key,
            t.error_unit()
        );
        assert!(e.abs() <= tol, "{} at {} %: {e:+.2}", t.key, t.load_percent);
    }
    // and every other fitted quantity, the couplings' agreements included, within its own
    for (t, &v) in targets.iter().zip(&values).filter(|(t, _)| t.fits(None)) {
        let (e, tol) = (t.error(v), t.allowed(None));
        assert!(e.abs() <= tol, "{} at {} %: {e:+.2}", t.key, t.load_percent);
    }
    let fitted = residuals_alone(&file, &companion, None);
    println!("{fitted}");
    let what = if file.measured.iter().any(|m| m.validation) {
        "all its measured points but its validation points"
    } else {
        "all its measured points"
    };
    let mut text = format!("{} fitted on {what}:\n{fitted}", file.engine.name);
    for (load_pct, name) in REFERENCE_HELD_OUT {
        let c = Calibration::parse(&std::fs::read_to_string(engines(name)).unwrap()).unwrap();
        let t = residuals_alone(&file, &c, Some(load_pct));
        println!("{t}");
        text += &format!("\nwith {load_pct} % load held out:\n{t}");
    }
    readme_section::hold(
        "calibration-6S60MC",
        &readme_section::fenced(&text),
        "cargo test --release --test engine_calibration",
    );
}

/// `scripts/calibrate` on the sheet `sheet`, on all its points and with each load of
/// `held_out` held out, writes its shipped calibration files again, byte for byte; its copies
/// go to `dir`.
fn refit_reproduces(sheet: &str, held_out: &[(f64, &str)], dir: &Path) {
    let companion = sheet.replace(".toml", ".calibration.toml");
    let mut cases = vec![(None, engines(&companion))];
    cases.extend(held_out.iter().map(|&(l, n)| (Some(l), engines(n))));
    for (k, (hold_out, shipped)) in cases.into_iter().enumerate() {
        // the full fit starts from a copy of the sheet without its companion, as it was made
        let x = dir.join(format!("refit{k}.toml"));
        std::fs::copy(engines(sheet), &x).unwrap();
        let out = dir.join(format!("refit{k}.calibration.out.toml"));
        let args = cli::Args {
            engine: x,
            hold_out,
            out: Some(out.clone()),
        };
        cli::run(&args, |l| println!("{l}")).unwrap();
        let made = std::fs::read_to_string(&out).unwrap();
        let want = std::fs::read_to_string(&shipped).unwrap();
        // the sheet's name in the comment and source is the copy's
        let made = made.replace(&format!("refit{k}.toml"), sheet);
        assert_eq!(made, want, "{}", shipped.display());
    }
}

/// The refit: `scripts/calibrate` on the 7S80ME-C9.2, on all points and with each held out,
/// writes the shipped calibration files again, byte for byte (deterministic, and the files
/// are what the command makes); the 6S60MC's calibration is the fit's fixed point.
#[test]
#[ignore = "four full refits: scripts/run runs it"]
fn the_refit_reproduces_the_shipped_calibrations() {
    let dir = std::env::temp_dir().join(format!("engine_refit_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    refit_reproduces(SHEET, &HELD_OUT, &dir);
    // the 6S60MC with 75 % held out, from a copy of its sheet alone
    for (load_pct, name) in REFERENCE_HELD_OUT {
        let x = dir.join(REFERENCE_SHEET);
        std::fs::copy(engines(REFERENCE_SHEET), &x).unwrap();
        let out = dir.join("held-out.toml");
        let args = cli::Args {
            engine: x,
            hold_out: Some(load_pct),
            out: Some(out.clone()),
        };
        cli::run(&args, |l| println!("{l}")).unwrap();
        let made = std::fs::read_to_string(&out).unwrap();
        assert_eq!(
            made,
            std::fs::read_to_string(engines(name)).unwrap(),
            "{name}"
        );
        std::fs::remove_file(dir.join(REFERENCE_SHEET)).unwrap();
    }
    // the 6S60MC from a copy of its two files
    let x = dir.join("R.toml");
    std::fs::copy(engines("6S60MC.toml"), &x).unwrap();
    std::fs::copy(
        engines("6S60MC.calibration.toml"),
        dir.join("R.calibration.toml"),
    )
    .unwrap();
    let out = dir.join("R.out.toml");
    let args = cli::Args {
        engine: x.clone(),
        hold_out: None,
        out: Some(out.clone()),
    };
    cli::run(&args, |l| println!("{l}")).unwrap();
    let made = Calibration::parse(&std::fs::read_to_string(&out).unwrap()).unwrap();
    let shipped =
        Calibration::parse(&std::fs::read_to_string(engines("6S60MC.calibration.toml")).unwrap())
            .unwrap();
    // the shipped calibration is the fit's fixed point: refitted from itself, every constant
    // stays within a fiftieth of the scale the fit moves it by, and no other moves
    let (file, _) = load(&x).unwrap();
    let (a, b) = (
        file.spec(Some(&made)).unwrap(),
        file.spec(Some(&shipped)).unwrap(),
    );
    let mut made = made;
    for f in free::ALL.iter().filter(|f| (f.applies)(&b)) {
        let (m, s) = ((f.get)(&a), (f.get)(&b));
        assert!(
            (m - s).abs() <= 0.02 * f.scale_at(s),
            "{}: refitted {m}, shipped {s}",
            f.key
        );
        (f.set)(&mut made, &a, s);
    }
    made.source = shipped.source.clone();
    made.cylinder.vit_soi_deg = shipped.cylinder.vit_soi_deg;
    assert_eq!(made, shipped);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// The 8S50MC-C, from project-guide data alone (the SFOC at 80 and 100 % load), reloaded from
/// its files: the README's tables are what its shipped calibrations give; fitted, the SFOC is
/// within 1 % at both points and nearer than the scaled engine's, and held out within 2 %.
#[test]
fn the_calibrated_8s50mcc_meets_its_readme_tables() {
    let path = engines(GUIDE_SHEET);
    let (file, spec) = load(&path).unwrap();
    let (_, companion) = cli::load_start(&path).unwrap();
    assert!(companion.source.is_some(), "no companion calibration");
    let text = readme_tables(&file, &companion, &GUIDE_HELD_OUT);
    let targets = targets::targets(&file);
    assert!(
        targets
            .iter()
            .all(|t| ["sfoc_g_kWh", "rack_at_mcr_percent"].contains(&t.key)),
        "{targets:?}"
    );
    let targets: Vec<_> = targets
        .into_iter()
        .filter(|t| t.key == "sfoc_g_kWh")
        .collect();
    let err = |spec: &EngineSpec| -> Vec<f64> {
        let v = model::evaluate(&file, spec, &targets).unwrap();
        targets
            .iter()
            .zip(v)
            .map(|(t, m)| (m / t.measured - 1.0) * 100.0)
            .collect()
    };
    let worst = |e: &[f64]| e.iter().fold(0.0, |w: f64, x| w.max(x.abs()));
    let (before, after) = (err(&file.spec(None).unwrap()), err(&spec));
    println!("scaled {before:?} %, calibrated {after:?} %");
    assert!(
        worst(&after) < 1.0 && worst(&after) < worst(&before),
        "scaled {before:?} %, calibrated {after:?} %"
    );
    for (load_pct, name) in GUIDE_HELD_OUT {
        let c = Calibration::parse(&std::fs::read_to_string(engines(name)).unwrap()).unwrap();
        let e = err_at(
            &file,
            &file.spec(Some(&c)).unwrap(),
            load_pct,
            "sfoc_g_kWh",
            targets::Served::MeanValue,
        );
        assert!(e.abs() < 2.0, "SFOC at {load_pct} % held out: {e:+.2} %");
    }
    readme_section::hold(
        "calibration-8S50MC-C",
        &readme_section::fenced(&text),
        "cargo test --release --test engine_calibration",
    );
}

/// The refit of the 8S50MC-C (one constant on two points: fast enough to run with the tests):
/// `scripts/calibrate` writes its three shipped calibration files again.
#[test]
fn the_8s50mcc_refit_reproduces_its_shipped_calibrations() {
    let dir = std::env::temp_dir().join(format!("engine_refit_guide_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    refit_reproduces(GUIDE_SHEET, &GUIDE_HELD_OUT, &dir);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A validation point (`validation = true`, the 7S80ME-C9.2's 15 % load) is held out of every
/// fit: its quantities are not fitted, the tables mark them and hold them to the held-out
/// tolerance.
#[test]
fn a_validation_point_is_never_fitted() {
    let file = EngineFile::parse(&std::fs::read_to_string(engines(SHEET)).unwrap()).unwrap();
    let ts = targets::targets(&file);
    let held: Vec<&targets::Target> = ts.iter().filter(|t| t.validation).collect();
    assert!(!held.is_empty());
    for t in &held {
        assert!(
            !t.fits(None) && !t.fits(Some(80.0)) && t.held(None),
            "{t:?}"
        );
        assert_eq!(table::role(t, None), "validation");
    }
    // off by 10 % and its whole allowance at the validation point (a change against MCR counts
    // in points), exact elsewhere: listed as not met
    let after: Vec<f64> = ts
        .iter()
        .map(|t| match t.validation {
            true => t.measured * 1.1 + t.allowed(None),
            false => t.measured,
        })
        .collect();
    let unmet = table::unmet(&ts, &after, None);
    assert_eq!(unmet.lines().count(), held.len(), "{unmet}");
    assert!(unmet.contains("(target 2 %, validation)"), "{unmet}");
}

/// The rows of the picture of model against measurement (`residuals` binary,
/// scripts/calibration_plot.py): every shipped engine with its calibration on all its points
/// and each held-out calibration, the measured values only (no agreement between the
/// couplings), each held-out fit marking its load held out with the held-out tolerance; the
/// 6S60MC's Table 2 inside 1 % as its residual table has it.
#[test]
fn the_pictures_rows_cover_every_calibration() {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("engines");
    let rows = residuals::shipped(&dir).unwrap();
    let fits = |engine: &str| {
        let mut f: Vec<String> = rows
            .iter()
            .filter(|r| r.engine == engine)
            .map(|r| r.fit.clone())
            .collect();
        f.dedup();
        f
    };
    assert_eq!(fits("6S60MC"), ["all points", "75 % held out"]);
    assert_eq!(
        fits("7S80ME-C9.2"),
        ["all points", "80 % held out", "100 % held out"]
    );
    assert_eq!(
        fits("8S50MC-C"),
        ["all points", "80 % held out", "100 % held out"]
    );
    for r in &rows {
        assert!(r.model.is_finite() && r.error.is_finite(), "{r:?}");
        assert!(!r.quantity.starts_with("closed_to_mean_value"), "{r:?}");
        let held = r
            .fit
            .strip_suffix(" % held out")
            .map(|l| l.parse::<f64>().unwrap());
        if held == Some(r.load_percent) {
            assert!(r.role.starts_with("held out"), "{r:?}");
            if r.unit == "%" {
                assert_eq!(r.tolerance, table::HELD_OUT_TOL, "{r:?}");
            }
        }
        if r.role.starts_with("validation") {
            assert_eq!(r.tolerance, table::HELD_OUT_TOL, "{r:?}");
        }
    }
    let table2 = rows.iter().filter(|r| {
        r.engine == "6S60MC"
            && r.fit == "all points"
            && matches!(r.quantity, "p_max_bar" | "p_comp_bar")
    });
    assert_eq!(table2.clone().count(), 12);
    for r in table2 {
        assert!(r.error.abs() < 1.0, "{r:?}");
    }
}

/// A constant with a measured quantity of its own that the points cannot free is named, with
/// why: the 7S80ME-C9.2's exhaust gas bypass with 100 % held out (its 80 % point alone lies
/// below the opening) stays shut, and the command says so.
#[test]
fn a_constant_the_points_cannot_free_is_named() {
    let dir = std::env::temp_dir().join(format!("engine_kept_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let x = dir.join(SHEET);
    std::fs::copy(engines(SHEET), &x).unwrap();
    let out = dir.join("held-out.toml");
    let args = cli::Args {
        engine: x,
        hold_out: Some(100.0),
        out: Some(out.clone()),
    };
    let mut lines = Vec::new();
    cli::run(&args, |l| lines.push(l.to_string())).unwrap();
    let said = lines.join("\n");
    println!("{said}");
    let line = lines
        .iter()
        .find(|l| l.starts_with("not freed: turbine.bypass_area_m2"))
        .unwrap_or_else(|| panic!("the bypass is not named:\n{said}"));
    assert!(
        line.contains("needs 2 load points") && line.contains("the fit has 1"),
        "{line}"
    );
    let written = std::fs::read_to_string(&out).unwrap();
    assert!(!written.contains("bypass_area_m2"), "{written}");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A point off the propeller law (`propeller_law = false`: a constant-speed shop test, a
/// controllable-pitch propeller) runs at its speed against its power's torque: the 6S60MC's
/// 50 % point (83.3 rpm) given 20 % more power than the law's there gives that power, and more
/// boost and a higher p_max than on the law; without its power the sheet is refused.
#[test]
fn a_point_off_the_propeller_law_runs_at_its_speed_against_its_power() {
    use targets::Served::*;
    let (on_law, spec) = load(&engines(REFERENCE_SHEET)).unwrap();
    assert_eq!(on_law.measured[1].load_percent, 50.0);
    let mut off = on_law.clone();
    off.measured[1].propeller_law = false;
    let kw = 0.6 * on_law.engine.mcr_power_kw;
    // the value of `key` at the point, its power given (and a scavenge pressure, so that the
    // mean value engine's is among the targets)
    let at = |file: &EngineFile, key: &str, served: targets::Served| {
        let mut f = file.clone();
        f.measured[1].power_kw = Some(kw);
        f.measured[1].scavenge_pressure_bar = Some(2.0);
        let t: Vec<_> = targets::targets(&f)
            .into_iter()
            .filter(|t| t.load_percent == 50.0 && t.key == key && t.served == served)
            .collect();
        model::evaluate(&f, &spec, &t).unwrap()[0]
    };
    let power = at(&off, "power_kW", MeanValue);
    println!("off the law: {power:.1} kW against {kw:.1} kW");
    assert!((power / kw - 1.0).abs() < 0.002, "{power} kW against {kw}");
    let on_power = at(&on_law, "power_kW", MeanValue);
    assert!(on_power < 0.9 * kw, "on the law {on_power} kW");
    for (key, served) in [("scavenge_pressure_bar", MeanValue), ("p_max_bar", Open)] {
        let (a, b) = (at(&off, key, served), at(&on_law, key, served));
        println!("{key}: {a:.2} off the law, {b:.2} on it");
        assert!(a > 1.03 * b, "{key}: {a} off the law, {b} on it");
    }
    let text = std::fs::read_to_string(engines(REFERENCE_SHEET)).unwrap();
    let bad = text.replacen(
        "speed_rpm = 83.3",
        "speed_rpm = 83.3\npropeller_law = false",
        1,
    );
    let e = EngineFile::parse(&bad).unwrap_err();
    says(
        &e,
        &["measured[1].propeller_law = false", "measured[1].power_kW"],
    );
}
