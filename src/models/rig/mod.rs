//! Rig: paper 2's teaching rig as it was built. Three plates slide on bearings in a
//! frame: plate 1 (the road) sits on a double-acting pneumatic cylinder that pushes it
//! up, plate 2 is Mu (wheel and tire) on the stiff spring Kt, plate 3 is Ms (the body)
//! on the coil spring Ks and the gas spring (K_gas, with its damping Bs). The valve's
//! square wave fills one side of the cylinder and vents the other, each through a
//! first-order pneumatic lag; the two flow-control valves meter the exhaust, so they
//! damp the piston, each in its own direction. Gravity acts on every plate: the stack
//! rests on the retracted cylinder (plate 1's seat) and lifts off only when the
//! cylinder's force passes its weight, so a heavier stack rises less. Owns the variable
//! table and the mechanism; the assumed values and why are in documentation.md.

use super::ModelEntry;
use crate::fmu::{ModelError, ModelSpec};
use crate::plant::linear::switched::SwitchedPlant;
use crate::plant::linear::{LinearPlant, MechanicalOutputs, Ports, Realisation, Term};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::{Coordinate, Lag, Mechanism};
use crate::plant::piecewise::{Element, Travel, GROUND};
use crate::vehicle::require;

crate::variable_table! {
    Ms: parameter(4.29, "kg", "plate 3, the body M_s (paper 2: 4.29, 4.59 or 4.79 kg)").tunable(),
    Mu: parameter(1.48, "kg", "plate 2, the wheel and tire M_us (paper 2: 1.48 kg)").tunable(),
    M_plate: parameter(1.0, "kg", "plate 1, the road, with the piston and rod (assumed)").tunable(),
    Ks: parameter(600.0, "N/m", "coil spring K_s between plates 2 and 3 (assumed)").tunable(),
    K_gas: parameter(200.0, "N/m", "rate of the gas spring beside K_s (assumed)").tunable(),
    Bs: parameter(12.0, "N.s/m", "damping B_s of the gas spring (assumed)").tunable(),
    Kt: parameter(4000.0, "N/m", "the stiffer spring K_t between plates 1 and 2, the tire (assumed; paper 2: stiffer than K_s)").tunable(),
    bore: parameter(0.02, "m", "piston diameter of the cylinder (assumed: 20 mm, 126 N at 0.4 MPa)").tunable(),
    rod: parameter(0.008, "m", "piston rod diameter: the return stroke pushes on the annulus between it and the bore (assumed)").tunable(),
    supply_pressure: parameter(400000.0, "Pa", "pressure behind the open valve (paper 2: 0.4 MPa)").tunable(),
    pneumatic_lag: parameter(0.1, "s", "time constant of the cylinder's pressure after the valve switches (assumed)").tunable(),
    B_up: parameter(3000.0, "N.s/m", "damping of the piston rising, by the flow-control valve on the rod side's exhaust (assumed)").tunable(),
    B_down: parameter(3000.0, "N.s/m", "damping of the piston returning, by the flow-control valve on the piston side's exhaust (assumed)").tunable(),
    F_plate: parameter(1.0, "N", "dry friction of plate 1's bearings against the frame (assumed)").tunable(),
    F_wheel: parameter(0.5, "N", "dry friction of plate 2's bearings against the frame (assumed)").tunable(),
    F_body: parameter(0.5, "N", "dry friction of plate 3's bearings against the frame (assumed)").tunable(),
    gravity: parameter(9.81, "m/s2", "gravitational acceleration g on every plate").tunable(),
    K_seat: parameter(1000000.0, "N/m", "stiffness of the cylinder's end cushion that plate 1 rests on (assumed)").tunable(),
    B_seat: parameter(2000.0, "N.s/m", "damping of that cushion (assumed)").tunable(),
    stroke: parameter(0.05, "m", "cylinder stroke: plate 1 stops this far above its seat, on a cushion like the seat's (assumed)").tunable(),
    valve: input(0.0, "", "the 5/2 valve: 1 feeds the piston's side and vents the rod's (plate 1 goes up), 0 the other way round").without_unit(),
    z_plate: output("m", "IR sensor of plate 1 (the road): its displacement from the start"),
    z_wheel: output("m", "IR sensor of plate 2 (Mu): its displacement from the start"),
    z_body: output("m", "IR sensor of plate 3 (Ms): its displacement from the start"),
    v_body: output("m/s", "velocity of plate 3"),
    acc_body: output("m/s2", "acceleration of plate 3"),
    susp_defl: output("m", "suspension deflection z_body - z_wheel"),
    tire_defl: output("m", "tire deflection z_wheel - z_plate"),
    pressure: output("Pa", "pressure on the piston's side of the cylinder (it lifts plate 1)"),
    pressure_rod: output("Pa", "pressure on the rod's side (it pulls plate 1 down; supply_pressure at rest, the valve closed)"),
    cylinder_force: output("N", "the cylinder's force on plate 1: pressure times the piston's area less pressure_rod times the annulus"),
    seated: flag_output("1 while plate 1 rests on the retracted cylinder, 0 while the stack is lifted"),
    state_rows!(
        x_zs, der_x_zs, "m", "m/s", "state: plate 3's displacement";
        x_vs, der_x_vs, "m/s", "m/s2", "state: plate 3's velocity";
        x_zu, der_x_zu, "m", "m/s", "state: plate 2's displacement";
        x_vu, der_x_vu, "m/s", "m/s2", "state: plate 2's velocity";
        x_zp, der_x_zp, "m", "m/s", "state: plate 1's displacement";
        x_vp, der_x_vp, "m/s", "m/s2", "state: plate 1's velocity";
        x_p, der_x_p, "Pa", "Pa/s", "state: the pressure on the piston's side";
        x_p_rod, der_x_p_rod, "Pa", "Pa/s", "state: the pressure on the rod's side less supply_pressure";
    ),
}

