//! Runs without an FMU in between: a model's generic instance ([`crate::runtime`])
//! driven the way an FMI 2.0 Co-Simulation master drives its FMU, with a road model
//! coupled exactly when asked (every road input gets the road's value and its
//! derivative at each communication point). The Python package's `simulate` and its
//! campaigns run through here, so a native run is the FMU's run, bit for bit.
//!
//! Owns the experiment, its checks (every name and number, before any work), the
//! coupling and the table of outputs.

#![forbid(unsafe_code)]

pub mod metrics;

use crate::fmu::{Causality, CornerPart, Role, VarType, Variable};
use crate::models::{self, ModelEntry, MODELS};
use crate::runtime::instance::{Instance, Interface};
use crate::runtime::{Abi, LogSink, Status};
use std::cell::RefCell;
use std::fmt;
use std::rc::Rc;

/// Why a run was refused or stopped: the variable it names (when it names one) and
/// the reason.
#[derive(Debug, Clone, PartialEq)]
pub struct RunError {
    pub parameter: Option<String>,
    pub message: String,
}

impl RunError {
    fn named(parameter: &str, message: impl Into<String>) -> Self {
        RunError {
            parameter: Some(parameter.to_string()),
            message: message.into(),
        }
    }
}

impl fmt::Display for RunError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.message)
    }
}

impl std::error::Error for RunError {}

/// What to run. Names are the model description's; every value is checked before
/// the run starts.
#[derive(Debug, Clone, Default)]
pub struct Experiment {
    /// The model identifier (`QuarterCar`, `FullCar`, ...).
    pub model: String,
    /// Parameters, and inputs held at a value, by name.
    pub parameters: Vec<(String, f64)>,
    /// The road model's parameters (`Road` or `VehicleRoad`, whichever feeds the
    /// plant's road inputs), or `None` for no road model.
    pub road: Option<Vec<(String, f64)>>,
    /// Inputs given at every communication time, linear in between (each step gets
    /// the segment's slope as the input's derivative, as FMI masters pass it).
    pub inputs: Vec<(String, Vec<f64>)>,
    /// Which of `inputs` are held over each step instead (the value at the step's
    /// start, derivative 0): a valve or a switch, whose edges fall on the times.
    pub held: Vec<String>,
    /// The communication times, increasing; the first is the start time.
    pub times: Vec<f64>,
    /// The outputs to record; empty for every output.
    pub outputs: Vec<String>,
}

/// The recorded run: one row per communication time, `time` first.
#[derive(Debug, Clone, PartialEq)]
pub struct Table {
    pub columns: Vec<String>,
    /// Row-major values, `columns.len()` per row.
    pub values: Vec<f64>,
}

/// Keeps the latest error an instance logged, to report it as the run's error.
struct LastError(Rc<RefCell<String>>);

impl LogSink for LastError {
    fn emit(&self, status: Status, _: crate::fmu::logging::Category, message: &str) {
        if status >= Status::Error {
            *self.0.borrow_mut() = message.to_string();
        }
    }
}

/// One instance and what it last said.
struct Member {
    instance: Instance,
    last_error: Rc<RefCell<String>>,
}

impl Member {
    fn new(entry: &'static ModelEntry) -> Self {
        let last_error = Rc::new(RefCell::new(String::new()));
        let sink = Box::new(LastError(Rc::clone(&last_error)));
        Member {
            instance: Instance::new(entry, Abi::Fmi2, Interface::CoSimulation, sink, true),
            last_error,
        }
    }

    /// `status` as a result: an error carries the logged message and the variable the
    /// model named.
    fn check(&mut self, status: Status) -> Result<(), RunError> {
        if status <= Status::Warning {
            return Ok(());
        }
        // The model's own refusal names its variable; others (the instance's checks)
        // are the logged message.
        Err(match self.instance.take_refusal() {
            Some(refusal) => RunError {
                parameter: refusal.variable.map(str::to_string),
                message: refusal.message,
            },
            None => RunError {
                parameter: None,
                message: self.last_error.borrow().clone(),
            },
        })
    }

