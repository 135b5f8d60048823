//! The bound on a plant's fastest motion, so that no parameter that passes validation
//! makes a step's work grow without bound: the running maxima resolve the fastest time
//! scale of a step, and the exact step's squarings grow with it. Owns the measure (the
//! infinity norm of the balanced A, what the maxima's sub-intervals are cut by) and,
//! for a plant beyond the bound, finding the parameter that makes it so.

#![forbid(unsafe_code)]

use super::{Realisation, Realiser};
use crate::fmu::{Causality, ModelError, ModelSpec, VarType};
use crate::numerics::linear::balance;
use crate::solver::quadratic::norm_inf;
use nalgebra::DMatrix;

/// The fastest motion a plant may have [rad/s]: a time scale of 1 µs. A vehicle's are
/// below 1e3 rad/s (the comfort filter's band limit at 100 Hz is the fastest in the
/// defaults); a thousand times that leaves room for stiff tires and stops.
pub const FASTEST_RATE: f64 = 1e6;

/// How fast the fastest motion of x' = A x is [1/s]: |balanced A| (infinite when A
/// holds a number that is not finite).
pub fn fastest_rate(a: &DMatrix<f64>) -> f64 {
    if a.iter().any(|v| !v.is_finite()) {
        return f64::INFINITY;
    }
    norm_inf(&balance(a).0)
}

/// Refuse a realisation whose fastest motion is beyond [`FASTEST_RATE`], naming the
/// parameter that makes it so: of the parameters away from their defaults, the one
/// whose default brings the plant back the furthest.
pub fn check(
    spec: &ModelSpec,
    realise: Realiser,
    values: &[f64],
    realisation: &Realisation,
) -> Result<(), ModelError> {
    // A plain norm within the bound is accepted without balancing (the usual case, and
    // cheap); the balanced norm is what judges a plant that looks fast, since a stiff
    // plant's position and velocity states differ by its frequency.
    if norm_inf(&realisation.a) <= FASTEST_RATE {
        return Ok(());
    }
    let rate = fastest_rate(&realisation.a);
    if rate <= FASTEST_RATE {
        return Ok(());
    }
    let defaults = spec.start_values();
    let mut trial = values.to_vec();
    let mut culprit: Option<(usize, f64)> = None;
    for (vr, variable) in spec.variables.iter().enumerate() {
        let tried = variable.causality == Causality::Parameter
            && variable.var_type == VarType::Real
            && values[vr] != defaults[vr];
        if !tried {
            continue;
        }
        trial[vr] = defaults[vr];
        if let Ok(back) = realise(&trial) {
            let rate = fastest_rate(&back.a);
            if culprit.is_none_or(|(_, best)| rate < best) {
                culprit = Some((vr, rate));
            }
        }
        trial[vr] = values[vr];
    }
    let why = format!(
        "makes the plant's fastest motion {rate:.3e} rad/s, beyond the {FASTEST_RATE:.0e} rad/s \
         (a time scale of 1 us) within which a step's work stays bounded; no suspension part \
         is that fast"
    );
    Err(match culprit {
        Some((vr, _)) => {
            let name = spec.variables[vr].name;
            ModelError::for_variable(name, format!("{name} = {:?} {why}", values[vr]))
        }
        None => ModelError::new(format!("the parameter set {why}")),
    })
}
