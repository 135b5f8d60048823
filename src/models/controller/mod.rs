//! Controller: a sampled suspension controller for one corner, as its own FMU. It
//! reads what the plant measures there (body and wheel velocity, body acceleration,
//! suspension and tire deflection) and writes a damping command for a semi-active
//! plant's Bs_cmd or an actuator force for its Fa, by the law a parameter chooses
//! ([`laws`]). Owns the variable table, the sampling and the held outputs.
//!
//! Sampling: the inputs are read at the first communication point at or after each
//! t0 + k T, and the outputs computed from them are held from the end of that step
//! until the next sample. So no output depends on an input at the same communication
//! point: no direct feedthrough, and a plant whose outputs feed through from the
//! command (acc_s from Bs_cmd) makes no algebraic loop with it. The price is one
//! communication step of delay, which vanishes with the step. For that reason the
//! Controller offers Co-Simulation only: under Model Exchange its sampled outputs
//! would change in event mode with the inputs of the same instant, a feedthrough the
//! one model structure of the description could not declare for both interfaces.

pub mod laws;

use super::{boxed, ModelEntry};

use crate::fmu::{check_saved_finite, saved_flag, Directional, Model, ModelError};
use laws::{command, Command, Gains, Law, Measured};

crate::variable_table! {
    law: integer_parameter(1, "control law: 0 passive (c_passive), 1 skyhook on/off, 2 skyhook continuous (clipped), 3 groundhook on/off, 4 hybrid skyhook-groundhook, 5 acceleration-driven damping (ADD), 6 ideal skyhook force Fa = -c_sky vs (active), 7 linear state feedback Fa = -K x (active; gains from suspension analyze --lqr)"),
    sample_time: parameter(1e-3, "s", "sample time T: the inputs are read at the first communication point at or after t0 + k T, and the outputs from them are held from the end of that step to the next sample"),
    c_passive: parameter(1500.0, "N.s/m", "damping command of the passive law, and the command the active laws give (for a semi-active plant)").tunable(),
    c_min: parameter(300.0, "N.s/m", "least damping command of the semi-active laws: set it to the damper's Bs_min").tunable(),
    c_max: parameter(4000.0, "N.s/m", "largest damping command of the semi-active laws: set it to the damper's Bs_max").tunable(),
    c_sky: parameter(2500.0, "N.s/m", "skyhook damping c_sky: the continuous skyhook follows the force c_sky vs, the ideal skyhook is Fa = -c_sky vs").tunable(),
    G_hybrid: parameter(2500.0, "N.s/m", "hybrid law: the gain G of the force G (alpha s_sky + (1 - alpha) s_gnd)").tunable(),
    alpha: plain_parameter(0.5, "hybrid law: the weighting, 1 skyhook only, 0 groundhook only").tunable(),
    K_susp_defl: parameter(8.995389955961757e3, "N/m", "state feedback gain on susp_defl in Fa = -(K_susp_defl susp_defl + K_vs vs + K_tire_defl tire_defl + K_vu vu); the defaults are suspension analyze --lqr for the default QuarterCar and weights").tunable(),
    K_vs: parameter(2.1355747073697294e3, "N.s/m", "state feedback gain on vs").tunable(),
    K_tire_defl: parameter(-9.259947297086777e3, "N/m", "state feedback gain on tire_defl").tunable(),
    K_vu: parameter(3.829861943717709e2, "N.s/m", "state feedback gain on vu").tunable(),
    vs: input(0.0, "m/s", "body velocity at the damper's mount (QuarterCar vs, HalfCar vs_f or vs_r, FullCar vs_fl ...)"),
    vu: input(0.0, "m/s", "wheel velocity at the corner (vu, vu_f, vu_fl ...)"),
    acc_s: input(0.0, "m/s2", "body acceleration at the damper's mount (acc_s, acc_s_f, acc_s_fl ...), for ADD"),
    susp_defl: input(0.0, "m", "suspension deflection, body minus wheel, for state feedback"),
    tire_defl: input(0.0, "m", "tire deflection, wheel minus road, for state feedback"),
    Bs_cmd: discrete_output("N.s/m", "damping command for the plant's Bs_cmd (c_passive before the first sample and for the active laws)"),
    Fa: discrete_output("N", "actuator force for the plant's Fa, + pushes the body up (0 before the first sample and for the semi-active laws)"),
}

