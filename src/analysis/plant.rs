//! Paper 1's analyses for any registered linear plant, from its realisation and its
//! variable table alone: eigenvalues, modes named by what moves, stability,
//! controllability from each input and each group of inputs, observability from each
//! kind of output, transfer functions from every input to the outputs a suspension is
//! judged by, Bode data and the static response to gravity.
//!
//! Groups come from the table: inputs in metres are roads and inputs in newtons are
//! forces; outputs of the same kind on different corners (`susp_defl_f`,
//! `susp_defl_r`) form one sensor set.

use super::linear::{self, Rank, TransferFunction, C64};
use super::quarter_car::{AnalysisError, Stability, GRAVITY};
use crate::fmu::{Causality, VarType};
use crate::models::ModelEntry;
use crate::plant::linear::Ports;
use crate::plant::linear::Realisation;
use crate::plant::mechanical::modes::{modes, Mode};
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The corner suffixes a vehicle model's names end with.
const CORNER_SUFFIXES: [&str; 6] = ["_fl", "_fr", "_rl", "_rr", "_f", "_r"];

/// The outputs transfer functions are reported for: body motion, ride comfort,
/// suspension travel and road holding (the last two only at the input's own corner).
const MAIN_OUTPUTS: [&str; 7] = [
    "zs",
    "pitch",
    "roll",
    "acc_s",
    "acc_seat",
    "susp_defl",
    "tire_defl",
];

/// A name without its corner suffix, and the suffix.
pub fn split_corner(name: &str) -> (&str, &str) {
    for suffix in CORNER_SUFFIXES {
        if let Some(stem) = name.strip_suffix(suffix) {
            return (stem, suffix);
        }
    }
    (name, "")
}

/// Everything paper 1 asks of a linear plant's state space.
#[derive(Debug, Clone)]
pub struct PlantAnalysis {
    pub model: &'static str,
    /// Every real parameter that is not an initial condition, with its value.
    pub parameters: Vec<(&'static str, f64)>,
    pub states: Vec<String>,
    pub inputs: Vec<&'static str>,
    pub outputs: Vec<&'static str>,
    pub realisation: Realisation,
    pub eigenvalues: Vec<C64>,
    pub modes: Vec<Mode>,
    pub stability: Stability,
    pub largest_real_part: f64,
    pub controllability: Vec<(String, Rank)>,
    pub observability: Vec<(String, Rank)>,
    /// (name "output/input", output row, input column, transfer function).
    pub transfer_functions: Vec<(String, usize, usize, TransferFunction)>,
    /// Every output at rest under gravity (m/s2 = GRAVITY on the vertical degrees of
    /// freedom), measured from the unloaded springs; empty for a free body.
    pub static_outputs: Vec<(&'static str, f64)>,
}

fn error(e: impl std::fmt::Display) -> AnalysisError {
    AnalysisError(e.to_string())
}

fn columns(m: &DMatrix<f64>, which: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), which.len(), |i, j| m[(i, which[j])])
}

fn rows(m: &DMatrix<f64>, which: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(which.len(), m.ncols(), |i, j| m[(which[i], j)])
}

