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
//! left and right tracks are independent. A delay has no finite state space, but an
//! output is still the white velocity through a kernel that is an exponential of A
//! between the delays, plus a constant there when a wheel's static gain is not zero
//! (a pitch follows the road's slope). Its variance is then a Lyapunov equation per
//! stretch between delays, a finite Gramian and one exponential: exact, in closed form
//! ([`statistics_in_tracks`]). The tracks add.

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

/// Solve A P + P A^T + Q = 0 for a symmetric Q (A stable) by Bartels and Stewart's
/// method: A = U T U' with T quasi-triangular (real Schur), then T Y + Y T' = -U' Q U
/// block by block from the last, P = U Y U'. O(n^3) instead of the Kronecker form's
/// O(n^6), which stays as the fallback should the Schur form not converge.
pub fn lyapunov(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    if !a.is_square() || q.shape() != a.shape() {
        return None;
    }
    // Balanced first (A~ = D^-1 A D, powers of two): then P = D P~ D with
    // A~ P~ + P~ A~' + D^-1 Q D^-1 = 0, and states of mixed units keep their precision.
    let (balanced, d) = crate::numerics::linear::balance(a);
    let q_balanced = DMatrix::from_fn(q.nrows(), q.ncols(), |i, j| q[(i, j)] / (d[i] * d[j]));
    let n = a.nrows();
    match balanced.try_schur(f64::EPSILON, 100 * n.max(1)) {
        Some(schur) => {
            let (u, t) = schur.unpack();
            let f = -(u.transpose() * q_balanced * &u);
            let y = quasi_triangular_lyapunov(&t, &f)?;
            let p = &u * y * u.transpose();
            let p = DMatrix::from_fn(n, n, |i, j| p[(i, j)] * d[i] * d[j]);
            Some((&p + p.transpose()) * 0.5)
        }
        None => lyapunov_kronecker(a, q),
    }
}

/// The diagonal blocks of a quasi-triangular T: (first row, size 1 or 2).
fn schur_blocks(t: &DMatrix<f64>) -> Vec<(usize, usize)> {
    let n = t.nrows();
    let mut blocks = Vec::new();
    let mut i = 0;
    while i < n {
        let size = if i + 1 < n && t[(i + 1, i)] != 0.0 {
            2
        } else {
            1
        };
        blocks.push((i, size));
        i += size;
    }
    blocks
}

/// Y with T Y + Y T' = F for T quasi-triangular and F symmetric: block (k, l) from
/// T_kk Y_kl + Y_kl T_ll' = F_kl - sum_{m > k} T_km Y_ml - sum_{m > l} Y_km T_lm',
/// the later blocks first; each a Sylvester equation of at most 4 unknowns, solved on
/// the stack. Y is symmetric: the blocks on and above the diagonal are solved, the
/// others mirrored.
fn quasi_triangular_lyapunov(t: &DMatrix<f64>, f: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    let n = t.nrows();
    let blocks = schur_blocks(t);
    let mut y = DMatrix::<f64>::zeros(n, n);
    for (lower, &(l, q)) in blocks.iter().enumerate().rev() {
        for &(k, p) in blocks[..=lower].iter().rev() {
            // The equation's matrix (I_q (x) T_kk + T_ll (x) I_p) and right side
            // vec(R), vec by columns: unknown c p + i is Y(k + i, l + c).
            let size = p * q;
            let mut system = [[0.0; 4]; 4];
            let mut rhs = [0.0; 4];
            for c in 0..q {
                for i in 0..p {
                    let row = c * p + i;
                    for m in 0..p {
                        system[row][c * p + m] += t[(k + i, k + m)];
                    }
                    for d in 0..q {
                        system[row][d * p + i] += t[(l + c, l + d)];
                    }
                    let mut r = f[(k + i, l + c)];
                    for m in k + p..n {
                        r -= t[(k + i, m)] * y[(m, l + c)];
                    }
                    for m in l + q..n {
                        r -= y[(k + i, m)] * t[(l + c, m)];
                    }
                    rhs[row] = r;
                }
            }
            let solved = solve_small(&mut system, &mut rhs, size)?;
            for c in 0..q {
                for i in 0..p {
                    y[(k + i, l + c)] = solved[c * p + i];
                    y[(l + c, k + i)] = solved[c * p + i];
                }
            }
        }
    }
    y.iter().all(|v| v.is_finite()).then_some(y)
}

