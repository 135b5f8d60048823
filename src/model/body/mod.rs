//! Body: the FullCar's rigid body alone (heave, pitch, roll), to pair with four Corners
//! or to stand in for a body model of the user's: the mount forces come in, the mounts'
//! displacements and velocities go out. Axes and signs as FullCar (ISO 8855): x
//! forward, y left, z up, pitch positive nose down, roll positive right side down; the
//! mount at (x, y) moves by z - x pitch + y roll.

use super::lti::{LinearPlant, MechanicalOutputs, Ports, Realisation, Term};
use super::mechanical::modes::Motion;
use super::mechanical::{body_point, Coordinate, Mechanism};
use super::vehicle::require;
use super::{units, DefaultExperiment, ModelEntry, ModelError, ModelSpec, UnitDef};

crate::variable_table! {
    Ms: parameter(1200.0, "kg", "sprung mass M_s (the whole body)"),
    Ixx: parameter(450.0, "kg.m2", "roll inertia of the body about its centre of gravity"),
    Iyy: parameter(1800.0, "kg.m2", "pitch inertia of the body about its centre of gravity"),
    a: parameter(1.2, "m", "distance from the centre of gravity forward to the front axle"),
    b: parameter(1.4, "m", "distance from the centre of gravity back to the rear axle"),
    tw_f: parameter(1.5, "m", "front track width (left mount at y = +tw_f/2)"),
    tw_r: parameter(1.5, "m", "rear track width (left mount at y = +tw_r/2)"),
    x_seat: parameter(0.25, "m", "seat position ahead of the centre of gravity"),
    y_seat: parameter(0.37, "m", "seat position left of the centre of gravity"),
    F_fl: input(0.0, "N", "force of the front left suspension on the body at its mount, + up"),
    F_fr: input(0.0, "N", "force of the front right suspension on the body at its mount, + up"),
    F_rl: input(0.0, "N", "force of the rear left suspension on the body at its mount, + up"),
    F_rr: input(0.0, "N", "force of the rear right suspension on the body at its mount, + up"),
    z_mount_fl: output("m", "displacement of the body at the front left mount"),
    v_mount_fl: output("m/s", "velocity of the body at the front left mount"),
    z_mount_fr: output("m", "displacement of the body at the front right mount"),
    v_mount_fr: output("m/s", "velocity of the body at the front right mount"),
    z_mount_rl: output("m", "displacement of the body at the rear left mount"),
    v_mount_rl: output("m/s", "velocity of the body at the rear left mount"),
    z_mount_rr: output("m", "displacement of the body at the rear right mount"),
    v_mount_rr: output("m/s", "velocity of the body at the rear right mount"),
    zs: output("m", "body heave at the centre of gravity"),
    pitch: output("rad", "body pitch angle, positive nose down"),
    roll: output("rad", "body roll angle, positive right side down"),
    vs: output("m/s", "body heave velocity"),
    pitch_rate: output("rad/s", "body pitch rate"),
    roll_rate: output("rad/s", "body roll rate"),
    acc_s: output("m/s2", "body heave acceleration at the centre of gravity") <- [F_fl, F_fr, F_rl, F_rr],
    pitch_acc: output("rad/s2", "body pitch acceleration") <- [F_fl, F_fr, F_rl, F_rr],
    roll_acc: output("rad/s2", "body roll acceleration") <- [F_fl, F_fr, F_rl, F_rr],
    acc_seat: output("m/s2", "vertical acceleration at the seat (x_seat, y_seat)") <- [F_fl, F_fr, F_rl, F_rr],
}

static UNITS: [UnitDef; 10] = [
    units::KILOGRAM,
    units::KILOGRAM_METRE_SQUARED,
    units::METRE,
    units::METRE_PER_SECOND,
    units::METRE_PER_SECOND_SQUARED,
    units::NEWTON,
    units::RADIAN,
    units::RADIAN_PER_SECOND,
    units::RADIAN_PER_SECOND_SQUARED,
    units::SECOND,
];

pub static SPEC: ModelSpec = ModelSpec {
    model_name: "Body",
    model_identifier: "Body",
    description: "The FullCar's rigid body alone: heave, pitch and roll under four mount forces, \
                  with exact steps",
    variables: &VARIABLES,
    access: &ACCESS,
    units: &UNITS,
    default_experiment: DefaultExperiment {
        start_time: 0.0,
        stop_time: 5.0,
        step_size: 1e-3,
    },
    documentation_html: include_str!("documentation.html"),
};

pub static ENTRY: ModelEntry = ModelEntry::linear::<Body>(&SPEC);

/// The body as a linear plant.
pub struct Body;

