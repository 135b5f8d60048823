//! Adaptive Gauss-Kronrod quadrature (7-point Gauss, 15-point Kronrod) of a smooth
//! function over a finite interval, for the frequency-domain integrals of the random
//! road statistics. Owns the nodes and weights and the bisection rule.

#![forbid(unsafe_code)]

/// Kronrod nodes on [0, 1] (the odd ones are Gauss's) and their weights.
const NODES: [f64; 8] = [
    0.991_455_371_120_812_6,
    0.949_107_912_342_758_5,
    0.864_864_423_359_769_1,
    0.741_531_185_599_394_4,
    0.586_087_235_467_691_1,
    0.405_845_151_377_397_2,
    0.207_784_955_007_898_5,
    0.0,
];
const KRONROD: [f64; 8] = [
    0.022_935_322_010_529_22,
    0.063_092_092_629_978_55,
    0.104_790_010_322_250_2,
    0.140_653_259_715_525_9,
    0.169_004_726_639_267_9,
    0.190_350_578_064_785_4,
    0.204_432_940_075_298_9,
    0.209_482_141_084_727_8,
];
const GAUSS: [f64; 4] = [
    0.129_484_966_168_869_7,
    0.279_705_391_489_276_7,
    0.381_830_050_505_118_9,
    0.417_959_183_673_469_4,
];

/// (Kronrod estimate, |Kronrod - Gauss|) on [lo, hi].
fn rule(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, f64) {
    let (mid, half) = ((lo + hi) / 2.0, (hi - lo) / 2.0);
    let centre = f(mid);
    let (mut kronrod, mut gauss) = (KRONROD[7] * centre, GAUSS[3] * centre);
    for i in 0..7 {
        let pair = f(mid - half * NODES[i]) + f(mid + half * NODES[i]);
        kronrod += KRONROD[i] * pair;
        if i % 2 == 1 {
            gauss += GAUSS[i / 2] * pair;
        }
    }
    (kronrod * half, (kronrod - gauss).abs() * half)
}

/// One interval and its rule's estimate and error.
struct Piece {
    lo: f64,
    hi: f64,
    value: f64,
    error: f64,
}

impl PartialEq for Piece {
    fn eq(&self, other: &Self) -> bool {
        self.error.total_cmp(&other.error).is_eq()
    }
}
impl Eq for Piece {}
impl PartialOrd for Piece {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Piece {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.error.total_cmp(&other.error)
    }
}

fn piece(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64) -> Piece {
    let (value, error) = rule(f, lo, hi);
    Piece {
        lo,
        hi,
        value,
        error,
    }
}

/// The integral of `f` over [lo, hi], bisecting the interval with the largest error
/// estimate until the total error is within `relative` of the result (or after
/// 100,000 bisections: the best estimate then). NaN if `f` is.
pub fn integrate(f: &dyn Fn(f64) -> f64, lo: f64, hi: f64, relative: f64) -> f64 {
    let first = piece(f, lo, hi);
    let (mut total, mut error) = (first.value, first.error);
    let mut pieces = std::collections::BinaryHeap::from([first]);
    for _ in 0..100_000 {
        if !total.is_finite() || error <= relative * total.abs() {
            break;
        }
        let Some(worst) = pieces.pop() else { break };
        let m = (worst.lo + worst.hi) / 2.0;
        let (left, right) = (piece(f, worst.lo, m), piece(f, m, worst.hi));
        total += left.value + right.value - worst.value;
        error += left.error + right.error - worst.error;
        pieces.push(left);
        pieces.push(right);
    }
    // Sum afresh: the running total carries the rounding of every update.
    pieces.iter().map(|p| p.value).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrates_known_functions() {
        let pi = integrate(&|x: f64| 4.0 / (1.0 + x * x), 0.0, 1.0, 1e-13);
        assert!((pi - std::f64::consts::PI).abs() < 1e-13, "{pi}");
        // A narrow peak: the integral of 1 / (1 + (100 (x - 0.3))^2) over [0, 1].
        let peak = integrate(
            &|x: f64| 1.0 / (1.0 + (100.0 * (x - 0.3)).powi(2)),
            0.0,
            1.0,
            1e-12,
        );
        let exact = ((70.0f64).atan() + (30.0f64).atan()) / 100.0;
        assert!((peak - exact).abs() < 1e-12 * exact, "{peak} vs {exact}");
    }
}
