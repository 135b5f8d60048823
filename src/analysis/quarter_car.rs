//! Paper 1's analyses of the quarter car for a parameter set (Ms, Mu, Ks, Bs, Kt, Bt):
//! modes (body bounce, wheel hop), stability, controllability from zr and Fa,
//! observability from the outputs a car offers, transfer functions, Bode data and the
//! static deflections under gravity.

use super::linear::{self, Rank, TransferFunction, C64};
use crate::models::quarter_car;
use crate::models::quarter_car::equations::{Parameters, StateSpace, INPUTS, OUTPUTS, STATES};
use crate::plant::mechanical::modes::modes as mechanical_modes;
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// Standard gravity [m/s2], for the static deflections.
pub const GRAVITY: f64 = 9.80665;

/// A mode of the quarter car; `participation` holds the body's and the wheel's shares
/// of its kinetic energy (Ms |zs|^2 and Mu |zu|^2 in its eigenvectors, normalised).
pub use crate::plant::mechanical::modes::Mode;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stability {
    AsymptoticallyStable,
    MarginallyStable,
    Unstable,
}

impl Stability {
    /// The verdict for these eigenvalues and their largest real part; a real part
    /// within 1e-9 of the largest magnitude counts as zero.
    pub fn of(eigenvalues: &[C64]) -> (Stability, f64) {
        let largest_real_part = eigenvalues
            .iter()
            .map(|l| l.re)
            .fold(f64::NEG_INFINITY, f64::max);
        let tolerance = 1e-9 * eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
        let stability = if largest_real_part < -tolerance {
            Stability::AsymptoticallyStable
        } else if largest_real_part <= tolerance {
            Stability::MarginallyStable
        } else {
            Stability::Unstable
        };
        (stability, largest_real_part)
    }

    pub fn describe(self) -> &'static str {
        match self {
            Stability::AsymptoticallyStable => "asymptotically stable",
            Stability::MarginallyStable => "marginally stable",
            Stability::Unstable => "unstable",
        }
    }
}

/// The transfer functions reported, as (name, output index, input index).
pub const TRANSFER_FUNCTIONS: [(&str, usize, usize); 8] = [
    ("zs/zr", 0, 0),
    ("zu/zr", 1, 0),
    ("susp_defl/zr", 6, 0),
    ("tire_defl/zr", 7, 0),
    ("acc_s/zr", 4, 0),
    ("zs/Fa", 0, 1),
    ("zu/Fa", 1, 1),
    ("susp_defl/Fa", 6, 1),
];

/// Input sets for controllability: (name, input indices).
pub const INPUT_SETS: [(&str, &[usize]); 3] = [("zr", &[0]), ("Fa", &[1]), ("zr+Fa", &[0, 1])];

/// Output sets for observability: the sensors a real car offers.
pub const OUTPUT_SETS: [(&str, &[usize]); 4] = [
    ("susp_defl", &[6]),
    ("acc_s", &[4]),
    ("zs", &[0]),
    ("all outputs", &[0, 1, 2, 3, 4, 5, 6, 7, 8, 9]),
];