    fn set(&mut self, vr: u32, var_type: VarType, value: f64) -> Result<(), RunError> {
        let status = self
            .instance
            .set("fmi2SetValue", var_type, &[vr], &[value], |v| v);
        self.check(status)
    }

    fn get(&mut self, vr: u32, var_type: VarType) -> Result<f64, RunError> {
        let mut out = [0.0];
        let status = self
            .instance
            .get("fmi2GetValue", var_type, &[vr], &mut out, |v| v);
        self.check(status)?;
        Ok(out[0])
    }

    fn initialize(&mut self, start: f64, stop: f64) -> Result<(), RunError> {
        let status = self
            .instance
            .setup_experiment("fmi2SetupExperiment", start, Some(stop));
        self.check(status)?;
        let status = self.instance.enter_initialization_mode();
        self.check(status)
    }

    fn step(&mut self, time: f64, size: f64) -> Result<(), RunError> {
        let status = self.instance.do_step(time, size);
        self.check(status)
    }
}

/// The model `name`, or an error listing the models.
pub fn model(name: &str) -> Result<&'static ModelEntry, RunError> {
    models::find(name).ok_or_else(|| {
        let known: Vec<&str> = MODELS.iter().map(|e| e.spec.model_identifier).collect();
        RunError::named(
            "model",
            format!(
                "unknown model \"{name}\" (expected one of {})",
                known.join(", ")
            ),
        )
    })
}

/// The value reference of the variable `name` of `entry`.
fn find(entry: &ModelEntry, name: &str) -> Option<(u32, &'static Variable)> {
    let variables: &'static [Variable] = entry.spec.variables;
    variables
        .iter()
        .enumerate()
        .find(|(_, v)| v.name == name)
        .map(|(vr, v)| (vr as u32, v))
}

/// Check `value` for the variable `name` of `entry` that the user sets before the run:
/// a parameter or an input, of its type.
fn settable(
    entry: &ModelEntry,
    name: &str,
    value: f64,
) -> Result<(u32, &'static Variable), RunError> {
    let model = entry.spec.model_identifier;
    let Some((vr, variable)) = find(entry, name) else {
        return Err(RunError::named(
            name,
            format!("{model} has no parameter or input \"{name}\""),
        ));
    };
    if !(variable.settable_before_init()
        && matches!(variable.causality, Causality::Parameter | Causality::Input))
    {
        return Err(RunError::named(
            name,
            format!("{model}'s \"{name}\" is not a parameter or an input, so it cannot be set"),
        ));
    }
    if !value.is_finite() {
        return Err(RunError::named(
            name,
            format!("{name} = {value} is not finite"),
        ));
    }
    let fits = match variable.var_type {
        VarType::Real => true,
        VarType::Integer => value.fract() == 0.0 && value.abs() <= i32::MAX as f64,
        VarType::Boolean => value == 0.0 || value == 1.0,
    };
    if !fits {
        let kind = match variable.var_type {
            VarType::Integer => "an integer",
            _ => "a Boolean (0 or 1, false or true)",
        };
        return Err(RunError::named(
            name,
            format!("{name} = {value} is not {kind}"),
        ));
    }
    Ok((vr, variable))
}

/// The start values of `entry` with `parameters` (parameters or inputs, by name) put
/// in, each checked: what an analysis of one design starts from.
pub fn parameter_values(
    entry: &ModelEntry,
    parameters: &[(String, f64)],
) -> Result<Vec<f64>, RunError> {
    let mut values = entry.spec.start_values();
    for (name, value) in parameters {
        let (vr, _) = settable(entry, name, *value)?;
        values[vr as usize] = *value;
    }
    Ok(values)
}

