//! A suspension corner's switched effects (docs/architecture.md, "Piecewise-linear physics"):
//! tire lift-off, a two-rate damper, elastic end stops, dry friction in the strut and,
//! on a rig, of the wheel against the frame. Owns reading them from a model's table
//! (checked, the refusal naming the parameter) and adding them to a switched plant's
//! base mechanism as [`Element`]s, with the corner's outputs in every mode.

#![forbid(unsafe_code)]

use super::{require, Corner, Mount, Placement};
use crate::fmu::{ModelError, ModelSpec};
use crate::plant::linear::{MechanicalOutputs, Ports, Term};
use crate::plant::mechanical::{Coordinate, Mechanism};
use crate::plant::piecewise::{Element, GROUND};

/// Value references of the switches every model with corners shares.
#[derive(Debug, Clone, Copy)]
pub struct EffectSwitches {
    pub tire_lift_off: usize,
    pub gravity: usize,
    pub two_rate_damper: usize,
    pub end_stops: usize,
}

/// Value references of one corner's effect parameters (an axle's, in the car models).
#[derive(Debug, Clone, Copy)]
pub struct CornerEffectParameters {
    pub bs_rebound: usize,
    pub bump_clearance: usize,
    pub rebound_clearance: usize,
    pub k_stop: usize,
    pub b_stop: usize,
    /// Strut friction: not on a corner cut at its mount.
    pub f_strut: Option<usize>,
    /// Friction of the wheel against the fixed frame: a rig's, so the quarter car only.
    pub f_wheel: Option<usize>,
}

/// Elastic end stops: clearances from the static equilibrium, stiffness, damping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EndStops {
    pub bump: f64,
    pub rebound: f64,
    pub k: f64,
    pub c: f64,
}

/// One corner's effects, checked; all off is the linear corner.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CornerEffects {
    pub lift_off: bool,
    /// Bs_rebound, with the two-rate damper.
    pub rebound_rate: Option<f64>,
    pub stops: Option<EndStops>,
    /// Coulomb friction in the strut [N]; 0 for none.
    pub strut_friction: f64,
    /// Coulomb friction of the wheel against the frame [N]; 0 for none.
    pub wheel_friction: f64,
}

/// The gravitational acceleration, checked.
pub fn read_gravity(
    spec: &ModelSpec,
    values: &[f64],
    switches: &EffectSwitches,
) -> Result<f64, ModelError> {
    let g = values[switches.gravity];
    let name = spec.variables[switches.gravity].name;
    require(name, g, g >= 0.0, "g must be >= 0 m/s2")?;
    Ok(g)
}

/// A friction force at `vr` (`None`: the model has none), checked.
fn friction(spec: &ModelSpec, values: &[f64], vr: Option<usize>) -> Result<f64, ModelError> {
    let Some(vr) = vr else { return Ok(0.0) };
    let f = values[vr];
    require(
        spec.variables[vr].name,
        f,
        f >= 0.0,
        "a friction force must be >= 0 N",
    )?;
    Ok(f)
}

impl CornerEffects {
    /// The effects at these value references; a parameter is checked only when the
    /// switch that uses it is on.
    pub fn read(
        spec: &ModelSpec,
        values: &[f64],
        switches: &EffectSwitches,
        at: &CornerEffectParameters,
    ) -> Result<Self, ModelError> {
        let flag = |vr: usize| values[vr] != 0.0;
        let check = |vr: usize, ok: fn(f64) -> bool, rule: &str| {
            let v = values[vr];
            require(spec.variables[vr].name, v, ok(v), rule).map(|_| v)
        };
        let rebound_rate = if flag(switches.two_rate_damper) {
            Some(check(
                at.bs_rebound,
                |v| v >= 0.0,
                "the rebound damping must be >= 0 N.s/m",
            )?)
        } else {
            None
        };
        let stops = if flag(switches.end_stops) {
            let clearance = "the clearance must be > 0 m";
            Some(EndStops {
                bump: check(at.bump_clearance, |v| v > 0.0, clearance)?,
                rebound: check(at.rebound_clearance, |v| v > 0.0, clearance)?,
                k: check(at.k_stop, |v| v > 0.0, "the stop stiffness must be > 0 N/m")?,
                c: check(
                    at.b_stop,
                    |v| v >= 0.0,
                    "the stop damping must be >= 0 N.s/m",
                )?,
            })
        } else {
            None
        };
        Ok(CornerEffects {
            lift_off: flag(switches.tire_lift_off),
            rebound_rate,
            stops,
            strut_friction: friction(spec, values, at.f_strut)?,
            wheel_friction: friction(spec, values, at.f_wheel)?,
        })
    }

    /// Whether any effect is on: otherwise the corner is the linear one, bit for bit.
    pub fn any(&self) -> bool {
        self.lift_off
            || self.rebound_rate.is_some()
            || self.stops.is_some()
            || self.strut_friction > 0.0
            || self.wheel_friction > 0.0
    }
}

/// Where a corner's switched elements sit among the plant's elements.
#[derive(Debug, Clone, Copy, Default)]
pub struct CornerElements {
    contact: Option<usize>,
    damper: Option<usize>,
    stops: Option<usize>,
    strut_friction: Option<usize>,
}

/// Push an element and return its index.
pub fn push(elements: &mut Vec<Element>, element: Element) -> usize {
    elements.push(element);
    elements.len() - 1
}

