//! The FMI 3.0 modelDescription.xml of a model, from the same variable table as the
//! FMI 2.0 one. Its instantiation token is the model's FMI 2.0 GUID: both describe one
//! interface, so the token changes exactly when the interface does, and one library
//! serves both standards.

use super::xml3::{self, Attributes, Dependencies, StructureElement as Unknown};
use super::{
    declared, default_experiment, dependency_list, log_categories, start_text, structure_of,
    unit_definitions, xml, xml_document, DescriptionError, GENERATION_TOOL,
};
use crate::fmu::CAPABILITIES;
use crate::fmu::{ModelSpec, VarType};

/// The complete FMI 3.0 modelDescription.xml of a model.
pub fn model_description(spec: &ModelSpec) -> Result<String, DescriptionError> {
    let token = super::guid(spec)?;
    let common = || xml3::Common {
        model_identifier: spec.model_identifier,
        needs_execution_tool: false,
        can_be_instantiated_only_once_per_process: CAPABILITIES
            .can_be_instantiated_only_once_per_process,
        can_get_and_set_fmu_state: CAPABILITIES.can_get_and_set_fmu_state,
        can_serialize_fmu_state: CAPABILITIES.can_serialize_fmu_state,
        provides_directional_derivatives: CAPABILITIES.provides_directional_derivative,
        provides_adjoint_derivatives: CAPABILITIES.provides_directional_derivative,
    };
    let document = xml3::FmiModelDescription {
        fmi_version: "3.0",
        model_name: spec.model_name,
        instantiation_token: token,
        description: spec.description,
        generation_tool: GENERATION_TOOL.to_string(),
        variable_naming_convention: "flat",
        model_exchange: spec.model_exchange.then(|| xml3::ModelExchange {
            common: common(),
            // The running statistics accumulate at completed steps.
            needs_completed_integrator_step: crate::plant::linear::statistics::Running::of(spec)
                .is_some(),
        }),
        co_simulation: xml3::CoSimulation {
            common: common(),
            can_handle_variable_communication_step_size: CAPABILITIES
                .can_handle_variable_communication_step_size,
            max_output_derivative_order: CAPABILITIES.max_output_derivative_order,
            provides_intermediate_update: false,
            has_event_mode: false,
        },
        unit_definitions: unit_definitions(spec),
        log_categories: log_categories(),
        default_experiment: default_experiment(spec),
        model_variables: xml3::ModelVariables {
            variables: variables(spec),
        },
        model_structure: xml3::ModelStructure {
            unknowns: model_structure(spec),
        },
    };
    xml_document(&document)
}

/// The independent variable `time`, then the table's variables as typed elements.
fn variables(spec: &ModelSpec) -> Vec<xml3::Variable> {
    let time = xml3::Variable::Float64(Attributes {
        declared: xml::Declared {
            name: "time",
            value_reference: spec.time_value_reference(),
            description: "simulation time, the independent variable",
            causality: "independent",
            variability: "continuous",
            initial: None,
        },
        unit: None,
        start: None,
        derivative: None,
    });
    let table = spec.variables.iter().enumerate().map(|(vr, v)| {
        let attributes = Attributes {
            declared: declared(vr, v),
            unit: v.unit,
            start: start_text(v),
            derivative: v.derivative_of,
        };
        match v.var_type {
            VarType::Real => xml3::Variable::Float64(attributes),
            VarType::Integer => xml3::Variable::Int32(attributes),
            VarType::Boolean => xml3::Variable::Boolean(attributes),
        }
    });
    std::iter::once(time).chain(table).collect()
}

fn model_structure(spec: &ModelSpec) -> Vec<Unknown> {
    let structure = structure_of(spec);
    let entry = |vr: usize, knowns: Option<Vec<usize>>| Dependencies {
        value_reference: vr,
        dependencies: knowns.and_then(|k| dependency_list(k, 0)),
    };
    let outputs = structure
        .outputs
        .into_iter()
        .map(|(vr, knowns)| Unknown::Output(entry(vr, Some(knowns))));
    let derivatives = structure
        .derivatives
        .into_iter()
        .map(|(vr, knowns)| Unknown::ContinuousStateDerivative(entry(vr, knowns)));
    let initial = structure
        .initial_unknowns
        .into_iter()
        .map(|vr| Unknown::InitialUnknown(entry(vr, None)));
    outputs.chain(derivatives).chain(initial).collect()
}
