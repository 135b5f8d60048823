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

use crate::fmu::ModelError;
use crate::vehicle::{require, Corner};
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
    /// A typical passenger-car corner (see docs/models/QuarterCar.md for the source).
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
        require(
            "Ms",
            self.ms,
            self.ms > 0.0,
            "the sprung mass must be > 0 kg",
        )?;
        self.corner().validate(["Mu", "Ks", "Bs", "Kt", "Bt"])
    }

    /// The suspension corner under the body.
    pub fn corner(&self) -> Corner {
        Corner {
            mu: self.mu,
            ks: self.ks,
            bs: self.bs,
            kt: self.kt,
            bt: self.bt,
        }
    }

    /// Bt/Mu: how far vu moves per metre of road jump.
    pub fn tire_damper_velocity_gain(&self) -> f64 {
        self.bt / self.mu
    }

    /// The state-space realisation of these parameters, from the quarter car's
    /// mechanism (the same one the FMU steps). For parameters that
    /// [`Parameters::validate`] refuses the matrices are NaN.
    pub fn state_space(&self) -> StateSpace {
        let values = super::SPEC.start_values();
        match super::realise(self, [0.0; 4], &values) {
            Ok(r) => StateSpace {
                a: SMatrix::from_fn(|i, j| r.a[(i, j)]),
                b: SMatrix::from_fn(|i, j| r.b[(i, j)]),
                c: SMatrix::from_fn(|i, j| r.c[(i, j)]),
                d: SMatrix::from_fn(|i, j| r.d[(i, j)]),
                e: SMatrix::from_fn(|i, j| r.e[(i, j)]),
            },
            Err(_) => StateSpace {
                a: SMatrix::repeat(f64::NAN),
                b: SMatrix::repeat(f64::NAN),
                c: SMatrix::repeat(f64::NAN),
                d: SMatrix::repeat(f64::NAN),
                e: SMatrix::repeat(f64::NAN),
            },
        }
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
