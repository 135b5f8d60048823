//! Road profiles as exact functions of time: displacement zr(t) and its first two
//! derivatives, so that an importer can pass zr' to QuarterCar's input derivative.

use std::f64::consts::PI;

/// Standard ISO 8608 reference spatial frequency n0 [cycles/m].
pub const ISO_N0: f64 = 0.1;
/// The synthesised spatial-frequency band [cycles/m]: ISO 8608's classification range.
pub const ISO_BAND: (f64, f64) = (0.011, 2.83);
/// Sinusoids in the synthesis, one per logarithmic band.
pub const ISO_WAVES: usize = 200;

/// Gd(n0) of ISO 8608 class 1..8 (A..H) [m^3]: 16e-6 times 4^(class - 1).
pub fn iso_gd_n0(class: i32) -> f64 {
    16e-6 * 4f64.powi(class - 1)
}

/// The displacement PSD of a class at spatial frequency n (waviness 2) [m^3].
pub fn iso_psd(class: i32, n: f64) -> f64 {
    iso_gd_n0(class) * (n / ISO_N0).powi(-2)
}

/// zr, zr', zr'' at one instant.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sample {
    pub zr: f64,
    pub zr_dot: f64,
    pub zr_ddot: f64,
}

/// One sinusoid of a synthesised random road: a cos(omega t + phase).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Wave {
    pub amplitude: f64,
    pub omega: f64,
    pub phase: f64,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Profile {
    /// Paper 2's pneumatic road: a square command of `amplitude`, `period`, high for
    /// `width` (fraction) of each period from `start` on, through a first-order lag of
    /// time constant `tau` (0: the square wave itself).
    Pulse {
        amplitude: f64,
        period: f64,
        width: f64,
        start: f64,
        tau: f64,
    },
    /// A (1 - cos) bump of `height` and `length`, driven over at `speed` from `start`.
    Bump {
        height: f64,
        length: f64,
        speed: f64,
        start: f64,
    },
    Sine {
        amplitude: f64,
        frequency: f64,
    },
    /// A linear sweep from `f_start` to `f_end` over `duration`, then on at `f_end`.
    Sweep {
        amplitude: f64,
        f_start: f64,
        f_end: f64,
        duration: f64,
    },
    /// A sum of sinusoids with random phases whose spectrum is the class's PSD.
    Random {
        waves: Vec<Wave>,
    },
    /// A flat road (a one-sided obstacle's other track).
    Flat,
}

/// splitmix64: a small, fully specified generator, the same on every platform.
pub struct SplitMix64(pub u64);

