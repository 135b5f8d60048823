//! The 2-DOF quarter car of the seed papers: sprung mass Ms on spring Ks and damper Bs
//! over unsprung mass Mu on tire spring Kt (and optional tire damper Bt), driven by the
//! road displacement zr and an actuator force Fa. Owns the variable table and the
//! mechanism; stepping, outputs and FMU state come from [`super::lti`].

pub mod equations;

use super::lti::switched::SwitchedPlant;
use super::lti::{LinearPlant, MechanicalOutputs, ModalParameter, Ports, Realisation, Term};
use super::mechanical::modes::Motion;
use super::mechanical::{Coordinate, Mechanism};
use super::piecewise::{Element, GROUND};
use super::vehicle::require;
use super::vehicle::{CornerOutputs, Placement};
use super::{units, DefaultExperiment, ModelEntry, ModelError, ModelSpec, UnitDef};
use equations::Parameters;

crate::variable_table! {
    Ms: parameter(250.0, "kg", "sprung mass M_s (body corner)"),
    Mu: parameter(35.0, "kg", "unsprung mass M_u (wheel, tire, axle share)"),
    Ks: parameter(16000.0, "N/m", "suspension spring stiffness K_s").tunable(),
    Bs: parameter(1500.0, "N.s/m", "suspension damping coefficient B_s").tunable(),
    Kt: parameter(160000.0, "N/m", "tire vertical stiffness K_t").tunable(),
    Bt: parameter(0.0, "N.s/m", "tire damping coefficient B_t (0 in the seeds)").tunable(),
    zs0: parameter(0.0, "m", "initial sprung-mass displacement Z_s(t0)"),
    vs0: parameter(0.0, "m/s", "initial sprung-mass velocity Z_s'(t0)"),
    zu0: parameter(0.0, "m", "initial unsprung-mass displacement Z_u(t0)"),
    vu0: parameter(0.0, "m/s", "initial unsprung-mass velocity Z_u'(t0)"),
    zr: input(0.0, "m", "road displacement Z_r under the tire"),
    Fa: input(0.0, "N", "actuator force F_a between the masses; + pushes the body up and the wheel down"),
    zs: output("m", "sprung-mass displacement Z_s"),
    zu: output("m", "unsprung-mass displacement Z_u"),
    vs: output("m/s", "sprung-mass velocity Z_s'"),
    vu: output("m/s", "unsprung-mass velocity Z_u'") <- [zr],
    acc_s: output("m/s2", "sprung-mass acceleration Z_s'' (ride comfort, seed 1)") <- [zr, Fa],
    acc_u: output("m/s2", "unsprung-mass acceleration Z_u''") <- [zr, Fa],
    susp_defl: output("m", "suspension deflection Z_s - Z_u (rattle space)"),
    tire_defl: output("m", "tire deflection Z_u - Z_r (road holding)") <- [zr],
    susp_force: output("N", "suspension force on the body K_s (Z_u - Z_s) + B_s (Z_u' - Z_s')") <- [zr],
    tire_force: output("N", "dynamic tire force K_t (Z_r - Z_u) + B_t (Z_r' - Z_u')") <- [zr],
    body_freq_hz: calculated_parameter(Some("Hz"), "undamped natural frequency of the body-bounce mode, sqrt(l1 l2)/(2 pi)"),
    wheel_freq_hz: calculated_parameter(Some("Hz"), "undamped natural frequency of the wheel-hop mode, sqrt(l1 l2)/(2 pi)"),
    body_damping_ratio: calculated_parameter(None, "damping ratio of the body-bounce mode (above 1 when overdamped)"),
    wheel_damping_ratio: calculated_parameter(None, "damping ratio of the wheel-hop mode (above 1 when overdamped)"),
    start_in_equilibrium: boolean_parameter(false, "start at rest in the static equilibrium for the inputs at the start time (A x + B u = 0) instead of the initial state"),
    x_zs: state("m", "state: sprung-mass displacement zs"),
    x_vs: state("m/s", "state: the sprung-mass velocity vs"),
    x_zu: state("m", "state: unsprung-mass displacement zu"),
    x_vu: state("m/s", "state: vu less the share beta u of the inputs its dampers feed through (vu itself when they are zero)"),
    der_x_zs: derivative(vr::x_zs, "m/s", "time derivative of x_zs").named("der(x_zs)"),
    der_x_vs: derivative(vr::x_vs, "m/s2", "time derivative of x_vs").named("der(x_vs)"),
    der_x_zu: derivative(vr::x_zu, "m/s", "time derivative of x_zu").named("der(x_zu)"),
    der_x_vu: derivative(vr::x_vu, "m/s2", "time derivative of x_vu").named("der(x_vu)"),
    tire_lift_off: boolean_parameter(false, "the tire can push but not pull: the wheel leaves the road when the tire's total force, the static load (Ms + Mu) g plus tire_force, would pull, and lands when it comes back down"),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g: the static loads (Ms + Mu) g on the tire and Ms g on the spring"),
    two_rate_damper: boolean_parameter(false, "the damper has rate Bs in compression and Bs_rebound in rebound (extension)"),
    Bs_rebound: parameter(3000.0, "N.s/m", "damping coefficient in rebound, with two_rate_damper"),
    end_stops: boolean_parameter(false, "elastic bump and rebound stops beyond the clearances"),
    bump_clearance: parameter(0.05, "m", "compression Z_u - Z_s from static equilibrium to the bump stop, with end_stops"),
    rebound_clearance: parameter(0.05, "m", "extension Z_s - Z_u from static equilibrium to the rebound stop, with end_stops"),
    K_stop: parameter(200000.0, "N/m", "stiffness of each stop, with end_stops"),
    B_stop: parameter(500.0, "N.s/m", "damping of each stop while it is engaged, with end_stops"),
    F_strut: parameter(0.0, "N", "dry (Coulomb) friction in the strut between body and wheel (seals, bushings); 0 for none"),
    F_body: parameter(0.0, "N", "dry friction of the body against the fixed frame (seed 2's rig bearings); 0 for none"),
    F_wheel: parameter(0.0, "N", "dry friction of the wheel against the fixed frame; 0 for none"),
    contact: flag_output("1 while the tire touches the road, 0 while the wheel flies (always 1 without tire_lift_off)"),
    tire_force_total: output("N", "total tire force on the road, the static load (Ms + Mu) g plus tire_force; with tire_lift_off never below zero") <- [zr],
}

