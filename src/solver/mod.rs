//! Exact steps of a linear time-invariant system x' = A x + B u over `[t, t + h]` with
//! the input linear in time, u(t + s) = u0 + s u1 (u1 = 0 is zero-order hold).
//!
//! One matrix exponential of Van Loan's augmented matrix gives the step:
//! ```text
//!       [ A  B  0 ]              [ Phi  G0  G1 ]
//!   M = [ 0  0  I ] ,  e^{M h} = [  0   I   hI ] ,  x(t+h) = Phi x + G0 u0 + G1 u1
//!       [ 0  0  0 ]              [  0   0   I  ]
//! ```
//! The step matrices are cached per step size, so a fixed-step run costs one small
//! matrix-vector product per step. Sizes are dynamic and every matrix lives on the
//! heap, so the full car's 30 x 30 exponential needs no big stack frame.

#![forbid(unsafe_code)]

pub mod events;
pub mod quadratic;

use crate::numerics::expm::expm_balanced_row_major;
use nalgebra::DMatrix;
use std::fmt;

/// Why a step could not be taken.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The step size is not a positive finite number.
    InvalidStepSize(f64),
    /// The matrix exponential or the stepped state is not finite.
    NonFinite,
    /// A and B do not fit together or the vectors do not fit them.
    Shape,
    /// The system matrices could not be built.
    System(String),
    /// A step spans more of the plant's fastest time scales than the running maxima
    /// locate over one step.
    StepTooLong {
        h: f64,
        time_scale: f64,
        most: usize,
    },
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::InvalidStepSize(h) => {
                write!(f, "step size {h} is not a positive finite number")
            }
            SolverError::NonFinite => f.write_str("the step result is not finite"),
            SolverError::Shape => f.write_str("the system matrices do not fit together"),
            SolverError::System(why) => write!(f, "cannot build the system matrices: {why}"),
            SolverError::StepTooLong { h, time_scale, most } => write!(
                f,
                "a step of {h} s spans {:.0} of the plant's fastest time scales ({time_scale:.3e} s), \
                 more than the {most} over which the running maxima are located: take shorter \
                 steps, or set statistics = false",
                h / time_scale
            ),
        }
    }
}

impl std::error::Error for SolverError {}

fn check_step(h: f64) -> Result<(), SolverError> {
    if h.is_finite() && h > 0.0 {
        Ok(())
    } else {
        Err(SolverError::InvalidStepSize(h))
    }
}

/// The size of the smallest leading block of states that the others do not feed (A's
/// upper right block zero), if there is one short of all states: a plant before the
/// weightings it drives, whether they are stepped or held.
fn leading_block(a: &DMatrix<f64>) -> Option<usize> {
    (1..a.nrows()).find(|&lead| feeds_none_before(a, lead))
}

/// Whether no state from `lead` on feeds one before it (A's upper right block zero).
fn feeds_none_before(a: &DMatrix<f64>, lead: usize) -> bool {
    let n = a.nrows();
    (0..lead).all(|i| (lead..n).all(|j| a[(i, j)] == 0.0))
}

/// The first `n` rows of e^{M h} for Van Loan's M over x' = A x + B u (with the
/// inputs' slopes when `ramped`), row-major, `n + m` or `n + 2 m` entries each.
fn exponential_rows(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    h: f64,
    ramped: bool,
) -> Result<Vec<f64>, SolverError> {
    let (n, m) = (a.nrows(), b.ncols());
    let k = if ramped { n + 2 * m } else { n + m };
    let mut augmented = vec![0.0; k * k];
    for i in 0..n {
        for j in 0..n {
            augmented[i * k + j] = a[(i, j)] * h;
        }
        for j in 0..m {
            augmented[i * k + n + j] = b[(i, j)] * h;
        }
    }
    if ramped {
        for j in 0..m {
            augmented[(n + j) * k + n + m + j] = h;
        }
    }
    let mut exponential = expm_balanced_row_major(k, &augmented).ok_or(SolverError::NonFinite)?;
    exponential.truncate(n * k);
    Ok(exponential)
}

