//! HalfCar: the pitch plane of a car (4 DOF): body heave zs and pitch at the centre of
//! gravity, front and rear wheel, each axle a suspension corner (Mu, Ks, Bs, Kt, Bt)
//! with both of its wheels lumped together. Axes and signs as ISO 8855: x forward,
//! z up, pitch positive nose down; the front axle at x = a, the rear at x = -b, so the
//! body at the front axle is zs - a pitch and at the rear zs + b pitch.

use super::ModelEntry;
use crate::fmu::{Capability, CornerParameter, CornerPart, ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Realisation};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::Coordinate;
use crate::vehicle::assembly::Vehicle;
use crate::vehicle::wiring::VehicleRows;
use crate::vehicle::{comfort_weighting, BodyOutputs, BodyParameters, Mount, Placement, RigidBody};

crate::variable_table! {
    Ms: parameter(1200.0, "kg", "sprung mass M_s (the whole body)"),
    Iyy: parameter(1800.0, "kg.m2", "pitch inertia of the body about its centre of gravity"),
    a: parameter(1.2, "m", "distance from the centre of gravity forward to the front axle"),
    b: parameter(1.4, "m", "distance from the centre of gravity back to the rear axle"),
    Mu_f: parameter(70.0, "kg", "front unsprung mass M_u (both front wheels)").corner_parameter(0, CornerParameter::Mu),
    Ks_f: parameter(36000.0, "N/m", "front suspension stiffness K_s (both sides)").tunable().corner_parameter(0, CornerParameter::Ks),
    Bs_f: parameter(3000.0, "N.s/m", "front suspension damping B_s (both sides)").tunable().corner_parameter(0, CornerParameter::Bs),
    Kt_f: parameter(320000.0, "N/m", "front tire stiffness K_t (both tires)").tunable().corner_parameter(0, CornerParameter::Kt),
    Bt_f: parameter(0.0, "N.s/m", "front tire damping B_t (both tires)").tunable().corner_parameter(0, CornerParameter::Bt),
    Mu_r: parameter(70.0, "kg", "rear unsprung mass M_u (both rear wheels)").corner_parameter(1, CornerParameter::Mu),
    Ks_r: parameter(40000.0, "N/m", "rear suspension stiffness K_s (both sides)").tunable().corner_parameter(1, CornerParameter::Ks),
    Bs_r: parameter(2800.0, "N.s/m", "rear suspension damping B_s (both sides)").tunable().corner_parameter(1, CornerParameter::Bs),
    Kt_r: parameter(320000.0, "N/m", "rear tire stiffness K_t (both tires)").tunable().corner_parameter(1, CornerParameter::Kt),
    Bt_r: parameter(0.0, "N.s/m", "rear tire damping B_t (both tires)").tunable().corner_parameter(1, CornerParameter::Bt),
    x_seat: parameter(0.25, "m", "seat position ahead of the centre of gravity"),
    zr_f: input(0.0, "m", "road displacement under the front tire").corner(0, CornerPart::Road),
    zr_r: input(0.0, "m", "road displacement under the rear tire").corner(1, CornerPart::Road),
    Fa_f: input(0.0, "N", "front actuator force; + pushes the body up and the front wheel down").corner(0, CornerPart::Actuator),
    Fa_r: input(0.0, "N", "rear actuator force; + pushes the body up and the rear wheel down").corner(1, CornerPart::Actuator),
    body_motion_rows!(pitch; zr_f, zr_r, Fa_f, Fa_r, Bs_cmd_f, Bs_cmd_r),
    corner_output_rows!(0; zu_f, vu_f, acc_u_f, susp_defl_f, tire_defl_f, susp_force_f, tire_force_f; "front", zr_f, Fa_f, Bs_cmd_f),
    corner_output_rows!(1; zu_r, vu_r, acc_u_r, susp_defl_r, tire_defl_r, susp_force_r, tire_force_r; "rear", zr_r, Fa_r, Bs_cmd_r),
    acc_seat: output("m/s2", "vertical acceleration at the seat, x_seat ahead of the centre of gravity") <- [zr_f, zr_r, Fa_f, Fa_r, Bs_cmd_f, Bs_cmd_r],
    modal_rows!(
        "heave", heave_freq_hz, heave_damping_ratio, "the heave mode";
        "pitch", pitch_freq_hz, pitch_damping_ratio, "the pitch mode";
        "wheel_hop_f", wheel_hop_f_freq_hz, wheel_hop_f_damping_ratio, "front wheel hop";
        "wheel_hop_r", wheel_hop_r_freq_hz, wheel_hop_r_damping_ratio, "rear wheel hop";
    ),
    equilibrium_switch_row!("the initial state"),
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: the body heave zs";
        x_vs, der_x_vs, "m/s", "m/s2", "state: the body heave velocity vs";
        x_pitch, der_x_pitch, "rad", "rad/s", "state: the body pitch angle";
        x_pitch_rate, der_x_pitch_rate, "rad/s", "rad/s2", "state: the pitch rate";
        x_zu_f, der_x_zu_f, "m", "m/s", "state: front wheel displacement zu_f";
        x_vu_f, der_x_vu_f, "m/s", "m/s2", "state: vu_f less the share beta u of the inputs its dampers feed through (vu_f itself when they are zero)";
        x_zu_r, der_x_zu_r, "m", "m/s", "state: rear wheel displacement zu_r";
        x_vu_r, der_x_vu_r, "m/s", "m/s2", "state: vu_r less the share beta u of the inputs its dampers feed through (vu_r itself when they are zero)";
    ),
    tire_lift_off: boolean_parameter(false, "the tires can push but not pull: a wheel leaves the road when its tire's total force, its static load plus its dynamic force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g: the static tire loads come from the gravity equilibrium of body and wheels"),
    two_rate_damper: boolean_parameter(false, "each damper has rate Bs in compression and Bs_rebound in rebound (extension)").switches(Capability::TwoRateDamper),
    Bs_rebound_f: parameter(6000.0, "N.s/m", "front damping in rebound (both sides), with two_rate_damper").corner_parameter(0, CornerParameter::BsRebound),
    Bs_rebound_r: parameter(5600.0, "N.s/m", "rear damping in rebound (both sides), with two_rate_damper").corner_parameter(1, CornerParameter::BsRebound),
    end_stops: boolean_parameter(false, "elastic bump and rebound stops beyond the clearances").switches(Capability::EndStops),
    bump_clearance_f: parameter(0.05, "m", "front compression (zu_f minus the body at the front axle) from static equilibrium to the bump stop, with end_stops").corner_parameter(0, CornerParameter::BumpClearance),
    rebound_clearance_f: parameter(0.05, "m", "front extension from static equilibrium to the rebound stop, with end_stops").corner_parameter(0, CornerParameter::ReboundClearance),
    K_stop_f: parameter(400000.0, "N/m", "stiffness of each front stop (both sides), with end_stops").corner_parameter(0, CornerParameter::KStop),
    B_stop_f: parameter(1000.0, "N.s/m", "damping of each front stop while it is engaged (both sides), with end_stops").corner_parameter(0, CornerParameter::BStop),
    bump_clearance_r: parameter(0.05, "m", "rear compression (zu_r minus the body at the rear axle) from static equilibrium to the bump stop, with end_stops").corner_parameter(1, CornerParameter::BumpClearance),
    rebound_clearance_r: parameter(0.05, "m", "rear extension from static equilibrium to the rebound stop, with end_stops").corner_parameter(1, CornerParameter::ReboundClearance),
    K_stop_r: parameter(400000.0, "N/m", "stiffness of each rear stop (both sides), with end_stops").corner_parameter(1, CornerParameter::KStop),
    B_stop_r: parameter(1000.0, "N.s/m", "damping of each rear stop while it is engaged (both sides), with end_stops").corner_parameter(1, CornerParameter::BStop),
    F_strut_f: parameter(0.0, "N", "dry (Coulomb) friction in the front struts (both sides); 0 for none").corner_parameter(0, CornerParameter::FStrut),
    F_strut_r: parameter(0.0, "N", "dry (Coulomb) friction in the rear struts (both sides); 0 for none").corner_parameter(1, CornerParameter::FStrut),
    corner_contact_rows!(0; contact_f, tire_force_total_f; "front", tire_force_f, zr_f),
    corner_contact_rows!(1; contact_r, tire_force_total_r; "rear", tire_force_r, zr_r),
    comfort_filter_rows!(acc_seat_wk, "acc_seat", "seat"),
    comfort_statistics_rows!(rms_acc_seat_wk, max_acc_seat_wk, acc_seat_wk),
    corner_statistics_rows!(rms_tire_force_f, tire_force_f, rms_susp_defl_f, max_susp_defl_f, susp_defl_f),
    corner_statistics_rows!(rms_tire_force_r, tire_force_r, rms_susp_defl_r, max_susp_defl_r, susp_defl_r),
    semi_active: boolean_parameter(false, "semi-active dampers: each one's coefficient is its command input Bs_cmd_f, Bs_cmd_r clamped to Bs_min..Bs_max and held over each step, instead of its parameter (two_rate_damper off)").switches(Capability::SemiActive),
    Bs_min: parameter(600.0, "N.s/m", "least coefficient of a semi-active damper (both sides of an axle, >= 0: it can only dissipate)").tunable(),
    Bs_max: parameter(8000.0, "N.s/m", "largest coefficient of a semi-active damper (both sides of an axle)").tunable(),
    damper_command_rows!(0; Bs_cmd_f, Bs_applied_f; "Front", 3000.0),
    damper_command_rows!(1; Bs_cmd_r, Bs_applied_r; "Rear", 2800.0),
    mount_motion_rows!(0; vs_f, acc_s_f; "front"; zr_f, zr_r, Fa_f, Fa_r, Bs_cmd_f, Bs_cmd_r),
    mount_motion_rows!(1; vs_r, acc_s_r; "rear"; zr_f, zr_r, Fa_f, Fa_r, Bs_cmd_f, Bs_cmd_r),
    statistics_switch_row!(),
    comfort_switch_row!(),
}

