//! The exported FMI 2.0 functions. Each one turns its C arguments into Rust values,
//! runs under `catch_unwind` (a panic becomes fmi2Fatal, never an unwind into C), and
//! checks the instance's state against its mask before doing anything.

#![allow(non_snake_case)]
#![allow(clippy::missing_safety_doc)]

use super::logger::Logger;
use super::types::*;
use crate::abi::ffi::{
    c_string, fmu_state, free_instance, model_for_token, null_array, offered, set_debug_logging,
    slice, slice_mut, state_array, with_instance,
};
use crate::fmu::logging::Category;
use crate::fmu::VarType;
use crate::runtime::instance::{Instance, Interface};
use crate::runtime::state::StateMask;
use crate::runtime::{Abi, LogSink};
use std::ffi::c_char;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::ptr;

// ----------------------------------------------------------------------------
// Inquiry and logging
// ----------------------------------------------------------------------------

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: Fmi2Component,
    logging_on: Fmi2Boolean,
    n_categories: usize,
    categories: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    unsafe {
        with_instance(c, F, StateMask::SET_DEBUG_LOGGING, |inst| {
            set_debug_logging(inst, F, logging_on != FMI2_FALSE, categories, n_categories)
        })
    }
}

// ----------------------------------------------------------------------------
// Creation and destruction
// ----------------------------------------------------------------------------

/// Log through the importer's logger before an instance exists.
fn log_instantiation_error(callbacks: Option<&CallbackFunctions>, name: &str, message: &str) {
    Logger::new(callbacks, name).emit(Status::Error, Category::Error, message);
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    instance_name: Fmi2String,
    fmu_type: Fmi2Type,
    fmu_guid: Fmi2String,
    _fmu_resource_location: Fmi2String,
    functions: *const CallbackFunctions,
    _visible: Fmi2Boolean,
    logging_on: Fmi2Boolean,
) -> Fmi2Component {
    let outcome = catch_unwind(AssertUnwindSafe(|| unsafe {
        // SAFETY: a non-NULL callbacks pointer points to the importer's struct, which
        // is valid during this call; copy what we keep.
        let callbacks = if functions.is_null() || !functions.is_aligned() {
            None
        } else {
            Some(*functions)
        };
        let logger = callbacks.as_ref();
        let Some(name) = c_string(instance_name) else {
            log_instantiation_error(logger, "", "fmi2Instantiate: instanceName is NULL");
            return ptr::null_mut();
        };
        let interface = match fmu_type {
            FMI2_CO_SIMULATION => Interface::CoSimulation,
            FMI2_MODEL_EXCHANGE => Interface::ModelExchange,
            other => {
                let message = format!(
                    "fmi2Instantiate: fmuType {other} is neither fmi2ModelExchange nor fmi2CoSimulation"
                );
                log_instantiation_error(logger, &name, &message);
                return ptr::null_mut();
            }
        };
        let Some(guid) = c_string(fmu_guid) else {
            log_instantiation_error(logger, &name, "fmi2Instantiate: fmuGUID is NULL");
            return ptr::null_mut();
        };
        let entry = match model_for_token("fmi2Instantiate: GUID", &guid)
            .and_then(|entry| offered(entry, interface, "fmi2Instantiate").map(|_| entry))
        {
            Ok(entry) => entry,
            Err(message) => {
                log_instantiation_error(logger, &name, &message);
                return ptr::null_mut();
            }
        };
        let inst = Box::new(Instance::new(
            entry,
            Abi::Fmi2,
            interface,
            Box::new(Logger::new(logger, &name)),
            logging_on != FMI2_FALSE,
        ));
        Box::into_raw(inst).cast()
    }));
    outcome.unwrap_or(ptr::null_mut())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: Fmi2Component) {
    unsafe { free_instance(c, "fmi2FreeInstance") }
}

