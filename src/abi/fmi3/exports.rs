//! The exported FMI 3.0 functions, every one the headers declare. Each turns its C
//! arguments into Rust values, runs under `catch_unwind` (a panic becomes fmi3Fatal)
//! and checks the instance's state against its mask before doing anything. What this
//! FMU does not offer (Scheduled Execution, clocks, configuration mode, event mode in
//! Co-Simulation) is refused with a logged reason.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]
#![allow(clippy::too_many_arguments)]

use super::logger::Logger;
use super::state;
use super::types::*;
use crate::abi::ffi::{
    c_string, fmu_state, free_instance, model_for_token, null_array, offered, set_debug_logging,
    slice, slice_mut, state_array, with_instance,
};
use crate::fmu::logging::Category;
use crate::fmu::VarType;
use crate::runtime::instance::{Instance, Interface};
use crate::runtime::state::StateMask;
use crate::runtime::{Abi, LogSink, Status};
use std::ffi::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

// ----------------------------------------------------------------------------
// Inquiry, logging, creation and destruction
// ----------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: Fmi3Instance,
    logging_on: Fmi3Boolean,
    n_categories: usize,
    categories: *const Fmi3String,
) -> Fmi3Status {
    const F: &str = "fmi3SetDebugLogging";
    unsafe {
        with_instance(c, F, state::SET_DEBUG_LOGGING, |inst| {
            set_debug_logging(inst, F, logging_on != FMI3_FALSE, categories, n_categories)
        })
    }
}

/// The common part of fmi3InstantiateModelExchange and fmi3InstantiateCoSimulation.
/// `refusal` is a reason the caller found in its own arguments.
unsafe fn instantiate(
    function: &str,
    interface: Interface,
    instance_name: Fmi3String,
    token: Fmi3String,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    refusal: Option<String>,
) -> Fmi3Instance {
    let outcome = catch_unwind(AssertUnwindSafe(|| unsafe {
        let logger = Logger::new(log_message, environment);
        let refuse = |message: String| {
            logger.emit(Status::Error, Category::Error, &message);
            ptr::null_mut()
        };
        if let Some(reason) = refusal {
            return refuse(format!("{function}: {reason}"));
        }
        if c_string(instance_name).is_none() {
            return refuse(format!("{function}: instanceName is NULL"));
        }
        let Some(token) = c_string(token) else {
            return refuse(format!("{function}: instantiationToken is NULL"));
        };
        let entry = match model_for_token(&format!("{function}: instantiationToken"), &token)
            .and_then(|entry| offered(entry, interface, function).map(|_| entry))
        {
            Ok(entry) => entry,
            Err(message) => return refuse(message),
        };
        let inst = Box::new(Instance::new(
            entry,
            Abi::Fmi3,
            interface,
            Box::new(logger),
            logging_on != FMI3_FALSE,
        ));
        Box::into_raw(inst).cast::<c_void>()
    }));
    outcome.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateModelExchange(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
) -> Fmi3Instance {
    unsafe {
        instantiate(
            "fmi3InstantiateModelExchange",
            Interface::ModelExchange,
            instance_name,
            instantiation_token,
            logging_on,
            environment,
            log_message,
            None,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    instance_name: Fmi3String,
    instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    logging_on: Fmi3Boolean,
    event_mode_used: Fmi3Boolean,
    _early_return_allowed: Fmi3Boolean,
    _required_intermediate_variables: *const Fmi3ValueReference,
    n_required_intermediate_variables: usize,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    _intermediate_update: *const c_void,
) -> Fmi3Instance {
    let refusal = if event_mode_used != FMI3_FALSE {
        Some("eventModeUsed = true, but this FMU has no event mode in Co-Simulation (hasEventMode=\"false\")".to_string())
    } else if n_required_intermediate_variables > 0 {
        Some(format!(
            "{n_required_intermediate_variables} intermediate variables were required, but this FMU offers no intermediate update"
        ))
    } else {
        None
    };
    unsafe {
        instantiate(
            "fmi3InstantiateCoSimulation",
            Interface::CoSimulation,
            instance_name,
            instantiation_token,
            logging_on,
            environment,
            log_message,
            refusal,
        )
    }
}

/// Scheduled Execution is not offered: the call is refused through its logger.
#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
    _instance_name: Fmi3String,
    _instantiation_token: Fmi3String,
    _resource_path: Fmi3String,
    _visible: Fmi3Boolean,
    _logging_on: Fmi3Boolean,
    environment: Fmi3InstanceEnvironment,
    log_message: Option<LogMessageCallback>,
    _clock_update: *const c_void,
    _lock_preemption: *const c_void,
    _unlock_preemption: *const c_void,
) -> Fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        Logger::new(log_message, environment).emit(
            Status::Error,
            Category::Error,
            "fmi3InstantiateScheduledExecution: this FMU offers Co-Simulation and Model Exchange only",
        );
    }));
    ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: Fmi3Instance) {
    unsafe { free_instance(c, "fmi3FreeInstance") }
}

