//! Trains the cylinder-pressure surrogate: the paper's baseline network and the product
//! network, prints their error tables and the training time, writes the product weights file.
//!
//! train-surrogate [--source synthetic|cylinder] [--out PATH] [--seed N] [--epochs N]
//!                 [--hidden 10,20,30,40] [--angle wrapped|sincos] [--target p|logp|logratio]
//!                 [--train-loads 30,50,..] [--val-loads 45,75,..] [--samples N] [--skip-baseline]

use marine_diesel::surrogate::experiment::{
    paper_baseline, product, BaselineConfig, BaselineResult, ProductConfig, ProductResult,
};
use marine_diesel::surrogate::format;
use marine_diesel::surrogate::metrics::{worst, TraceError};
use marine_diesel::surrogate::{AngleFeature, PressureSource, SyntheticSource, Target};
use std::path::PathBuf;
use std::process::ExitCode;

struct Args {
    source: String,
    out: PathBuf,
    seed: u64,
    epochs: Option<usize>,
    hidden: Option<Vec<usize>>,
    baseline: bool,
    angle: Option<AngleFeature>,
    target: Option<Target>,
    train_loads: Option<Vec<f64>>,
    val_loads: Option<Vec<f64>>,
    samples: Option<usize>,
}

/// "30,50,70" (percent) to fractions.
fn loads(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|x| x.trim().parse::<f64>().map(|v| v / 100.0))
        .collect::<Result<_, _>>()
        .map_err(|e| format!("loads: {e}"))
}

fn parse() -> Result<Args, String> {
    let mut a = Args {
        source: "synthetic".into(),
        out: PathBuf::from("target/surrogate/pressure.mdnn"),
        seed: 1,
        epochs: None,
        hidden: None,
        baseline: true,
        angle: None,
        target: None,
        train_loads: None,
        val_loads: None,
        samples: None,
    };
    let mut it = std::env::args().skip(1);
    while let Some(flag) = it.next() {
        let mut val = || it.next().ok_or(format!("{flag} needs a value"));
        match flag.as_str() {
            "--source" => a.source = val()?,
            "--out" => a.out = PathBuf::from(val()?),
            "--seed" => a.seed = val()?.parse().map_err(|e| format!("--seed: {e}"))?,
            "--epochs" => a.epochs = Some(val()?.parse().map_err(|e| format!("--epochs: {e}"))?),
            "--hidden" => {
                a.hidden = Some(
                    val()?
                        .split(',')
                        .map(|s| s.trim().parse::<usize>())
                        .collect::<Result<_, _>>()
                        .map_err(|e| format!("--hidden: {e}"))?,
                )
            }
            "--skip-baseline" => a.baseline = false,
            "--train-loads" => a.train_loads = Some(loads(&val()?)?),
            "--val-loads" => a.val_loads = Some(loads(&val()?)?),
            "--samples" => a.samples = Some(val()?.parse().map_err(|e| format!("--samples: {e}"))?),
            "--angle" => {
                a.angle = Some(match val()?.as_str() {
                    "wrapped" => AngleFeature::Wrapped,
                    "sincos" => AngleFeature::SinCos,
                    s => return Err(format!("--angle: wrapped or sincos, not {s}")),
                })
            }
            "--target" => {
                a.target = Some(match val()?.as_str() {
                    "p" => Target::Pressure,
                    "logp" => Target::LogPressure,
                    "logratio" => Target::LogRatio(2),
                    s => return Err(format!("--target: p or logp, not {s}")),
                })
            }
            "-h" | "--help" => return Err(USAGE.into()),
            _ => return Err(format!("unknown argument {flag}\n{USAGE}")),
        }
    }
    Ok(a)
}

const USAGE: &str = "usage: train-surrogate [--source synthetic|cylinder] [--out PATH] \
[--seed N] [--epochs N] [--hidden 10,20,30,40] [--angle wrapped|sincos] [--target p|logp|logratio] [--train-loads 30,50,...] [--val-loads 45,75,...] \
[--samples N] [--skip-baseline]";

fn row(e: &TraceError) -> String {
    format!(
        "{:>6.0} % | {:>7.3} | {:>7.3} | {:>9.3} | {:>+8.3} | {:>+8.3} | {:>7.3} | {:>7.3}",
        100.0 * e.load,
        e.p_max / 1e6,
        e.imep / 1e5,
        e.rmse_pct,
        e.p_max_err_pct,
        e.imep_err_pct,
        e.max_abs_pct,
        e.mean_rel_pct
    )
}

