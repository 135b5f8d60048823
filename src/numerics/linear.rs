//! Analysis of any linear time-invariant system x' = A x + B u, y = C x + D u:
//! eigenvalues and eigenvectors, numerical rank, controllability and observability
//! matrices, SISO transfer-function polynomials and frequency responses, and the
//! balancing of a matrix by powers of two.

use nalgebra::{Complex, DMatrix, DVector, Schur};

pub type C64 = Complex<f64>;

/// D^-1 A D with D diagonal, made of powers of two so that the scaling is exact and
/// each state's row and column of A have similar sizes (Parlett and Reinsch's
/// balancing): position and velocity states of a stiff plant differ by its frequency,
/// a filter's canonical form by w^2. Returns the balanced matrix and D's diagonal.
pub fn balance(a: &DMatrix<f64>) -> (DMatrix<f64>, DVector<f64>) {
    let n = a.nrows();
    let mut m = a.clone();
    let mut d = DVector::from_element(n, 1.0);
    for _ in 0..100 {
        let mut converged = true;
        for i in 0..n {
            let column: f64 = (0..n).filter(|&j| j != i).map(|j| m[(j, i)].abs()).sum();
            let row: f64 = (0..n).filter(|&j| j != i).map(|j| m[(i, j)].abs()).sum();
            if let Some(scale) = balancing_scale(column, row) {
                converged = false;
                // x_i = scale x~_i: row i over scale, column i times scale.
                for j in 0..n {
                    m[(i, j)] /= scale;
                    m[(j, i)] *= scale;
                }
                d[i] *= scale;
            }
        }
        if converged {
            break;
        }
    }
    (m, d)
}

/// The power of two that balances a state whose column and row (off the diagonal)
/// have these sums, when it pays (Parlett and Reinsch's test); `None` for a state
/// with an empty row or column, or one already balanced.
pub fn balancing_scale(column: f64, row: f64) -> Option<f64> {
    if column == 0.0 || row == 0.0 {
        return None;
    }
    let (mut c, mut scale) = (column, 1.0);
    while c < row / 2.0 {
        c *= 4.0;
        scale *= 2.0;
    }
    while c >= 2.0 * row {
        c /= 4.0;
        scale /= 2.0;
    }
    ((c + row / (scale * scale)) * scale < 0.95 * (column + row)).then_some(scale)
}

/// Eigenvalues of a square matrix, conjugate pairs adjacent, ordered by increasing
/// magnitude (then positive imaginary part first); `None` if the Schur iteration fails.
pub fn eigenvalues(a: &DMatrix<f64>) -> Option<Vec<C64>> {
    if a.iter().any(|v| !v.is_finite()) {
        return None;
    }
    let schur = Schur::try_new(a.clone(), f64::EPSILON, 100_000)?;
    let mut values: Vec<C64> = schur.complex_eigenvalues().iter().copied().collect();
    values.sort_by(|x, y| {
        x.norm()
            .total_cmp(&y.norm())
            .then(y.im.total_cmp(&x.im))
            .then(x.re.total_cmp(&y.re))
    });
    Some(values)
}

/// A unit eigenvector of `a` for eigenvalue `lambda`: by inverse iteration (two solves
/// with one LU of A - lambda I, whose near-zero pivot is what makes it converge at
/// once), checked by its residual; else the right singular vector of A - lambda I for
/// its smallest singular value.
pub fn eigenvector(a: &DMatrix<f64>, lambda: C64) -> DVector<C64> {
    let n = a.nrows();
    let shifted = a.map(|v| C64::new(v, 0.0)) - DMatrix::<C64>::identity(n, n) * lambda;
    let lu = shifted.clone().lu();
    let mut x = DVector::from_fn(n, |i, _| C64::new(1.0 / (i + 1) as f64, 0.0));
    let mut solved = true;
    for _ in 0..2 {
        match lu.solve(&x) {
            Some(y) if y.norm().is_finite() && y.norm() > 0.0 => x = y.unscale(y.norm()),
            _ => {
                solved = false;
                break;
            }
        }
    }
    let scale = a.norm().max(lambda.norm()).max(f64::MIN_POSITIVE);
    if solved && (&shifted * &x).norm() <= 1e-12 * scale {
        return x;
    }
    let svd = shifted.svd(false, true);
    let smallest = svd
        .singular_values
        .iter()
        .enumerate()
        .min_by(|x, y| x.1.total_cmp(y.1))
        .map(|(i, _)| i)
        .unwrap_or(0);
    match svd.v_t {
        Some(v_t) => v_t.row(smallest).adjoint(),
        None => DVector::zeros(n),
    }
}

