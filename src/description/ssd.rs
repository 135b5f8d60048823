//! SystemStructure.ssd (SSP 1.0) of a [`System`]: every component with its outputs and
//! connected inputs as connectors and its parameters bound inline, the connections, and a
//! default experiment with the fixed step libcosim reads from its OSP annotation.

use super::{xml_document, DescriptionError};
use crate::fmu::{Causality, VarType};
use crate::systems::{Component, System};
use serde::Serialize;

const SSD: &str = "http://ssp-standard.org/SSP1/SystemStructureDescription";
const SSC: &str = "http://ssp-standard.org/SSP1/SystemStructureCommon";
const SSV: &str = "http://ssp-standard.org/SSP1/SystemStructureParameterValues";
const OSP: &str = "http://opensimulationplatform.com/SSP/OSPAnnotations";

#[derive(Serialize)]
#[serde(rename = "ssd:SystemStructureDescription")]
struct Document {
    #[serde(rename = "@xmlns:ssd")]
    ssd: &'static str,
    #[serde(rename = "@xmlns:ssc")]
    ssc: &'static str,
    #[serde(rename = "@xmlns:ssv")]
    ssv: &'static str,
    #[serde(rename = "@xmlns:osp")]
    osp: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "ssd:System")]
    system: SystemElement,
    #[serde(rename = "ssd:DefaultExperiment")]
    default_experiment: DefaultExperiment,
}

#[derive(Serialize)]
struct SystemElement {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "ssd:Elements")]
    elements: Elements,
    #[serde(rename = "ssd:Connections")]
    connections: Connections,
}

#[derive(Serialize)]
struct Elements {
    #[serde(rename = "ssd:Component")]
    components: Vec<ComponentElement>,
}

#[derive(Serialize)]
struct ComponentElement {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "ssd:Connectors")]
    connectors: Connectors,
    #[serde(rename = "ssd:ParameterBindings")]
    parameter_bindings: ParameterBindings,
}

#[derive(Serialize)]
struct Connectors {
    #[serde(rename = "ssd:Connector")]
    connectors: Vec<Connector>,
}

#[derive(Serialize)]
struct Connector {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@kind")]
    kind: &'static str,
    #[serde(rename = "$value")]
    type_: ConnectorType,
}

#[derive(Serialize)]
enum ConnectorType {
    #[serde(rename = "ssc:Real")]
    Real,
    #[serde(rename = "ssc:Integer")]
    Integer,
    #[serde(rename = "ssc:Boolean")]
    Boolean,
}

#[derive(Serialize)]
struct ParameterBindings {
    #[serde(rename = "ssd:ParameterBinding")]
    binding: ParameterBinding,
}

#[derive(Serialize)]
struct ParameterBinding {
    #[serde(rename = "ssd:ParameterValues")]
    values: ParameterValues,
}

#[derive(Serialize)]
struct ParameterValues {
    #[serde(rename = "ssv:ParameterSet")]
    set: ParameterSet,
}

#[derive(Serialize)]
struct ParameterSet {
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "ssv:Parameters")]
    parameters: Parameters,
}

#[derive(Serialize)]
struct Parameters {
    #[serde(rename = "ssv:Parameter")]
    parameters: Vec<Parameter>,
}

#[derive(Serialize)]
struct Parameter {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "$value")]
    value: ParameterValue,
}

#[derive(Serialize)]
enum ParameterValue {
    #[serde(rename = "ssv:Real")]
    Real {
        #[serde(rename = "@value")]
        value: f64,
    },
    #[serde(rename = "ssv:Integer")]
    Integer {
        #[serde(rename = "@value")]
        value: i64,
    },
    #[serde(rename = "ssv:Boolean")]
    Boolean {
        #[serde(rename = "@value")]
        value: bool,
    },
}

#[derive(Serialize)]
struct Connections {
    #[serde(rename = "ssd:Connection")]
    connections: Vec<Connection>,
}

#[derive(Serialize)]
struct Connection {
    #[serde(rename = "@startElement")]
    start_element: String,
    #[serde(rename = "@startConnector")]
    start_connector: &'static str,
    #[serde(rename = "@endElement")]
    end_element: String,
    #[serde(rename = "@endConnector")]
    end_connector: &'static str,
}