/// The discrete-time step of one step size `h`, stored as the rows of [Phi G0 G1]
/// (or [Phi G0] until a step with input slopes needs G1), so that one dot product
/// per state with z = (x, u0, u1) gives x(t + h). Only the states that move are stored,
/// over the columns of z they read: a state whose rows of A and B are zero (a
/// weighting switched off) keeps its value, and nothing computes it.
#[derive(Debug, Clone, PartialEq)]
pub struct StepMatrices {
    pub step_size: f64,
    states: usize,
    inputs: usize,
    ramped: bool,
    /// The states that move, and the columns of z their rows read.
    moving: Vec<usize>,
    read: Vec<usize>,
    /// Row-major, a row of `read.len()` entries per moving state.
    rows: Vec<f64>,
}

impl StepMatrices {
    /// The step matrices of x' = A x + B u for step size `h`; with `ramped` also G1
    /// (Van Loan's larger exponential), else only Phi and G0 from e^{[A B; 0 0] h}.
    pub fn new(
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        h: f64,
        ramped: bool,
    ) -> Result<Self, SolverError> {
        Self::driving(a, b, h, ramped, 0)
    }

    /// [`StepMatrices::new`] for a plant whose last `weightings` states are weightings
    /// it drives (the comfort filter): the plant's rows come from its own exponential,
    /// so they are the same bits whether the weightings are stepped or held.
    pub fn driving(
        a: &DMatrix<f64>,
        b: &DMatrix<f64>,
        h: f64,
        ramped: bool,
        weightings: usize,
    ) -> Result<Self, SolverError> {
        check_step(h)?;
        let n = a.nrows();
        let m = b.ncols();
        if !a.is_square() || b.nrows() != n {
            return Err(SolverError::Shape);
        }
        let k = if ramped { n + 2 * m } else { n + m };
        let held: Vec<bool> = (0..n)
            .map(|i| (0..n).all(|j| a[(i, j)] == 0.0) && (0..m).all(|j| b[(i, j)] == 0.0))
            .collect();
        let lead = match n.checked_sub(weightings) {
            Some(plant) if weightings > 0 && plant > 0 && feeds_none_before(a, plant) => {
                Some(plant)
            }
            _ => leading_block(a),
        };
        // Dense rows of [Phi G0 G1], `k` entries each.
        let mut full = match lead {
            // A plant before weightings that are all held: the plant's exponential alone.
            Some(lead) if held[lead..].iter().all(|&h| h) => vec![0.0; n * k],
            _ => exponential_rows(a, b, h, ramped)?,
        };
        // The leading block (the plant before the weightings it drives) takes its rows
        // from its own exponential: they are then the same bits whether the weightings
        // run or are held, and the whole one's scaling, which suits its fastest part,
        // costs them nothing. The weightings keep the whole one's.
        if let Some(lead) = lead {
            let sub = a.view((0, 0), (lead, lead)).into_owned();
            let sub_b = b.rows(0, lead).into_owned();
            let own = exponential_rows(&sub, &sub_b, h, ramped)?;
            let own_k = own.len() / lead;
            for (row, own_row) in full.chunks_exact_mut(k).zip(own.chunks_exact(own_k)) {
                row.fill(0.0);
                row[..lead].copy_from_slice(&own_row[..lead]);
                row[n..].copy_from_slice(&own_row[lead..]);
            }
        }
        let moving: Vec<usize> = (0..n).filter(|&i| !held[i]).collect();
        let mut read: Vec<usize> = (0..k)
            .filter(|&j| moving.iter().any(|&i| full[i * k + j] != 0.0))
            .collect();
        // Gathering z by index pays only when it leaves out a good share of the columns.
        if read.len() * 4 > k * 3 {
            read = (0..k).collect();
        }
        let mut rows = Vec::with_capacity(moving.len() * read.len());
        for &i in &moving {
            rows.extend(read.iter().map(|&j| full[i * k + j]));
        }
        Ok(StepMatrices {
            step_size: h,
            states: n,
            inputs: m,
            ramped,
            moving,
            read,
            rows,
        })
    }