/// The numerical rank of a matrix with the singular values it was judged from.
#[derive(Debug, Clone, PartialEq)]
pub struct Rank {
    pub rank: usize,
    /// Descending.
    pub singular_values: Vec<f64>,
    /// Singular values above this count: max(rows, cols) * eps * largest, as numpy's
    /// matrix_rank uses.
    pub tolerance: f64,
}

pub fn rank(m: &DMatrix<f64>) -> Rank {
    let mut singular_values: Vec<f64> = m
        .clone()
        .svd(false, false)
        .singular_values
        .iter()
        .copied()
        .collect();
    singular_values.sort_by(|x, y| y.total_cmp(x));
    let largest = singular_values.first().copied().unwrap_or(0.0);
    let tolerance = m.nrows().max(m.ncols()) as f64 * f64::EPSILON * largest;
    let rank = singular_values.iter().filter(|&&s| s > tolerance).count();
    Rank {
        rank,
        singular_values,
        tolerance,
    }
}

/// The frequency that scales the Krylov blocks: the largest eigenvalue magnitude of A
/// (1 when that is zero), so that A^k B / w^k have comparable sizes and the rank test
/// does not depend on units. Takes the eigenvalues the caller already has.
pub fn krylov_scale(eigenvalues: &[C64]) -> f64 {
    let w = eigenvalues.iter().map(|l| l.norm()).fold(0.0, f64::max);
    if w > 0.0 && w.is_finite() {
        w
    } else {
        1.0
    }
}

/// [B, (A/w) B, ..., (A/w)^(n-1) B] with w from [`krylov_scale`]; same rank as the
/// controllability matrix.
pub fn controllability_matrix(a: &DMatrix<f64>, b: &DMatrix<f64>, w: f64) -> DMatrix<f64> {
    let n = a.nrows();
    let scaled = a / w;
    let mut blocks = Vec::with_capacity(n);
    let mut block = b.clone();
    for _ in 0..n {
        let next = &scaled * &block;
        blocks.push(block);
        block = next;
    }
    let mut out = DMatrix::zeros(n, b.ncols() * n);
    for (k, blk) in blocks.iter().enumerate() {
        out.view_mut((0, k * b.ncols()), (n, b.ncols()))
            .copy_from(blk);
    }
    out
}

/// [C; C (A/w); ...; C (A/w)^(n-1)]: the dual of [`controllability_matrix`].
pub fn observability_matrix(a: &DMatrix<f64>, c: &DMatrix<f64>, w: f64) -> DMatrix<f64> {
    controllability_matrix(&a.transpose(), &c.transpose(), w).transpose()
}

/// Faddeev-LeVerrier: det(sI - A) = sum c_k s^k and adj(sI - A) = sum M_k s^(n-k),
/// from traces and products alone, so structural zeros of a numerator come out exactly
/// zero instead of as the difference of two characteristic polynomials.
struct Resolvent {
    /// det(sI - A), highest power first (monic).
    characteristic: Vec<f64>,
    /// M_1 .. M_n: the coefficient of s^(n-k) in adj(sI - A).
    adjugate: Vec<DMatrix<f64>>,
    /// The same recursion in absolute values: a bound on the size of every term that
    /// went into each M_k, hence on its rounding error (a running error bound).
    adjugate_bound: Vec<DMatrix<f64>>,
}

