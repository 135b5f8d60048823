//! Exact steps of a linear time-invariant system x' = A x + B u over `[t, t + h]` with
//! the input linear in time, u(t + s) = u0 + s u1 (u1 = 0 is zero-order hold).
//!
//! One matrix exponential of Van Loan's augmented matrix gives the step:
//! ```text
//!       [ A  B  0 ]              [ Phi  G0  G1 ]
//!   M = [ 0  0  I ] ,  e^{M h} = [  0   I   hI ] ,  x(t+h) = Phi x + G0 u0 + G1 u1
//!       [ 0  0  0 ]              [  0   0   I  ]
//! ```
//! The step matrices are cached per step size, so a fixed-step run costs a few small
//! matrix-vector products per step.

pub mod expm;

use nalgebra::{SMatrix, SVector};
use std::fmt;

/// Why a step could not be taken.
#[derive(Debug, Clone, PartialEq)]
pub enum SolverError {
    /// The step size is not a positive finite number.
    InvalidStepSize(f64),
    /// The matrix exponential or the stepped state is not finite.
    NonFinite,
}

impl fmt::Display for SolverError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SolverError::InvalidStepSize(h) => {
                write!(f, "step size {h} is not a positive finite number")
            }
            SolverError::NonFinite => f.write_str("the step result is not finite"),
        }
    }
}

impl std::error::Error for SolverError {}

/// The discrete-time step of one step size `h`.
#[derive(Debug, Clone, PartialEq)]
pub struct StepMatrices<const N: usize, const M: usize> {
    pub step_size: f64,
    /// State transition e^{A h}.
    pub phi: SMatrix<f64, N, N>,
    /// Response to the input held at its start value over the step.
    pub g0: SMatrix<f64, N, M>,
    /// Response to the input's slope over the step; computed only once a step with a
    /// slope needs it (the held-input exponential is of a smaller matrix).
    pub g1: Option<SMatrix<f64, N, M>>,
}

fn check_step(h: f64) -> Result<(), SolverError> {
    if h.is_finite() && h > 0.0 {
        Ok(())
    } else {
        Err(SolverError::InvalidStepSize(h))
    }
}

impl<const N: usize, const M: usize> StepMatrices<N, M> {
    /// Phi and G0 from e^{[A B; 0 0] h}; `K` = N + M (checked when compiled).
    pub fn held<const K: usize>(
        a: &SMatrix<f64, N, N>,
        b: &SMatrix<f64, N, M>,
        h: f64,
    ) -> Result<Self, SolverError> {
        const { assert!(K == N + M, "K must be N + M") };
        check_step(h)?;
        let mut augmented = SMatrix::<f64, K, K>::zeros();
        augmented.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * h));
        augmented.fixed_view_mut::<N, M>(0, N).copy_from(&(b * h));
        let exponential = expm::expm(&augmented).ok_or(SolverError::NonFinite)?;
        Ok(StepMatrices {
            step_size: h,
            phi: exponential.fixed_view::<N, N>(0, 0).into_owned(),
            g0: exponential.fixed_view::<N, M>(0, N).into_owned(),
            g1: None,
        })
    }

    /// Phi, G0 and G1 from Van Loan's e^{[A B 0; 0 0 I; 0 0 0] h}; `K` = N + 2 M.
    pub fn ramped<const K: usize>(
        a: &SMatrix<f64, N, N>,
        b: &SMatrix<f64, N, M>,
        h: f64,
    ) -> Result<Self, SolverError> {
        const { assert!(K == N + 2 * M, "K must be N + 2 M") };
        check_step(h)?;
        let mut augmented = SMatrix::<f64, K, K>::zeros();
        augmented.fixed_view_mut::<N, N>(0, 0).copy_from(&(a * h));
        augmented.fixed_view_mut::<N, M>(0, N).copy_from(&(b * h));
        for j in 0..M {
            augmented[(N + j, N + M + j)] = h;
        }
        let exponential = expm::expm(&augmented).ok_or(SolverError::NonFinite)?;
        Ok(StepMatrices {
            step_size: h,
            phi: exponential.fixed_view::<N, N>(0, 0).into_owned(),
            g0: exponential.fixed_view::<N, M>(0, N).into_owned(),
            g1: Some(exponential.fixed_view::<N, M>(0, N + M).into_owned()),
        })
    }

    /// x(t + h) for the state x(t), input start value u0 and input slope u1 (the slope
    /// term needs `g1`; without it a nonzero slope is ignored, so ask `ramped`).
    #[inline]
    pub fn apply(
        &self,
        x: &SVector<f64, N>,
        u0: &SVector<f64, M>,
        u1: &SVector<f64, M>,
    ) -> SVector<f64, N> {
        let held = self.phi * x + self.g0 * u0;
        match &self.g1 {
            Some(g1) => held + g1 * u1,
            None => held,
        }
    }
}

