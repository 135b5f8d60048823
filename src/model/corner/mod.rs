//! Corner: one suspension corner without its share of the body, to cut a vehicle at its
//! suspension mount: unsprung mass Mu on tire spring Kt and damper Bt, under a mount
//! whose displacement and velocity come from outside (the user's body model) through
//! spring Ks, damper Bs and actuator force Fa. Gives back F_mount, the force of the
//! suspension on the body.

use super::lti::{LinearPlant, MechanicalOutputs, Ports, Realisation, Term};
use super::mechanical::modes::Motion;
use super::mechanical::{Coordinate, Mechanism};
use super::vehicle::Corner as CornerParameters;
use super::{units, DefaultExperiment, ModelEntry, ModelError, ModelSpec, UnitDef};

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
    F_mount: output("N", "force of the suspension on the body, + up: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount) + F_a") <- [z_mount, v_mount, zr, Fa],
    zu: output("m", "unsprung-mass displacement Z_u"),
    vu: output("m/s", "unsprung-mass velocity Z_u'") <- [zr],
    acc_u: output("m/s2", "unsprung-mass acceleration Z_u''") <- [z_mount, v_mount, zr, Fa],
    susp_defl: output("m", "suspension deflection z_mount - Z_u") <- [z_mount],
    tire_defl: output("m", "tire deflection Z_u - Z_r") <- [zr],
    susp_force: output("N", "suspension force on the body without F_a: K_s (Z_u - z_mount) + B_s (Z_u' - v_mount)") <- [z_mount, v_mount, zr],
    tire_force: output("N", "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')") <- [zr],
    start_in_equilibrium: boolean_parameter(false, "start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of at zero"),
    x_zu: state("m", "state: unsprung-mass displacement zu"),
    x_vu: state("m/s", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)"),
    der_x_zu: derivative(vr::x_zu, "m/s", "time derivative of x_zu").named("der(x_zu)"),
    der_x_vu: derivative(vr::x_vu, "m/s2", "time derivative of x_vu").named("der(x_vu)"),
}

static UNITS: [UnitDef; 7] = [
    units::KILOGRAM,
    units::METRE,
    units::METRE_PER_SECOND,
    units::METRE_PER_SECOND_SQUARED,
    units::NEWTON,
    units::NEWTON_PER_METRE,
    units::NEWTON_SECOND_PER_METRE,
];

pub static SPEC: ModelSpec = ModelSpec {
    model_name: "Corner",
    model_identifier: "Corner",
    description: "One suspension corner (Mu on tire Kt, Bt; spring Ks, damper Bs and actuator Fa \
                  to a mount moved from outside), to cut a vehicle at its suspension mount",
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

pub static ENTRY: ModelEntry = ModelEntry::linear::<Corner>(&SPEC);

/// The corner as a linear plant.
pub struct Corner;

const WHEEL: usize = 0;

impl LinearPlant for Corner {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let corner = CornerParameters::read(values, [vr::Mu, vr::Ks, vr::Bs, vr::Kt, vr::Bt]);
        corner.validate(["Mu", "Ks", "Bs", "Kt", "Bt"])?;
        let ports = Ports::of(&SPEC);
        let (mount, mount_velocity) = (ports.input(vr::z_mount)?, ports.input(vr::v_mount)?);
        let (road, force) = (ports.input(vr::zr)?, ports.input(vr::Fa)?);
        let mut mechanism = Mechanism::new(&[("zu", "vu", corner.mu)], ports.inputs.len());
        let wheel = Coordinate::dof(WHEEL);
        mechanism.spring_to_input(&wheel, mount, corner.ks);
        mechanism.damper_to_velocity_input(&wheel, mount_velocity, corner.bs);
        mechanism.spring_to_input(&wheel, road, corner.kt);
        mechanism.damper_to_input(&wheel, road, corner.bt);
        // Fa pushes the wheel down (and the body up: in F_mount).
        mechanism.force(&wheel.scaled(-1.0), force);
        let mut out = MechanicalOutputs::new(&mechanism, ports)?;
        use Term::*;
        let (ks, bs) = (corner.ks, corner.bs);
        let suspension = [
            Position(&wheel, ks),
            Input(vr::z_mount, -ks),
            Velocity(&wheel, bs),
            Input(vr::v_mount, -bs),
        ];
        out.define(vr::susp_force, &suspension)?;
        let mut with_actuator: Vec<Term> = suspension.into();
        with_actuator.push(Input(vr::Fa, 1.0));
        out.define(vr::F_mount, &with_actuator)?;
        out.define(vr::zu, &[Position(&wheel, 1.0)])?;
        out.define(vr::vu, &[Velocity(&wheel, 1.0)])?;
        out.define(vr::acc_u, &[Acceleration(&wheel, 1.0)])?;
        out.define(
            vr::susp_defl,
            &[Input(vr::z_mount, 1.0), Position(&wheel, -1.0)],
        )?;
        out.define(vr::tire_defl, &[Position(&wheel, 1.0), Input(vr::zr, -1.0)])?;
        out.define(
            vr::tire_force,
            &[
                Input(vr::zr, corner.kt),
                Position(&wheel, -corner.kt),
                InputRate(vr::zr, corner.bt),
                Velocity(&wheel, -corner.bt),
            ],
        )?;
        let motions = vec![Motion {
            name: "wheel_hop",
            coordinate: wheel,
        }];
        out.finish(&[], &[], values, motions)
    }
}
