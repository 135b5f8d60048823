//! The 2-DOF quarter car of the two papers: sprung mass Ms on spring Ks and damper Bs
//! over unsprung mass Mu on tire spring Kt (and optional tire damper Bt), driven by the
//! road displacement zr and an actuator force Fa. Owns the variable table and the
//! mechanism; stepping, outputs and FMU state come from [`crate::plant::linear`].

pub mod equations;

use super::ModelEntry;
use crate::fmu::{Capability, CornerParameter, CornerPart, ModalFigure, ModelError, ModelSpec};
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Realisation, Term};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::Coordinate;
use crate::vehicle::assembly::Vehicle;
use crate::vehicle::wiring::VehicleRows;
use crate::vehicle::{comfort_weighting, require, Mount, Placement, COMFORT};
use equations::Parameters;

crate::variable_table! {
    Ms: parameter(250.0, "kg", "sprung mass M_s (body corner)"),
    Mu: parameter(35.0, "kg", "unsprung mass M_u (wheel, tire, axle share)").corner_parameter(0, CornerParameter::Mu),
    Ks: parameter(16000.0, "N/m", "suspension spring stiffness K_s").tunable().corner_parameter(0, CornerParameter::Ks),
    Bs: parameter(1500.0, "N.s/m", "suspension damping coefficient B_s").tunable().corner_parameter(0, CornerParameter::Bs),
    Kt: parameter(160000.0, "N/m", "tire vertical stiffness K_t").tunable().corner_parameter(0, CornerParameter::Kt),
    Bt: parameter(0.0, "N.s/m", "tire damping coefficient B_t (0 in the seeds)").tunable().corner_parameter(0, CornerParameter::Bt),
    zs0: parameter(0.0, "m", "initial sprung-mass displacement Z_s(t0)"),
    vs0: parameter(0.0, "m/s", "initial sprung-mass velocity Z_s'(t0)"),
    zu0: parameter(0.0, "m", "initial unsprung-mass displacement Z_u(t0)"),
    vu0: parameter(0.0, "m/s", "initial unsprung-mass velocity Z_u'(t0)"),
    zr: input(0.0, "m", "road displacement Z_r under the tire").corner(0, CornerPart::Road),
    Fa: input(0.0, "N", "actuator force F_a between the masses; + pushes the body up and the wheel down").corner(0, CornerPart::Actuator),
    zs: output("m", "sprung-mass displacement Z_s"),
    zu: output("m", "unsprung-mass displacement Z_u").corner(0, CornerPart::Zu),
    vs: output("m/s", "sprung-mass velocity Z_s'"),
    vu: output("m/s", "unsprung-mass velocity Z_u'").corner(0, CornerPart::Vu) <- [zr],
    acc_s: output("m/s2", "sprung-mass acceleration Z_s'' (ride comfort, paper 1)") <- [zr, Fa, Bs_cmd],
    acc_u: output("m/s2", "unsprung-mass acceleration Z_u''").corner(0, CornerPart::AccU) <- [zr, Fa, Bs_cmd],
    susp_defl: output("m", "suspension deflection Z_s - Z_u (rattle space)").corner(0, CornerPart::SuspDefl),
    tire_defl: output("m", "tire deflection Z_u - Z_r (road holding)").corner(0, CornerPart::TireDefl) <- [zr],
    susp_force: output("N", "suspension force on the body K_s (Z_u - Z_s) + B_s (Z_u' - Z_s')").corner(0, CornerPart::SuspForce) <- [zr, Bs_cmd],
    tire_force: output("N", "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')").corner(0, CornerPart::TireForce) <- [zr],
    body_freq_hz: calculated_parameter(Some("Hz"), "undamped natural frequency of the body-bounce mode, sqrt(l1 l2)/(2 pi)").modal("body", ModalFigure::Frequency),
    wheel_freq_hz: calculated_parameter(Some("Hz"), "undamped natural frequency of the wheel-hop mode, sqrt(l1 l2)/(2 pi)").modal("wheel", ModalFigure::Frequency),
    body_damping_ratio: calculated_parameter(None, "damping ratio of the body-bounce mode (above 1 when overdamped)").modal("body", ModalFigure::DampingRatio),
    wheel_damping_ratio: calculated_parameter(None, "damping ratio of the wheel-hop mode (above 1 when overdamped)").modal("wheel", ModalFigure::DampingRatio),
    equilibrium_switch_row!("the initial state"),
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: sprung-mass displacement zs";
        x_vs, der_x_vs, "m/s", "m/s2", "state: the sprung-mass velocity vs";
        x_zu, der_x_zu, "m", "m/s", "state: unsprung-mass displacement zu";
        x_vu, der_x_vu, "m/s", "m/s2", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)";
    ),
    tire_lift_off: boolean_parameter(false, "the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (Ms + Mu) g plus tire_force, would pull, and lands when it comes back down").switches(Capability::TireLiftOff),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g: the static loads (Ms + Mu) g on the tire and Ms g on the spring"),
    damper_effect_rows!("Z_u - Z_s", "Z_s - Z_u"),
    F_strut: parameter(0.0, "N", "dry (Coulomb) friction in the strut between body and wheel (seals, bushings); 0 for none").corner_parameter(0, CornerParameter::FStrut),
    F_body: parameter(0.0, "N", "dry friction of the body against the fixed frame (paper 2's rig bearings); 0 for none"),
    F_wheel: parameter(0.0, "N", "dry friction of the wheel against the fixed frame; 0 for none").corner_parameter(0, CornerParameter::FWheel),
    contact: flag_output("1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)").corner(0, CornerPart::Contact),
    tire_force_total: output("N", "total tire force on the road, the static load (Ms + Mu) g plus tire_force; with tire_lift_off never below zero").corner(0, CornerPart::TireForceTotal) <- [zr],
    comfort_filter_rows!(acc_s_wk, "acc_s", "body"),
    comfort_statistics_rows!(rms_acc_s_wk, max_acc_s_wk, acc_s_wk),
    corner_statistics_rows!(rms_tire_force, tire_force, rms_susp_defl, max_susp_defl, susp_defl),
    semi_active_rows!(),
    damper_command_rows!(0; Bs_cmd, Bs_applied; "The", 1500.0),
    statistics_switch_row!(),
    comfort_switch_row!(),
}