crate::model_spec! {
    "Rig",
    "paper 2's rig as built: three plates on bearings, plate 1 pushed up by a pneumatic \
                  cylinder through its lag, gravity, a gas spring and dry friction, with exact steps",
    summary: "paper 2's rig as built: a pneumatic cylinder's force under three plates with gravity, a gas spring and bearing friction",
    stop_time: 4.0,
    model_exchange: false,
}

pub static ENTRY: ModelEntry = ModelEntry::linear::<Rig>(&SPEC);

/// The rig as a switched linear plant.
pub struct Rig;

/// The degrees of freedom, body first.
const BODY: usize = 0;
const WHEEL: usize = 1;
const PLATE: usize = 2;

/// The switched elements, in this order.
const SEAT: usize = 0;

/// The parameters, checked: each refusal names its parameter.
struct Parameters {
    masses: [f64; 3],
    suspension: f64,
    bs: f64,
    kt: f64,
    area: f64,
    /// The annulus the rod side pushes on.
    annulus: f64,
    supply: f64,
    lag: f64,
    /// The flow-control damping rising and returning.
    flow: (f64, f64),
    friction: [f64; 3],
    gravity: f64,
    seat: (f64, f64),
    stroke: f64,
}

impl Parameters {
    fn read(values: &[f64]) -> Result<Self, ModelError> {
        let check = |vr: usize, ok: fn(f64) -> bool, rule: &str| {
            let v = values[vr];
            require(SPEC.variables[vr].name, v, ok(v), rule).map(|_| v)
        };
        let positive: fn(f64) -> bool = |v| v > 0.0;
        let non_negative: fn(f64) -> bool = |v| v >= 0.0;
        let mass = "a mass must be > 0 kg";
        let spring = "a spring rate must be > 0 N/m";
        let damping = "a damping must be >= 0 N.s/m";
        let friction = "a friction force must be >= 0 N";
        let bore = check(vr::bore, positive, "the bore must be > 0 m")?;
        let rod = values[vr::rod];
        require(
            "rod",
            rod,
            (0.0..bore).contains(&rod),
            "the rod must be >= 0 m and thinner than the bore",
        )?;
        Ok(Parameters {
            masses: [
                check(vr::Ms, positive, mass)?,
                check(vr::Mu, positive, mass)?,
                check(vr::M_plate, positive, mass)?,
            ],
            suspension: check(vr::Ks, positive, spring)?
                + check(
                    vr::K_gas,
                    non_negative,
                    "the gas spring's rate must be >= 0 N/m",
                )?,
            bs: check(vr::Bs, non_negative, damping)?,
            kt: check(vr::Kt, positive, spring)?,
            area: std::f64::consts::PI * bore * bore / 4.0,
            annulus: std::f64::consts::PI * (bore * bore - rod * rod) / 4.0,
            supply: check(
                vr::supply_pressure,
                non_negative,
                "the supply pressure must be >= 0 Pa",
            )?,
            lag: check(
                vr::pneumatic_lag,
                positive,
                "the pneumatic lag must be > 0 s",
            )?,
            flow: (
                check(vr::B_up, non_negative, damping)?,
                check(vr::B_down, non_negative, damping)?,
            ),
            friction: [
                check(vr::F_body, non_negative, friction)?,
                check(vr::F_wheel, non_negative, friction)?,
                check(vr::F_plate, non_negative, friction)?,
            ],
            gravity: check(vr::gravity, non_negative, "g must be >= 0 m/s2")?,
            seat: (
                check(vr::K_seat, positive, spring)?,
                check(vr::B_seat, non_negative, damping)?,
            ),
            stroke: check(vr::stroke, positive, "the stroke must be > 0 m")?,
        })
    }