crate::model_spec! {
    "Controller",
    "sampled semi-active and active suspension controller for one corner: \
                  skyhook, groundhook, hybrid, ADD, LQR state feedback",
    summary: "semi-active and active control laws: skyhook, groundhook, their hybrid, ADD, LQR state feedback",
    stop_time: 5.0,
    model_exchange: false,
}

pub static ENTRY: ModelEntry = ModelEntry::new(&SPEC, boxed::<Controller>);

/// The parameters in force, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Settings {
    law: Law,
    sample_time: f64,
    gains: Gains,
}

impl Settings {
    fn read(values: &[f64]) -> Result<Self, ModelError> {
        let law = Law::from_code(values[vr::law]).ok_or_else(|| {
            ModelError::for_variable(
                "law",
                format!("law = {} is not one of the laws 0..7", values[vr::law]),
            )
        })?;
        let sample_time = values[vr::sample_time];
        if !(sample_time > 0.0 && sample_time.is_finite()) {
            return Err(ModelError::for_variable(
                "sample_time",
                format!("sample_time = {sample_time} must be finite and > 0 s"),
            ));
        }
        let gains = Gains {
            c_passive: values[vr::c_passive],
            c_min: values[vr::c_min],
            c_max: values[vr::c_max],
            c_sky: values[vr::c_sky],
            g_hybrid: values[vr::G_hybrid],
            alpha: values[vr::alpha],
            k: [
                values[vr::K_susp_defl],
                values[vr::K_vs],
                values[vr::K_tire_defl],
                values[vr::K_vu],
            ],
        };
        if let Some((name, value, rule)) = gains.check() {
            return Err(ModelError::for_variable(
                name,
                format!("{name} = {value} {rule}"),
            ));
        }
        Ok(Settings {
            law,
            sample_time,
            gains,
        })
    }

    /// The output before the first sample: the passive command, no force.
    fn neutral(&self) -> Command {
        Command {
            damping: self.gains.c_passive,
            force: 0.0,
        }
    }
}

/// A sampled controller's run: the settings, the held output and the next sample.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Running {
    settings: Settings,
    held: Command,
    /// The start time t0 and the index k of the next sample, due at t0 + k T.
    start: f64,
    next_sample: u64,
}

impl Running {
    fn due(&self) -> f64 {
        self.start + self.next_sample as f64 * self.settings.sample_time
    }
}

/// The Controller as the FMI layer drives it.
#[derive(Debug, Default)]
pub struct Controller {
    running: Option<Running>,
}

fn not_initialized() -> ModelError {
    ModelError::new("the model is not initialized")
}

/// A sample this close to a communication point (relative to T) is taken there: the
/// points t0 + n h of a master carry rounding.
const SAMPLE_TOLERANCE: f64 = 1e-9;

fn measured(values: &[f64]) -> Measured {
    Measured {
        vs: values[vr::vs],
        vu: values[vr::vu],
        acc_s: values[vr::acc_s],
        susp_defl: values[vr::susp_defl],
        tire_defl: values[vr::tire_defl],
    }
}

impl Model for Controller {
    fn initialize(&mut self, values: &mut [f64], time: f64) -> Result<(), ModelError> {
        let settings = Settings::read(values)?;
        self.running = Some(Running {
            held: settings.neutral(),
            settings,
            start: time,
            next_sample: 0,
        });
        Ok(())
    }