static UNITS: [UnitDef; 9] = [
    units::KILOGRAM,
    units::METRE,
    units::METRE_PER_SECOND,
    units::METRE_PER_SECOND_SQUARED,
    units::NEWTON,
    units::NEWTON_PER_METRE,
    units::NEWTON_SECOND_PER_METRE,
    units::SECOND,
    units::HERTZ,
];

pub static SPEC: ModelSpec = ModelSpec {
    model_name: "QuarterCar",
    model_identifier: "QuarterCar",
    description: "2-DOF quarter-car suspension (sprung mass Ms, unsprung mass Mu, \
                  spring Ks, damper Bs, tire Kt) with exact steps",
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

/// The realisation of a (validated) parameter set, starting from the physical state
/// (zs0, vs0, zu0, vu0) = `start` under the inputs in `values`.
pub fn realise(p: &Parameters, start: [f64; 4], values: &[f64]) -> Result<Realisation, ModelError> {
    let ports = Ports::of(&SPEC);
    let mut mechanism = Mechanism::new(
        &[("zs", "vs", p.ms), ("zu", "vu", p.mu)],
        ports.inputs.len(),
    );
    let (body, wheel) = (Coordinate::dof(BODY), Coordinate::dof(WHEEL));
    let corner = p.corner();
    let placement = Placement {
        wheel: WHEEL,
        mount: body.clone(),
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
        },
    };
    corner.attach(&mut mechanism, &ports, &placement)?;
    let mut out = MechanicalOutputs::new(&mechanism, ports)?;
    out.define(vr::zs, &[Term::Position(&body, 1.0)])?;
    out.define(vr::vs, &[Term::Velocity(&body, 1.0)])?;
    out.define(vr::acc_s, &[Term::Acceleration(&body, 1.0)])?;
    corner.define_outputs(&mut out, &placement)?;
    let load = (p.ms + p.mu) * values[vr::gravity];
    out.define(vr::contact, &[Term::Constant(1.0)])?;
    out.define(
        vr::tire_force_total,
        &tire_force_terms(p, &wheel, Some(load)),
    )?;
    let motions = vec![
        Motion {
            name: "body",
            coordinate: body,
        },
        Motion {
            name: "wheel",
            coordinate: wheel,
        },
    ];
    let [zs0, vs0, zu0, vu0] = start;
    out.finish(&[zs0, zu0], &[vs0, vu0], values, motions)
}

/// The dynamic tire force Kt (zr - zu) + Bt (zr' - zu'), plus the static load if given.
fn tire_force_terms<'a>(p: &Parameters, wheel: &'a Coordinate, load: Option<f64>) -> Vec<Term<'a>> {
    let mut terms = vec![
        Term::Input(vr::zr, p.kt),
        Term::Position(wheel, -p.kt),
        Term::InputRate(vr::zr, p.bt),
        Term::Velocity(wheel, -p.bt),
    ];
    terms.extend(load.map(Term::Constant));
    terms
}