const HEAD: &str = "  load   | p_max   | IMEP    | RMSE      | p_max    | IMEP     | max|e|  | mean\n         | MPa     | bar     | % p_max   | err %    | err %    | % p_max | |e|/p %";

fn print_baseline(b: &BaselineResult) {
    println!("== Paper baseline: crank angle -> 60 tanh nodes -> p, 312 samples at 100 % load ==");
    println!(
        "epochs {} ({:?}), MSE on scaled data {:.3e} (goal 5e-5, initial {:.3e}), {:.2} s",
        b.report.epochs, b.report.stop, b.report.mse, b.report.initial_mse, b.seconds
    );
    println!("{HEAD}");
    println!("{}  (training samples)", row(&b.on_training));
    println!("{}  (angles between samples)", row(&b.between_samples));
}

fn print_product(p: &ProductResult, names: &[&str]) {
    println!(
        "\n== Product network: crank angle + operating point ({}) ==",
        names.join(", ")
    );
    println!(
        " hidden | params | epochs | stop       | scaled MSE | validation worst RMSE % p_max | s"
    );
    for c in &p.candidates {
        println!(
            " {:>6} | {:>6} | {:>6} | {:<10} | {:>10.3e} | {:>29.4} | {:.1}",
            c.hidden,
            c.hidden * (p.network.n_features() + 2) + 1,
            c.report.epochs,
            format!("{:?}", c.report.stop),
            c.report.mse,
            c.validation.rmse_pct,
            c.seconds
        );
    }
    println!(
        "chosen: {} hidden nodes (lowest validation error)",
        p.candidates[p.chosen].hidden
    );
    println!("held-out test loads:\n{HEAD}");
    for e in &p.test {
        println!("{}", row(e));
    }
    let w = worst(&p.test);
    println!(
        "worst held-out: RMSE {:.4} % p_max, p_max err {:+.3} %, IMEP err {:+.3} % \
(training loads worst RMSE {:.4} %)",
        w.rmse_pct, w.p_max_err_pct, w.imep_err_pct, p.on_training.rmse_pct
    );
    println!("product training time (all candidates): {:.2} s", p.seconds);
}

fn run(a: Args) -> Result<(), String> {
    let synthetic = SyntheticSource::default();
    let source: &dyn PressureSource = match a.source.as_str() {
        "synthetic" => {
            println!("source: SyntheticSource (a stand-in pressure shape, NOT the cylinder model)");
            &synthetic
        }
        "cylinder" => {
            return Err(
                "--source cylinder: the crank-angle cylinder model is not wired to the \
                        surrogate yet; use --source synthetic"
                    .into(),
            )
        }
        s => return Err(format!("unknown source {s}\n{USAGE}")),
    };
    let t0 = std::time::Instant::now();
    if a.baseline {
        let mut bc = BaselineConfig::default();
        bc.train.seed = a.seed;
        print_baseline(&paper_baseline(source, &bc)?);
    }
    let mut pc = ProductConfig::default();
    pc.train.seed = a.seed;
    if let Some(e) = a.epochs {
        pc.train.max_epochs = e;
    }
    if let Some(x) = a.angle {
        pc.angle = x;
    }
    if let Some(x) = a.target {
        pc.target = x;
    }
    if let Some(x) = a.train_loads {
        pc.train_loads = x;
    }
    if let Some(x) = a.val_loads {
        pc.validation_loads = x;
    }
    if let Some(x) = a.samples {
        pc.n_samples = x;
    }
    if let Some(h) = a.hidden {
        pc.hidden_candidates = h;
    }
    let p = product(source, &pc)?;
    print_product(&p, &source.operating_point_names());
    format::save(&p.network, &a.out)?;
    println!(
        "wrote {} ({} hidden nodes, seed {}); total time {:.2} s",
        a.out.display(),
        p.network.n_hidden,
        a.seed,
        t0.elapsed().as_secs_f64()
    );
    Ok(())
}

fn main() -> ExitCode {
    match parse().and_then(run) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("train-surrogate: {e}");
            ExitCode::from(2)
        }
    }
}
