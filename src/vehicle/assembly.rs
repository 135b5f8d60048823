//! A vehicle put together from its degrees of freedom, corners and extra links, so
//! that every vehicle model realises the same way: the linear plant and, with an
//! effect on, the switched plant.
//! Owns the order in which parts enter the mechanism (corners, then the extra links),
//! which keeps a model with every effect off bit-identical to its linear build.

#![forbid(unsafe_code)]

use super::effects::{push, CornerEffects};
use super::semi_active::SemiActive;
use super::{Corner, Placement};
use crate::fmu::{ModelError, ModelSpec};
use crate::plant::linear::switched::SwitchedPlant;
use crate::plant::linear::{MechanicalOutputs, Ports, Realisation};
use crate::plant::mechanical::modes::Motion;
use crate::plant::mechanical::{Coordinate, Mechanism, Weighted};
use crate::plant::piecewise::Element;

/// Defines the outputs that are not a corner's (the body's).
pub type BodyOutputsFn<'a> = &'a dyn Fn(&mut MechanicalOutputs) -> Result<(), ModelError>;

/// A spring and a damper in parallel on a coordinate (a relative motion).
pub struct Link {
    pub coordinate: Coordinate,
    /// Stiffness [N/m, or N.m/rad for a rotation].
    pub stiffness: f64,
    /// Damping [N.s/m, or N.m.s/rad]; 0 for a bare spring.
    pub damping: f64,
}

impl Link {
    /// A bare spring.
    pub fn spring(coordinate: Coordinate, stiffness: f64) -> Self {
        Link {
            coordinate,
            stiffness,
            damping: 0.0,
        }
    }

    fn attach(&self, mechanism: &mut Mechanism) {
        mechanism.spring(&self.coordinate, self.stiffness);
        // A bare spring adds no damper terms, so its plant is the one without them.
        if self.damping != 0.0 {
            mechanism.damper(&self.coordinate, self.damping);
        }
    }
}

/// A vehicle's parts, checked.
pub struct Vehicle<'a> {
    pub spec: &'static ModelSpec,
    /// (displacement name, velocity name, mass or inertia), the body's first.
    pub dofs: Vec<(&'static str, &'static str, f64)>,
    /// The degrees of freedom that are rotations (gravity does not act on them).
    pub rotations: &'a [usize],
    pub corners: Vec<(Corner, Placement, CornerEffects)>,
    /// Springs and dampers that belong to no corner (anti-roll bars, a seat cushion).
    pub links: Vec<Link>,
    /// Dry friction of a coordinate against the fixed frame (a rig's body bearings).
    pub frame_friction: Vec<(Coordinate, f64)>,
    /// Weightings appended after the degrees of freedom (the comfort weighting).
    pub weighted: Vec<Weighted>,
    /// With semi-active dampers: their bounds (each corner's command is in its
    /// placement).
    pub semi_active: Option<SemiActive>,
    pub body_outputs: BodyOutputsFn<'a>,
}

impl<'a> Vehicle<'a> {
    /// A vehicle of these degrees of freedom, without rotations, corners, links,
    /// frame friction or weightings yet.
    pub fn new(
        spec: &'static ModelSpec,
        dofs: Vec<(&'static str, &'static str, f64)>,
        semi_active: Option<SemiActive>,
        body_outputs: BodyOutputsFn<'a>,
    ) -> Self {
        Vehicle {
            spec,
            dofs,
            rotations: &[],
            corners: Vec::new(),
            links: Vec::new(),
            frame_friction: Vec::new(),
            weighted: Vec::new(),
            semi_active,
            body_outputs,
        }
    }

    fn ports(&self) -> Ports {
        Ports::of(self.spec)
    }