/// The switched effects, read from the parameters and checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Effects {
    pub lift_off: bool,
    pub gravity: f64,
    pub rebound_rate: Option<f64>,
    /// (bump clearance, rebound clearance, stiffness, damping).
    pub stops: Option<(f64, f64, f64, f64)>,
    pub strut_friction: f64,
    pub body_friction: f64,
    pub wheel_friction: f64,
}

impl Effects {
    pub fn read(values: &[f64]) -> Result<Self, ModelError> {
        let flag = |vr: usize| values[vr] != 0.0;
        let effects = Effects {
            lift_off: flag(vr::tire_lift_off),
            gravity: values[vr::gravity],
            rebound_rate: flag(vr::two_rate_damper).then_some(values[vr::Bs_rebound]),
            stops: flag(vr::end_stops).then_some((
                values[vr::bump_clearance],
                values[vr::rebound_clearance],
                values[vr::K_stop],
                values[vr::B_stop],
            )),
            strut_friction: values[vr::F_strut],
            body_friction: values[vr::F_body],
            wheel_friction: values[vr::F_wheel],
        };
        require(
            "gravity",
            effects.gravity,
            effects.gravity >= 0.0,
            "g must be >= 0 m/s2",
        )?;
        if let Some(rate) = effects.rebound_rate {
            require(
                "Bs_rebound",
                rate,
                rate >= 0.0,
                "the rebound damping must be >= 0 N.s/m",
            )?;
        }
        if let Some((bump, rebound, k, c)) = effects.stops {
            require(
                "bump_clearance",
                bump,
                bump > 0.0,
                "the clearance must be > 0 m",
            )?;
            require(
                "rebound_clearance",
                rebound,
                rebound > 0.0,
                "the clearance must be > 0 m",
            )?;
            require("K_stop", k, k > 0.0, "the stop stiffness must be > 0 N/m")?;
            require("B_stop", c, c >= 0.0, "the stop damping must be >= 0 N.s/m")?;
        }
        for (name, f) in [
            ("F_strut", effects.strut_friction),
            ("F_body", effects.body_friction),
            ("F_wheel", effects.wheel_friction),
        ] {
            require(name, f, f >= 0.0, "a friction force must be >= 0 N")?;
        }
        Ok(effects)
    }

    /// Whether any effect is on: otherwise the plant is the linear one, bit for bit.
    pub fn any(&self) -> bool {
        self.lift_off
            || self.rebound_rate.is_some()
            || self.stops.is_some()
            || self.strut_friction > 0.0
            || self.body_friction > 0.0
            || self.wheel_friction > 0.0
    }
}