fn resolvent(a: &DMatrix<f64>) -> Resolvent {
    let n = a.nrows();
    let identity = DMatrix::<f64>::identity(n, n);
    let a_abs = a.abs();
    let mut characteristic = vec![1.0];
    let mut adjugate = Vec::with_capacity(n);
    let mut adjugate_bound = Vec::with_capacity(n);
    let mut m = DMatrix::<f64>::zeros(n, n);
    let mut m_abs = DMatrix::<f64>::zeros(n, n);
    for k in 1..=n {
        m = a * &m + &identity * characteristic[k - 1];
        m_abs = &a_abs * &m_abs + &identity * characteristic[k - 1].abs();
        let am = a * &m;
        characteristic.push(-am.trace() / k as f64);
        adjugate.push(m.clone());
        adjugate_bound.push(m_abs.clone());
    }
    Resolvent {
        characteristic,
        adjugate,
        adjugate_bound,
    }
}

/// A SISO transfer function num(s)/den(s), highest power first, den monic.
#[derive(Debug, Clone, PartialEq)]
pub struct TransferFunction {
    pub num: Vec<f64>,
    pub den: Vec<f64>,
}

impl TransferFunction {
    pub fn eval(&self, s: C64) -> C64 {
        horner(&self.num, s) / horner(&self.den, s)
    }

    /// G(0); infinite when den(0) = 0.
    pub fn dc_gain(&self) -> f64 {
        let num0 = self.num.last().copied().unwrap_or(0.0);
        let den0 = self.den.last().copied().unwrap_or(0.0);
        num0 / den0
    }
}

pub fn horner(coefficients: &[f64], s: C64) -> C64 {
    coefficients
        .iter()
        .fold(C64::new(0.0, 0.0), |acc, &c| acc * s + c)
}

/// The transfer function from input column `b` to output row `c` with feedthrough
/// `d`: num = c adj(sI - A) b + d det(sI - A), den = det(sI - A); both of length n+1.
pub fn transfer_function(
    a: &DMatrix<f64>,
    b: &DVector<f64>,
    c: &nalgebra::RowDVector<f64>,
    d: f64,
) -> TransferFunction {
    let Resolvent {
        characteristic,
        adjugate,
        adjugate_bound,
    } = resolvent(a);
    let mut num: Vec<f64> = characteristic.iter().map(|q| d * q).collect();
    // Each coefficient's rounding bound: a sum smaller than that is zero.
    let mut bound: Vec<f64> = characteristic.iter().map(|q| (d * q).abs()).collect();
    let (c_abs, b_abs) = (c.abs(), b.abs());
    for (k, (m, m_abs)) in adjugate.iter().zip(&adjugate_bound).enumerate() {
        num[k + 1] += (c * m * b)[(0, 0)];
        bound[k + 1] += (&c_abs * m_abs * &b_abs)[(0, 0)];
    }
    let n = a.nrows() as f64;
    for (value, bound) in num.iter_mut().zip(bound) {
        if value.abs() <= 4.0 * n * n * f64::EPSILON * bound {
            *value = 0.0;
        }
    }
    TransferFunction {
        num,
        den: characteristic,
    }
}

/// C (jwI - A)^-1 B + D at angular frequency w, evaluated directly (not through
/// polynomials); `None` when jwI - A is singular.
pub fn frequency_response(
    a: &DMatrix<f64>,
    b: &DMatrix<f64>,
    c: &DMatrix<f64>,
    d: &DMatrix<f64>,
    w: f64,
) -> Option<DMatrix<C64>> {
    let n = a.nrows();
    let complex = |m: &DMatrix<f64>| m.map(|v| C64::new(v, 0.0));
    let lhs = DMatrix::<C64>::identity(n, n) * C64::new(0.0, w) - complex(a);
    let x = lhs.lu().solve(&complex(b))?;
    Some(complex(c) * x + complex(d))
}