    fn columns(&self) -> usize {
        if self.ramped {
            self.states + 2 * self.inputs
        } else {
            self.states + self.inputs
        }
    }

    /// Row `i` of [Phi G0 G1], split into its state columns and its input columns.
    fn row_into(&self, i: usize, states: &mut [f64], inputs: &mut [f64]) {
        states.fill(0.0);
        inputs.fill(0.0);
        if i < states.len() && !self.moving.contains(&i) {
            states[i] = 1.0;
        }
        let width = self.read.len();
        if let Some(r) = self.moving.iter().position(|&s| s == i) {
            for (&j, &v) in self.read.iter().zip(&self.rows[r * width..(r + 1) * width]) {
                match j.checked_sub(self.states) {
                    None => states[j] = v,
                    Some(input) => inputs[input] = v,
                }
            }
        }
    }

    fn block(&self, first_column: usize, width: usize) -> DMatrix<f64> {
        let columns = self.columns();
        let mut dense = vec![0.0; columns];
        DMatrix::from_fn(self.states, width, |i, j| {
            let (states, inputs) = dense.split_at_mut(self.states);
            self.row_into(i, states, inputs);
            dense[first_column + j]
        })
    }

    /// The state transition e^{A h}.
    pub fn phi(&self) -> DMatrix<f64> {
        self.block(0, self.states)
    }

    /// The response to the input held at its start value over the step.
    pub fn g0(&self) -> DMatrix<f64> {
        self.block(self.states, self.inputs)
    }

    /// The response to the input's slope over the step, when computed.
    pub fn g1(&self) -> Option<DMatrix<f64>> {
        self.ramped
            .then(|| self.block(self.states + self.inputs, self.inputs))
    }

    /// x(t + h) into `next` from z = (x(t), u0, u1) (u1 ignored unless ramped; ask
    /// for ramped matrices when a slope is nonzero).
    #[inline]
    pub fn apply(&self, z: &[f64], next: &mut [f64]) {
        let n = next.len().min(z.len());
        next[..n].copy_from_slice(&z[..n]);
        let width = self.read.len();
        if width == 0 {
            return;
        }
        let dense = width == self.columns();
        for (&i, row) in self.moving.iter().zip(self.rows.chunks_exact(width)) {
            let value = if dense {
                row.iter().zip(z).map(|(s, v)| s * v).sum()
            } else {
                row.iter()
                    .zip(&self.read)
                    .map(|(s, &j)| s * z.get(j).copied().unwrap_or(0.0))
                    .sum()
            };
            if let Some(slot) = next.get_mut(i) {
                *slot = value;
            }
        }
    }
}

/// How many step sizes the cache remembers: most masters use one step size, or a
/// regular one and a shorter last one; one that cycles through up to eight pays each
/// size's exponential once. A slot holds matrices only once a step has used it.
const CACHE_SLOTS: usize = 8;

/// Step matrices cached per step size (by its exact bits). The system matrices are
/// asked for only on a miss, so the cache need not keep them.
#[derive(Debug, Clone, Default)]
pub struct StepCache {
    /// At most CACHE_SLOTS, grown one at a time: an instance with one step size keeps
    /// one.
    slots: Vec<StepMatrices>,
    /// The slot a new size takes once all are in use.
    next_slot: usize,
    /// The system's trailing weighting states ([`StepMatrices::driving`]).
    weightings: usize,
}

/// Builds (A, B) on a cache miss.
pub type SystemResult = Result<(DMatrix<f64>, DMatrix<f64>), SolverError>;

impl StepCache {
    /// The cache of a system whose last `weightings` states are weightings it drives.
    pub fn driving(weightings: usize) -> Self {
        StepCache {
            weightings,
            ..StepCache::default()
        }
    }