// ----------------------------------------------------------------------------
// Initialization, termination, reset
// ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: Fmi2Component,
    _tolerance_defined: Fmi2Boolean,
    _tolerance: Fmi2Real,
    start_time: Fmi2Real,
    stop_time_defined: Fmi2Boolean,
    stop_time: Fmi2Real,
) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2SetupExperiment",
            StateMask::SETUP_EXPERIMENT,
            |inst| {
                let stop = (stop_time_defined != FMI2_FALSE).then_some(stop_time);
                inst.setup_experiment("fmi2SetupExperiment", start_time, stop)
            },
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2EnterInitializationMode",
            StateMask::ENTER_INITIALIZATION_MODE,
            Instance::enter_initialization_mode,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2ExitInitializationMode",
            StateMask::EXIT_INITIALIZATION_MODE,
            Instance::exit_initialization_mode,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2Terminate",
            StateMask::TERMINATE,
            Instance::terminate,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(c, "fmi2Reset", StateMask::RESET, |inst| {
            inst.reset();
            Status::Ok
        })
    }
}

// ----------------------------------------------------------------------------
// Getting and setting values
// ----------------------------------------------------------------------------

unsafe fn get_values<T>(
    c: Fmi2Component,
    function: &'static str,
    expected: VarType,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut T,
    convert: impl Fn(f64) -> T,
) -> Fmi2Status {
    unsafe {
        with_instance(c, function, StateMask::GET_VALUES, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_array(inst, function, "vr", nvr);
            };
            let Some(out) = slice_mut(value, nvr) else {
                return null_array(inst, function, "value", nvr);
            };
            inst.get(function, expected, vrs, out, convert)
        })
    }
}

