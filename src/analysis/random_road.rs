//! Exact statistics of a plant on an ISO 8608 random road: the stationary RMS of each
//! output and the ISO 2631-1 comfort figure, from a Lyapunov equation instead of a long
//! simulation.
//!
//! With waviness 2 the road's velocity is white noise in time at a constant speed V:
//! its one-sided spectral density is 4 pi^2 Gd(n0) n0^2 V per Hz, so
//! E[w(t) w(t + tau)] = q delta(tau) with q = 2 pi^2 Gd(n0) n0^2 V. The road height is
//! the integral of w and wanders without bound, and so do the absolute displacements
//! that follow it; every other output is stationary. Write the state as
//! x = x~ + x_inf zr, x_inf = -A^-1 b_r the rest state under a unit road height: then
//! x~' = A x~ - x_inf w is driven by w alone, an output is C x~ + (C x_inf + D) zr +
//! E w, and it is stationary exactly when its static gain C x_inf + D is zero (and
//! finite when E, a tire damper passing the road's velocity through, is zero).
//! The covariance P of x~ (with a weighting filter appended) solves
//! A P + P A^T + q b b^T = 0.

#![forbid(unsafe_code)]

use crate::model::lti::Realisation;
use crate::model::weighting::Filter;
use nalgebra::{DMatrix, DVector};
use std::f64::consts::PI;

/// The spatial reference frequency of ISO 8608 [cycles/m].
pub const N0: f64 = 0.1;

/// An ISO 8608 road class: A to H, each with four times the spectral density of the
/// one before, Gd(n0) = 16e-6 m^3 for class A (the class's geometric mean).
pub fn class_density(class: char) -> Option<f64> {
    let index = "ABCDEFGH".find(class.to_ascii_uppercase())?;
    Some(16e-6 * 4f64.powi(index as i32))
}

/// The intensity q of the road's velocity as white noise at `speed` [m/s] on a road of
/// spectral density `gd` = Gd(n0) [m^3]: E[w(t) w(t + tau)] = q delta(tau) [m^2/s].
pub fn velocity_intensity(gd: f64, speed: f64) -> f64 {
    2.0 * PI * PI * gd * N0 * N0 * speed
}

/// What the road does to one output.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Statistic {
    /// Stationary, with this RMS.
    Rms(f64),
    /// It follows the road height (a static gain, this one), so it wanders.
    FollowsTheRoad(f64),
    /// The road's white velocity passes straight through (a tire damper): unbounded.
    WhiteFeedthrough,
}

/// Solve A P + P A^T + Q = 0 for P (A stable), by the Kronecker form
/// (I (x) A + A (x) I) vec P = -vec Q; symmetric by construction.
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let mut k = DMatrix::zeros(n * n, n * n);
    for i in 0..n {
        for j in 0..n {
            // vec index of P[(i, j)] is j n + i (column major).
            let row = j * n + i;
            for m in 0..n {
                k[(row, j * n + m)] += a[(i, m)];
                k[(row, m * n + i)] += a[(j, m)];
            }
        }
    }
    let rhs = DVector::from_iterator(n * n, q.iter().map(|v| -v));
    let p = k.lu().solve(&rhs)?;
    let p = DMatrix::from_column_slice(n, n, p.as_slice());
    Some((&p + p.transpose()) * 0.5)
}

/// The stationary statistics of a plant's outputs for a white road velocity of
/// intensity `q` entering at input column `road`, and of `weighted` outputs: each an
/// output row passed through a filter (the comfort weighting).
pub struct RoadStatistics {
    /// Per output row of the realisation.
    pub outputs: Vec<Statistic>,
    /// Per weighted output, in the order asked.
    pub weighted: Vec<Statistic>,
}

/// Relative size under which a static gain counts as zero.
const ZERO_GAIN: f64 = 1e-9;