    /// The weight the seat carries at rest: the whole stack.
    fn stack_weight(&self) -> f64 {
        self.masses.iter().sum::<f64>() * self.gravity
    }

    /// The rod side's pull at rest, the valve closed.
    fn rest_pull(&self) -> f64 {
        self.annulus * self.supply
    }
}

/// The plates' coordinates.
fn plate(dof: usize) -> Coordinate {
    Coordinate::dof(dof)
}

/// The mechanism without the seat, the stroke's stops, the flow control and the
/// friction: the springs, the gas spring's damping, the cylinder. `inputs` counts the
/// switched plant's constant input.
fn mechanism(p: &Parameters, inputs: usize) -> Result<Mechanism, ModelError> {
    let dofs = [
        ("zs", "vs", p.masses[BODY]),
        ("zu", "vu", p.masses[WHEEL]),
        ("zp", "vp", p.masses[PLATE]),
    ];
    let mut m = Mechanism::new(&dofs, inputs);
    let suspension = plate(BODY).minus(&plate(WHEEL));
    m.spring(&suspension, p.suspension);
    m.damper(&suspension, p.bs);
    m.spring(&plate(WHEEL).minus(&plate(PLATE)), p.kt);
    let valve = Ports::of(&SPEC).input(vr::valve)?;
    m.lag(Lag {
        name: "p",
        input: valve,
        gain: p.supply,
        time_constant: p.lag,
        coordinate: plate(PLATE),
        force_per_unit: p.area,
    });
    // The rod side, from its rest at supply_pressure: it vents as the valve opens.
    m.lag(Lag {
        name: "p_rod - supply_pressure",
        input: valve,
        gain: -p.supply,
        time_constant: p.lag,
        coordinate: plate(PLATE),
        force_per_unit: -p.annulus,
    });
    Ok(m)
}