#[derive(Serialize)]
struct DefaultExperiment {
    #[serde(rename = "@startTime")]
    start_time: f64,
    #[serde(rename = "@stopTime")]
    stop_time: f64,
    #[serde(rename = "ssd:Annotations")]
    annotations: Annotations,
}

#[derive(Serialize)]
struct Annotations {
    #[serde(rename = "ssc:Annotation")]
    annotation: Annotation,
}

#[derive(Serialize)]
struct Annotation {
    #[serde(rename = "@type")]
    kind: &'static str,
    #[serde(rename = "osp:Algorithm")]
    algorithm: Algorithm,
}

#[derive(Serialize)]
struct Algorithm {
    #[serde(rename = "osp:FixedStepAlgorithm")]
    fixed_step: FixedStep,
}

#[derive(Serialize)]
struct FixedStep {
    #[serde(rename = "@baseStepSize")]
    base_step_size: f64,
}

/// The name of every component's inline parameter set: importers that pick one set by
/// name (Ecos) get them all with this one.
pub const PARAMETER_SET: &str = "initialValues";

/// Where a component's FMU lives inside the `.ssp` archive.
pub fn fmu_resource(component: &Component) -> String {
    format!("resources/{}.fmu", component.model.model_identifier)
}

fn component_element(system: &System, component: &Component) -> ComponentElement {
    let connectors = system
        .connectors(component)
        .map(|v| Connector {
            name: v.name,
            kind: if v.causality == Causality::Input {
                "input"
            } else {
                "output"
            },
            type_: match v.var_type {
                VarType::Real => ConnectorType::Real,
                VarType::Integer => ConnectorType::Integer,
                VarType::Boolean => ConnectorType::Boolean,
            },
        })
        .collect();
    let parameters = component
        .parameters
        .iter()
        .map(|&(name, value)| Parameter {
            name,
            value: match component.variable(name).map(|v| v.var_type) {
                Some(VarType::Integer) => ParameterValue::Integer {
                    value: value as i64,
                },
                Some(VarType::Boolean) => ParameterValue::Boolean {
                    value: value != 0.0,
                },
                _ => ParameterValue::Real { value },
            },
        })
        .collect();
    ComponentElement {
        name: component.name.clone(),
        kind: "application/x-fmu-sharedlibrary",
        source: fmu_resource(component),
        connectors: Connectors { connectors },
        parameter_bindings: ParameterBindings {
            binding: ParameterBinding {
                values: ParameterValues {
                    set: ParameterSet {
                        version: "1.0",
                        name: PARAMETER_SET.to_string(),
                        parameters: Parameters { parameters },
                    },
                },
            },
        },
    }
}

/// The SystemStructure.ssd of a system, after checking it.
pub fn system_structure(system: &System) -> Result<String, DescriptionError> {
    system.check().map_err(DescriptionError)?;
    let document = Document {
        ssd: SSD,
        ssc: SSC,
        ssv: SSV,
        osp: OSP,
        version: "1.0",
        name: system.name,
        system: SystemElement {
            name: system.name,
            description: system.description,
            elements: Elements {
                components: system
                    .components
                    .iter()
                    .map(|c| component_element(system, c))
                    .collect(),
            },
            connections: Connections {
                connections: system
                    .connections
                    .iter()
                    .map(|c| Connection {
                        start_element: c.from.0.clone(),
                        start_connector: c.from.1,
                        end_element: c.to.0.clone(),
                        end_connector: c.to.1,
                    })
                    .collect(),
            },
        },
        default_experiment: DefaultExperiment {
            start_time: system.default_experiment.start_time,
            stop_time: system.default_experiment.stop_time,
            annotations: Annotations {
                annotation: Annotation {
                    kind: "com.opensimulationplatform",
                    algorithm: Algorithm {
                        fixed_step: FixedStep {
                            base_step_size: system.default_experiment.step_size,
                        },
                    },
                },
            },
        },
    };
    xml_document(&document)
}
