//! The simulation data of an instance, as captured by fmi2GetFMUstate, and its byte form.
//!
//! Serialized layout: our header (magic `MDFMU2\0\0`, layer version u32, the interface hash
//! u128, the instance mode u32, all little-endian), then `snapshot::to_bytes` of [`SimState`]
//! (which carries the engine's own magic, version and length).

use super::clock::Clock;
use super::instance::Mode;
use crate::snapshot::{self, Slots, Snapshot};
use crate::Engine;

/// Everything fmi2GetFMUstate captures and fmi2SetFMUstate restores.
#[derive(Debug, Clone)]
pub struct SimState {
    pub engine: Engine,
    pub clock: Clock,
    pub mode: Mode,
    /// Parameters were set since the engine was last rebuilt from them.
    pub params_dirty: bool,
}

impl Snapshot for SimState {
    fn visit(&mut self, s: &mut dyn Slots) {
        self.clock.visit(s);
        self.params_dirty.visit(s);
        self.engine.visit(s);
    }
}

const MAGIC: &[u8; 8] = b"MDFMU2\0\0";
const LAYER_VERSION: u32 = 1;
const HEADER_LEN: usize = 8 + 4 + 16 + 4;

/// A boxed FMU state handed to the importer as an opaque pointer.
pub struct FmuState {
    /// Guards against foreign pointers handed back to us.
    tag: u64,
    pub sim: SimState,
}

const TAG: u64 = 0x4d44_464d_5553_5441; // "MDFMUSTA"

impl FmuState {
    pub fn new(sim: SimState) -> FmuState {
        FmuState { tag: TAG, sim }
    }

    pub fn is_ours(&self) -> bool {
        self.tag == TAG
    }
}

impl Drop for FmuState {
    fn drop(&mut self) {
        self.tag = 0;
    }
}

pub fn serialize(sim: &SimState, interface_hash: u128) -> Vec<u8> {
    let body = snapshot::to_bytes(sim);
    let mut out = Vec::with_capacity(HEADER_LEN + body.len());
    out.extend_from_slice(MAGIC);
    out.extend_from_slice(&LAYER_VERSION.to_le_bytes());
    out.extend_from_slice(&interface_hash.to_le_bytes());
    out.extend_from_slice(&sim.mode.code().to_le_bytes());
    out.extend_from_slice(&body);
    out
}

/// Read bytes written by [`serialize`]; `template` gives the shape (it is not modified).
pub fn deserialize(
    bytes: &[u8],
    interface_hash: u128,
    template: &SimState,
) -> Result<SimState, String> {
    if bytes.len() < HEADER_LEN || &bytes[..8] != MAGIC {
        return Err("not a serialized MarineDiesel FMU state (bad magic bytes)".into());
    }
    let version = u32::from_le_bytes(bytes[8..12].try_into().unwrap_or_default());
    if version != LAYER_VERSION {
        return Err(format!(
            "FMU state layer version {version}, expected {LAYER_VERSION}"
        ));
    }
    let hash = u128::from_le_bytes(bytes[12..28].try_into().unwrap_or_default());
    if hash != interface_hash {
        return Err("FMU state was written by an FMU with another interface (GUID)".into());
    }
    let code = u32::from_le_bytes(bytes[28..32].try_into().unwrap_or_default());
    let mode = Mode::from_code(code).ok_or_else(|| format!("invalid mode code {code}"))?;
    if matches!(
        mode,
        Mode::Fatal | Mode::StepInProgress | Mode::StepFailed | Mode::StepCanceled
    ) {
        return Err(format!("mode {mode:?} cannot be restored"));
    }
    let mut sim = template.clone();
    snapshot::from_bytes(&mut sim, &bytes[HEADER_LEN..]).map_err(|e| e.to_string())?;
    // Corrupt bytes must not smuggle a NaN to an output or an invalid parameter to the engine.
    if !snapshot::all_finite(&mut sim.clone()) {
        return Err("FMU state holds a non-finite number".into());
    }
    if !sim.engine.same_calibration(&template.engine) {
        return Err("FMU state holds another cylinder calibration".into());
    }
    sim.engine
        .validate()
        .map_err(|e| format!("FMU state holds invalid parameters: {e}"))?;
    sim.mode = mode;
    Ok(sim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::EngineParams;

    fn sim() -> SimState {
        let mut engine = Engine::new(EngineParams::default());
        engine.step(0.05);
        let mut clock = Clock::new(2.0);
        clock.advance(0.05);
        SimState {
            engine,
            clock,
            mode: Mode::StepComplete,
            params_dirty: false,
        }
    }

    #[test]
    fn round_trip_and_rejections() {
        let s = sim();
        let bytes = serialize(&s, 7);
        let mut template = sim();
        template.mode = Mode::Instantiated;
        template.clock = Clock::new(0.0);
        let back = deserialize(&bytes, 7, &template).unwrap();
        assert_eq!(back.mode, Mode::StepComplete);
        assert_eq!(back.clock, s.clock);
        assert_eq!(snapshot::to_bytes(&back), snapshot::to_bytes(&s));
        assert!(deserialize(&bytes, 8, &template).is_err(), "other GUID");
        assert!(deserialize(&bytes[..bytes.len() - 3], 7, &template).is_err());
        assert!(deserialize(&bytes[..10], 7, &template).is_err());
        let mut bad = bytes.clone();
        bad[28] = 0xEE;
        assert!(deserialize(&bad, 7, &template).is_err(), "bad mode");
        let mut bad = bytes.clone();
        bad[HEADER_LEN] ^= 1;
        assert!(deserialize(&bad, 7, &template).is_err(), "bad inner magic");
        let mut bad = bytes.clone();
        bad[28..32].copy_from_slice(&Mode::Fatal.code().to_le_bytes());
        assert!(deserialize(&bad, 7, &template).is_err(), "fatal mode");
    }

    /// Regression: a state whose bytes were flipped into a NaN (or an out-of-range parameter)
    /// used to be accepted, and fmi2GetReal then returned the NaN.
    #[test]
    fn non_finite_numbers_and_invalid_parameters_are_rejected() {
        let s = sim();
        let bytes = serialize(&s, 7);
        let template = sim();
        // The snapshot body: 20 bytes of its own header, then 8-byte words (clock first).
        let word = |k: usize| HEADER_LEN + 20 + 8 * k;
        let n_words = (bytes.len() - HEADER_LEN - 20) / 8;
        let mut rejected = 0;
        for k in 0..n_words {
            let mut bad = bytes.clone();
            bad[word(k)..word(k) + 8].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
            match deserialize(&bad, 7, &template) {
                Err(_) => rejected += 1,
                // Only a counter (a u64 word, such as a cylinder's cycle count) can hold these
                // bits as a value; the state must then still step to finite outputs.
                Ok(mut back) => {
                    back.engine.step(1.0);
                    assert!(
                        snapshot::all_finite(&mut back),
                        "word {k}: NaN bits accepted and then spread"
                    );
                }
            }
        }
        // Every float and boolean word refuses NaN bits: all but the few counters.
        assert!(rejected + 8 >= n_words, "{rejected} of {n_words} refused");
        let mut p = s.clone();
        p.engine.params.ambient_pressure = 5.0e5;
        assert!(deserialize(&serialize(&p, 7), 7, &template).is_err());
    }
}
