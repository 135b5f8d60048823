//! ISO 2631-1 frequency weightings as analog filters in state space, so that a
//! weighted acceleration is stepped (and analysed) as exactly as the plant: the
//! standard defines each weighting in the Laplace domain as a product of a band limit
//! (a second-order high pass at f1 and low pass at f2, Q = 1/sqrt(2)), an
//! acceleration-velocity transition and an upward step. Owns those factors and their
//! series connection; no bilinear or other discrete approximation.

#![forbid(unsafe_code)]

use nalgebra::{DMatrix, DVector};
use std::f64::consts::{FRAC_1_SQRT_2, PI};

/// x' = A x + B u, y = C x + D u, single input and output.
#[derive(Debug, Clone, PartialEq)]
pub struct Filter {
    pub a: DMatrix<f64>,
    pub b: DVector<f64>,
    pub c: DVector<f64>,
    pub d: f64,
}

/// One factor (b2 s^2 + b1 s + b0) / (s^2 + a1 s + a0).
#[derive(Debug, Clone, Copy)]
struct Biquad {
    b: [f64; 3],
    a: [f64; 2],
}

impl Biquad {
    /// Controllable canonical form: x' = [0 1; -a0 -a1] x + [0; 1] u,
    /// y = [b0 - b2 a0, b1 - b2 a1] x + b2 u.
    fn filter(self) -> Filter {
        let [b2, b1, b0] = self.b;
        let [a1, a0] = self.a;
        Filter {
            a: DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -a0, -a1]),
            b: DVector::from_column_slice(&[0.0, 1.0]),
            c: DVector::from_column_slice(&[b0 - b2 * a0, b1 - b2 * a1]),
            d: b2,
        }
    }
}

impl Filter {
    /// This filter followed by `next`: u -> self -> next -> y.
    pub fn then(&self, next: &Filter) -> Filter {
        let (n1, n2) = (self.a.nrows(), next.a.nrows());
        let mut a = DMatrix::zeros(n1 + n2, n1 + n2);
        a.view_mut((0, 0), (n1, n1)).copy_from(&self.a);
        a.view_mut((n1, n1), (n2, n2)).copy_from(&next.a);
        a.view_mut((n1, 0), (n2, n1))
            .copy_from(&(&next.b * self.c.transpose()));
        let mut b = DVector::zeros(n1 + n2);
        b.rows_mut(0, n1).copy_from(&self.b);
        b.rows_mut(n1, n2).copy_from(&(&next.b * self.d));
        let mut c = DVector::zeros(n1 + n2);
        c.rows_mut(0, n1).copy_from(&(&self.c * next.d));
        c.rows_mut(n1, n2).copy_from(&next.c);
        Filter {
            a,
            b,
            c,
            d: self.d * next.d,
        }
    }

    /// The same filter with its states scaled by powers of two so that each state's
    /// row and column of A have similar sizes (Parlett and Reinsch's balancing): the
    /// canonical forms span w^2 ~ 4e5 at 100 Hz against 1, and an exponential of a
    /// plant with such a filter appended loses accuracy in the small entries. Powers of
    /// two make the scaling itself exact.
    pub fn balanced(&self) -> Filter {
        let (a, d) = crate::numerics::linear::balance(&self.a);
        Filter {
            a,
            b: self.b.component_div(&d),
            c: self.c.component_mul(&d),
            d: self.d,
        }
    }

    /// The states.
    pub fn order(&self) -> usize {
        self.a.nrows()
    }

