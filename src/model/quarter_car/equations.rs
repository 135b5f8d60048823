//! The quarter car's parameters and its state-space realisation.
//!
//! Upward positive, displacements from static equilibrium (seeds 1 and 2, corrected):
//! ```text
//! Ms zs'' = Ks (zu - zs) + Bs (zu' - zs') + Fa
//! Mu zu'' = Kt (zr - zu) + Bt (zr' - zu') - Ks (zu - zs) - Bs (zu' - zs') - Fa
//! ```
//! The tire damper Bt acts on the road's velocity zr'. To keep the realisation free of
//! input derivatives the fourth state is w = vu - (Bt/Mu) zr: then x' = A x + B u
//! holds with u = (zr, Fa), and a jump of zr between steps moves vu by Bt/Mu times
//! the jump, the impulse the tire damper passes. With Bt = 0 (the seeds), w = vu.

use super::ModelError;
use nalgebra::{SMatrix, SVector};

/// Number of states: zs, vs, zu, w = vu - (Bt/Mu) zr.
pub const STATES: usize = 4;
/// Number of inputs: zr, Fa.
pub const INPUTS: usize = 2;
/// Number of outputs, in the order of [`OUTPUT_NAMES`].
pub const OUTPUTS: usize = 10;

pub const STATE_NAMES: [&str; STATES] = ["zs", "vs", "zu", "vu - (Bt/Mu) zr"];
pub const INPUT_NAMES: [&str; INPUTS] = ["zr", "Fa"];
pub const OUTPUT_NAMES: [&str; OUTPUTS] = [
    "zs",
    "zu",
    "vs",
    "vu",
    "acc_s",
    "acc_u",
    "susp_defl",
    "tire_defl",
    "susp_force",
    "tire_force",
];

/// Physical parameters, named as in the seeds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Parameters {
    /// Sprung mass Ms [kg] (body corner).
    pub ms: f64,
    /// Unsprung mass Mu [kg] (wheel, tire, axle share).
    pub mu: f64,
    /// Suspension spring stiffness Ks [N/m].
    pub ks: f64,
    /// Suspension damping coefficient Bs [N.s/m].
    pub bs: f64,
    /// Tire vertical stiffness Kt [N/m].
    pub kt: f64,
    /// Tire damping coefficient Bt [N.s/m]; 0 in the seeds.
    pub bt: f64,
}

impl Default for Parameters {
    /// A typical passenger-car corner (see the README for the source).
    fn default() -> Self {
        Parameters {
            ms: 250.0,
            mu: 35.0,
            ks: 16_000.0,
            bs: 1_500.0,
            kt: 160_000.0,
            bt: 0.0,
        }
    }
}

/// The realisation x' = A x + B u, y = C x + D u + E u' with x = (zs, vs, zu, w),
/// u = (zr, Fa) and y as in [`OUTPUT_NAMES`]. E carries the tire damper's action on
/// the road velocity zr' in the outputs acc_u and tire_force.
#[derive(Debug, Clone, PartialEq)]
pub struct StateSpace {
    pub a: SMatrix<f64, STATES, STATES>,
    pub b: SMatrix<f64, STATES, INPUTS>,
    pub c: SMatrix<f64, OUTPUTS, STATES>,
    pub d: SMatrix<f64, OUTPUTS, INPUTS>,
    pub e: SMatrix<f64, OUTPUTS, INPUTS>,
}

