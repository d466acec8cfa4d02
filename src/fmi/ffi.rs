//! The exported FMI 2.0 co-simulation functions. Each is thin: it turns C pointers into Rust
//! references and slices, forwards to [`Instance`], and runs inside `catch_unwind` so that no
//! panic crosses the C boundary (a caught panic makes the instance fatal).
//!
//! Safety: every function trusts the FMI 2.0 contract for its pointer arguments (a component
//! returned by `fmi2Instantiate` and not freed, arrays of the stated length); NULL pointers are
//! checked and answered with fmi2Error.
#![allow(non_snake_case, clippy::missing_safety_doc)]

use super::instance::{Func, Instance};
use super::logger::Logger;
use super::resource::decode_file_uri;
use super::state::FmuState;
use super::types::*;
use super::{guid, variables, MODEL_IDENTIFIER};
use std::ffi::CStr;
use std::os::raw::{c_char, c_int};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// Run `body` on the instance behind `c`; NULL → fmi2Error, panic → fmi2Fatal.
unsafe fn with(
    c: Fmi2Component,
    name: &str,
    body: impl FnOnce(&mut Instance) -> Result<(), Fmi2Status>,
) -> Fmi2Status {
    let inst = c as *mut Instance;
    if inst.is_null() {
        return Fmi2Status::Error;
    }
    let result = catch_unwind(AssertUnwindSafe(|| {
        let i = &mut *inst;
        if name != "fmi2DoStep" {
            i.trace(|| name.to_string());
        }
        body(i)
    }));
    match result {
        Ok(Ok(())) => Fmi2Status::Ok,
        Ok(Err(s)) => s,
        Err(_) => {
            let _ = catch_unwind(AssertUnwindSafe(|| (*inst).make_fatal(name)));
            Fmi2Status::Fatal
        }
    }
}

/// A slice from a C array; NULL with n > 0 is an error.
unsafe fn slice<'a, T>(
    i: &Instance,
    name: &str,
    what: &str,
    p: *const T,
    n: usize,
) -> Result<&'a [T], Fmi2Status> {
    if n == 0 {
        Ok(&[])
    } else if p.is_null() {
        Err(i.fail(Fmi2Status::Error, &format!("{name}: {what} is NULL")))
    } else {
        Ok(std::slice::from_raw_parts(p, n))
    }
}

unsafe fn slice_mut<'a, T>(
    i: &Instance,
    name: &str,
    what: &str,
    p: *mut T,
    n: usize,
) -> Result<&'a mut [T], Fmi2Status> {
    if n == 0 {
        Ok(&mut [])
    } else if p.is_null() {
        Err(i.fail(Fmi2Status::Error, &format!("{name}: {what} is NULL")))
    } else {
        Ok(std::slice::from_raw_parts_mut(p, n))
    }
}

fn null_arg(i: &Instance, name: &str, what: &str) -> Fmi2Status {
    i.fail(Fmi2Status::Error, &format!("{name}: {what} is NULL"))
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    TYPES_PLATFORM.as_ptr().cast()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    FMI_VERSION.as_ptr().cast()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    with(c, "fmi2SetDebugLogging", |i| {
        let cats = slice(i, "fmi2SetDebugLogging", "categories", categories, n)?;
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            if p.is_null() {
                return Err(null_arg(i, "fmi2SetDebugLogging", "a category"));
            }
            names.push(CStr::from_ptr(p).to_str().unwrap_or("<not UTF-8>"));
        }
        i.set_debug_logging(logging_on != FMI2_FALSE, &names)
    })
}

/// Log through the importer's callbacks before an instance exists.
unsafe fn early_log(f: &Fmi2CallbackFunctions, name: &CStr, message: &str) {
    Logger::new(f.logger, f.component_environment, name, false).log(
        Fmi2Status::Error,
        super::logger::Category::StatusError,
        message,
    );
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    fmu_resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let r = catch_unwind(AssertUnwindSafe(|| {
        instantiate(
            instance_name,
            fmu_type,
            fmu_guid,
            fmu_resource_location,
            functions,
            logging_on,
        )
    }));
    r.unwrap_or(std::ptr::null_mut())
}

