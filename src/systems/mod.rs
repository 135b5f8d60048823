//! Systems of our FMUs, as SSP describes them: the components (a model and its
//! parameter values), the connections from outputs to inputs, and the default
//! experiment. Owns the definitions and their checks; `description::ssd` writes them
//! as SystemStructure.ssd and `pack` zips them with the FMUs into an `.ssp`.

#![forbid(unsafe_code)]

pub mod vehicle;

use crate::fmu::{Causality, DefaultExperiment, ModelSpec, Variable};

/// One FMU in a system: its instance name, its model and the parameters it binds.
#[derive(Debug, Clone)]
pub struct Component {
    pub name: String,
    pub model: &'static ModelSpec,
    pub parameters: Vec<(&'static str, f64)>,
}

/// An output of one component feeding an input of another.
#[derive(Debug, Clone, PartialEq)]
pub struct Connection {
    pub from: (String, &'static str),
    pub to: (String, &'static str),
}

/// A system: what it is, its components, connections and default experiment.
#[derive(Debug, Clone)]
pub struct System {
    pub name: &'static str,
    pub description: &'static str,
    pub components: Vec<Component>,
    pub connections: Vec<Connection>,
    pub default_experiment: DefaultExperiment,
}

/// Every system `suspension pack` writes.
pub fn systems() -> Vec<System> {
    vec![vehicle::vehicle(), vehicle::full_car_on_road()]
}

impl Component {
    /// The variable of this component's model called `name`.
    pub fn variable(&self, name: &str) -> Option<&'static Variable> {
        self.model.variables.iter().find(|v| v.name == name)
    }
}

impl System {
    pub fn component(&self, name: &str) -> Option<&Component> {
        self.components.iter().find(|c| c.name == name)
    }

    /// The connectors an SSD declares for a component: every output, and the inputs a
    /// connection feeds. An unconnected input (a Corner's Fa) is left out: fmpy 0.3.32's
    /// SSP master would feed it from the previous input's connection.
    pub fn connectors<'a>(
        &'a self,
        component: &'a Component,
    ) -> impl Iterator<Item = &'static Variable> + 'a {
        component
            .model
            .variables
            .iter()
            .filter(move |v| match v.causality {
                Causality::Output => true,
                Causality::Input => self
                    .connections
                    .iter()
                    .any(|c| c.to.0 == component.name && c.to.1 == v.name),
                _ => false,
            })
    }

    /// Refuse what an importer would refuse: an unknown component or variable, a
    /// connection that does not run from an output to an input, an input fed twice, a
    /// binding of something that is not a parameter.
    pub fn check(&self) -> Result<(), String> {
        let find = |(component, variable): &(String, &str), causality: Causality| {
            let owner = self
                .component(component)
                .ok_or_else(|| format!("{}: no component {component}", self.name))?;
            match owner.variable(variable) {
                Some(v) if v.causality == causality => Ok(()),
                Some(_) => Err(format!(
                    "{}: {component}.{variable} is not an {causality:?}",
                    self.name
                )),
                None => Err(format!(
                    "{}: {component} ({}) has no variable {variable}",
                    self.name, owner.model.model_identifier
                )),
            }
        };
        for (i, connection) in self.connections.iter().enumerate() {
            find(&connection.from, Causality::Output)?;
            find(&connection.to, Causality::Input)?;
            if self.connections[..i].iter().any(|c| c.to == connection.to) {
                return Err(format!(
                    "{}: {}.{} is fed twice",
                    self.name, connection.to.0, connection.to.1
                ));
            }
        }
        for component in &self.components {
            for (name, value) in &component.parameters {
                match component.variable(name) {
                    Some(v) if v.causality == Causality::Parameter && value.is_finite() => {}
                    _ => {
                        return Err(format!(
                            "{}: {}.{name} = {value} is not a parameter value",
                            self.name, component.name
                        ))
                    }
                }
            }
        }
        Ok(())
    }
}
