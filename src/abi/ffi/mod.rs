//! What both C layers (`fmi2`, `fmi3`) need at the boundary: the instance behind a
//! handle, the guard that runs every export under `catch_unwind`, C arrays and strings
//! as slices, the model an instantiation token names, and the FMU-state functions,
//! whose bodies the two standards share.
//!
//! Safety, for every `unsafe fn` here: the pointers are the importer's, passed on
//! unchanged by an export; the contract is the FMI standard's for that export.

#![allow(clippy::missing_safety_doc)]

pub mod fmu_state;

use crate::models::{ModelEntry, MODELS};
use crate::runtime::instance::Interface;
use crate::runtime::instance::{Instance, INSTANCE_MAGIC};
use crate::runtime::state::{mask, InstanceState, StateMask};
use crate::runtime::Status;
use std::ffi::{c_char, c_int, c_void, CStr};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// The instance behind a handle, if the handle looks like one of ours.
pub unsafe fn instance<'a>(c: *mut c_void) -> Option<&'a mut Instance> {
    let inst = c.cast::<Instance>();
    if inst.is_null() || !inst.is_aligned() {
        return None;
    }
    // SAFETY: the importer passes the handle fmi2Instantiate returned; the magic
    // number catches some misuse (a freed or foreign pointer) cheaply.
    let inst = unsafe { &mut *inst };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Run `body` on the instance behind `c` after the state guard; NULL handles give
/// fmi2Error, panics give fmi2Fatal.
pub unsafe fn with_instance(
    c: *mut c_void,
    function: &str,
    allowed: StateMask,
    body: impl FnOnce(&mut Instance) -> Status,
) -> c_int {
    let Some(inst) = (unsafe { instance(c) }) else {
        return Status::Error.to_c();
    };
    let inst_ptr: *mut Instance = inst;
    let outcome = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: inst_ptr was just derived from a live instance.
        let inst = unsafe { &mut *inst_ptr };
        match inst.enter(function, allowed) {
            Ok(()) => body(inst),
            Err(status) => status,
        }
    }));
    match outcome {
        Ok(status) => status.to_c(),
        Err(_) => {
            let _ = catch_unwind(AssertUnwindSafe(|| {
                // SAFETY: as above; the panic left plain data behind.
                let inst = unsafe { &mut *inst_ptr };
                inst.fatal(&format!("{function}: internal error (panic caught)"));
            }));
            Status::Fatal.to_c()
        }
    }
}

/// A slice from a C array; `None` when the pointer is NULL but `n > 0`.
pub unsafe fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        Some(&[])
    } else if p.is_null() || !p.is_aligned() {
        None
    } else {
        // SAFETY: the importer promises n readable elements at p.
        Some(unsafe { std::slice::from_raw_parts(p, n) })
    }
}

/// A mutable slice from a C array; `None` when the pointer is NULL but `n > 0`.
pub unsafe fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        Some(&mut [])
    } else if p.is_null() || !p.is_aligned() {
        None
    } else {
        // SAFETY: the importer promises n writable elements at p.
        Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
    }
}

pub fn null_array(inst: &mut Instance, function: &str, what: &str, n: usize) -> Status {
    inst.fail(format!("{function}: {what} is NULL while nvr = {n}"))
}

pub unsafe fn c_string(p: *const c_char) -> Option<String> {
    if p.is_null() {
        None
    } else {
        // SAFETY: the importer passes NUL-terminated strings.
        Some(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    }
}

/// The model whose GUID (FMI 2.0) or instantiation token (FMI 3.0) is `token`, or a
/// message that lists the models this library serves.
pub fn model_for_token(function: &str, token: &str) -> Result<&'static ModelEntry, String> {
    MODELS
        .iter()
        .copied()
        .find(|entry| entry.guid() == token)
        .ok_or_else(|| {
            let known: Vec<String> = MODELS
                .iter()
                .map(|e| format!("{} {}", e.spec.model_name, e.guid()))
                .collect();
            format!(
                "{function}: {token} matches no model of this library (it serves {})",
                known.join(", ")
            )
        })
}

/// Refuse Model Exchange for a model that offers Co-Simulation only.
pub fn offered(entry: &ModelEntry, interface: Interface, function: &str) -> Result<(), String> {
    if interface == Interface::ModelExchange && !entry.spec.model_exchange {
        return Err(format!(
            "{function}: {} offers Co-Simulation only (its modelDescription has no ModelExchange element)",
            entry.spec.model_name
        ));
    }
    Ok(())
}

/// fmi2FreeInstance and fmi3FreeInstance.
pub unsafe fn free_instance(c: *mut c_void, function: &str) {
    let _ = catch_unwind(AssertUnwindSafe(|| unsafe {
        if let Some(inst) = instance(c) {
            if inst.enter(function, mask(&InstanceState::ALL)).is_err() {
                return;
            }
            inst.magic = 0;
            // SAFETY: c came from Box::into_raw at instantiation and is freed once.
            drop(Box::from_raw(c.cast::<Instance>()));
        }
    }));
}

/// fmi2SetDebugLogging and fmi3SetDebugLogging: the category names, then the switch.
pub unsafe fn set_debug_logging(
    inst: &mut Instance,
    function: &str,
    logging_on: bool,
    categories: *const *const c_char,
    n_categories: usize,
) -> Status {
    let Some(pointers) = (unsafe { slice(categories, n_categories) }) else {
        return inst.fail(format!(
            "{function}: categories is NULL while nCategories = {n_categories}"
        ));
    };
    let mut names = Vec::with_capacity(pointers.len());
    for &p in pointers {
        match unsafe { c_string(p) } {
            Some(name) => names.push(name),
            None => return inst.fail(format!("{function}: a category name is NULL")),
        }
    }
    let names: Vec<&str> = names.iter().map(String::as_str).collect();
    inst.set_debug_logging(logging_on, &names)
}

/// An export that fills one state-sized array (states, derivatives, nominals, event
/// indicators): NULL with a nonzero size is refused, naming the function.
pub unsafe fn state_array(
    c: *mut c_void,
    function: &'static str,
    allowed: StateMask,
    out: *mut f64,
    n: usize,
    fill: impl FnOnce(&mut Instance, &mut [f64]) -> Status,
) -> c_int {
    unsafe {
        with_instance(c, function, allowed, |inst| match slice_mut(out, n) {
            Some(out) => fill(inst, out),
            None => inst.fail(format!(
                "{function}: the array is NULL while its size is {n}"
            )),
        })
    }
}