    /// The linear mechanism: the corners as linear parts, then the extra springs.
    fn linear_mechanism(&self) -> Result<Mechanism, ModelError> {
        let ports = self.ports();
        let mut mechanism =
            Mechanism::new(&self.dofs, ports.inputs.len()).with_rotations(self.rotations);
        mechanism.weighted = self.weighted.clone();
        for (corner, placement, _) in &self.corners {
            corner.attach(&mut mechanism, &ports, placement)?;
        }
        for link in &self.links {
            link.attach(&mut mechanism);
        }
        Ok(mechanism)
    }

    /// Whether any effect is on.
    pub fn switched(&self) -> bool {
        self.corners.iter().any(|(_, _, e)| e.any())
            || self.frame_friction.iter().any(|(_, f)| *f > 0.0)
    }

    /// The realisation starting at the physical positions `q0` and velocities `v0`
    /// (empty: at rest) under the inputs in `values`; with an effect on, the switched
    /// plant too.
    pub fn realise(
        mut self,
        q0: &[f64],
        v0: &[f64],
        values: &[f64],
        motions: Vec<Motion>,
    ) -> Result<Realisation, ModelError> {
        let scheduling = self.command_dampers(values)?;
        let mechanism = self.linear_mechanism()?;
        let mut out = MechanicalOutputs::new(&mechanism, self.ports())?;
        (self.body_outputs)(&mut out)?;
        for (corner, placement, _) in &self.corners {
            corner.define_outputs(&mut out, placement)?;
        }
        let mut realisation = out.finish(q0, v0, values, motions)?;
        if self.switched() {
            realisation.switched = Some(self.switched_plant()?);
        }
        realisation.scheduling = scheduling;
        realisation.commands = self
            .corners
            .iter()
            .filter_map(|(_, placement, _)| placement.damper_command)
            .map(|c| (c.input, c.applied))
            .collect();
        Ok(realisation)
    }

    /// With semi-active dampers: each commanded corner's Bs becomes its command's
    /// coefficient; the commands are the realisation's scheduling inputs.
    fn command_dampers(&mut self, values: &[f64]) -> Result<Vec<usize>, ModelError> {
        let Some(damper) = self.semi_active else {
            return Ok(Vec::new());
        };
        let mut commands = Vec::new();
        for (corner, placement, effects) in &mut self.corners {
            let Some(command) = placement.damper_command.map(|c| c.input) else {
                continue;
            };
            if effects.rebound_rate.is_some() {
                let name = self.spec.variables[command].name;
                return Err(ModelError::for_variable(
                    name,
                    "a semi-active damper's rate is its command, so two_rate_damper must be off",
                ));
            }
            corner.bs = damper.coefficient(values[command]);
            commands.push(command);
        }
        Ok(commands)
    }

    /// The plant with its effects as switched elements: the base mechanism has the
    /// constant input after the table's.
    fn switched_plant(&self) -> Result<SwitchedPlant, ModelError> {
        let ports = self.ports();
        let mut base =
            Mechanism::new(&self.dofs, ports.inputs.len() + 1).with_rotations(self.rotations);
        base.weighted = self.weighted.clone();
        let mut elements = Vec::new();
        let mut parts = Vec::new();
        for (corner, placement, effects) in &self.corners {
            parts.push(corner.attach_switched(
                &mut base,
                &mut elements,
                &ports,
                placement,
                effects,
            )?);
        }
        for link in &self.links {
            link.attach(&mut base);
        }
        for (sliding, force) in &self.frame_friction {
            if *force > 0.0 {
                let sliding = sliding.clone();
                push(
                    &mut elements,
                    Element::Friction {
                        sliding,
                        force: *force,
                    },
                );
            }
        }
        let mut out = MechanicalOutputs::recording(&base, ports)?;
        (self.body_outputs)(&mut out)?;
        for ((corner, placement, _), part) in self.corners.iter().zip(&parts) {
            corner.define_switched_outputs(&mut out, placement, part)?;
        }
        SwitchedPlant::new(base, elements, out.definitions().to_vec())
    }
}