const HEAVE: usize = 0;
const PITCH: usize = 1;
const ROLL: usize = 2;

impl LinearPlant for Body {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let v = |vr: usize| values[vr];
        let (ms, ixx, iyy) = (v(vr::Ms), v(vr::Ixx), v(vr::Iyy));
        let (a, b, tw_f, tw_r) = (v(vr::a), v(vr::b), v(vr::tw_f), v(vr::tw_r));
        require("Ms", ms, ms > 0.0, "the sprung mass must be > 0 kg")?;
        require("Ixx", ixx, ixx > 0.0, "the roll inertia must be > 0 kg.m2")?;
        require("Iyy", iyy, iyy > 0.0, "the pitch inertia must be > 0 kg.m2")?;
        require(
            "a",
            a,
            a > 0.0,
            "the front axle must be ahead of the centre of gravity (a > 0 m)",
        )?;
        require(
            "b",
            b,
            b > 0.0,
            "the rear axle must be behind the centre of gravity (b > 0 m)",
        )?;
        require(
            "tw_f",
            tw_f,
            tw_f > 0.0,
            "the front track width must be > 0 m",
        )?;
        require(
            "tw_r",
            tw_r,
            tw_r > 0.0,
            "the rear track width must be > 0 m",
        )?;
        let (x_seat, y_seat) = (v(vr::x_seat), v(vr::y_seat));
        require("x_seat", x_seat, true, "")?;
        require("y_seat", y_seat, true, "")?;
        let ports = Ports::of(&SPEC);
        let mut mechanism = Mechanism::new(
            &[
                ("zs", "vs", ms),
                ("pitch", "pitch_rate", iyy),
                ("roll", "roll_rate", ixx),
            ],
            ports.inputs.len(),
        )
        .with_rotations(&[PITCH, ROLL]);
        let at = |x: f64, y: f64| body_point(HEAVE, Some(PITCH), Some(ROLL), x, y);
        let mounts = [
            at(a, tw_f / 2.0),
            at(a, -tw_f / 2.0),
            at(-b, tw_r / 2.0),
            at(-b, -tw_r / 2.0),
        ];
        mechanism.force(&mounts[0], ports.input(vr::F_fl)?);
        mechanism.force(&mounts[1], ports.input(vr::F_fr)?);
        mechanism.force(&mounts[2], ports.input(vr::F_rl)?);
        mechanism.force(&mounts[3], ports.input(vr::F_rr)?);
        let mut out = MechanicalOutputs::new(&mechanism, ports)?;
        let (heave, pitch, roll) = (
            Coordinate::dof(HEAVE),
            Coordinate::dof(PITCH),
            Coordinate::dof(ROLL),
        );
        use Term::*;
        out.define(vr::z_mount_fl, &[Position(&mounts[0], 1.0)])?;
        out.define(vr::v_mount_fl, &[Velocity(&mounts[0], 1.0)])?;
        out.define(vr::z_mount_fr, &[Position(&mounts[1], 1.0)])?;
        out.define(vr::v_mount_fr, &[Velocity(&mounts[1], 1.0)])?;
        out.define(vr::z_mount_rl, &[Position(&mounts[2], 1.0)])?;
        out.define(vr::v_mount_rl, &[Velocity(&mounts[2], 1.0)])?;
        out.define(vr::z_mount_rr, &[Position(&mounts[3], 1.0)])?;
        out.define(vr::v_mount_rr, &[Velocity(&mounts[3], 1.0)])?;
        out.define(vr::zs, &[Position(&heave, 1.0)])?;
        out.define(vr::pitch, &[Position(&pitch, 1.0)])?;
        out.define(vr::roll, &[Position(&roll, 1.0)])?;
        out.define(vr::vs, &[Velocity(&heave, 1.0)])?;
        out.define(vr::pitch_rate, &[Velocity(&pitch, 1.0)])?;
        out.define(vr::roll_rate, &[Velocity(&roll, 1.0)])?;
        out.define(vr::acc_s, &[Acceleration(&heave, 1.0)])?;
        out.define(vr::pitch_acc, &[Acceleration(&pitch, 1.0)])?;
        out.define(vr::roll_acc, &[Acceleration(&roll, 1.0)])?;
        out.define(vr::acc_seat, &[Acceleration(&at(x_seat, y_seat), 1.0)])?;
        let motions = vec![
            Motion {
                name: "heave",
                coordinate: heave,
            },
            Motion {
                name: "pitch",
                coordinate: pitch,
            },
            Motion {
                name: "roll",
                coordinate: roll,
            },
        ];
        out.finish(&[], &[], values, motions)
    }
}
