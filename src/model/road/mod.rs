//! Road: a road-profile source to pair with QuarterCar. Outputs the displacement zr
//! and its exact derivative zr_dot for a profile chosen by a parameter: seed 2's
//! pulse train, a bump, a sine, a sine sweep, or an ISO 8608 random road. Owns the
//! variable table and the parameter checks; the profiles live in `profiles`.

pub mod profiles;

use super::{
    access_table, boxed, check_saved_finite, saved_flag, units, Access, DefaultExperiment, Model,
    ModelEntry, ModelError, ModelSpec, UnitDef, Variable,
};
use profiles::{iso_waves, Profile};

/// Value references (indices into [`VARIABLES`]).
pub mod vr {
    pub const PROFILE: usize = 0;
    pub const PULSE_AMPLITUDE: usize = 1;
    pub const PULSE_PERIOD: usize = 2;
    pub const PULSE_WIDTH: usize = 3;
    pub const PULSE_START: usize = 4;
    pub const PULSE_TIME_CONSTANT: usize = 5;
    pub const BUMP_HEIGHT: usize = 6;
    pub const BUMP_LENGTH: usize = 7;
    pub const BUMP_START: usize = 8;
    pub const SPEED: usize = 9;
    pub const SINE_AMPLITUDE: usize = 10;
    pub const SINE_FREQUENCY: usize = 11;
    pub const SWEEP_AMPLITUDE: usize = 12;
    pub const SWEEP_F_START: usize = 13;
    pub const SWEEP_F_END: usize = 14;
    pub const SWEEP_DURATION: usize = 15;
    pub const ISO_CLASS: usize = 16;
    pub const ISO_SEED: usize = 17;
    pub const ZR: usize = 18;
    pub const ZR_DOT: usize = 19;
}

/// Profile codes of the `profile` parameter.
pub const PULSE: i32 = 1;
pub const BUMP: i32 = 2;
pub const SINE: i32 = 3;
pub const SWEEP: i32 = 4;
pub const ISO_RANDOM: i32 = 5;

/// The variable table. Order is value-reference order.
pub static VARIABLES: [Variable; 20] = TABLE;

static ACCESS: [Access; 20] = access_table(&TABLE);

