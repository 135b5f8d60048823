//! The matrix exponential of a small dense matrix without panics: scaling and squaring
//! with diagonal Padé approximants of degree 3, 5, 7, 9 or 13 chosen by the 1-norm
//! (Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005). The workspace is on the heap: the
//! full car's 30 x 30 Van Loan matrix would need about 150 KiB of stack, and an
//! importer's thread may have much less (a stack overflow cannot be caught).

use crate::numerics::linear::balancing_scale;
use nalgebra::DMatrix;

/// Padé degrees with the largest 1-norm for which each is accurate to unit roundoff.
const THETA: [(usize, f64); 4] = [
    (3, 1.495_585_217_958_292e-2),
    (5, 2.539_398_330_063_23e-1),
    (7, 9.504_178_996_162_932e-1),
    (9, 2.097_847_961_257_068e0),
];
const THETA_13: f64 = 5.371_920_351_148_152;

const B3: [f64; 4] = [120.0, 60.0, 12.0, 1.0];
const B5: [f64; 6] = [30240.0, 15120.0, 3360.0, 420.0, 30.0, 1.0];
const B7: [f64; 8] = [
    17_297_280.0,
    8_648_640.0,
    1_995_840.0,
    277_200.0,
    25_200.0,
    1_512.0,
    56.0,
    1.0,
];
const B9: [f64; 10] = [
    17_643_225_600.0,
    8_821_612_800.0,
    2_075_673_600.0,
    302_702_400.0,
    30_270_240.0,
    2_162_160.0,
    110_880.0,
    3_960.0,
    90.0,
    1.0,
];
const B13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// A k x k matrix, row-major on the heap.
#[derive(Clone)]
struct Square {
    k: usize,
    data: Vec<f64>,
}

impl Square {
    fn zeros(k: usize) -> Self {
        Square {
            k,
            data: vec![0.0; k * k],
        }
    }

    #[inline]
    fn at(&self, i: usize, j: usize) -> f64 {
        self.data[i * self.k + j]
    }
}

/// A B, skipping A's zero entries: a plant before the weightings it drives, and
/// Van Loan's rows of held inputs, keep whole blocks of every power zero.
fn mul(a: &Square, b: &Square) -> Square {
    let k = a.k;
    let mut c = Square::zeros(k);
    for (row, a_row) in c.data.chunks_exact_mut(k).zip(a.data.chunks_exact(k)) {
        for (&aim, b_row) in a_row.iter().zip(b.data.chunks_exact(k)) {
            if aim != 0.0 {
                for (cij, bmj) in row.iter_mut().zip(b_row) {
                    *cij += aim * bmj;
                }
            }
        }
    }
    c
}

/// sum of c_j * m_j over the given (coefficient, matrix) pairs, plus c0 * I.
fn combine(k: usize, c0: f64, terms: &[(f64, &Square)]) -> Square {
    let mut out = Square::zeros(k);
    for i in 0..k {
        out.data[i * k + i] = c0;
    }
    for (c, m) in terms {
        for (o, v) in out.data.iter_mut().zip(&m.data) {
            *o += c * v;
        }
    }
    out
}