/// The outputs, in any mode: the seat's state is element [`SEAT`]'s.
fn define_outputs(out: &mut MechanicalOutputs, p: &Parameters) -> Result<(), ModelError> {
    use crate::plant::linear::TermOf::*;
    let (body, wheel, plate1) = (plate(BODY), plate(WHEEL), plate(PLATE));
    out.define(vr::z_plate, &[Position(&plate1, 1.0)])?;
    out.define(vr::z_wheel, &[Position(&wheel, 1.0)])?;
    out.define(vr::z_body, &[Position(&body, 1.0)])?;
    out.define(vr::v_body, &[Velocity(&body, 1.0)])?;
    out.define(vr::acc_body, &[Acceleration(&body, 1.0)])?;
    let terms: [Term; 2] = [Position(&body, 1.0), Position(&wheel, -1.0)];
    out.define(vr::susp_defl, &terms)?;
    out.define(
        vr::tire_defl,
        &[Position(&wheel, 1.0), Position(&plate1, -1.0)],
    )?;
    out.define(vr::pressure, &[Lagged(0, 1.0)])?;
    out.define(vr::pressure_rod, &[Lagged(1, 1.0), Constant(p.supply)])?;
    let force = [
        Lagged(0, p.area),
        Lagged(1, -p.annulus),
        Constant(-p.rest_pull()),
    ];
    out.define(vr::cylinder_force, &force)?;
    out.define(vr::seated, &[InState(SEAT, GROUND, 1.0)])
}