// ----------------------------------------------------------------------------
// Initialization, termination, reset
// ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: Fmi3Instance,
    _tolerance_defined: Fmi3Boolean,
    _tolerance: Fmi3Float64,
    start_time: Fmi3Float64,
    stop_time_defined: Fmi3Boolean,
    stop_time: Fmi3Float64,
) -> Fmi3Status {
    const F: &str = "fmi3EnterInitializationMode";
    unsafe {
        with_instance(c, F, state::ENTER_INITIALIZATION_MODE, |inst| {
            let stop = (stop_time_defined != FMI3_FALSE).then_some(stop_time);
            match inst.setup_experiment(F, start_time, stop) {
                Status::Ok => inst.enter_initialization_mode(),
                refused => refused,
            }
        })
    }
}

/// An export that takes only the instance and calls one runtime method.
macro_rules! transition {
    ($name:ident, $mask:expr, $method:ident) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: Fmi3Instance) -> Fmi3Status {
            unsafe { with_instance(c, stringify!($name), $mask, Instance::$method) }
        }
    };
}

transition!(
    fmi3ExitInitializationMode,
    state::EXIT_INITIALIZATION_MODE,
    exit_initialization_mode
);
transition!(fmi3Terminate, state::TERMINATE, terminate);
transition!(
    fmi3EnterEventMode,
    state::ENTER_EVENT_MODE,
    enter_event_mode
);
transition!(
    fmi3EnterContinuousTimeMode,
    state::ENTER_CONTINUOUS_TIME_MODE,
    enter_continuous_time_mode
);

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: Fmi3Instance) -> Fmi3Status {
    unsafe {
        with_instance(c, "fmi3Reset", state::RESET, |inst| {
            inst.reset();
            Status::Ok
        })
    }
}

// ----------------------------------------------------------------------------
// Getting and setting values
// ----------------------------------------------------------------------------

/// The arrays of a get or set: FMI 3.0 passes nValues beside nValueReferences, and
/// for scalar variables the two must agree.
unsafe fn value_arrays<'a, T>(
    inst: &mut Instance,
    function: &str,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
) -> Result<(&'a [u32], &'a mut [T]), Status> {
    if n_values != nvr {
        return Err(inst.fail(format!(
            "{function}: nValues = {n_values}, but the {nvr} value references name {nvr} scalar values"
        )));
    }
    let Some(vrs) = (unsafe { slice(vr, nvr) }) else {
        return Err(null_array(inst, function, "valueReferences", nvr));
    };
    let Some(values) = (unsafe { slice_mut(values, nvr) }) else {
        return Err(null_array(inst, function, "values", nvr));
    };
    Ok((vrs, values))
}

unsafe fn get_values<T>(
    c: Fmi3Instance,
    function: &'static str,
    expected: VarType,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut T,
    n_values: usize,
    convert: impl Fn(f64) -> T,
) -> Fmi3Status {
    unsafe {
        with_instance(c, function, state::GET_VALUES, |inst| {
            match value_arrays(inst, function, vr, nvr, values, n_values) {
                Ok((vrs, out)) => inst.get(function, expected, vrs, out, convert),
                Err(status) => status,
            }
        })
    }
}