fn one_norm(m: &Square) -> f64 {
    (0..m.k)
        .map(|j| (0..m.k).map(|i| m.at(i, j).abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

fn swap_rows(m: &mut Square, i: usize, j: usize) {
    if i != j {
        for c in 0..m.k {
            m.data.swap(i * m.k + c, j * m.k + c);
        }
    }
}

/// X with A X = B by Gaussian elimination with partial pivoting; `None` if A is
/// singular to working precision.
fn solve(mut a: Square, mut b: Square) -> Option<Square> {
    let k = a.k;
    for col in 0..k {
        let pivot = (col..k).max_by(|&i, &j| a.at(i, col).abs().total_cmp(&a.at(j, col).abs()))?;
        if a.at(pivot, col) == 0.0 || !a.at(pivot, col).is_finite() {
            return None;
        }
        swap_rows(&mut a, col, pivot);
        swap_rows(&mut b, col, pivot);
        let diagonal = a.at(col, col);
        let (a_upper, a_lower) = a.data.split_at_mut((col + 1) * k);
        let (b_upper, b_lower) = b.data.split_at_mut((col + 1) * k);
        let (a_pivot, b_pivot) = (&a_upper[col * k + col..], &b_upper[col * k..]);
        for (a_row, b_row) in a_lower.chunks_exact_mut(k).zip(b_lower.chunks_exact_mut(k)) {
            let factor = a_row[col] / diagonal;
            if factor != 0.0 {
                for (x, v) in a_row[col..].iter_mut().zip(a_pivot) {
                    *x -= factor * v;
                }
                for (x, v) in b_row.iter_mut().zip(b_pivot) {
                    *x -= factor * v;
                }
            }
        }
    }
    for col in (0..k).rev() {
        let diagonal = a.at(col, col);
        let (b_upper, b_lower) = b.data.split_at_mut((col + 1) * k);
        let row = &mut b_upper[col * k..];
        let factors = &a.data[col * k + col + 1..(col + 1) * k];
        for (&factor, later) in factors.iter().zip(b_lower.chunks_exact(k)) {
            if factor != 0.0 {
                for (x, v) in row.iter_mut().zip(later) {
                    *x -= factor * v;
                }
            }
        }
        for value in row.iter_mut() {
            *value /= diagonal;
        }
    }
    Some(b)
}

/// Balance A in place by powers of two (Parlett and Reinsch, as
/// [`crate::numerics::linear::balance`], so exactly): A becomes D^-1 A D; returns D's
/// diagonal. States of mixed units (metres beside newtons, a filter's canonical form)
/// inflate the 1-norm by orders of magnitude, and with it the Padé degree, the
/// squarings and the rounding they add.
fn balance(a: &mut Square) -> Vec<f64> {
    let k = a.k;
    let mut d = vec![1.0; k];
    for _ in 0..32 {
        let mut converged = true;
        for (i, d) in d.iter_mut().enumerate() {
            let (column, row) = off_diagonal_sums(a, i);
            if let Some(scale) = balancing_scale(column, row) {
                converged = false;
                for v in &mut a.data[i * k..(i + 1) * k] {
                    *v /= scale;
                }
                for row in a.data.chunks_exact_mut(k) {
                    row[i] *= scale;
                }
                *d *= scale;
            }
        }
        if converged {
            break;
        }
    }
    // A column whose row is zero (Van Loan's held inputs) scales freely: no larger
    // than the largest of the others.
    let (sums, free): (Vec<f64>, Vec<bool>) = (0..k)
        .map(|i| {
            let (column, row) = off_diagonal_sums(a, i);
            (column, row == 0.0)
        })
        .unzip();
    let largest = (0..k)
        .filter(|&i| !free[i])
        .map(|i| sums[i])
        .fold(0.0, f64::max);
    for i in 0..k {
        if largest > 0.0 && free[i] && sums[i] > largest {
            let mut scale = 1.0;
            while sums[i] * scale > largest {
                scale /= 2.0;
            }
            for j in 0..k {
                a.data[j * k + i] *= scale;
            }
            d[i] *= scale;
        }
    }
    d
}

/// The sums of |entries| off the diagonal of column i and of row i.
fn off_diagonal_sums(a: &Square, i: usize) -> (f64, f64) {
    let k = a.k;
    let diagonal = a.data[i * k + i].abs();
    let mut column = 0.0;
    for row in a.data.chunks_exact(k) {
        column += row[i].abs();
    }
    let row: f64 = a.data[i * k..(i + 1) * k].iter().map(|v| v.abs()).sum();
    (column - diagonal, row - diagonal)
}

/// e^A for the k x k matrix A given row-major, as a row-major vector; `None` when A
/// is not finite, not square, or the Padé denominator is singular.
pub fn expm_row_major(k: usize, matrix: &[f64]) -> Option<Vec<f64>> {
    scaling_and_squaring(square(k, matrix)?)
}

/// The k x k matrix given row-major, if it is that and finite.
fn square(k: usize, matrix: &[f64]) -> Option<Square> {
    (matrix.len() == k * k && matrix.iter().all(|v| v.is_finite())).then(|| Square {
        k,
        data: matrix.to_vec(),
    })
}

/// [`expm_row_major`] of A balanced first: e^A = D e^{D^-1 A D} D^-1. For the step
/// matrices, whose Van Loan matrix mixes metres, newtons and a filter's canonical
/// form: balanced, QuarterCar's needs a Padé degree of 5 without squarings instead of
/// 13 with one. (The statistics keep the plain one: their rows of a plant before its
/// weightings are then the same bits whether the weightings run or not.)
pub fn expm_balanced_row_major(k: usize, matrix: &[f64]) -> Option<Vec<f64>> {
    let mut a = square(k, matrix)?;
    let d = balance(&mut a);
    let mut e = scaling_and_squaring(a)?;
    for (row, &scale) in e.chunks_exact_mut(k).zip(&d) {
        for (value, &column) in row.iter_mut().zip(&d) {
            *value *= scale / column;
        }
    }
    e.iter().all(|x| x.is_finite()).then_some(e)
}

/// e^A by scaling and squaring with the Padé degree the 1-norm allows.
fn scaling_and_squaring(a: Square) -> Option<Vec<f64>> {
    let k = a.k;
    let norm = one_norm(&a);
    let (u, v, squarings) = if let Some(&(degree, _)) = THETA.iter().find(|(_, t)| norm <= *t) {
        let b: &[f64] = match degree {
            3 => &B3,
            5 => &B5,
            7 => &B7,
            _ => &B9,
        };
        // A^2, A^4, ... as far as this degree needs them.
        let count = degree / 2;
        let mut powers = vec![mul(&a, &a)];
        for j in 1..count {
            let next = mul(&powers[j - 1], &powers[0]);
            powers.push(next);
        }
        let u_terms: Vec<(f64, &Square)> = (0..count).map(|j| (b[2 * j + 3], &powers[j])).collect();
        let v_terms: Vec<(f64, &Square)> = (0..count).map(|j| (b[2 * j + 2], &powers[j])).collect();
        let u = mul(&a, &combine(k, b[1], &u_terms));
        let v = combine(k, b[0], &v_terms);
        (u, v, 0)
    } else {
        let s = (norm / THETA_13).log2().ceil().max(0.0);
        if s > 1000.0 {
            return None;
        }
        let scale = 2f64.powi(-(s as i32));
        let mut a1 = a;
        for x in a1.data.iter_mut() {
            *x *= scale;
        }
        let a2 = mul(&a1, &a1);
        let a4 = mul(&a2, &a2);
        let a6 = mul(&a4, &a2);
        let b = &B13;
        let u_high = combine(k, 0.0, &[(b[13], &a6), (b[11], &a4), (b[9], &a2)]);
        let u_inner = mul(&a6, &u_high);
        let u_inner = combine(
            k,
            b[1],
            &[(1.0, &u_inner), (b[7], &a6), (b[5], &a4), (b[3], &a2)],
        );
        let u = mul(&a1, &u_inner);
        let v_high = combine(k, 0.0, &[(b[12], &a6), (b[10], &a4), (b[8], &a2)]);
        let v_inner = mul(&a6, &v_high);
        let v = combine(
            k,
            b[0],
            &[(1.0, &v_inner), (b[6], &a6), (b[4], &a4), (b[2], &a2)],
        );
        (u, v, s as u32)
    };
    let mut p = v.clone();
    let mut q = v;
    for ((p, q), u) in p.data.iter_mut().zip(q.data.iter_mut()).zip(&u.data) {
        *p += u;
        *q -= u;
    }
    let mut result = solve(q, p)?;
    for _ in 0..squarings {
        result = mul(&result, &result);
    }
    result
        .data
        .iter()
        .all(|x| x.is_finite())
        .then_some(result.data)
}

/// e^A of a square matrix (see [`expm_row_major`]).
pub fn expm(matrix: &DMatrix<f64>) -> Option<DMatrix<f64>> {
    if !matrix.is_square() {
        return None;
    }
    let k = matrix.nrows();
    let row_major: Vec<f64> = (0..k * k).map(|i| matrix[(i / k, i % k)]).collect();
    let e = expm_row_major(k, &row_major)?;
    Some(DMatrix::from_row_slice(k, k, &e))
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{DMatrix, Matrix2, Matrix3};

    fn dynamic<const K: usize>(m: &nalgebra::SMatrix<f64, K, K>) -> DMatrix<f64> {
        DMatrix::from_fn(K, K, |i, j| m[(i, j)])
    }

    #[test]
    fn rotation_and_shear_match_closed_forms() {
        for angle in [1e-4, 0.01, 0.3, 1.9, 4.0, 30.0, 700.0] {
            let a = Matrix2::new(0.0, angle, -angle, 0.0);
            let e = expm(&dynamic(&a)).expect("finite");
            let (s, c) = angle.sin_cos();
            let want = Matrix2::new(c, s, -s, c);
            assert!(
                (e.clone() - dynamic(&want)).abs().max() < 1e-13 * angle.max(1.0),
                "{angle}: {e} vs {want}"
            );
        }
        let n = Matrix3::new(0.0, 2.0, 3.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0);
        let e = expm(&dynamic(&n)).expect("finite");
        let want = Matrix3::new(1.0, 2.0, 3.0 + 5.0, 0.0, 1.0, 5.0, 0.0, 0.0, 1.0);
        assert!((e.clone() - dynamic(&want)).abs().max() < 1e-14);
    }

    #[test]
    fn agrees_with_nalgebra_on_every_degree() {
        let base = Matrix3::new(-1.0, 0.5, 0.0, 0.2, -3.0, 1.0, 0.0, 4.0, -0.5);
        for scale in [1e-3, 0.05, 0.2, 0.5, 1.5, 4.0, 40.0] {
            let a = base * scale;
            let ours = expm(&dynamic(&a)).expect("finite");
            let theirs = a.exp();
            let theirs = dynamic(&theirs);
            let err = (ours - &theirs).abs().max() / theirs.abs().max();
            assert!(err < 1e-13, "scale {scale}: {err}");
        }
    }

    #[test]
    fn balanced_exponential_of_a_badly_scaled_oscillator_matches_the_closed_form() {
        // x' = s v, v' = -w^2 / s x: a rotation by w t in units a factor s apart, with
        // a held input column (its row zero) of size 1e6 that balancing shrinks.
        let (w, t) = (60.0, 1.3e-3);
        for s in [1e-6, 1e-2, 1.0, 1e4] {
            let a = [0.0, s * t, 0.0, -w * w / s * t, 0.0, 1e6 * t, 0.0, 0.0, 0.0];
            let e = expm_balanced_row_major(3, &a).expect("finite");
            let (sin, cos) = (w * t).sin_cos();
            let want = [
                cos,
                s * sin / w,
                // 1 - cos, without the cancellation.
                1e6 * s * 2.0 * (w * t / 2.0).sin().powi(2) / (w * w),
                -w * sin / s,
                cos,
                1e6 * sin / w,
                0.0,
                0.0,
                1.0,
            ];
            for (i, (got, want)) in e.iter().zip(want).enumerate() {
                let scale = want.abs().max(1e-300);
                assert!(
                    (got - want).abs() <= 1e-15 * scale,
                    "s {s}, entry {i}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn refuses_non_finite_input() {
        assert!(expm(&dynamic(&Matrix2::new(f64::NAN, 0.0, 0.0, 1.0))).is_none());
        assert!(expm(&dynamic(&Matrix2::new(1e308, 0.0, 0.0, 1.0))).is_none());
    }
}
