//! Body: the FullCar's rigid body alone (heave, pitch, roll), to pair with four Corners
//! or to stand in for a body model of the user's: the mount forces come in, the mounts'
//! displacements and velocities go out. Axes and signs as FullCar (ISO 8855): x
//! forward, y left, z up, pitch positive nose down, roll positive right side down; the
//! mount at (x, y) moves by z - x pitch + y roll.

use super::ModelEntry;
use crate::fmu::{ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Ports, Realisation};
use crate::plant::mechanical::Mechanism;
use crate::vehicle::{comfort_weighting, BodyOutputs, BodyParameters, RigidBody};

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
    body_motion_rows!(pitch, roll; F_fl, F_fr, F_rl, F_rr),
    acc_seat: output("m/s2", "vertical acceleration at the seat (x_seat, y_seat)") <- [F_fl, F_fr, F_rl, F_rr],
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: the body heave zs";
        x_vs, der_x_vs, "m/s", "m/s2", "state: the body heave velocity vs";
        x_pitch, der_x_pitch, "rad", "rad/s", "state: the body pitch angle";
        x_pitch_rate, der_x_pitch_rate, "rad/s", "rad/s2", "state: the pitch rate";
        x_roll, der_x_roll, "rad", "rad/s", "state: the body roll angle";
        x_roll_rate, der_x_roll_rate, "rad/s", "rad/s2", "state: the roll rate";
    ),
    comfort_filter_rows!(acc_seat_wk, "acc_seat", "seat"),
    comfort_statistics_rows!(rms_acc_seat_wk, max_acc_seat_wk, acc_seat_wk),
    statistics_switch_row!(),
    comfort_switch_row!(),
}

crate::model_spec! {
    "Body",
    "The FullCar's rigid body alone: heave, pitch and roll under four mount forces, \
                  with exact steps",
    summary: "the full car's rigid body alone, driven by four mount forces",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<Body>(&SPEC);

/// The body as a linear plant.
pub struct Body;

const BODY: BodyParameters = BodyParameters::of(&TABLE);

const BODY_OUTPUTS: BodyOutputs = BodyOutputs::of(&TABLE);

impl LinearPlant for Body {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let body = RigidBody::read(values, &BODY)?;
        let ports = Ports::of(&SPEC);
        let mut mechanism =
            Mechanism::new(&body.dofs(), ports.inputs.len()).with_rotations(body.rotations());
        mechanism.weighted = vec![comfort_weighting(&SPEC, values, body.seat_point())?];
        let mounts = body.corner_mounts();
        mechanism.force(&mounts[0], ports.input(vr::F_fl)?);
        mechanism.force(&mounts[1], ports.input(vr::F_fr)?);
        mechanism.force(&mounts[2], ports.input(vr::F_rl)?);
        mechanism.force(&mounts[3], ports.input(vr::F_rr)?);
        let mut out = MechanicalOutputs::new(&mechanism, ports)?;
        use crate::plant::linear::TermOf::*;
        let mount_outputs = [
            (vr::z_mount_fl, vr::v_mount_fl),
            (vr::z_mount_fr, vr::v_mount_fr),
            (vr::z_mount_rl, vr::v_mount_rl),
            (vr::z_mount_rr, vr::v_mount_rr),
        ];
        for (mount, (z, v)) in mounts.iter().zip(mount_outputs) {
            out.define(z, &[Position(mount, 1.0)])?;
            out.define(v, &[Velocity(mount, 1.0)])?;
        }
        body.define_outputs(&mut out, &BODY_OUTPUTS)?;
        let motions = body.motions();
        out.finish(&[], &[], values, motions)
    }
}