/// Phases in degrees, unwrapped along the sequence so that no step exceeds 180.
pub fn unwrap_degrees(phases: &[f64]) -> Vec<f64> {
    let mut out = Vec::with_capacity(phases.len());
    let mut offset = 0.0;
    let mut previous: Option<f64> = None;
    for &p in phases {
        if let Some(prev) = previous {
            let jump = p + offset - prev;
            offset -= 360.0 * (jump / 360.0).round();
        }
        let value = p + offset;
        out.push(value);
        previous = Some(value);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn oscillator_eigenvalues_and_transfer_function() {
        // x'' + 2 z w x' + w^2 x = w^2 u
        let (w, z) = (3.0, 0.2);
        let a = DMatrix::from_row_slice(2, 2, &[0.0, 1.0, -w * w, -2.0 * z * w]);
        let b = DVector::from_vec(vec![0.0, w * w]);
        let c = nalgebra::RowDVector::from_vec(vec![1.0, 0.0]);
        let eig = eigenvalues(&a).expect("converges");
        assert!((eig[0] - C64::new(-z * w, w * (1.0 - z * z).sqrt())).norm() < 1e-12);
        let tf = transfer_function(&a, &b, &c, 0.0);
        let expected_den = [1.0, 2.0 * z * w, w * w];
        for (x, y) in tf.den.iter().zip(expected_den) {
            assert!((x - y).abs() < 1e-12);
        }
        assert!(tf.num[0].abs() < 1e-12 && tf.num[1].abs() < 1e-12);
        assert!((tf.num[2] - w * w).abs() < 1e-12);
        assert!((tf.dc_gain() - 1.0).abs() < 1e-12);
        let h = frequency_response(
            &a,
            &DMatrix::from_column_slice(2, 1, b.as_slice()),
            &DMatrix::from_row_slice(1, 2, c.as_slice()),
            &DMatrix::zeros(1, 1),
            w,
        )
        .expect("regular");
        // At resonance |G| = 1/(2 z), phase -90 degrees.
        assert!((h[(0, 0)].norm() - 1.0 / (2.0 * z)).abs() < 1e-12);
        assert!((h[(0, 0)].arg().to_degrees() + 90.0).abs() < 1e-9);
    }

    #[test]
    fn rank_of_uncontrollable_pair() {
        // Two identical decoupled integrators driven by the same input: rank 1.
        let a = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -1.0]);
        let b = DMatrix::from_column_slice(2, 1, &[1.0, 1.0]);
        let w = krylov_scale(&eigenvalues(&a).expect("converges"));
        assert_eq!(rank(&controllability_matrix(&a, &b, w)).rank, 1);
        let b2 = DMatrix::from_column_slice(2, 1, &[1.0, 0.5]);
        let a2 = DMatrix::from_row_slice(2, 2, &[-1.0, 0.0, 0.0, -2.0]);
        let w2 = krylov_scale(&eigenvalues(&a2).expect("converges"));
        assert_eq!(rank(&controllability_matrix(&a2, &b2, w2)).rank, 2);
    }

    #[test]
    fn eigenvector_satisfies_definition() {
        let a = DMatrix::from_row_slice(3, 3, &[0.0, 1.0, 0.0, -4.0, -0.4, 1.0, 0.0, 0.0, -3.0]);
        for lambda in eigenvalues(&a).expect("converges") {
            let v = eigenvector(&a, lambda);
            let residual = a.map(|x| C64::new(x, 0.0)) * &v - &v * lambda;
            assert!(residual.norm() < 1e-12 && (v.norm() - 1.0).abs() < 1e-12);
        }
    }

    #[test]
    fn unwrap_removes_jumps() {
        let phases = [170.0, -175.0, -160.0, 179.0];
        assert_eq!(
            unwrap_degrees(&phases),
            vec![170.0, 185.0, 200.0, 179.0 + 0.0]
        );
    }
}
