//! The linear-quadratic regulator of an active quarter car (`suspension analyze
//! --lqr`): the gains K of the Controller's state feedback Fa = -K x, for the state
//! x = (susp_defl, vs, tire_defl, vu) = (Zs - Zu, Zs', Zu - Zr, Zu') with the road
//! velocity Zr' as the disturbance, minimising
//!
//!   J = integral of acc_s^2 + q_travel susp_defl^2 + q_tire tire_defl^2 + r Fa^2 dt.
//!
//! acc_s = (-Ks x1 - Bs (x2 - x4) + Fa) / Ms feeds Fa through, so the cost has a cross
//! term. Owns the plant in those coordinates, the cost, and the continuous algebraic
//! Riccati equation, solved by Newton-Kleinman from the passive car (K = 0 is
//! stabilising: the passive car is stable), each step one Lyapunov equation.

#![forbid(unsafe_code)]

use super::quarter_car::AnalysisError;
use super::random_road::lyapunov;
use crate::models::quarter_car::equations::Parameters;
use crate::numerics::linear::{self, C64};
use nalgebra::{DMatrix, DVector};

/// The weights of the cost, in SI units: q_travel and q_tire in s^-4 (a metre of
/// travel against a m/s2 of body acceleration), r in kg^-2 (a newton of force).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    pub travel: f64,
    pub tire: f64,
    pub force: f64,
}

impl Default for Weights {
    /// Comfort first, with the travel and the tire deflection held to what a passive
    /// car of the default parameters shows on a rough road (about 1 cm and 4 mm RMS
    /// for 1.3 m/s2): q = 1e4 and 1e5, and a small price on force.
    fn default() -> Self {
        Weights {
            travel: 1e4,
            tire: 1e5,
            force: 1e-8,
        }
    }
}

/// The regulator: the problem and its solution.
#[derive(Debug, Clone)]
pub struct Regulator {
    /// x' = A x + B Fa + G Zr'.
    pub a: DMatrix<f64>,
    pub b: DVector<f64>,
    pub g: DVector<f64>,
    /// The cost x' Q x + 2 x' N Fa + R Fa^2.
    pub q: DMatrix<f64>,
    pub n: DVector<f64>,
    pub r: f64,
    /// The Riccati solution and the gains, in the order of x.
    pub p: DMatrix<f64>,
    pub gains: [f64; 4],
    /// The eigenvalues of A - B K.
    pub closed_loop: Vec<C64>,
    pub iterations: usize,
    /// The largest entry of the Riccati residual, relative to the largest of Q and
    /// A'P + PA.
    pub residual: f64,
}

/// The names of the state, as the Controller's gain parameters follow them.
pub const STATE: [&str; 4] = ["susp_defl", "vs", "tire_defl", "vu"];

/// The quarter car in the regulator's coordinates.
fn plant(p: &Parameters) -> (DMatrix<f64>, DVector<f64>, DVector<f64>) {
    let (ms, mu, ks, bs, kt, bt) = (p.ms, p.mu, p.ks, p.bs, p.kt, p.bt);
    #[rustfmt::skip]
    let a = DMatrix::from_row_slice(4, 4, &[
        0.0, 1.0, 0.0, -1.0,
        -ks / ms, -bs / ms, 0.0, bs / ms,
        0.0, 0.0, 0.0, 1.0,
        ks / mu, bs / mu, -kt / mu, -(bs + bt) / mu,
    ]);
    let b = DVector::from_column_slice(&[0.0, 1.0 / ms, 0.0, -1.0 / mu]);
    let g = DVector::from_column_slice(&[0.0, 0.0, -1.0, bt / mu]);
    (a, b, g)
}

/// Newton-Kleinman: give up after this many steps, converged below this change.
const MAX_ITERATIONS: usize = 60;
const CONVERGED: f64 = 1e-14;

