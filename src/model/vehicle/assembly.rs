//! A vehicle put together from its degrees of freedom, corners and extra springs, so
//! that every vehicle model realises the same way: the linear plant and, with an
//! effect on, the switched plant.
//! Owns the order in which parts enter the mechanism (corners, then the extra springs),
//! which keeps a model with every effect off bit-identical to its linear build.

#![forbid(unsafe_code)]

use super::effects::{push, CornerEffects};
use super::{Corner, Placement};
use crate::model::lti::switched::SwitchedPlant;
use crate::model::lti::{MechanicalOutputs, Ports, Realisation};
use crate::model::mechanical::modes::Motion;
use crate::model::mechanical::{Coordinate, Mechanism, Weighted};
use crate::model::piecewise::Element;
use crate::model::{ModelError, ModelSpec};

/// Defines the outputs that are not a corner's (the body's).
pub type BodyOutputsFn<'a> = &'a dyn Fn(&mut MechanicalOutputs) -> Result<(), ModelError>;

/// A vehicle's parts, checked.
pub struct Vehicle<'a> {
    pub spec: &'static ModelSpec,
    /// (displacement name, velocity name, mass or inertia), the body's first.
    pub dofs: Vec<(&'static str, &'static str, f64)>,
    /// The degrees of freedom that are rotations (gravity does not act on them).
    pub rotations: &'a [usize],
    pub corners: Vec<(Corner, Placement, CornerEffects)>,
    /// Springs that belong to no corner (the anti-roll bars).
    pub springs: Vec<(Coordinate, f64)>,
    /// Dry friction of a coordinate against the fixed frame (a rig's body bearings).
    pub frame_friction: Vec<(Coordinate, f64)>,
    /// Weightings appended after the degrees of freedom (the comfort weighting).
    pub weighted: Vec<Weighted>,
    pub body_outputs: BodyOutputsFn<'a>,
}

impl Vehicle<'_> {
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
        for (coordinate, k) in &self.springs {
            mechanism.spring(coordinate, *k);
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
        &self,
        q0: &[f64],
        v0: &[f64],
        values: &[f64],
        motions: Vec<Motion>,
    ) -> Result<Realisation, ModelError> {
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
        Ok(realisation)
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
        for (coordinate, k) in &self.springs {
            base.spring(coordinate, *k);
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
