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
//!
//! A car's rear wheels run in the front wheels' track, wheelbase / V later, and its
//! left and right tracks are independent. A delay has no finite state space, but it is
//! exact in the frequency domain: per track, the output's response is
//! H(f) = sum over the track's wheels of H_k(j w) e^(-j w tau_k), and its variance is
//! the integral over f of |H(f)|^2 G(f), G(f) = Gd(n0) n0^2 V / f^2 the road height's
//! one-sided density, summed over the tracks ([`statistics_in_tracks`]). The integral
//! is taken by adaptive Gauss-Kronrod quadrature over log f from 1e-8 to 1e6 Hz, to a
//! relative 1e-10, with both tails in closed form (below, the integrand falls like f;
//! above, only the feedthrough D is left).

#![forbid(unsafe_code)]

use crate::fmu::ModelSpec;
use crate::plant::linear::{Ports, Realisation};
use crate::plant::weighting::Filter;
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

/// Solve A P + P A^T + Q = 0 for a symmetric Q (A stable), as one linear system in
/// the n (n + 1) / 2 entries of P on and above the diagonal (the Kronecker form with
/// the symmetry used: a quarter of the unknowns' cube of the full form's work).
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = a.nrows();
    let count = n * (n + 1) / 2;
    let index = |i: usize, j: usize| {
        let (i, j) = if i <= j { (i, j) } else { (j, i) };
        j * (j + 1) / 2 + i
    };
    let mut k = DMatrix::zeros(count, count);
    let mut rhs = DVector::zeros(count);
    for j in 0..n {
        for i in 0..=j {
            // (A P + P A^T)_ij = sum_m A_im P_mj + P_im A_jm.
            let row = index(i, j);
            for m in 0..n {
                k[(row, index(m, j))] += a[(i, m)];
                k[(row, index(i, m))] += a[(j, m)];
            }
            rhs[row] = -0.5 * (q[(i, j)] + q[(j, i)]);
        }
    }
    let p = k.lu().solve(&rhs)?;
    Some(DMatrix::from_fn(n, n, |i, j| p[index(i, j)]))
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

type Matrices<'a> = (
    &'a DMatrix<f64>,
    &'a DMatrix<f64>,
    &'a DMatrix<f64>,
    &'a DMatrix<f64>,
    &'a DMatrix<f64>,
);

/// A, B, C, D and E.
fn matrices(r: &Realisation) -> Matrices<'_> {
    (&r.a, &r.b, &r.c, &r.d, &r.e)
}

/// Size under which a static gain counts as zero, relative to |c| |x_inf| + |d| (the
/// row's size times the rest state's: a row of tiny entries is no reason to call a
/// rounding residue a gain).
const ZERO_GAIN: f64 = 1e-9;

pub fn statistics(
    realisation: &Realisation,
    road: usize,
    q: f64,
    weighted: &[(usize, &Filter)],
) -> Option<RoadStatistics> {
    let (a, b, c, d, e) = matrices(realisation);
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
        let scale = c.row(output).norm() * x_inf.norm() + d[(output, road)].abs();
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

/// One road track: the input columns of its wheels and each one's delay [s] behind
/// the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    pub wheels: Vec<(usize, f64)>,
}

