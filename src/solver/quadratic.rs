//! Exact integrals of quadratic forms along the solution of w' = M w over a step:
//! for outputs y_k = c_k w, the integral of y_k^2 over [0, h] is w0' Q_k w0 with
//! Q_k = int_0^h e^{M' t} c_k' c_k e^{M t} dt, Van Loan's integral (docs/architecture.md):
//! ```text
//!   exp([ -M'  c'c ] tau)  =  [ F11  F12 ]      Q(tau) = F22' F12
//!       [  0    M  ]           [  0   F22 ]
//! ```
//! taken over a short tau = h / 2^s (where the growing block e^{-M' tau} stays
//! moderate) and doubled s times, Q(2 tau) = Q(tau) + Phi(tau)' Q(tau) Phi(tau), each
//! term positive semidefinite: no cancellation for a long step of a fast plant.
//! Also the largest |y| over the step: at the ends of sub-intervals short against the
//! fastest dynamics, and where y' changes sign inside one, located by Brent's method
//! on the exact solution.

#![forbid(unsafe_code)]

use super::SolverError;
use crate::numerics::expm::expm;
use crate::numerics::roots::brent;
use nalgebra::{DMatrix, DVector};

/// The integrals of one step size for a set of rows, kept as factors only: Q_k = F_k'
/// F_k to rounding, with F_k' the columns sqrt(lambda) v for the eigenpairs of Q_k
/// above 1e-18 of its largest (Q_k is n x n, F_k' n x its numerical rank). Every row's
/// factor sits side by side in one row-major n x R table, so that F w0 for all rows is
/// R-wide sums over the entries of w0 that are not zero (held inputs' slopes are).
#[derive(Debug, Clone)]
pub struct StepIntegrals {
    /// Row j holds entry j of every factor column, rows' columns one after the other.
    table: Vec<f64>,
    /// R, the factor columns of all rows together.
    width: usize,
    /// Where row k's columns start in a table row; the last entry is R.
    starts: Vec<usize>,
}

/// Eigenvalues of a form below this share of its largest are dropped from its factor:
/// what they hold is below the rounding of w0' Q w0 itself.
const FACTOR_CUTOFF: f64 = 1e-18;

