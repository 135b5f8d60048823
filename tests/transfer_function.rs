//! The implemented state space against closed forms: seed 1's final Zs/Zr formula and
//! the Zu/Zr and Zs/Fa that follow from the same equations (Bt = 0), compared as
//! frequency responses C (jwI - A)^-1 B + D at many frequencies.

use nalgebra::{Complex, SMatrix};
use suspension_fmu::models::quarter_car::equations::{Parameters, INPUTS, OUTPUTS, STATES};

type C64 = Complex<f64>;

fn frequency_response(p: &Parameters, w: f64) -> SMatrix<C64, OUTPUTS, INPUTS> {
    let ss = p.state_space();
    let s = C64::new(0.0, w);
    let a = ss.a.map(|v| C64::new(v, 0.0));
    let si_minus_a = SMatrix::<C64, STATES, STATES>::identity() * s - a;
    let b = ss.b.map(|v| C64::new(v, 0.0));
    let x = si_minus_a
        .lu()
        .solve(&b)
        .expect("s I - A is regular on the imaginary axis");
    ss.c.map(|v| C64::new(v, 0.0)) * x + ss.d.map(|v| C64::new(v, 0.0))
}

/// Seed 1: Zs/Zr = Kt (Bs s + Ks) / (Ms Mu s^4 + (Ms+Mu) Bs s^3
///                 + (Kt Ms + (Ms+Mu) Ks) s^2 + Kt Bs s + Kt Ks).
fn seed1_denominator(p: &Parameters, s: C64) -> C64 {
    let s2 = s * s;
    s2 * s2 * (p.ms * p.mu)
        + s2 * s * ((p.ms + p.mu) * p.bs)
        + s2 * (p.kt * p.ms + (p.ms + p.mu) * p.ks)
        + s * (p.kt * p.bs)
        + p.kt * p.ks
}

fn parameter_sets() -> Vec<(&'static str, Parameters)> {
    vec![
        ("passenger car", Parameters::default()),
        (
            "heavy truck corner",
            Parameters {
                ms: 4500.0,
                mu: 600.0,
                ks: 400_000.0,
                bs: 20_000.0,
                kt: 3_000_000.0,
                bt: 0.0,
            },
        ),
        (
            "seed 2 lab rig",
            Parameters {
                ms: 4.59,
                mu: 1.48,
                ks: 1200.0,
                bs: 15.0,
                kt: 6000.0,
                bt: 0.0,
            },
        ),
        (
            "undamped",
            Parameters {
                bs: 0.0,
                ..Parameters::default()
            },
        ),
    ]
}

fn close(a: C64, b: C64) -> bool {
    (a - b).norm() <= 1e-9 * b.norm().max(1e-300)
}

#[test]
fn zs_over_zr_is_seed_1s_formula() {
    for (name, p) in parameter_sets() {
        for k in 0..60 {
            let w = 0.1 * 1.2f64.powi(k); // 0.1 .. ~5e3 rad/s
            let s = C64::new(0.0, w);
            let seed = (s * p.bs + p.ks) * p.kt / seed1_denominator(&p, s);
            let h = frequency_response(&p, w)[(0, 0)];
            assert!(close(h, seed), "{name} at {w} rad/s: {h} vs seed 1 {seed}");
        }
    }
}

#[test]
fn zu_over_zr_and_zs_over_fa_match_closed_forms() {
    for (name, p) in parameter_sets() {
        for k in 0..60 {
            let w = 0.1 * 1.2f64.powi(k);
            let s = C64::new(0.0, w);
            let den = seed1_denominator(&p, s);
            let h = frequency_response(&p, w);
            let zu_zr = (s * s * p.ms + s * p.bs + p.ks) * p.kt / den;
            let zs_fa = (s * s * p.mu + p.kt) / den;
            assert!(close(h[(1, 0)], zu_zr), "{name} zu/zr at {w}");
            assert!(close(h[(0, 1)], zs_fa), "{name} zs/Fa at {w}");
            // acc_s = s^2 zs, tire_defl = zu - zr
            assert!(
                close(h[(4, 0)], s * s * h[(0, 0)]),
                "{name} acc_s/zr at {w}"
            );
            assert!(
                close(h[(7, 0)], h[(1, 0)] - 1.0),
                "{name} tire_defl/zr at {w}"
            );
        }
    }
}