/// Input sets: each input alone, then all roads, all forces, everything.
fn input_sets(entry: &ModelEntry, inputs: &[(usize, &'static str)]) -> Vec<(String, Vec<usize>)> {
    let mut sets: Vec<(String, Vec<usize>)> = inputs
        .iter()
        .enumerate()
        .map(|(k, (_, name))| (name.to_string(), vec![k]))
        .collect();
    for unit in ["m", "N"] {
        let group: Vec<usize> = inputs
            .iter()
            .enumerate()
            .filter(|(_, (vr, _))| entry.spec.variables[*vr].unit == Some(unit))
            .map(|(k, _)| k)
            .collect();
        if group.len() > 1 {
            let label = group
                .iter()
                .map(|&k| inputs[k].1)
                .collect::<Vec<_>>()
                .join("+");
            sets.push((label, group));
        }
    }
    if inputs.len() > 1 {
        let label = inputs.iter().map(|(_, n)| *n).collect::<Vec<_>>().join("+");
        sets.push((label, (0..inputs.len()).collect()));
    }
    sets.dedup_by(|a, b| a.1 == b.1);
    sets
}

/// Output sets: each kind of output (its corners together), then all outputs.
fn output_sets(outputs: &[(usize, &'static str)]) -> Vec<(String, Vec<usize>)> {
    let mut sets: Vec<(String, Vec<usize>)> = Vec::new();
    for (row, (_, name)) in outputs.iter().enumerate() {
        let (stem, _) = split_corner(name);
        match sets.iter_mut().find(|(label, _)| label == stem) {
            Some((_, members)) => members.push(row),
            None => sets.push((stem.to_string(), vec![row])),
        }
    }
    sets.push(("all outputs".to_string(), (0..outputs.len()).collect()));
    sets
}

/// The analysis of the linear model `entry` for the parameters in `values`.
pub fn analyze(entry: &ModelEntry, values: &[f64]) -> Result<PlantAnalysis, AnalysisError> {
    let realise = entry
        .realise
        .ok_or_else(|| error(format!("{} is not a linear plant", entry.spec.model_name)))?;
    // Paper 1's analyses are of the plant: its comfort weighting is left out.
    let ports = Ports::of(entry.spec);
    let (realisation, kept, linear_inputs) =
        realise(values).map_err(error)?.without_weightings(&ports);
    let (a, b, c, d) = (
        &realisation.a,
        &realisation.b,
        &realisation.c,
        &realisation.d,
    );
    let inputs: Vec<(usize, &'static str)> = linear_inputs
        .iter()
        .map(|&k| (ports.inputs[k], entry.spec.variables[ports.inputs[k]].name))
        .collect();
    // The realisation's rows are the linear outputs (not the running statistics).
    let outputs: Vec<(usize, &'static str)> = ports
        .outputs
        .iter()
        .map(|&vr| (vr, entry.spec.variables[vr].name))
        .collect();
    let outputs: Vec<(usize, &'static str)> = kept.iter().map(|&i| outputs[i]).collect();
    let eigenvalues =
        linear::eigenvalues(a).ok_or_else(|| error("the eigenvalue iteration did not converge"))?;
    let (stability, largest_real_part) = Stability::of(&eigenvalues);
    let mechanics = realisation
        .mechanics
        .as_ref()
        .ok_or_else(|| error("the plant has no mechanical description"))?;
    let modes = modes(a, &mechanics.masses, &mechanics.motions).map_err(error)?;
    let w = linear::krylov_scale(&eigenvalues);
    let controllability = input_sets(entry, &inputs)
        .into_iter()
        .map(|(label, set)| {
            let ctrb = linear::controllability_matrix(a, &columns(b, &set), w);
            (label, linear::rank(&ctrb))
        })
        .collect();
    let observability = output_sets(&outputs)
        .into_iter()
        .map(|(label, set)| {
            let obsv = linear::observability_matrix(a, &rows(c, &set), w);
            (label, linear::rank(&obsv))
        })
        .collect();
    let mut transfer_functions = Vec::new();
    for (column, (_, input)) in inputs.iter().enumerate() {
        let (_, input_corner) = split_corner(input);
        for (row, (_, output)) in outputs.iter().enumerate() {
            let (stem, corner) = split_corner(output);
            let at_its_corner = corner.is_empty() || corner == input_corner;
            if MAIN_OUTPUTS.contains(&stem) && at_its_corner {
                let tf = linear::transfer_function(
                    a,
                    &b.column(column).into_owned(),
                    &c.row(row).into_owned(),
                    d[(row, column)],
                );
                transfer_functions.push((format!("{output}/{input}"), row, column, tf));
            }
        }
    }
    // At rest under gravity: A x + g = 0, g = -GRAVITY on the velocity state of every
    // vertical degree of freedom.
    let mut gravity = DVector::zeros(a.nrows());
    for (dof, vertical) in mechanics.vertical.iter().enumerate() {
        if *vertical {
            gravity[2 * dof + 1] = -GRAVITY;
        }
    }
    // A free body (no springs to the ground) has no rest state: then there is none.
    let static_outputs = match a.clone().lu().solve(&(-gravity)) {
        Some(rest) if rest.iter().all(|v| v.is_finite()) => {
            let static_y = c * rest;
            outputs
                .iter()
                .enumerate()
                .map(|(k, (_, n))| (*n, static_y[k]))
                .collect()
        }
        _ => Vec::new(),
    };
    let parameters = entry
        .spec
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::Parameter
                && v.var_type == VarType::Real
                && !v.description.starts_with("initial")
        })
        .map(|(i, v)| (v.name, values[i]))
        .collect();
    Ok(PlantAnalysis {
        model: entry.spec.model_name,
        parameters,
        states: realisation.state_names.clone(),
        inputs: inputs.iter().map(|(_, n)| *n).collect(),
        outputs: outputs.iter().map(|(_, n)| *n).collect(),
        static_outputs,
        eigenvalues,
        modes,
        stability,
        largest_real_part,
        controllability,
        observability,
        transfer_functions,
        realisation,
    })
}

/// Bode data of every reported transfer function at the given frequencies, from
/// C (jwI - A)^-1 B + D directly: per frequency, (magnitude dB, unwrapped phase deg).
pub fn bode(
    analysis: &PlantAnalysis,
    frequencies_hz: &[f64],
) -> Result<Vec<Vec<(f64, f64)>>, AnalysisError> {
    let r = &analysis.realisation;
    let count = analysis.transfer_functions.len();
    let mut magnitudes = vec![Vec::new(); count];
    let mut phases = vec![Vec::new(); count];
    for &f in frequencies_hz {
        let h =
            linear::frequency_response(&r.a, &r.b, &r.c, &r.d, 2.0 * PI * f).ok_or_else(|| {
                error(format!(
                    "the response is singular at {f} Hz (a pole on the imaginary axis)"
                ))
            })?;
        for (k, (_, row, column, _)) in analysis.transfer_functions.iter().enumerate() {
            let g = h[(*row, *column)];
            magnitudes[k].push(20.0 * g.norm().log10());
            phases[k].push(g.arg().to_degrees());
        }
    }
    let phases: Vec<Vec<f64>> = phases.iter().map(|p| linear::unwrap_degrees(p)).collect();
    Ok((0..frequencies_hz.len())
        .map(|i| {
            (0..count)
                .map(|k| (magnitudes[k][i], phases[k][i]))
                .collect()
        })
        .collect())
}
