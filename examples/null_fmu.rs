//! A co-simulation FMU that does nothing, for benchmarks only: every call returns fmi2OK at once,
//! getters return zeros. `scripts/bench-fmpy` packs it with MarineDiesel's own model description
//! (same variables, same value references) so that the same fmpy loop can drive both and the
//! difference in wall time is what MarineDiesel itself costs. It is not part of the product.

#![allow(clippy::missing_safety_doc)]

use std::ffi::{c_char, c_int, c_void};

type C = *mut c_void;
const OK: c_int = 0;

struct Null {
    _byte: u8,
}

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2Instantiate(
    _name: *const c_char,
    _kind: c_int,
    _guid: *const c_char,
    _resources: *const c_char,
    _functions: *const c_void,
    _visible: c_int,
    _logging: c_int,
) -> C {
    Box::into_raw(Box::new(Null { _byte: 0 })) as C
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: C) {
    if !c.is_null() {
        drop(Box::from_raw(c as *mut Null));
    }
}

/// Getters write `n` zeros of the element type.
unsafe fn zeros<T: Copy>(value: *mut T, n: usize, zero: T) -> c_int {
    if !value.is_null() {
        std::slice::from_raw_parts_mut(value, n).fill(zero);
    }
    OK
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(_c: C, _vr: *const u32, n: usize, v: *mut f64) -> c_int {
    zeros(v, n, 0.0)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(_c: C, _vr: *const u32, n: usize, v: *mut c_int) -> c_int {
    zeros(v, n, 0)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(_c: C, _vr: *const u32, n: usize, v: *mut c_int) -> c_int {
    zeros(v, n, 0)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    _c: C,
    _vr: *const u32,
    n: usize,
    v: *mut *const c_char,
) -> c_int {
    zeros(v, n, c"".as_ptr())
}

/// Every other function of the co-simulation interface: accepted and ignored.
macro_rules! accept {
    ($($name:ident),*) => {$(
        #[no_mangle]
        pub extern "C" fn $name() -> c_int {
            OK
        }
    )*};
}

accept!(
    fmi2SetDebugLogging,
    fmi2SetupExperiment,
    fmi2EnterInitializationMode,
    fmi2ExitInitializationMode,
    fmi2Terminate,
    fmi2Reset,
    fmi2SetReal,
    fmi2SetInteger,
    fmi2SetBoolean,
    fmi2SetString,
    fmi2GetFMUstate,
    fmi2SetFMUstate,
    fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize,
    fmi2SerializeFMUstate,
    fmi2DeSerializeFMUstate,
    fmi2GetDirectionalDerivative,
    fmi2SetRealInputDerivatives,
    fmi2GetRealOutputDerivatives,
    fmi2DoStep,
    fmi2CancelStep,
    fmi2GetStatus,
    fmi2GetRealStatus,
    fmi2GetIntegerStatus,
    fmi2GetBooleanStatus,
    fmi2GetStringStatus
);
