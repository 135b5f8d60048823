//! Exact integrals of quadratic forms along the solution of w' = M w over a step:
//! for outputs y_k = c_k w, the integral of y_k^2 over [0, h] is w0' Q_k w0 with
//! Q_k = int_0^h e^{M' t} c_k' c_k e^{M t} dt, Van Loan's integral (DESIGN.md):
//! ```text
//!   exp([ -M'  c'c ] tau)  =  [ F11  F12 ]      Q(tau) = F22' F12
//!       [  0    M  ]           [  0   F22 ]
//! ```
//! taken over a short tau = h / 2^s (where the growing block e^{-M' tau} stays
//! moderate) and doubled s times, Q(2 tau) = Q(tau) + Phi(tau)' Q(tau) Phi(tau), each
//! term positive semidefinite: no cancellation for a long step of a fast plant.
//! Also the largest |y| over the step: at the ends of sub-intervals short against the
//! fastest dynamics, and where y' changes sign inside one, located by Brent's method
//! on the exact solution. Over many steps of one size the integrals add up as
//! trace(Q_k sum of w0 w0'), so they can wait until they are read.

#![forbid(unsafe_code)]

use super::SolverError;
use crate::numerics::expm::expm;
use crate::numerics::roots::brent;
use nalgebra::{DMatrix, DVector};

/// The integrals of one step size for a set of rows.
#[derive(Debug, Clone)]
pub struct StepIntegrals {
    /// Q_k, one per row asked for.
    pub forms: Vec<DMatrix<f64>>,
}

