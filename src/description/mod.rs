//! Files derived from a model's variable table: modelDescription.xml (FMI 2.0 and 3.0,
//! with the GUID the compiler computed, `model::guid`), the model's page ([`html`]),
//! the manifest of every model ([`manifest`]) and the SSP system descriptions
//! ([`ssd`]).

#![forbid(unsafe_code)]

pub mod fmi3;
pub mod html;
pub mod manifest;
pub mod ssd;
mod xml;
mod xml3;

use crate::fmu::guid;
use crate::fmu::logging::{Category, LOG_ALL};
use crate::fmu::CAPABILITIES;
use crate::fmu::{Causality, Initial, ModelSpec, VarType, Variable};
use crate::plant::linear::structure::structure;
use serde::Serialize;
use std::fmt;

/// The generator named in generationTool.
pub const GENERATION_TOOL: &str = concat!("suspension-fmu ", env!("CARGO_PKG_VERSION"));

/// Why the XML could not be written (a bug: every table serialises).
#[derive(Debug)]
pub struct DescriptionError(String);

impl fmt::Display for DescriptionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "cannot write the XML description: {}", self.0)
    }
}

impl std::error::Error for DescriptionError {}

/// The complete modelDescription.xml of a model.
pub fn model_description(spec: &ModelSpec) -> Result<String, DescriptionError> {
    render(spec, guid(spec)?, GENERATION_TOOL.to_string())
}

/// The interface hash of a model (see [`crate::fmu::guid`]).
pub fn guid(spec: &ModelSpec) -> Result<String, DescriptionError> {
    Ok(guid::as_text(&guid::interface_guid(spec)).to_string())
}

/// A real number as the XML writes it: shortest round-trip form.
pub fn format_real(value: f64) -> String {
    format!("{value:?}")
}

fn render(spec: &ModelSpec, guid: String, tool: String) -> Result<String, DescriptionError> {
    let identity = || xml::Identity {
        model_identifier: spec.model_identifier,
        needs_execution_tool: false,
    };
    let shared = || xml::SharedCapabilities {
        can_be_instantiated_only_once_per_process: CAPABILITIES
            .can_be_instantiated_only_once_per_process,
        can_not_use_memory_management_functions: CAPABILITIES
            .can_not_use_memory_management_functions,
        can_get_and_set_fmu_state: CAPABILITIES.can_get_and_set_fmu_state,
        can_serialize_fmu_state: CAPABILITIES.can_serialize_fmu_state,
        provides_directional_derivative: CAPABILITIES.provides_directional_derivative,
    };
    let document =
        xml::FmiModelDescription {
            fmi_version: "2.0",
            model_name: spec.model_name,
            guid,
            description: spec.description,
            generation_tool: tool,
            variable_naming_convention: "flat",
            number_of_event_indicators: 0,
            model_exchange: spec.model_exchange.then(|| xml::ModelExchange {
                identity: identity(),
                // The running statistics accumulate at completed steps.
                completed_integrator_step_not_needed:
                    crate::plant::linear::statistics::Running::of(spec).is_none(),
                shared: shared(),
            }),
            co_simulation: xml::CoSimulation {
                identity: identity(),
                can_handle_variable_communication_step_size: CAPABILITIES
                    .can_handle_variable_communication_step_size,
                can_interpolate_inputs: CAPABILITIES.can_interpolate_inputs,
                max_output_derivative_order: CAPABILITIES.max_output_derivative_order,
                can_run_asynchronuously: CAPABILITIES.can_run_asynchronuously,
                shared: shared(),
            },
            unit_definitions: unit_definitions(spec),
            log_categories: log_categories(),
            default_experiment: default_experiment(spec),
            model_variables: xml::ModelVariables {
                variables: spec
                    .variables
                    .iter()
                    .enumerate()
                    .map(|(vr, v)| scalar_variable(vr, v))
                    .collect(),
            },
            model_structure: model_structure(spec),
        };
    xml_document(&document)
}

/// An XML document with its declaration, indented by two spaces.
fn xml_document(document: &impl Serialize) -> Result<String, DescriptionError> {
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    let mut serializer = quick_xml::se::Serializer::new(&mut out);
    serializer.indent(' ', 2);
    document
        .serialize(serializer)
        .map_err(|e| DescriptionError(e.to_string()))?;
    out.push('\n');
    Ok(out)
}

fn unit_definitions(spec: &ModelSpec) -> xml::UnitDefinitions {
    xml::UnitDefinitions {
        units: spec
            .units()
            .into_iter()
            .map(|u| xml::Unit {
                name: u.name,
                base_unit: xml::BaseUnit {
                    kg: (u.kg != 0).then_some(u.kg),
                    m: (u.m != 0).then_some(u.m),
                    s: (u.s != 0).then_some(u.s),
                    rad: (u.rad != 0).then_some(u.rad),
                },
            })
            .collect(),
    }
}

