//! The FMUs: one folder per model (its variable table, its plant and its pages), and
//! the registry the FMI layer and the tools pick a model from. The roof of the plant
//! layers: a model folder uses the contract ([`crate::fmu`]), the engines
//! ([`crate::plant`]) and the vehicle kit ([`crate::vehicle`]).

#![forbid(unsafe_code)]

use crate::fmu::{guid, Model, ModelSpec};
use crate::plant::linear::{self, Realiser};

/// A model the library can instantiate: its static description and a constructor.
pub struct ModelEntry {
    pub spec: &'static ModelSpec,
    pub create: fn() -> Box<dyn Model>,
    /// For a linear plant: its realisation, which the analyses work on.
    pub realise: Option<Realiser>,
    /// The GUID (FMI 3.0: the instantiation token), computed by the compiler.
    pub guid_bytes: [u8; guid::GUID_LENGTH],
}

impl ModelEntry {
    pub const fn new(spec: &'static ModelSpec, create: fn() -> Box<dyn Model>) -> Self {
        ModelEntry {
            spec,
            create,
            realise: None,
            guid_bytes: guid::interface_guid(spec),
        }
    }

    /// The model's GUID, `{...}`: a hash of its whole interface.
    pub fn guid(&'static self) -> &'static str {
        guid::as_text(&self.guid_bytes)
    }

    /// The entry of a linear plant: the generic glue as its model, and its realisation.
    pub const fn linear<P: linear::LinearPlant>(spec: &'static ModelSpec) -> Self {
        ModelEntry {
            spec,
            create: boxed::<linear::Linear<P>>,
            realise: Some(P::realise),
            guid_bytes: guid::interface_guid(spec),
        }
    }
}

/// The constructor of a model that starts from its `Default`.
pub fn boxed<T: Model + Default + 'static>() -> Box<dyn Model> {
    Box::new(T::default())
}

/// Declares each model's module and lists its entry in [`MODELS`], in this order.
macro_rules! registry {
    ($($model:ident),* $(,)?) => {
        $(pub mod $model;)*

        /// Every model this library serves, in registry order.
        pub static MODELS: &[&ModelEntry] = &[$(&$model::ENTRY),*];
    };
}

// Every model: a new model is its folder and one line here.
registry! {
    quarter_car,
    road,
    half_car,
    full_car,
    corner,
    body,
    vehicle_road,
    controller,
    quarter_car_seat,
    rig,
}

/// The model with this model identifier.
pub fn find(model_identifier: &str) -> Option<&'static ModelEntry> {
    MODELS
        .iter()
        .copied()
        .find(|entry| entry.spec.model_identifier == model_identifier)
}

#[cfg(test)]
mod tests {
    use super::MODELS;

    #[test]
    fn every_unit_a_variable_names_is_in_the_catalogue() {
        for entry in MODELS {
            for v in entry.spec.variables {
                if let Some(unit) = v.unit {
                    assert!(
                        crate::fmu::units::ALL.iter().any(|u| u.name == unit),
                        "{}: {} names the unit {unit:?}, which src/fmu/units.rs does not define",
                        entry.spec.model_identifier,
                        v.name
                    );
                }
            }
        }
    }
}
