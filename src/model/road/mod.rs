//! Road: a road-profile source to pair with QuarterCar. Outputs the displacement zr
//! and its exact derivative zr_dot for a profile chosen by a parameter: seed 2's
//! pulse train, a bump, a sine, a sine sweep, or an ISO 8608 random road. Owns the
//! variable table and the parameter checks; the profiles live in `profiles`.

pub mod profiles;

use super::{
    boxed, check_saved_finite, saved_flag, units, DefaultExperiment, Model, ModelEntry, ModelError,
    ModelSpec, UnitDef,
};
use profiles::{iso_waves, Profile};

/// Profile codes of the `profile` parameter.
pub const PULSE: i32 = 1;
pub const BUMP: i32 = 2;
pub const SINE: i32 = 3;
pub const SWEEP: i32 = 4;
pub const ISO_RANDOM: i32 = 5;

crate::variable_table! {
    profile: integer_parameter(PULSE, "road profile: 1 pulse train (seed 2), 2 bump, 3 sine, 4 sine sweep, 5 ISO 8608 random road"),
    pulse_amplitude: parameter(0.01, "m", "pulse train: height of the square command"),
    pulse_period: parameter(1.0, "s", "pulse train: period of one cycle"),
    pulse_width: plain_parameter(50.0, "pulse train: pulse width in percent of the period (0..100)"),
    pulse_start: parameter(0.0, "s", "pulse train: time of the first rising edge"),
    pulse_time_constant: parameter(0.05, "s", "pulse train: first-order lag of the actuator (seed 2's pneumatic cylinder); 0 = square wave"),
    bump_height: parameter(0.05, "m", "bump: height of the (1 - cos) bump"),
    bump_length: parameter(0.5, "m", "bump: length along the road"),
    bump_start: parameter(0.5, "s", "bump: time the tire reaches the bump"),
    speed: parameter(10.0, "m/s", "vehicle speed (bump and ISO 8608 road)"),
    sine_amplitude: parameter(0.02, "m", "sine: amplitude"),
    sine_frequency: parameter(1.0, "Hz", "sine: frequency"),
    sweep_amplitude: parameter(0.01, "m", "sine sweep: amplitude"),
    sweep_f_start: parameter(0.5, "Hz", "sine sweep: start frequency"),
    sweep_f_end: parameter(20.0, "Hz", "sine sweep: end frequency (held after the sweep)"),
    sweep_duration: parameter(10.0, "s", "sine sweep: duration of the linear sweep"),
    iso_class: integer_parameter(3, "ISO 8608 road class: 1..8 = A..H"),
    iso_seed: integer_parameter(1, "ISO 8608 road: seed of the random phases"),
    zr: output("m", "road displacement Z_r under the tire"),
    zr_dot: output("m/s", "road velocity Z_r' (exact derivative of the profile)"),
}

static UNITS: [UnitDef; 4] = [
    units::METRE,
    units::SECOND,
    units::METRE_PER_SECOND,
    units::HERTZ,
];

pub static SPEC: ModelSpec = ModelSpec {
    model_name: "Road",
    model_identifier: "Road",
    description:
        "road profile source: seed 2's pulse train, bump, sine, sine sweep, ISO 8608 random road",
    variables: &VARIABLES,
    access: &ACCESS,
    units: &UNITS,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 4.0,
        step_size: 1e-3,
    },
    documentation_html: include_str!("documentation.html"),
};

pub static ENTRY: ModelEntry = ModelEntry::new(&SPEC, boxed::<Road>);