/// The road output that feeds the plant input `input`: the same name, or for an
/// axle's input (`zr_f`) its left wheel's (`zr_fl`).
fn road_output(road: &ModelEntry, input: &str) -> Option<u32> {
    let output = |name: &str| {
        find(road, name)
            .filter(|(_, v)| v.causality == Causality::Output)
            .map(|(vr, _)| vr)
    };
    output(input).or_else(|| output(&format!("{input}l")))
}

/// The derivative output of the road output `name`: its stem with `_dot` before the
/// wheel's suffix (`zr` -> `zr_dot`, `zr_fl` -> `zr_dot_fl`), which both road models
/// keep.
fn road_slope(road: &ModelEntry, value_vr: u32) -> Option<u32> {
    let name = road.spec.variables.get(value_vr as usize)?.name;
    let (stem, suffix) = match name.split_once('_') {
        Some((stem, suffix)) => (stem, format!("_{suffix}")),
        None => (name, String::new()),
    };
    find(road, &format!("{stem}_dot{suffix}")).map(|(vr, _)| vr)
}

/// A road input of the plant and the road outputs that drive it.
struct Link {
    input: u32,
    value: u32,
    slope: u32,
}

/// The road model whose outputs feed every road input of `plant`, and the links.
fn couple(plant: &'static ModelEntry) -> Result<(&'static ModelEntry, Vec<Link>), RunError> {
    let road_inputs: Vec<(u32, &str)> = plant
        .spec
        .variables
        .iter()
        .enumerate()
        .filter(|(_, v)| {
            v.causality == Causality::Input && matches!(v.role, Role::Corner(_, CornerPart::Road))
        })
        .map(|(vr, v)| (vr as u32, v.name))
        .collect();
    let model = plant.spec.model_identifier;
    if road_inputs.is_empty() {
        return Err(RunError::named(
            "road",
            format!("{model} has no road input to drive"),
        ));
    }
    let roads = MODELS.iter().filter(|e| {
        !e.spec
            .variables
            .iter()
            .any(|v| v.causality == Causality::Input)
    });
    for &road in roads {
        let links: Option<Vec<Link>> = road_inputs
            .iter()
            .map(|&(input, name)| {
                let value = road_output(road, name)?;
                let slope = road_slope(road, value)?;
                Some(Link {
                    input,
                    value,
                    slope,
                })
            })
            .collect();
        if let Some(links) = links {
            return Ok((road, links));
        }
    }
    Err(RunError::named(
        "road",
        format!("no road model feeds every road input of {model}"),
    ))
}

/// An input given at every communication time.
struct Sampled {
    vr: u32,
    values: Vec<f64>,
    /// Held over each step rather than linear.
    held: bool,
}

/// A run in progress: the plant, its road, and where it is in the times.
pub struct Simulation {
    plant: Member,
    road: Option<(Member, Vec<Link>)>,
    sampled: Vec<Sampled>,
    times: Vec<f64>,
    /// The index of the current communication time in `times`.
    at: usize,
    outputs: Vec<(u32, VarType)>,
    columns: Vec<String>,
}

