//! The matrix exponential of a small fixed-size matrix without heap allocation or
//! panics: scaling and squaring with diagonal Padé approximants of degree 3, 5, 7, 9
//! or 13 chosen by the 1-norm (Higham, SIAM J. Matrix Anal. Appl. 26(4), 2005).

use nalgebra::SMatrix;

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

/// A K x K matrix as plain row-major arrays: the loops below vectorise well and need
/// no allocation.
type Square<const K: usize> = [[f64; K]; K];

#[inline]
fn mul<const K: usize>(a: &Square<K>, b: &Square<K>) -> Square<K> {
    let mut c = [[0.0; K]; K];
    for i in 0..K {
        for k in 0..K {
            let aik = a[i][k];
            for j in 0..K {
                c[i][j] += aik * b[k][j];
            }
        }
    }
    c
}

/// sum of c_j * m_j over the given (coefficient, matrix) pairs, plus c0 * I.
fn combine<const K: usize>(c0: f64, terms: &[(f64, &Square<K>)]) -> Square<K> {
    let mut out = [[0.0; K]; K];
    for (i, row) in out.iter_mut().enumerate() {
        row[i] = c0;
    }
    for (c, m) in terms {
        for i in 0..K {
            for j in 0..K {
                out[i][j] += c * m[i][j];
            }
        }
    }
    out
}

fn one_norm<const K: usize>(m: &Square<K>) -> f64 {
    (0..K)
        .map(|j| (0..K).map(|i| m[i][j].abs()).sum::<f64>())
        .fold(0.0, f64::max)
}

/// X with A X = B by Gaussian elimination with partial pivoting; `None` if A is
/// singular to working precision. (Index loops read as the textbook algorithm.)
#[allow(clippy::needless_range_loop)]
fn solve<const K: usize>(mut a: Square<K>, mut b: Square<K>) -> Option<Square<K>> {
    for col in 0..K {
        let pivot = (col..K).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col] == 0.0 || !a[pivot][col].is_finite() {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let diagonal = a[col][col];
        for row in col + 1..K {
            let factor = a[row][col] / diagonal;
            if factor != 0.0 {
                for k in col..K {
                    a[row][k] -= factor * a[col][k];
                }
                for k in 0..K {
                    b[row][k] -= factor * b[col][k];
                }
            }
        }
    }
    for col in (0..K).rev() {
        let diagonal = a[col][col];
        for j in col + 1..K {
            let factor = a[col][j];
            if factor != 0.0 {
                let (upper, lower) = b.split_at_mut(j);
                for k in 0..K {
                    upper[col][k] -= factor * lower[0][k];
                }
            }
        }
        for value in b[col].iter_mut() {
            *value /= diagonal;
        }
    }
    Some(b)
}

/// e^A, or `None` when A is not finite or the Padé denominator is singular.
pub fn expm<const K: usize>(matrix: &SMatrix<f64, K, K>) -> Option<SMatrix<f64, K, K>> {
    if matrix.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let a: Square<K> = std::array::from_fn(|i| std::array::from_fn(|j| matrix[(i, j)]));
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
        let mut powers = [mul(&a, &a); 4];
        for j in 1..count {
            powers[j] = mul(&powers[j - 1], &powers[0]);
        }
        let mut u_terms = [(0.0, &powers[0]); 4];
        let mut v_terms = [(0.0, &powers[0]); 4];
        for j in 0..count {
            u_terms[j] = (b[2 * j + 3], &powers[j]);
            v_terms[j] = (b[2 * j + 2], &powers[j]);
        }
        let u = mul(&a, &combine(b[1], &u_terms[..count]));
        let v = combine(b[0], &v_terms[..count]);
        (u, v, 0)
    } else {
        let s = (norm / THETA_13).log2().ceil().max(0.0);
        if s > 1000.0 {
            return None;
        }
        let scale = 2f64.powi(-(s as i32));
        let mut a1 = a;
        for row in a1.iter_mut() {
            for x in row.iter_mut() {
                *x *= scale;
            }
        }
        let a2 = mul(&a1, &a1);
        let a4 = mul(&a2, &a2);
        let a6 = mul(&a4, &a2);
        let b = &B13;
        let u_high = combine(0.0, &[(b[13], &a6), (b[11], &a4), (b[9], &a2)]);
        let u_inner = mul(&a6, &u_high);
        let u_inner = combine(
            b[1],
            &[(1.0, &u_inner), (b[7], &a6), (b[5], &a4), (b[3], &a2)],
        );
        let u = mul(&a1, &u_inner);
        let v_high = combine(0.0, &[(b[12], &a6), (b[10], &a4), (b[8], &a2)]);
        let v_inner = mul(&a6, &v_high);
        let v = combine(
            b[0],
            &[(1.0, &v_inner), (b[6], &a6), (b[4], &a4), (b[2], &a2)],
        );
        (u, v, s as u32)
    };
    let mut p = v;
    let mut q = v;
    for i in 0..K {
        for j in 0..K {
            p[i][j] += u[i][j];
            q[i][j] -= u[i][j];
        }
    }
    let mut result = solve(q, p)?;
    for _ in 0..squarings {
        result = mul(&result, &result);
    }
    let out = SMatrix::<f64, K, K>::from_fn(|i, j| result[i][j]);
    out.iter().all(|x| x.is_finite()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Matrix2, Matrix3};

    #[test]
    fn rotation_and_shear_match_closed_forms() {
        for angle in [1e-4, 0.01, 0.3, 1.9, 4.0, 30.0, 700.0] {
            let a = Matrix2::new(0.0, angle, -angle, 0.0);
            let e = expm(&a).expect("finite");
            let (s, c) = angle.sin_cos();
            let want = Matrix2::new(c, s, -s, c);
            assert!(
                (e - want).abs().max() < 1e-13 * angle.max(1.0),
                "{angle}: {e} vs {want}"
            );
        }
        let n = Matrix3::new(0.0, 2.0, 3.0, 0.0, 0.0, 5.0, 0.0, 0.0, 0.0);
        let e = expm(&n).expect("finite");
        let want = Matrix3::new(1.0, 2.0, 3.0 + 5.0, 0.0, 1.0, 5.0, 0.0, 0.0, 1.0);
        assert!((e - want).abs().max() < 1e-14);
    }

    #[test]
    fn agrees_with_nalgebra_on_every_degree() {
        let base = Matrix3::new(-1.0, 0.5, 0.0, 0.2, -3.0, 1.0, 0.0, 4.0, -0.5);
        for scale in [1e-3, 0.05, 0.2, 0.5, 1.5, 4.0, 40.0] {
            let a = base * scale;
            let ours = expm(&a).expect("finite");
            let theirs = a.exp();
            let err = (ours - theirs).abs().max() / theirs.abs().max();
            assert!(err < 1e-13, "scale {scale}: {err}");
        }
    }

    #[test]
    fn refuses_non_finite_input() {
        assert!(expm(&Matrix2::new(f64::NAN, 0.0, 0.0, 1.0)).is_none());
        assert!(expm(&Matrix2::new(1e308, 0.0, 0.0, 1.0)).is_none());
    }
}
