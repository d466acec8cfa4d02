//! One FMU instance: the FMI 2.0 co-simulation state machine, argument checks, status escalation.
//!
//! Policy on errors:
//! - a call not allowed in the current mode, or with a rejected argument (NaN, out of range,
//!   unknown value reference, h <= 0, wrong communication point) returns fmi2Error with a log
//!   line and changes nothing: the instance stays usable;
//! - a computation that produces non-finite outputs moves the instance to `Error` (only getters,
//!   fmi2SetFMUstate, fmi2Reset, fmi2FreeInstance remain, as the standard allows);
//! - a panic caught at the C boundary moves it to `Fatal`: every later call returns fmi2Fatal,
//!   only fmi2FreeInstance is still honoured.

use super::clock::Clock;
use super::logger::{Category, Logger};
use super::state::{self, FmuState, SimState};
use super::types::*;
use super::variables::{table, Access, Causality, Family, Variable};
use crate::{Engine, EngineParams};
use std::path::PathBuf;

/// The states of the FMI 2.0 co-simulation state machine, as bits for the allowed-call masks.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u32)]
pub enum Mode {
    Instantiated = 1 << 1,
    InitializationMode = 1 << 2,
    StepComplete = 1 << 5,
    StepInProgress = 1 << 6,
    StepFailed = 1 << 7,
    StepCanceled = 1 << 8,
    Terminated = 1 << 9,
    Error = 1 << 10,
    Fatal = 1 << 11,
}

const ALL_MODES: [Mode; 9] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepInProgress,
    Mode::StepFailed,
    Mode::StepCanceled,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
];

impl Mode {
    pub fn code(self) -> u32 {
        self as u32
    }

    pub fn from_code(code: u32) -> Option<Mode> {
        ALL_MODES.iter().copied().find(|m| m.code() == code)
    }
}

/// The functions whose calling sequence is checked, with the modes each is allowed in
/// (FMI 2.0 standard, section 4.2.4, table of the co-simulation state machine).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Func {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    SetReal,
    SetOther,
    FmuState,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
}

use Mode as M;
const M_ANY_BUT_FATAL: u32 = M::Instantiated as u32
    | M::InitializationMode as u32
    | M::StepComplete as u32
    | M::StepInProgress as u32
    | M::StepFailed as u32
    | M::StepCanceled as u32
    | M::Terminated as u32
    | M::Error as u32;
const M_FREE: u32 = M_ANY_BUT_FATAL & !(M::StepInProgress as u32);
const M_GET: u32 = M_FREE & !(M::Instantiated as u32);

impl Func {
    pub fn mask(self) -> u32 {
        match self {
            Func::SetDebugLogging => M_ANY_BUT_FATAL,
            Func::SetupExperiment | Func::EnterInitializationMode => M::Instantiated as u32,
            Func::ExitInitializationMode => M::InitializationMode as u32,
            Func::Terminate => M::StepComplete as u32 | M::StepFailed as u32,
            Func::Reset | Func::FmuState => M_FREE,
            Func::Get | Func::GetDirectionalDerivative => M_GET,
            Func::SetReal | Func::SetOther | Func::SetRealInputDerivatives => {
                M::Instantiated as u32 | M::InitializationMode as u32 | M::StepComplete as u32
            }
            Func::GetRealOutputDerivatives => M_GET & !(M::InitializationMode as u32),
            Func::DoStep => M::StepComplete as u32,
            Func::CancelStep => M::StepInProgress as u32,
            Func::GetStatus => {
                M::StepComplete as u32
                    | M::StepInProgress as u32
                    | M::StepFailed as u32
                    | M::Terminated as u32
            }
        }
    }
}

pub struct Instance {
    pub log: Logger,
    pub sim: SimState,
    pub resources: Option<PathBuf>,
    interface_hash: u128,
}

type R = Result<(), Fmi2Status>;

/// The longest communication step fmi2DoStep accepts, s. The engine integrates with fixed
/// 50 ms sub-steps, so one hour is 72 000 sub-steps (well under a second of CPU); a longer
/// step (1e6 s would block the importer for half a minute) is refused with fmi2Error and a log
/// line telling the importer to split it. Stated in the model description's description.
pub const MAX_COMMUNICATION_STEP: f64 = 3600.0;

