//! The weights file (`.mdnn`), little-endian throughout:
//!
//! ```text
//! "MDNN"                      4 bytes magic
//! version                     u32 (= 1)
//! n_raw, angle, target, param u32 x 4 (codes of AngleFeature / Target, Target's input index)
//! n_hidden                    u32
//! input min, max              f64 x 2 per feature (n_features from the encoding)
//! output min, max             f64 x 2
//! w1 (H x F, row-major), b1 (H), w2 (H), b2      f64
//! checksum                    u64, FNV-1a 64 of every byte before it
//! ```
//!
//! Reading checks magic, version, shape bounds, exact length, checksum and that every value is
//! finite; any failure is an `Err` that says which.

use super::network::{AngleFeature, Encoding, MinMax, Network, Target, MAX_FEATURES, MAX_HIDDEN};
use std::path::Path;

pub const MAGIC: &[u8; 4] = b"MDNN";
pub const VERSION: u32 = 1;
const HEADER: usize = 4 + 4 * 6;

/// FNV-1a, 64 bit.
pub fn fnv1a64(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for &b in bytes {
        h ^= b as u64;
        h = h.wrapping_mul(0x0000_0100_0000_01b3);
    }
    h
}

/// The network as bytes.
pub fn to_bytes(net: &Network) -> Vec<u8> {
    let mut b = Vec::with_capacity(HEADER + 8 * (net.n_params() + 2 * net.n_features() + 3));
    b.extend_from_slice(MAGIC);
    for v in [
        VERSION,
        net.encoding.n_raw as u32,
        net.encoding.angle.code(),
        net.encoding.target.code().0,
        net.encoding.target.code().1,
        net.n_hidden as u32,
    ] {
        b.extend_from_slice(&v.to_le_bytes());
    }
    let mut put = |x: f64| b.extend_from_slice(&x.to_le_bytes());
    for s in &net.input_scaling {
        put(s.min);
        put(s.max);
    }
    put(net.output_scaling.min);
    put(net.output_scaling.max);
    for &x in net.params().iter() {
        put(x);
    }
    let c = fnv1a64(&b);
    b.extend_from_slice(&c.to_le_bytes());
    b
}

fn u32_at(b: &[u8], at: usize) -> u32 {
    let mut a = [0u8; 4];
    a.copy_from_slice(&b[at..at + 4]);
    u32::from_le_bytes(a)
}

fn f64_at(b: &[u8], at: usize) -> f64 {
    let mut a = [0u8; 8];
    a.copy_from_slice(&b[at..at + 8]);
    f64::from_le_bytes(a)
}

/// The network from bytes, or why not.
pub fn from_bytes(b: &[u8]) -> Result<Network, String> {
    if b.len() < HEADER {
        return Err(format!(
            "weights file truncated: {} bytes, header alone needs {HEADER}",
            b.len()
        ));
    }
    if &b[..4] != MAGIC {
        return Err(
            "not a MarineDiesel network weights file (magic bytes are not \"MDNN\")".into(),
        );
    }
    let version = u32_at(b, 4);
    if version != VERSION {
        return Err(format!(
            "weights file format version {version}, this build reads version {VERSION}"
        ));
    }
    let n_raw = u32_at(b, 8) as usize;
    let angle = AngleFeature::from_code(u32_at(b, 12))
        .ok_or_else(|| format!("weights file: unknown angle encoding {}", u32_at(b, 12)))?;
    let target = Target::from_code(u32_at(b, 16), u32_at(b, 20)).ok_or_else(|| {
        format!(
            "weights file: unknown target code {} / {}",
            u32_at(b, 16),
            u32_at(b, 20)
        )
    })?;
    let n_hidden = u32_at(b, 24) as usize;
    let bad_ratio = matches!(target, Target::LogRatio(k) if k >= n_raw);
    if n_raw == 0 || n_raw > MAX_FEATURES || n_hidden == 0 || n_hidden > MAX_HIDDEN || bad_ratio {
        return Err(format!(
            "weights file: implausible shape ({n_raw} inputs, {n_hidden} hidden nodes)"
        ));
    }
    let encoding = Encoding {
        n_raw,
        angle,
        target,
    };
    let mut net = Network::zeros(encoding, n_hidden).map_err(|e| format!("weights file: {e}"))?;
    let nf = net.n_features();
    let n_values = 2 * nf + 2 + net.n_params();
    let expected = HEADER + 8 * n_values + 8;
    if b.len() != expected {
        return Err(format!(
            "weights file {} : {} bytes, a {n_raw}-input {n_hidden}-node network needs {expected}",
            if b.len() < expected {
                "truncated"
            } else {
                "has trailing bytes"
            },
            b.len()
        ));
    }
    let stored = u64::from_le_bytes(b[expected - 8..].try_into().unwrap_or([0; 8]));
    let computed = fnv1a64(&b[..expected - 8]);
    if stored != computed {
        return Err(format!(
            "weights file corrupt: checksum {stored:016x} stored, {computed:016x} computed"
        ));
    }
    let vals: Vec<f64> = (0..n_values).map(|k| f64_at(b, HEADER + 8 * k)).collect();
    if let Some(k) = vals.iter().position(|v| !v.is_finite()) {
        return Err(format!("weights file: value {k} is not finite"));
    }
    let pair = |k: usize| MinMax {
        min: vals[2 * k],
        max: vals[2 * k + 1],
    };
    net.input_scaling = (0..nf).map(pair).collect();
    net.output_scaling = pair(nf);
    if let Some(s) = net
        .input_scaling
        .iter()
        .chain(std::iter::once(&net.output_scaling))
        .find(|s| s.max <= s.min)
    {
        return Err(format!(
            "weights file: empty scaling range [{}, {}]",
            s.min, s.max
        ));
    }
    net.set_params(&vals[2 * nf + 2..]);
    Ok(net)
}

/// Writes the network to `path`, creating parent folders.
pub fn save(net: &Network, path: &Path) -> Result<(), String> {
    if let Some(dir) = path.parent() {
        if !dir.as_os_str().is_empty() {
            std::fs::create_dir_all(dir)
                .map_err(|e| format!("cannot create {}: {e}", dir.display()))?;
        }
    }
    std::fs::write(path, to_bytes(net)).map_err(|e| format!("cannot write {}: {e}", path.display()))
}

/// Reads a network from `path`.
pub fn load(path: &Path) -> Result<Network, String> {
    let b = std::fs::read(path)
        .map_err(|e| format!("cannot read weights file {}: {e}", path.display()))?;
    from_bytes(&b).map_err(|e| format!("{}: {e}", path.display()))
}