/// The statistics of a plant whose road inputs lie in independent `tracks`, each a
/// white road velocity of intensity `q` with delayed copies at its wheels (see the
/// module doc); `weighted` outputs are passed through their filters first.
pub fn statistics_in_tracks(
    realisation: &Realisation,
    tracks: &[Track],
    q: f64,
    weighted: &[(usize, &Filter)],
) -> Option<RoadStatistics> {
    let (a, b, c, d, e) = matrices(realisation);
    let lu = a.clone().lu();
    // Per output, whether some track moves it statically or feeds white noise through.
    let mut blocked = vec![None; c.nrows()];
    for track in tracks {
        let mut gain = DVector::<f64>::zeros(c.nrows());
        let mut scale = DVector::<f64>::zeros(c.nrows());
        for &(k, _) in &track.wheels {
            let x_inf = -lu.solve(&b.column(k).into_owned())?;
            for i in 0..c.nrows() {
                gain[i] += c.row(i).dot(&x_inf.transpose()) + d[(i, k)];
                scale[i] += c.row(i).norm() * x_inf.norm() + d[(i, k)].abs();
                if e[(i, k)] != 0.0 {
                    blocked[i] = Some(Statistic::WhiteFeedthrough);
                }
            }
        }
        for i in 0..c.nrows() {
            if blocked[i].is_none() && gain[i].abs() > ZERO_GAIN * scale[i].max(f64::MIN_POSITIVE) {
                blocked[i] = Some(Statistic::FollowsTheRoad(gain[i]));
            }
        }
    }
    // The road height's one-sided density is 2 q / (2 pi f)^2 (q from the velocity).
    let variance = |row: usize, filter: Option<&Filter>| -> f64 {
        let integrand = |log_f: f64| {
            let f = log_f.exp();
            let w = 2.0 * PI * f;
            let Some(response) = responses(a, b, c, d, e, w, row) else {
                return f64::NAN;
            };
            let weight = filter.map_or(C64::new(1.0, 0.0), |filter| {
                let (re, im) = filter.response(f);
                C64::new(re, im)
            });
            let mut power = 0.0;
            for track in tracks {
                let mut sum = C64::new(0.0, 0.0);
                for &(k, delay) in &track.wheels {
                    sum += response[k] * C64::from_polar(1.0, -w * delay);
                }
                power += (sum * weight).norm_sqr();
            }
            power * 2.0 * q / (w * w) * f
        };
        let (bottom, top): (f64, f64) = (1e-8, 1e6);
        let body = crate::numerics::quadrature::integrate(&integrand, bottom.ln(), top.ln(), 1e-10);
        // Below `bottom` a stationary output answers the road's velocity with a constant
        // gain, so the integrand over log f falls like f: its tail is its value there.
        let low = integrand(bottom.ln());
        // Above `top` only the feedthrough D is left: |sum D e^(-j w tau)|^2 averages to
        // the sum of the squares, and the density integrates to 2 q / (4 pi^2 top).
        let weight_at_top = filter.map_or(1.0, |filter| {
            let (re, im) = filter.response(top);
            re * re + im * im
        });
        let feedthrough: f64 = tracks
            .iter()
            .flat_map(|t| t.wheels.iter())
            .map(|&(k, _)| d[(row, k)] * d[(row, k)])
            .sum();
        low + body + feedthrough * weight_at_top * 2.0 * q / (4.0 * PI * PI * top)
    };
    let statistic = |row: usize, filter: Option<&Filter>| match blocked[row] {
        Some(s) => s,
        None => Statistic::Rms(variance(row, filter).max(0.0).sqrt()),
    };
    Some(RoadStatistics {
        outputs: (0..c.nrows()).map(|i| statistic(i, None)).collect(),
        weighted: weighted
            .iter()
            .map(|(row, filter)| statistic(*row, Some(filter)))
            .collect(),
    })
}

/// The road tracks a model's road inputs form at `speed`: `zr` one track; `zr_f` and
/// `zr_r` one, the rear wheel (a + b)/V behind the front; `zr_fl` ... `zr_rr` a left
/// and a right one, independent. Input columns are in the order of [`Ports`]. Empty
/// for a model without road inputs.
pub fn road_tracks(spec: &ModelSpec, values: &[f64], speed: f64) -> Vec<Track> {
    let inputs = Ports::of(spec).inputs;
    let parameter = |name: &str| {
        spec.variables
            .iter()
            .position(|v| v.name == name)
            .map(|vr| values[vr])
    };
    let delay = match (parameter("a"), parameter("b")) {
        (Some(a), Some(b)) => (a + b) / speed,
        _ => 0.0,
    };
    let mut tracks: Vec<(&str, Track)> = Vec::new();
    for (column, &vr) in inputs.iter().enumerate() {
        let Some(suffix) = spec.variables[vr].name.strip_prefix("zr") else {
            continue;
        };
        let (axle, side) = match suffix.strip_prefix('_') {
            Some(rest) => rest.split_at(rest.len().min(1)),
            None => ("", ""),
        };
        let lag = if axle == "r" { delay } else { 0.0 };
        match tracks.iter_mut().find(|(s, _)| *s == side) {
            Some((_, track)) => track.wheels.push((column, lag)),
            None => tracks.push((
                side,
                Track {
                    wheels: vec![(column, lag)],
                },
            )),
        }
    }
    tracks.into_iter().map(|(_, t)| t).collect()
}

type C64 = nalgebra::Complex<f64>;

/// Output `row`'s response to each input at `w` rad/s: C (j w - A)^-1 B + D + j w E.
fn responses(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    e: &DMatrix<f64>,
    w: f64,
    row: usize,
) -> Option<Vec<C64>> {
    let n = a.nrows();
    let m = DMatrix::from_fn(n, n, |i, j| {
        C64::new(-a[(i, j)], if i == j { w } else { 0.0 })
    });
    let rhs = DMatrix::from_fn(n, b.ncols(), |i, j| C64::new(b[(i, j)], 0.0));
    let x = m.lu().solve(&rhs)?;
    Some(
        (0..b.ncols())
            .map(|k| {
                let mut h = C64::new(d[(row, k)], w * e[(row, k)]);
                for i in 0..n {
                    h += x[(i, k)] * c[(row, i)];
                }
                h
            })
            .collect(),
    )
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
