//! VehicleRoad: a road for four wheels, defined along the distance travelled at a
//! constant speed, so the rear wheels read exactly what the front wheels read
//! wheelbase / speed earlier (the same profile function at an earlier time: no delay
//! buffer, no interpolation). The left track carries the chosen profile; the right one
//! is the same, an independent ISO 8608 track from its own seed, or flat.

use super::{boxed, ModelEntry};
use crate::fmu::ModelError;
use crate::vehicle::road_profiles::parameters::{checked, ISO_RANDOM};
use crate::vehicle::road_profiles::{read_profile, ProfileSource, RoadLayout, Tap, Tracks};

/// Codes of the `right_track` parameter.
pub const SAME_AS_LEFT: i32 = 1;
pub const INDEPENDENT_ISO: i32 = 2;
pub const FLAT: i32 = 3;

crate::road_variable_table! {
    speed: "vehicle speed: sets the rear wheels' delay wheelbase/speed, the bump's and the ISO 8608 road's time scale",
    bump_start: "bump: time the front tires reach the bump";
    wheelbase: parameter(2.6, "m", "distance from the front to the rear axle (a + b of FullCar)"),
    right_track: integer_parameter(SAME_AS_LEFT, "right wheels' track: 1 the same as the left, 2 an independent ISO 8608 track (profile 5, seed iso_seed_right), 3 flat (a one-sided road)"),
    iso_seed_right: integer_parameter(2, "ISO 8608 road: seed of the right track's random phases when right_track = 2"),
    zr_fl: output("m", "road displacement under the front left tire"),
    zr_fr: output("m", "road displacement under the front right tire"),
    zr_rl: output("m", "road displacement under the rear left tire: zr_fl wheelbase/speed earlier"),
    zr_rr: output("m", "road displacement under the rear right tire: zr_fr wheelbase/speed earlier"),
    zr_dot_fl: output("m/s", "road velocity under the front left tire (exact derivative of zr_fl)"),
    zr_dot_fr: output("m/s", "road velocity under the front right tire (exact derivative of zr_fr)"),
    zr_dot_rl: output("m/s", "road velocity under the rear left tire (exact derivative of zr_rl)"),
    zr_dot_rr: output("m/s", "road velocity under the rear right tire (exact derivative of zr_rr)"),
}

crate::model_spec! {
    "VehicleRoad",
    "road for four wheels: the rear wheels see the front track wheelbase/speed later; left and right identical, independent ISO 8608 tracks, or one-sided",
    summary: "one road under four wheels: the rear ones a wheelbase behind, the right track the same, independent or flat",
    stop_time: 3.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::new(&SPEC, boxed::<ProfileSource<VehicleRoad>>);

/// Left and right tracks, each read at the front axle and wheelbase / speed later.
pub struct VehicleRoad;

impl RoadLayout for VehicleRoad {
    fn tracks(values: &[f64]) -> Result<Tracks, ModelError> {
        let positive: fn(f64) -> bool = |v| v > 0.0;
        let non_negative: fn(f64) -> bool = |v| v >= 0.0;
        let speed = checked(
            &VARIABLES,
            values,
            vr::speed,
            positive,
            "the speed must be > 0 m/s",
        )?;
        let wheelbase = checked(
            &VARIABLES,
            values,
            vr::wheelbase,
            non_negative,
            "the wheelbase must be >= 0 m",
        )?;
        let left = read_profile(&VARIABLES, values, &PROFILE)?;
        let right_code = values[vr::right_track] as i32;
        let right = match right_code {
            SAME_AS_LEFT => None,
            INDEPENDENT_ISO if values[vr::profile] as i32 == ISO_RANDOM => {
                let seeded_right = crate::vehicle::road_profiles::ProfileParameters {
                    iso_seed: vr::iso_seed_right,
                    ..PROFILE
                };
                Some(read_profile(&VARIABLES, values, &seeded_right)?)
            }
            INDEPENDENT_ISO => {
                return Err(ModelError::for_variable(
                    "right_track",
                    format!(
                        "right_track = 2 (an independent ISO 8608 track) needs profile = 5, not {}",
                        values[vr::profile]
                    ),
                ))
            }
            FLAT => Some(crate::vehicle::road_profiles::Profile::Flat),
            other => {
                return Err(ModelError::for_variable(
                    "right_track",
                    format!("right_track = {other} is not one of 1 same as left, 2 independent ISO 8608, 3 flat"),
                ))
            }
        };
        let rear_delay = wheelbase / speed;
        let right_track = usize::from(right.is_some());
        let tap = |track, delay, zr, zr_dot| Tap {
            track,
            delay,
            zr,
            zr_dot,
        };
        let mut profiles = vec![left];
        profiles.extend(right);
        Ok(Tracks {
            profiles,
            taps: vec![
                tap(0, 0.0, vr::zr_fl, vr::zr_dot_fl),
                tap(right_track, 0.0, vr::zr_fr, vr::zr_dot_fr),
                tap(0, rear_delay, vr::zr_rl, vr::zr_dot_rl),
                tap(right_track, rear_delay, vr::zr_rr, vr::zr_dot_rr),
            ],
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start_values() -> Vec<f64> {
        SPEC.start_values()
    }

    #[test]
    fn bad_parameters_are_named() {
        let cases = [
            (vr::speed, 0.0, "speed"),
            (vr::wheelbase, -1.0, "wheelbase"),
            (vr::wheelbase, f64::NAN, "wheelbase"),
            (vr::right_track, 4.0, "right_track"),
            (vr::right_track, 2.0, "right_track"),
            (vr::bump_length, 0.0, "bump_length"),
        ];
        for (index, value, name) in cases {
            let mut values = start_values();
            values[vr::profile] = 2.0;
            values[index] = value;
            let error = VehicleRoad::tracks(&values).expect_err("refused");
            assert_eq!(error.variable, Some(name), "{error}");
        }
    }

    #[test]
    fn independent_right_track_takes_its_own_seed() {
        let mut values = start_values();
        values[vr::profile] = ISO_RANDOM as f64;
        values[vr::right_track] = INDEPENDENT_ISO as f64;
        let tracks = VehicleRoad::tracks(&values).expect("accepted");
        assert_eq!(tracks.profiles.len(), 2);
        assert_ne!(tracks.profiles[0], tracks.profiles[1]);
        values[vr::iso_seed_right] = values[vr::iso_seed];
        let same_seed = VehicleRoad::tracks(&values).expect("accepted");
        assert_eq!(same_seed.profiles[0], same_seed.profiles[1]);
    }
}
