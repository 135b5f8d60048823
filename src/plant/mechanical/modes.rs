//! The second-order modes of a mechanical plant, named by what moves: each mode is a
//! conjugate pair of eigenvalues (or two real ones when it is overdamped), and its name
//! is the motion (heave, pitch, wheel hop, axle roll, ...) that holds the largest share
//! of the mode's kinetic energy. One rule for every model; the motions are the model's
//! own coordinates (for the full car the wheel pairs of an axle are split into hop, both
//! wheels together, and axle roll, the wheels against each other).

use super::{Coordinate, ModelError};
use crate::numerics::linear::{self, C64};
use nalgebra::DMatrix;
use std::f64::consts::PI;

/// A named motion: a coordinate over the degrees of freedom. A model's motions must
/// be as many as its degrees of freedom and independent.
#[derive(Debug, Clone)]
pub struct Motion {
    pub name: &'static str,
    pub coordinate: Coordinate,
}

/// One second-order mode.
#[derive(Debug, Clone, PartialEq)]
pub struct Mode {
    /// The motion with the largest share of the mode's kinetic energy.
    pub name: &'static str,
    pub eigenvalues: [C64; 2],
    /// sqrt(l1 l2) / 2 pi.
    pub natural_frequency_hz: f64,
    /// |Im l| / 2 pi; 0 for an overdamped mode.
    pub damped_frequency_hz: f64,
    /// -(l1 + l2) / (2 sqrt(l1 l2)); above 1 for an overdamped mode.
    pub damping_ratio: f64,
    pub oscillatory: bool,
    /// The share of each motion (in the order given) in the mode's kinetic energy.
    pub participation: Vec<f64>,
}

/// Energy shares of the motions in the eigenvector of `lambda`: with r = G q the motion
/// coordinates, share_k is proportional to (G^-T M G^-1)_kk |r_k|^2.
fn shares(a: &DMatrix<f64>, lambda: C64, g: &DMatrix<f64>, modal_mass: &[f64]) -> Vec<f64> {
    let v = linear::eigenvector(a, lambda);
    let n = g.nrows();
    let energies: Vec<f64> = (0..n)
        .map(|k| {
            let r: C64 = (0..n).map(|i| v[2 * i] * g[(k, i)]).sum();
            modal_mass[k] * r.norm_sqr()
        })
        .collect();
    let total: f64 = energies.iter().sum();
    if total > 0.0 && total.is_finite() {
        energies.iter().map(|e| e / total).collect()
    } else {
        vec![1.0 / n as f64; n]
    }
}

fn dominant(share: &[f64]) -> usize {
    share
        .iter()
        .enumerate()
        .max_by(|x, y| x.1.total_cmp(y.1))
        .map_or(0, |(k, _)| k)
}

fn figures(name: &'static str, pair: [C64; 2], participation: Vec<f64>) -> Mode {
    let product = (pair[0] * pair[1]).re;
    let sum = (pair[0] + pair[1]).re;
    let wn = product.max(0.0).sqrt();
    Mode {
        name,
        eigenvalues: pair,
        natural_frequency_hz: wn / (2.0 * PI),
        damped_frequency_hz: pair[0].im.abs() / (2.0 * PI),
        damping_ratio: if wn > 0.0 {
            -sum / (2.0 * wn)
        } else {
            f64::NAN
        },
        oscillatory: pair[0].im != 0.0,
        participation,
    }
}

