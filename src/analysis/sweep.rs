//! Design sweeps: the exact random-road figures of every combination of parameter
//! values on a grid, in parallel on all cores. Per design: ride comfort (the RMS of
//! the Wk-weighted seat or body acceleration), road holding (the RMS dynamic tire force
//! of each wheel) and suspension travel (the RMS deflection of each corner), named as
//! the FMUs' running statistics are (`rms_acc_s_wk`, `rms_tire_force_f`, ...). Owns the
//! grid's order (the first axis varies slowest) and the choice of those outputs.

#![forbid(unsafe_code)]

use super::random_road::{road_tracks, statistics, statistics_in_tracks, Statistic};
use crate::fmu::ModelSpec;
use crate::plant::linear::Realiser;
use crate::plant::linear::{Ports, Realisation};
use rayon::prelude::*;

/// One swept parameter: its value reference and its values.
#[derive(Debug, Clone, PartialEq)]
pub struct Axis {
    pub vr: usize,
    pub values: Vec<f64>,
}

/// `count` values from `low` to `high`, evenly spaced (one value: `low`).
pub fn linspace(low: f64, high: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![low],
        _ => (0..count)
            .map(|k| {
                if k == count - 1 {
                    high
                } else {
                    low + (high - low) * k as f64 / (count - 1) as f64
                }
            })
            .collect(),
    }
}

/// The figures a sweep reports for a model: (column name, output row in the
/// realisation), one per RMS statistic its table declares, in table order (comfort
/// first, then each corner's tire force and travel).
pub fn figures(spec: &ModelSpec) -> Vec<(String, usize)> {
    let outputs = Ports::of(spec).outputs;
    (0..spec.variables.len())
        .filter_map(|vr| match spec.statistic(vr) {
            Some((crate::fmu::Statistic::Rms, of)) => outputs
                .iter()
                .position(|&row| row == of)
                .map(|row| (spec.variables[vr].name.to_string(), row)),
            _ => None,
        })
        .collect()
}

/// The number of designs on the grid.
pub fn designs(axes: &[Axis]) -> usize {
    axes.iter().map(|a| a.values.len()).product()
}

/// The parameter values of design `index` (the first axis varies slowest).
pub fn design(base: &[f64], axes: &[Axis], mut index: usize) -> Vec<f64> {
    let mut values = base.to_vec();
    for axis in axes.iter().rev() {
        let count = axis.values.len().max(1);
        values[axis.vr] = axis.values[index % count];
        index /= count;
    }
    values
}

/// The realisation with only the output rows `rows` (so that the frequency-domain
/// integrals are taken for those alone).
fn only_rows(r: &Realisation, rows: &[usize]) -> Realisation {
    let pick = |m: &nalgebra::DMatrix<f64>| {
        nalgebra::DMatrix::from_fn(rows.len(), m.ncols(), |i, j| m[(rows[i], j)])
    };
    Realisation {
        c: pick(&r.c),
        d: pick(&r.d),
        e: pick(&r.e),
        output_constants: rows.iter().map(|&i| r.output_constants[i]).collect(),
        switched: None,
        ..r.clone()
    }
}

/// One design's figures (the RMS of each of `rows`), for a white road velocity of
/// intensity `q` at `speed`: exact, by the Lyapunov equation for one wheel and by
/// Lyapunov equations along the wheels' delays otherwise. An unbounded figure (a tire
/// damper passing white noise) is infinite.
pub fn evaluate(
    spec: &ModelSpec,
    realise: Realiser,
    values: &[f64],
    rows: &[usize],
    q: f64,
    speed: f64,
) -> Result<Vec<f64>, String> {
    let realisation = realise(values).map_err(|e| e.to_string())?;
    let reduced = only_rows(&realisation, rows);
    let tracks = road_tracks(spec, values, speed);
    let stats = match &tracks[..] {
        [] => return Err(format!("{} has no road input", spec.model_name)),
        [track] if track.wheels.len() == 1 => statistics(&reduced, track.wheels[0].0, q, &[]),
        _ => statistics_in_tracks(&reduced, &tracks, q, &[]),
    }
    .ok_or("the plant is singular or unstable: no stationary statistics")?;
    Ok(stats
        .outputs
        .iter()
        .map(|s| match s {
            Statistic::Rms(v) => *v,
            Statistic::WhiteFeedthrough => f64::INFINITY,
            Statistic::FollowsTheRoad(_) => f64::NAN,
        })
        .collect())
}

/// Every design's figures, in grid order, on all of rayon's threads; the first failing
/// design's index and reason on error.
pub fn run(
    spec: &ModelSpec,
    realise: Realiser,
    base: &[f64],
    axes: &[Axis],
    rows: &[usize],
    q: f64,
    speed: f64,
) -> Result<Vec<Vec<f64>>, (usize, String)> {
    (0..designs(axes))
        .into_par_iter()
        .map(|index| {
            let values = design(base, axes, index);
            evaluate(spec, realise, &values, rows, q, speed).map_err(|e| (index, e))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_runs_first_axis_slowest() {
        let axes = [
            Axis {
                vr: 0,
                values: vec![1.0, 2.0],
            },
            Axis {
                vr: 2,
                values: vec![10.0, 20.0, 30.0],
            },
        ];
        assert_eq!(designs(&axes), 6);
        let base = [0.0, 5.0, 0.0];
        assert_eq!(design(&base, &axes, 0), vec![1.0, 5.0, 10.0]);
        assert_eq!(design(&base, &axes, 2), vec![1.0, 5.0, 30.0]);
        assert_eq!(design(&base, &axes, 3), vec![2.0, 5.0, 10.0]);
        assert_eq!(linspace(1.0, 2.0, 3), vec![1.0, 1.5, 2.0]);
        assert_eq!(linspace(4.0, 9.0, 1), vec![4.0]);
    }
}