/// x with M x = r for the leading `size` (at most 4) rows and columns, by Gaussian
/// elimination with partial pivoting; `None` when M is singular.
fn solve_small(m: &mut [[f64; 4]; 4], r: &mut [f64; 4], size: usize) -> Option<[f64; 4]> {
    for col in 0..size {
        let pivot = (col..size).max_by(|&i, &j| m[i][col].abs().total_cmp(&m[j][col].abs()))?;
        if m[pivot][col] == 0.0 || !m[pivot][col].is_finite() {
            return None;
        }
        m.swap(col, pivot);
        r.swap(col, pivot);
        let (upper, lower) = m.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (offset, row) in lower[..size - col - 1].iter_mut().enumerate() {
            let factor = row[col] / pivot_row[col];
            for (x, v) in row[col..size].iter_mut().zip(&pivot_row[col..size]) {
                *x -= factor * v;
            }
            r[col + 1 + offset] -= factor * r[col];
        }
    }
    let mut x = [0.0; 4];
    for row in (0..size).rev() {
        let mut sum = r[row];
        for c in row + 1..size {
            sum -= m[row][c] * x[c];
        }
        x[row] = sum / m[row][row];
    }
    Some(x)
}

/// The Kronecker form: one linear system in the n (n + 1) / 2 entries of P on and
/// above the diagonal (the symmetry used: a quarter of the unknowns' cube of the full
/// form's work).
fn lyapunov_kronecker(a: &DMatrix<f64>, q: &DMatrix<f64>) -> Option<DMatrix<f64>> {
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
    let rms = |variance: f64| Statistic::Rms(variance.max(0.0).sqrt());
    let plain = delayed_variances(a, b, c, d, tracks, q)?;
    let outputs = (0..c.nrows())
        .map(|i| blocked[i].unwrap_or_else(|| rms(plain[i])))
        .collect();
    let weighted = weighted
        .iter()
        .map(|&(row, filter)| match blocked[row] {
            Some(s) => Some(s),
            None => {
                let (a, b, c, d) = filtered(a, b, c, d, row, filter);
                Some(rms(delayed_variances(&a, &b, &c, &d, tracks, q)?[0]))
            }
        })
        .collect::<Option<Vec<_>>>()?;
    Some(RoadStatistics { outputs, weighted })
}

/// The variance of each output of x' = A x + B zr, y = C x + D zr (A stable), whose road
/// inputs lie in `tracks`, in closed form. Per track, with its wheels k in the order of
/// their delays tau_k and v_k = A^-1 b_k, the deviation x~ = x + sum v_k zr(t - tau_k)
/// obeys x~' = A x~ + sum v_k w(t - tau_k), and with static gains g_k = D_k - C v_k
/// that sum to zero (a stationary output) y(t) = C x~ - sum g_k (zr(t) - zr(t - tau_k)):
/// y is the white velocity w through the kernel y(t) = int_0^inf h(s) w(t - s) ds,
/// h(s) = C e^(A (s - tau_i)) z_i + c_i between the delays tau_i and tau_i+1, where
/// z_i = sum over the wheels already reached of e^(A (tau_i - tau_k)) v_k and
/// c_i = -sum over the wheels not yet reached of g_k. Its variance q int h^2 ds is, per
/// stretch of length L, C G C' + 2 c_i C int_0^L e^(A u) du z_i + c_i^2 L with the
/// Gramian G = P - e^(A L) P e^(A' L), A P + P A' + z_i z_i' = 0, and for the last,
/// endless stretch C P C' (c = 0 there). The tracks are independent: they add.
fn delayed_variances(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    tracks: &[Track],
    q: f64,
) -> Option<DVector<f64>> {
    let (n, rows) = (a.nrows(), c.nrows());
    let lu = a.clone().lu();
    let quadratic = |p: &DMatrix<f64>| DVector::from_fn(rows, |r, _| (c.row(r) * p).dot(&c.row(r)));
    let mut total = DVector::zeros(rows);
    for track in tracks {
        let mut wheels = track.wheels.clone();
        wheels.sort_by(|x, y| x.1.total_cmp(&y.1));
        let v = wheels
            .iter()
            .map(|&(k, _)| lu.solve(&b.column(k).into_owned()))
            .collect::<Option<Vec<_>>>()?;
        let gains: Vec<DVector<f64>> = wheels
            .iter()
            .zip(&v)
            .map(|(&(k, _), v)| d.column(k) - c * v)
            .collect();
        let mut z = DVector::zeros(n);
        for (i, &(_, reached)) in wheels.iter().enumerate() {
            z += &v[i];
            let length = wheels.get(i + 1).map(|&(_, next)| next - reached);
            if length == Some(0.0) {
                continue;
            }
            let p = lyapunov(a, &(&z * z.transpose()))?;
            let Some(length) = length else {
                total += quadratic(&p);
                continue;
            };
            let (phi, integral) = stretch(a, &z, length)?;
            let held: DVector<f64> = -gains[i + 1..]
                .iter()
                .fold(DVector::zeros(rows), |s, g| s + g);
            let cross = c * &integral;
            total += quadratic(&(&p - &phi * &p * phi.transpose()))
                + DVector::from_fn(rows, |r, _| held[r] * (2.0 * cross[r] + held[r] * length));
            z = &phi * &z;
        }
    }
    Some(total * q)
}