/// F' for the factor F of a positive semidefinite Q, Q = F' F to rounding. The
/// eigenpairs are those of the equilibrated S Q S (S = diag(Q)^-1/2, unit diagonal), so
/// that each entry of w keeps its own precision whatever the units; F = F~ S^-1.
fn factor(q: &DMatrix<f64>) -> DMatrix<f64> {
    let n = q.nrows();
    let scale: Vec<f64> = (0..n)
        .map(|j| {
            let d = q[(j, j)];
            if d > 0.0 {
                1.0 / d.sqrt()
            } else {
                0.0
            }
        })
        .collect();
    let equilibrated = DMatrix::from_fn(n, n, |i, j| scale[i] * q[(i, j)] * scale[j]);
    let eigen = nalgebra::SymmetricEigen::new(equilibrated);
    let largest = eigen.eigenvalues.iter().fold(0.0f64, |m, v| m.max(*v));
    let kept: Vec<usize> = (0..n)
        .filter(|&i| eigen.eigenvalues[i] > FACTOR_CUTOFF * largest)
        .collect();
    DMatrix::from_fn(n, kept.len(), |j, r| {
        let i = kept[r];
        let unscale = if scale[j] > 0.0 { 1.0 / scale[j] } else { 0.0 };
        eigen.eigenvalues[i].sqrt() * eigen.eigenvectors[(j, i)] * unscale
    })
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

/// Most sub-intervals the maxima locate over one step: a step of 32,768 times the
/// fastest time scale. A longer one is refused rather than searched, so that a step's
/// work stays bounded whatever the parameters.
pub const MOST_MAXIMA_SUB_INTERVALS: usize = 16384;

/// How many sub-interval widths keep their exponential ([`SubIntervals`]).
const TRANSITION_SLOTS: usize = 8;

/// What [`MaximaRows::raise`] keeps between steps that cut themselves into
/// sub-intervals: e^{M t} for the widths t met (a function of M and t alone), and the
/// ends of the sub-interval at hand, so that such a step allocates nothing once its
/// width is known.
#[derive(Debug, Clone, Default)]
pub struct SubIntervals {
    transitions: Vec<(u64, DMatrix<f64>)>,
    start: DVector<f64>,
    end: DVector<f64>,
}

/// The sub-intervals of [`MaximaRows::raise`] over a step of `h` (|M| t <= 2 each), or
/// the error that says the step is too long for them.
pub fn maxima_sub_intervals(norm: f64, h: f64) -> Result<usize, SolverError> {
    let count = (norm * h / 2.0).ceil();
    if count.is_finite() && count <= MOST_MAXIMA_SUB_INTERVALS as f64 {
        Ok(count.max(1.0) as usize)
    } else {
        Err(SolverError::StepTooLong {
            h,
            time_scale: 1.0 / norm,
            most: 2 * MOST_MAXIMA_SUB_INTERVALS,
        })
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
        let factors: Vec<DMatrix<f64>> = forms.iter().map(factor).collect();
        let mut starts = vec![0];
        for f in &factors {
            starts.push(starts.last().copied().unwrap_or(0) + f.ncols());
        }
        let width = starts.last().copied().unwrap_or(0);
        let mut table = Vec::with_capacity(n * width);
        for j in 0..n {
            for f in &factors {
                table.extend(f.row(j).iter());
            }
        }
        Ok(StepIntegrals {
            table,
            width,
            starts,
        })
    }

    /// The integral of each y_k^2 over the step from w0 into `out`: |F_k w0|^2, with
    /// F w0 formed in `projection` (a buffer kept by the caller, so that a step
    /// allocates nothing).
    pub fn integrals(&self, w0: &[f64], projection: &mut Vec<f64>, out: &mut [f64]) {
        projection.clear();
        projection.resize(self.width, 0.0);
        for (row, &w) in self.table.chunks_exact(self.width.max(1)).zip(w0) {
            if w != 0.0 {
                for (p, f) in projection.iter_mut().zip(row) {
                    *p += f * w;
                }
            }
        }
        for (k, slot) in out.iter_mut().enumerate() {
            let columns = match (self.starts.get(k), self.starts.get(k + 1)) {
                (Some(&a), Some(&b)) => &projection[a..b],
                _ => &[],
            };
            *slot = columns.iter().map(|y| y * y).sum();
        }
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
    let fits = w0.len() == n && rows.iter().all(|c| c.len() == n);
    match series_intervals((m, norm), h, fits)? {
        Some(intervals) => integrate_by_series((m, norm), rows, w0, intervals, |_, _, _| {}),
        None => {
            let w = gramian(m, w0, h)?;
            Ok(rows.iter().map(|c| c.dot(&(&w * c)).max(0.0)).collect())
        }
    }
}

/// The sub-intervals (count, width) of a stretch of `h` on the Taylor series, after
/// the checks of a step; `None` when it is too long for the series.
fn series_intervals(
    (m, norm): (&DMatrix<f64>, f64),
    h: f64,
    fits: bool,
) -> Result<Option<(usize, f64)>, SolverError> {
    halving(m, h, fits)?;
    let count = sub_intervals(norm, h);
    let width = h / count as f64;
    Ok(series_converges(norm, width).then_some((count, width)))
}

/// The integrals of [`stretch_integrals`] and the peaks of [`MaximaRows::raise`] over
/// one stretch from w0 to w1, on one Taylor series per sub-interval: no exponential,
/// so a step length met for the first time costs a few matrix-vector products. `None`
/// when the stretch is too long for the series; then take the two apart.
pub fn stretch_series(
    system: &Propagator,
    maxima: &MaximaRows,
    (w0, w1): (&DVector<f64>, &DVector<f64>),
    h: f64,
    largest: &mut [f64],
) -> Result<Option<Vec<f64>>, SolverError> {
    let (m, norm) = (&system.dense, system.norm);
    let n = m.nrows();
    let fits = w0.len() == n && w1.len() == n && maxima.rows.iter().all(|c| c.len() == n);
    let Some((count, width)) = series_intervals((m, norm), h, fits)? else {
        return Ok(None);
    };
    maxima.raise_at(w0, largest);
    let totals = integrate_by_series(
        (m, norm),
        &maxima.rows,
        w0,
        (count, width),
        |j, start, end| {
            // The last sub-interval ends at the known w1.
            let end = if j + 1 == count { w1 } else { end };
            maxima.raise_inside((start, end), width, largest);
        },
    )?;
    Ok(Some(totals))
}

/// The integral of each (c_k w)^2 over `count` sub-intervals of `width` from w0, each
/// on its Taylor series (|M| width <= 2); `each(j, start, end)` sees sub-interval j's
/// ends.
fn integrate_by_series(
    (m, norm): (&DMatrix<f64>, f64),
    rows: &[DVector<f64>],
    w0: &DVector<f64>,
    (count, width): (usize, f64),
    mut each: impl FnMut(usize, &DVector<f64>, &DVector<f64>),
) -> Result<Vec<f64>, SolverError> {
    let n = m.nrows();
    let mut totals = vec![0.0; rows.len()];
    let mut w = w0.clone();
    let mut scaled = [0.0; TAYLOR_TERMS];
    let inverse: [f64; 2 * TAYLOR_TERMS] = std::array::from_fn(|k| 1.0 / (k + 1) as f64);
    for j in 0..count {
        // v_j = M^j w width^j / j!: then w(width) = sum v_j and y_k(s width) =
        // sum (c_k v_j) s^j.
        let terms = series_terms((m, norm), &w, width);
        let scaled = &mut scaled[..terms.len()];
        for (total, c) in totals.iter_mut().zip(rows) {
            for (b, v) in scaled.iter_mut().zip(&terms) {
                *b = c.dot(v);
            }
            // int_0^width y^2 = width sum_ij b_i b_j / (i + j + 1).
            let mut sum = 0.0;
            for (i, bi) in scaled.iter().enumerate() {
                let inner: f64 = scaled
                    .iter()
                    .zip(&inverse[i..])
                    .map(|(bj, inv)| bj * inv)
                    .sum();
                sum += bi * inner;
            }
            *total += width * sum.max(0.0);
        }
        let next = series_sum(&terms, n);
        each(j, &w, &next);
        w = next;
    }
    if totals.iter().all(|v| v.is_finite()) {
        Ok(totals)
    } else {
        Err(SolverError::NonFinite)
    }
}

/// Whether a sub-interval of `width` is short enough for the Taylor series of
/// [`series_terms`] (|M| t <= 2, with a rounding margin): [`sub_intervals`] makes it so
/// unless a step is longer than 4096 time scales.
fn series_converges(norm: f64, width: f64) -> bool {
    norm * width <= 2.0 * (1.0 + 1e-12)
}

/// w(t) from the terms of [`series_terms`].
fn series_sum(terms: &[DVector<f64>], n: usize) -> DVector<f64> {
    terms.iter().fold(DVector::zeros(n), |sum, v| sum + v)
}

/// The terms v_j = M^j w t^j / j! of w(t) = e^{M t} w for |M| t <= 2, up to the first
/// below 1e-17 of the motion's term v_1 once past 2 |M| t (the rest, a tail of a series
/// whose ratios are below 1/2 there, is smaller still), at most TAYLOR_TERMS. Measured
/// against v_1, not w: entries of w that do not move (a held command of thousands
/// beside states of millimetres) neither shorten the series nor make its length depend
/// on the moving entries' scale.
fn series_terms((m, norm): (&DMatrix<f64>, f64), w: &DVector<f64>, t: f64) -> Vec<DVector<f64>> {
    let past = (2.0 * norm * t).ceil() as usize;
    let mut terms = Vec::with_capacity(TAYLOR_TERMS);
    terms.push(w.clone());
    let mut motion = 0.0;
    for j in 1..TAYLOR_TERMS {
        let next = terms
            .last()
            .map_or_else(|| w.clone(), |v| m * v * (t / j as f64));
        if j == 1 {
            motion = next.amax();
        }
        let negligible = j > past && next.amax() <= 1e-17 * motion;
        terms.push(next);
        if negligible || motion == 0.0 {
            break;
        }
    }
    terms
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

/// Terms of the cheap bound that certifies a search unneeded: the cubic, then the tail.
const BOUND_TERMS: usize = 4;

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// What locating the largest |c_k w| over a step needs for one system w' = M w, kept
/// per mode: the rows c_k, their rates M' c_k, the Taylor rows ([`row_powers`]) of
/// those with a maximum wanted, and for these the row g_k = |c_k M^4| e^{|M| t_max}
/// (entries' magnitudes, t_max = 2 / ||M||_inf the longest sub-interval), with which
/// |the series' terms past the cubic| <= t^4 / 4! g_k |w| over a sub-interval of t.
#[derive(Debug, Clone)]
pub struct MaximaRows {
    pub rows: Vec<DVector<f64>>,
    rates: Vec<DVector<f64>>,
    powers: Vec<Vec<f64>>,
    tails: Vec<Vec<f64>>,
    wanted: Vec<bool>,
}

impl MaximaRows {
    pub fn new(system: &Propagator, rows: Vec<DVector<f64>>, wanted: &[bool]) -> Self {
        let m = &system.dense;
        let n = m.nrows();
        let wanted: Vec<bool> = (0..rows.len())
            .map(|k| wanted.get(k).copied().unwrap_or(false))
            .collect();
        let powers: Vec<Vec<f64>> = rows
            .iter()
            .zip(&wanted)
            .map(|(c, &on)| if on { row_powers(m, c) } else { Vec::new() })
            .collect();
        // |M| t_max has infinity norm 2: its exponential's series is summed to below
        // rounding in TAYLOR_TERMS terms, each a row times |M| t_max.
        let t_max = if system.norm > 0.0 {
            2.0 / system.norm
        } else {
            0.0
        };
        let magnitudes = m.map(|v| v.abs() * t_max);
        let tails = powers
            .iter()
            .map(|p| {
                let Some(row) = p.get(BOUND_TERMS * n..(BOUND_TERMS + 1) * n) else {
                    return Vec::new();
                };
                let mut term = DVector::from_iterator(n, row.iter().map(|v| v.abs()));
                let mut sum = term.clone();
                for j in 1..TAYLOR_TERMS {
                    term = magnitudes.tr_mul(&term) / j as f64;
                    sum += &term;
                }
                sum.iter().copied().collect()
            })
            .collect();
        MaximaRows {
            rates: rows.iter().map(|c| m.tr_mul(c)).collect(),
            rows,
            powers,
            tails,
            wanted,
        }
    }

    /// Raise `largest[k]` (on entry the running peaks, or 0) to the largest |c_k w(t)|
    /// over [0, h] from w0 to w1 = e^{M h} w0, for each row with a maximum wanted: at
    /// both ends, at the ends of [`maxima_sub_intervals`] (a step long against the
    /// dynamics), and where y' changes sign inside one. There y(t) = sum_j (c M^j w)
    /// t^j / j!; when its cubic's largest |value| plus the bound of the rest, g |w| t^4
    /// / 4! (g the kept |c M^4| e^{|M| t_max}), stays below the peak already held, the
    /// extremum cannot raise it and is not located; else Brent's method locates it on
    /// the series summed to below rounding. A step of more sub-intervals than
    /// [`MOST_MAXIMA_SUB_INTERVALS`] is refused: the work is bounded. Allocates only for
    /// a step of several sub-intervals.
    pub fn raise(
        &self,
        system: &Propagator,
        (w0, w1): (&DVector<f64>, &DVector<f64>),
        h: f64,
        largest: &mut [f64],
        across: &mut SubIntervals,
    ) -> Result<(), SolverError> {
        let count = maxima_sub_intervals(system.norm, h)?;
        let width = h / count as f64;
        self.raise_at(w0, largest);
        if count == 1 {
            self.raise_inside((w0, w1), width, largest);
            return Ok(());
        }
        // Each sub-interval is short against the dynamics: one exponential of its width,
        // kept per width, carries w from one to the next.
        let SubIntervals {
            transitions,
            start,
            end,
        } = across;
        let slot = match transitions
            .iter()
            .position(|(bits, _)| *bits == width.to_bits())
        {
            Some(slot) => slot,
            None => {
                let transition = expm(&(&system.dense * width)).ok_or(SolverError::NonFinite)?;
                if transitions.len() == TRANSITION_SLOTS {
                    transitions.remove(0);
                }
                transitions.push((width.to_bits(), transition));
                transitions.len() - 1
            }
        };
        let transition = &transitions[slot].1;
        start.clone_from(w0);
        if end.len() != w0.len() {
            *end = DVector::zeros(w0.len());
        }
        for j in 0..count {
            // The last sub-interval ends at the known w1.
            if j + 1 == count {
                end.clone_from(w1);
            } else {
                end.gemv(1.0, transition, start, 0.0);
            }
            self.raise_inside((start, end), width, largest);
            std::mem::swap(start, end);
        }
        Ok(())
    }

    /// Raise `largest[k]` to |c_k w| for each row with a maximum wanted.
    fn raise_at(&self, w: &DVector<f64>, largest: &mut [f64]) {
        for (k, c) in self.rows.iter().enumerate() {
            if self.wanted[k] {
                largest[k] = largest[k].max(dot(c.as_slice(), w.as_slice()).abs());
            }
        }
    }

    /// [`MaximaRows::raise`] over one sub-interval of `width` from w to next.
    fn raise_inside(
        &self,
        (w, next): (&DVector<f64>, &DVector<f64>),
        width: f64,
        largest: &mut [f64],
    ) {
        let n = w.len();
        let (ws, nexts) = (w.as_slice(), next.as_slice());
        for (k, c) in self.rows.iter().enumerate() {
            if !self.wanted[k] {
                continue;
            }
            largest[k] = largest[k].max(dot(c.as_slice(), nexts).abs());
            let (r0, r1) = (
                dot(self.rates[k].as_slice(), ws),
                dot(self.rates[k].as_slice(), nexts),
            );
            if r0 * r1 >= 0.0 {
                continue;
            }
            let powers = &self.powers[k];
            let a0 = dot(c.as_slice(), ws);
            let (a2, a3) = (
                dot(&powers[2 * n..3 * n], ws),
                dot(&powers[3 * n..4 * n], ws),
            );
            let reach: f64 = self.tails[k].iter().zip(ws).map(|(g, v)| g * v.abs()).sum();
            let tail = reach * width.powi(4) / 24.0;
            let bound = (cubic_largest([a0, r0, a2, a3], width) + tail) * (1.0 + 1e-9);
            if bound < largest[k] {
                continue;
            }
            // y(t) = sum a_j t^j / j!, y'(t) = sum a_(j+1) t^j / j!, a_j = c M^j w.
            let mut a = [0.0; TAYLOR_TERMS];
            for (aj, row) in a.iter_mut().zip(powers.chunks_exact(n)) {
                *aj = dot(row, ws);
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
            let horner =
                |p: &[f64; TAYLOR_TERMS], t: f64| p.iter().rev().fold(0.0, |sum, pj| sum * t + pj);
            let rate = |t: f64| horner(&rate_terms, t);
            let (t, _) = brent(rate, (0.0, r0), (width, r1), 1e-13 * width, 100);
            let value = horner(&value_terms, t).abs();
            if value.is_finite() {
                largest[k] = largest[k].max(value);
            }
        }
    }
}

/// The largest |p(t)| over [0, width] of the cubic p(t) = a0 + a1 t + a2 t^2 / 2 +
/// a3 t^3 / 6: at the ends and where p' = a1 + a2 t + a3 t^2 / 2 vanishes inside.
fn cubic_largest([a0, a1, a2, a3]: [f64; 4], width: f64) -> f64 {
    let p = |t: f64| a0 + t * (a1 + t * (a2 / 2.0 + t * a3 / 6.0));
    let mut largest = p(0.0).abs().max(p(width).abs());
    let mut candidate = |t: f64| {
        if t > 0.0 && t < width {
            largest = largest.max(p(t).abs());
        }
    };
    let (qa, qb, qc) = (a3 / 2.0, a2, a1);
    if qa == 0.0 {
        if qb != 0.0 {
            candidate(-qc / qb);
        }
    } else {
        let discriminant = qb * qb - 4.0 * qa * qc;
        if discriminant >= 0.0 {
            // The stable pair of roots: q = -(b + sign(b) sqrt(D)) / 2.
            let q = -0.5 * (qb + qb.signum() * discriminant.sqrt());
            candidate(q / qa);
            if q != 0.0 {
                candidate(qc / q);
            }
        }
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
            let mut exact = [0.0];
            integrals.integrals(w0.as_slice(), &mut Vec::new(), &mut exact);
            let exact = exact[0];
            assert!(
                (exact - simpson).abs() <= 1e-10 * simpson,
                "{h}: {exact} vs {simpson}"
            );
            let w1 = expm(&(&m * h)).expect("expm") * &w0;
            let system = Propagator::new(m.clone());
            let maxima = MaximaRows::new(&system, vec![c.clone()], &[true]);
            let mut peak = [0.0];
            maxima
                .raise(
                    &system,
                    (&w0, &w1),
                    h,
                    &mut peak,
                    &mut SubIntervals::default(),
                )
                .expect("raise");
            let peak = peak[0];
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

    /// A peak already held just above the interior maximum of a step leaves it there,
    /// and one just below is raised to it: the bound that lets the search be skipped
    /// never hides a larger value.
    #[test]
    fn a_held_peak_skips_the_search_only_when_the_step_cannot_exceed_it() {
        let (w, zeta) = (7.0f64, 0.1f64);
        let m = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * zeta * w]);
        let c = DVector::from_column_slice(&[1.0, 0.0]);
        let w0 = DVector::from_column_slice(&[0.3, 0.2]);
        let h = 0.03;
        let w1 = expm(&(&m * h)).expect("expm") * &w0;
        let system = Propagator::new(m.clone());
        let maxima = MaximaRows::new(&system, vec![c.clone()], &[true]);
        assert_eq!(sub_intervals(system.norm, h), 1);
        let sampled = (0..=100000)
            .map(|i| c.dot(&(expm(&(&m * (h * i as f64 / 100000.0))).expect("expm") * &w0)))
            .fold(0.0, f64::max);
        assert!(
            sampled > w0[0] + 1e-3 && sampled > w1[0] + 1e-3,
            "an interior peak"
        );
        for (held, expected) in [
            (sampled * (1.0 - 1e-7), sampled),
            (sampled * (1.0 + 1e-7), sampled * (1.0 + 1e-7)),
        ] {
            let mut peak = [held];
            maxima
                .raise(
                    &system,
                    (&w0, &w1),
                    h,
                    &mut peak,
                    &mut SubIntervals::default(),
                )
                .expect("raise");
            assert!(
                (peak[0] - expected).abs() < 1e-12,
                "held {held}: {} vs {expected}",
                peak[0]
            );
        }
    }
}
