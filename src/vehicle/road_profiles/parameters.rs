//! The profile parameters of a road source and their checks: where a model keeps them
//! in its value array, and the [`Profile`] they describe, or the first bad one named.

use super::profiles::{iso_waves, Profile};
use crate::fmu::{ModelError, Variable};

/// Profile codes of the `profile` parameter.
pub const PULSE: i32 = 1;
pub const BUMP: i32 = 2;
pub const SINE: i32 = 3;
pub const SWEEP: i32 = 4;
pub const ISO_RANDOM: i32 = 5;

/// The value references of the profile parameters in one model's table.
#[derive(Debug, Clone, Copy)]
pub struct ProfileParameters {
    pub profile: usize,
    pub pulse_amplitude: usize,
    pub pulse_period: usize,
    pub pulse_width: usize,
    pub pulse_start: usize,
    pub pulse_time_constant: usize,
    pub bump_height: usize,
    pub bump_length: usize,
    pub bump_start: usize,
    pub speed: usize,
    pub sine_amplitude: usize,
    pub sine_frequency: usize,
    pub sweep_amplitude: usize,
    pub sweep_f_start: usize,
    pub sweep_f_end: usize,
    pub sweep_duration: usize,
    pub iso_class: usize,
    pub iso_seed: usize,
}

/// The value of parameter `index` if it is finite and passes `ok`, else its error.
pub fn checked(
    variables: &'static [Variable],
    values: &[f64],
    index: usize,
    ok: fn(f64) -> bool,
    rule: &str,
) -> Result<f64, ModelError> {
    let value = values[index];
    let name = variables[index].name;
    if !value.is_finite() {
        return Err(ModelError::for_variable(
            name,
            format!("{name} = {value} is not finite"),
        ));
    }
    if ok(value) {
        Ok(value)
    } else {
        Err(ModelError::for_variable(
            name,
            format!("{name} = {value}: {rule}"),
        ))
    }
}

/// The profile the parameters at `at` describe, checked, naming the first bad one.
pub fn read_profile(
    variables: &'static [Variable],
    values: &[f64],
    at: &ProfileParameters,
) -> Result<Profile, ModelError> {
    let check = |i: usize, ok: fn(f64) -> bool, rule: &str| checked(variables, values, i, ok, rule);
    let finite = |i: usize| check(i, |_| true, "");
    let positive: fn(f64) -> bool = |v| v > 0.0;
    let non_negative: fn(f64) -> bool = |v| v >= 0.0;
    let percent: fn(f64) -> bool = |v| (0.0..=100.0).contains(&v);
    let frequency = |i: usize| check(i, non_negative, "the frequency must be >= 0 Hz");
    let speed = || check(at.speed, positive, "the speed must be > 0 m/s");
    let code = values[at.profile] as i32;
    let profile = match code {
        PULSE => Profile::Pulse {
            amplitude: finite(at.pulse_amplitude)?,
            period: check(at.pulse_period, positive, "the period must be > 0 s")?,
            width: check(
                at.pulse_width,
                percent,
                "the pulse width must be within 0..100 %",
            )? / 100.0,
            start: finite(at.pulse_start)?,
            tau: check(
                at.pulse_time_constant,
                non_negative,
                "the time constant must be >= 0 s",
            )?,
        },
        BUMP => Profile::Bump {
            height: finite(at.bump_height)?,
            length: check(at.bump_length, positive, "the bump length must be > 0 m")?,
            speed: speed()?,
            start: finite(at.bump_start)?,
        },
        SINE => Profile::Sine {
            amplitude: finite(at.sine_amplitude)?,
            frequency: frequency(at.sine_frequency)?,
        },
        SWEEP => Profile::Sweep {
            amplitude: finite(at.sweep_amplitude)?,
            f_start: frequency(at.sweep_f_start)?,
            f_end: frequency(at.sweep_f_end)?,
            duration: check(at.sweep_duration, positive, "the duration must be > 0 s")?,
        },
        ISO_RANDOM => {
            let class = values[at.iso_class] as i32;
            if !(1..=8).contains(&class) {
                let name = variables[at.iso_class].name;
                return Err(ModelError::for_variable(
                    name,
                    format!("{name} = {class} is not an ISO 8608 class (1..8 = A..H)"),
                ));
            }
            Profile::Random {
                waves: iso_waves(class, speed()?, values[at.iso_seed] as i64),
            }
        }
        other => {
            let name = variables[at.profile].name;
            return Err(ModelError::for_variable(
                name,
                format!(
                    "{name} = {other} is not one of 1 pulse, 2 bump, 3 sine, 4 sweep, 5 ISO 8608"
                ),
            ));
        }
    };
    Ok(profile)
}