    /// The frequency response at `f` Hz, as (real, imaginary): C (j w - A)^-1 B + D.
    pub fn response(&self, f: f64) -> (f64, f64) {
        let w = 2.0 * PI * f;
        let n = self.order();
        // (j w I - A) (xr + j xi) = B, as a real system of twice the size.
        let mut m = DMatrix::zeros(2 * n, 2 * n);
        m.view_mut((0, 0), (n, n)).copy_from(&(-&self.a));
        m.view_mut((n, n), (n, n)).copy_from(&(-&self.a));
        for i in 0..n {
            m[(i, n + i)] = -w;
            m[(n + i, i)] = w;
        }
        let mut rhs = DVector::zeros(2 * n);
        rhs.rows_mut(0, n).copy_from(&self.b);
        let Some(x) = m.lu().solve(&rhs) else {
            return (f64::NAN, f64::NAN);
        };
        let re = self.c.dot(&x.rows(0, n)) + self.d;
        let im = self.c.dot(&x.rows(n, n));
        (re, im)
    }
}

/// A weighting of acceleration driven by the velocity whose rate it weighs, so that
/// it can be appended to any mechanical plant without the plant's input rates or
/// element forces: with the weighting's own state x_w (fed by z''), the state
/// xi = x_w - B z' obeys xi' = A xi + A B z', and y = C xi, because a weighting of
/// relative degree 2 or more (Wk, Wd, We: the low pass alone gives two) has
/// D = C B = 0. The velocity is continuous through every switch of a piecewise plant
/// (and a stuck pair's constraint acts on accelerations), so xi needs no remapping.
#[derive(Debug, Clone, PartialEq)]
pub struct VelocityFed {
    pub a: DMatrix<f64>,
    /// A B: the column that the velocity z' feeds.
    pub input: DVector<f64>,
    pub c: DVector<f64>,
    /// B, for the start: xi(t0) = -B z'(t0) (the weighting at rest).
    b: DVector<f64>,
}

impl VelocityFed {
    /// A filter of this order that stays at rest whatever drives it: its states held
    /// at 0 and its output 0 (a weighting switched off keeps its place in the state).
    pub fn at_rest(&self) -> VelocityFed {
        let n = self.order();
        VelocityFed {
            a: DMatrix::zeros(n, n),
            input: DVector::zeros(n),
            c: DVector::zeros(n),
            b: DVector::zeros(n),
        }
    }

    /// The state at the start for the velocity z' there, with the weighting at rest
    /// (it has seen no acceleration before).
    pub fn start(&self, rate: f64) -> DVector<f64> {
        -(&self.b * rate)
    }

    pub fn order(&self) -> usize {
        self.a.nrows()
    }
}

impl Filter {
    /// This filter driven by the velocity instead of the acceleration; `None` unless
    /// its relative degree is at least 2 (D = 0 and C B vanishes to rounding, and is
    /// then dropped).
    pub fn velocity_fed(&self) -> Option<VelocityFed> {
        let size = self.c.abs().dot(&self.b.abs());
        let negligible = self.c.dot(&self.b).abs() <= 1e-12 * size;
        (self.d == 0.0 && negligible).then(|| VelocityFed {
            a: self.a.clone(),
            input: &self.a * &self.b,
            c: self.c.clone(),
            b: self.b.clone(),
        })
    }
}

/// The parameters of an ISO 2631-1 weighting [Hz and quality factors]; `None` for a
/// factor the weighting does not have.
#[derive(Debug, Clone, Copy)]
pub struct Weighting {
    pub f1: f64,
    pub f2: f64,
    /// (f3, f4, Q4): the acceleration-velocity transition.
    pub transition: Option<(f64, f64, f64)>,
    /// (f5, Q5, f6, Q6): the upward step.
    pub step: Option<(f64, f64, f64, f64)>,
}

/// Wk, vertical whole-body vibration (ISO 2631-1, Table 3).
pub const WK: Weighting = Weighting {
    f1: 0.4,
    f2: 100.0,
    transition: Some((12.5, 12.5, 0.63)),
    step: Some((2.37, 0.91, 3.35, 0.91)),
};

/// Wd, horizontal whole-body vibration (ISO 2631-1, Table 3).
pub const WD: Weighting = Weighting {
    f1: 0.4,
    f2: 100.0,
    transition: Some((2.0, 2.0, 0.63)),
    step: None,
};