/// How many step sizes the cache remembers: masters use one step size, or a regular
/// one and a shorter last one.
const CACHE_SLOTS: usize = 2;

/// Step matrices cached per step size (by its exact bits). The system matrices are
/// asked for only on a miss, so the cache need not keep them. `HELD` = N + M and
/// `RAMPED` = N + 2 M are the sizes of the two augmented matrices.
#[derive(Debug, Clone)]
pub struct StepCache<const N: usize, const M: usize, const HELD: usize, const RAMPED: usize> {
    slots: [Option<StepMatrices<N, M>>; CACHE_SLOTS],
    next_slot: usize,
}

impl<const N: usize, const M: usize, const HELD: usize, const RAMPED: usize> Default
    for StepCache<N, M, HELD, RAMPED>
{
    fn default() -> Self {
        StepCache {
            slots: std::array::from_fn(|_| None),
            next_slot: 0,
        }
    }
}

impl<const N: usize, const M: usize, const HELD: usize, const RAMPED: usize>
    StepCache<N, M, HELD, RAMPED>
{
    /// The step matrices for `h` (with G1 when `ramped`), from the cache or computed
    /// from `system()` = (A, B).
    #[inline]
    pub fn matrices(
        &mut self,
        h: f64,
        ramped: bool,
        system: impl FnOnce() -> (SMatrix<f64, N, N>, SMatrix<f64, N, M>),
    ) -> Result<&StepMatrices<N, M>, SolverError> {
        let hit = self.slots.iter().position(|entry| {
            entry.as_ref().is_some_and(|m| {
                m.step_size.to_bits() == h.to_bits() && (!ramped || m.g1.is_some())
            })
        });
        let slot = match hit {
            Some(slot) => slot,
            None => self.fill(h, ramped, system)?,
        };
        self.slots[slot].as_ref().ok_or(SolverError::NonFinite)
    }

    /// A new step size: compute its matrices into a slot. Out of line, so that the
    /// hot path keeps a small stack frame (the augmented matrices are large).
    #[cold]
    #[inline(never)]
    fn fill(
        &mut self,
        h: f64,
        ramped: bool,
        system: impl FnOnce() -> (SMatrix<f64, N, N>, SMatrix<f64, N, M>),
    ) -> Result<usize, SolverError> {
        let (a, b) = system();
        let step = if ramped {
            StepMatrices::ramped::<RAMPED>(&a, &b, h)?
        } else {
            StepMatrices::held::<HELD>(&a, &b, h)?
        };
        // Replace the same step size's held-only entry, if there is one.
        let slot = self
            .slots
            .iter()
            .position(|e| {
                e.as_ref()
                    .is_some_and(|m| m.step_size.to_bits() == h.to_bits())
            })
            .unwrap_or(self.next_slot);
        self.slots[slot] = Some(step);
        self.next_slot = (slot + 1) % CACHE_SLOTS;
        Ok(slot)
    }

    /// x(t + h) exactly; errors leave nothing changed and report why.
    #[inline]
    pub fn step(
        &mut self,
        system: impl FnOnce() -> (SMatrix<f64, N, N>, SMatrix<f64, N, M>),
        x: &SVector<f64, N>,
        u0: &SVector<f64, M>,
        u1: &SVector<f64, M>,
        h: f64,
    ) -> Result<SVector<f64, N>, SolverError> {
        let ramped = u1.iter().any(|&v| v != 0.0);
        let next = self.matrices(h, ramped, system)?.apply(x, u0, u1);
        if next.iter().all(|v| v.is_finite()) {
            Ok(next)
        } else {
            Err(SolverError::NonFinite)
        }
    }
}

/// A linear system that keeps its own A and B beside the step cache: for analyses,
/// tests and benchmarks, where memory per instance does not matter.
#[derive(Debug, Clone)]
pub struct ExactStepper<const N: usize, const M: usize, const HELD: usize, const RAMPED: usize> {
    a: SMatrix<f64, N, N>,
    b: SMatrix<f64, N, M>,
    cache: StepCache<N, M, HELD, RAMPED>,
}