fn log_categories() -> xml::LogCategories {
    xml::LogCategories {
        categories: Category::ALL
            .iter()
            .map(|c| xml::Category {
                name: c.name(),
                description: c.description(),
            })
            .chain(std::iter::once(xml::Category {
                name: LOG_ALL,
                description: "every category at once",
            }))
            .collect(),
    }
}

fn default_experiment(spec: &ModelSpec) -> xml::DefaultExperiment {
    xml::DefaultExperiment {
        start_time: format_real(spec.default_experiment.start_time),
        stop_time: format_real(spec.default_experiment.stop_time),
        step_size: format_real(spec.default_experiment.step_size),
    }
}

/// A start value as the XML writes it for the variable's type.
fn start_text(v: &Variable) -> Option<String> {
    v.start.map(|s| match v.var_type {
        VarType::Real => format_real(s),
        VarType::Integer => format!("{}", s as i64),
        VarType::Boolean => (if s != 0.0 { "true" } else { "false" }).to_string(),
    })
}

fn scalar_variable(vr: usize, v: &Variable) -> xml::ScalarVariable {
    let attributes = xml::TypeAttributes {
        unit: v.unit,
        start: start_text(v),
        derivative: v.derivative_of.map(|state| state + 1),
    };
    xml::ScalarVariable {
        declared: declared(vr, v),
        type_element: match v.var_type {
            VarType::Real => xml::TypeElement::Real(attributes),
            VarType::Integer => xml::TypeElement::Integer(attributes),
            VarType::Boolean => xml::TypeElement::Boolean(attributes),
        },
    }
}

/// The attributes that declare variable `vr`, the same in both standards.
fn declared(vr: usize, v: &Variable) -> xml::Declared {
    xml::Declared {
        name: v.name,
        value_reference: vr as u32,
        description: v.description,
        causality: v.causality.xml_name(),
        variability: v.variability.xml_name(),
        initial: v.initial.map(Initial::xml_name),
    }
}

/// Value references as an attribute: sorted, unique, space-separated, each shifted by
/// `offset` (1 for FMI 2.0's 1-based indices, 0 for FMI 3.0's value references).
fn dependency_list(mut references: Vec<usize>, offset: usize) -> Option<String> {
    references.sort_unstable();
    references.dedup();
    Some(
        references
            .iter()
            .map(|i| (i + offset).to_string())
            .collect::<Vec<_>>()
            .join(" "),
    )
}

/// The model structure by value reference, for both standards' XML: each output and
/// state derivative with what it depends on (`None`: on all knowns), and the initial
/// unknowns.
struct Structure {
    outputs: Vec<(usize, Vec<usize>)>,
    derivatives: Vec<(usize, Option<Vec<usize>>)>,
    initial_unknowns: Vec<usize>,
}

fn structure_of(spec: &ModelSpec) -> Structure {
    // A linear plant's outputs and derivatives depend on the states its matrices say;
    // without a realisation a derivative depends on all knowns (no attribute).
    let structure = crate::models::find(spec.model_identifier)
        .and_then(|entry| entry.realise)
        .and_then(|realise| structure(spec, realise));
    let states_of = |vr: usize| -> Vec<usize> {
        structure
            .as_ref()
            .and_then(|s| s.outputs.iter().find(|(output, _)| *output == vr))
            .map_or_else(Vec::new, |(_, states)| states.clone())
    };
    let outputs = spec
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| v.causality == Causality::Output)
        .map(|(i, v)| {
            let mut knowns = states_of(i);
            knowns.extend(v.depends_on_inputs);
            (i, knowns)
        })
        .collect();
    let derivatives = spec
        .continuous_states()
        .iter()
        .map(|&(_, derivative)| {
            let knowns = structure.as_ref().and_then(|s| {
                s.derivatives
                    .iter()
                    .find(|(d, _)| *d == derivative)
                    .map(|(_, knowns)| knowns.clone())
            });
            (derivative, knowns)
        })
        .collect();
    // Outputs, states, derivatives and calculated parameters that initialization
    // computes, in index order.
    let initial_unknowns = spec
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            (matches!(v.causality, Causality::Output | Causality::Local)
                && matches!(v.initial, Some(Initial::Approx | Initial::Calculated)))
                || v.causality == Causality::CalculatedParameter
        })
        .map(|(i, _)| i)
        .collect();
    Structure {
        outputs,
        derivatives,
        initial_unknowns,
    }
}