/// The infinity norm of M: a bound on its eigenvalues' size (the callers that step
/// often keep it per system).
pub fn norm_inf(m: &DMatrix<f64>) -> f64 {
    m.row_iter()
        .map(|r| r.iter().map(|v| v.abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// Most sub-intervals of one step (a step of 4096 times the fastest time scale).
const MOST_SUB_INTERVALS: f64 = 4096.0;

/// Sub-intervals of a step of `h` short against the fastest dynamics (|M| t <= 2, with
/// `norm` = [`norm_inf`] of M): 1 for the short steps of a usual run.
pub fn sub_intervals(norm: f64, h: f64) -> usize {
    let size = norm * h;
    if size.is_finite() {
        (size / 2.0).ceil().clamp(1.0, MOST_SUB_INTERVALS) as usize
    } else {
        1
    }
}

/// Check a step of `h` on M (the vectors fit: `fits`) and halve it s times, to
/// tau = h / 2^s with |M tau| <= 1/2: (s, tau).
fn halving(m: &DMatrix<f64>, h: f64, fits: bool) -> Result<(i32, f64), SolverError> {
    if !(h.is_finite() && h > 0.0) {
        return Err(SolverError::InvalidStepSize(h));
    }
    if !m.is_square() || !fits {
        return Err(SolverError::Shape);
    }
    let size = norm_inf(m) * h;
    if !size.is_finite() {
        return Err(SolverError::NonFinite);
    }
    let doublings = if size > 0.5 {
        (size / 0.5).log2().ceil().min(60.0) as i32
    } else {
        0
    };
    Ok((doublings, h / 2f64.powi(doublings)))
}

impl StepIntegrals {
    /// Q_k for each row c_k, over a step of `h`.
    pub fn new(m: &DMatrix<f64>, rows: &[DVector<f64>], h: f64) -> Result<Self, SolverError> {
        let n = m.nrows();
        let (doublings, tau) = halving(m, h, rows.iter().all(|c| c.len() == n))?;
        let short = expm(&(m * tau)).ok_or(SolverError::NonFinite)?;
        let mut forms = Vec::with_capacity(rows.len());
        for c in rows {
            let mut van_loan = DMatrix::zeros(2 * n, 2 * n);
            van_loan
                .view_mut((0, 0), (n, n))
                .copy_from(&(-m.transpose() * tau));
            van_loan
                .view_mut((0, n), (n, n))
                .copy_from(&(c * c.transpose() * tau));
            van_loan.view_mut((n, n), (n, n)).copy_from(&(m * tau));
            let f = expm(&van_loan).ok_or(SolverError::NonFinite)?;
            let f12 = f.view((0, n), (n, n));
            let mut q = short.transpose() * f12;
            let mut phi = short.clone();
            for _ in 0..doublings {
                q = &q + phi.transpose() * &q * &phi;
                phi = &phi * &phi;
            }
            // Symmetric by construction; keep it so to the last bit.
            forms.push((&q + q.transpose()) * 0.5);
        }
        if !forms.iter().all(|q| q.iter().all(|v| v.is_finite())) {
            return Err(SolverError::NonFinite);
        }
        Ok(StepIntegrals { forms })
    }

    /// The integral of y_k^2 over the step from w0.
    pub fn integral(&self, k: usize, w0: &DVector<f64>) -> f64 {
        self.forms
            .get(k)
            .map_or(0.0, |q| w0.dot(&(q * w0)).max(0.0))
    }

    /// The sum of the integrals of y_k^2 over steps from the w0 whose outer products
    /// sum to `outer`: trace(Q_k outer).
    pub fn trace_with(&self, k: usize, outer: &DMatrix<f64>) -> f64 {
        self.forms
            .get(k)
            .map_or(0.0, |q| q.component_mul(outer).sum().max(0.0))
    }
}

/// The integrals of (c_k w)^2 over a stretch of `h` from w0 for every row c_k, for a
/// stretch whose length is not seen again (an event's): on each sub-interval short
/// against the dynamics (|M| t <= 2) the solution is its Taylor series
/// w(t) = sum_j M^j w t^j / j!, summed to below rounding, and the square of
/// y = sum_j a_j t^j / j! integrates term by term. No exponential: a few matrix-vector
/// products per sub-interval, where Van Loan's form would take one exponential of
/// twice the size. Steps longer than 4096 time scales take [`gramian`].
pub fn stretch_integrals(
    (m, norm): (&DMatrix<f64>, f64),
    rows: &[DVector<f64>],
    w0: &DVector<f64>,
    h: f64,
) -> Result<Vec<f64>, SolverError> {
    let n = m.nrows();
    halving(m, h, w0.len() == n && rows.iter().all(|c| c.len() == n))?;
    let count = sub_intervals(norm, h);
    let width = h / count as f64;
    if norm * width > 2.0 * (1.0 + 1e-12) {
        let w = gramian(m, w0, h)?;
        return Ok(rows.iter().map(|c| c.dot(&(&w * c)).max(0.0)).collect());
    }
    let mut totals = vec![0.0; rows.len()];
    let mut w = w0.clone();
    let mut scaled = vec![0.0; TAYLOR_TERMS];
    for _ in 0..count {
        // v_j = M^j w width^j / j!: then w(width) = sum v_j and y_k(s width) =
        // sum (c_k v_j) s^j.
        let mut terms = Vec::with_capacity(TAYLOR_TERMS);
        terms.push(w.clone());
        for j in 1..TAYLOR_TERMS {
            let next = terms
                .last()
                .map_or_else(|| w.clone(), |v| m * v * (width / j as f64));
            terms.push(next);
        }
        for (total, c) in totals.iter_mut().zip(rows) {
            for (b, v) in scaled.iter_mut().zip(&terms) {
                *b = c.dot(v);
            }
            // int_0^width y^2 = width sum_ij b_i b_j / (i + j + 1).
            let mut sum = 0.0;
            for (i, bi) in scaled.iter().enumerate() {
                for (j, bj) in scaled.iter().enumerate() {
                    sum += bi * bj / (i + j + 1) as f64;
                }
            }
            *total += width * sum.max(0.0);
        }
        w = terms.iter().fold(DVector::zeros(n), |acc, v| acc + v);
    }
    if totals.iter().all(|v| v.is_finite()) {
        Ok(totals)
    } else {
        Err(SolverError::NonFinite)
    }
}

/// W = int_0^h e^{M t} w0 w0' e^{M' t} dt for one start w0, so that the integral of
/// (c w)^2 over the stretch is c W c' for every row c at once: one exponential of twice
/// the size for all rows, for a stretch whose length is not seen again (an event's).
/// Van Loan's form over tau = h / 2^s, doubled: W(2 tau) = W + Phi W Phi'.
pub fn gramian(m: &DMatrix<f64>, w0: &DVector<f64>, h: f64) -> Result<DMatrix<f64>, SolverError> {
    let n = m.nrows();
    let (doublings, tau) = halving(m, h, w0.len() == n)?;
    let mut van_loan = DMatrix::zeros(2 * n, 2 * n);
    van_loan.view_mut((0, 0), (n, n)).copy_from(&(m * tau));
    van_loan
        .view_mut((0, n), (n, n))
        .copy_from(&(w0 * w0.transpose() * tau));
    van_loan
        .view_mut((n, n), (n, n))
        .copy_from(&(-m.transpose() * tau));
    let f = expm(&van_loan).ok_or(SolverError::NonFinite)?;
    let mut phi = f.view((0, 0), (n, n)).into_owned();
    let mut w = f.view((0, n), (n, n)) * phi.transpose();
    for _ in 0..doublings {
        w = &w + &phi * &w * phi.transpose();
        phi = &phi * &phi;
    }
    let w = (&w + w.transpose()) * 0.5;
    if w.iter().all(|v| v.is_finite()) {
        Ok(w)
    } else {
        Err(SolverError::NonFinite)
    }
}

/// A system w' = M w with its infinity norm, kept together by a caller that steps
/// often.
#[derive(Debug, Clone)]
pub struct Propagator {
    pub dense: DMatrix<f64>,
    pub norm: f64,
}

impl Propagator {
    pub fn new(dense: DMatrix<f64>) -> Self {
        Propagator {
            norm: norm_inf(&dense),
            dense,
        }
    }
}

/// The Taylor coefficients' rows of output c: c, c M, c M^2, ... (as columns (M')^j c'),
/// TAYLOR_TERMS of them in one buffer, term j at j n: then y's coefficients at any w are
/// dot products, and locating a maximum costs no product by M.
pub fn row_powers(m: &DMatrix<f64>, c: &DVector<f64>) -> Vec<f64> {
    let n = c.len();
    let mut list = Vec::with_capacity(TAYLOR_TERMS * n);
    let mut row = c.clone();
    for _ in 0..TAYLOR_TERMS {
        list.extend(row.iter());
        row = m.tr_mul(&row);
    }
    list
}

/// Taylor terms kept for the solution inside a sub-interval (|M| t <= 2 there, so the
/// first term left out is below 2^31 / 31! ~ 1e-25 of the sum's size).
const TAYLOR_TERMS: usize = 31;

/// The largest |c_k w(t)| over [0, h] from w0 to w1 = e^{M h} w0 for each row c_k that
/// is `wanted` (0 for the others), with `rates[k]` = M' c_k: at both ends, at the ends
/// of [`sub_intervals`] (when the step is long against the dynamics), and where y'
/// changes sign inside one, located by Brent's method on the solution's Taylor series
/// there, y(t) = sum_j (c M^j w) t^j / j!, summed to below rounding.
pub fn largest_magnitude(
    system: &Propagator,
    rows: &[DVector<f64>],
    rates: &[DVector<f64>],
    powers: &[Vec<f64>],
    wanted: &[bool],
    (w0, w1): (&DVector<f64>, &DVector<f64>),
    h: f64,
) -> Vec<f64> {
    let (m, norm) = (&system.dense, system.norm);
    let count = sub_intervals(norm, h);
    let width = h / count as f64;
    let sub = if count > 1 { expm(&(m * width)) } else { None };
    let mut largest: Vec<f64> = rows
        .iter()
        .zip(wanted)
        .map(|(c, &on)| if on { c.dot(w0).abs() } else { 0.0 })
        .collect();
    let taylor = norm * width <= 2.0 * (1.0 + 1e-12);
    let mut w = w0.clone();
    for j in 0..count {
        // The last sub-interval ends at the known w1.
        let next = match &sub {
            Some(sub) if j + 1 < count => sub * &w,
            _ => w1.clone(),
        };
        for (k, c) in rows.iter().enumerate() {
            if !wanted[k] {
                continue;
            }
            largest[k] = largest[k].max(c.dot(&next).abs());
            let (r0, r1) = (rates[k].dot(&w), rates[k].dot(&next));
            if r0 * r1 < 0.0 {
                // y(t) = sum a_j t^j / j!, y'(t) = sum a_(j+1) t^j / j!, a_j = c M^j w.
                let n = w.len();
                let mut a = [0.0; TAYLOR_TERMS];
                for (aj, row) in a.iter_mut().zip(powers[k].chunks_exact(n)) {
                    *aj = row.iter().zip(w.as_slice()).map(|(ri, wi)| ri * wi).sum();
                }
                // As polynomials in t (a_(j+from) / j!), evaluated by Horner's rule.
                let polynomial = |from: usize| {
                    let mut p = [0.0; TAYLOR_TERMS];
                    let mut factorial = 1.0;
                    for (j, (pj, aj)) in p.iter_mut().zip(&a[from..]).enumerate() {
                        if j > 0 {
                            factorial *= j as f64;
                        }
                        *pj = aj / factorial;
                    }
                    p
                };
                let (value_terms, rate_terms) = (polynomial(0), polynomial(1));
                let horner = |p: &[f64; TAYLOR_TERMS], t: f64| {
                    p.iter().rev().fold(0.0, |sum, pj| sum * t + pj)
                };
                let series = |t: f64, from: usize| {
                    horner(if from == 0 { &value_terms } else { &rate_terms }, t)
                };
                let value = if taylor {
                    let (t, _) =
                        brent(|t| series(t, 1), (0.0, r0), (width, r1), 1e-13 * width, 100);
                    series(t, 0).abs()
                } else {
                    // A sub-interval still long (a step of more than 4096 time scales):
                    // the exponential itself at each trial point.
                    let at = |t: f64, row: &DVector<f64>| match expm(&(m * t)) {
                        Some(e) => row.dot(&(e * &w)),
                        None => f64::NAN,
                    };
                    let (t, _) = brent(
                        |t| at(t, &rates[k]),
                        (0.0, r0),
                        (width, r1),
                        1e-13 * width,
                        100,
                    );
                    at(t, c).abs()
                };
                if value.is_finite() {
                    largest[k] = largest[k].max(value);
                }
            }
        }
        w = next;
    }
    largest
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A decaying oscillator x'' = -w^2 x - 2 z w x': the integral of x^2 against a fine
    /// Simpson rule on the closed form, and the maximum against a dense sampling.
    #[test]
    fn oscillator_integral_and_peak_match_the_closed_form() {
        let (w, zeta) = (7.0f64, 0.1f64);
        let m = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * zeta * w]);
        let c = DVector::from_column_slice(&[1.0, 0.0]);
        let w0 = DVector::from_column_slice(&[0.3, -1.1]);
        let wd = w * (1.0 - zeta * zeta).sqrt();
        let x = |t: f64| {
            let (a, b) = (0.3, (-1.1 + zeta * w * 0.3) / wd);
            (-zeta * w * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
        };
        for h in [1e-3, 0.05, 0.8, 3.0] {
            let integrals = StepIntegrals::new(&m, std::slice::from_ref(&c), h).expect("integrals");
            let steps = 20000;
            let dt = h / steps as f64;
            let simpson: f64 = (0..=steps)
                .map(|i| {
                    let weight = if i == 0 || i == steps {
                        1.0
                    } else if i % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    weight * x(i as f64 * dt).powi(2)
                })
                .sum::<f64>()
                * dt
                / 3.0;
            let exact = integrals.integral(0, &w0);
            assert!(
                (exact - simpson).abs() <= 1e-10 * simpson,
                "{h}: {exact} vs {simpson}"
            );
            let rate = m.transpose() * &c;
            let w1 = expm(&(&m * h)).expect("expm") * &w0;
            let peak = largest_magnitude(
                &Propagator::new(m.clone()),
                std::slice::from_ref(&c),
                std::slice::from_ref(&rate),
                &[row_powers(&m, &c)],
                &[true],
                (&w0, &w1),
                h,
            )[0];
            let w = gramian(&m, &w0, h).expect("gramian");
            assert!(
                (c.dot(&(&w * &c)) - exact).abs() <= 1e-10 * exact,
                "{h}: gramian"
            );
            let sampled = (0..=200000)
                .map(|i| x(h * i as f64 / 200000.0).abs())
                .fold(0.0, f64::max);
            assert!(
                peak >= sampled - 1e-12 && peak - sampled < 1e-9,
                "{h}: {peak} vs {sampled}"
            );
        }
    }
}