unsafe fn instantiate(
    instance_name: Fmi2String,
    fmu_type: c_int,
    fmu_guid: Fmi2String,
    resource_location: Fmi2String,
    functions: *const Fmi2CallbackFunctions,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let Some(f) = functions.as_ref().copied() else {
        return std::ptr::null_mut();
    };
    if instance_name.is_null() {
        early_log(&f, c"", "fmi2Instantiate: instanceName is NULL");
        return std::ptr::null_mut();
    }
    let name = CStr::from_ptr(instance_name);
    if fmu_type != FMI2_CO_SIMULATION {
        early_log(&f, name, &format!(
            "fmi2Instantiate: fmuType {fmu_type} not supported: {MODEL_IDENTIFIER} is a co-simulation FMU only"
        ));
        return std::ptr::null_mut();
    }
    let hash = guid::interface_hash(MODEL_IDENTIFIER, variables::table());
    let expected = guid::format_uuid(hash);
    let given = if fmu_guid.is_null() {
        None
    } else {
        CStr::from_ptr(fmu_guid).to_str().ok()
    };
    if given != Some(expected.as_str()) {
        early_log(
            &f,
            name,
            &format!(
                "fmi2Instantiate: GUID {} does not match this binary's {expected}",
                given.unwrap_or("(NULL or not UTF-8)")
            ),
        );
        return std::ptr::null_mut();
    }
    let log = Logger::new(
        f.logger,
        f.component_environment,
        name,
        logging_on != FMI2_FALSE,
    );
    let (resources, note) = if resource_location.is_null() {
        (
            None,
            "no resource location given: resources unavailable".to_string(),
        )
    } else {
        let uri = CStr::from_ptr(resource_location).to_string_lossy();
        match decode_file_uri(&uri) {
            Ok(p) => {
                let note = format!("resources at {}", p.display());
                (Some(p), note)
            }
            Err(e) => (None, format!("{e}: resources unavailable")),
        }
    };
    let inst = Instance::new(log, resources, hash);
    inst.event(&format!("fmi2Instantiate: {note}"));
    Box::into_raw(Box::new(inst)).cast()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    if c.is_null() {
        return;
    }
    let _ = catch_unwind(AssertUnwindSafe(|| {
        let i = Box::from_raw(c as *mut Instance);
        i.trace(|| "fmi2FreeInstance".to_string());
        drop(i);
    }));
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: f64,
    start_time: f64,
    stop_time_defined: Fmi2Boolean,
    stop_time: f64,
) -> Fmi2Status {
    with(c, "fmi2SetupExperiment", |i| {
        let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
        i.setup_experiment(start_time, stop)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    with(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    with(c, "fmi2Terminate", |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    with(c, "fmi2Reset", |i| i.reset())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut f64,
) -> Fmi2Status {
    with(c, "fmi2GetReal", |i| {
        let vrs = slice(i, "fmi2GetReal", "vr", vr, n)?;
        let out = slice_mut(i, "fmi2GetReal", "value", value, n)?;
        i.get_real(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    with(c, "fmi2GetInteger", |i| {
        let vrs = slice(i, "fmi2GetInteger", "vr", vr, n)?;
        let out = slice_mut(i, "fmi2GetInteger", "value", value, n)?;
        i.get_integer(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    with(c, "fmi2GetBoolean", |i| {
        let vrs = slice(i, "fmi2GetBoolean", "vr", vr, n)?;
        let out = slice_mut(i, "fmi2GetBoolean", "value", value, n)?;
        i.get_boolean(vrs, out)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    with(c, "fmi2GetString", |i| {
        let vrs = slice(i, "fmi2GetString", "vr", vr, n)?;
        slice_mut(i, "fmi2GetString", "value", value, n)?;
        i.no_such_type(Func::Get, "fmi2GetString", vrs)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const f64,
) -> Fmi2Status {
    with(c, "fmi2SetReal", |i| {
        let vrs = slice(i, "fmi2SetReal", "vr", vr, n)?;
        let vals = slice(i, "fmi2SetReal", "value", value, n)?;
        i.set_real(vrs, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    with(c, "fmi2SetInteger", |i| {
        let vrs = slice(i, "fmi2SetInteger", "vr", vr, n)?;
        let values = slice(i, "fmi2SetInteger", "value", value, n)?;
        i.set_integer(vrs, values)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    with(c, "fmi2SetBoolean", |i| {
        let vrs = slice(i, "fmi2SetBoolean", "vr", vr, n)?;
        let vals = slice(i, "fmi2SetBoolean", "value", value, n)?;
        i.set_boolean(vrs, vals)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    n: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    with(c, "fmi2SetString", |i| {
        let vrs = slice(i, "fmi2SetString", "vr", vr, n)?;
        slice(i, "fmi2SetString", "value", value, n)?;
        i.no_such_type(Func::SetOther, "fmi2SetString", vrs)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    with(c, "fmi2GetFMUstate", |i| {
        let Some(slot) = (state as *mut *mut FmuState).as_mut() else {
            return Err(null_arg(i, "fmi2GetFMUstate", "FMUstate"));
        };
        i.get_fmu_state(slot)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    with(c, "fmi2SetFMUstate", |i| {
        i.set_fmu_state(state as *const FmuState)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    with(c, "fmi2FreeFMUstate", |i| {
        let Some(slot) = (state as *mut *mut FmuState).as_mut() else {
            return Err(null_arg(i, "fmi2FreeFMUstate", "FMUstate"));
        };
        i.free_fmu_state(slot)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    const NAME: &str = "fmi2SerializedFMUstateSize";
    with(c, NAME, |i| {
        let bytes = i.serialize(NAME, state as *const FmuState)?;
        let Some(size) = size.as_mut() else {
            return Err(null_arg(i, NAME, "size"));
        };
        *size = bytes.len();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    out: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    const NAME: &str = "fmi2SerializeFMUstate";
    with(c, NAME, |i| {
        let bytes = i.serialize(NAME, state as *const FmuState)?;
        if size != bytes.len() {
            return Err(i.fail(
                Fmi2Status::Error,
                &format!(
                    "{NAME}: size {size} differs from fmi2SerializedFMUstateSize = {}",
                    bytes.len()
                ),
            ));
        }
        let out = slice_mut(i, NAME, "serializedState", out.cast::<u8>(), size)?;
        out.copy_from_slice(&bytes);
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    const NAME: &str = "fmi2DeSerializeFMUstate";
    with(c, NAME, |i| {
        let bytes = slice(i, NAME, "serializedState", bytes.cast::<u8>(), size)?;
        let Some(slot) = (state as *mut *mut FmuState).as_mut() else {
            return Err(null_arg(i, NAME, "FMUstate"));
        };
        i.deserialize(bytes, slot)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    _unknown: *const Fmi2ValueReference,
    _n_unknown: usize,
    _known: *const Fmi2ValueReference,
    _n_known: usize,
    _dv_known: *const f64,
    _dv_unknown: *mut f64,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetDirectionalDerivative";
    with(c, NAME, |i| {
        i.unsupported(
            Func::GetDirectionalDerivative,
            NAME,
            "not provided (providesDirectionalDerivative = false)",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *const f64,
) -> Fmi2Status {
    const NAME: &str = "fmi2SetRealInputDerivatives";
    with(c, NAME, |i| {
        i.unsupported(
            Func::SetRealInputDerivatives,
            NAME,
            "inputs are not interpolated (canInterpolateInputs = false)",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    _vr: *const Fmi2ValueReference,
    _n: usize,
    _order: *const Fmi2Integer,
    _value: *mut f64,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetRealOutputDerivatives";
    with(c, NAME, |i| {
        i.unsupported(
            Func::GetRealOutputDerivatives,
            NAME,
            "no output derivatives (maxOutputDerivativeOrder = 0)",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    t: f64,
    h: f64,
    _no_set_prior: Fmi2Boolean,
) -> Fmi2Status {
    with(c, "fmi2DoStep", |i| {
        i.trace(|| {
            format!("fmi2DoStep(currentCommunicationPoint = {t}, communicationStepSize = {h})")
        });
        i.do_step(t, h)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: Fmi2Component) -> Fmi2Status {
    with(c, "fmi2CancelStep", |i| i.cancel_step())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetStatus";
    with(c, NAME, |i| {
        if value.is_null() {
            return Err(null_arg(i, NAME, "value"));
        }
        i.status_kind(NAME, kind, FMI2_DO_STEP_STATUS)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut f64,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetRealStatus";
    with(c, NAME, |i| {
        let Some(value) = value.as_mut() else {
            return Err(null_arg(i, NAME, "value"));
        };
        i.status_kind(NAME, kind, FMI2_LAST_SUCCESSFUL_TIME)?;
        *value = i.last_successful_time();
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetIntegerStatus";
    with(c, NAME, |i| {
        if value.is_null() {
            return Err(null_arg(i, NAME, "value"));
        }
        // FMI 2.0 defines no integer status: every kind is information this slave cannot
        // return (fmi2Discard), or not a kind at all (fmi2Error)
        i.status_kind(NAME, kind, -1)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetBooleanStatus";
    with(c, NAME, |i| {
        let Some(value) = value.as_mut() else {
            return Err(null_arg(i, NAME, "value"));
        };
        i.status_kind(NAME, kind, FMI2_TERMINATED)?;
        // The slave never asks the master to end the simulation.
        *value = FMI2_FALSE;
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: c_int,
    value: *mut Fmi2String,
) -> Fmi2Status {
    const NAME: &str = "fmi2GetStringStatus";
    with(c, NAME, |i| {
        if value.is_null() {
            return Err(null_arg(i, NAME, "value"));
        }
        i.status_kind(NAME, kind, FMI2_PENDING_STATUS)
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::instance::Mode;

    #[test]
    fn a_panic_becomes_fatal_and_stays_fatal() {
        let log = Logger::new(None, std::ptr::null_mut(), c"p", false);
        let inst = Box::into_raw(Box::new(Instance::new(log, None, 0)));
        let c = inst as Fmi2Component;
        let prev = std::panic::take_hook();
        std::panic::set_hook(Box::new(|_| {}));
        let s = unsafe { with(c, "fmi2DoStep", |_| panic!("boom")) };
        std::panic::set_hook(prev);
        assert_eq!(s, Fmi2Status::Fatal);
        assert_eq!(unsafe { (*inst).mode() }, Mode::Fatal);
        assert_eq!(unsafe { fmi2EnterInitializationMode(c) }, Fmi2Status::Fatal);
        assert_eq!(unsafe { fmi2Reset(c) }, Fmi2Status::Fatal);
        unsafe { fmi2FreeInstance(c) };
    }
}
