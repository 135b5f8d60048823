//! A bracketed root of a scalar function: Brent's method (inverse quadratic
//! interpolation, secant and bisection), which never leaves its bracket and converges
//! superlinearly on smooth functions. Event location uses it on exact trajectories.

/// Where `f` changes sign in [a, b], given f(a) and f(b) of opposite signs (or one of
/// them zero): returns the bracket's end on b's side of the sign change, `tolerance`
/// or closer to the root, and how many evaluations it took.
pub fn brent(
    mut f: impl FnMut(f64) -> f64,
    (a, fa): (f64, f64),
    (b, fb): (f64, f64),
    tolerance: f64,
    max_evaluations: usize,
) -> (f64, usize) {
    // Keep `b_side` the point whose sign matches f(b), so the answer stays on that side.
    let (mut a, mut fa, mut b, mut fb) = (a, fa, b, fb);
    if fb == 0.0 {
        return (b, 0);
    }
    let b_negative = fb < 0.0;
    let mut c = a;
    let mut fc = fa;
    let mut d = b - a;
    let mut e = d;
    let mut evaluations = 0;
    let mut on_b_side = b;
    while evaluations < max_evaluations {
        if (fb > 0.0) == (fc > 0.0) {
            c = a;
            fc = fa;
            d = b - a;
            e = d;
        }
        if fc.abs() < fb.abs() {
            a = b;
            b = c;
            c = a;
            fa = fb;
            fb = fc;
            fc = fa;
        }
        let half = 0.5 * (c - b);
        if half.abs() <= 0.5 * tolerance || fb == 0.0 {
            break;
        }
        if e.abs() >= tolerance && fa.abs() > fb.abs() {
            let s = fb / fa;
            let (mut p, mut q) = if a == c {
                (2.0 * half * s, 1.0 - s)
            } else {
                let q0 = fa / fc;
                let r = fb / fc;
                (
                    s * (2.0 * half * q0 * (q0 - r) - (b - a) * (r - 1.0)),
                    (q0 - 1.0) * (r - 1.0) * (s - 1.0),
                )
            };
            if p > 0.0 {
                q = -q;
            } else {
                p = -p;
            }
            if 2.0 * p < (3.0 * half * q - (0.5 * tolerance * q).abs()).min((e * q).abs()) {
                e = d;
                d = p / q;
            } else {
                d = half;
                e = d;
            }
        } else {
            d = half;
            e = d;
        }
        a = b;
        fa = fb;
        b += if d.abs() > 0.5 * tolerance {
            d
        } else {
            (0.5 * tolerance).copysign(half)
        };
        fb = f(b);
        evaluations += 1;
        if (fb < 0.0) == b_negative || fb == 0.0 {
            on_b_side = b;
        }
    }
    // The bracket's end with f(b)'s sign: b or c, whichever has it.
    let end = if (fb < 0.0) == b_negative || fb == 0.0 {
        b
    } else if (fc < 0.0) == b_negative {
        c
    } else {
        on_b_side
    };
    (end, evaluations)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn finds_roots_to_the_tolerance_on_the_sign_side_asked() {
        let f = |x: f64| x.cos() - x;
        let root = 0.739_085_133_215_160_6;
        let (x, n) = brent(f, (0.0, f(0.0)), (1.0, f(1.0)), 1e-14, 100);
        assert!((x - root).abs() <= 1e-14, "{x}");
        assert!(f(x) <= 0.0, "on the side of f(1) < 0");
        assert!(n < 12, "{n} evaluations");
        let g = |x: f64| (x - 0.3).powi(3);
        let (x, _) = brent(g, (1.0, g(1.0)), (0.0, g(0.0)), 1e-13, 200);
        assert!((x - 0.3).abs() <= 1e-4 && g(x) <= 0.0, "{x}");
    }
}
