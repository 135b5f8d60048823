//! QuarterCarSeat: the quarter car with a seat, 3 DOF. The seat and its occupant
//! (M_seat) sit on a cushion (K_seat, B_seat) on the body (Ms), which rides on the
//! suspension corner (Mu, Ks, Bs, Kt, Bt) of QuarterCar; ride comfort is the
//! Wk-weighted seat acceleration. Owns the table and the seat's place in the mechanism;
//! the corner, its effects and the stepping are the kit's.

use super::ModelEntry;
use crate::fmu::{Capability, CornerParameter, CornerPart, ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Realisation, Term};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::Coordinate;
use crate::vehicle::assembly::{Link, Vehicle};
use crate::vehicle::wiring::VehicleRows;
use crate::vehicle::{comfort_weighting, require, Mount, Placement, COMFORT};

crate::variable_table! {
    M_seat: parameter(75.0, "kg", "seat mass M_seat: the seat with its occupant"),
    K_seat: parameter(45000.0, "N/m", "seat cushion stiffness K_seat"),
    B_seat: parameter(800.0, "N.s/m", "seat cushion damping B_seat"),
    Ms: parameter(250.0, "kg", "sprung mass M_s (body corner)"),
    Mu: parameter(35.0, "kg", "unsprung mass M_u (wheel, tire, axle share)").corner_parameter(0, CornerParameter::Mu),
    Ks: parameter(16000.0, "N/m", "suspension spring stiffness K_s").tunable().corner_parameter(0, CornerParameter::Ks),
    Bs: parameter(1500.0, "N.s/m", "suspension damping coefficient B_s").tunable().corner_parameter(0, CornerParameter::Bs),
    Kt: parameter(160000.0, "N/m", "tire vertical stiffness K_t").tunable().corner_parameter(0, CornerParameter::Kt),
    Bt: parameter(0.0, "N.s/m", "tire damping coefficient B_t").tunable().corner_parameter(0, CornerParameter::Bt),
    zr: input(0.0, "m", "road displacement Z_r under the tire").corner(0, CornerPart::Road),
    Fa: input(0.0, "N", "actuator force F_a between body and wheel; + pushes the body up and the wheel down").corner(0, CornerPart::Actuator),
    z_seat: output("m", "seat displacement"),
    v_seat: output("m/s", "seat velocity"),
    acc_seat: output("m/s2", "seat acceleration, what the occupant feels"),
    seat_defl: output("m", "cushion deflection z_seat - Z_s"),
    zs: output("m", "sprung-mass displacement Z_s"),
    vs: output("m/s", "sprung-mass velocity Z_s'"),
    acc_s: output("m/s2", "sprung-mass acceleration Z_s''") <- [zr, Fa, Bs_cmd],
    corner_output_rows!(0; zu, vu, acc_u, susp_defl, tire_defl, susp_force, tire_force; "the", zr, Fa, Bs_cmd),
    modal_rows!(
        "seat", seat_freq_hz, seat_damping_ratio, "the seat mode";
        "body", body_freq_hz, body_damping_ratio, "the body-bounce mode";
        "wheel", wheel_freq_hz, wheel_damping_ratio, "the wheel-hop mode";
    ),
    equilibrium_switch_row!("at zero"),
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: sprung-mass displacement zs";
        x_vs, der_x_vs, "m/s", "m/s2", "state: the sprung-mass velocity vs";
        x_zu, der_x_zu, "m", "m/s", "state: unsprung-mass displacement zu";
        x_vu, der_x_vu, "m/s", "m/s2", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)";
        x_z_seat, der_x_z_seat, "m", "m/s", "state: seat displacement z_seat";
        x_v_seat, der_x_v_seat, "m/s", "m/s2", "state: seat velocity v_seat";
    ),
    tire_lift_off: boolean_parameter(false, "the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (M_seat + Ms + Mu) g plus tire_force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g: the static load (M_seat + Ms + Mu) g on the tire"),
    damper_effect_rows!("Z_u - Z_s", "Z_s - Z_u"),
    F_strut: parameter(0.0, "N", "dry (Coulomb) friction in the strut between body and wheel; 0 for none").corner_parameter(0, CornerParameter::FStrut),
    contact: flag_output("1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)").corner(0, CornerPart::Contact),
    tire_force_total: output("N", "total tire force on the road, the static load (M_seat + Ms + Mu) g plus tire_force; with tire_lift_off never below zero").corner(0, CornerPart::TireForceTotal) <- [zr],
    comfort_filter_rows!(acc_seat_wk, "acc_seat", "seat"),
    comfort_statistics_rows!(rms_acc_seat_wk, max_acc_seat_wk, acc_seat_wk),
    corner_statistics_rows!(rms_tire_force, tire_force, rms_susp_defl, max_susp_defl, susp_defl),
    semi_active_rows!(),
    damper_command_rows!(0; Bs_cmd, Bs_applied; "The", 1500.0),
    statistics_switch_row!(),
    comfort_switch_row!(),
}