/// The surrogate's weights in the FMU's resources folder.
pub const SURROGATE_FILE: &str = "pressure.mdnn";

impl Instance {
    pub fn new(log: Logger, resources: Option<PathBuf>, interface_hash: u128) -> Instance {
        let mut inst = Instance {
            log,
            sim: fresh_sim(),
            resources,
            interface_hash,
        };
        inst.load_surrogate();
        inst
    }

    /// Hand the surrogate's weights file from the resources to the engine. Without it the
    /// instance still works; only `cylinderModel = surrogate` is then refused, with this reason.
    fn load_surrogate(&mut self) {
        let Some(dir) = &self.resources else {
            return;
        };
        let path = dir.join(SURROGATE_FILE);
        let loaded = std::fs::read(&path)
            .map_err(|e| e.to_string())
            .and_then(|bytes| self.sim.engine.load_surrogate(&bytes));
        match loaded {
            Ok(()) => self.event(&format!("surrogate weights loaded from {}", path.display())),
            Err(e) => {
                self.fail(
                    Fmi2Status::Warning,
                    &format!(
                        "fmi2Instantiate: surrogate weights {}: {e}; cylinderModel = surrogate \
                         is unavailable",
                        path.display()
                    ),
                );
            }
        }
    }

    pub fn mode(&self) -> Mode {
        self.sim.mode
    }

    /// Log `message` under the category of `status` and return `status`.
    pub fn fail(&self, status: Fmi2Status, message: &str) -> Fmi2Status {
        self.log.log(status, Category::for_status(status), message);
        status
    }

    pub fn event(&self, message: &str) {
        if self.log.is_on(Category::Events) {
            self.log.log(Fmi2Status::Ok, Category::Events, message);
        }
    }

    /// Log the call under `logCalls` (the text is only built when that category is on).
    pub fn trace(&self, text: impl FnOnce() -> String) {
        if self.log.is_on(Category::Calls) {
            self.log.log(Fmi2Status::Ok, Category::Calls, &text());
        }
    }