/// We, rotational whole-body vibration (ISO 2631-1, Table 3): angular acceleration in,
/// weighted angular acceleration out.
pub const WE: Weighting = Weighting {
    f1: 0.4,
    f2: 100.0,
    transition: Some((1.0, 1.0, 0.63)),
    step: None,
};

impl Weighting {
    /// The weighting as a filter of order 6 or 8 (band limit, transition, step).
    pub fn filter(&self) -> Filter {
        let (w1, w2) = (2.0 * PI * self.f1, 2.0 * PI * self.f2);
        let q = FRAC_1_SQRT_2;
        let high_pass = Biquad {
            b: [1.0, 0.0, 0.0],
            a: [w1 / q, w1 * w1],
        };
        let low_pass = Biquad {
            b: [0.0, 0.0, w2 * w2],
            a: [w2 / q, w2 * w2],
        };
        let mut filter = high_pass.filter().then(&low_pass.filter());
        if let Some((f3, f4, q4)) = self.transition {
            let (w3, w4) = (2.0 * PI * f3, 2.0 * PI * f4);
            // (1 + s/w3) / (1 + s/(w4 Q4) + s^2/w4^2), times w4^2 / w4^2.
            let transition = Biquad {
                b: [0.0, w4 * w4 / w3, w4 * w4],
                a: [w4 / q4, w4 * w4],
            };
            filter = filter.then(&transition.filter());
        }
        if let Some((f5, q5, f6, q6)) = self.step {
            let (w5, w6) = (2.0 * PI * f5, 2.0 * PI * f6);
            // (1 + s/(w5 Q5) + s^2/w5^2) / (1 + s/(w6 Q6) + s^2/w6^2) (w5/w6)^2
            // = (s^2 + s w5/Q5 + w5^2) / (s^2 + s w6/Q6 + w6^2).
            let step = Biquad {
                b: [1.0, w5 / q5, w5 * w5],
                a: [w6 / q6, w6 * w6],
            };
            filter = filter.then(&step.filter());
        }
        filter
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The weighting written directly from the standard's factors, in complex numbers.
    fn direct(w: &Weighting, f: f64) -> f64 {
        let s = nalgebra::Complex::new(0.0, 2.0 * PI * f);
        let q = FRAC_1_SQRT_2;
        let (w1, w2) = (2.0 * PI * w.f1, 2.0 * PI * w.f2);
        let mut h =
            s * s / (s * s + s * w1 / q + w1 * w1) * (w2 * w2) / (s * s + s * w2 / q + w2 * w2);
        if let Some((f3, f4, q4)) = w.transition {
            let (w3, w4) = (2.0 * PI * f3, 2.0 * PI * f4);
            h *= (1.0 + s / w3) / (1.0 + s / (w4 * q4) + s * s / (w4 * w4));
        }
        if let Some((f5, q5, f6, q6)) = w.step {
            let (w5, w6) = (2.0 * PI * f5, 2.0 * PI * f6);
            h *= (1.0 + s / (w5 * q5) + s * s / (w5 * w5))
                / (1.0 + s / (w6 * q6) + s * s / (w6 * w6))
                * (w5 / w6).powi(2);
        }
        h.norm()
    }

    #[test]
    fn state_space_equals_the_factors_and_the_published_wk_value() {
        for weighting in [WK, WD, WE] {
            let filter = weighting.filter();
            for f in [0.1, 0.5, 1.0, 2.0, 4.0, 6.3, 8.0, 16.0, 40.0, 80.0, 250.0] {
                let (re, im) = filter.response(f);
                let magnitude = re.hypot(im);
                let expected = direct(&weighting, f);
                assert!(
                    (magnitude - expected).abs() <= 1e-12 * expected,
                    "{f} Hz: {magnitude} vs {expected}"
                );
            }
        }
        // ISO 8041's table: Wk = 1.054 at 6.3 Hz (to the table's three decimals).
        let (re, im) = WK.filter().response(6.3);
        assert!((re.hypot(im) - 1.054).abs() < 5e-4, "{}", re.hypot(im));
    }
}