/// The regulator for the quarter car `p` and the weights `w`.
pub fn regulator(p: &Parameters, w: &Weights) -> Result<Regulator, AnalysisError> {
    let bad = |name: &str, v: f64| AnalysisError(format!("{name} = {v} must be finite and >= 0"));
    for (name, v) in [
        ("q_travel", w.travel),
        ("q_tire", w.tire),
        ("r_force", w.force),
    ] {
        if !(v.is_finite() && v >= 0.0) {
            return Err(bad(name, v));
        }
    }
    let (a, b, g) = plant(p);
    // acc_s = c x + d Fa.
    let c = DVector::from_column_slice(&[-p.ks / p.ms, -p.bs / p.ms, 0.0, p.bs / p.ms]);
    let d = 1.0 / p.ms;
    let mut q = &c * c.transpose();
    q[(0, 0)] += w.travel;
    q[(2, 2)] += w.tire;
    let n = &c * d;
    let r = d * d + w.force;
    let problem = Problem {
        a: &a,
        b: &b,
        q: &q,
        n: &n,
        r,
    };
    let (p_solution, k, iterations) = newton_kleinman(&problem)?;
    let closed = &a - &b * k.transpose();
    let closed_loop = linear::eigenvalues(&closed)
        .ok_or_else(|| AnalysisError("the closed loop's eigenvalues did not converge".into()))?;
    let gains = [k[0], k[1], k[2], k[3]];
    let residual = riccati_residual(&problem, &p_solution);
    Ok(Regulator {
        a,
        b,
        g,
        q,
        n,
        r,
        p: p_solution,
        gains,
        closed_loop,
        iterations,
        residual,
    })
}

/// The regulator problem: x' = A x + B Fa at the cost x' Q x + 2 x' N Fa + R Fa^2.
#[derive(Clone, Copy)]
struct Problem<'a> {
    a: &'a DMatrix<f64>,
    b: &'a DVector<f64>,
    q: &'a DMatrix<f64>,
    n: &'a DVector<f64>,
    r: f64,
}

/// A'P + PA - (PB + N) R^-1 (B'P + N') + Q, relative to the size of its terms.
fn riccati_residual(problem: &Problem, p: &DMatrix<f64>) -> f64 {
    let Problem { a, b, q, n, r } = *problem;
    let pb_n = p * b + n;
    let lyapunov_part = a.transpose() * p + p * a;
    let res = &lyapunov_part - &pb_n * pb_n.transpose() / r + q;
    let scale = q.amax().max(lyapunov_part.amax());
    res.amax() / scale
}

/// Solve the Riccati equation from K = 0: each step, P of the closed loop A - B K
/// with the cost Q - N K - K'N' + K' R K, then K = R^-1 (B'P + N').
fn newton_kleinman(
    problem: &Problem,
) -> Result<(DMatrix<f64>, DVector<f64>, usize), AnalysisError> {
    let Problem { a, b, q, n, r } = *problem;
    let size = a.nrows();
    let mut k = DVector::zeros(size);
    let mut previous: Option<DMatrix<f64>> = None;
    for iteration in 1..=MAX_ITERATIONS {
        let closed = a - b * k.transpose();
        let nk = n * k.transpose();
        let cost = q - &nk - nk.transpose() + &k * k.transpose() * r;
        // lyapunov solves M P + P M' + C = 0: M = closed'.
        let p = lyapunov(&closed.transpose(), &cost).ok_or_else(|| {
            AnalysisError("a Lyapunov equation of the iteration is singular".into())
        })?;
        let p = (&p + p.transpose()) * 0.5;
        k = (p.transpose() * b + n) / r;
        if let Some(before) = &previous {
            if (&p - before).amax() <= CONVERGED * p.amax() {
                return Ok((p, k, iteration));
            }
        }
        previous = Some(p);
    }
    Err(AnalysisError(format!(
        "the Riccati iteration did not converge in {MAX_ITERATIONS} steps"
    )))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_default_regulator_solves_its_riccati_equation_and_is_stable() {
        let reg = regulator(&Parameters::default(), &Weights::default()).expect("solved");
        assert!(reg.residual < 1e-10, "{}", reg.residual);
        assert!(reg.closed_loop.iter().all(|l| l.re < 0.0));
        assert!(reg.iterations < 30, "{}", reg.iterations);
    }

    #[test]
    fn negative_weights_are_refused_by_name() {
        let w = Weights {
            tire: -1.0,
            ..Weights::default()
        };
        let e = regulator(&Parameters::default(), &w).expect_err("refused");
        assert!(e.0.starts_with("q_tire"), "{}", e.0);
    }
}