    /// The calling-sequence check every function starts with.
    pub fn check(&self, f: Func, name: &str) -> R {
        let mode = self.sim.mode;
        if mode == Mode::Fatal {
            return Err(self.fail(
                Fmi2Status::Fatal,
                &format!(
                    "{name}: the instance had a fatal error; only fmi2FreeInstance is allowed"
                ),
            ));
        }
        if f.mask() & mode.code() == 0 {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!("{name}: illegal call sequence: not allowed in state {mode:?}"),
            ));
        }
        Ok(())
    }

    /// After a caught panic: nothing computed by this instance can be trusted any more.
    pub fn make_fatal(&mut self, name: &str) {
        self.sim.mode = Mode::Fatal;
        self.fail(
            Fmi2Status::Fatal,
            &format!("{name}: internal error (panic caught at the FMI boundary)"),
        );
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> R {
        self.check(Func::SetDebugLogging, "fmi2SetDebugLogging")?;
        self.log
            .set_categories(on, categories)
            .map_err(|e| self.fail(Fmi2Status::Error, &format!("fmi2SetDebugLogging: {e}")))
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> R {
        self.check(Func::SetupExperiment, "fmi2SetupExperiment")?;
        if !start.is_finite() {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!("fmi2SetupExperiment: startTime = {start} is not finite"),
            ));
        }
        if let Some(stop) = stop.filter(|s| !(s.is_finite() && *s >= start)) {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!(
                    "fmi2SetupExperiment: stopTime = {stop} is not a finite time >= startTime"
                ),
            ));
        }
        self.sim.clock = Clock::new(start);
        self.event(&format!("fmi2SetupExperiment: start time {start} s"));
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> R {
        self.check(Func::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.sim.mode = Mode::InitializationMode;
        self.event("entered initialization mode");
        Ok(())
    }

    /// Apply the parameters: validate, then rebuild the engine state from them.
    pub fn exit_initialization_mode(&mut self) -> R {
        self.check(Func::ExitInitializationMode, "fmi2ExitInitializationMode")?;
        self.apply_parameters("fmi2ExitInitializationMode")?;
        self.check_outputs("fmi2ExitInitializationMode")?;
        self.sim.mode = Mode::StepComplete;
        self.event("exited initialization mode: parameters applied");
        Ok(())
    }

    fn apply_parameters(&mut self, name: &str) -> R {
        if let Err(e) = self.sim.engine.validate() {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!("{name}: invalid parameters: {e}"),
            ));
        }
        self.sim.engine.reinitialize();
        self.sim.params_dirty = false;
        Ok(())
    }

    pub fn terminate(&mut self) -> R {
        self.check(Func::Terminate, "fmi2Terminate")?;
        self.sim.mode = Mode::Terminated;
        self.event("terminated");
        Ok(())
    }

    /// Back to the state right after fmi2Instantiate (default parameters, time 0).
    pub fn reset(&mut self) -> R {
        self.check(Func::Reset, "fmi2Reset")?;
        let weights = self.sim.engine.surrogate_weights();
        self.sim = fresh_sim();
        self.sim.engine.set_surrogate_weights(weights);
        self.event("reset to the instantiated state");
        Ok(())
    }

    fn lookup(&self, name: &str, vr: u32, family: Family) -> Result<&'static Variable, Fmi2Status> {
        match table().by_vr(vr) {
            Some(v) if v.family() == family => Ok(v),
            Some(v) => Err(self.fail(
                Fmi2Status::Error,
                &format!(
                    "{name}: value reference {vr} is {} {} (served by fmi2Get/Set{})",
                    v.type_name(),
                    v.name,
                    v.family().as_str()
                ),
            )),
            None => Err(self.fail(
                Fmi2Status::Error,
                &format!("{name}: unknown value reference {vr}"),
            )),
        }
    }

    /// In initialization mode outputs reflect the parameters set so far.
    fn refresh_for_get(&mut self) {
        if self.sim.mode == Mode::InitializationMode
            && self.sim.params_dirty
            && self.sim.engine.validate().is_ok()
        {
            self.sim.engine.reinitialize();
            self.sim.params_dirty = false;
        }
    }

    /// Each value is checked on its way out: one that is not finite is not written, and the
    /// instance moves to `Error` (no NaN leaves the FMU, at the cost of what is read).
    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> R {
        const NAME: &str = "fmi2GetReal";
        self.check(Func::Get, NAME)?;
        self.refresh_for_get();
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup(NAME, *vr, Family::Real)?;
            if let Access::Real { get, .. } = v.access {
                let x = get(&self.sim.engine, v.index);
                if !x.is_finite() {
                    return Err(self.not_finite(NAME, &v.name));
                }
                *o = x;
            }
        }
        Ok(())
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [Fmi2Boolean]) -> R {
        self.check(Func::Get, "fmi2GetBoolean")?;
        self.refresh_for_get();
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup("fmi2GetBoolean", *vr, Family::Boolean)?;
            if let Access::Boolean { get, .. } = v.access {
                *o = Fmi2Boolean::from(get(&self.sim.engine, v.index));
            }
        }
        Ok(())
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [Fmi2Integer]) -> R {
        self.check(Func::Get, "fmi2GetInteger")?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.lookup("fmi2GetInteger", *vr, Family::Integer)?;
            if let Access::Enumeration { get, .. } = v.access {
                *o = get(&self.sim.engine);
            }
        }
        Ok(())
    }

    /// Enumerations: a value that is none of the type's items is refused, and then no value
    /// of the call is applied.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[Fmi2Integer]) -> R {
        const NAME: &str = "fmi2SetInteger";
        self.check(Func::SetOther, NAME)?;
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(NAME, *vr, Family::Integer)?;
            self.settable(NAME, v)?;
            if let Access::Enumeration { ty, .. } = v.access {
                if !ty.has(*x) {
                    let items: Vec<String> = ty
                        .items
                        .iter()
                        .map(|(n, k, _)| format!("{k} = {n}"))
                        .collect();
                    return Err(self.fail(
                        Fmi2Status::Error,
                        &format!(
                            "{NAME}: {} = {x} rejected (items of {}: {}); value not applied",
                            v.name,
                            ty.name,
                            items.join(", ")
                        ),
                    ));
                }
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(NAME, *vr, Family::Integer)?;
            if let Access::Enumeration { set, .. } = v.access {
                set(&mut self.sim.engine, *x);
            }
            self.sim.params_dirty |= v.causality == Causality::Parameter;
        }
        Ok(())
    }

    /// String: the FMU has none; any value reference is unknown.
    pub fn no_such_type(&self, f: Func, name: &str, vrs: &[u32]) -> R {
        self.check(f, name)?;
        match vrs.first() {
            None => Ok(()),
            Some(vr) => Err(self.fail(
                Fmi2Status::Error,
                &format!(
                    "{name}: unknown value reference {vr} (this FMU has no variables of that type)"
                ),
            )),
        }
    }

    /// May `v` be set in the current mode? Inputs: until terminated; parameters: before
    /// fmi2ExitInitializationMode (none is tunable); outputs: never.
    fn settable(&self, name: &str, v: &Variable) -> R {
        let ok = match v.causality {
            Causality::Output => false,
            Causality::Input => true,
            Causality::Parameter => self.sim.mode != Mode::StepComplete,
        };
        if ok {
            return Ok(());
        }
        let why = match v.causality {
            Causality::Output => "is an output".to_string(),
            _ => format!(
                "is a fixed parameter, not settable in state {:?}",
                self.sim.mode
            ),
        };
        Err(self.fail(
            Fmi2Status::Error,
            &format!("{name}: {} {why}; value not applied", v.name),
        ))
    }

    /// Check all values first, then apply all: a rejected call changes nothing.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> R {
        const NAME: &str = "fmi2SetReal";
        self.check(Func::SetReal, NAME)?;
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(NAME, *vr, Family::Real)?;
            self.settable(NAME, v)?;
            let (lo, hi) = v.range();
            if admit(*x, lo, hi).is_none() {
                return Err(self.fail(
                    Fmi2Status::Error,
                    &format!(
                        "{NAME}: {} = {x} rejected (must be finite, in [{}, {}]{}); value not applied",
                        v.name,
                        lo.unwrap_or(f64::NEG_INFINITY),
                        hi.unwrap_or(f64::INFINITY),
                        v.quantity.unit().map(|u| format!(" {u}")).unwrap_or_default()
                    ),
                ));
            }
        }
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(NAME, *vr, Family::Real)?;
            let (lo, hi) = v.range();
            if let (Access::Real { set: Some(set), .. }, Some(x)) = (v.access, admit(*x, lo, hi)) {
                set(&mut self.sim.engine, v.index, x);
            }
            self.sim.params_dirty |= v.causality == Causality::Parameter;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[Fmi2Boolean]) -> R {
        const NAME: &str = "fmi2SetBoolean";
        self.check(Func::SetOther, NAME)?;
        for vr in vrs {
            let v = self.lookup(NAME, *vr, Family::Boolean)?;
            self.settable(NAME, v)?;
        }
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.lookup(NAME, *vr, Family::Boolean)?;
            if let Access::Boolean { set: Some(set), .. } = v.access {
                set(&mut self.sim.engine, v.index, *x != FMI2_FALSE);
            }
            self.sim.params_dirty |= v.causality == Causality::Parameter;
        }
        Ok(())
    }

    /// Advance exactly `h` from the communication point `t` (which must be our time).
    pub fn do_step(&mut self, t: f64, h: f64) -> R {
        const NAME: &str = "fmi2DoStep";
        self.check(Func::DoStep, NAME)?;
        if !(h > 0.0 && h < f64::INFINITY) {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!("{NAME}: communicationStepSize = {h} must be finite and > 0"),
            ));
        }
        if h > MAX_COMMUNICATION_STEP {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!(
                    "{NAME}: communicationStepSize = {h} s exceeds the maximum of \
                     {MAX_COMMUNICATION_STEP} s; split it into shorter steps"
                ),
            ));
        }
        if !t.is_finite() || !self.sim.clock.matches(t) {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!(
                    "{NAME}: currentCommunicationPoint = {t} does not match the FMU time {}",
                    self.sim.clock.now()
                ),
            ));
        }
        // (no scan of the outputs here: `get_real` checks every value it serves, and a scan
        // of all of them cost five times the mean value engine's own step at 2 ms)
        self.sim.engine.step(h);
        self.sim.clock.advance(h);
        Ok(())
    }

    /// After the initialization, every real variable once: a non-finite one moves the
    /// instance to `Error`.
    fn check_outputs(&mut self, name: &str) -> R {
        let bad = table().variables().iter().find(|v| match v.access {
            Access::Real { get, .. } => !get(&self.sim.engine, v.index).is_finite(),
            Access::Boolean { .. } | Access::Enumeration { .. } => false,
        });
        match bad {
            Some(v) => Err(self.not_finite(name, &v.name)),
            None => Ok(()),
        }
    }

    /// Variable `var` is not finite: the instance moves to `Error`.
    fn not_finite(&mut self, name: &str, var: &str) -> Fmi2Status {
        self.sim.mode = Mode::Error;
        self.fail(
            Fmi2Status::Error,
            &format!(
                "{name}: {var} is not finite at t = {}; instance in error state \
                 (fmi2SetFMUstate or fmi2Reset to continue)",
                self.sim.clock.now()
            ),
        )
    }

    pub fn cancel_step(&self) -> R {
        self.check(Func::CancelStep, "fmi2CancelStep").map_err(|_| {
            self.fail(
                Fmi2Status::Error,
                "fmi2CancelStep: no asynchronous step in progress (fmi2DoStep always completes)",
            )
        })
    }

    pub fn unsupported(&self, f: Func, name: &str, why: &str) -> R {
        self.check(f, name)?;
        Err(self.fail(Fmi2Status::Error, &format!("{name}: {why}")))
    }

    /// fmi2GetXXXStatus: only LastSuccessfulTime (Real) and Terminated (Boolean) are defined
    /// for a slave that never returns fmi2Pending; the pending kinds answer fmi2Discard. A kind
    /// of fmi2StatusKind that this getter does not carry is status information the slave cannot
    /// return, which the standard (2.1.3) answers with fmi2Discard; a number outside
    /// fmi2StatusKind is an invalid argument (fmi2Error).
    pub fn status_kind(&self, name: &str, kind: i32, allowed: i32) -> R {
        self.check(Func::GetStatus, name)?;
        if !(FMI2_DO_STEP_STATUS..=FMI2_TERMINATED).contains(&kind) {
            return Err(self.fail(
                Fmi2Status::Error,
                &format!("{name}: {kind} is not an fmi2StatusKind"),
            ));
        }
        if kind != allowed {
            return Err(self.fail(
                Fmi2Status::Discard,
                &format!("{name}: status kind {kind} is not delivered by this function"),
            ));
        }
        if kind == FMI2_DO_STEP_STATUS || kind == FMI2_PENDING_STATUS {
            return Err(self.fail(
                Fmi2Status::Discard,
                &format!("{name}: no asynchronous step is pending (fmi2DoStep never returns fmi2Pending)"),
            ));
        }
        Ok(())
    }

    pub fn last_successful_time(&self) -> f64 {
        self.sim.clock.now()
    }

    pub fn get_fmu_state(&mut self, slot: &mut *mut FmuState) -> R {
        self.check(Func::FmuState, "fmi2GetFMUstate")?;
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(FmuState::new(self.sim.clone())));
            return Ok(());
        }
        // SAFETY: a non-null slot must hold a state this FMU returned earlier (checked by tag).
        let existing = unsafe { &mut **slot };
        if !existing.is_ours() {
            return Err(self.fail(
                Fmi2Status::Error,
                "fmi2GetFMUstate: FMUstate is not a state of this FMU",
            ));
        }
        existing.sim.clone_from(&self.sim);
        Ok(())
    }

    fn state_ref<'a>(&self, name: &str, p: *const FmuState) -> Result<&'a FmuState, Fmi2Status> {
        // SAFETY: the importer passes a pointer it received from this FMU; the tag catches
        // (some) foreign or freed pointers.
        match unsafe { p.as_ref() } {
            Some(s) if s.is_ours() => Ok(s),
            Some(_) => Err(self.fail(
                Fmi2Status::Error,
                &format!("{name}: FMUstate is not a state of this FMU"),
            )),
            None => Err(self.fail(Fmi2Status::Error, &format!("{name}: FMUstate is NULL"))),
        }
    }

    pub fn set_fmu_state(&mut self, p: *const FmuState) -> R {
        self.check(Func::FmuState, "fmi2SetFMUstate")?;
        let s = self.state_ref("fmi2SetFMUstate", p)?;
        self.sim.clone_from(&s.sim);
        self.event("FMU state restored");
        Ok(())
    }

    pub fn free_fmu_state(&mut self, slot: &mut *mut FmuState) -> R {
        self.check(Func::FmuState, "fmi2FreeFMUstate")?;
        if slot.is_null() {
            return Ok(());
        }
        self.state_ref("fmi2FreeFMUstate", *slot)?;
        // SAFETY: checked above that it is one of our boxes.
        drop(unsafe { Box::from_raw(*slot) });
        *slot = std::ptr::null_mut();
        Ok(())
    }

    pub fn serialize(&self, name: &str, p: *const FmuState) -> Result<Vec<u8>, Fmi2Status> {
        self.check(Func::FmuState, name)?;
        let s = self.state_ref(name, p)?;
        Ok(state::serialize(&s.sim, self.interface_hash))
    }

    pub fn deserialize(&mut self, bytes: &[u8], slot: &mut *mut FmuState) -> R {
        const NAME: &str = "fmi2DeSerializeFMUstate";
        self.check(Func::FmuState, NAME)?;
        let sim = state::deserialize(bytes, self.interface_hash, &self.sim)
            .map_err(|e| self.fail(Fmi2Status::Error, &format!("{NAME}: {e}")))?;
        if slot.is_null() {
            *slot = Box::into_raw(Box::new(FmuState::new(sim)));
        } else {
            self.state_ref(NAME, *slot)?;
            // SAFETY: one of our boxes (checked above), handed back to us by the importer.
            unsafe { (**slot).sim = sim };
        }
        Ok(())
    }
}