/// The quarter car with its effects as switched elements: the base mechanism has the
/// constant input after zr and Fa.
pub fn realise_switched(p: &Parameters, effects: &Effects) -> Result<SwitchedPlant, ModelError> {
    let (body, wheel) = (Coordinate::dof(BODY), Coordinate::dof(WHEEL));
    let travel = body.minus(&wheel);
    let compression = wheel.minus(&body);
    let (zr, fa) = (0, 1);
    let mut base = Mechanism::new(&[("zs", "vs", p.ms), ("zu", "vu", p.mu)], 3);
    base.spring(&travel, p.ks);
    base.force(&travel, fa);
    let mut elements = Vec::new();
    let index = |element: Element, elements: &mut Vec<Element>| {
        elements.push(element);
        elements.len() - 1
    };
    let contact = if effects.lift_off {
        Some(index(
            Element::Contact {
                wheel: wheel.clone(),
                road: zr,
                k: p.kt,
                c: p.bt,
                load: (p.ms + p.mu) * effects.gravity,
            },
            &mut elements,
        ))
    } else {
        base.spring_to_input(&wheel, zr, p.kt);
        base.damper_to_input(&wheel, zr, p.bt);
        None
    };
    let damper = match effects.rebound_rate {
        Some(rebound_rate) => Some(index(
            Element::TwoRateDamper {
                compression: compression.clone(),
                compression_rate: p.bs,
                rebound_rate,
            },
            &mut elements,
        )),
        None => {
            base.damper(&travel, p.bs);
            None
        }
    };
    let stops = effects.stops.map(|(bump, rebound, k, c)| {
        index(
            Element::Stops {
                compression: compression.clone(),
                bump,
                rebound,
                k,
                c,
            },
            &mut elements,
        )
    });
    let mut friction = Vec::new();
    for (sliding, force) in [
        (&compression, effects.strut_friction),
        (&body, effects.body_friction),
        (&wheel, effects.wheel_friction),
    ] {
        if force > 0.0 {
            friction.push(index(
                Element::Friction {
                    sliding: sliding.clone(),
                    force,
                },
                &mut elements,
            ));
        }
    }
    // Outputs: the suspension force on the body is the spring's and every element
    // between the masses; the tire's force is the contact's when it can lift off.
    let ports = Ports::of(&SPEC);
    let mut out = MechanicalOutputs::recording(&base, ports)?;
    use Term::*;
    out.define(vr::zs, &[Position(&body, 1.0)])?;
    out.define(vr::vs, &[Velocity(&body, 1.0)])?;
    out.define(vr::acc_s, &[Acceleration(&body, 1.0)])?;
    out.define(vr::zu, &[Position(&wheel, 1.0)])?;
    out.define(vr::vu, &[Velocity(&wheel, 1.0)])?;
    out.define(vr::acc_u, &[Acceleration(&wheel, 1.0)])?;
    out.define(vr::susp_defl, &[Position(&travel, 1.0)])?;
    out.define(vr::tire_defl, &[Position(&wheel, 1.0), Input(vr::zr, -1.0)])?;
    let mut suspension = vec![Position(&compression, p.ks)];
    match damper {
        Some(e) => suspension.push(ElementForce(e, 1.0)),
        None => suspension.push(Velocity(&compression, p.bs)),
    }
    suspension.extend(stops.map(|e| ElementForce(e, 1.0)));
    if effects.strut_friction > 0.0 {
        suspension.push(ElementForce(friction[0], 1.0));
    }
    out.define(vr::susp_force, &suspension)?;
    let load = (p.ms + p.mu) * effects.gravity;
    match contact {
        Some(e) => {
            out.define(vr::tire_force, &[ElementForce(e, 1.0)])?;
            out.define(
                vr::tire_force_total,
                &[ElementForce(e, 1.0), Constant(load)],
            )?;
            out.define(vr::contact, &[InState(e, GROUND, 1.0)])?;
        }
        None => {
            out.define(vr::tire_force, &tire_force_terms(p, &wheel, None))?;
            out.define(
                vr::tire_force_total,
                &tire_force_terms(p, &wheel, Some(load)),
            )?;
            out.define(vr::contact, &[Constant(1.0)])?;
        }
    }
    SwitchedPlant::new(base, elements, out.definitions().to_vec())
}

static MODAL: [ModalParameter; 2] = [
    ModalParameter {
        motion: "body",
        frequency: vr::body_freq_hz,
        damping_ratio: vr::body_damping_ratio,
    },
    ModalParameter {
        motion: "wheel",
        frequency: vr::wheel_freq_hz,
        damping_ratio: vr::wheel_damping_ratio,
    },
];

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
        let effects = Effects::read(values)?;
        let mut realisation = realise(&p, start, values)?;
        if effects.any() {
            realisation.switched = Some(realise_switched(&p, &effects)?);
        }
        Ok(realisation)
    }

    fn modal_parameters() -> &'static [ModalParameter] {
        &MODAL
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;

    #[test]
    fn defaults_in_table_match_parameters_default() {
        assert_eq!(parameters(&SPEC.start_values()), Parameters::default());
    }

    #[test]
    fn static_equilibrium_stays_at_rest_and_step_settles_to_road() {
        let mut model = crate::model::lti::Linear::<QuarterCar>::default();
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
        let effects = Effects {
            lift_off: true,
            gravity: 9.81,
            rebound_rate: Some(3000.0),
            stops: Some((0.03, 0.03, 2e5, 500.0)),
            strut_friction: 40.0,
            body_friction: 0.0,
            wheel_friction: 0.0,
        };
        let p = Parameters::default();
        let mut most = 0;
        let mut switches = 0;
        for seed in 1..=20u64 {
            let mut plant = realise_switched(&p, &effects).expect("plant");
            let mut x = vec![0.0; 4];
            let mut state = seed.wrapping_mul(0x9e37_79b9_7f4a_7c15);
            let mut random = || {
                state ^= state << 13;
                state ^= state >> 7;
                state ^= state << 17;
                (state >> 11) as f64 / (1u64 << 53) as f64
            };
            let u0 = [0.0, 0.0, 1.0];
            let mut mode = plant
                .piecewise
                .consistent_mode(&x, &u0, &[0.0; 3])
                .expect("mode");
            for _ in 0..1000 {
                let zr = 0.12 * (random() - 0.5);
                let slope = 5.0 * (random() - 0.5);
                let u = [zr, 0.0, 1.0];
                let report = step(
                    &mut plant.piecewise,
                    &mut mode,
                    &mut x,
                    &u,
                    &[slope, 0.0, 0.0],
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
        let mut plant = realise_switched(&p, &effects).expect("plant");
        let mut x = vec![0.0; 4];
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
                &[zr, 0.0, 1.0],
                &[0.0; 3],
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