const TABLE: [Variable; 20] = [
    Variable::integer_parameter(
        "profile",
        PULSE,
        "road profile: 1 pulse train (seed 2), 2 bump, 3 sine, 4 sine sweep, 5 ISO 8608 random road",
    ),
    Variable::parameter("pulse_amplitude", 0.01, "m", "pulse train: height of the square command"),
    Variable::parameter("pulse_period", 1.0, "s", "pulse train: period of one cycle"),
    Variable::plain_parameter("pulse_width", 50.0, "pulse train: pulse width in percent of the period (0..100)"),
    Variable::parameter("pulse_start", 0.0, "s", "pulse train: time of the first rising edge"),
    Variable::parameter(
        "pulse_time_constant",
        0.05,
        "s",
        "pulse train: first-order lag of the actuator (seed 2's pneumatic cylinder); 0 = square wave",
    ),
    Variable::parameter("bump_height", 0.05, "m", "bump: height of the (1 - cos) bump"),
    Variable::parameter("bump_length", 0.5, "m", "bump: length along the road"),
    Variable::parameter("bump_start", 0.5, "s", "bump: time the tire reaches the bump"),
    Variable::parameter("speed", 10.0, "m/s", "vehicle speed (bump and ISO 8608 road)"),
    Variable::parameter("sine_amplitude", 0.02, "m", "sine: amplitude"),
    Variable::parameter("sine_frequency", 1.0, "Hz", "sine: frequency"),
    Variable::parameter("sweep_amplitude", 0.01, "m", "sine sweep: amplitude"),
    Variable::parameter("sweep_f_start", 0.5, "Hz", "sine sweep: start frequency"),
    Variable::parameter("sweep_f_end", 20.0, "Hz", "sine sweep: end frequency (held after the sweep)"),
    Variable::parameter("sweep_duration", 10.0, "s", "sine sweep: duration of the linear sweep"),
    Variable::integer_parameter("iso_class", 3, "ISO 8608 road class: 1..8 = A..H"),
    Variable::integer_parameter("iso_seed", 1, "ISO 8608 road: seed of the random phases"),
    Variable::output("zr", "m", "road displacement Z_r under the tire", &[]),
    Variable::output("zr_dot", "m/s", "road velocity Z_r' (exact derivative of the profile)", &[]),
];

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
    let code = value(vr::PROFILE) as i32;
    let checked = match code {
        PULSE => Profile::Pulse {
            amplitude: finite(vr::PULSE_AMPLITUDE)?,
            period: check(vr::PULSE_PERIOD, positive, "the period must be > 0 s")?,
            width: check(
                vr::PULSE_WIDTH,
                percent,
                "the pulse width must be within 0..100 %",
            )? / 100.0,
            start: finite(vr::PULSE_START)?,
            tau: check(
                vr::PULSE_TIME_CONSTANT,
                non_negative,
                "the time constant must be >= 0 s",
            )?,
        },
        BUMP => Profile::Bump {
            height: finite(vr::BUMP_HEIGHT)?,
            length: check(vr::BUMP_LENGTH, positive, "the bump length must be > 0 m")?,
            speed: check(vr::SPEED, positive, "the speed must be > 0 m/s")?,
            start: finite(vr::BUMP_START)?,
        },
        SINE => Profile::Sine {
            amplitude: finite(vr::SINE_AMPLITUDE)?,
            frequency: check(
                vr::SINE_FREQUENCY,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
        },
        SWEEP => Profile::Sweep {
            amplitude: finite(vr::SWEEP_AMPLITUDE)?,
            f_start: check(
                vr::SWEEP_F_START,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
            f_end: check(
                vr::SWEEP_F_END,
                non_negative,
                "the frequency must be >= 0 Hz",
            )?,
            duration: check(vr::SWEEP_DURATION, positive, "the duration must be > 0 s")?,
        },
        ISO_RANDOM => {
            let class = value(vr::ISO_CLASS) as i32;
            if !(1..=8).contains(&class) {
                return Err(ModelError::for_variable(
                    "iso_class",
                    format!("iso_class = {class} is not an ISO 8608 class (1..8 = A..H)"),
                ));
            }
            let speed = check(vr::SPEED, positive, "the speed must be > 0 m/s")?;
            Profile::Random {
                waves: iso_waves(class, speed, value(vr::ISO_SEED) as i64),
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

    fn update_outputs(&self, values: &mut [f64], _slopes: &[f64]) {
        if let Some(profile) = &self.profile {
            let sample = profile.sample(self.time);
            values[vr::ZR] = sample.zr;
            values[vr::ZR_DOT] = sample.zr_dot;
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
        out[vr::ZR] = sample.zr_dot;
        out[vr::ZR_DOT] = sample.zr_ddot;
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
    fn value_reference_constants_match_the_table() {
        assert_eq!(VARIABLES[vr::PROFILE].name, "profile");
        assert_eq!(VARIABLES[vr::ISO_SEED].name, "iso_seed");
        assert_eq!(VARIABLES[vr::ZR].name, "zr");
        assert_eq!(VARIABLES[vr::ZR_DOT].name, "zr_dot");
    }

    #[test]
    fn bad_parameters_are_named() {
        let cases = [
            (vr::PROFILE, 9.0, "profile"),
            (vr::PULSE_PERIOD, -1.0, "pulse_period"),
            (vr::PULSE_WIDTH, 120.0, "pulse_width"),
            (vr::PULSE_TIME_CONSTANT, -0.1, "pulse_time_constant"),
        ];
        for (index, value, name) in cases {
            let mut values = SPEC.start_values();
            values[index] = value;
            assert_eq!(profile(&values).expect_err("refused").variable, Some(name));
        }
        let mut values = SPEC.start_values();
        values[vr::PROFILE] = ISO_RANDOM as f64;
        values[vr::ISO_CLASS] = 9.0;
        assert_eq!(
            profile(&values).expect_err("refused").variable,
            Some("iso_class")
        );
        values[vr::ISO_CLASS] = 8.0;
        assert!(profile(&values).is_ok());
    }
}