impl<const N: usize, const M: usize, const HELD: usize, const RAMPED: usize>
    ExactStepper<N, M, HELD, RAMPED>
{
    pub fn new(a: SMatrix<f64, N, N>, b: SMatrix<f64, N, M>) -> Self {
        ExactStepper {
            a,
            b,
            cache: StepCache::default(),
        }
    }

    /// x(t + h) exactly.
    pub fn step(
        &mut self,
        x: &SVector<f64, N>,
        u0: &SVector<f64, M>,
        u1: &SVector<f64, M>,
        h: f64,
    ) -> Result<SVector<f64, N>, SolverError> {
        let (a, b) = (self.a, self.b);
        self.cache.step(|| (a, b), x, u0, u1, h)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix1, Matrix2, Matrix2x1, Vector1};

    #[test]
    fn first_order_lag_matches_closed_form() {
        // x' = -x/tau + u/tau: x(h) = e^{-h/tau} x0 + (1 - e^{-h/tau}) u0
        // + (h - tau (1 - e^{-h/tau})) u1.
        let tau = 0.3;
        let h = 0.07;
        let step =
            StepMatrices::ramped::<3>(&Matrix1::new(-1.0 / tau), &Matrix1::new(1.0 / tau), h)
                .expect("valid step");
        let decay = (-h / tau).exp();
        let x = step.apply(&Vector1::new(2.0), &Vector1::new(0.5), &Vector1::new(3.0));
        let expected = decay * 2.0 + (1.0 - decay) * 0.5 + (h - tau * (1.0 - decay)) * 3.0;
        assert!((x[0] - expected).abs() < 1e-15, "{} vs {expected}", x[0]);
    }

    #[test]
    fn undamped_oscillator_matches_rotation() {
        // x'' = -w^2 x + u: Phi is a rotation; G0 = [(1 - cos wh)/w^2, sin(wh)/w].
        let w = 7.0;
        let h = 0.2;
        let a = Matrix2::new(0.0, 1.0, -w * w, 0.0);
        let b = Matrix2x1::new(0.0, 1.0);
        let step = StepMatrices::ramped::<4>(&a, &b, h).expect("valid step");
        let held = StepMatrices::held::<3>(&a, &b, h).expect("valid step");
        assert!(
            (held.phi - step.phi).abs().max() < 1e-15 && (held.g0 - step.g0).abs().max() < 1e-15
        );
        let (s, c) = (w * h).sin_cos();
        assert!((step.phi[(0, 0)] - c).abs() < 1e-14);
        assert!((step.phi[(0, 1)] - s / w).abs() < 1e-14);
        assert!((step.phi[(1, 0)] + w * s).abs() < 1e-13);
        assert!((step.g0[(0, 0)] - (1.0 - c) / (w * w)).abs() < 1e-15);
        assert!((step.g0[(1, 0)] - s / w).abs() < 1e-15);
        // G1 for x: integral of (1 - cos ws)/w^2 over [0, h] = (h - sin(wh)/w)/w^2.
        let g1 = step.g1.expect("ramped has G1");
        assert!((g1[(0, 0)] - (h - s / w) / (w * w)).abs() < 1e-15);
    }

    #[test]
    fn cache_reuses_and_replaces_step_sizes() {
        let mut stepper = ExactStepper::<1, 1, 2, 3>::new(Matrix1::new(-1.0), Matrix1::new(1.0));
        let x = Vector1::new(1.0);
        let u = Vector1::new(0.0);
        let first = stepper.step(&x, &u, &u, 0.1).expect("step");
        for h in [0.2, 0.3, 0.4, 0.5, 0.1] {
            stepper.step(&x, &u, &u, h).expect("step");
        }
        assert_eq!(stepper.step(&x, &u, &u, 0.1).expect("step"), first);
        assert!((first[0] - (-0.1f64).exp()).abs() < 1e-15);
    }

    #[test]
    fn bad_step_sizes_are_refused() {
        let mut stepper = ExactStepper::<1, 1, 2, 3>::new(Matrix1::new(-1.0), Matrix1::new(1.0));
        let v = Vector1::new(0.0);
        for h in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            assert!(matches!(
                stepper.step(&v, &v, &v, h),
                Err(SolverError::InvalidStepSize(_))
            ));
        }
        let unstable = ExactStepper::<1, 1, 2, 3>::new(Matrix1::new(1e4), Matrix1::new(1.0)).step(
            &Vector1::new(1.0),
            &v,
            &v,
            1.0,
        );
        assert_eq!(unstable, Err(SolverError::NonFinite));
    }
}