impl Simulation {
    /// Check everything in `experiment`, then instantiate and initialize: the
    /// instance is at the first communication time, its inputs set.
    pub fn start(experiment: &Experiment) -> Result<Self, RunError> {
        let entry = model(&experiment.model)?;
        let times = checked_times(&experiment.times)?;
        let road = match &experiment.road {
            Some(parameters) => {
                let (road, links) = couple(entry)?;
                let mut member = Member::new(road);
                for (name, value) in parameters {
                    let (vr, variable) = settable(road, name, *value).map_err(|e| RunError {
                        parameter: Some(format!("road.{name}")),
                        ..e
                    })?;
                    if variable.causality != Causality::Parameter {
                        return Err(RunError::named(
                            name,
                            format!(
                                "\"{name}\" is not a parameter of {}",
                                road.spec.model_identifier
                            ),
                        ));
                    }
                    member.set(vr, variable.var_type, *value)?;
                }
                Some((member, links))
            }
            None => None,
        };
        let driven = |vr: u32| {
            road.as_ref()
                .is_some_and(|(_, links)| links.iter().any(|l| l.input == vr))
        };
        let mut plant = Member::new(entry);
        for (name, value) in &experiment.parameters {
            let (vr, variable) = settable(entry, name, *value)?;
            if driven(vr) {
                return Err(RunError::named(
                    name,
                    format!("\"{name}\" is driven by the road; leave it out or drop the road"),
                ));
            }
            plant.set(vr, variable.var_type, *value)?;
        }
        let mut sampled = Vec::new();
        for (name, values) in &experiment.inputs {
            let Some((vr, _)) = find(entry, name)
                .filter(|(_, v)| v.causality == Causality::Input && v.var_type == VarType::Real)
            else {
                return Err(RunError::named(
                    name,
                    format!(
                        "{} has no real input \"{name}\"",
                        entry.spec.model_identifier
                    ),
                ));
            };
            if driven(vr) || experiment.parameters.iter().any(|(p, _)| p == name) {
                return Err(RunError::named(
                    name,
                    format!("input \"{name}\" is given twice (by the road or the parameters too)"),
                ));
            }
            if values.len() != times.len() {
                return Err(RunError::named(
                    name,
                    format!(
                        "input \"{name}\" has {} values for {} times",
                        values.len(),
                        times.len()
                    ),
                ));
            }
            if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
                return Err(RunError::named(
                    name,
                    format!("input \"{name}\" has the value {bad}, which is not finite"),
                ));
            }
            sampled.push(Sampled {
                vr,
                values: values.clone(),
                held: experiment.held.contains(name),
            });
        }
        if let Some(name) = experiment
            .held
            .iter()
            .find(|name| !experiment.inputs.iter().any(|(input, _)| input == *name))
        {
            return Err(RunError::named(
                name,
                format!("\"{name}\" is to be held but is not among the sampled inputs"),
            ));
        }
        let outputs = output_columns(entry, &experiment.outputs)?;
        let mut columns = vec!["time".to_string()];
        columns.extend(
            outputs
                .iter()
                .map(|&(vr, _)| entry.spec.variables[vr as usize].name.to_string()),
        );
        let (start, stop) = (times[0], times[times.len() - 1]);
        let mut simulation = Simulation {
            plant,
            road,
            sampled,
            times,
            at: 0,
            outputs,
            columns,
        };
        if let Some((road, _)) = &mut simulation.road {
            road.initialize(start, stop)?;
            let status = road.instance.exit_initialization_mode();
            road.check(status)?;
        }
        simulation.plant.initialize(start, stop)?;
        simulation.set_inputs(false)?;
        let status = simulation.plant.instance.exit_initialization_mode();
        simulation.plant.check(status)?;
        simulation.set_inputs(true)?;
        Ok(simulation)
    }

    /// The recorded columns: `time`, then the outputs.
    pub fn columns(&self) -> &[String] {
        &self.columns
    }

    /// The current communication time.
    pub fn time(&self) -> f64 {
        self.times[self.at]
    }

    /// Set the road's and the sampled inputs for the current time; with `slopes`
    /// their derivatives over the coming step too (not allowed before initialization
    /// ends, and not needed: initialization reads values only).
    fn set_inputs(&mut self, slopes: bool) -> Result<(), RunError> {
        let at = self.at;
        let step = self.times.get(at + 1).map(|next| next - self.times[at]);
        if let Some((road, links)) = &mut self.road {
            for link in links.iter() {
                let value = road.get(link.value, VarType::Real)?;
                self.plant.set(link.input, VarType::Real, value)?;
                if slopes {
                    let slope = road.get(link.slope, VarType::Real)?;
                    let status = self.plant.instance.set_real_input_derivatives(
                        &[link.input],
                        &[1],
                        &[slope],
                    );
                    self.plant.check(status)?;
                }
            }
        }
        for input in &self.sampled {
            self.plant.set(input.vr, VarType::Real, input.values[at])?;
            if slopes {
                let slope = match (step, input.values.get(at + 1)) {
                    (Some(h), Some(next)) if !input.held => (next - input.values[at]) / h,
                    _ => 0.0,
                };
                let status =
                    self.plant
                        .instance
                        .set_real_input_derivatives(&[input.vr], &[1], &[slope]);
                self.plant.check(status)?;
            }
        }
        Ok(())
    }

    /// The current row: the time, then the outputs (`out` has `columns().len()`).
    pub fn read(&mut self, out: &mut [f64]) -> Result<(), RunError> {
        if let Some(first) = out.first_mut() {
            *first = self.times[self.at];
        }
        for (slot, &(vr, var_type)) in out.iter_mut().skip(1).zip(&self.outputs) {
            *slot = self.plant.get(vr, var_type)?;
        }
        Ok(())
    }

    /// Step to the next communication time; false when the run is at its last one.
    pub fn advance(&mut self) -> Result<bool, RunError> {
        let Some(&next) = self.times.get(self.at + 1) else {
            return Ok(false);
        };
        let time = self.times[self.at];
        let size = next - time;
        if let Some((road, _)) = &mut self.road {
            road.step(time, size)?;
        }
        self.plant.step(time, size)?;
        self.at += 1;
        self.set_inputs(true)?;
        Ok(true)
    }

    /// The value of the plant's output `vr` now (for metrics that read a few).
    pub fn value(&mut self, vr: u32) -> Result<f64, RunError> {
        let var_type = self
            .plant
            .instance
            .spec()
            .variable(vr)
            .map_or(VarType::Real, |v| v.var_type);
        self.plant.get(vr, var_type)
    }
}