    /// The step matrices for `h` (with G1 when `ramped`), from the cache or computed
    /// from `system()` = (A, B).
    #[inline]
    pub fn matrices(
        &mut self,
        h: f64,
        ramped: bool,
        system: impl FnOnce() -> SystemResult,
    ) -> Result<&StepMatrices, SolverError> {
        let hit = self
            .slots
            .iter()
            .position(|m| m.step_size.to_bits() == h.to_bits() && (!ramped || m.ramped));
        let slot = match hit {
            Some(slot) => slot,
            None => self.fill(h, ramped, system)?,
        };
        self.slots.get(slot).ok_or(SolverError::NonFinite)
    }

    /// A new step size: compute its matrices into a slot. Out of line: it is rare.
    #[cold]
    #[inline(never)]
    fn fill(
        &mut self,
        h: f64,
        ramped: bool,
        system: impl FnOnce() -> SystemResult,
    ) -> Result<usize, SolverError> {
        check_step(h)?;
        let (a, b) = system()?;
        let step = StepMatrices::driving(&a, &b, h, ramped, self.weightings)?;
        // Replace the same step size's held-only entry, if there is one.
        let same = self
            .slots
            .iter()
            .position(|m| m.step_size.to_bits() == h.to_bits());
        let slot = match same {
            Some(slot) => slot,
            None if self.slots.len() < CACHE_SLOTS => {
                self.slots.reserve_exact(1);
                self.slots.push(step);
                self.next_slot = self.slots.len() % CACHE_SLOTS;
                return Ok(self.slots.len() - 1);
            }
            None => self.next_slot,
        };
        let entry = self.slots.get_mut(slot).ok_or(SolverError::Shape)?;
        *entry = step;
        self.next_slot = (slot + 1) % CACHE_SLOTS;
        Ok(slot)
    }

    /// x(t + h) into `next`, exactly, from z = (x, u0, u1); `ramped` when any slope
    /// in u1 is nonzero. On error `next` holds nothing meaningful.
    #[inline]
    pub fn step(
        &mut self,
        system: impl FnOnce() -> SystemResult,
        z: &[f64],
        ramped: bool,
        h: f64,
        next: &mut [f64],
    ) -> Result<(), SolverError> {
        self.matrices(h, ramped, system)?.apply(z, next);
        if next.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(SolverError::NonFinite)
        }
    }
}

/// A linear system that keeps its own A and B beside the step cache: for analyses,
/// tests and benchmarks, where memory per instance does not matter.
#[derive(Debug, Clone)]
pub struct ExactStepper {
    a: DMatrix<f64>,
    b: DMatrix<f64>,
    cache: StepCache,
    z: Vec<f64>,
}

impl ExactStepper {
    pub fn new(a: DMatrix<f64>, b: DMatrix<f64>) -> Self {
        let z = vec![0.0; a.nrows() + 2 * b.ncols()];
        ExactStepper {
            a,
            b,
            cache: StepCache::default(),
            z,
        }
    }