unsafe fn set_values<T: Copy>(
    c: Fmi3Instance,
    function: &'static str,
    expected: VarType,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const T,
    n_values: usize,
    convert: impl Fn(T) -> f64,
) -> Fmi3Status {
    unsafe {
        with_instance(c, function, state::SET_VALUES, |inst| {
            match value_arrays(inst, function, vr, nvr, values.cast_mut(), n_values) {
                Ok((vrs, input)) => {
                    if vrs.contains(&inst.spec().time_value_reference()) {
                        return inst.fail(format!(
                            "{function}: \"time\" is the independent variable; it cannot be set \
                             (fmi3EnterInitializationMode, fmi3SetTime and fmi3DoStep move it)"
                        ));
                    }
                    inst.set(function, expected, vrs, input, convert)
                }
                Err(status) => status,
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFloat64(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetFloat64";
    unsafe {
        with_instance(c, F, state::GET_VALUES, |inst| {
            let (vrs, out) = match value_arrays(inst, F, vr, nvr, values, n_values) {
                Ok(arrays) => arrays,
                Err(status) => return status,
            };
            let time_vr = inst.spec().time_value_reference();
            if !vrs.contains(&time_vr) {
                return inst.get(F, VarType::Real, vrs, out, |v| v);
            }
            for (slot, &vr) in out.iter_mut().zip(vrs) {
                if vr == time_vr {
                    *slot = inst.time();
                    continue;
                }
                let status = inst.get(F, VarType::Real, &[vr], std::slice::from_mut(slot), |v| v);
                if status != Status::Ok {
                    return status;
                }
            }
            Status::Ok
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFloat64(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        set_values(
            c,
            "fmi3SetFloat64",
            VarType::Real,
            vr,
            nvr,
            values,
            n_values,
            |v| v,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetInt32(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Int32,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        get_values(
            c,
            "fmi3GetInt32",
            VarType::Integer,
            vr,
            nvr,
            values,
            n_values,
            |v| v as Fmi3Int32,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetInt32(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Int32,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        set_values(
            c,
            "fmi3SetInt32",
            VarType::Integer,
            vr,
            nvr,
            values,
            n_values,
            f64::from,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBoolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *mut Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        get_values(
            c,
            "fmi3GetBoolean",
            VarType::Boolean,
            vr,
            nvr,
            values,
            n_values,
            |v| if v != 0.0 { FMI3_TRUE } else { FMI3_FALSE },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBoolean(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    values: *const Fmi3Boolean,
    n_values: usize,
) -> Fmi3Status {
    unsafe {
        set_values(
            c,
            "fmi3SetBoolean",
            VarType::Boolean,
            vr,
            nvr,
            values,
            n_values,
            |v| if v != FMI3_FALSE { 1.0 } else { 0.0 },
        )
    }
}

/// Getters and setters of types no variable of these models has: a call with
/// value references is refused, naming the first one and its real type.
macro_rules! absent_type {
    ($get:ident, $set:ident, $type_name:literal, $c_type:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *mut $c_type,
            n_values: usize,
        ) -> Fmi3Status {
            const F: &str = stringify!($get);
            unsafe {
                with_instance(c, F, state::GET_VALUES, |inst| {
                    match value_arrays(inst, F, vr, nvr, values, n_values) {
                        Ok((vrs, _)) => inst.refuse_type(F, vrs, $type_name),
                        Err(status) => status,
                    }
                })
            }
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            values: *const $c_type,
            n_values: usize,
        ) -> Fmi3Status {
            const F: &str = stringify!($set);
            unsafe {
                with_instance(c, F, state::SET_VALUES, |inst| {
                    match value_arrays(inst, F, vr, nvr, values.cast_mut(), n_values) {
                        Ok((vrs, _)) => inst.refuse_type(F, vrs, $type_name),
                        Err(status) => status,
                    }
                })
            }
        }
    };
}

absent_type!(fmi3GetFloat32, fmi3SetFloat32, "Float32", f32);
absent_type!(fmi3GetInt8, fmi3SetInt8, "Int8", i8);
absent_type!(fmi3GetUInt8, fmi3SetUInt8, "UInt8", u8);
absent_type!(fmi3GetInt16, fmi3SetInt16, "Int16", i16);
absent_type!(fmi3GetUInt16, fmi3SetUInt16, "UInt16", u16);
absent_type!(fmi3GetUInt32, fmi3SetUInt32, "UInt32", u32);
absent_type!(fmi3GetInt64, fmi3SetInt64, "Int64", i64);
absent_type!(fmi3GetUInt64, fmi3SetUInt64, "UInt64", u64);
absent_type!(fmi3GetString, fmi3SetString, "String", Fmi3String);

/// Binary and Clock variables: none; the signatures differ from the other types.
unsafe fn refuse_vrs(
    c: Fmi3Instance,
    function: &'static str,
    allowed: StateMask,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    type_name: &str,
) -> Fmi3Status {
    unsafe {
        with_instance(c, function, allowed, |inst| match slice(vr, nvr) {
            Some(vrs) => inst.refuse_type(function, vrs, type_name),
            None => null_array(inst, function, "valueReferences", nvr),
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetBinary(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *mut usize,
    _values: *mut *const Fmi3Byte,
    _n_values: usize,
) -> Fmi3Status {
    unsafe { refuse_vrs(c, "fmi3GetBinary", state::GET_VALUES, vr, nvr, "Binary") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetBinary(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    _value_sizes: *const usize,
    _values: *const *const Fmi3Byte,
    _n_values: usize,
) -> Fmi3Status {
    unsafe { refuse_vrs(c, "fmi3SetBinary", state::SET_VALUES, vr, nvr, "Binary") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetClock(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    _values: *mut Fmi3Boolean,
) -> Fmi3Status {
    unsafe { refuse_vrs(c, "fmi3GetClock", state::GET_VALUES, vr, nvr, "Clock") }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetClock(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    _values: *const Fmi3Boolean,
) -> Fmi3Status {
    unsafe { refuse_vrs(c, "fmi3SetClock", state::SET_VALUES, vr, nvr, "Clock") }
}

/// Clock intervals and shifts: there are no clocks.
macro_rules! clock_function {
    ($name:ident, ($($arg:ident : $ty:ty),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: Fmi3Instance,
            vr: *const Fmi3ValueReference,
            nvr: usize,
            $($arg: $ty),*
        ) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe { refuse_vrs(c, stringify!($name), state::NEVER_OFFERED, vr, nvr, "Clock") }
        }
    };
}

clock_function!(fmi3GetIntervalDecimal, (intervals: *mut f64, qualifiers: *mut i32));
clock_function!(
    fmi3GetIntervalFraction,
    (counters: *mut u64, resolutions: *mut u64, qualifiers: *mut i32)
);
clock_function!(fmi3GetShiftDecimal, (shifts: *mut f64));
clock_function!(fmi3GetShiftFraction, (counters: *mut u64, resolutions: *mut u64));
clock_function!(fmi3SetIntervalDecimal, (intervals: *const f64));
clock_function!(
    fmi3SetIntervalFraction,
    (counters: *const u64, resolutions: *const u64)
);
clock_function!(fmi3SetShiftDecimal, (shifts: *const f64));
clock_function!(fmi3SetShiftFraction, (counters: *const u64, resolutions: *const u64));

/// Functions this FMU exports but does not offer, refused with a reason.
macro_rules! not_offered {
    ($name:ident, $reason:expr, ($($arg:ident : $ty:ty),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: Fmi3Instance, $($arg: $ty),*) -> Fmi3Status {
            $(let _ = $arg;)*
            unsafe {
                with_instance(c, stringify!($name), state::NEVER_OFFERED, |inst| {
                    inst.unsupported(stringify!($name), $reason)
                })
            }
        }
    };
}

const DEPENDENCIES_IN_XML: &str =
    "not provided; the ModelStructure of modelDescription.xml lists every dependency";

not_offered!(
    fmi3GetNumberOfVariableDependencies,
    DEPENDENCIES_IN_XML,
    (value_reference: Fmi3ValueReference, n_dependencies: *mut usize)
);
not_offered!(
    fmi3GetVariableDependencies,
    DEPENDENCIES_IN_XML,
    (
        dependent: Fmi3ValueReference,
        element_indices_of_dependent: *mut usize,
        independents: *mut Fmi3ValueReference,
        element_indices_of_independents: *mut usize,
        dependency_kinds: *mut i32,
        n_dependencies: usize
    )
);
not_offered!(
    fmi3EnterConfigurationMode,
    "this FMU has no structural parameters to configure",
    ()
);
not_offered!(
    fmi3ExitConfigurationMode,
    "this FMU has no structural parameters to configure",
    ()
);
not_offered!(
    fmi3EvaluateDiscreteStates,
    "this FMU has no discrete states (providesEvaluateDiscreteStates=\"false\")",
    ()
);
not_offered!(
    fmi3EnterStepMode,
    "Co-Simulation here has no event mode: fmi3ExitInitializationMode enters step mode",
    ()
);
not_offered!(
    fmi3ActivateModelPartition,
    "Scheduled Execution is not offered",
    (clock_reference: Fmi3ValueReference, activation_time: Fmi3Float64)
);

// ----------------------------------------------------------------------------
// FMU state and derivatives of the unknowns
// ----------------------------------------------------------------------------

const STATE_NAMES: fmu_state::Names = fmu_state::Names {
    get: "fmi3GetFMUState",
    set: "fmi3SetFMUState",
    free: "fmi3FreeFMUState",
    size: "fmi3SerializedFMUStateSize",
    serialize: "fmi3SerializeFMUState",
    deserialize: "fmi3DeserializeFMUState",
};

#[no_mangle]
pub unsafe extern "C" fn fmi3GetFMUState(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status {
    unsafe { fmu_state::get(c, &STATE_NAMES, state::FMU_STATE, s) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetFMUState(c: Fmi3Instance, s: Fmi3FmuState) -> Fmi3Status {
    unsafe { fmu_state::set(c, &STATE_NAMES, state::FMU_STATE, s) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeFMUState(c: Fmi3Instance, s: *mut Fmi3FmuState) -> Fmi3Status {
    unsafe { fmu_state::free(c, &STATE_NAMES, state::FMU_STATE, s) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
    c: Fmi3Instance,
    s: Fmi3FmuState,
    size: *mut usize,
) -> Fmi3Status {
    unsafe { fmu_state::size(c, &STATE_NAMES, state::FMU_STATE, s, size) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SerializeFMUState(
    c: Fmi3Instance,
    s: Fmi3FmuState,
    bytes: *mut Fmi3Byte,
    size: usize,
) -> Fmi3Status {
    unsafe { fmu_state::serialize(c, &STATE_NAMES, state::FMU_STATE, s, bytes, size) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DeserializeFMUState(
    c: Fmi3Instance,
    bytes: *const Fmi3Byte,
    size: usize,
    s: *mut Fmi3FmuState,
) -> Fmi3Status {
    unsafe { fmu_state::deserialize(c, &STATE_NAMES, state::FMU_STATE, bytes, size, s) }
}

/// The arrays of a directional or adjoint derivative, with their sizes checked:
/// `n_seed` and `n_sensitivity` must be `seed_of` and `sensitivity_of`.
type DerivativeArrays<'a> = (&'a [u32], &'a [u32], &'a [f64], &'a mut [f64]);

unsafe fn derivative_arrays<'a>(
    inst: &mut Instance,
    function: &str,
    (unknowns, n_unknowns): (*const Fmi3ValueReference, usize),
    (knowns, n_knowns): (*const Fmi3ValueReference, usize),
    (seed, n_seed, seed_of): (*const Fmi3Float64, usize, usize),
    (sensitivity, n_sensitivity, sensitivity_of): (*mut Fmi3Float64, usize, usize),
) -> Result<DerivativeArrays<'a>, Status> {
    if n_seed != seed_of || n_sensitivity != sensitivity_of {
        return Err(inst.fail(format!(
            "{function}: nSeed = {n_seed} and nSensitivity = {n_sensitivity}, but {seed_of} and \
             {sensitivity_of} are needed for nUnknowns = {n_unknowns}, nKnowns = {n_knowns}"
        )));
    }
    unsafe {
        match (
            slice(unknowns, n_unknowns),
            slice(knowns, n_knowns),
            slice(seed, n_seed),
            slice_mut(sensitivity, n_sensitivity),
        ) {
            (Some(u), Some(k), Some(s), Some(out)) => Ok((u, k, s, out)),
            _ => Err(inst.fail(format!(
                "{function}: unknowns, knowns, seed or sensitivity is NULL while nUnknowns = {n_unknowns}, nKnowns = {n_knowns}"
            ))),
        }
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    unsafe {
        with_instance(
            c,
            F,
            state::DERIVATIVES_OF_UNKNOWNS,
            |inst| match derivative_arrays(
                inst,
                F,
                (unknowns, n_unknowns),
                (knowns, n_knowns),
                (seed, n_seed, n_knowns),
                (sensitivity, n_sensitivity, n_unknowns),
            ) {
                Ok((u, k, s, out)) => inst.get_directional_derivative(u, k, s, out),
                Err(status) => status,
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetAdjointDerivative(
    c: Fmi3Instance,
    unknowns: *const Fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const Fmi3ValueReference,
    n_knowns: usize,
    seed: *const Fmi3Float64,
    n_seed: usize,
    sensitivity: *mut Fmi3Float64,
    n_sensitivity: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetAdjointDerivative";
    unsafe {
        with_instance(
            c,
            F,
            state::DERIVATIVES_OF_UNKNOWNS,
            |inst| match derivative_arrays(
                inst,
                F,
                (unknowns, n_unknowns),
                (knowns, n_knowns),
                (seed, n_seed, n_unknowns),
                (sensitivity, n_sensitivity, n_knowns),
            ) {
                Ok((u, k, s, out)) => inst.get_adjoint_derivative(u, k, s, out),
                Err(status) => status,
            },
        )
    }
}

// ----------------------------------------------------------------------------
// Model Exchange
// ----------------------------------------------------------------------------

/// Write `value` through an output pointer the importer passed, or name it if NULL.
unsafe fn put<T>(inst: &mut Instance, function: &str, name: &str, slot: *mut T, value: T) -> bool {
    if slot.is_null() || !slot.is_aligned() {
        inst.fail(format!("{function}: {name} is NULL"));
        return false;
    }
    // SAFETY: checked non-NULL and aligned; the importer owns the slot.
    unsafe { *slot = value };
    true
}

#[no_mangle]
pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
    c: Fmi3Instance,
    discrete_states_need_update: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    nominals_changed: *mut Fmi3Boolean,
    values_changed: *mut Fmi3Boolean,
    next_event_time_defined: *mut Fmi3Boolean,
    next_event_time: *mut Fmi3Float64,
) -> Fmi3Status {
    const F: &str = "fmi3UpdateDiscreteStates";
    unsafe {
        with_instance(c, F, state::UPDATE_DISCRETE_STATES, |inst| {
            // No discrete states, no time or state events: the event iteration ends
            // at once and nothing changed.
            let written = put(
                inst,
                F,
                "discreteStatesNeedUpdate",
                discrete_states_need_update,
                FMI3_FALSE,
            ) && put(
                inst,
                F,
                "terminateSimulation",
                terminate_simulation,
                FMI3_FALSE,
            ) && put(
                inst,
                F,
                "nominalsOfContinuousStatesChanged",
                nominals_changed,
                FMI3_FALSE,
            ) && put(
                inst,
                F,
                "valuesOfContinuousStatesChanged",
                values_changed,
                FMI3_FALSE,
            ) && put(
                inst,
                F,
                "nextEventTimeDefined",
                next_event_time_defined,
                FMI3_FALSE,
            ) && put(inst, F, "nextEventTime", next_event_time, 0.0);
            if written {
                Status::Ok
            } else {
                Status::Error
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
    c: Fmi3Instance,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    enter_event_mode: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
) -> Fmi3Status {
    const F: &str = "fmi3CompletedIntegratorStep";
    unsafe {
        with_instance(c, F, state::COMPLETED_INTEGRATOR_STEP, |inst| {
            if put(inst, F, "enterEventMode", enter_event_mode, FMI3_FALSE)
                && put(
                    inst,
                    F,
                    "terminateSimulation",
                    terminate_simulation,
                    FMI3_FALSE,
                )
            {
                inst.completed_integrator_step()
            } else {
                Status::Error
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetTime(c: Fmi3Instance, time: Fmi3Float64) -> Fmi3Status {
    unsafe {
        with_instance(c, "fmi3SetTime", state::SET_TIME, |inst| {
            inst.set_time(time)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetContinuousStates(
    c: Fmi3Instance,
    x: *const Fmi3Float64,
    nx: usize,
) -> Fmi3Status {
    const F: &str = "fmi3SetContinuousStates";
    unsafe {
        with_instance(c, F, state::SET_CONTINUOUS_STATES, |inst| {
            match slice(x, nx) {
                Some(x) => inst.set_continuous_states(x),
                None => inst.fail(format!(
                    "{F}: continuousStates is NULL while nContinuousStates = {nx}"
                )),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
    c: Fmi3Instance,
    derivatives: *mut Fmi3Float64,
    nx: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetContinuousStateDerivatives";
    unsafe {
        state_array(
            c,
            F,
            state::GET_DERIVATIVES,
            derivatives,
            nx,
            |inst, out| inst.get_state_values(F, true, out),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetContinuousStates(
    c: Fmi3Instance,
    x: *mut Fmi3Float64,
    nx: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetContinuousStates";
    unsafe {
        state_array(c, F, state::GET_STATES, x, nx, |inst, out| {
            inst.get_state_values(F, false, out)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetEventIndicators(
    c: Fmi3Instance,
    indicators: *mut Fmi3Float64,
    ni: usize,
) -> Fmi3Status {
    unsafe {
        state_array(
            c,
            "fmi3GetEventIndicators",
            state::GET_STATES,
            indicators,
            ni,
            |inst, out| inst.get_event_indicators(out.len()),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
    c: Fmi3Instance,
    nominals: *mut Fmi3Float64,
    nx: usize,
) -> Fmi3Status {
    unsafe {
        state_array(
            c,
            "fmi3GetNominalsOfContinuousStates",
            state::GET_NOMINALS,
            nominals,
            nx,
            |inst, out| inst.get_nominals(out),
        )
    }
}

unsafe fn put_count(
    c: Fmi3Instance,
    function: &'static str,
    out: *mut usize,
    count: impl FnOnce(&Instance) -> usize,
) -> Fmi3Status {
    unsafe {
        with_instance(c, function, state::INQUIRY, |inst| {
            let n = count(inst);
            if put(inst, function, "the count", out, n) {
                Status::Ok
            } else {
                Status::Error
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
    c: Fmi3Instance,
    n: *mut usize,
) -> Fmi3Status {
    unsafe {
        put_count(c, "fmi3GetNumberOfContinuousStates", n, |inst| {
            inst.continuous_state_count()
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
    c: Fmi3Instance,
    n: *mut usize,
) -> Fmi3Status {
    // Linear plants have no event indicators.
    unsafe { put_count(c, "fmi3GetNumberOfEventIndicators", n, |_| 0) }
}

// ----------------------------------------------------------------------------
// Co-Simulation
// ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi3GetOutputDerivatives(
    c: Fmi3Instance,
    vr: *const Fmi3ValueReference,
    nvr: usize,
    orders: *const Fmi3Int32,
    values: *mut Fmi3Float64,
    n_values: usize,
) -> Fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    unsafe {
        with_instance(c, F, state::GET_OUTPUT_DERIVATIVES, |inst| {
            let (vrs, out) = match value_arrays(inst, F, vr, nvr, values, n_values) {
                Ok(arrays) => arrays,
                Err(status) => return status,
            };
            match slice(orders, nvr) {
                Some(orders) => inst.get_output_derivatives(F, vrs, orders, out),
                None => null_array(inst, F, "orders", nvr),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: Fmi3Instance,
    current_communication_point: Fmi3Float64,
    communication_step_size: Fmi3Float64,
    _no_set_fmu_state_prior_to_current_point: Fmi3Boolean,
    event_handling_needed: *mut Fmi3Boolean,
    terminate_simulation: *mut Fmi3Boolean,
    early_return: *mut Fmi3Boolean,
    last_successful_time: *mut Fmi3Float64,
) -> Fmi3Status {
    const F: &str = "fmi3DoStep";
    unsafe {
        with_instance(c, F, state::DO_STEP, |inst| {
            let outputs = [event_handling_needed, terminate_simulation, early_return];
            if outputs.iter().any(|p| p.is_null()) || last_successful_time.is_null() {
                return inst.fail(format!(
                    "{F}: eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is NULL"
                ));
            }
            let status = inst.do_step(current_communication_point, communication_step_size);
            // The step completes or fails as a whole: never early, never an event.
            for p in outputs {
                *p = FMI3_FALSE;
            }
            *last_successful_time = inst.last_successful_time();
            status
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::quarter_car::{vr, ENTRY};
    use crate::runtime::state::InstanceState;
    use std::ffi::CString;

    fn instantiate() -> Fmi3Instance {
        let token = CString::new(ENTRY.guid()).unwrap_or_default();
        // SAFETY: valid strings; no logger, no intermediate variables.
        unsafe {
            fmi3InstantiateCoSimulation(
                c"test".as_ptr(),
                token.as_ptr(),
                ptr::null(),
                FMI3_FALSE,
                FMI3_FALSE,
                FMI3_FALSE,
                FMI3_FALSE,
                ptr::null(),
                0,
                ptr::null_mut(),
                None,
                ptr::null(),
            )
        }
    }

    #[test]
    fn time_is_read_but_never_set() {
        let c = instantiate();
        assert!(!c.is_null());
        // SAFETY: c is a live instance until fmi3FreeInstance below.
        unsafe {
            let time_vr = ENTRY.spec.time_value_reference();
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.25, 0, 0.0), 0);
            assert_eq!(fmi3ExitInitializationMode(c), 0);
            let vrs = [time_vr, vr::zs as u32];
            let mut out = [f64::NAN; 2];
            assert_eq!(fmi3GetFloat64(c, vrs.as_ptr(), 2, out.as_mut_ptr(), 2), 0);
            assert_eq!(out[0], 0.25);
            assert!(out[1].is_finite());
            let (mut event, mut terminate, mut early, mut last) = (1, 1, 1, 0.0);
            let status = fmi3DoStep(
                c,
                0.25,
                0.5,
                0,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            );
            assert_eq!((status, event, terminate, early, last), (0, 0, 0, 0, 0.75));
            assert_eq!(fmi3GetFloat64(c, vrs.as_ptr(), 1, out.as_mut_ptr(), 1), 0);
            assert_eq!(out[0], 0.75);
            assert_eq!(
                fmi3SetFloat64(c, vrs.as_ptr(), 1, [1.0].as_ptr(), 1),
                Status::Error.to_c()
            );
            assert_eq!(
                crate::abi::ffi::instance(c).map(|i| i.state()),
                Some(InstanceState::Error)
            );
            fmi3FreeInstance(c);
        }
    }

    #[test]
    fn n_values_must_match_the_value_references() {
        let c = instantiate();
        // SAFETY: as above.
        unsafe {
            assert_eq!(fmi3EnterInitializationMode(c, 0, 0.0, 0.0, 0, 0.0), 0);
            let vrs = [vr::zs as u32];
            let mut out = [0.0; 2];
            assert_eq!(
                fmi3GetFloat64(c, vrs.as_ptr(), 1, out.as_mut_ptr(), 2),
                Status::Error.to_c()
            );
            fmi3FreeInstance(c);
        }
    }
}
