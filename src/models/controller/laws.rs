//! The control laws of the Controller, as pure functions of what one suspension corner
//! measures: the semi-active laws give a damping command c (the damper's force on the
//! body is -c v_rel, v_rel = vs - vu the extension rate), the active ones an actuator
//! force Fa (+ pushes the body up). Owns the laws' codes, their gains and the checks of
//! those gains. The forms are the usual ones (REFERENCES.md): skyhook (Karnopp et al.
//! 1974), groundhook, hybrid (Goncalves and Ahmadian 2003), acceleration-driven
//! damping (Savaresi et al.), and linear state feedback (the LQR of `analysis::lqr`).

#![forbid(unsafe_code)]

/// A control law, by its code in the parameter `law`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Law {
    /// A constant damping command c_passive.
    Passive,
    /// c_max while vs v_rel >= 0, else c_min.
    SkyhookOnOff,
    /// c_sky vs / v_rel clipped to [c_min, c_max] while vs v_rel > 0, else c_min.
    SkyhookContinuous,
    /// c_max while -vu v_rel >= 0, else c_min.
    GroundhookOnOff,
    /// G (alpha s_sky + (1 - alpha) s_gnd) / v_rel, clipped.
    Hybrid,
    /// c_max while acc_s v_rel > 0, else c_min.
    AccelerationDriven,
    /// The ideal skyhook as a force: Fa = -c_sky vs.
    SkyhookForce,
    /// Fa = -(K_susp_defl susp_defl + K_vs vs + K_tire_defl tire_defl + K_vu vu).
    StateFeedback,
}

/// The laws in code order (the parameter `law` is the index).
pub const LAWS: [Law; 8] = [
    Law::Passive,
    Law::SkyhookOnOff,
    Law::SkyhookContinuous,
    Law::GroundhookOnOff,
    Law::Hybrid,
    Law::AccelerationDriven,
    Law::SkyhookForce,
    Law::StateFeedback,
];

impl Law {
    /// The law with this code, `None` for any other number.
    pub fn from_code(code: f64) -> Option<Law> {
        if code.fract() != 0.0 || !(0.0..LAWS.len() as f64).contains(&code) {
            return None;
        }
        LAWS.get(code as usize).copied()
    }

    /// Whether the law commands an actuator force (else a damping coefficient).
    pub fn active(self) -> bool {
        matches!(self, Law::SkyhookForce | Law::StateFeedback)
    }
}

/// What the controller measures at its corner.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Measured {
    /// Body velocity at the damper's mount [m/s].
    pub vs: f64,
    /// Wheel velocity [m/s].
    pub vu: f64,
    /// Body acceleration at the damper's mount [m/s2].
    pub acc_s: f64,
    /// Body minus wheel at the mount [m].
    pub susp_defl: f64,
    /// Wheel minus road [m].
    pub tire_defl: f64,
}

/// The laws' gains, checked by [`Gains::check`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gains {
    pub c_passive: f64,
    pub c_min: f64,
    pub c_max: f64,
    pub c_sky: f64,
    pub g_hybrid: f64,
    pub alpha: f64,
    /// State feedback on (susp_defl, vs, tire_defl, vu).
    pub k: [f64; 4],
}

/// What the controller puts out: a damping command and an actuator force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Command {
    pub damping: f64,
    pub force: f64,
}

impl Gains {
    /// The first gain without meaning, as (its parameter's name, the rule); `None`
    /// when all are good.
    pub fn check(&self) -> Option<(&'static str, f64, String)> {
        let nonnegative = [
            ("c_passive", self.c_passive),
            ("c_min", self.c_min),
            ("c_sky", self.c_sky),
            ("G_hybrid", self.g_hybrid),
        ];
        for (name, value) in nonnegative {
            if !(value >= 0.0 && value.is_finite()) {
                return Some((name, value, "must be finite and >= 0 N.s/m".into()));
            }
        }
        if !(self.c_max >= self.c_min && self.c_max.is_finite()) {
            let rule = format!("must be finite and >= c_min = {}", self.c_min);
            return Some(("c_max", self.c_max, rule));
        }
        if !(0.0..=1.0).contains(&self.alpha) {
            return Some(("alpha", self.alpha, "must be in [0, 1]".into()));
        }
        let names = ["K_susp_defl", "K_vs", "K_tire_defl", "K_vu"];
        for (name, value) in names.into_iter().zip(self.k) {
            if !value.is_finite() {
                return Some((name, value, "must be finite".into()));
            }
        }
        None
    }

    /// The nearest command the damper can do.
    fn clip(&self, c: f64) -> f64 {
        c.clamp(self.c_min, self.c_max)
    }

    fn on_off(&self, on: bool) -> f64 {
        if on {
            self.c_max
        } else {
            self.c_min
        }
    }
}

