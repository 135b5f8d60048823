//! A thread's latest initializations of linear plants, so that a master that makes
//! many instances of one design (a campaign, a test harness, a pool of vehicles)
//! realises it once: owns the keys (the plant and the bits of every value at
//! initialization) and the prepared plants with the values initialization wrote.
//! A hit is the same bits as a fresh initialization, for that is all it depends on.

#![forbid(unsafe_code)]

use super::Prepared;
use std::any::TypeId;
use std::cell::RefCell;

/// How many initializations a thread keeps: the latest design of a few plants.
const KEPT: usize = 4;

struct Initialized {
    plant: TypeId,
    /// The bits of every value before initialization.
    before: Vec<u64>,
    /// Every value after it (the calculated parameters written).
    after: Vec<f64>,
    prepared: Prepared,
}

thread_local! {
    static LATEST: RefCell<Vec<Initialized>> = const { RefCell::new(Vec::new()) };
}

/// The bits of `values`, the key of an initialization.
pub(super) fn key(values: &[f64]) -> Vec<u64> {
    values.iter().map(|v| v.to_bits()).collect()
}

/// The prepared plant of an earlier initialization of `plant` from the values whose
/// bits are `before`, with the values it wrote put into `values`.
pub(super) fn find(plant: TypeId, before: &[u64], values: &mut [f64]) -> Option<Prepared> {
    LATEST
        .try_with(|latest| {
            let latest = latest.try_borrow().ok()?;
            let hit = latest
                .iter()
                .find(|i| i.plant == plant && i.before == before)?;
            values.copy_from_slice(&hit.after);
            Some(hit.prepared.clone())
        })
        .ok()
        .flatten()
}

/// Keep an initialization of `plant` from `before` that wrote `values`, the oldest
/// kept giving way.
pub(super) fn keep(plant: TypeId, before: Vec<u64>, values: &[f64], prepared: &Prepared) {
    // A thread being torn down keeps nothing: the initialization stands all the same.
    let _ = LATEST.try_with(|latest| {
        if let Ok(mut latest) = latest.try_borrow_mut() {
            latest.retain(|i| !(i.plant == plant && i.before == before));
            if latest.len() == KEPT {
                latest.remove(0);
            }
            latest.push(Initialized {
                plant,
                before,
                after: values.to_vec(),
                prepared: prepared.clone(),
            });
        }
    });
}