impl Corner {
    /// Add the corner to a switched plant's base mechanism (whose last input is the
    /// constant one): the parts whose effect is off as the linear corner has them, the
    /// others as elements.
    pub fn attach_switched(
        &self,
        base: &mut Mechanism,
        elements: &mut Vec<Element>,
        ports: &Ports,
        at: &Placement,
        effects: &CornerEffects,
    ) -> Result<CornerElements, ModelError> {
        let wheel = Coordinate::dof(at.wheel);
        let compression = at.compression(ports)?;
        let road = ports.input(at.road)?;
        compression.spring(base, self.ks);
        base.force(&compression.coordinate.scaled(-1.0), ports.input(at.force)?);
        let mut parts = CornerElements::default();
        if effects.lift_off {
            let contact = Element::Contact {
                wheel: wheel.clone(),
                road: Some(road),
                k: self.kt,
                c: self.bt,
                load: at.static_load,
            };
            parts.contact = Some(push(elements, contact));
        } else {
            base.spring_to_input(&wheel, road, self.kt);
            base.damper_to_input(&wheel, road, self.bt);
        }
        match effects.rebound_rate {
            Some(rebound_rate) => {
                let damper = Element::TwoRateDamper {
                    compression: compression.clone(),
                    compression_rate: self.bs,
                    rebound_rate,
                };
                parts.damper = Some(push(elements, damper));
            }
            None => compression.damper(base, self.bs),
        }
        if let Some(s) = effects.stops {
            let stops = Element::Stops {
                compression: compression.clone(),
                bump: s.bump,
                rebound: s.rebound,
                k: s.k,
                c: s.c,
            };
            parts.stops = Some(push(elements, stops));
        }
        if effects.strut_friction > 0.0 {
            if compression.less.is_some() {
                return Err(ModelError::new(
                    "strut friction needs the mount's acceleration to stick: a corner cut at its mount has none",
                ));
            }
            let friction = Element::Friction {
                sliding: compression.coordinate,
                force: effects.strut_friction,
            };
            parts.strut_friction = Some(push(elements, friction));
        }
        if effects.wheel_friction > 0.0 {
            let friction = Element::Friction {
                sliding: wheel,
                force: effects.wheel_friction,
            };
            push(elements, friction);
        }
        Ok(parts)
    }

    /// Define the corner's outputs with its switched elements `parts`: the suspension
    /// force is the spring's and every element's between body and wheel; the tire's is
    /// the contact's.
    pub fn define_switched_outputs(
        &self,
        out: &mut MechanicalOutputs,
        at: &Placement,
        parts: &CornerElements,
    ) -> Result<(), ModelError> {
        use crate::plant::linear::TermOf::*;
        let load = at.static_load;
        let wheel = Coordinate::dof(at.wheel);
        let compression = match &at.mount {
            Mount::Body(point) => wheel.minus(point),
            Mount::Outside { .. } => wheel.clone(),
        };
        let o = &at.outputs;
        out.define(o.zu, &[Position(&wheel, 1.0)])?;
        out.define(o.vu, &[Velocity(&wheel, 1.0)])?;
        out.define(o.acc_u, &[Acceleration(&wheel, 1.0)])?;
        out.define(
            o.susp_defl,
            &at.compression_terms(&compression, -1.0, false),
        )?;
        out.define(o.tire_defl, &[Position(&wheel, 1.0), Input(at.road, -1.0)])?;
        let mut suspension = at.compression_terms(&compression, self.ks, false);
        match parts.damper {
            Some(e) => suspension.push(ElementForce(e, 1.0)),
            None => suspension.extend(at.compression_terms(&compression, self.bs, true)),
        }
        suspension.extend(parts.stops.map(|e| ElementForce(e, 1.0)));
        suspension.extend(parts.strut_friction.map(|e| ElementForce(e, 1.0)));
        out.define(o.susp_force, &suspension)?;
        if let (Some((velocity, acceleration)), Mount::Body(point)) = (o.mount_motion, &at.mount) {
            out.define(velocity, &[Velocity(point, 1.0)])?;
            out.define(acceleration, &[Acceleration(point, 1.0)])?;
        }
        if let Some(command) = at.damper_command {
            out.define(command.applied, &[Constant(self.bs)])?;
        }
        if let Some(mount_force) = o.mount_force {
            suspension.push(Input(at.force, 1.0));
            out.define(mount_force, &suspension)?;
        }
        match parts.contact {
            Some(e) => {
                out.define(o.tire_force, &[ElementForce(e, 1.0)])?;
                out.define(o.tire_force_total, &[ElementForce(e, 1.0), Constant(load)])?;
                out.define(o.contact, &[InState(e, GROUND, 1.0)])
            }
            None => {
                out.define(o.tire_force, &self.tire_force_terms(at, &wheel, None))?;
                out.define(
                    o.tire_force_total,
                    &self.tire_force_terms(at, &wheel, Some(load)),
                )?;
                out.define(o.contact, &[Constant(1.0)])
            }
        }
    }

    /// The dynamic tire force Kt (Z_r - Z_u) + Bt (Z_r' - Z_u'), plus the static load
    /// if given.
    fn tire_force_terms<'a>(
        &self,
        at: &Placement,
        wheel: &'a Coordinate,
        load: Option<f64>,
    ) -> Vec<Term<'a>> {
        let mut terms = vec![
            Term::Input(at.road, self.kt),
            Term::Position(wheel, -self.kt),
            Term::InputRate(at.road, self.bt),
            Term::Velocity(wheel, -self.bt),
        ];
        terms.extend(load.map(Term::Constant));
        terms
    }
}
