//! The engine's fit: the free constants (normalised by their scales) moved by
//! Levenberg-Marquardt on the relative residuals, in %, of the fitted quantities at the fitting
//! points, with a weak pull towards the start values (so that a direction the data do not see
//! stays where it was instead of drifting), and where least squares leaves a fitted quantity
//! outside its tolerance, a second stage that weighs each error beyond most of its tolerance
//! heavily (kept where it meets more targets). The fitted constants are rounded to the digits the
//! calibration file keeps, and the tables are computed with the rounded ones: the file gives
//! what the table says.

use super::free::{Free, ALL};
use super::lm::{self, Iteration};
use super::model::evaluate;
use super::targets::{targets, Target, FITTED_TOL};
use crate::config::file::{Calibration, EngineFile};
use crate::config::EngineSpec;

/// Significant digits of a fitted constant in the calibration file.
pub const DIGITS: usize = 5;

/// How a calibration fits.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Settings {
    /// Residual, %, that one scale's move of a constant away from its start value costs.
    pub prior_weight: f64,
    /// Iterations at most (each a Jacobian and one or more trial steps), per stage.
    pub max_iterations: usize,
    /// Weight of a fitted quantity's error beyond `GOAL_START` of its tolerance, in the second
    /// stage (run where the least-squares fit leaves a fitted quantity outside its tolerance).
    pub goal_weight: f64,
}

/// Share of its tolerance where a fitted quantity's goal term starts: the second stage aims a
/// little inside the tolerance, so that the rounded constants stay inside it.
pub const GOAL_START: f64 = 0.9;

impl Default for Settings {
    fn default() -> Self {
        Settings {
            prior_weight: 0.3,
            max_iterations: 20,
            goal_weight: 10.0,
        }
    }
}

/// A freed constant: its start value and its fitted value (file units).
#[derive(Debug, Clone)]
pub struct Freed {
    pub free: &'static Free,
    pub start: f64,
    pub fitted: f64,
}

