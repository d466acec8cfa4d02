//! Levenberg-Marquardt training of the one-hidden-layer network, as MATLAB's default `trainlm`.
//!
//! Why LM: the network is small (a few hundred weights) and the data set modest (a few thousand
//! samples), the regime where LM converges in tens to hundreds of epochs to errors that plain
//! gradient back-propagation needs tens of thousands of epochs for; it is also what the paper's
//! MATLAB toolbox used by default, so the baseline is comparable. The price, forming J^T J
//! (P x P) each epoch, is small at this size.
//!
//! Each epoch: residuals e = y - t on scaled data, Jacobian J of y w.r.t. all weights, then
//! try (J^T J + mu I) dw = -J^T e; accept if the MSE falls (mu /= 10), else mu *= 10 and retry.
//! Stops at the MSE goal, the epoch limit, mu above mu_max, or a vanishing gradient.

use super::dataset::TrainingSet;
use super::network::{Encoding, MinMax, Network, Target, MAX_FEATURES};
use super::rng::SplitMix64;
use nalgebra::{DMatrix, DVector};

/// Training settings; defaults are MATLAB `trainlm`'s (mu 1e-3, x0.1 / x10, mu_max 1e10).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrainConfig {
    pub hidden: usize,
    pub max_epochs: usize,
    /// Goal on the MSE of scaled targets (the paper: 5e-5).
    pub mse_goal: f64,
    pub mu: f64,
    pub mu_dec: f64,
    pub mu_inc: f64,
    pub mu_max: f64,
    pub min_grad: f64,
    pub seed: u64,
}

impl Default for TrainConfig {
    fn default() -> Self {
        TrainConfig {
            hidden: 20,
            max_epochs: 300,
            mse_goal: 0.0,
            mu: 1e-3,
            mu_dec: 0.1,
            mu_inc: 10.0,
            mu_max: 1e10,
            min_grad: 1e-10,
            seed: 1,
        }
    }
}

/// Why training stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StopReason {
    Goal,
    MaxEpochs,
    MuMax,
    MinGradient,
}

/// What training did.
#[derive(Debug, Clone, PartialEq)]
pub struct TrainReport {
    pub epochs: usize,
    /// MSE on scaled targets at the start and at the end.
    pub initial_mse: f64,
    pub mse: f64,
    pub stop: StopReason,
    /// MSE after each epoch.
    pub history: Vec<f64>,
}

/// Scaled feature matrix (rows = samples) and scaled targets of a training set.
struct Scaled {
    x: Vec<f64>,
    t: Vec<f64>,
    nf: usize,
}

fn scale_set(net: &mut Network, set: &TrainingSet) -> Scaled {
    let enc = net.encoding;
    let nf = enc.n_features();
    let mut feats = vec![0.0; set.len() * nf];
    let mut buf = [0.0; MAX_FEATURES];
    for i in 0..set.len() {
        enc.encode(set.sample(i), &mut buf);
        feats[i * nf..(i + 1) * nf].copy_from_slice(&buf[..nf]);
    }
    net.input_scaling = (0..nf)
        .map(|f| MinMax::of((0..set.len()).map(|i| feats[i * nf + f])))
        .collect();
    for i in 0..set.len() {
        for f in 0..nf {
            feats[i * nf + f] = net.input_scaling[f].scale(feats[i * nf + f]);
        }
    }
    let targets: Vec<f64> = (0..set.len())
        .map(|i| enc.target.from_pressure(set.pressure[i], set.sample(i)))
        .collect();
    net.output_scaling = MinMax::of(targets.iter().copied());
    let t = targets
        .iter()
        .map(|&v| net.output_scaling.scale(v))
        .collect();
    Scaled { x: feats, t, nf }
}

/// Nguyen-Widrow initialisation (inputs scaled to [-1, 1]): hidden weight rows of norm
/// beta = 0.7 H^(1/F) in random directions, biases spread over [-beta, beta].
fn nguyen_widrow(net: &mut Network, rng: &mut SplitMix64) {
    let (h, nf) = (net.n_hidden, net.n_features());
    let beta = 0.7 * (h as f64).powf(1.0 / nf as f64);
    for k in 0..h {
        let row = &mut net.w1[k * nf..(k + 1) * nf];
        for w in row.iter_mut() {
            *w = rng.uniform(-1.0, 1.0);
        }
        let norm = row.iter().map(|w| w * w).sum::<f64>().sqrt().max(1e-12);
        for w in row.iter_mut() {
            *w *= beta / norm;
        }
        // node centres (where w.x + b = 0 along w) evenly spread over [-1, 1] with a random
        // jitter, as MATLAB's initnw does
        let centre = if h > 1 {
            -1.0 + 2.0 * k as f64 / (h - 1) as f64
        } else {
            0.0
        };
        net.b1[k] = -beta * (centre + rng.uniform(-0.1, 0.1));
        net.w2[k] = rng.uniform(-0.5, 0.5);
    }
    net.b2 = rng.uniform(-0.5, 0.5);
}