/// The profile with its parameters checked, naming the first bad one.
pub fn profile(values: &[f64]) -> Result<Profile, ModelError> {
    let value = |i: usize| values[i];
    // The value of parameter i if it is finite and passes `ok`, else its error.
    let check = |i: usize, ok: fn(f64) -> bool, rule: &str| -> Result<f64, ModelError> {
        let v = values[i];
        let name = VARIABLES[i].name;
        if !v.is_finite() {
            return Err(ModelError::for_variable(
                name,
                format!("{name} = {v} is not finite"),
            ));
        }
        if ok(v) {
            Ok(v)
        } else {
            Err(ModelError::for_variable(
                name,
                format!("{name} = {v}: {rule}"),
            ))
        }
    };
    let finite = |i: usize| check(i, |_| true, "");
    let positive: fn(f64) -> bool = |v| v > 0.0;
    let non_negative: fn(f64) -> bool = |v| v >= 0.0;
    let percent: fn(f64) -> bool = |v| (0.0..=100.0).contains(&v);
    let code = value(vr::profile) as i32;
    let checked = match code {
        PULSE => Profile::Pulse {
            amplitude: finite(vr::pulse_amplitude)?,
            period: check(vr::pulse_period, positive, "the period must be > 0 s")?,
            width: check(
                vr::pulse_width,
                percent,
                "the pulse width must be within 0..100 %",
            )? / 100.0,
            start: finite(vr::pulse_start)?,
            tau: check(
                vr::pulse_time_constant,
                non_negative,
                "the time constant must be >= 0 s",
            )?,
        },
        BUMP => Profile::Bump {
            height: finite(vr::bump_height)?,
            length: check(vr::bump_length, positive, "the bump length must be > 0 m")?,
            speed: check(vr::speed, positive, "the speed must be > 0 m/s")?,
            start: finite(vr::bump_start)?,
        },
        SINE => Profile::Sine {
            amplitude: finite(vr::sine_amplitude)?,
            frequency: check(
                vr::sine_frequency,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
        },
        SWEEP => Profile::Sweep {
            amplitude: finite(vr::sweep_amplitude)?,
            f_start: check(
                vr::sweep_f_start,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
            f_end: check(
                vr::sweep_f_end,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
            duration: check(vr::sweep_duration, positive, "the duration must be > 0 s")?,
        },
        ISO_RANDOM => {
            let class = value(vr::iso_class) as i32;
            if !(1..=8).contains(&class) {
                return Err(ModelError::for_variable(
                    "iso_class",
                    format!("iso_class = {class} is not an ISO 8608 class (1..8 = A..H)"),
                ));
            }
            let speed = check(vr::speed, positive, "the speed must be > 0 m/s")?;
            Profile::Random {
                waves: iso_waves(class, speed, value(vr::iso_seed) as i64),
            }
        }
        other => {
            return Err(ModelError::for_variable(
                "profile",
                format!(
                    "profile = {other} is not one of 1 pulse, 2 bump, 3 sine, 4 sweep, 5 ISO 8608"
                ),
            ))
        }
    };
    Ok(checked)
}

/// The road as the FMI layer drives it: a profile and the time it is read at.
#[derive(Debug, Clone, Default)]
pub struct Road {
    profile: Option<Profile>,
    time: f64,
}

const SAVED_PREPARED: f64 = 1.0;

impl Model for Road {
    fn initialize(&mut self, values: &mut [f64], time: f64) -> Result<(), ModelError> {
        self.profile = Some(profile(values)?);
        self.time = time;
        Ok(())
    }

    fn do_step(
        &mut self,
        _values: &[f64],
        _slopes: &[f64],
        t: f64,
        h: f64,
    ) -> Result<(), ModelError> {
        if self.profile.is_none() {
            return Err(ModelError::new("the model is not initialized"));
        }
        self.time = t + h;
        Ok(())
    }

    fn update_outputs(&mut self, values: &mut [f64], _slopes: &[f64]) {
        if let Some(profile) = &self.profile {
            let sample = profile.sample(self.time);
            values[vr::zr] = sample.zr;
            values[vr::zr_dot] = sample.zr_dot;
        }
    }

    fn output_derivatives(
        &self,
        _values: &[f64],
        _slopes: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError> {
        let profile = self
            .profile
            .as_ref()
            .ok_or_else(|| ModelError::new("the model is not initialized"))?;
        let sample = profile.sample(self.time);
        out[vr::zr] = sample.zr_dot;
        out[vr::zr_dot] = sample.zr_ddot;
        Ok(())
    }

    fn save_state(&self) -> Vec<f64> {
        match self.profile {
            Some(_) => vec![SAVED_PREPARED, self.time],
            None => vec![0.0, self.time],
        }
    }

    fn initialized(&self) -> bool {
        self.profile.is_some()
    }

    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError> {
        match saved {
            [flag, time] => {
                check_saved_finite(&["time"], &[*time])?;
                self.profile = if saved_flag(*flag)? {
                    Some(profile(values)?)
                } else {
                    None
                };
                self.time = *time;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "the saved road state has {} numbers, expected 2",
                saved.len()
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_parameters_are_named() {
        let cases = [
            (vr::profile, 9.0, "profile"),
            (vr::pulse_period, -1.0, "pulse_period"),
            (vr::pulse_width, 120.0, "pulse_width"),
            (vr::pulse_time_constant, -0.1, "pulse_time_constant"),
        ];
        for (index, value, name) in cases {
            let mut values = SPEC.start_values();
            values[index] = value;
            assert_eq!(profile(&values).expect_err("refused").variable, Some(name));
        }
        let mut values = SPEC.start_values();
        values[vr::profile] = ISO_RANDOM as f64;
        values[vr::iso_class] = 9.0;
        assert_eq!(
            profile(&values).expect_err("refused").variable,
            Some("iso_class")
        );
        values[vr::iso_class] = 8.0;
        assert!(profile(&values).is_ok());
    }
}