crate::model_spec! {
    "HalfCar",
    "4-DOF half car (pitch plane): body heave and pitch, front and rear \
                  wheel, with exact steps",
    summary: "the 4-DOF pitch plane: heave, pitch, a front and a rear wheel",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<HalfCar>(&SPEC);

/// The half car as a linear plant.
pub struct HalfCar;

const WHEEL_F: usize = 2;
const WHEEL_R: usize = 3;

const BODY: BodyParameters = BodyParameters::of(&TABLE);

const BODY_OUTPUTS: BodyOutputs = BodyOutputs::of(&TABLE);

/// The corners, front and rear, each with its own parameter set.
const ROWS: VehicleRows<2, 2> = VehicleRows::of(&TABLE);

impl LinearPlant for HalfCar {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let body = RigidBody::read(values, &BODY)?;
        let [front, rear] = ROWS.read_corners(&SPEC, values)?;
        let effects = ROWS.read_effects(&SPEC, values)?;
        let gravity = effects.gravity;
        let mut dofs = body.dofs();
        dofs.extend([("zu_f", "vu_f", front.mu), ("zu_r", "vu_r", rear.mu)]);
        let [front_mount, rear_mount] = body.axle_mounts();
        let [front_weight, rear_weight] = body.axle_weights(gravity);
        let front_load = front_weight + front.mu * gravity;
        let rear_load = rear_weight + rear.mu * gravity;
        let front_place = Placement::at(
            &ROWS.corners[0],
            WHEEL_F,
            Mount::Body(front_mount),
            front_load,
        );
        let rear_place = Placement::at(
            &ROWS.corners[1],
            WHEEL_R,
            Mount::Body(rear_mount),
            rear_load,
        );
        let body_outputs = |out: &mut MechanicalOutputs| body.define_outputs(out, &BODY_OUTPUTS);
        let mut vehicle = Vehicle::new(&SPEC, dofs, effects.semi_active, &body_outputs);
        vehicle.rotations = body.rotations();
        vehicle.corners = vec![
            (front, front_place, effects.sets[0]),
            (rear, rear_place, effects.sets[1]),
        ];
        vehicle.weighted = vec![comfort_weighting(&SPEC, values, body.seat_point())?];
        let mut motions = body.motions();
        motions.extend(
            [
                ("wheel_hop_f", Coordinate::dof(WHEEL_F)),
                ("wheel_hop_r", Coordinate::dof(WHEEL_R)),
            ]
            .map(|(name, coordinate)| Motion { name, coordinate }),
        );
        vehicle.realise(&[], &[], values, motions)
    }
}