/// Run `experiment` and record every communication time.
pub fn run(experiment: &Experiment) -> Result<Table, RunError> {
    let mut simulation = Simulation::start(experiment)?;
    let width = simulation.columns().len();
    let mut values = vec![0.0; width * experiment.times.len()];
    for row in values.chunks_exact_mut(width) {
        simulation.read(row)?;
        simulation.advance()?;
    }
    Ok(Table {
        columns: simulation.columns.clone(),
        values,
    })
}

/// The times, checked: at least two, finite, strictly increasing.
fn checked_times(times: &[f64]) -> Result<Vec<f64>, RunError> {
    if times.len() < 2 {
        return Err(RunError::named(
            "t",
            format!(
                "t needs at least two times (the start and one step), not {}",
                times.len()
            ),
        ));
    }
    if let Some(bad) = times.iter().find(|t| !t.is_finite()) {
        return Err(RunError::named(
            "t",
            format!("t has the time {bad}, which is not finite"),
        ));
    }
    if let Some(k) = times.windows(2).position(|w| w[1] <= w[0]) {
        return Err(RunError::named(
            "t",
            format!(
                "t must increase: t[{}] = {} is not after t[{k}] = {}",
                k + 1,
                times[k + 1],
                times[k]
            ),
        ));
    }
    Ok(times.to_vec())
}

/// The outputs to record, by value reference and type: those named, or all.
fn output_columns(entry: &ModelEntry, names: &[String]) -> Result<Vec<(u32, VarType)>, RunError> {
    let is_output = |v: &Variable| v.causality == Causality::Output;
    if names.is_empty() {
        return Ok(entry
            .spec
            .variables
            .iter()
            .enumerate()
            .filter(|(_, v)| is_output(v))
            .map(|(vr, v)| (vr as u32, v.var_type))
            .collect());
    }
    names
        .iter()
        .map(|name| match find(entry, name) {
            Some((vr, v)) if is_output(v) || v.causality == Causality::Local => {
                Ok((vr, v.var_type))
            }
            _ => Err(RunError::named(
                "outputs",
                format!("{} has no output \"{name}\"", entry.spec.model_identifier),
            )),
        })
        .collect()
}