    /// x(t + h) exactly for the state x, input start u0 and slope u1.
    pub fn step(
        &mut self,
        x: &[f64],
        u0: &[f64],
        u1: &[f64],
        h: f64,
    ) -> Result<Vec<f64>, SolverError> {
        let (n, m) = (self.a.nrows(), self.b.ncols());
        if x.len() != n || u0.len() != m || u1.len() != m {
            return Err(SolverError::Shape);
        }
        self.z[..n].copy_from_slice(x);
        self.z[n..n + m].copy_from_slice(u0);
        self.z[n + m..].copy_from_slice(u1);
        let ramped = u1.iter().any(|&v| v != 0.0);
        let mut next = vec![0.0; n];
        let (a, b) = (&self.a, &self.b);
        self.cache
            .step(|| Ok((a.clone(), b.clone())), &self.z, ramped, h, &mut next)?;
        Ok(next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn m(rows: usize, cols: usize, values: &[f64]) -> DMatrix<f64> {
        DMatrix::from_row_slice(rows, cols, values)
    }

    #[test]
    fn first_order_lag_matches_closed_form() {
        // x' = -x/tau + u/tau: x(h) = e^{-h/tau} x0 + (1 - e^{-h/tau}) u0
        // + (h - tau (1 - e^{-h/tau})) u1.
        let tau = 0.3;
        let h = 0.07;
        let mut stepper = ExactStepper::new(m(1, 1, &[-1.0 / tau]), m(1, 1, &[1.0 / tau]));
        let x = stepper.step(&[2.0], &[0.5], &[3.0], h).expect("valid step");
        let decay = (-h / tau).exp();
        let expected = decay * 2.0 + (1.0 - decay) * 0.5 + (h - tau * (1.0 - decay)) * 3.0;
        assert!((x[0] - expected).abs() < 1e-15, "{} vs {expected}", x[0]);
    }

    #[test]
    fn undamped_oscillator_matches_rotation() {
        // x'' = -w^2 x + u: Phi is a rotation; G0 = [(1 - cos wh)/w^2, sin(wh)/w].
        let w = 7.0;
        let h = 0.2;
        let a = m(2, 2, &[0.0, 1.0, -w * w, 0.0]);
        let b = m(2, 1, &[0.0, 1.0]);
        let step = StepMatrices::new(&a, &b, h, true).expect("valid step");
        let held = StepMatrices::new(&a, &b, h, false).expect("valid step");
        assert!(
            (held.phi() - step.phi()).abs().max() < 1e-15
                && (held.g0() - step.g0()).abs().max() < 1e-15
        );
        assert!(held.g1().is_none());
        let (s, c) = (w * h).sin_cos();
        let phi = step.phi();
        let g0 = step.g0();
        assert!((phi[(0, 0)] - c).abs() < 1e-14);
        assert!((phi[(0, 1)] - s / w).abs() < 1e-14);
        assert!((phi[(1, 0)] + w * s).abs() < 1e-13);
        assert!((g0[(0, 0)] - (1.0 - c) / (w * w)).abs() < 1e-15);
        assert!((g0[(1, 0)] - s / w).abs() < 1e-15);
        // G1 for x: integral of (1 - cos ws)/w^2 over [0, h] = (h - sin(wh)/w)/w^2.
        let g1 = step.g1().expect("ramped has G1");
        assert!((g1[(0, 0)] - (h - s / w) / (w * w)).abs() < 1e-15);
    }

    #[test]
    fn cache_reuses_and_replaces_step_sizes() {
        let mut stepper = ExactStepper::new(m(1, 1, &[-1.0]), m(1, 1, &[1.0]));
        let first = stepper.step(&[1.0], &[0.0], &[0.0], 0.1).expect("step");
        for h in [0.2, 0.3, 0.4, 0.5, 0.1] {
            stepper.step(&[1.0], &[0.0], &[0.0], h).expect("step");
        }
        assert_eq!(
            stepper.step(&[1.0], &[0.0], &[0.0], 0.1).expect("step"),
            first
        );
        assert!((first[0] - (-0.1f64).exp()).abs() < 1e-15);
        // Two step sizes closer than any tolerance each get their own matrices.
        let h = 0.1 * (1.0 + 1e-9);
        let near = stepper.step(&[1.0], &[0.0], &[0.0], h).expect("step");
        assert!((near[0] - (-h).exp()).abs() < 1e-15);
        assert_ne!(near, first);
    }

    #[test]
    fn bad_step_sizes_and_shapes_are_refused() {
        let mut stepper = ExactStepper::new(m(1, 1, &[-1.0]), m(1, 1, &[1.0]));
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                stepper.step(&[0.0], &[0.0], &[0.0], h),
                Err(SolverError::InvalidStepSize(_))
            ));
        }
        assert_eq!(
            stepper.step(&[0.0, 1.0], &[0.0], &[0.0], 0.1),
            Err(SolverError::Shape)
        );
        let unstable =
            ExactStepper::new(m(1, 1, &[1e4]), m(1, 1, &[1.0])).step(&[1.0], &[0.0], &[0.0], 1.0);
        assert_eq!(unstable, Err(SolverError::NonFinite));
    }
}
