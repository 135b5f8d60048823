//! FullCar: heave, pitch and roll of the body and four wheels (7 DOF), each corner a
//! suspension corner (Mu, Ks, Bs, Kt, Bt) as in QuarterCar, and an anti-roll bar per
//! axle. Axes and signs as ISO 8855: x forward, y left, z up; pitch positive nose down,
//! roll positive right side down; a body point at (x, y) moves by z - x pitch + y roll.
//! Corners fl, fr, rl, rr: front at x = a, rear at x = -b, left at y = +tw/2.

use super::ModelEntry;
use crate::fmu::{Capability, CornerParameter, CornerPart, ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Realisation};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::Coordinate;
use crate::vehicle::assembly::{Link, Vehicle};
use crate::vehicle::wiring::VehicleRows;
use crate::vehicle::{
    comfort_weighting, require, BodyOutputs, BodyParameters, Mount, Placement, RigidBody, ROLL,
};

crate::variable_table! {
    Ms: parameter(1200.0, "kg", "sprung mass M_s (the whole body)"),
    Ixx: parameter(450.0, "kg.m2", "roll inertia of the body about its centre of gravity"),
    Iyy: parameter(1800.0, "kg.m2", "pitch inertia of the body about its centre of gravity"),
    a: parameter(1.2, "m", "distance from the centre of gravity forward to the front axle"),
    b: parameter(1.4, "m", "distance from the centre of gravity back to the rear axle"),
    tw_f: parameter(1.5, "m", "front track width (left wheel at y = +tw_f/2)"),
    tw_r: parameter(1.5, "m", "rear track width (left wheel at y = +tw_r/2)"),
    Mu_f: parameter(35.0, "kg", "front unsprung mass M_u of one wheel").corner_parameter(0, CornerParameter::Mu),
    Ks_f: parameter(18000.0, "N/m", "front suspension stiffness K_s of one corner").tunable().corner_parameter(0, CornerParameter::Ks),
    Bs_f: parameter(1500.0, "N.s/m", "front suspension damping B_s of one corner").tunable().corner_parameter(0, CornerParameter::Bs),
    Kt_f: parameter(160000.0, "N/m", "front tire stiffness K_t of one wheel").tunable().corner_parameter(0, CornerParameter::Kt),
    Bt_f: parameter(0.0, "N.s/m", "front tire damping B_t of one wheel").tunable().corner_parameter(0, CornerParameter::Bt),
    Karb_f: parameter(15000.0, "N.m/rad", "front anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle").tunable(),
    Mu_r: parameter(35.0, "kg", "rear unsprung mass M_u of one wheel").corner_parameter(1, CornerParameter::Mu),
    Ks_r: parameter(20000.0, "N/m", "rear suspension stiffness K_s of one corner").tunable().corner_parameter(1, CornerParameter::Ks),
    Bs_r: parameter(1400.0, "N.s/m", "rear suspension damping B_s of one corner").tunable().corner_parameter(1, CornerParameter::Bs),
    Kt_r: parameter(160000.0, "N/m", "rear tire stiffness K_t of one wheel").tunable().corner_parameter(1, CornerParameter::Kt),
    Bt_r: parameter(0.0, "N.s/m", "rear tire damping B_t of one wheel").tunable().corner_parameter(1, CornerParameter::Bt),
    Karb_r: parameter(5000.0, "N.m/rad", "rear anti-roll bar: torque Karb (roll - (zu_l - zu_r)/tw) between body and axle").tunable(),
    x_seat: parameter(0.25, "m", "seat position ahead of the centre of gravity"),
    y_seat: parameter(0.37, "m", "seat position left of the centre of gravity"),
    zr_fl: input(0.0, "m", "road displacement under the front left tire").corner(0, CornerPart::Road),
    zr_fr: input(0.0, "m", "road displacement under the front right tire").corner(1, CornerPart::Road),
    zr_rl: input(0.0, "m", "road displacement under the rear left tire").corner(2, CornerPart::Road),
    zr_rr: input(0.0, "m", "road displacement under the rear right tire").corner(3, CornerPart::Road),
    Fa_fl: input(0.0, "N", "front left actuator force; + pushes the body up and the wheel down").corner(0, CornerPart::Actuator),
    Fa_fr: input(0.0, "N", "front right actuator force; + pushes the body up and the wheel down").corner(1, CornerPart::Actuator),
    Fa_rl: input(0.0, "N", "rear left actuator force; + pushes the body up and the wheel down").corner(2, CornerPart::Actuator),
    Fa_rr: input(0.0, "N", "rear right actuator force; + pushes the body up and the wheel down").corner(3, CornerPart::Actuator),
    body_motion_rows!(pitch, roll; zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr),
    corner_output_rows!(0; zu_fl, vu_fl, acc_u_fl, susp_defl_fl, tire_defl_fl, susp_force_fl, tire_force_fl; "front left", zr_fl, Fa_fl, Bs_cmd_fl),
    corner_output_rows!(1; zu_fr, vu_fr, acc_u_fr, susp_defl_fr, tire_defl_fr, susp_force_fr, tire_force_fr; "front right", zr_fr, Fa_fr, Bs_cmd_fr),
    corner_output_rows!(2; zu_rl, vu_rl, acc_u_rl, susp_defl_rl, tire_defl_rl, susp_force_rl, tire_force_rl; "rear left", zr_rl, Fa_rl, Bs_cmd_rl),
    corner_output_rows!(3; zu_rr, vu_rr, acc_u_rr, susp_defl_rr, tire_defl_rr, susp_force_rr, tire_force_rr; "rear right", zr_rr, Fa_rr, Bs_cmd_rr),
    acc_seat: output("m/s2", "vertical acceleration at the seat (x_seat, y_seat)") <- [zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr],
    modal_rows!(
        "heave", heave_freq_hz, heave_damping_ratio, "the heave mode";
        "pitch", pitch_freq_hz, pitch_damping_ratio, "the pitch mode";
        "roll", roll_freq_hz, roll_damping_ratio, "the roll mode";
        "wheel_hop_f", wheel_hop_f_freq_hz, wheel_hop_f_damping_ratio, "the front wheel hop (both front wheels together) mode";
        "axle_roll_f", axle_roll_f_freq_hz, axle_roll_f_damping_ratio, "the front axle roll (front wheels against each other) mode";
        "wheel_hop_r", wheel_hop_r_freq_hz, wheel_hop_r_damping_ratio, "the rear wheel hop (both rear wheels together) mode";
        "axle_roll_r", axle_roll_r_freq_hz, axle_roll_r_damping_ratio, "the rear axle roll (rear wheels against each other) mode";
    ),
    equilibrium_switch_row!("the initial state"),
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: the body heave zs";
        x_vs, der_x_vs, "m/s", "m/s2", "state: the body heave velocity vs";
        x_pitch, der_x_pitch, "rad", "rad/s", "state: the body pitch angle";
        x_pitch_rate, der_x_pitch_rate, "rad/s", "rad/s2", "state: the pitch rate";
        x_roll, der_x_roll, "rad", "rad/s", "state: the body roll angle";
        x_roll_rate, der_x_roll_rate, "rad/s", "rad/s2", "state: the roll rate";
        x_zu_fl, der_x_zu_fl, "m", "m/s", "state: front left wheel displacement zu_fl";
        x_vu_fl, der_x_vu_fl, "m/s", "m/s2", "state: vu_fl less the share beta u of the inputs its dampers feed through (vu_fl itself when they are zero)";
        x_zu_fr, der_x_zu_fr, "m", "m/s", "state: front right wheel displacement zu_fr";
        x_vu_fr, der_x_vu_fr, "m/s", "m/s2", "state: vu_fr less the share beta u of the inputs its dampers feed through (vu_fr itself when they are zero)";
        x_zu_rl, der_x_zu_rl, "m", "m/s", "state: rear left wheel displacement zu_rl";
        x_vu_rl, der_x_vu_rl, "m/s", "m/s2", "state: vu_rl less the share beta u of the inputs its dampers feed through (vu_rl itself when they are zero)";
        x_zu_rr, der_x_zu_rr, "m", "m/s", "state: rear right wheel displacement zu_rr";
        x_vu_rr, der_x_vu_rr, "m/s", "m/s2", "state: vu_rr less the share beta u of the inputs its dampers feed through (vu_rr itself when they are zero)";
    ),
    tire_lift_off: boolean_parameter(false, "the tires can push but not pull: a wheel leaves the road when its tire's total force, its static load plus its dynamic force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g: the static tire loads come from the gravity equilibrium of body and wheels"),
    two_rate_damper: boolean_parameter(false, "each damper has rate Bs in compression and Bs_rebound in rebound (extension)").switches(Capability::TwoRateDamper),
    Bs_rebound_f: parameter(3000.0, "N.s/m", "front damping in rebound of one corner, with two_rate_damper").corner_parameter(0, CornerParameter::BsRebound),
    Bs_rebound_r: parameter(2800.0, "N.s/m", "rear damping in rebound of one corner, with two_rate_damper").corner_parameter(1, CornerParameter::BsRebound),
    end_stops: boolean_parameter(false, "elastic bump and rebound stops beyond the clearances").switches(Capability::EndStops),
    bump_clearance_f: parameter(0.05, "m", "front compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops").corner_parameter(0, CornerParameter::BumpClearance),
    rebound_clearance_f: parameter(0.05, "m", "front extension from static equilibrium to the rebound stop, with end_stops").corner_parameter(0, CornerParameter::ReboundClearance),
    K_stop_f: parameter(200000.0, "N/m", "stiffness of each front stop, with end_stops").corner_parameter(0, CornerParameter::KStop),
    B_stop_f: parameter(500.0, "N.s/m", "damping of each front stop while it is engaged, with end_stops").corner_parameter(0, CornerParameter::BStop),
    bump_clearance_r: parameter(0.05, "m", "rear compression (the wheel minus the body at the corner) from static equilibrium to the bump stop, with end_stops").corner_parameter(1, CornerParameter::BumpClearance),
    rebound_clearance_r: parameter(0.05, "m", "rear extension from static equilibrium to the rebound stop, with end_stops").corner_parameter(1, CornerParameter::ReboundClearance),
    K_stop_r: parameter(200000.0, "N/m", "stiffness of each rear stop, with end_stops").corner_parameter(1, CornerParameter::KStop),
    B_stop_r: parameter(500.0, "N.s/m", "damping of each rear stop while it is engaged, with end_stops").corner_parameter(1, CornerParameter::BStop),
    F_strut_f: parameter(0.0, "N", "dry (Coulomb) friction in each front strut; 0 for none").corner_parameter(0, CornerParameter::FStrut),
    F_strut_r: parameter(0.0, "N", "dry (Coulomb) friction in each rear strut; 0 for none").corner_parameter(1, CornerParameter::FStrut),
    corner_contact_rows!(0; contact_fl, tire_force_total_fl; "front left", tire_force_fl, zr_fl),
    corner_contact_rows!(1; contact_fr, tire_force_total_fr; "front right", tire_force_fr, zr_fr),
    corner_contact_rows!(2; contact_rl, tire_force_total_rl; "rear left", tire_force_rl, zr_rl),
    corner_contact_rows!(3; contact_rr, tire_force_total_rr; "rear right", tire_force_rr, zr_rr),
    comfort_filter_rows!(acc_seat_wk, "acc_seat", "seat"),
    comfort_statistics_rows!(rms_acc_seat_wk, max_acc_seat_wk, acc_seat_wk),
    corner_statistics_rows!(rms_tire_force_fl, tire_force_fl, rms_susp_defl_fl, max_susp_defl_fl, susp_defl_fl),
    corner_statistics_rows!(rms_tire_force_fr, tire_force_fr, rms_susp_defl_fr, max_susp_defl_fr, susp_defl_fr),
    corner_statistics_rows!(rms_tire_force_rl, tire_force_rl, rms_susp_defl_rl, max_susp_defl_rl, susp_defl_rl),
    corner_statistics_rows!(rms_tire_force_rr, tire_force_rr, rms_susp_defl_rr, max_susp_defl_rr, susp_defl_rr),
    semi_active: boolean_parameter(false, "semi-active dampers: each one's coefficient is its command input Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr clamped to Bs_min..Bs_max and held over each step, instead of its parameter (two_rate_damper off)").switches(Capability::SemiActive),
    Bs_min: parameter(300.0, "N.s/m", "least coefficient of a semi-active damper (>= 0: it can only dissipate)").tunable(),
    Bs_max: parameter(4000.0, "N.s/m", "largest coefficient of a semi-active damper").tunable(),
    damper_command_rows!(0; Bs_cmd_fl, Bs_applied_fl; "Front left", 1500.0),
    damper_command_rows!(1; Bs_cmd_fr, Bs_applied_fr; "Front right", 1500.0),
    damper_command_rows!(2; Bs_cmd_rl, Bs_applied_rl; "Rear left", 1400.0),
    damper_command_rows!(3; Bs_cmd_rr, Bs_applied_rr; "Rear right", 1400.0),
    mount_motion_rows!(0; vs_fl, acc_s_fl; "front left"; zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr),
    mount_motion_rows!(1; vs_fr, acc_s_fr; "front right"; zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr),
    mount_motion_rows!(2; vs_rl, acc_s_rl; "rear left"; zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr),
    mount_motion_rows!(3; vs_rr, acc_s_rr; "rear right"; zr_fl, zr_fr, zr_rl, zr_rr, Fa_fl, Fa_fr, Fa_rl, Fa_rr, Bs_cmd_fl, Bs_cmd_fr, Bs_cmd_rl, Bs_cmd_rr),
    statistics_switch_row!(),
    comfort_switch_row!(),
}

