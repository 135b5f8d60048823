//! Road: a road-profile source to pair with QuarterCar. Outputs the displacement zr
//! and its exact derivative zr_dot for a profile chosen by a parameter: paper 2's
//! pulse train, a bump, a sine, a sine sweep, or an ISO 8608 random road. Owns the
//! variable table; the profiles, their checks and the model live in `roads`.

use super::{boxed, ModelEntry};
use crate::fmu::ModelError;
use crate::vehicle::road_profiles::{read_profile, ProfileSource, RoadLayout, Tap, Tracks};

crate::road_variable_table! {
    speed: "vehicle speed (bump and ISO 8608 road)",
    bump_start: "bump: time the tire reaches the bump";
    zr: output("m", "road displacement Z_r under the tire"),
    zr_dot: output("m/s", "road velocity Z_r' (exact derivative of the profile)"),
}

crate::model_spec! {
    "Road",
    "road profile source: paper 2's pulse train, bump, sine, sine sweep, ISO 8608 random road",
    summary: "road profiles as exact functions of time: the rig's pulse train, a bump, a sine, a sine sweep, ISO 8608 random roads",
    stop_time: 4.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::new(&SPEC, boxed::<ProfileSource<Road>>);

/// One track, read without delay.
pub struct Road;

impl RoadLayout for Road {
    fn tracks(values: &[f64]) -> Result<Tracks, ModelError> {
        Ok(Tracks {
            profiles: vec![read_profile(&VARIABLES, values, &PROFILE)?],
            taps: vec![Tap {
                track: 0,
                delay: 0.0,
                zr: vr::zr,
                zr_dot: vr::zr_dot,
            }],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::road_profiles::parameters::ISO_RANDOM;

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
            assert_eq!(
                Road::tracks(&values).expect_err("refused").variable,
                Some(name)
            );
        }
        let mut values = SPEC.start_values();
        values[vr::profile] = ISO_RANDOM as f64;
        values[vr::iso_class] = 9.0;
        assert_eq!(
            Road::tracks(&values).expect_err("refused").variable,
            Some("iso_class")
        );
        values[vr::iso_class] = 8.0;
        assert!(Road::tracks(&values).is_ok());
    }
}