fn fresh_sim() -> SimState {
    SimState {
        engine: Engine::new(EngineParams::default()),
        clock: Clock::new(0.0),
        mode: Mode::Instantiated,
        params_dirty: false,
    }
}

/// Rounding slack at a variable's bounds: importers that interpolate inputs produce values a
/// few ulps outside a range they mean to reach exactly (fmpy gives 1.1000000000000003 for 1.1).
const RANGE_SLACK: f64 = 1e-9;

/// The value to apply for `x` under the range [lo, hi]: `x` itself inside, the bound itself
/// within [`RANGE_SLACK`] (relative) outside, `None` further out or when not finite.
fn admit(x: f64, lo: Option<f64>, hi: Option<f64>) -> Option<f64> {
    if !x.is_finite() {
        return None;
    }
    let slack = |b: f64| RANGE_SLACK * b.abs().max(1.0);
    match (lo, hi) {
        (Some(lo), _) if x < lo - slack(lo) => None,
        (_, Some(hi)) if x > hi + slack(hi) => None,
        (Some(lo), _) if x < lo => Some(lo),
        (_, Some(hi)) if x > hi => Some(hi),
        _ => Some(x),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn inst() -> Instance {
        Instance::new(
            Logger::new(None, std::ptr::null_mut(), c"t", false),
            None,
            1,
        )
    }

    fn vr(name: &str) -> u32 {
        table().by_name(name).unwrap().vr
    }

    #[test]
    fn sequence_is_enforced_and_leaves_mode_alone() {
        let mut i = inst();
        assert_eq!(i.do_step(0.0, 0.1), Err(Fmi2Status::Error));
        assert_eq!(i.exit_initialization_mode(), Err(Fmi2Status::Error));
        assert_eq!(
            i.get_real(&[vr("shaftSpeed")], &mut [0.0]),
            Err(Fmi2Status::Error)
        );
        assert_eq!(i.mode(), Mode::Instantiated);
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        assert_eq!(i.setup_experiment(0.0, None), Err(Fmi2Status::Error));
        i.exit_initialization_mode().unwrap();
        assert_eq!(i.mode(), Mode::StepComplete);
        i.do_step(0.0, 0.01).unwrap();
        assert_eq!(
            i.do_step(0.01, MAX_COMMUNICATION_STEP * 1.0001),
            Err(Fmi2Status::Error)
        );
        assert_eq!(i.last_successful_time(), 0.01);
        assert_eq!(
            i.set_real(&[vr("initialSpeed")], &[10.0]),
            Err(Fmi2Status::Error)
        );
        i.terminate().unwrap();
        assert_eq!(i.do_step(0.01, 0.01), Err(Fmi2Status::Error));
        i.reset().unwrap();
        assert_eq!(i.mode(), Mode::Instantiated);
        assert_eq!(i.last_successful_time(), 0.0);
    }

    /// A value that is not finite never leaves: `fmi2GetReal` refuses it, writes nothing for
    /// it, and the instance moves to `Error`, from where `fmi2Reset` brings it back.
    #[test]
    fn a_value_that_is_not_finite_is_refused_on_its_way_out() {
        let mut i = inst();
        i.setup_experiment(0.0, None).unwrap();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        i.do_step(0.0, 0.01).unwrap();
        // behind the FMI layer's back: no setter lets a NaN in
        i.sim.engine.params.ambient_pressure = f64::NAN;
        let mut out = [-1.0, -1.0];
        let vrs = [vr("shaftSpeed"), vr("ambientPressure")];
        assert_eq!(i.get_real(&vrs, &mut out), Err(Fmi2Status::Error));
        assert!(out[0] > 0.0 && out[1] == -1.0, "{out:?}");
        assert_eq!(i.mode(), Mode::Error);
        assert_eq!(i.do_step(0.01, 0.01), Err(Fmi2Status::Error));
        i.reset().unwrap();
        assert_eq!(i.mode(), Mode::Instantiated);
        assert!(i.sim.engine.params.ambient_pressure.is_finite());
    }

    #[test]
    fn rejected_sets_change_nothing() {
        let mut i = inst();
        let fuel = vr("fuelIndex");
        let load = vr("loadTorque");
        let before = i.sim.engine.inputs;
        assert_eq!(
            i.set_real(&[load, fuel], &[1000.0, f64::NAN]),
            Err(Fmi2Status::Error)
        );
        assert_eq!(i.set_real(&[fuel], &[1.2]), Err(Fmi2Status::Error));
        assert_eq!(
            i.set_real(&[vr("shaftSpeed")], &[1.0]),
            Err(Fmi2Status::Error)
        );
        assert_eq!(i.set_real(&[9999], &[1.0]), Err(Fmi2Status::Error));
        assert_eq!(i.sim.engine.inputs, before);
        i.set_real(&[fuel], &[0.5]).unwrap();
        assert_eq!(i.sim.engine.inputs.fuel_index, 0.5);
    }

    #[test]
    fn invalid_parameters_are_refused_at_exit_of_initialization() {
        let mut i = inst();
        i.enter_initialization_mode().unwrap();
        // Bypass the range check of fmi2SetReal: EngineParams::validate() is the last guard.
        i.sim.engine.params.ambient_pressure = f64::NAN;
        assert_eq!(i.exit_initialization_mode(), Err(Fmi2Status::Error));
        assert_eq!(i.mode(), Mode::InitializationMode);
        i.sim.engine.params.ambient_pressure = 1.0e5;
        i.exit_initialization_mode().unwrap();
    }

    #[test]
    fn wrong_status_kinds() {
        let mut i = inst();
        i.enter_initialization_mode().unwrap();
        i.exit_initialization_mode().unwrap();
        assert_eq!(
            i.status_kind("x", FMI2_LAST_SUCCESSFUL_TIME, FMI2_LAST_SUCCESSFUL_TIME),
            Ok(())
        );
        assert_eq!(
            i.status_kind("x", FMI2_DO_STEP_STATUS, FMI2_DO_STEP_STATUS),
            Err(Fmi2Status::Discard)
        );
        assert_eq!(
            i.status_kind("x", FMI2_TERMINATED, FMI2_LAST_SUCCESSFUL_TIME),
            Err(Fmi2Status::Discard)
        );
        assert_eq!(
            i.status_kind("x", 7, FMI2_LAST_SUCCESSFUL_TIME),
            Err(Fmi2Status::Error)
        );
    }

    #[test]
    fn bounds_admit_rounding_and_nothing_more() {
        assert_eq!(admit(1.1000000000000003, Some(0.0), Some(1.1)), Some(1.1));
        assert_eq!(admit(-1e-17, Some(0.0), Some(1.1)), Some(0.0));
        assert_eq!(admit(0.5, Some(0.0), Some(1.1)), Some(0.5));
        assert_eq!(admit(1.1 + 1e-6, Some(0.0), Some(1.1)), None);
        assert_eq!(admit(f64::NAN, None, None), None);
        assert_eq!(admit(f64::INFINITY, None, None), None);
        assert_eq!(admit(-1e300, None, Some(1.0)), Some(-1e300));
    }
}