/// A road model's variable table: the profile parameters (in this order, first), with
/// the model's own descriptions of `speed` and `bump_start`, then the model's own rows.
#[macro_export]
macro_rules! road_variable_table {
    (speed: $speed:expr, bump_start: $bump_start:expr; $($rows:tt)*) => {
        $crate::variable_table! {
            profile: integer_parameter($crate::vehicle::road_profiles::parameters::PULSE, "road profile: 1 pulse train (paper 2), 2 bump, 3 sine, 4 sine sweep, 5 ISO 8608 random road"),
            pulse_amplitude: parameter(0.01, "m", "pulse train: height of the square command"),
            pulse_period: parameter(1.0, "s", "pulse train: period of one cycle"),
            pulse_width: plain_parameter(50.0, "pulse train: pulse width in percent of the period (0..100)"),
            pulse_start: parameter(0.0, "s", "pulse train: time of the first rising edge"),
            pulse_time_constant: parameter(0.05, "s", "pulse train: first-order lag of the actuator (paper 2's pneumatic cylinder); 0 = square wave"),
            bump_height: parameter(0.05, "m", "bump: height of the (1 - cos) bump"),
            bump_length: parameter(0.5, "m", "bump: length along the road"),
            bump_start: parameter(0.5, "s", $bump_start),
            speed: parameter(10.0, "m/s", $speed),
            sine_amplitude: parameter(0.02, "m", "sine: amplitude"),
            sine_frequency: parameter(1.0, "Hz", "sine: frequency"),
            sweep_amplitude: parameter(0.01, "m", "sine sweep: amplitude"),
            sweep_f_start: parameter(0.5, "Hz", "sine sweep: start frequency"),
            sweep_f_end: parameter(20.0, "Hz", "sine sweep: end frequency (held after the sweep)"),
            sweep_duration: parameter(10.0, "s", "sine sweep: duration of the linear sweep"),
            iso_class: integer_parameter(3, "ISO 8608 road class: 1..8 = A..H"),
            iso_seed: integer_parameter(1, "ISO 8608 road: seed of the random phases"),
            $($rows)*
        }

        /// Where this model keeps the profile parameters.
        pub const PROFILE: $crate::vehicle::road_profiles::ProfileParameters =
            $crate::vehicle::road_profiles::ProfileParameters {
                profile: vr::profile,
                pulse_amplitude: vr::pulse_amplitude,
                pulse_period: vr::pulse_period,
                pulse_width: vr::pulse_width,
                pulse_start: vr::pulse_start,
                pulse_time_constant: vr::pulse_time_constant,
                bump_height: vr::bump_height,
                bump_length: vr::bump_length,
                bump_start: vr::bump_start,
                speed: vr::speed,
                sine_amplitude: vr::sine_amplitude,
                sine_frequency: vr::sine_frequency,
                sweep_amplitude: vr::sweep_amplitude,
                sweep_f_start: vr::sweep_f_start,
                sweep_f_end: vr::sweep_f_end,
                sweep_duration: vr::sweep_duration,
                iso_class: vr::iso_class,
                iso_seed: vr::iso_seed,
            };
    };
}
