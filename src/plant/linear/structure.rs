//! Which knowns (continuous states, inputs) each output and state derivative of a
//! linear plant can depend on: the ModelStructure dependencies. A coefficient that is
//! zero for the default parameters (the tire damper Bt = 0) is not structurally zero,
//! so the sparsity is the union over the defaults and a few perturbed parameter sets.

use super::Realiser;
use super::{Ports, Realisation};
use crate::fmu::{Causality, ModelSpec, VarType};

/// Dependencies as (unknown, knowns) value references, knowns in table order.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Structure {
    /// Each output's dependencies on the continuous states.
    pub outputs: Vec<(usize, Vec<usize>)>,
    /// Each state derivative's dependencies on the states and the inputs.
    pub derivatives: Vec<(usize, Vec<usize>)>,
}

/// The parameter values of sample `k`: 0 the defaults, then each real parameter
/// scaled (or, when zero, set) by a different factor.
fn sample(spec: &ModelSpec, k: usize) -> Vec<f64> {
    let mut values = spec.start_values();
    if k == 0 {
        return values;
    }
    for (i, (v, value)) in spec.variables.iter().zip(values.iter_mut()).enumerate() {
        if v.causality == Causality::Parameter && v.var_type == VarType::Real {
            let factor = 1.0 + 0.037 * ((i * 7 + k * 13) % 11) as f64;
            *value = if *value == 0.0 {
                0.01 * factor
            } else {
                *value * factor
            };
        }
    }
    values
}

/// The samples of [`sample`], then the defaults with each Boolean parameter switched
/// on alone, so that what a switch brings (a damper command's scheduling) counts too.
fn samples(spec: &ModelSpec) -> Vec<Vec<f64>> {
    let mut all: Vec<Vec<f64>> = (0..4).map(|k| sample(spec, k)).collect();
    for (vr, v) in spec.variables.iter().enumerate() {
        if v.causality == Causality::Parameter && v.var_type == VarType::Boolean {
            let mut values = sample(spec, 0);
            values[vr] = 1.0;
            all.push(values);
        }
    }
    all
}

/// The realisations of a plant whose scheduling inputs moved off their values in
/// `values`, one per scheduling input: the entries that change with it depend on it.
fn rescheduled(
    realise: Realiser,
    values: &[f64],
    scheduling: &[usize],
) -> Vec<(usize, Realisation)> {
    scheduling
        .iter()
        .filter_map(|&vr| {
            let mut moved = values.to_vec();
            moved[vr] = 1.37 * moved[vr] + 0.01;
            realise(&moved).ok().map(|r| (vr, r))
        })
        .collect()
}

/// The structure of a plant, or `None` when no sample could be realised.
pub fn structure(spec: &ModelSpec, realise: Realiser) -> Option<Structure> {
    let ports = Ports::of(spec);
    let continuous = spec.continuous_states();
    let mut scheduled_by: Vec<(usize, Realisation, Realisation)> = Vec::new();
    let realisations: Vec<Realisation> = samples(spec)
        .iter()
        .filter_map(|values| {
            let r = realise(values).ok()?;
            for (vr, moved) in rescheduled(realise, values, &r.scheduling) {
                scheduled_by.push((vr, r.clone(), moved));
            }
            Some(r)
        })
        .filter(|r| {
            r.a.nrows() == continuous.len()
                && r.c.nrows() == ports.outputs.len()
                && r.b.ncols() == ports.inputs.len()
        })
        .collect();
    if realisations.is_empty() {
        return None;
    }
    let nonzero = |pick: &dyn Fn(&Realisation) -> f64| realisations.iter().any(|r| pick(r) != 0.0);
    let states = continuous.len();
    let outputs = ports
        .outputs
        .iter()
        .enumerate()
        .map(|(row, &vr)| {
            let knowns = (0..states)
                .filter(|&j| nonzero(&|r: &Realisation| r.c[(row, j)]))
                .map(|j| continuous[j].0)
                .collect();
            (vr, knowns)
        })
        .collect();
    let derivatives = continuous
        .iter()
        .enumerate()
        .map(|(row, &(_, derivative))| {
            let mut knowns: Vec<usize> = (0..states)
                .filter(|&j| nonzero(&|r: &Realisation| r.a[(row, j)]))
                .map(|j| continuous[j].0)
                .collect();
            knowns.extend(
                ports
                    .inputs
                    .iter()
                    .enumerate()
                    .filter(|&(k, _)| nonzero(&|r: &Realisation| r.b[(row, k)]))
                    .map(|(_, &vr)| vr),
            );
            knowns.extend(
                scheduled_by
                    .iter()
                    .filter(|(_, r, moved)| {
                        r.a.nrows() == moved.a.nrows()
                            && (r.a.row(row) != moved.a.row(row)
                                || r.b.row(row) != moved.b.row(row))
                    })
                    .map(|(vr, _, _)| *vr),
            );
            knowns.sort_unstable();
            knowns.dedup();
            (derivative, knowns)
        })
        .collect();
    Some(Structure {
        outputs,
        derivatives,
    })
}