impl SplitMix64 {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn next_f64(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// The sinusoids of an ISO 8608 road of `class` at `speed` [m/s]: one per logarithmic
/// band [e_i, e_i+1] at its geometric centre n_i, amplitude sqrt(2 Gd(n_i) dn_i), so
/// that the variance sum Gd(n_i) dn_i equals the PSD integral over the band exactly.
pub fn iso_waves(class: i32, speed: f64, seed: i64) -> Vec<Wave> {
    let (lo, hi) = ISO_BAND;
    let ratio = (hi / lo).powf(1.0 / ISO_WAVES as f64);
    let mut rng = SplitMix64(seed as u64);
    (0..ISO_WAVES)
        .map(|i| {
            let e0 = lo * ratio.powi(i as i32);
            let e1 = e0 * ratio;
            let n = (e0 * e1).sqrt();
            Wave {
                amplitude: (2.0 * iso_psd(class, n) * (e1 - e0)).sqrt(),
                omega: 2.0 * PI * n * speed,
                phase: 2.0 * PI * rng.next_f64(),
            }
        })
        .collect()
}

impl Profile {
    pub fn sample(&self, t: f64) -> Sample {
        match self {
            Profile::Flat => Sample {
                zr: 0.0,
                zr_dot: 0.0,
                zr_ddot: 0.0,
            },
            Profile::Pulse {
                amplitude,
                period,
                width,
                start,
                tau,
            } => pulse(*amplitude, *period, *width, *start, *tau, t),
            Profile::Bump {
                height,
                length,
                speed,
                start,
            } => {
                let x = speed * (t - start);
                if x < 0.0 || x >= *length {
                    return Sample {
                        zr: 0.0,
                        zr_dot: 0.0,
                        zr_ddot: 0.0,
                    };
                }
                let k = 2.0 * PI / length;
                let (s, c) = (k * x).sin_cos();
                Sample {
                    zr: 0.5 * height * (1.0 - c),
                    zr_dot: 0.5 * height * k * speed * s,
                    zr_ddot: 0.5 * height * (k * speed).powi(2) * c,
                }
            }
            Profile::Sine {
                amplitude,
                frequency,
            } => {
                let w = 2.0 * PI * frequency;
                let (s, c) = (w * t).sin_cos();
                Sample {
                    zr: amplitude * s,
                    zr_dot: amplitude * w * c,
                    zr_ddot: -amplitude * w * w * s,
                }
            }
            Profile::Sweep {
                amplitude,
                f_start,
                f_end,
                duration,
            } => {
                // Phase 2 pi (f0 t + (f1 - f0) t^2 / 2T) during the sweep, then at f1.
                let rate = (f_end - f_start) / duration;
                let (phase, frequency, chirp) = if t <= *duration {
                    (
                        2.0 * PI * (f_start * t + 0.5 * rate * t * t),
                        f_start + rate * t,
                        rate,
                    )
                } else {
                    let at_end = 2.0 * PI * (f_start * duration + 0.5 * rate * duration * duration);
                    (at_end + 2.0 * PI * f_end * (t - duration), *f_end, 0.0)
                };
                let (s, c) = phase.sin_cos();
                let w = 2.0 * PI * frequency;
                Sample {
                    zr: amplitude * s,
                    zr_dot: amplitude * w * c,
                    zr_ddot: amplitude * (2.0 * PI * chirp * c - w * w * s),
                }
            }
            Profile::Random { waves } => {
                let mut out = Sample {
                    zr: 0.0,
                    zr_dot: 0.0,
                    zr_ddot: 0.0,
                };
                for wave in waves {
                    let (s, c) = (wave.omega * t + wave.phase).sin_cos();
                    out.zr += wave.amplitude * c;
                    out.zr_dot -= wave.amplitude * wave.omega * s;
                    out.zr_ddot -= wave.amplitude * wave.omega * wave.omega * c;
                }
                out
            }
        }
    }
}

/// The lagged pulse train in closed form: within period k the displacement starts at
/// r_k = beta (1 - alpha^k) / (1 - alpha) (alpha = e^{-P/tau}), rises towards the
/// amplitude while the command is high, and decays while it is low.
fn pulse(amplitude: f64, period: f64, width: f64, start: f64, tau: f64, t: f64) -> Sample {
    let zero = Sample {
        zr: 0.0,
        zr_dot: 0.0,
        zr_ddot: 0.0,
    };
    if t < start {
        return zero;
    }
    let elapsed = t - start;
    let k = (elapsed / period).floor();
    let s = elapsed - k * period;
    let high_time = width * period;
    let high = s < high_time;
    let command = if high { amplitude } else { 0.0 };
    if tau <= 0.0 {
        return Sample {
            zr: command,
            ..zero
        };
    }
    let alpha = (-period / tau).exp();
    let beta = amplitude * (-(period - high_time) / tau).exp() * (1.0 - (-high_time / tau).exp());
    let r_k = if alpha < 1.0 {
        beta * (1.0 - alpha.powf(k)) / (1.0 - alpha)
    } else {
        0.0
    };
    let r = if high {
        amplitude + (r_k - amplitude) * (-s / tau).exp()
    } else {
        let at_fall = amplitude + (r_k - amplitude) * (-high_time / tau).exp();
        at_fall * (-(s - high_time) / tau).exp()
    };
    let r_dot = (command - r) / tau;
    Sample {
        zr: r,
        zr_dot: r_dot,
        zr_ddot: -r_dot / tau,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn square_pulse_timing_width_and_amplitude() {
        let p = Profile::Pulse {
            amplitude: 0.02,
            period: 2.0,
            width: 0.25,
            start: 1.0,
            tau: 0.0,
        };
        assert_eq!(p.sample(0.99).zr, 0.0);
        assert_eq!(p.sample(1.0).zr, 0.02);
        assert_eq!(p.sample(1.49).zr, 0.02);
        assert_eq!(p.sample(1.51).zr, 0.0);
        assert_eq!(p.sample(3.2).zr, 0.02);
    }

    #[test]
    fn lagged_pulse_solves_the_lag_equation() {
        // tau r' = c - r, checked against a fine explicit integration.
        let (a, period, width, start, tau) = (0.01, 1.0, 0.5, 0.2, 0.08);
        let p = Profile::Pulse {
            amplitude: a,
            period,
            width,
            start,
            tau,
        };
        let dt = 1e-6;
        let mut r = 0.0;
        let mut t = start;
        while t < 3.7 {
            let c = if ((t - start) % period) < width * period {
                a
            } else {
                0.0
            };
            r += dt * (c - r) / tau;
            t += dt;
        }
        let exact = p.sample(t);
        assert!((exact.zr - r).abs() < 1e-7, "{} vs {r}", exact.zr);
        // The derivative is the lag equation's right-hand side.
        let h = 1e-7;
        let fd = (p.sample(2.3 + h).zr - p.sample(2.3 - h).zr) / (2.0 * h);
        assert!((fd - p.sample(2.3).zr_dot).abs() < 1e-6 * a / tau);
    }

    #[test]
    fn derivatives_match_finite_differences() {
        let profiles = [
            Profile::Bump {
                height: 0.05,
                length: 0.5,
                speed: 10.0,
                start: 0.1,
            },
            Profile::Sine {
                amplitude: 0.02,
                frequency: 1.5,
            },
            Profile::Sweep {
                amplitude: 0.01,
                f_start: 0.5,
                f_end: 20.0,
                duration: 10.0,
            },
            Profile::Random {
                waves: iso_waves(3, 15.0, 7),
            },
        ];
        for p in &profiles {
            for t in [0.1234, 3.3, 11.7] {
                let h = 1e-6;
                let (a, b) = (p.sample(t - h), p.sample(t + h));
                let s = p.sample(t);
                let scale = s.zr_dot.abs().max(1e-3);
                assert!(
                    ((b.zr - a.zr) / (2.0 * h) - s.zr_dot).abs() < 1e-5 * scale,
                    "{p:?} at {t}"
                );
                let scale2 = s.zr_ddot.abs().max(1e-2);
                assert!(
                    ((b.zr_dot - a.zr_dot) / (2.0 * h) - s.zr_ddot).abs() < 1e-4 * scale2,
                    "{p:?} at {t}"
                );
            }
        }
    }

    #[test]
    fn iso_classes_grow_by_factor_four_and_are_deterministic() {
        assert_eq!(iso_gd_n0(1), 16e-6);
        assert!((iso_gd_n0(8) - 262144e-6).abs() < 1e-15);
        assert_eq!(iso_waves(4, 20.0, 99), iso_waves(4, 20.0, 99));
        assert_ne!(iso_waves(4, 20.0, 99), iso_waves(4, 20.0, 100));
        let variance: f64 = iso_waves(3, 10.0, 1)
            .iter()
            .map(|w| w.amplitude * w.amplitude / 2.0)
            .sum();
        let (lo, hi) = ISO_BAND;
        let integral = iso_gd_n0(3) * ISO_N0 * ISO_N0 * (1.0 / lo - 1.0 / hi);
        assert!((variance - integral).abs() < 1e-12 * integral);
    }
}