crate::model_spec! {
    "QuarterCar",
    "2-DOF quarter-car suspension (sprung mass Ms, unsprung mass Mu, \
                  spring Ks, damper Bs, tire Kt) with exact steps",
    summary: "the 2-DOF quarter car of [1, 2] (Ms, Mu, Ks, Bs, Kt, Bt), with the nonlinear effects, a semi-active damper, an actuator force and ride metrics",
    stop_time: 5.0,
    model_exchange: true,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<QuarterCar>(&SPEC);

/// The quarter car as a linear plant.
pub struct QuarterCar;

/// The parameters in a value array.
pub fn parameters(values: &[f64]) -> Parameters {
    Parameters {
        ms: values[vr::Ms],
        mu: values[vr::Mu],
        ks: values[vr::Ks],
        bs: values[vr::Bs],
        kt: values[vr::Kt],
        bt: values[vr::Bt],
    }
}

/// The degrees of freedom: body (zs) and wheel (zu).
const BODY: usize = 0;
const WHEEL: usize = 1;

const ROWS: VehicleRows<1, 1> = VehicleRows::of(&TABLE);

/// The realisation of a (validated) parameter set, starting from the physical state
/// (zs0, vs0, zu0, vu0) = `start` under the inputs in `values`, with the effects the
/// values switch on.
pub fn realise(p: &Parameters, start: [f64; 4], values: &[f64]) -> Result<Realisation, ModelError> {
    let effects = ROWS.read_effects(&SPEC, values)?;
    let body_friction = values[vr::F_body];
    require(
        "F_body",
        body_friction,
        body_friction >= 0.0,
        "a friction force must be >= 0 N",
    )?;
    let gravity = effects.gravity;
    let body = Coordinate::dof(BODY);
    let static_load = (p.ms + p.mu) * gravity;
    let placement = Placement::at(
        &ROWS.corners[0],
        WHEEL,
        Mount::Body(body.clone()),
        static_load,
    );
    let body_outputs = |out: &mut MechanicalOutputs| {
        out.define(vr::zs, &[Term::Position(&body, 1.0)])?;
        out.define(vr::vs, &[Term::Velocity(&body, 1.0)])?;
        out.define(vr::acc_s, &[Term::Acceleration(&body, 1.0)])?;
        out.define(vr::acc_s_wk, &[Term::Weighted(COMFORT, 1.0)])
    };
    let dofs = vec![("zs", "vs", p.ms), ("zu", "vu", p.mu)];
    let mut vehicle = Vehicle::new(&SPEC, dofs, effects.semi_active, &body_outputs);
    vehicle.corners = vec![(p.corner(), placement, effects.sets[0])];
    vehicle.frame_friction = vec![(body.clone(), body_friction)];
    vehicle.weighted = vec![comfort_weighting(&SPEC, values, body.clone())?];
    let motions = vec![
        Motion {
            name: "body",
            coordinate: body.clone(),
        },
        Motion {
            name: "wheel",
            coordinate: Coordinate::dof(WHEEL),
        },
    ];
    let [zs0, vs0, zu0, vu0] = start;
    vehicle.realise(&[zs0, zu0], &[vs0, vu0], values, motions)
}

impl LinearPlant for QuarterCar {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let p = parameters(values);
        p.validate()?;
        let start = [
            values[vr::zs0],
            values[vr::vs0],
            values[vr::zu0],
            values[vr::vu0],
        ];
        let names = ["zs0", "vs0", "zu0", "vu0"];
        if let Some((name, _)) = names.iter().zip(start).find(|(_, v)| !v.is_finite()) {
            return Err(ModelError::for_variable(
                name,
                "the initial state is not finite",
            ));
        }
        realise(&p, start, values)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::Model;

    #[test]
    fn defaults_in_table_match_parameters_default() {
        assert_eq!(parameters(&SPEC.start_values()), Parameters::default());
    }

    /// Outputs and calculated parameters after a bumpy run of 300 steps from `values`.
    fn bumpy_run(mut values: Vec<f64>) -> Vec<f64> {
        let mut model = crate::plant::linear::Linear::<QuarterCar>::default();
        let slopes = vec![0.0; values.len()];
        model.initialize(&mut values, 0.0).expect("physical");
        for k in 0..300 {
            values[vr::zr] = 0.01 * ((k % 37) as f64 / 37.0);
            model.do_step(&values, &slopes, 0.0, 1e-3).expect("step");
        }
        model.update_outputs(&mut values, &slopes);
        model.write_statistics(&mut values).expect("statistics");
        values
    }

    #[test]
    fn an_initialization_reused_is_the_fresh_one_and_only_for_the_same_values() {
        // The first run of a design initializes it afresh (a fresh thread keeps
        // nothing); the second reuses it and must be the same bits.
        let fresh = bumpy_run(SPEC.start_values());
        let again = bumpy_run(SPEC.start_values());
        let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
        assert_eq!(bits(&fresh), bits(&again));
        // Another design is its own: a stiffer spring is a faster body mode.
        let mut stiffer = SPEC.start_values();
        stiffer[vr::Ks] *= 2.0;
        let stiff = bumpy_run(stiffer);
        assert!(stiff[vr::body_freq_hz] > fresh[vr::body_freq_hz] * 1.2);
        assert_ne!(stiff[vr::zs], fresh[vr::zs]);
    }

    #[test]
    fn static_equilibrium_stays_at_rest_and_step_settles_to_road() {
        let mut model = crate::plant::linear::Linear::<QuarterCar>::default();
        let mut values = SPEC.start_values();
        let slopes = vec![0.0; values.len()];
        model
            .initialize(&mut values, 0.0)
            .expect("defaults are physical");
        model.do_step(&values, &slopes, 0.0, 0.5).expect("step");
        model.update_outputs(&mut values, &slopes);
        assert!(values[vr::zs..=vr::tire_force].iter().all(|v| *v == 0.0));
        assert!((values[vr::body_freq_hz] - 1.2417).abs() < 1e-3);
        // A 0.05 m road step: after 20 s both masses sit 0.05 m up, all forces zero.
        values[vr::zr] = 0.05;
        for _ in 0..200 {
            model.do_step(&values, &slopes, 0.0, 0.1).expect("step");
        }
        model.update_outputs(&mut values, &slopes);
        let (zs, zu) = (values[vr::zs], values[vr::zu]);
        assert!(
            (zs - 0.05).abs() < 1e-12 && (zu - 0.05).abs() < 1e-12,
            "{zs} {zu}"
        );
    }

    /// Every effect on, a road that jumps at random (many seeds): every step ends
    /// finite or with the bound's clear error, never a hang; and the most switches
    /// seen in one step, for the record.
    #[test]
    fn random_rough_roads_switch_often_and_stay_finite() {
        use crate::solver::events::{step, EventError, EventLimits, DEFAULT_LIMITS};
        let mut values = SPEC.start_values();
        for (vr, value) in [
            (vr::tire_lift_off, 1.0),
            (vr::two_rate_damper, 1.0),
            (vr::end_stops, 1.0),
            (vr::bump_clearance, 0.03),
            (vr::rebound_clearance, 0.03),
            (vr::F_strut, 40.0),
        ] {
            values[vr] = value;
        }
        let plant = || {
            QuarterCar::realise(&values)
                .expect("realise")
                .switched
                .expect("effects on")
        };
        let mut most = 0;
        let mut switches = 0;
        for seed in 1..=20u64 {
            let mut plant = plant();
            let mut x = vec![0.0; 12];
            let mut state = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
            let mut random = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let u0 = [0.0, 0.0, 1500.0, 1.0];
            let mut mode = plant
                .piecewise
                .consistent_mode(&x, &u0, &[0.0; 4])
                .expect("mode");
            for _ in 0..1000 {
                let zr = 0.12 * (random() - 0.5);
                let slope = 5.0 * (random() - 0.5);
                let u = [zr, 0.0, 1500.0, 1.0];
                let report = step(
                    &mut plant.piecewise,
                    &mut mode,
                    &mut x,
                    &u,
                    &[slope, 0.0, 0.0, 0.0],
                    2e-3,
                    &DEFAULT_LIMITS,
                )
                .expect("a rough road is no reason to fail");
                assert!(x.iter().all(|v| v.is_finite()), "{x:?}");
                most = most.max(report.event_times.len());
                switches += report.event_times.len();
            }
        }
        println!("most switches in one step: {most}; {switches} in 20,000 steps");
        assert!(most >= 3 && switches > 1000, "{most} {switches}");
        // The bound: two switches allowed, a step that needs more fails with a message.
        let mut plant = plant();
        let mut x = vec![0.0; 12];
        let mut mode = 0;
        let tight = EventLimits {
            max_events: 1,
            ..DEFAULT_LIMITS
        };
        let mut failed = None;
        for k in 0..2000 {
            let zr = if k % 2 == 0 { 0.06 } else { -0.06 };
            match step(
                &mut plant.piecewise,
                &mut mode,
                &mut x,
                &[zr, 0.0, 1500.0, 1.0],
                &[0.0; 4],
                0.05,
                &tight,
            ) {
                Ok(_) => {}
                Err(e) => {
                    failed = Some(e);
                    break;
                }
            }
        }
        match failed {
            Some(EventError::TooManyEvents { events, .. }) => assert_eq!(events, 2),
            other => panic!("expected the bound to end a step, got {other:?}"),
        }
    }
}