/// The modes of x' = A x + ..., x = (q_1, w_1, q_2, w_2, ..., appended states), with
/// the diagonal mass matrix `masses`, one per motion and in the motions' order. The
/// appended states (weightings) are driven by the mechanism and do not act on it, so
/// the mechanism's modes are those of A's leading block.
pub fn modes(
    a: &DMatrix<f64>,
    masses: &[f64],
    motions: &[Motion],
) -> Result<Vec<Mode>, ModelError> {
    let n = masses.len();
    if a.nrows() < 2 * n || !a.is_square() || motions.len() != n {
        return Err(ModelError::new(format!(
            "{} motions for {n} degrees of freedom and {} states",
            motions.len(),
            a.nrows()
        )));
    }
    let a = &a.view((0, 0), (2 * n, 2 * n)).into_owned();
    if motions.len() != n {
        return Err(ModelError::new(format!(
            "{} motions for {n} degrees of freedom and {} states",
            motions.len(),
            a.nrows()
        )));
    }
    let g = DMatrix::from_fn(n, n, |k, i| motions[k].coordinate.dense(n)[i]);
    let g_inverse = g
        .clone()
        .try_inverse()
        .ok_or_else(|| ModelError::new("the motions are not independent"))?;
    // (G^-T M G^-1)_kk = sum_i m_i (G^-1)_ik^2.
    let modal_mass: Vec<f64> = (0..n)
        .map(|k| (0..n).map(|i| masses[i] * g_inverse[(i, k)].powi(2)).sum())
        .collect();
    let eigenvalues = linear::eigenvalues(a)
        .ok_or_else(|| ModelError::new("the eigenvalue iteration did not converge"))?;
    let mut groups: Vec<([C64; 2], Vec<f64>)> = Vec::new();
    let mut reals: Vec<(C64, Vec<f64>)> = Vec::new();
    for &lambda in &eigenvalues {
        if lambda.im > 0.0 {
            groups.push(([lambda, lambda.conj()], shares(a, lambda, &g, &modal_mass)));
        } else if lambda.im == 0.0 {
            reals.push((lambda, shares(a, lambda, &g, &modal_mass)));
        }
    }
    // Overdamped modes: pair real eigenvalues that move the same motion most.
    reals.sort_by(|x, y| {
        let (kx, ky) = (dominant(&x.1), dominant(&y.1));
        kx.cmp(&ky).then(y.1[ky].total_cmp(&x.1[kx]))
    });
    for chunk in reals.chunks(2) {
        if let [first, second] = chunk {
            let share = first
                .1
                .iter()
                .zip(&second.1)
                .map(|(p, q)| 0.5 * (p + q))
                .collect();
            groups.push(([first.0, second.0], share));
        }
    }
    if groups.len() != n {
        return Err(ModelError::new(format!(
            "expected {n} second-order modes, found eigenvalues {eigenvalues:?}"
        )));
    }
    // Name each mode by a motion, one to one, the largest shares first.
    let mut candidates: Vec<(usize, usize, f64)> = groups
        .iter()
        .enumerate()
        .flat_map(|(m, (_, share))| share.iter().enumerate().map(move |(k, &s)| (m, k, s)))
        .collect();
    candidates.sort_by(|x, y| y.2.total_cmp(&x.2));
    let mut motion_of_group = vec![None; n];
    let mut taken = vec![false; n];
    for (group, motion, _) in candidates {
        if motion_of_group[group].is_none() && !taken[motion] {
            motion_of_group[group] = Some(motion);
            taken[motion] = true;
        }
    }
    let mut named: Vec<Option<Mode>> = vec![None; n];
    for (group, (pair, share)) in groups.into_iter().enumerate() {
        if let Some(motion) = motion_of_group[group] {
            named[motion] = Some(figures(motions[motion].name, pair, share));
        }
    }
    named
        .into_iter()
        .collect::<Option<Vec<Mode>>>()
        .ok_or_else(|| ModelError::new("a mode could not be named"))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::mechanical::Mechanism;

    /// Two equal masses on springs to ground, coupled by a weak spring: the in-phase
    /// mode (sqrt(k/m)) and the out-of-phase mode (sqrt((k + 2 kc)/m)), told apart by
    /// the motions "together" and "against".
    #[test]
    fn coupled_pair_splits_into_together_and_against() {
        let (m, k, kc) = (3.0, 1200.0, 150.0);
        let mut mech = Mechanism::new(&[("left", "vl", m), ("right", "vr", m)], 1);
        let (l, r) = (Coordinate::dof(0), Coordinate::dof(1));
        mech.spring_to_input(&l, 0, k);
        mech.spring_to_input(&r, 0, k);
        mech.spring(&l.minus(&r), kc);
        mech.damper(&l, 0.5);
        mech.damper(&r, 0.5);
        let fo = mech.realise().expect("masses");
        let motions = [
            Motion {
                name: "against",
                coordinate: l.minus(&r).scaled(0.5),
            },
            Motion {
                name: "together",
                coordinate: Coordinate(vec![(0, 0.5), (1, 0.5)]),
            },
        ];
        let modes = modes(&fo.a, &mech.masses, &motions).expect("modes");
        assert_eq!(modes[0].name, "against");
        assert_eq!(modes[1].name, "together");
        let hz = |w: f64| w / (2.0 * PI);
        assert!((modes[1].natural_frequency_hz - hz((k / m).sqrt())).abs() < 1e-9);
        assert!((modes[0].natural_frequency_hz - hz(((k + 2.0 * kc) / m).sqrt())).abs() < 1e-9);
        assert!(modes[1].participation[1] > 0.999 && modes[0].participation[0] > 0.999);
    }
}
