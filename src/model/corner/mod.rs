//! Corner: one suspension corner without its share of the body, to cut a vehicle at its
//! suspension mount: unsprung mass Mu on tire spring Kt and damper Bt, under a mount
//! whose displacement and velocity come from outside (the user's body model) through
//! spring Ks, damper Bs and actuator force Fa. Gives back F_mount, the force of the
//! suspension on the body.

use super::lti::{LinearPlant, Realisation};
use super::mechanical::modes::Motion;
use super::mechanical::Coordinate;
use super::vehicle::assembly::Vehicle;
use super::vehicle::effects::{
    read_gravity, CornerEffectParameters, CornerEffects, EffectSwitches,
};
use super::vehicle::semi_active::{DamperCommand, SemiActive, SemiActiveParameters};
use super::vehicle::{require, Corner as CornerParameters, CornerOutputs, Mount, Placement};
use super::{Capability, ModelEntry, ModelError, ModelSpec};

crate::variable_table! {
    Mu: parameter(35.0, "kg", "unsprung mass M_u (wheel, tire, axle share)"),
    Ks: parameter(16000.0, "N/m", "suspension spring stiffness K_s").tunable(),
    Bs: parameter(1500.0, "N.s/m", "suspension damping coefficient B_s").tunable(),
    Kt: parameter(160000.0, "N/m", "tire vertical stiffness K_t").tunable(),
    Bt: parameter(0.0, "N.s/m", "tire damping coefficient B_t").tunable(),
    z_mount: input(0.0, "m", "displacement of the body at the suspension mount"),
    v_mount: input(0.0, "m/s", "velocity of the body at the suspension mount"),
    zr: input(0.0, "m", "road displacement Z_r under the tire"),
    Fa: input(0.0, "N", "actuator force F_a; + pushes the body up and the wheel down"),
    F_mount: output("N", "force of the suspension on the body, + up: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount) + F_a") <- [z_mount, v_mount, zr, Fa, Bs_cmd],
    zu: output("m", "unsprung-mass displacement Z_u"),
    vu: output("m/s", "unsprung-mass velocity Z_u'") <- [zr],
    acc_u: output("m/s2", "unsprung-mass acceleration Z_u''") <- [z_mount, v_mount, zr, Fa, Bs_cmd],
    susp_defl: output("m", "suspension deflection z_mount - Z_u") <- [z_mount],
    tire_defl: output("m", "tire deflection Z_u - Z_r") <- [zr],
    susp_force: output("N", "suspension force on the body without F_a: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount)") <- [z_mount, v_mount, zr, Bs_cmd],
    tire_force: output("N", "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')") <- [zr],
    equilibrium_switch_row!("at zero"),
    x_zu: state("m", "state: unsprung-mass displacement zu"),
    x_vu: state("m/s", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)"),
    der_x_zu: derivative(vr::x_zu, "m/s", "time derivative of x_zu").named("der(x_zu)"),
    der_x_vu: derivative(vr::x_vu, "m/s2", "time derivative of x_vu").named("der(x_vu)"),
    tire_lift_off: boolean_parameter(false, "the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load body_load + Mu g plus tire_force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g, for the wheel's own weight Mu g on the tire"),
    body_load: parameter(2452.5, "N", "the static force the mount carries: the corner's share of the body's weight (Ms g for a quarter car's body); the tire's static load is body_load + Mu g"),
    damper_effect_rows!("Z_u - z_mount", "z_mount - Z_u"),
    contact: flag_output("1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)"),
    tire_force_total: output("N", "total tire force on the road, the static load body_load + Mu g plus tire_force; with tire_lift_off never below zero") <- [zr],
    corner_statistics_rows!(rms_tire_force, tire_force, rms_susp_defl, max_susp_defl, susp_defl),
    semi_active_rows!(),
    damper_command_rows!(Bs_cmd, Bs_applied; "The", 1500.0),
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

const SWITCHES: EffectSwitches = EffectSwitches {
    tire_lift_off: vr::tire_lift_off,
    gravity: vr::gravity,
    two_rate_damper: vr::two_rate_damper,
    end_stops: vr::end_stops,
};

/// No strut friction: a stuck strut would make the wheel follow the mount, which
/// needs the mount's acceleration, and the cut passes only its position and velocity.
const EFFECTS: CornerEffectParameters = CornerEffectParameters {
    bs_rebound: vr::Bs_rebound,
    bump_clearance: vr::bump_clearance,
    rebound_clearance: vr::rebound_clearance,
    k_stop: vr::K_stop,
    b_stop: vr::B_stop,
    f_strut: None,
    f_wheel: None,
};

const SEMI_ACTIVE: SemiActiveParameters = SemiActiveParameters {
    switch: vr::semi_active,
    min: vr::Bs_min,
    max: vr::Bs_max,
};

impl LinearPlant for Corner {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let corner = CornerParameters::read(values, [vr::Mu, vr::Ks, vr::Bs, vr::Kt, vr::Bt]);
        corner.validate(["Mu", "Ks", "Bs", "Kt", "Bt"])?;
        let effects = CornerEffects::read(&SPEC, values, &SWITCHES, &EFFECTS)?;
        let gravity = read_gravity(&SPEC, values, &SWITCHES)?;
        let body_load = values[vr::body_load];
        require(
            "body_load",
            body_load,
            body_load >= 0.0,
            "the mount's static load must be >= 0 N",
        )?;
        let placement = Placement {
            wheel: WHEEL,
            mount: Mount::Outside {
                position: vr::z_mount,
                velocity: vr::v_mount,
            },
            road: vr::zr,
            force: vr::Fa,
            outputs: CornerOutputs {
                zu: vr::zu,
                vu: vr::vu,
                acc_u: vr::acc_u,
                susp_defl: vr::susp_defl,
                tire_defl: vr::tire_defl,
                susp_force: vr::susp_force,
                tire_force: vr::tire_force,
                contact: vr::contact,
                tire_force_total: vr::tire_force_total,
                mount_force: Some(vr::F_mount),
                mount_motion: None,
            },
            static_load: body_load + corner.mu * gravity,
            damper_command: Some(DamperCommand {
                input: vr::Bs_cmd,
                applied: vr::Bs_applied,
            }),
        };
        let vehicle = Vehicle {
            spec: &SPEC,
            dofs: vec![("zu", "vu", corner.mu)],
            rotations: &[],
            corners: vec![(corner, placement, effects)],
            links: Vec::new(),
            frame_friction: Vec::new(),
            weighted: Vec::new(),
            semi_active: SemiActive::read(&SPEC, values, &SEMI_ACTIVE)?,
            body_outputs: &|_| Ok(()),
        };
        let motions = vec![Motion {
            name: "wheel_hop",
            coordinate: Coordinate::dof(WHEEL),
        }];
        vehicle.realise(&[], &[], values, motions)
    }
}