/// e^(A L) and int_0^L e^(A u) du z, from one exponential of [[A, z], [0, 0]] L.
fn stretch(
    a: &DMatrix<f64>,
    z: &DVector<f64>,
    length: f64,
) -> Option<(DMatrix<f64>, DVector<f64>)> {
    let n = a.nrows();
    let mut block = DMatrix::zeros(n + 1, n + 1);
    block.view_mut((0, 0), (n, n)).copy_from(&(a * length));
    block.view_mut((0, n), (n, 1)).copy_from(&(z * length));
    let e = crate::numerics::expm::expm(&block)?;
    Some((
        e.view((0, 0), (n, n)).into_owned(),
        e.view((0, n), (n, 1)).column(0).into_owned(),
    ))
}

/// Output `row` passed through `filter`, as one system over the plant's inputs: the
/// filter's states after the plant's, fed by y = c x + d zr.
fn filtered(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    row: usize,
    filter: &Filter,
) -> (DMatrix<f64>, DMatrix<f64>, DMatrix<f64>, DMatrix<f64>) {
    let (n, m, inputs) = (a.nrows(), filter.order(), b.ncols());
    let mut big_a = DMatrix::zeros(n + m, n + m);
    big_a.view_mut((0, 0), (n, n)).copy_from(a);
    big_a.view_mut((n, n), (m, m)).copy_from(&filter.a);
    big_a
        .view_mut((n, 0), (m, n))
        .copy_from(&(&filter.b * c.row(row)));
    let mut big_b = DMatrix::zeros(n + m, inputs);
    big_b.view_mut((0, 0), (n, inputs)).copy_from(b);
    big_b
        .view_mut((n, 0), (m, inputs))
        .copy_from(&(&filter.b * d.row(row)));
    let mut big_c = DMatrix::zeros(1, n + m);
    big_c
        .view_mut((0, 0), (1, n))
        .copy_from(&(c.row(row) * filter.d));
    big_c
        .view_mut((0, n), (1, m))
        .copy_from(&filter.c.transpose());
    let big_d = d.row(row) * filter.d;
    (
        big_a,
        big_b,
        big_c,
        DMatrix::from_row_slice(1, inputs, big_d.as_slice()),
    )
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

    /// Bartels and Stewart against the Kronecker form on a plant with real and complex
    /// poles (1 x 1 and 2 x 2 Schur blocks), and its residual.
    #[test]
    fn bartels_stewart_agrees_with_the_kronecker_form() {
        let a = DMatrix::from_row_slice(
            5,
            5,
            &[
                0.0, 1.0, 0.0, 0.0, 0.0, -40.0, -3.0, 12.0, 0.0, 0.5, 0.0, 0.0, 0.0, 1.0, 0.0, 8.0,
                0.0, -900.0, -6.0, 0.0, 0.0, 0.0, 0.0, 0.0, -2.5,
            ],
        );
        let b = DMatrix::from_row_slice(5, 2, &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 0.3, 1.0, 0.0, 2.0]);
        let q = &b * b.transpose();
        let fast = lyapunov(&a, &q).expect("stable");
        let kronecker = lyapunov_kronecker(&a, &q).expect("stable");
        let scale = kronecker.amax();
        assert!(
            (&fast - &kronecker).amax() <= 1e-12 * scale,
            "{fast} vs {kronecker}"
        );
        let residual = &a * &fast + &fast * a.transpose() + &q;
        assert!(residual.amax() <= 1e-12 * (a.amax() * scale), "{residual}");
        assert!(schur_blocks(&a.clone().schur().unpack().1)
            .iter()
            .any(|&(_, size)| size == 2));
    }

    #[test]
    fn classes_step_by_four() {
        assert_eq!(class_density('A'), Some(16e-6));
        assert_eq!(class_density('c'), Some(256e-6));
        assert_eq!(class_density('H'), Some(16e-6 * 4f64.powi(7)));
        assert_eq!(class_density('I'), None);
    }
}