/// What a calibration did.
#[derive(Debug, Clone)]
pub struct Outcome {
    pub calibration: Calibration,
    pub freed: Vec<Freed>,
    /// The constants with a measured quantity of their own that the fit could not free, and
    /// why (too few load points, a quantity they also need).
    pub kept: Vec<(&'static Free, String)>,
    /// Every measured value, with the model before (at the start: the freed constants at
    /// their scaled values, the others as the companion file had them) and after the fit.
    pub targets: Vec<Target>,
    pub before: Vec<f64>,
    pub after: Vec<f64>,
    /// The load point left out of the fit, %.
    pub held_out: Option<f64>,
    pub fit: lm::Fit,
    /// Condition number of the fitted quantities' Jacobian in the normalised constants, at the
    /// last iteration (without the pull to the start): how well the data alone pin the freed
    /// constants.
    pub condition: f64,
}

/// `x` rounded to `DIGITS` significant digits.
pub fn round(x: f64) -> f64 {
    format!("{:.*e}", DIGITS - 1, x).parse().unwrap_or(x)
}

/// The calibration `start` with the free constants `frees` at `values` (file units); `base` is
/// the spec of `start`.
fn with_values(
    start: &Calibration,
    base: &EngineSpec,
    frees: &[&'static Free],
    values: &[f64],
) -> Calibration {
    let mut c = start.clone();
    for (f, &v) in frees.iter().zip(values) {
        (f.set)(&mut c, base, v);
    }
    c
}

/// Load points of `fitting` with a quantity that informs `f`.
fn informing_points(f: &Free, fitting: &[Target]) -> usize {
    let mut points: Vec<usize> = fitting
        .iter()
        .filter(|t| f.informed_by.contains(&t.key))
        .map(|t| t.point)
        .collect();
    points.dedup();
    points.len()
}

/// Whether a constant is freed on the fitted quantities.
enum Freeing {
    Freed,
    /// None of its quantities is measured: it stays as scaled, nothing to say.
    Unmeasured,
    /// Its quantities are measured, but too few or without one it also needs: the reason.
    Kept(String),
}

/// Whether the constant `f` is freed on the quantities `fitting`, and if not, why.
fn freeing(f: &Free, fitting: &[Target]) -> Freeing {
    let points = informing_points(f, fitting);
    if points == 0 {
        return Freeing::Unmeasured;
    }
    if points < f.min_points {
        return Freeing::Kept(format!(
            "needs {} load points with {}, the fit has {points}",
            f.min_points,
            f.informed_by.join(" or ")
        ));
    }
    let missing: Vec<&str> = f
        .requires
        .iter()
        .filter(|q| !fitting.iter().any(|t| t.key == **q))
        .copied()
        .collect();
    if missing.is_empty() {
        Freeing::Freed
    } else {
        Freeing::Kept(format!("needs {} fitted too", missing.join(" and ")))
    }
}

/// How many of the first `m` residuals (the fitted quantities, in tolerances) lie outside.
fn outside(r: &[f64], m: usize) -> usize {
    r[..m].iter().filter(|e| e.abs() > FITTED_TOL).count()
}

/// The fit in its stages. Least squares shares the misfit; the goal terms (`residuals`'
/// second argument their weight) weigh each error beyond GOAL_START of its tolerance, so that
/// the fit meets every target it can before it shares what it cannot. From a start that meets
/// every target the fit has them from the outset; from one that does not, plain least squares
/// first (from a far start the goal terms' steep walls hold the fit in a poor minimum), then
/// the goal terms from where it ends if it leaves a fitted quantity outside, kept only where
/// they leave fewer outside (else they have only moved the misfit).
fn staged_fit<F>(
    residuals: &F,
    n: usize,
    m: usize,
    options: &lm::Options,
    goal: f64,
    progress: &mut impl FnMut(&str),
    line: &impl Fn(&Iteration) -> String,
) -> Result<lm::Fit, String>
where
    F: Fn(&[f64], f64) -> Result<Vec<f64>, String> + Sync,
{
    let x0 = vec![0.0; n];
    let start_meets = goal > 0.0 && outside(&residuals(&x0, 0.0)?, m) == 0;
    let weight = if start_meets { goal } else { 0.0 };
    let first = lm::levenberg_marquardt(
        |u: &[f64]| residuals(u, weight),
        &x0,
        options,
        |it| progress(&line(it)),
    )?;
    let before = outside(&first.residuals, m);
    if goal <= 0.0 || start_meets || before == 0 {
        return Ok(first);
    }
    progress(&format!(
        "second stage: a fitted quantity is outside its tolerance; each error beyond {:.0} % \
         of its tolerance weighs {goal} times",
        GOAL_START * 100.0,
    ));
    let second = lm::levenberg_marquardt(
        |u: &[f64]| residuals(u, goal),
        &first.x,
        options,
        |it| progress(&line(it)),
    )?;
    let after = outside(&second.residuals, m);
    let (iterations, evaluations) = (
        first.iterations + second.iterations,
        first.evaluations + second.evaluations,
    );
    let kept = if after < before {
        second
    } else {
        progress(&format!(
            "second stage: {after} fitted quantities outside their tolerance against least \
             squares' {before}: least squares kept"
        ));
        first
    };
    Ok(lm::Fit {
        iterations,
        evaluations,
        ..kept
    })
}

/// Calibrate the engine of `file` from the calibration `start` (its companion file's, or none)
/// on its measured points, leaving out the point at `hold_out` % load. `progress` gets a line
/// per iteration.
pub fn calibrate(
    file: &EngineFile,
    start: &Calibration,
    hold_out: Option<f64>,
    settings: Settings,
    mut progress: impl FnMut(&str),
) -> Result<Outcome, String> {
    let all = targets(file);
    if file.measured.is_empty() {
        return Err(
            "the file has no [[measured]] points: the calibration needs at least one \
                    measured load point"
                .into(),
        );
    }
    if let Some(h) = hold_out {
        if !file.measured.iter().any(|m| m.load_percent == h) {
            let loads: Vec<String> = file
                .measured
                .iter()
                .map(|m| m.load_percent.to_string())
                .collect();
            return Err(format!(
                "--hold-out {h}: no measured point at {h} % load (the points are at {} %)",
                loads.join(", ")
            ));
        }
        if file.measured.len() < 2 {
            return Err(format!(
                "--hold-out {h}: the file has one measured point, nothing would be left to fit"
            ));
        }
    }
    let fitting: Vec<Target> = all.iter().filter(|t| t.fits(hold_out)).cloned().collect();
    if fitting.is_empty() {
        return Err(format!(
            "no measured quantity to fit: the [[measured]] points give none of {}",
            super::targets::FITTED.join(", ")
        ));
    }
    let base = file.spec(Some(start))?;
    let mut frees: Vec<&'static Free> = Vec::new();
    let mut kept: Vec<(&'static Free, String)> = Vec::new();
    for f in ALL.iter().filter(|f| (f.applies)(&base)) {
        match freeing(f, &fitting) {
            Freeing::Freed => frees.push(f),
            Freeing::Kept(why) => kept.push((f, why)),
            Freeing::Unmeasured => {}
        }
    }
    // The freed constants start at their scaled values, not at a calibration's (which may
    // have seen the held-out point): the fit owes nothing to an earlier one.
    let scaled = file.spec(None)?;
    let v0: Vec<f64> = frees.iter().map(|f| (f.get)(&scaled)).collect();
    let scales: Vec<f64> = frees.iter().zip(&v0).map(|(f, &v)| f.scale_at(v)).collect();
    let values = |u: &[f64]| -> Vec<f64> {
        u.iter()
            .zip(&v0)
            .zip(&scales)
            .map(|((u, v), s)| v + s * u)
            .collect()
    };
    let spec_of = |vals: &[f64]| file.spec(Some(&with_values(start, &base, &frees, vals)));
    // The errors in units of their tolerances (FITTED_TOL each), then with `goal` > 0 each
    // one's excess beyond GOAL_START of it, weighted by `goal`, then the pull to the start.
    let residuals = |u: &[f64], goal: f64| -> Result<Vec<f64>, String> {
        let model = evaluate(file, &spec_of(&values(u))?, &fitting)?;
        let mut r: Vec<f64> = fitting
            .iter()
            .zip(&model)
            .map(|(t, &m)| t.error(m) * FITTED_TOL / t.tolerance(FITTED_TOL))
            .collect();
        if goal > 0.0 {
            let excess = |e: f64| goal * e.signum() * (e.abs() - GOAL_START * FITTED_TOL).max(0.0);
            let goals: Vec<f64> = r.iter().map(|&e| excess(e)).collect();
            r.extend(goals);
        }
        r.extend(u.iter().map(|u| settings.prior_weight * u));
        Ok(r)
    };
    let options = lm::Options {
        max_iterations: settings.max_iterations,
        fd_step: 1e-2,
        lower: frees
            .iter()
            .zip(&v0)
            .zip(&scales)
            .map(|((f, v), s)| (f.bounds.0 - v) / s)
            .collect(),
        upper: frees
            .iter()
            .zip(&v0)
            .zip(&scales)
            .map(|((f, v), s)| (f.bounds.1 - v) / s)
            .collect(),
        cost_tolerance: 1e-4,
    };
    let m = fitting.len();
    let line = |it: &Iteration| {
        let rms = (it.cost * 2.0 / m as f64).sqrt();
        format!(
            "iteration {:2}: rms residual {rms:7.3} % (with the pull to the start), lambda {:.1e}, {} evaluations",
            it.number, it.lambda, it.evaluations
        )
    };
    let fit = staged_fit(
        &residuals,
        frees.len(),
        m,
        &options,
        settings.goal_weight,
        &mut progress,
        &line,
    )?;
    let fitted: Vec<f64> = values(&fit.x).into_iter().map(round).collect();
    let mut calibration = with_values(start, &base, &frees, &fitted);
    // the VIT level is written as its three points: round those too
    if frees.iter().any(|f| f.key == "cylinder.vit_soi_deg") {
        if let Some(v) = calibration.cylinder.vit_soi_deg.as_mut() {
            *v = v.map(round);
        }
    }
    let after_spec = file.spec(Some(&calibration))?;
    let before = evaluate(file, &spec_of(&v0)?, &all)?;
    let after = evaluate(file, &after_spec, &all)?;
    let freed = frees
        .iter()
        .zip(v0.iter().zip(&fitted))
        .map(|(&free, (&start, &fitted))| Freed {
            free,
            start,
            fitted,
        })
        .collect();
    Ok(Outcome {
        calibration,
        freed,
        kept,
        targets: all,
        before,
        after,
        held_out: hold_out,
        condition: lm::condition(&fit.jacobian, m),
        fit,
    })
}
