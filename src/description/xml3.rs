//! The FMI 3.0 modelDescription.xml elements as plain serde structs, in the order the
//! FMI 3.0 schema requires. Units, log categories and the default experiment are
//! written as in FMI 2.0 (`xml`); variables are typed elements and the model structure
//! names value references, not indices.

use super::xml::{Declared, DefaultExperiment, LogCategories, UnitDefinitions};
use serde::Serialize;

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    pub model_name: &'static str,
    #[serde(rename = "@instantiationToken")]
    pub instantiation_token: String,
    #[serde(rename = "@description")]
    pub description: &'static str,
    #[serde(rename = "@generationTool")]
    pub generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    pub variable_naming_convention: &'static str,
    #[serde(rename = "ModelExchange", skip_serializing_if = "Option::is_none")]
    pub model_exchange: Option<ModelExchange>,
    #[serde(rename = "CoSimulation")]
    pub co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    pub unit_definitions: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    pub log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    pub default_experiment: DefaultExperiment,
    #[serde(rename = "ModelVariables")]
    pub model_variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    pub model_structure: ModelStructure,
}

/// The attributes both interfaces declare.
#[derive(Serialize)]
pub struct Common {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    pub needs_execution_tool: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    pub can_be_instantiated_only_once_per_process: bool,
    #[serde(rename = "@canGetAndSetFMUState")]
    pub can_get_and_set_fmu_state: bool,
    #[serde(rename = "@canSerializeFMUState")]
    pub can_serialize_fmu_state: bool,
    #[serde(rename = "@providesDirectionalDerivatives")]
    pub provides_directional_derivatives: bool,
    #[serde(rename = "@providesAdjointDerivatives")]
    pub provides_adjoint_derivatives: bool,
}

#[derive(Serialize)]
pub struct ModelExchange {
    #[serde(flatten)]
    pub common: Common,
    #[serde(rename = "@needsCompletedIntegratorStep")]
    pub needs_completed_integrator_step: bool,
}

#[derive(Serialize)]
pub struct CoSimulation {
    #[serde(flatten)]
    pub common: Common,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    pub can_handle_variable_communication_step_size: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    pub max_output_derivative_order: u32,
    #[serde(rename = "@providesIntermediateUpdate")]
    pub provides_intermediate_update: bool,
    #[serde(rename = "@hasEventMode")]
    pub has_event_mode: bool,
}

#[derive(Serialize)]
pub struct ModelVariables {
    #[serde(rename = "$value")]
    pub variables: Vec<Variable>,
}

/// One variable; the variant name is the element name.
#[derive(Serialize)]
pub enum Variable {
    Float64(Attributes),
    Int32(Attributes),
    Boolean(Attributes),
}

#[derive(Serialize)]
pub struct Attributes {
    #[serde(flatten)]
    pub declared: Declared,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub unit: Option<&'static str>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
    /// For a state derivative: the value reference of its state.
    #[serde(rename = "@derivative", skip_serializing_if = "Option::is_none")]
    pub derivative: Option<usize>,
}

#[derive(Serialize)]
pub struct ModelStructure {
    #[serde(rename = "$value")]
    pub unknowns: Vec<StructureElement>,
}

/// An element of the model structure; the variant name is the element name.
#[derive(Serialize)]
pub enum StructureElement {
    Output(Dependencies),
    ContinuousStateDerivative(Dependencies),
    InitialUnknown(Dependencies),
}

#[derive(Serialize)]
pub struct Dependencies {
    #[serde(rename = "@valueReference")]
    pub value_reference: usize,
    /// Space-separated value references; absent means "depends on all knowns".
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
}