impl Parameters {
    /// Refuse parameter sets that have no physical meaning, naming the parameter.
    pub fn validate(&self) -> Result<(), ModelError> {
        let checks: [(&'static str, f64, bool, &str); 6] = [
            (
                "Ms",
                self.ms,
                self.ms > 0.0,
                "the sprung mass must be > 0 kg",
            ),
            (
                "Mu",
                self.mu,
                self.mu > 0.0,
                "the unsprung mass must be > 0 kg",
            ),
            (
                "Ks",
                self.ks,
                self.ks > 0.0,
                "the suspension stiffness must be > 0 N/m",
            ),
            (
                "Bs",
                self.bs,
                self.bs >= 0.0,
                "the suspension damping must be >= 0 N.s/m",
            ),
            (
                "Kt",
                self.kt,
                self.kt > 0.0,
                "the tire stiffness must be > 0 N/m",
            ),
            (
                "Bt",
                self.bt,
                self.bt >= 0.0,
                "the tire damping must be >= 0 N.s/m",
            ),
        ];
        for (name, value, ok, rule) in checks {
            if !value.is_finite() {
                return Err(ModelError::for_variable(
                    name,
                    format!("{name} = {value} is not finite"),
                ));
            }
            if !ok {
                return Err(ModelError::for_variable(
                    name,
                    format!("{name} = {value} is not physical: {rule}"),
                ));
            }
        }
        Ok(())
    }

    /// Bt/Mu: how far vu moves per metre of road jump.
    pub fn tire_damper_velocity_gain(&self) -> f64 {
        self.bt / self.mu
    }

    /// The state-space realisation of these parameters.
    pub fn state_space(&self) -> StateSpace {
        let Parameters {
            ms,
            mu,
            ks,
            bs,
            kt,
            bt,
        } = *self;
        let beta = self.tire_damper_velocity_gain();
        #[rustfmt::skip]
        let a = SMatrix::<f64, STATES, STATES>::new(
            0.0,      1.0,      0.0,              0.0,
            -ks / ms, -bs / ms, ks / ms,          bs / ms,
            0.0,      0.0,      0.0,              1.0,
            ks / mu,  bs / mu,  -(ks + kt) / mu,  -(bs + bt) / mu,
        );
        #[rustfmt::skip]
        let b = SMatrix::<f64, STATES, INPUTS>::new(
            0.0,                          0.0,
            bs * beta / ms,               1.0 / ms,
            beta,                         0.0,
            (kt - (bs + bt) * beta) / mu, -1.0 / mu,
        );
        let mut c = SMatrix::<f64, OUTPUTS, STATES>::zeros();
        let mut d = SMatrix::<f64, OUTPUTS, INPUTS>::zeros();
        let mut e = SMatrix::<f64, OUTPUTS, INPUTS>::zeros();
        // zs, zu, vs
        c[(0, 0)] = 1.0;
        c[(1, 2)] = 1.0;
        c[(2, 1)] = 1.0;
        // vu = w + beta zr
        c[(3, 3)] = 1.0;
        d[(3, 0)] = beta;
        // acc_s = zs'' and acc_u = vu'' = w' + beta zr'
        c.set_row(4, &a.row(1));
        d.set_row(4, &b.row(1));
        c.set_row(5, &a.row(3));
        d.set_row(5, &b.row(3));
        e[(5, 0)] = beta;
        // susp_defl = zs - zu, tire_defl = zu - zr
        c[(6, 0)] = 1.0;
        c[(6, 2)] = -1.0;
        c[(7, 2)] = 1.0;
        d[(7, 0)] = -1.0;
        // susp_force = Ks (zu - zs) + Bs (vu - vs)
        c[(8, 0)] = -ks;
        c[(8, 1)] = -bs;
        c[(8, 2)] = ks;
        c[(8, 3)] = bs;
        d[(8, 0)] = bs * beta;
        // tire_force = Kt (zr - zu) + Bt (zr' - vu)
        c[(9, 2)] = -kt;
        c[(9, 3)] = -bt;
        d[(9, 0)] = kt - bt * beta;
        e[(9, 0)] = bt;
        StateSpace { a, b, c, d, e }
    }

    /// The outputs in the order of [`OUTPUT_NAMES`], written out from the equations of
    /// motion: y = C x + D u + E u' without the matrices (fewer operations, no storage).
    #[inline]
    pub fn outputs(
        &self,
        x: &SVector<f64, STATES>,
        u: &SVector<f64, INPUTS>,
        u_slope: &SVector<f64, INPUTS>,
    ) -> [f64; OUTPUTS] {
        let (zs, vs, zu, w) = (x[0], x[1], x[2], x[3]);
        let (zr, fa, zr_dot) = (u[0], u[1], u_slope[0]);
        let vu = w + self.tire_damper_velocity_gain() * zr;
        let susp_force = self.ks * (zu - zs) + self.bs * (vu - vs);
        let tire_force = self.kt * (zr - zu) + self.bt * (zr_dot - vu);
        [
            zs,
            zu,
            vs,
            vu,
            (susp_force + fa) / self.ms,
            (tire_force - susp_force - fa) / self.mu,
            zs - zu,
            zu - zr,
            susp_force,
            tire_force,
        ]
    }

    /// The internal state for physical initial conditions (zs, vs, zu, vu) and road zr.
    pub fn state_from_physical(
        &self,
        zs: f64,
        vs: f64,
        zu: f64,
        vu: f64,
        zr: f64,
    ) -> SVector<f64, STATES> {
        SVector::<f64, STATES>::new(zs, vs, zu, vu - self.tire_damper_velocity_gain() * zr)
    }
}

impl StateSpace {
    /// y = C x + D u + E u'.
    pub fn outputs(
        &self,
        x: &SVector<f64, STATES>,
        u: &SVector<f64, INPUTS>,
        u_slope: &SVector<f64, INPUTS>,
    ) -> SVector<f64, OUTPUTS> {
        self.c * x + self.d * u + self.e * u_slope
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The equations of motion written out directly, for comparison with the matrices.
    fn accelerations(
        p: &Parameters,
        zs: f64,
        vs: f64,
        zu: f64,
        vu: f64,
        u: [f64; 3],
    ) -> (f64, f64) {
        let [zr, fa, zr_dot] = u;
        let acc_s = (p.ks * (zu - zs) + p.bs * (vu - vs) + fa) / p.ms;
        let acc_u =
            (p.kt * (zr - zu) + p.bt * (zr_dot - vu) - p.ks * (zu - zs) - p.bs * (vu - vs) - fa)
                / p.mu;
        (acc_s, acc_u)
    }

    #[test]
    fn realisation_reproduces_equations_of_motion() {
        let p = Parameters {
            bt: 420.0,
            ..Parameters::default()
        };
        let ss = p.state_space();
        let (zs, vs, zu, vu, zr, fa, zr_dot) = (0.012, -0.3, -0.004, 0.7, 0.02, 150.0, 0.9);
        let x = p.state_from_physical(zs, vs, zu, vu, zr);
        let u = SVector::<f64, 2>::new(zr, fa);
        let slope = SVector::<f64, 2>::new(zr_dot, 0.0);
        let y = ss.outputs(&x, &u, &slope);
        let (acc_s, acc_u) = accelerations(&p, zs, vs, zu, vu, [zr, fa, zr_dot]);
        let expected = [
            zs,
            zu,
            vs,
            vu,
            acc_s,
            acc_u,
            zs - zu,
            zu - zr,
            p.ks * (zu - zs) + p.bs * (vu - vs),
            p.kt * (zr - zu) + p.bt * (zr_dot - vu),
        ];
        for (i, want) in expected.iter().enumerate() {
            let scale = want.abs().max(1.0);
            assert!(
                (y[i] - want).abs() < 1e-12 * scale,
                "{}: {} vs {want}",
                OUTPUT_NAMES[i],
                y[i]
            );
        }
        // The state derivative: zu' = vu, w' = vu' - (Bt/Mu) zr'.
        let dx = ss.a * x + ss.b * u;
        assert!((dx[0] - vs).abs() < 1e-12);
        assert!((dx[1] - acc_s).abs() < 1e-9);
        assert!((dx[2] - vu).abs() < 1e-12);
        assert!((dx[3] - (acc_u - p.tire_damper_velocity_gain() * zr_dot)).abs() < 1e-9);
    }

    #[test]
    fn output_formulas_equal_the_matrices() {
        let p = Parameters {
            bt: 250.0,
            ..Parameters::default()
        };
        let ss = p.state_space();
        let x = SVector::<f64, STATES>::new(0.01, -0.2, 0.003, 0.4);
        let u = SVector::<f64, INPUTS>::new(0.02, -40.0);
        let slope = SVector::<f64, INPUTS>::new(0.3, 5.0);
        let by_matrices = ss.outputs(&x, &u, &slope);
        for (i, value) in p.outputs(&x, &u, &slope).iter().enumerate() {
            let scale = by_matrices[i].abs().max(1.0);
            assert!(
                (value - by_matrices[i]).abs() <= 1e-12 * scale,
                "{}",
                OUTPUT_NAMES[i]
            );
        }
    }

    #[test]
    fn non_physical_parameters_are_named() {
        let cases = [
            (
                "Ms",
                Parameters {
                    ms: 0.0,
                    ..Parameters::default()
                },
            ),
            (
                "Mu",
                Parameters {
                    mu: -1.0,
                    ..Parameters::default()
                },
            ),
            (
                "Ks",
                Parameters {
                    ks: 0.0,
                    ..Parameters::default()
                },
            ),
            (
                "Bs",
                Parameters {
                    bs: -5.0,
                    ..Parameters::default()
                },
            ),
            (
                "Kt",
                Parameters {
                    kt: 0.0,
                    ..Parameters::default()
                },
            ),
            (
                "Bt",
                Parameters {
                    bt: -1.0,
                    ..Parameters::default()
                },
            ),
            (
                "Ks",
                Parameters {
                    ks: f64::INFINITY,
                    ..Parameters::default()
                },
            ),
        ];
        for (name, p) in cases {
            let err = p.validate().expect_err("must be refused");
            assert_eq!(err.variable, Some(name));
        }
        assert!(Parameters::default().validate().is_ok());
        assert!(Parameters {
            bs: 0.0,
            ..Parameters::default()
        }
        .validate()
        .is_ok());
    }
}