crate::model_spec! {
    "FullCar",
    "7-DOF full car: body heave, pitch and roll, four wheels, anti-roll bars, \
                  with exact steps",
    summary: "the 7-DOF car: heave, pitch, roll, four wheels, anti-roll bars",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<FullCar>(&SPEC);

/// The full car as a linear plant.
pub struct FullCar;

const BODY: BodyParameters = BodyParameters::of(&TABLE);

const BODY_OUTPUTS: BodyOutputs = BodyOutputs::of(&TABLE);

/// The wheels' degrees of freedom, in the order fl, fr, rl, rr.
const WHEELS: [usize; 4] = [3, 4, 5, 6];

/// The corners fl, fr, rl, rr; the front corners read parameter set 0, the rear
/// ones set 1.
const ROWS: VehicleRows<4, 2> = VehicleRows::of(&TABLE);

impl LinearPlant for FullCar {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let body = RigidBody::read(values, &BODY)?;
        let (karb_f, karb_r) = (values[vr::Karb_f], values[vr::Karb_r]);
        require(
            "Karb_f",
            karb_f,
            karb_f >= 0.0,
            "the anti-roll bar stiffness must be >= 0 N.m/rad",
        )?;
        require(
            "Karb_r",
            karb_r,
            karb_r >= 0.0,
            "the anti-roll bar stiffness must be >= 0 N.m/rad",
        )?;
        let [front, rear] = ROWS.read_corners(&SPEC, values)?;
        let corners = [front, front, rear, rear];

        let mut dofs = body.dofs();
        dofs.extend([
            ("zu_fl", "vu_fl", front.mu),
            ("zu_fr", "vu_fr", front.mu),
            ("zu_rl", "vu_rl", rear.mu),
            ("zu_rr", "vu_rr", rear.mu),
        ]);
        let read = ROWS.read_effects(&SPEC, values)?;
        let [front_effects, rear_effects] = read.sets;
        let effects = [front_effects, front_effects, rear_effects, rear_effects];
        // The centre of gravity is on the centreline: each axle's share of the body's
        // weight is split equally between its wheels.
        let gravity = read.gravity;
        let [front_weight, rear_weight] = body.axle_weights(gravity);
        let loads = [front_weight, front_weight, rear_weight, rear_weight]
            .map(|axle_weight| axle_weight / 2.0);
        let mounts = body.corner_mounts();
        let placements: [Placement; 4] = std::array::from_fn(|i| {
            let load = loads[i] + corners[i].mu * gravity;
            Placement::at(
                &ROWS.corners[i],
                WHEELS[i],
                Mount::Body(mounts[i].clone()),
                load,
            )
        });
        // The anti-roll bars: a torsion spring on body roll minus axle roll.
        let roll = Coordinate::dof(ROLL);
        let (tw_f, tw_r) = body.tracks();
        let springs = [
            (karb_f, tw_f, WHEELS[0], WHEELS[1]),
            (karb_r, tw_r, WHEELS[2], WHEELS[3]),
        ]
        .map(|(karb, tw, left, right)| {
            let axle_roll = Coordinate::dof(left)
                .minus(&Coordinate::dof(right))
                .scaled(1.0 / tw);
            Link::spring(roll.minus(&axle_roll), karb)
        });
        let body_outputs = |out: &mut MechanicalOutputs| body.define_outputs(out, &BODY_OUTPUTS);
        let mut vehicle = Vehicle::new(&SPEC, dofs, read.semi_active, &body_outputs);
        vehicle.rotations = body.rotations();
        vehicle.corners = corners
            .into_iter()
            .zip(placements)
            .zip(effects)
            .map(|((c, p), e)| (c, p, e))
            .collect();
        vehicle.links = springs.into();
        vehicle.weighted = vec![comfort_weighting(&SPEC, values, body.seat_point())?];
        let pair = |left: usize, right: usize, sign: f64| {
            Coordinate(vec![(left, 0.5), (right, 0.5 * sign)])
        };
        let mut motions = body.motions();
        motions.extend(
            [
                ("wheel_hop_f", pair(WHEELS[0], WHEELS[1], 1.0)),
                ("axle_roll_f", pair(WHEELS[0], WHEELS[1], -1.0)),
                ("wheel_hop_r", pair(WHEELS[2], WHEELS[3], 1.0)),
                ("axle_roll_r", pair(WHEELS[2], WHEELS[3], -1.0)),
            ]
            .map(|(name, coordinate)| Motion { name, coordinate }),
        );
        vehicle.realise(&[], &[], values, motions)
    }
}