fn model_structure(spec: &ModelSpec) -> xml::ModelStructure {
    let structure = structure_of(spec);
    let unknowns = |list: Vec<(usize, Option<Vec<usize>>)>| xml::Unknowns {
        unknowns: list
            .into_iter()
            .map(|(vr, knowns)| xml::Unknown {
                index: vr + 1,
                dependencies: knowns.and_then(|k| dependency_list(k, 1)),
            })
            .collect(),
    };
    xml::ModelStructure {
        outputs: unknowns(
            structure
                .outputs
                .into_iter()
                .map(|(vr, knowns)| (vr, Some(knowns)))
                .collect(),
        ),
        derivatives: unknowns(structure.derivatives),
        initial_unknowns: unknowns(
            structure
                .initial_unknowns
                .into_iter()
                .map(|vr| (vr, None))
                .collect(),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::quarter_car::SPEC;

    #[test]
    fn guid_is_stable_and_follows_the_interface() {
        let first = guid(&SPEC).expect("guid");
        assert_eq!(first, guid(&SPEC).expect("guid"));
        assert_eq!(first.len(), 38);
        let mut variables = SPEC.variables.to_vec();
        variables[0].description = "changed";
        let leaked: &'static [Variable] = Box::leak(variables.into_boxed_slice());
        let changed = ModelSpec {
            variables: leaked,
            ..SPEC
        };
        assert_ne!(first, guid(&changed).expect("guid"));
    }

    /// Every attribute that reaches the XML is part of the interface: changing any
    /// one of them in any row changes the GUID.
    /// `b` where `value` is `a`, else `a`: a value that surely differs from `value`.
    fn other<T: PartialEq>(value: T, a: T, b: T) -> T {
        if value == a {
            b
        } else {
            a
        }
    }

    #[test]
    fn guid_changes_with_every_interface_attribute() {
        use crate::fmu::{Capability, Role, Variability};
        type Edit = fn(&mut Variable);
        let edits: [(&str, Edit); 9] = [
            ("name", |v| v.name = "renamed"),
            ("unit", |v| v.unit = other(v.unit, Some("m"), Some("N"))),
            ("type", |v| {
                v.var_type = other(v.var_type, VarType::Real, VarType::Integer)
            }),
            ("causality", |v| {
                v.causality = other(v.causality, Causality::Local, Causality::Input)
            }),
            ("variability", |v| {
                v.variability = other(v.variability, Variability::Tunable, Variability::Fixed)
            }),
            ("initial", |v| {
                v.initial = other(v.initial, Some(Initial::Approx), None)
            }),
            // A Boolean true goes to false: 2 would still be written "true".
            ("start", |v| {
                v.start = Some(match v.start {
                    Some(1.0) => 0.0,
                    start => start.unwrap_or(0.0) + 1.0,
                })
            }),
            ("description", |v| v.description = "changed"),
            ("role", |v| {
                // A corner's wiring hashes as a plain row: a switch is a change.
                v.role = match v.role {
                    Role::Switch(_) => Role::Plain,
                    _ => Role::Switch(Capability::Statistics),
                }
            }),
        ];
        let first = guid(&SPEC).expect("guid");
        for row in 0..SPEC.variables.len() {
            for (attribute, edit) in edits {
                let mut variables = SPEC.variables.to_vec();
                edit(&mut variables[row]);
                let leaked: &'static [Variable] = Box::leak(variables.into_boxed_slice());
                let changed = ModelSpec {
                    variables: leaked,
                    ..SPEC
                };
                assert_ne!(
                    first,
                    guid(&changed).expect("guid"),
                    "{attribute} of {}",
                    SPEC.variables[row].name
                );
            }
        }
        // A dependency added to an output, and a unit's definition changed.
        let mut variables = SPEC.variables.to_vec();
        let output = variables
            .iter()
            .position(|v| v.causality == Causality::Output && v.depends_on_inputs.is_empty())
            .expect("an output without feedthrough");
        variables[output].depends_on_inputs = &[crate::models::quarter_car::vr::Fa];
        let leaked: &'static [Variable] = Box::leak(variables.into_boxed_slice());
        let changed = ModelSpec {
            variables: leaked,
            ..SPEC
        };
        assert_ne!(first, guid(&changed).expect("guid"), "a dependency");
    }

    #[test]
    fn structure_indices_are_one_based() {
        let xml = model_description(&SPEC).expect("xml");
        // zs (vr 12) is the first output: index 13, no direct feedthrough, only its
        // state x_zs (vr 27).
        assert!(
            xml.contains("<Unknown index=\"13\" dependencies=\"28\"/>"),
            "{xml}"
        );
        // acc_s (vr 16) depends on zr (11), Fa (12), all four states and the damper
        // command Bs_cmd (vr 74), which scales the damper.
        assert!(xml.contains("<Unknown index=\"17\" dependencies=\"11 12 28 29 30 31 75\"/>"));
        // der(x_zu) (vr 33) on zr through the tire damper and on x_vu (vr 30).
        assert!(xml.contains("<Unknown index=\"34\" dependencies=\"11 31\"/>"));
        assert!(!xml.contains("xmlns"));
    }
}