unsafe fn set_values<T: Copy>(
    c: Fmi2Component,
    function: &'static str,
    expected: VarType,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const T,
    convert: impl Fn(T) -> f64,
) -> Fmi2Status {
    unsafe {
        with_instance(c, function, StateMask::SET_VALUES, |inst| {
            let Some(vrs) = slice(vr, nvr) else {
                return null_array(inst, function, "vr", nvr);
            };
            let Some(input) = slice(value, nvr) else {
                return null_array(inst, function, "value", nvr);
            };
            inst.set(function, expected, vrs, input, convert)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe { get_values(c, "fmi2GetReal", VarType::Real, vr, nvr, value, |v| v) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        get_values(c, "fmi2GetInteger", VarType::Integer, vr, nvr, value, |v| {
            v as Fmi2Integer
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        get_values(c, "fmi2GetBoolean", VarType::Boolean, vr, nvr, value, |v| {
            if v != 0.0 {
                FMI2_TRUE
            } else {
                FMI2_FALSE
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *mut Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2GetString";
    unsafe {
        with_instance(c, F, StateMask::GET_VALUES, |inst| {
            let (Some(vrs), Some(_)) = (slice(vr, nvr), slice_mut(value, nvr)) else {
                return null_array(inst, F, "vr or value", nvr);
            };
            match vrs.first() {
                None => Status::Ok,
                Some(vr) => inst.fail(format!(
                    "{F}: value reference {vr} is not a String variable (this model has none)"
                )),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Real,
) -> Fmi2Status {
    unsafe { set_values(c, "fmi2SetReal", VarType::Real, vr, nvr, value, |v| v) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Integer,
) -> Fmi2Status {
    unsafe {
        set_values(c, "fmi2SetInteger", VarType::Integer, vr, nvr, value, |v| {
            f64::from(v)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        set_values(c, "fmi2SetBoolean", VarType::Boolean, vr, nvr, value, |v| {
            if v != FMI2_FALSE {
                1.0
            } else {
                0.0
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    value: *const Fmi2String,
) -> Fmi2Status {
    const F: &str = "fmi2SetString";
    unsafe {
        with_instance(c, F, StateMask::SET_VALUES, |inst| {
            let (Some(vrs), Some(_)) = (slice(vr, nvr), slice(value, nvr)) else {
                return null_array(inst, F, "vr or value", nvr);
            };
            match vrs.first() {
                None => Status::Ok,
                Some(vr) => inst.fail(format!(
                    "{F}: value reference {vr} is not a String variable (this model has none)"
                )),
            }
        })
    }
}

// ----------------------------------------------------------------------------
// FMU state, and directional derivatives (not offered)
// ----------------------------------------------------------------------------

macro_rules! not_offered {
    ($name:ident, $mask:expr, $reason:expr, ($($arg:ident : $ty:ty),*)) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: Fmi2Component, $($arg: $ty),*) -> Fmi2Status {
            $(let _ = $arg;)*
            unsafe {
                with_instance(c, stringify!($name), $mask, |inst| {
                    inst.unsupported(stringify!($name), $reason)
                })
            }
        }
    };
}

const STATE_NAMES: fmu_state::Names = fmu_state::Names {
    get: "fmi2GetFMUstate",
    set: "fmi2SetFMUstate",
    free: "fmi2FreeFMUstate",
    size: "fmi2SerializedFMUstateSize",
    serialize: "fmi2SerializeFMUstate",
    deserialize: "fmi2DeSerializeFMUstate",
};

#[no_mangle]
pub unsafe extern "C" fn fmi2GetFMUstate(c: Fmi2Component, state: *mut Fmi2FmuState) -> Fmi2Status {
    unsafe { fmu_state::get(c, &STATE_NAMES, StateMask::FMU_STATE, state) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetFMUstate(c: Fmi2Component, state: Fmi2FmuState) -> Fmi2Status {
    unsafe { fmu_state::set(c, &STATE_NAMES, StateMask::FMU_STATE, state) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeFMUstate(
    c: Fmi2Component,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe { fmu_state::free(c, &STATE_NAMES, StateMask::FMU_STATE, state) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
    c: Fmi2Component,
    state: Fmi2FmuState,
    size: *mut usize,
) -> Fmi2Status {
    unsafe { fmu_state::size(c, &STATE_NAMES, StateMask::FMU_STATE, state, size) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SerializeFMUstate(
    c: Fmi2Component,
    state: Fmi2FmuState,
    bytes: *mut Fmi2Byte,
    size: usize,
) -> Fmi2Status {
    unsafe {
        fmu_state::serialize(
            c,
            &STATE_NAMES,
            StateMask::FMU_STATE,
            state,
            bytes.cast(),
            size,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
    c: Fmi2Component,
    bytes: *const Fmi2Byte,
    size: usize,
    state: *mut Fmi2FmuState,
) -> Fmi2Status {
    unsafe {
        fmu_state::deserialize(
            c,
            &STATE_NAMES,
            StateMask::FMU_STATE,
            bytes.cast(),
            size,
            state,
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: Fmi2Component,
    unknown: *const Fmi2ValueReference,
    n_unknown: usize,
    known: *const Fmi2ValueReference,
    n_known: usize,
    dv_known: *const Fmi2Real,
    dv_unknown: *mut Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    unsafe {
        with_instance(c, F, StateMask::GET_DIRECTIONAL_DERIVATIVE, |inst| {
            match (
                slice(unknown, n_unknown),
                slice(known, n_known),
                slice(dv_known, n_known),
                slice_mut(dv_unknown, n_unknown),
            ) {
                (Some(unknowns), Some(knowns), Some(seed), Some(out)) => {
                    inst.get_directional_derivative(unknowns, knowns, seed, out)
                }
                _ => inst.fail(format!(
                    "{F}: vUnknown_ref, vKnown_ref, dvKnown or dvUnknown is NULL while nUnknown = {n_unknown}, nKnown = {n_known}"
                )),
            }
        })
    }
}

// ----------------------------------------------------------------------------
// Model Exchange
// ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterEventMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2EnterEventMode",
            StateMask::ENTER_EVENT_MODE,
            |inst| inst.enter_event_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2NewDiscreteStates(
    c: Fmi2Component,
    info: *mut EventInfo,
) -> Fmi2Status {
    const F: &str = "fmi2NewDiscreteStates";
    unsafe {
        with_instance(c, F, StateMask::NEW_DISCRETE_STATES, |inst| {
            if info.is_null() || !info.is_aligned() {
                return inst.fail(format!("{F}: fmi2EventInfo is NULL"));
            }
            // No discrete states, no time or state events: the event iteration ends
            // at once and nothing changed.
            *info = EventInfo {
                new_discrete_states_needed: FMI2_FALSE,
                terminate_simulation: FMI2_FALSE,
                nominals_of_continuous_states_changed: FMI2_FALSE,
                values_of_continuous_states_changed: FMI2_FALSE,
                next_event_time_defined: FMI2_FALSE,
                next_event_time: 0.0,
            };
            Status::Ok
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: Fmi2Component) -> Fmi2Status {
    unsafe {
        with_instance(
            c,
            "fmi2EnterContinuousTimeMode",
            StateMask::ENTER_CONTINUOUS_TIME_MODE,
            |inst| inst.enter_continuous_time_mode(),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
    c: Fmi2Component,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
    enter_event_mode: *mut Fmi2Boolean,
    terminate_simulation: *mut Fmi2Boolean,
) -> Fmi2Status {
    const F: &str = "fmi2CompletedIntegratorStep";
    unsafe {
        with_instance(c, F, StateMask::COMPLETED_INTEGRATOR_STEP, |inst| {
            let (Some(enter), Some(terminate)) = (
                slice_mut(enter_event_mode, 1),
                slice_mut(terminate_simulation, 1),
            ) else {
                return inst.fail(format!(
                    "{F}: enterEventMode or terminateSimulation is NULL"
                ));
            };
            enter[0] = FMI2_FALSE;
            terminate[0] = FMI2_FALSE;
            inst.completed_integrator_step()
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetTime(c: Fmi2Component, time: Fmi2Real) -> Fmi2Status {
    unsafe {
        with_instance(c, "fmi2SetTime", StateMask::SET_TIME, |inst| {
            inst.set_time(time)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetContinuousStates(
    c: Fmi2Component,
    x: *const Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2SetContinuousStates";
    unsafe {
        with_instance(c, F, StateMask::SET_CONTINUOUS_STATES, |inst| {
            match slice(x, nx) {
                Some(x) => inst.set_continuous_states(x),
                None => inst.fail(format!("{F}: x is NULL while nx = {nx}")),
            }
        })
    }
}

/// The body of the four exports that fill a state-sized array.
#[no_mangle]
pub unsafe extern "C" fn fmi2GetDerivatives(
    c: Fmi2Component,
    derivatives: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetDerivatives";
    unsafe {
        state_array(
            c,
            F,
            StateMask::GET_DERIVATIVES,
            derivatives,
            nx,
            |inst, out| inst.get_state_values(F, true, out),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetEventIndicators(
    c: Fmi2Component,
    indicators: *mut Fmi2Real,
    ni: usize,
) -> Fmi2Status {
    unsafe {
        state_array(
            c,
            "fmi2GetEventIndicators",
            StateMask::GET_STATES,
            indicators,
            ni,
            |inst, out| inst.get_event_indicators(out.len()),
        )
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetContinuousStates(
    c: Fmi2Component,
    x: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    const F: &str = "fmi2GetContinuousStates";
    unsafe {
        state_array(c, F, StateMask::GET_STATES, x, nx, |inst, out| {
            inst.get_state_values(F, false, out)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
    c: Fmi2Component,
    x_nominal: *mut Fmi2Real,
    nx: usize,
) -> Fmi2Status {
    unsafe {
        state_array(
            c,
            "fmi2GetNominalsOfContinuousStates",
            StateMask::GET_NOMINALS,
            x_nominal,
            nx,
            |inst, out| inst.get_nominals(out),
        )
    }
}

// ----------------------------------------------------------------------------
// Co-Simulation
// ----------------------------------------------------------------------------

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *const Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    unsafe {
        with_instance(c, F, StateMask::SET_REAL_INPUT_DERIVATIVES, |inst| {
            match (slice(vr, nvr), slice(order, nvr), slice(value, nvr)) {
                (Some(vrs), Some(orders), Some(values)) => {
                    inst.set_real_input_derivatives(vrs, orders, values)
                }
                _ => null_array(inst, F, "vr, order or value", nvr),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: Fmi2Component,
    vr: *const Fmi2ValueReference,
    nvr: usize,
    order: *const Fmi2Integer,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    unsafe {
        with_instance(c, F, StateMask::GET_REAL_OUTPUT_DERIVATIVES, |inst| match (
            slice(vr, nvr),
            slice(order, nvr),
            slice_mut(value, nvr),
        ) {
            (Some(vrs), Some(orders), Some(out)) => {
                inst.get_output_derivatives(F, vrs, orders, out)
            }
            _ => null_array(inst, F, "vr, order or value", nvr),
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: Fmi2Component,
    current_communication_point: Fmi2Real,
    communication_step_size: Fmi2Real,
    _no_set_fmu_state_prior_to_current_point: Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        with_instance(c, "fmi2DoStep", StateMask::DO_STEP, |inst| {
            inst.do_step(current_communication_point, communication_step_size)
        })
    }
}

not_offered!(
    fmi2CancelStep,
    StateMask::NEVER_OFFERED,
    "fmi2DoStep is synchronous: there is never a step in progress to cancel",
    ()
);

unsafe fn get_status<T>(
    c: Fmi2Component,
    function: &'static str,
    kind: Fmi2StatusKind,
    value: *mut T,
    answer: impl FnOnce(&Instance, Fmi2StatusKind) -> Option<T>,
) -> Fmi2Status {
    unsafe {
        with_instance(c, function, StateMask::GET_STATUS, |inst| {
            if value.is_null() || !value.is_aligned() {
                return inst.fail(format!("{function}: value is NULL"));
            }
            match answer(inst, kind) {
                Some(v) => {
                    // SAFETY: checked non-NULL and aligned; the importer owns the slot.
                    *value = v;
                    Status::Ok
                }
                None => inst.status_not_available(function, kind),
            }
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Status,
) -> Fmi2Status {
    unsafe { get_status(c, "fmi2GetStatus", kind, value, |_, _| None) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Real,
) -> Fmi2Status {
    unsafe {
        get_status(c, "fmi2GetRealStatus", kind, value, |inst, kind| {
            (kind == FMI2_LAST_SUCCESSFUL_TIME).then(|| inst.last_successful_time())
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Integer,
) -> Fmi2Status {
    unsafe { get_status(c, "fmi2GetIntegerStatus", kind, value, |_, _| None) }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2Boolean,
) -> Fmi2Status {
    unsafe {
        // The slave never asks to end the simulation early.
        get_status(c, "fmi2GetBooleanStatus", kind, value, |_, kind| {
            (kind == FMI2_TERMINATED).then_some(FMI2_FALSE)
        })
    }
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: Fmi2Component,
    kind: Fmi2StatusKind,
    value: *mut Fmi2String,
) -> Fmi2Status {
    unsafe { get_status(c, "fmi2GetStringStatus", kind, value, |_, _| None) }
}

/// Silence "unused" for status kinds named only for documentation.
const _: [Fmi2StatusKind; 2] = [FMI2_DO_STEP_STATUS, FMI2_PENDING_STATUS];

#[cfg(test)]
mod tests {
    use super::*;
    use crate::abi::ffi::instance;
    use crate::models::quarter_car::ENTRY;
    use crate::runtime::state::InstanceState;
    use std::ffi::CString;

    fn instantiate() -> Fmi2Component {
        let guid = CString::new(ENTRY.guid()).unwrap_or_default();
        // SAFETY: valid strings; NULL callbacks and resource location are tolerated.
        unsafe {
            fmi2Instantiate(
                c"test".as_ptr(),
                FMI2_CO_SIMULATION,
                guid.as_ptr(),
                ptr::null(),
                ptr::null(),
                FMI2_FALSE,
                FMI2_FALSE,
            )
        }
    }

    #[test]
    fn a_panic_inside_an_export_becomes_fmi2_fatal() {
        let c = instantiate();
        assert!(!c.is_null());
        // SAFETY: c is a live instance until fmi2FreeInstance below.
        unsafe {
            let status = with_instance(c, "test", StateMask::SETUP_EXPERIMENT, |_| {
                panic!("deliberate panic for the test")
            });
            assert_eq!(status, Status::Fatal.to_c());
            assert_eq!(instance(c).map(|i| i.state()), Some(InstanceState::Fatal));
            assert_eq!(
                fmi2SetupExperiment(c, 0, 0.0, 0.0, 0, 0.0),
                Status::Error.to_c()
            );
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn null_handles_are_refused() {
        // SAFETY: NULL is a valid (refused) argument everywhere.
        unsafe {
            assert_eq!(
                fmi2DoStep(ptr::null_mut(), 0.0, 1.0, 0),
                Status::Error.to_c()
            );
            assert_eq!(fmi2Terminate(ptr::null_mut()), Status::Error.to_c());
            fmi2FreeInstance(ptr::null_mut());
        }
    }
}