/// Everything paper 1 asks of the state space.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub parameters: Parameters,
    pub state_space: StateSpace,
    pub eigenvalues: Vec<C64>,
    pub modes: Vec<Mode>,
    pub stability: Stability,
    pub largest_real_part: f64,
    pub controllability: Vec<(&'static str, Rank)>,
    pub observability: Vec<(&'static str, Rank)>,
    pub transfer_functions: Vec<(&'static str, TransferFunction)>,
    /// Ms g / Ks [m].
    pub static_spring_deflection: f64,
    /// (Ms + Mu) g / Kt [m].
    pub static_tire_deflection: f64,
}

/// Why an analysis could not be made.
#[derive(Debug, Clone, PartialEq)]
pub struct AnalysisError(pub String);

impl std::fmt::Display for AnalysisError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for AnalysisError {}

fn no_convergence() -> AnalysisError {
    AnalysisError("the eigenvalue iteration did not converge".to_string())
}

pub fn a_matrix(ss: &StateSpace) -> DMatrix<f64> {
    DMatrix::from_iterator(STATES, STATES, ss.a.iter().copied())
}

pub fn b_matrix(ss: &StateSpace) -> DMatrix<f64> {
    DMatrix::from_iterator(STATES, INPUTS, ss.b.iter().copied())
}

pub fn c_matrix(ss: &StateSpace) -> DMatrix<f64> {
    DMatrix::from_iterator(OUTPUTS, STATES, ss.c.iter().copied())
}

pub fn d_matrix(ss: &StateSpace) -> DMatrix<f64> {
    DMatrix::from_iterator(OUTPUTS, INPUTS, ss.d.iter().copied())
}

/// The two modes, body bounce first, by the generic rule of every mechanical plant
/// (`model::mechanical::modes`): a mode is named by the motion, body (zs) or wheel
/// (zu), that holds the larger share of its kinetic energy.
pub fn modes(parameters: &Parameters) -> Result<Vec<Mode>, AnalysisError> {
    let values = quarter_car::SPEC.start_values();
    let ports = crate::plant::linear::Ports::of(&quarter_car::SPEC);
    let (realisation, _, _) = quarter_car::realise(parameters, [0.0; 4], &values)
        .map_err(|e| AnalysisError(e.to_string()))?
        .without_weightings(&ports);
    let Some(mechanics) = &realisation.mechanics else {
        return Err(AnalysisError(
            "the quarter car has no modal description".into(),
        ));
    };
    let generic =
        mechanical_modes(&realisation.a, &mechanics.masses, &mechanics.motions).map_err(|e| {
            if e.message.contains("converge") {
                no_convergence()
            } else {
                AnalysisError(e.to_string())
            }
        })?;
    Ok(generic
        .into_iter()
        .map(|m| Mode {
            name: if m.name == "body" {
                "body bounce"
            } else {
                "wheel hop"
            },
            ..m
        })
        .collect())
}

fn select_columns(m: &DMatrix<f64>, columns: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(m.nrows(), columns.len(), |i, j| m[(i, columns[j])])
}

fn select_rows(m: &DMatrix<f64>, rows: &[usize]) -> DMatrix<f64> {
    DMatrix::from_fn(rows.len(), m.ncols(), |i, j| m[(rows[i], j)])
}

/// The whole analysis of a (validated) parameter set.
pub fn analyze(parameters: &Parameters) -> Result<Analysis, AnalysisError> {
    parameters
        .validate()
        .map_err(|e| AnalysisError(e.to_string()))?;
    let ss = parameters.state_space();
    let (a, b, c, d) = (a_matrix(&ss), b_matrix(&ss), c_matrix(&ss), d_matrix(&ss));
    let eigenvalues = linear::eigenvalues(&a).ok_or_else(no_convergence)?;
    let (stability, largest_real_part) = Stability::of(&eigenvalues);
    let w = linear::krylov_scale(&eigenvalues);
    let controllability = INPUT_SETS
        .iter()
        .map(|&(name, inputs)| {
            let ctrb = linear::controllability_matrix(&a, &select_columns(&b, inputs), w);
            (name, linear::rank(&ctrb))
        })
        .collect();
    let observability = OUTPUT_SETS
        .iter()
        .map(|&(name, outputs)| {
            let obsv = linear::observability_matrix(&a, &select_rows(&c, outputs), w);
            (name, linear::rank(&obsv))
        })
        .collect();
    let mut transfer_functions = Vec::new();
    for &(name, output, input) in &TRANSFER_FUNCTIONS {
        let tf = linear::transfer_function(
            &a,
            &b.column(input).into_owned(),
            &c.row(output).into_owned(),
            d[(output, input)],
        );
        transfer_functions.push((name, tf));
    }
    Ok(Analysis {
        parameters: *parameters,
        modes: modes(parameters)?,
        state_space: ss,
        eigenvalues,
        stability,
        largest_real_part,
        controllability,
        observability,
        transfer_functions,
        static_spring_deflection: parameters.ms * GRAVITY / parameters.ks,
        static_tire_deflection: (parameters.ms + parameters.mu) * GRAVITY / parameters.kt,
    })
}

/// One frequency's response of every reported transfer function.
#[derive(Debug, Clone, PartialEq)]
pub struct BodePoint {
    pub frequency_hz: f64,
    /// Per [`TRANSFER_FUNCTIONS`] entry: (magnitude dB, phase degrees unwrapped).
    pub responses: Vec<(f64, f64)>,
}

/// Bode data at the given frequencies, from C (jwI - A)^-1 B + D directly.
pub fn bode(
    parameters: &Parameters,
    frequencies_hz: &[f64],
) -> Result<Vec<BodePoint>, AnalysisError> {
    let ss = parameters.state_space();
    let (a, b, c, d) = (a_matrix(&ss), b_matrix(&ss), c_matrix(&ss), d_matrix(&ss));
    let mut magnitudes = vec![Vec::new(); TRANSFER_FUNCTIONS.len()];
    let mut phases = vec![Vec::new(); TRANSFER_FUNCTIONS.len()];
    for &f in frequencies_hz {
        let h = linear::frequency_response(&a, &b, &c, &d, 2.0 * PI * f).ok_or_else(|| {
            AnalysisError(format!(
                "the response is singular at {f} Hz (a pole on the imaginary axis)"
            ))
        })?;
        for (k, &(_, output, input)) in TRANSFER_FUNCTIONS.iter().enumerate() {
            let g = h[(output, input)];
            magnitudes[k].push(20.0 * g.norm().log10());
            phases[k].push(g.arg().to_degrees());
        }
    }
    let phases: Vec<Vec<f64>> = phases.iter().map(|p| linear::unwrap_degrees(p)).collect();
    Ok(frequencies_hz
        .iter()
        .enumerate()
        .map(|(i, &frequency_hz)| BodePoint {
            frequency_hz,
            responses: (0..TRANSFER_FUNCTIONS.len())
                .map(|k| (magnitudes[k][i], phases[k][i]))
                .collect(),
        })
        .collect())
}

/// `n` log-spaced frequencies from `fmin` to `fmax` inclusive.
pub fn log_frequencies(fmin: f64, fmax: f64, n: usize) -> Vec<f64> {
    if n == 1 {
        return vec![fmin];
    }
    let (lo, hi) = (fmin.log10(), fmax.log10());
    (0..n)
        .map(|i| 10f64.powf(lo + (hi - lo) * i as f64 / (n - 1) as f64))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    fn close(a: f64, b: f64, rel: f64) -> bool {
        (a - b).abs() <= rel * b.abs().max(1e-300)
    }

    #[test]
    fn default_modes_are_body_then_wheel() {
        let modes = modes(&Parameters::default()).expect("modes");
        assert_eq!(modes[0].name, "body bounce");
        assert!(modes[0].natural_frequency_hz > 1.0 && modes[0].natural_frequency_hz < 1.5);
        assert_eq!(modes[1].name, "wheel hop");
        assert!(modes[1].natural_frequency_hz > 10.0 && modes[1].natural_frequency_hz < 12.0);
        assert!(modes
            .iter()
            .all(|m| m.oscillatory && m.damping_ratio > 0.0 && m.damping_ratio < 1.0));
    }

    #[test]
    fn undamped_modes_match_the_closed_form() {
        // Bs = Bt = 0: w^2 are the roots of Ms Mu w^4 - (Kt Ms + (Ms+Mu) Ks) w^2 + Kt Ks = 0.
        let p = Parameters {
            bs: 0.0,
            ..Parameters::default()
        };
        let (a2, b2, c2) = (
            p.ms * p.mu,
            -(p.kt * p.ms + (p.ms + p.mu) * p.ks),
            p.kt * p.ks,
        );
        let disc = (b2 * b2 - 4.0 * a2 * c2).sqrt();
        let low = ((-b2 - disc) / (2.0 * a2)).sqrt() / (2.0 * PI);
        let high = ((-b2 + disc) / (2.0 * a2)).sqrt() / (2.0 * PI);
        let analysis = analyze(&p).expect("analysis");
        assert!(close(analysis.modes[0].natural_frequency_hz, low, 1e-12));
        assert!(close(analysis.modes[1].natural_frequency_hz, high, 1e-12));
        assert!(analysis.modes.iter().all(|m| m.damping_ratio.abs() < 1e-12));
        assert_eq!(analysis.stability, Stability::MarginallyStable);
    }

    #[test]
    fn overdamped_body_is_reported_as_real_mode() {
        let p = Parameters {
            bs: 60_000.0,
            ..Parameters::default()
        };
        let analysis = analyze(&p).expect("analysis");
        assert_eq!(analysis.stability, Stability::AsymptoticallyStable);
        assert!(analysis
            .modes
            .iter()
            .any(|m| !m.oscillatory && m.damping_ratio > 1.0));
    }

    #[test]
    fn fully_controllable_and_observable_by_default() {
        let analysis = analyze(&Parameters::default()).expect("analysis");
        assert!(analysis.controllability.iter().all(|(_, r)| r.rank == 4));
        assert!(analysis.observability.iter().all(|(_, r)| r.rank == 4));
    }

    #[test]
    fn scaling_all_coefficients_keeps_road_response_and_modes() {
        // Multiplying every mass, stiffness and damping by k leaves A unchanged: modes
        // and road transfer functions are the same, force transfer functions scale by 1/k.
        let p = Parameters {
            bt: 80.0,
            ..Parameters::default()
        };
        let k = 7.5;
        let scaled = Parameters {
            ms: p.ms * k,
            mu: p.mu * k,
            ks: p.ks * k,
            bs: p.bs * k,
            kt: p.kt * k,
            bt: p.bt * k,
        };
        let (x, y) = (analyze(&p).expect("a"), analyze(&scaled).expect("b"));
        for (m, n) in x.modes.iter().zip(&y.modes) {
            assert!(close(m.natural_frequency_hz, n.natural_frequency_hz, 1e-12));
            assert!(close(m.damping_ratio, n.damping_ratio, 1e-10));
        }
        let s = C64::new(0.0, 2.0 * PI * 3.0);
        for ((name, f), (_, g)) in x.transfer_functions.iter().zip(&y.transfer_functions) {
            let factor = if name.ends_with("/Fa") { 1.0 / k } else { 1.0 };
            let (gf, gg) = (f.eval(s) * factor, g.eval(s));
            assert!((gf - gg).norm() <= 1e-12 * gf.norm(), "{name}");
        }
    }

    #[test]
    fn slowing_time_scales_frequencies_and_keeps_damping_ratios() {
        // Masses x c^2 and dampings x c (stiffnesses fixed) is time scaled by c:
        // frequencies / c, damping ratios unchanged.
        let p = Parameters::default();
        let c = 3.0;
        let slow = Parameters {
            ms: p.ms * c * c,
            mu: p.mu * c * c,
            bs: p.bs * c,
            bt: p.bt * c,
            ..p
        };
        let (x, y) = (analyze(&p).expect("a"), analyze(&slow).expect("b"));
        for (m, n) in x.modes.iter().zip(&y.modes) {
            assert!(close(
                n.natural_frequency_hz,
                m.natural_frequency_hz / c,
                1e-12
            ));
            assert!(close(n.damping_ratio, m.damping_ratio, 1e-10));
        }
        assert!(close(
            y.static_spring_deflection,
            x.static_spring_deflection * c * c,
            1e-15
        ));
    }

    #[test]
    fn zs_over_zr_polynomials_are_seed_1s() {
        for p in [
            Parameters::default(),
            Parameters {
                ms: 4.59,
                mu: 1.48,
                ks: 1200.0,
                bs: 15.0,
                kt: 6000.0,
                bt: 0.0,
            },
        ] {
            let analysis = analyze(&p).expect("analysis");
            let tf = &analysis.transfer_functions[0].1;
            let lead = p.ms * p.mu;
            let den = [
                1.0,
                (p.ms + p.mu) * p.bs / lead,
                (p.kt * p.ms + (p.ms + p.mu) * p.ks) / lead,
                p.kt * p.bs / lead,
                p.kt * p.ks / lead,
            ];
            let num = [0.0, 0.0, 0.0, p.kt * p.bs / lead, p.kt * p.ks / lead];
            for (x, y) in tf.den.iter().zip(den) {
                assert!((x - y).abs() <= 1e-10 * den[4], "den {x} vs {y}");
            }
            for (x, y) in tf.num.iter().zip(num) {
                assert!((x - y).abs() <= 1e-10 * num[4], "num {x} vs {y}");
            }
            assert!(close(tf.dc_gain(), 1.0, 1e-12));
        }
    }
}
