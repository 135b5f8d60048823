//! The bodies of the FMU-state functions (get, set, free, size, serialize,
//! deserialize), the same in FMI 2.0 and 3.0 but for their names: `names` gives them.

use super::{slice, slice_mut, with_instance};
use crate::runtime::fmu_state::Snapshot;
use crate::runtime::instance::Instance;
use crate::runtime::state::StateMask;
use crate::runtime::Status;
use std::ffi::{c_int, c_void};
use std::ptr;

/// The standard's names of the FMU-state functions.
pub struct Names {
    pub get: &'static str,
    pub set: &'static str,
    pub free: &'static str,
    pub size: &'static str,
    pub serialize: &'static str,
    pub deserialize: &'static str,
}

/// A handle to an FMU state, as the importer holds it.
pub type Handle = *mut c_void;

const FOREIGN_STATE: &str = "FMUstate was not made by this instance (or was freed)";

fn foreign_state(inst: &mut Instance, function: &str) -> Status {
    inst.fail(format!("{function}: {FOREIGN_STATE}"))
}

/// Hand a snapshot to the importer: into the state it passed for reuse, or new.
unsafe fn deliver(inst: &mut Instance, slot: *mut Handle, snapshot: Snapshot) {
    unsafe {
        let previous = (*slot).cast::<Snapshot>();
        if let Some(existing) = inst.owned_state(previous) {
            *existing = snapshot;
        } else {
            *slot = inst.adopt_state(snapshot).cast();
        }
    }
}

pub unsafe fn get(c: *mut c_void, names: &Names, mask: StateMask, state: *mut Handle) -> c_int {
    let f = names.get;
    unsafe {
        with_instance(c, f, mask, |inst| {
            if state.is_null() || !state.is_aligned() {
                return inst.fail(format!("{f}: FMUstate is NULL"));
            }
            if !(*state).is_null() && inst.owned_state((*state).cast()).is_none() {
                return foreign_state(inst, f);
            }
            let snapshot = inst.snapshot();
            deliver(inst, state, snapshot);
            Status::Ok
        })
    }
}

pub unsafe fn set(c: *mut c_void, names: &Names, mask: StateMask, state: Handle) -> c_int {
    let f = names.set;
    unsafe {
        with_instance(c, f, mask, |inst| {
            match inst.owned_state(state.cast()).cloned() {
                Some(snapshot) => inst.restore(f, &snapshot),
                None => inst.refuse(format!("{f}: {FOREIGN_STATE}")),
            }
        })
    }
}

pub unsafe fn free(c: *mut c_void, names: &Names, mask: StateMask, state: *mut Handle) -> c_int {
    let f = names.free;
    unsafe {
        with_instance(c, f, mask, |inst| {
            if state.is_null() || !state.is_aligned() {
                return inst.fail(format!("{f}: FMUstate is NULL"));
            }
            if (*state).is_null() {
                return Status::Ok;
            }
            if inst.free_state((*state).cast()) {
                *state = ptr::null_mut();
                Status::Ok
            } else {
                foreign_state(inst, f)
            }
        })
    }
}

pub unsafe fn size(
    c: *mut c_void,
    names: &Names,
    mask: StateMask,
    state: Handle,
    size: *mut usize,
) -> c_int {
    let f = names.size;
    unsafe {
        with_instance(c, f, mask, |inst| {
            if size.is_null() || !size.is_aligned() {
                return inst.fail(format!("{f}: size is NULL"));
            }
            match inst.owned_state(state.cast()).map(|s| s.serialized_size()) {
                Some(needed) => {
                    *size = needed;
                    Status::Ok
                }
                None => foreign_state(inst, f),
            }
        })
    }
}

pub unsafe fn serialize(
    c: *mut c_void,
    names: &Names,
    mask: StateMask,
    state: Handle,
    bytes: *mut u8,
    size: usize,
) -> c_int {
    let f = names.serialize;
    unsafe {
        with_instance(c, f, mask, |inst| {
            let Some(serialized) = inst.owned_state(state.cast()).map(|s| s.to_bytes()) else {
                return foreign_state(inst, f);
            };
            if size < serialized.len() {
                return inst.fail(format!(
                    "{f}: the buffer has {size} bytes; the state needs {} ({})",
                    serialized.len(),
                    names.size
                ));
            }
            let Some(out) = slice_mut(bytes, serialized.len()) else {
                return inst.fail(format!("{f}: serializedState is NULL"));
            };
            out.copy_from_slice(&serialized);
            Status::Ok
        })
    }
}

pub unsafe fn deserialize(
    c: *mut c_void,
    names: &Names,
    mask: StateMask,
    bytes: *const u8,
    size: usize,
    state: *mut Handle,
) -> c_int {
    let f = names.deserialize;
    unsafe {
        with_instance(c, f, mask, |inst| {
            if state.is_null() || !state.is_aligned() {
                return inst.refuse(format!("{f}: FMUstate is NULL"));
            }
            if !(*state).is_null() && inst.owned_state((*state).cast()).is_none() {
                return inst.refuse(format!("{f}: {FOREIGN_STATE}"));
            }
            let Some(serialized) = slice(bytes, size) else {
                return inst.refuse(format!("{f}: serializedState is NULL while size = {size}"));
            };
            let checked = Snapshot::from_bytes(serialized, inst.guid())
                .and_then(|snapshot| inst.admit(&snapshot).map(|_| snapshot));
            match checked {
                Ok(snapshot) => {
                    deliver(inst, state, snapshot);
                    Status::Ok
                }
                Err(reason) => inst.refuse(format!("{f}: {reason}")),
            }
        })
    }
}
