//! Corner: one suspension corner without its share of the body, to cut a vehicle at its
//! suspension mount: unsprung mass Mu on tire spring Kt and damper Bt, under a mount
//! whose displacement and velocity come from outside (the user's body model) through
//! spring Ks, damper Bs and actuator force Fa. Gives back F_mount, the force of the
//! suspension on the body.

use super::ModelEntry;
use crate::fmu::{Capability, CornerParameter, CornerPart, ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, Realisation};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::Coordinate;
use crate::vehicle::assembly::Vehicle;
use crate::vehicle::wiring::VehicleRows;
use crate::vehicle::{require, Mount, Placement};

crate::variable_table! {
    Mu: parameter(35.0, "kg", "unsprung mass M_u (wheel, tire, axle share)").corner_parameter(0, CornerParameter::Mu),
    Ks: parameter(16000.0, "N/m", "suspension spring stiffness K_s").tunable().corner_parameter(0, CornerParameter::Ks),
    Bs: parameter(1500.0, "N.s/m", "suspension damping coefficient B_s").tunable().corner_parameter(0, CornerParameter::Bs),
    Kt: parameter(160000.0, "N/m", "tire vertical stiffness K_t").tunable().corner_parameter(0, CornerParameter::Kt),
    Bt: parameter(0.0, "N.s/m", "tire damping coefficient B_t").tunable().corner_parameter(0, CornerParameter::Bt),
    z_mount: input(0.0, "m", "displacement of the body at the suspension mount"),
    v_mount: input(0.0, "m/s", "velocity of the body at the suspension mount"),
    zr: input(0.0, "m", "road displacement Z_r under the tire").corner(0, CornerPart::Road),
    Fa: input(0.0, "N", "actuator force F_a; + pushes the body up and the wheel down").corner(0, CornerPart::Actuator),
    F_mount: output("N", "force of the suspension on the body, + up: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount) + F_a").corner(0, CornerPart::MountForce) <- [z_mount, v_mount, zr, Fa, Bs_cmd],
    zu: output("m", "unsprung-mass displacement Z_u").corner(0, CornerPart::Zu),
    vu: output("m/s", "unsprung-mass velocity Z_u'").corner(0, CornerPart::Vu) <- [zr],
    acc_u: output("m/s2", "unsprung-mass acceleration Z_u''").corner(0, CornerPart::AccU) <- [z_mount, v_mount, zr, Fa, Bs_cmd],
    susp_defl: output("m", "suspension deflection z_mount - Z_u").corner(0, CornerPart::SuspDefl) <- [z_mount],
    tire_defl: output("m", "tire deflection Z_u - Z_r").corner(0, CornerPart::TireDefl) <- [zr],
    susp_force: output("N", "suspension force on the body without F_a: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount)").corner(0, CornerPart::SuspForce) <- [z_mount, v_mount, zr, Bs_cmd],
    tire_force: output("N", "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')").corner(0, CornerPart::TireForce) <- [zr],
    equilibrium_switch_row!("at zero"),
    state_rows!(
        x_zu, der_x_zu, "m", "m/s", "state: unsprung-mass displacement zu";
        x_vu, der_x_vu, "m/s", "m/s2", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)";
    ),
    tire_lift_off: boolean_parameter(false, "the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load body_load + Mu g plus tire_force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g, for the wheel's own weight Mu g on the tire"),
    body_load: parameter(2452.5, "N", "the static force the mount carries: the corner's share of the body's weight (Ms g for a quarter car's body); the tire's static load is body_load + Mu g"),
    damper_effect_rows!("Z_u - z_mount", "z_mount - Z_u"),
    contact: flag_output("1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)").corner(0, CornerPart::Contact),
    tire_force_total: output("N", "total tire force on the road, the static load body_load + Mu g plus tire_force; with tire_lift_off never below zero").corner(0, CornerPart::TireForceTotal) <- [zr],
    corner_statistics_rows!(rms_tire_force, tire_force, rms_susp_defl, max_susp_defl, susp_defl),
    semi_active_rows!(),
    damper_command_rows!(0; Bs_cmd, Bs_applied; "The", 1500.0),
    statistics_switch_row!(),
}

crate::model_spec! {
    "Corner",
    "One suspension corner (Mu on tire Kt, Bt; spring Ks, damper Bs and actuator Fa \
                  to a mount moved from outside), to cut a vehicle at its suspension mount",
    summary: "one suspension corner cut at its mount, for your own body model",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<Corner>(&SPEC);

/// The corner as a linear plant.
pub struct Corner;

const WHEEL: usize = 0;

/// No strut friction: a stuck strut would make the wheel follow the mount, which
/// needs the mount's acceleration, and the cut passes only its position and velocity.
const ROWS: VehicleRows<1, 1> = VehicleRows::of(&TABLE);

impl LinearPlant for Corner {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let [corner] = ROWS.read_corners(&SPEC, values)?;
        let effects = ROWS.read_effects(&SPEC, values)?;
        let gravity = effects.gravity;
        let body_load = values[vr::body_load];
        require(
            "body_load",
            body_load,
            body_load >= 0.0,
            "the mount's static load must be >= 0 N",
        )?;
        let mount = Mount::Outside {
            position: vr::z_mount,
            velocity: vr::v_mount,
        };
        let static_load = body_load + corner.mu * gravity;
        let placement = Placement::at(&ROWS.corners[0], WHEEL, mount, static_load);
        let dofs = vec![("zu", "vu", corner.mu)];
        let mut vehicle = Vehicle::new(&SPEC, dofs, effects.semi_active, &|_| Ok(()));
        vehicle.corners = vec![(corner, placement, effects.sets[0])];
        let motions = vec![Motion {
            name: "wheel_hop",
            coordinate: Coordinate::dof(WHEEL),
        }];
        vehicle.realise(&[], &[], values, motions)
    }
}