fn mse(net: &Network, s: &Scaled) -> f64 {
    let n = s.t.len().max(1);
    let sum: f64 =
        s.t.iter()
            .enumerate()
            .map(|(i, &t)| {
                let e = net.output_scaled(&s.x[i * s.nf..(i + 1) * s.nf]) - t;
                e * e
            })
            .sum();
    sum / n as f64
}

/// Transposed Jacobian of the outputs w.r.t. the weights (order w1, b1, w2, b2; one column
/// per sample, so each sample writes contiguous memory) and residuals y - t.
fn jacobian_t(net: &Network, s: &Scaled, jt: &mut DMatrix<f64>, e: &mut DVector<f64>) {
    let (h, nf) = (net.n_hidden, s.nf);
    for i in 0..s.t.len() {
        let x = &s.x[i * nf..(i + 1) * nf];
        let mut col = jt.column_mut(i);
        let mut y = net.b2;
        for k in 0..h {
            let row = &net.w1[k * nf..(k + 1) * nf];
            let z = row.iter().zip(x).fold(net.b1[k], |z, (w, xf)| z + w * xf);
            let a = z.tanh();
            y += net.w2[k] * a;
            let d = net.w2[k] * (1.0 - a * a);
            for f in 0..nf {
                col[k * nf + f] = d * x[f];
            }
            col[h * nf + k] = d;
            col[h * nf + h + k] = a;
        }
        col[h * nf + 2 * h] = 1.0;
        e[i] = y - s.t[i];
    }
}

/// Trains a network of `cfg.hidden` nodes with `encoding` on `set`. Seeded: the same inputs
/// give bit-identical weights.
pub fn train(
    encoding: Encoding,
    set: &TrainingSet,
    cfg: &TrainConfig,
) -> Result<(Network, TrainReport), String> {
    if set.is_empty() {
        return Err("training set is empty".into());
    }
    if let Target::LogRatio(k) = encoding.target {
        if k >= set.n_raw {
            return Err(format!(
                "log-ratio target refers to input {k}, the set has {}",
                set.n_raw
            ));
        }
    }
    if set.n_raw != encoding.n_raw {
        return Err(format!(
            "training set has {} raw inputs, encoding expects {}",
            set.n_raw, encoding.n_raw
        ));
    }
    let mut net = Network::zeros(encoding, cfg.hidden)?;
    let s = scale_set(&mut net, set);
    let mut rng = SplitMix64::new(cfg.seed);
    nguyen_widrow(&mut net, &mut rng);

    let (n, p) = (s.t.len(), net.n_params());
    let mut jt = DMatrix::<f64>::zeros(p, n);
    let mut e = DVector::<f64>::zeros(n);
    let mut mu = cfg.mu;
    let mut perf = mse(&net, &s);
    let initial_mse = perf;
    let mut history = Vec::new();
    let mut trial = net.clone();
    let mut stop = StopReason::MaxEpochs;
    let mut epochs = 0;
    while epochs < cfg.max_epochs {
        if perf <= cfg.mse_goal {
            stop = StopReason::Goal;
            break;
        }
        jacobian_t(&net, &s, &mut jt, &mut e);
        // J^T J through the general product (blocked GEMM), several times faster than tr_mul
        let jtj = &jt * jt.transpose();
        let g = &jt * &e;
        if g.amax() < cfg.min_grad {
            stop = StopReason::MinGradient;
            break;
        }
        let w = DVector::from_vec(net.params());
        let mut improved = false;
        while mu <= cfg.mu_max {
            let mut a = jtj.clone();
            for d in 0..p {
                a[(d, d)] += mu;
            }
            if let Some(ch) = a.cholesky() {
                let dw = ch.solve(&g);
                let w_new = &w - &dw;
                trial.set_params(w_new.as_slice());
                let perf_new = mse(&trial, &s);
                if perf_new.is_finite() && perf_new < perf {
                    std::mem::swap(&mut net, &mut trial);
                    perf = perf_new;
                    mu *= cfg.mu_dec;
                    improved = true;
                    break;
                }
            }
            mu *= cfg.mu_inc;
        }
        if !improved {
            stop = StopReason::MuMax;
            break;
        }
        epochs += 1;
        history.push(perf);
    }
    if epochs >= cfg.max_epochs && perf <= cfg.mse_goal {
        stop = StopReason::Goal;
    }
    Ok((
        net,
        TrainReport {
            epochs,
            initial_mse,
            mse: perf,
            stop,
            history,
        },
    ))
}