/// The law's command for what is measured now.
pub fn command(law: Law, g: &Gains, m: &Measured) -> Command {
    let v_rel = m.vs - m.vu;
    let damping = |c: f64| Command {
        damping: c,
        force: 0.0,
    };
    let force = |f: f64| Command {
        damping: g.c_passive,
        force: f,
    };
    match law {
        Law::Passive => damping(g.c_passive),
        Law::SkyhookOnOff => damping(g.on_off(m.vs * v_rel >= 0.0)),
        Law::SkyhookContinuous => damping(if m.vs * v_rel > 0.0 {
            g.clip(g.c_sky * m.vs / v_rel)
        } else {
            g.c_min
        }),
        Law::GroundhookOnOff => damping(g.on_off(-m.vu * v_rel >= 0.0)),
        Law::Hybrid => {
            // Each term is the velocity it follows while the damper can push that
            // way, else 0; together they ask for the force G (alpha s_sky + ...).
            let sky = if m.vs * v_rel >= 0.0 { m.vs } else { 0.0 };
            let ground = if -m.vu * v_rel >= 0.0 { -m.vu } else { 0.0 };
            let wanted = g.g_hybrid * (g.alpha * sky + (1.0 - g.alpha) * ground);
            damping(if v_rel != 0.0 {
                g.clip(wanted / v_rel)
            } else {
                g.c_min
            })
        }
        Law::AccelerationDriven => damping(g.on_off(m.acc_s * v_rel > 0.0)),
        Law::SkyhookForce => force(-g.c_sky * m.vs),
        Law::StateFeedback => {
            let x = [m.susp_defl, m.vs, m.tire_defl, m.vu];
            force(-g.k.iter().zip(x).map(|(k, x)| k * x).sum::<f64>())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const GAINS: Gains = Gains {
        c_passive: 1500.0,
        c_min: 300.0,
        c_max: 4000.0,
        c_sky: 2500.0,
        g_hybrid: 2500.0,
        alpha: 0.5,
        k: [1.0, 2.0, 3.0, 4.0],
    };

    fn at(vs: f64, vu: f64) -> Measured {
        Measured {
            vs,
            vu,
            ..Measured::default()
        }
    }

    #[test]
    fn skyhook_and_groundhook_follow_their_conditions() {
        let c = |law, vs, vu| command(law, &GAINS, &at(vs, vu)).damping;
        // Body up, extending: the sky damper would pull the body down, the damper can.
        assert_eq!(c(Law::SkyhookOnOff, 0.2, -0.1), 4000.0);
        assert_eq!(c(Law::SkyhookOnOff, 0.2, 0.5), 300.0);
        assert_eq!(c(Law::SkyhookContinuous, 0.2, 0.1), 4000.0); // 2500 * 2 clipped
        assert_eq!(c(Law::SkyhookContinuous, 0.2, -0.2), 1250.0);
        assert_eq!(c(Law::SkyhookContinuous, 0.2, 0.5), 300.0);
        assert_eq!(c(Law::GroundhookOnOff, 0.2, -0.1), 4000.0);
        assert_eq!(c(Law::GroundhookOnOff, 0.2, 0.1), 300.0);
        // Hybrid with both terms on: G (0.5 * 0.2 + 0.5 * 0.1) / 0.3 = 1250.
        assert!((c(Law::Hybrid, 0.2, -0.1) - 1250.0).abs() < 1e-9);
        assert_eq!(c(Law::Hybrid, 0.0, 0.0), 300.0);
    }

    #[test]
    fn active_laws_give_forces_and_the_passive_command() {
        let m = Measured {
            vs: 0.1,
            vu: -0.2,
            acc_s: 1.0,
            susp_defl: 0.01,
            tire_defl: -0.002,
        };
        let sky = command(Law::SkyhookForce, &GAINS, &m);
        assert_eq!((sky.damping, sky.force), (1500.0, -250.0));
        let lqr = command(Law::StateFeedback, &GAINS, &m);
        assert!((lqr.force + (0.01 + 0.2 - 0.006 - 0.8)).abs() < 1e-15);
        assert_eq!(command(Law::AccelerationDriven, &GAINS, &m).damping, 4000.0);
    }

    #[test]
    fn codes_and_checks() {
        assert_eq!(Law::from_code(5.0), Some(Law::AccelerationDriven));
        assert_eq!(Law::from_code(8.0), None);
        assert_eq!(Law::from_code(-1.0), None);
        assert_eq!(Law::from_code(1.5), None);
        assert_eq!(GAINS.check(), None);
        let bad = Gains {
            c_max: 200.0,
            ..GAINS
        };
        assert_eq!(bad.check().map(|(name, ..)| name), Some("c_max"));
        let bad = Gains {
            alpha: 1.5,
            ..GAINS
        };
        assert_eq!(bad.check().map(|(name, ..)| name), Some("alpha"));
    }
}