pub fn statistics(
    realisation: &Realisation,
    road: usize,
    q: f64,
    weighted: &[(usize, &Filter)],
) -> Option<RoadStatistics> {
    let (a, b, c, d, e) = (
        &realisation.a,
        &realisation.b,
        &realisation.c,
        &realisation.d,
        &realisation.e,
    );
    let n = a.nrows();
    let x_inf = -a.clone().lu().solve(&b.column(road).into_owned())?;
    // One block system: the plant, then each weighting filter fed by its output.
    let order: usize = n + weighted.iter().map(|(_, f)| f.order()).sum::<usize>();
    let mut big_a = DMatrix::zeros(order, order);
    let mut big_b = DVector::zeros(order);
    big_a.view_mut((0, 0), (n, n)).copy_from(a);
    big_b.rows_mut(0, n).copy_from(&(-&x_inf));
    let mut at = n;
    let mut rows = Vec::new();
    for (output, filter) in weighted {
        let m = filter.order();
        big_a.view_mut((at, at), (m, m)).copy_from(&filter.a);
        // The filter's input is the output: c x~ + e w (its road gain must be zero).
        let c_row = c.row(*output);
        for i in 0..m {
            for j in 0..n {
                big_a[(at + i, j)] = filter.b[i] * c_row[j];
            }
            big_b[at + i] = filter.b[i] * e[(*output, road)];
        }
        let mut row = DVector::zeros(order);
        row.rows_mut(at, m).copy_from(&filter.c);
        for j in 0..n {
            row[j] += filter.d * c_row[j];
        }
        rows.push((*output, row, filter.d * e[(*output, road)]));
        at += m;
    }
    let p = lyapunov(&big_a, &(&big_b * big_b.transpose() * q))?;
    let of = |row: &DVector<f64>, feedthrough: f64, gain: f64, scale: f64| {
        if gain.abs() > ZERO_GAIN * scale {
            Statistic::FollowsTheRoad(gain)
        } else if feedthrough != 0.0 {
            Statistic::WhiteFeedthrough
        } else {
            Statistic::Rms((row.transpose() * &p * row)[(0, 0)].max(0.0).sqrt())
        }
    };
    let gain_of = |output: usize| {
        let gain = c.row(output).dot(&x_inf.transpose()) + d[(output, road)];
        let scale = c.row(output).abs().dot(&x_inf.abs().transpose()) + d[(output, road)].abs();
        (gain, scale.max(f64::MIN_POSITIVE))
    };
    let outputs = (0..c.nrows())
        .map(|i| {
            let mut row = DVector::zeros(order);
            row.rows_mut(0, n).copy_from(&c.row(i).transpose());
            let (gain, scale) = gain_of(i);
            of(&row, e[(i, road)], gain, scale)
        })
        .collect();
    let weighted = rows
        .iter()
        .map(|(output, row, feedthrough)| {
            let (gain, scale) = gain_of(*output);
            of(row, *feedthrough, gain, scale)
        })
        .collect();
    Some(RoadStatistics { outputs, weighted })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lyapunov_solves_a_known_case() {
        // x' = -x + w: P = q / 2.
        let p = lyapunov(
            &DMatrix::from_element(1, 1, -1.0),
            &DMatrix::from_element(1, 1, 3.0),
        )
        .expect("stable");
        assert!((p[(0, 0)] - 1.5).abs() < 1e-15);
        // A damped oscillator: check the residual.
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -40.0, -3.0]);
        let q = DMatrix::from_row_slice(2, 2, &[0.0, 0.0, 0.0, 2.0]);
        let p = lyapunov(&a, &q).expect("stable");
        let residual = &a * &p + &p * a.transpose() + &q;
        assert!(residual.amax() < 1e-12, "{residual}");
    }

    #[test]
    fn classes_step_by_four() {
        assert_eq!(class_density('A'), Some(16e-6));
        assert_eq!(class_density('c'), Some(256e-6));
        assert_eq!(class_density('H'), Some(16e-6 * 4f64.powi(7)));
        assert_eq!(class_density('I'), None);
    }
}