crate::model_spec! {
    "QuarterCarSeat",
    "3-DOF quarter car with a seat (seat mass M_seat on cushion K_seat, B_seat; \
                  body Ms; wheel Mu on spring Ks, damper Bs, tire Kt) with exact steps",
    summary: "the 3-DOF quarter car with a seat: seat mass and cushion on the body, ride comfort at the seat",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<QuarterCarSeat>(&SPEC);

/// The quarter car with a seat as a linear plant.
pub struct QuarterCarSeat;

/// The degrees of freedom: body first (as the kit wants), then wheel and seat.
const BODY: usize = 0;
const WHEEL: usize = 1;
const SEAT: usize = 2;

const ROWS: VehicleRows<1, 1> = VehicleRows::of(&TABLE);

impl LinearPlant for QuarterCarSeat {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let v = |vr: usize| values[vr];
        let (m_seat, k_seat, b_seat, ms) = (v(vr::M_seat), v(vr::K_seat), v(vr::B_seat), v(vr::Ms));
        require(
            "M_seat",
            m_seat,
            m_seat > 0.0,
            "the seat mass must be > 0 kg",
        )?;
        require(
            "K_seat",
            k_seat,
            k_seat > 0.0,
            "the cushion stiffness must be > 0 N/m",
        )?;
        require(
            "B_seat",
            b_seat,
            b_seat >= 0.0,
            "the cushion damping must be >= 0 N.s/m",
        )?;
        require("Ms", ms, ms > 0.0, "the sprung mass must be > 0 kg")?;
        let [corner] = ROWS.read_corners(&SPEC, values)?;
        let effects = ROWS.read_effects(&SPEC, values)?;
        let gravity = effects.gravity;
        let (body, seat) = (Coordinate::dof(BODY), Coordinate::dof(SEAT));
        let cushion = seat.minus(&body);
        let static_load = (m_seat + ms + corner.mu) * gravity;
        let placement = Placement::at(
            &ROWS.corners[0],
            WHEEL,
            Mount::Body(body.clone()),
            static_load,
        );
        let body_outputs = |out: &mut MechanicalOutputs| {
            out.define(vr::z_seat, &[Term::Position(&seat, 1.0)])?;
            out.define(vr::v_seat, &[Term::Velocity(&seat, 1.0)])?;
            out.define(vr::acc_seat, &[Term::Acceleration(&seat, 1.0)])?;
            out.define(vr::seat_defl, &[Term::Position(&cushion, 1.0)])?;
            out.define(vr::zs, &[Term::Position(&body, 1.0)])?;
            out.define(vr::vs, &[Term::Velocity(&body, 1.0)])?;
            out.define(vr::acc_s, &[Term::Acceleration(&body, 1.0)])?;
            out.define(vr::acc_seat_wk, &[Term::Weighted(COMFORT, 1.0)])
        };
        let dofs = vec![
            ("zs", "vs", ms),
            ("zu", "vu", corner.mu),
            ("z_seat", "v_seat", m_seat),
        ];
        let mut vehicle = Vehicle::new(&SPEC, dofs, effects.semi_active, &body_outputs);
        vehicle.corners = vec![(corner, placement, effects.sets[0])];
        vehicle.links = vec![Link {
            coordinate: cushion.clone(),
            stiffness: k_seat,
            damping: b_seat,
        }];
        vehicle.weighted = vec![comfort_weighting(&SPEC, values, seat.clone())?];
        let motions = [
            ("seat", seat.clone()),
            ("body", body.clone()),
            ("wheel", Coordinate::dof(WHEEL)),
        ]
        .map(|(name, coordinate)| Motion { name, coordinate })
        .into();
        vehicle.realise(&[], &[], values, motions)
    }
}