    fn do_step(
        &mut self,
        values: &[f64],
        _slopes: &[f64],
        t: f64,
        _h: f64,
    ) -> Result<(), ModelError> {
        let running = self.running.as_mut().ok_or_else(not_initialized)?;
        let period = running.settings.sample_time;
        if t + SAMPLE_TOLERANCE * period >= running.due() {
            running.held = command(
                running.settings.law,
                &running.settings.gains,
                &measured(values),
            );
            // The next sample after t (several may fall inside a long step).
            let index = ((t - running.start) / period + SAMPLE_TOLERANCE).floor();
            running.next_sample = (index.max(0.0) as u64).saturating_add(1);
        }
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64], _slopes: &[f64]) -> bool {
        if let Some(running) = &self.running {
            values[vr::Bs_cmd] = running.held.damping;
            values[vr::Fa] = running.held.force;
        }
        values[vr::Bs_cmd].is_finite() && values[vr::Fa].is_finite()
    }

    /// Held outputs: their derivatives are zero between samples.
    fn output_derivatives(&self, _: &[f64], _: &[f64], out: &mut [f64]) -> Result<(), ModelError> {
        self.running.as_ref().ok_or_else(not_initialized)?;
        out[vr::Bs_cmd] = 0.0;
        out[vr::Fa] = 0.0;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        match &self.running {
            Some(r) => vec![
                1.0,
                r.held.damping,
                r.held.force,
                r.start,
                r.next_sample as f64,
            ],
            None => vec![0.0],
        }
    }

    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError> {
        match saved {
            [flag] if !saved_flag(*flag)? => {
                self.running = None;
                Ok(())
            }
            [flag, damping, force, start, next] if saved_flag(*flag)? => {
                check_saved_finite(
                    &["damping command", "force", "start time", "next sample"],
                    &saved[1..],
                )?;
                if !(next.fract() == 0.0 && *next >= 0.0 && *next < 2f64.powi(53)) {
                    return Err(ModelError::new(format!(
                        "the saved next sample {next} is not a whole number >= 0"
                    )));
                }
                let settings = Settings::read(values)?;
                self.running = Some(Running {
                    settings,
                    held: Command {
                        damping: *damping,
                        force: *force,
                    },
                    start: *start,
                    next_sample: *next as u64,
                });
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "the saved controller state has {} numbers, expected 1 before initialization or 5",
                saved.len()
            ))),
        }
    }

    fn initialized(&self) -> bool {
        self.running.is_some()
    }

    /// No output depends on an input or a state at the same instant.
    fn directional_derivative(&self, _: Directional, out: &mut [f64]) -> Result<(), ModelError> {
        out.fill(0.0);
        Ok(())
    }

    /// The gains change from the next sample on; the law and the sample time are
    /// fixed.
    fn retune(&mut self, _current: &[f64], tuned: &mut [f64]) -> Result<(), ModelError> {
        let running = self.running.as_mut().ok_or_else(not_initialized)?;
        let settings = Settings::read(tuned)?;
        running.settings = settings;
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn started(values: &mut [f64]) -> Controller {
        let mut c = Controller::default();
        c.initialize(values, 0.0).expect("defaults are good");
        c
    }

    #[test]
    fn samples_at_multiples_of_the_sample_time_and_holds_between() {
        let mut values = SPEC.start_values();
        values[vr::law] = 6.0; // ideal skyhook force
        values[vr::sample_time] = 0.004;
        let mut c = started(&mut values);
        let slopes = vec![0.0; values.len()];
        let mut forces = Vec::new();
        for k in 0..12 {
            values[vr::vs] = k as f64;
            c.do_step(&values, &slopes, k as f64 * 1e-3, 1e-3)
                .expect("step");
            c.update_outputs(&mut values, &slopes);
            forces.push(values[vr::Fa] / -2500.0);
        }
        // Read at t = 0, 4, 8 ms (vs = 0, 4, 8), held in between.
        assert_eq!(
            forces,
            [0.0, 0.0, 0.0, 0.0, 4.0, 4.0, 4.0, 4.0, 8.0, 8.0, 8.0, 8.0]
        );
    }

    #[test]
    fn bad_parameters_are_named() {
        for (vr, value, name) in [
            (vr::law, 8.0, "law"),
            (vr::law, 2.5, "law"),
            (vr::sample_time, 0.0, "sample_time"),
            (vr::sample_time, -1e-3, "sample_time"),
            (vr::c_min, 5000.0, "c_max"),
            (vr::c_min, -1.0, "c_min"),
            (vr::alpha, 2.0, "alpha"),
        ] {
            let mut values = SPEC.start_values();
            values[vr] = value;
            let error = Controller::default()
                .initialize(&mut values, 0.0)
                .expect_err("refused");
            assert_eq!(error.variable, Some(name), "{error}");
        }
    }
}