impl LinearPlant for Rig {
    fn spec() -> &'static ModelSpec {
        &SPEC
    }

    fn realise(values: &[f64]) -> Result<Realisation, ModelError> {
        let p = Parameters::read(values)?;
        let ports = Ports::of(&SPEC);
        // The linear plant: plate 1 on its seat, free of its stops, the flow control at
        // its rising rate, no friction.
        let mut linear = mechanism(&p, ports.inputs.len())?;
        linear.spring(&plate(PLATE), p.seat.0);
        linear.damper(&plate(PLATE), p.seat.1 + p.flow.0);
        let mut out = MechanicalOutputs::new(&linear, ports.clone())?;
        define_outputs(&mut out, &p)?;
        let motions = ["body", "wheel", "plate"]
            .iter()
            .enumerate()
            .map(|(dof, name)| Motion {
                name,
                coordinate: plate(dof),
            })
            .collect();
        let mut realisation = out.finish(&[], &[], values, motions)?;
        // The rig itself: the seat holds the stack up but never pulls it down, the
        // stroke ends in a cushion, each plate's bearings rub on the frame.
        let mut base = mechanism(&p, ports.inputs.len() + 1)?;
        let mut elements = vec![Element::Contact {
            wheel: plate(PLATE),
            road: None,
            k: p.seat.0,
            c: p.seat.1,
            load: p.stack_weight() + p.rest_pull(),
        }];
        // Below the seat the cushion already pushes, so the rebound stop is out of reach.
        elements.push(Element::Stops {
            compression: Travel::within(plate(PLATE)),
            bump: p.stroke,
            rebound: 1.0,
            k: p.seat.0,
            c: p.seat.1,
        });
        let (up, down) = p.flow;
        if up == down {
            base.damper(&plate(PLATE), up);
        } else {
            elements.push(Element::TwoRateDamper {
                compression: Travel::within(plate(PLATE)),
                compression_rate: up,
                rebound_rate: down,
            });
        }
        for (dof, force) in p.friction.iter().enumerate() {
            if *force > 0.0 {
                elements.push(Element::Friction {
                    sliding: plate(dof),
                    force: *force,
                });
            }
        }
        let mut recorded = MechanicalOutputs::recording(&base, ports)?;
        define_outputs(&mut recorded, &p)?;
        realisation.switched = Some(SwitchedPlant::new(
            base,
            elements,
            recorded.definitions().to_vec(),
        )?);
        Ok(realisation)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmu::Model;

    /// Run from rest with the valve open from t = 0; each step's (z_plate, seated).
    fn open_valve(values: &mut [f64], steps: usize) -> Vec<(f64, f64)> {
        let mut model = crate::plant::linear::Linear::<Rig>::default();
        let slopes = vec![0.0; values.len()];
        model.initialize(values, 0.0).expect("physical");
        values[vr::valve] = 1.0;
        (0..steps)
            .map(|k| {
                model
                    .do_step(values, &slopes, k as f64 * 1e-3, 1e-3)
                    .expect("step");
                model.update_outputs(values, &slopes);
                (values[vr::z_plate], values[vr::seated])
            })
            .collect()
    }

    #[test]
    fn every_parameter_is_checked_by_name() {
        for (vr, bad) in [
            (vr::Ms, 0.0),
            (vr::Mu, -1.0),
            (vr::M_plate, f64::NAN),
            (vr::Ks, 0.0),
            (vr::K_gas, -1.0),
            (vr::Bs, -1.0),
            (vr::Kt, 0.0),
            (vr::bore, 0.0),
            (vr::rod, 0.02),
            (vr::rod, -0.001),
            (vr::supply_pressure, -1.0),
            (vr::pneumatic_lag, 0.0),
            (vr::B_up, -1.0),
            (vr::B_down, f64::NAN),
            (vr::F_plate, -1.0),
            (vr::F_wheel, -1.0),
            (vr::F_body, f64::INFINITY),
            (vr::gravity, -9.81),
            (vr::K_seat, 0.0),
            (vr::B_seat, -1.0),
            (vr::stroke, 0.0),
        ] {
            let mut values = SPEC.start_values();
            values[vr] = bad;
            let Err(error) = Rig::realise(&values) else {
                panic!("{} = {bad} accepted", SPEC.variables[vr].name)
            };
            assert_eq!(error.variable, Some(SPEC.variables[vr].name), "{error}");
        }
    }

    #[test]
    fn with_the_valve_closed_the_rig_stays_at_rest() {
        let mut values = SPEC.start_values();
        let mut model = crate::plant::linear::Linear::<Rig>::default();
        let slopes = vec![0.0; values.len()];
        model.initialize(&mut values, 0.0).expect("physical");
        for k in 0..500 {
            model
                .do_step(&values, &slopes, k as f64 * 1e-3, 1e-3)
                .expect("step");
        }
        model.update_outputs(&mut values, &slopes);
        assert!(values[vr::z_plate..=vr::pressure].iter().all(|v| *v == 0.0));
        // The closed valve holds the rod side at the supply pressure: plate 1 pulled down.
        let p = Parameters::read(&values).expect("physical");
        assert_eq!(values[vr::pressure_rod], p.supply);
        assert_eq!(values[vr::cylinder_force], -p.annulus * p.supply);
        assert_eq!(values[vr::seated], 1.0);
    }

    /// The stack leaves its seat once the cylinder's force passes its weight: about
    /// when the piston's side has filled and the rod's side vented enough,
    /// A ps (1 - e) - annulus ps e = W with e = exp(-t / lag); a heavier stack later
    /// and lower.
    #[test]
    fn the_stack_lifts_when_the_cylinder_outweighs_it_and_a_heavier_one_rises_less() {
        let lift = |ms: f64| {
            let mut values = SPEC.start_values();
            values[vr::Ms] = ms;
            for friction in [vr::F_plate, vr::F_wheel, vr::F_body] {
                values[friction] = 0.0;
            }
            let run = open_valve(&mut values, 300);
            let first = run.iter().position(|(_, seated)| *seated == 0.0);
            let p = Parameters::read(&values).expect("physical");
            // A ps (1 - e) - annulus ps e = W, e = exp(-t / lag).
            let vented = (p.area * p.supply - p.stack_weight()) / ((p.area + p.annulus) * p.supply);
            let expected = -p.lag * vented.ln();
            (first.map(|k| (k + 1) as f64 * 1e-3), expected, run[299].0)
        };
        let (light_lift, light_expected, light_height) = lift(4.29);
        let (heavy_lift, heavy_expected, heavy_height) = lift(4.79);
        let (light_lift, heavy_lift) = (light_lift.expect("lifts"), heavy_lift.expect("lifts"));
        // The seat cushion and the plates' inertia delay it by a few steps.
        assert!(
            (light_lift - light_expected).abs() < 5e-3,
            "{light_lift} {light_expected}"
        );
        assert!(
            (heavy_lift - heavy_expected).abs() < 5e-3,
            "{heavy_lift} {heavy_expected}"
        );
        assert!(heavy_lift > light_lift && heavy_height < light_height);
        assert!(light_height > 1e-3, "{light_height}");
    }
}
