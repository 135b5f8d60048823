//! One FMU instance: its state machine, time, value array, input derivatives, logger
//! and the model it drives. Every method takes Rust slices; the ABI layers turn the C
//! arguments into them.

use super::fmu_state::Snapshot;
use super::state::{InstanceState, StateMask};
use super::{Abi, FunctionName, LogSink, NoLog, Status};
use crate::fmu::logging::{Category, CategoryFilter};
use crate::fmu::{Access, Causality, Directional, Model, ModelError, VarType, Variable};
use crate::models::ModelEntry;
use std::fmt::Display;

/// Set at creation and cleared at free: a cheap check that a handle is an instance.
pub const INSTANCE_MAGIC: u64 = 0x5155_4152_5445_5243; // "QUARTERC"

/// How far currentCommunicationPoint may be from the instance's time, relative to
/// max(1 s, |time|): masters accumulate time in floating point.
const TIME_RELATIVE_TOLERANCE: f64 = 1e-9;

/// Which interface an instance was made for (fmi2Instantiate's fmuType, or which of
/// fmi3Instantiate* was called).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Interface {
    ModelExchange,
    CoSimulation,
}

pub struct Instance {
    pub magic: u64,
    entry: &'static ModelEntry,
    abi: Abi,
    interface: Interface,
    /// Model Exchange: the (state, derivative) value references of the continuous
    /// states, in table order.
    continuous: Vec<(usize, usize)>,
    logger: Box<dyn LogSink>,
    logging_on_at_instantiation: bool,
    filter: CategoryFilter,
    state: InstanceState,
    time: f64,
    stop_time: Option<f64>,
    values: Vec<f64>,
    input_slopes: Vec<f64>,
    model: Box<dyn Model>,
    outputs_current: bool,
    /// Whether the computed locals (states, derivatives) in `values` are current: only
    /// while the outputs are, for the outputs are written first.
    locals_current: bool,
    /// Whether the running statistics in `values` are current ([`Model::write_statistics`]).
    statistics_current: bool,
    /// Which value references are running statistics (computed only when read).
    statistic_outputs: Vec<bool>,
    /// Whether any input has a nonzero derivative (only inputs can have one).
    slopes_active: bool,
    /// FMU states made by fmi2GetFMUstate / fmi2DeSerializeFMUstate and not yet freed;
    /// the importer holds pointers to them, and fmi2FreeInstance frees what it left.
    /// Boxed so that their addresses stay put when the list grows.
    #[allow(clippy::vec_box)]
    owned_states: Vec<Box<Snapshot>>,
    /// The model's last refusal, for callers that report it by name rather than by the
    /// logged message (the native runs of the simulation layer).
    refusal: Option<ModelError>,
}

/// The outcome of checking one value reference for a get or set.
type Lookup = Result<(usize, &'static Variable), String>;

impl Instance {
    pub fn new(
        entry: &'static ModelEntry,
        abi: Abi,
        interface: Interface,
        logger: Box<dyn LogSink>,
        logging_on: bool,
    ) -> Self {
        Instance {
            magic: INSTANCE_MAGIC,
            entry,
            abi,
            interface,
            continuous: entry.spec.continuous_states(),
            logger,
            logging_on_at_instantiation: logging_on,
            filter: CategoryFilter::new(logging_on),
            state: InstanceState::Instantiated,
            time: 0.0,
            stop_time: None,
            values: entry.spec.start_values(),
            input_slopes: vec![0.0; entry.spec.variables.len()],
            model: (entry.create)(),
            outputs_current: false,
            locals_current: false,
            statistics_current: false,
            statistic_outputs: (0..entry.spec.variables.len())
                .map(|vr| entry.spec.statistic(vr).is_some())
                .collect(),
            slopes_active: false,
            owned_states: Vec::new(),
            refusal: None,
        }
    }

    pub fn state(&self) -> InstanceState {
        self.state
    }

    pub fn spec(&self) -> &'static crate::fmu::ModelSpec {
        self.entry.spec
    }

    pub fn interface(&self) -> Interface {
        self.interface
    }

    pub fn continuous_state_count(&self) -> usize {
        self.continuous.len()
    }

    pub fn time(&self) -> f64 {
        self.time
    }

    // ----- logging and the state guard -----

    fn log(&self, status: Status, category: Category, message: &str) {
        if self.filter.enabled(category) {
            self.logger.emit(status, category, message);
        }
    }

    /// Log an error, move to the error state and return fmi2Error.
    pub fn fail(&mut self, message: impl Display) -> Status {
        self.log(Status::Error, Category::Error, &message.to_string());
        if self.state != InstanceState::Fatal {
            self.state = InstanceState::Error;
        }
        Status::Error
    }

    fn fail_model(&mut self, function: impl Display, error: ModelError) -> Status {
        let status = self.fail(format!("{function}: {error}"));
        self.refusal = Some(error);
        status
    }

    /// The model's refusal since this was last asked (what it named and why).
    pub fn take_refusal(&mut self) -> Option<ModelError> {
        self.refusal.take()
    }

    /// Log a fatal error (a caught panic) and move to the fatal state.
    pub fn fatal(&mut self, message: &str) -> Status {
        self.log(Status::Fatal, Category::Fatal, message);
        self.state = InstanceState::Fatal;
        Status::Fatal
    }

    fn discard(&self, message: &str) -> Status {
        self.log(Status::Discard, Category::Warning, message);
        Status::Discard
    }

    /// The guard at the top of every export: trace the call when asked to, and refuse
    /// it with a logged reason when the state does not allow it. Inline: it runs on
    /// every call, and its slow paths are out of line.
    #[inline(always)]
    pub fn enter(&mut self, function: &str, allowed: StateMask) -> Result<(), Status> {
        if self.filter.enabled(Category::Calls) {
            self.trace(function);
        }
        if allowed.allows(self.state) && !self.foreign(allowed) {
            Ok(())
        } else {
            Err(self.refuse_state(function, allowed))
        }
    }

    /// Whether a function with this mask belongs to the other interface only.
    #[inline(always)]
    fn foreign(&self, allowed: StateMask) -> bool {
        match self.interface {
            Interface::CoSimulation => allowed.model_exchange_only(),
            Interface::ModelExchange => allowed.co_simulation_only(),
        }
    }

    #[cold]
    fn trace(&self, function: &str) {
        self.log(Status::Ok, Category::Calls, function);
    }

    #[cold]
    fn refuse_state(&mut self, function: &str, allowed: StateMask) -> Status {
        let other_interface = match self.interface {
            Interface::CoSimulation if allowed.model_exchange_only() => {
                Some("a Model Exchange function; this instance is for Co-Simulation")
            }
            Interface::ModelExchange if allowed.co_simulation_only() => {
                Some("a Co-Simulation function; this instance is for Model Exchange")
            }
            _ => None,
        };
        match other_interface {
            Some(reason) => self.fail(format!("{function} is {reason}")),
            None => self.fail(format!(
                "{function} may not be called in state \"{}\"",
                self.state.name_in(self.abi)
            )),
        }
    }

    // ----- lifecycle -----

    pub fn set_debug_logging(&mut self, logging_on: bool, categories: &[&str]) -> Status {
        if categories.is_empty() {
            self.filter.set_all(logging_on);
            return Status::Ok;
        }
        let mut filter = self.filter;
        for name in categories {
            if !filter.set_by_name(name, logging_on) {
                return self.fail(format!(
                    "{}: unknown log category \"{name}\" (see LogCategories)",
                    self.abi.named("SetDebugLogging")
                ));
            }
        }
        self.filter = filter;
        Status::Ok
    }

    /// The experiment's times: fmi2SetupExperiment, or fmi3EnterInitializationMode.
    pub fn setup_experiment(
        &mut self,
        function: &str,
        start_time: f64,
        stop_time: Option<f64>,
    ) -> Status {
        if !start_time.is_finite() {
            return self.fail(format!("{function}: startTime {start_time} is not finite"));
        }
        if let Some(stop) = stop_time {
            if !(stop.is_finite() && stop >= start_time) {
                return self.fail(format!(
                    "{function}: stopTime {stop} must be finite and >= startTime {start_time}"
                ));
            }
        }
        self.time = start_time;
        self.stop_time = stop_time;
        Status::Ok
    }

    pub fn enter_initialization_mode(&mut self) -> Status {
        self.state = InstanceState::InitializationMode;
        self.outputs_current = false;
        self.statistics_current = false;
        Status::Ok
    }

    pub fn exit_initialization_mode(&mut self) -> Status {
        if let Err(error) = self.model.initialize(&mut self.values, self.time) {
            return self.fail_model(self.abi.named("ExitInitializationMode"), error);
        }
        if self.interface == Interface::ModelExchange {
            if let Some(error) = self.model.model_exchange_refusal() {
                return self.fail_model(self.abi.named("ExitInitializationMode"), error);
            }
        }
        self.model
            .update_outputs(&mut self.values, &self.input_slopes);
        // Initialization also wrote the calculated parameters: check every value.
        if let Err(status) = self.check_finite(self.abi.named("ExitInitializationMode")) {
            return status;
        }
        self.outputs_current = true;
        self.locals_current = false;
        self.state = match self.interface {
            Interface::CoSimulation => InstanceState::StepComplete,
            Interface::ModelExchange => InstanceState::EventMode,
        };
        Status::Ok
    }

    pub fn terminate(&mut self) -> Status {
        self.state = InstanceState::Terminated;
        Status::Ok
    }

    /// Back to the state right after fmi2Instantiate; FMU states stay valid.
    pub fn reset(&mut self) {
        let mut fresh = Instance::new(
            self.entry,
            self.abi,
            self.interface,
            std::mem::replace(&mut self.logger, Box::new(NoLog)),
            self.logging_on_at_instantiation,
        );
        fresh.owned_states = std::mem::take(&mut self.owned_states);
        *self = fresh;
    }

    // ----- values -----

    #[inline]
    fn lookup(&self, vr: u32, expected: VarType, function: &str) -> Lookup {
        match self.entry.spec.variable(vr) {
            Some(variable) if variable.var_type == expected => Ok((vr as usize, variable)),
            found => Err(self.lookup_error(vr, found, expected, function)),
        }
    }

    #[cold]
    fn lookup_error(
        &self,
        vr: u32,
        found: Option<&Variable>,
        expected: VarType,
        function: &str,
    ) -> String {
        let spec = self.entry.spec;
        match found {
            None => format!(
                "{function}: unknown value reference {vr} ({} has {} variables)",
                spec.model_name,
                spec.variables.len()
            ),
            Some(variable) => format!(
                "{function}: variable \"{}\" (value reference {vr}) is of type {}, not {}",
                variable.name,
                self.type_name(variable.var_type),
                self.type_name(expected)
            ),
        }
    }

    fn type_name(&self, var_type: VarType) -> &'static str {
        match self.abi {
            Abi::Fmi2 => var_type.xml_name(),
            Abi::Fmi3 => var_type.fmi3_name(),
        }
    }

    /// Make outputs and calculated parameters reflect the current parameters, state
    /// and inputs. In initialization mode this checks the parameters first.
    fn refresh_outputs(&mut self, function: impl Display) -> Result<(), Status> {
        if self.outputs_current {
            return Ok(());
        }
        if self.state == InstanceState::InitializationMode {
            if let Err(error) = self.model.initialize(&mut self.values, self.time) {
                return Err(self.fail_model(function, error));
            }
        }
        let in_initialization = self.state == InstanceState::InitializationMode;
        let finite = self
            .model
            .update_outputs(&mut self.values, &self.input_slopes);
        if !finite || in_initialization {
            // In initialization the calculated parameters were written too.
            self.check_finite(function)?;
        }
        self.outputs_current = true;
        self.locals_current = false;
        Ok(())
    }

    /// The outputs, and then the computed locals (states and derivatives), current.
    fn refresh_locals(&mut self, function: impl Display + Copy) -> Result<(), Status> {
        if self.outputs_current && self.locals_current {
            return Ok(());
        }
        self.refresh_outputs(function)?;
        if !self
            .model
            .update_locals(&mut self.values, &self.input_slopes)
        {
            self.check_finite(function)?;
        }
        self.locals_current = true;
        Ok(())
    }

    /// The access byte of `vr` if it names a variable of type `expected`.
    #[inline]
    fn access(&self, vr: u32, expected: VarType) -> Option<Access> {
        match self.entry.spec.access.get(vr as usize) {
            Some(&access) if access.is(expected) => Some(access),
            _ => None,
        }
    }

    #[cold]
    fn refuse_lookup(&mut self, vr: u32, expected: VarType, function: &str) -> Status {
        let message = match self.lookup(vr, expected, function) {
            Err(message) => message,
            Ok(_) => format!("{function}: value reference {vr} refused"),
        };
        self.fail(message)
    }

    /// A get or set of a type no variable of this model has (FMI 3.0's Int8, String,
    /// ...): refused, naming the first value reference and its real type.
    #[cold]
    pub fn refuse_type(&mut self, function: &str, vrs: &[u32], type_name: &str) -> Status {
        let Some(&vr) = vrs.first() else {
            return Status::Ok;
        };
        let spec = self.entry.spec;
        let message = match spec.variable(vr) {
            Some(variable) => format!(
                "{function}: variable \"{}\" (value reference {vr}) is of type {}, not {type_name}",
                variable.name,
                self.type_name(variable.var_type)
            ),
            None if vr == spec.time_value_reference() && self.abi == Abi::Fmi3 => format!(
                "{function}: \"time\" (value reference {vr}) is of type Float64, not {type_name}"
            ),
            None => format!(
                "{function}: unknown value reference {vr} ({} has no {type_name} variables)",
                spec.model_name
            ),
        };
        self.fail(message)
    }

    /// Read values of type `expected` into `out`, converting each with `convert`.
    #[inline]
    pub fn get<T>(
        &mut self,
        function: &str,
        expected: VarType,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(f64) -> T,
    ) -> Status {
        // One pass over the request finds what it reads that is stale: outputs, locals
        // (states and derivatives), running statistics; none when all are current.
        let locals_stale = !(self.outputs_current && self.locals_current);
        if locals_stale || !self.statistics_current {
            let (mut computed, mut locals, mut statistics) = (false, false, false);
            for &vr in vrs {
                match self.access(vr, expected) {
                    Some(access) => {
                        computed |= access.computed();
                        locals |= access.local();
                    }
                    None => return self.refuse_lookup(vr, expected, function),
                }
                statistics |= self.statistic_outputs.get(vr as usize) == Some(&true);
            }
            let refreshed = if locals && locals_stale {
                self.refresh_locals(function)
            } else if computed {
                self.refresh_outputs(function)
            } else {
                Ok(())
            };
            if let Err(status) = refreshed {
                return status;
            }
            if statistics && !self.statistics_current {
                if let Err(error) = self.model.write_statistics(&mut self.values) {
                    return self.fail_model(function, error);
                }
                self.statistics_current = true;
            }
        }
        // One pass that checks and copies (on a refusal the values are undefined). The
        // tables are taken into locals so that the writes to `out` cannot make the
        // compiler reload them for every value.
        let access: &[Access] = self.entry.spec.access;
        let values: &[f64] = &self.values;
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            match (access.get(vr as usize), values.get(vr as usize)) {
                (Some(a), Some(&value)) if a.is(expected) => *slot = convert(value),
                _ => return self.refuse_lookup(vr, expected, function),
            }
        }
        Status::Ok
    }

    /// Write values of type `expected`; all are checked before any is written.
    #[inline]
    pub fn set<T: Copy>(
        &mut self,
        function: &str,
        expected: VarType,
        vrs: &[u32],
        new_values: &[T],
        convert: impl Fn(T) -> f64,
    ) -> Status {
        let before_init = matches!(
            self.state,
            InstanceState::Instantiated | InstanceState::InitializationMode
        );
        let access: &[Access] = self.entry.spec.access;
        let mut retunes = false;
        for (&vr, &value) in vrs.iter().zip(new_values) {
            let value = convert(value);
            match access.get(vr as usize) {
                Some(a) if a.is(expected) && a.settable(before_init) && value.is_finite() => {
                    retunes |= !before_init && a.tunable_parameter();
                }
                Some(a) if a.is(expected) => {
                    return self.refuse_set(function, vr, before_init, value)
                }
                _ => return self.refuse_lookup(vr, expected, function),
            }
        }
        if retunes {
            return self.set_tuned(function, vrs, new_values, convert);
        }
        let values: &mut [f64] = &mut self.values;
        for (&vr, &value) in vrs.iter().zip(new_values) {
            if let Some(slot) = values.get_mut(vr as usize) {
                *slot = convert(value);
            }
        }
        if !vrs.is_empty() {
            self.outputs_current = false;
        }
        Status::Ok
    }

    /// A set that changes tunable parameters after initialization: the model checks
    /// the new values and retunes before anything is written.
    #[cold]
    fn set_tuned<T: Copy>(
        &mut self,
        function: &str,
        vrs: &[u32],
        new_values: &[T],
        convert: impl Fn(T) -> f64,
    ) -> Status {
        let mut tuned = self.values.clone();
        for (&vr, &value) in vrs.iter().zip(new_values) {
            if let Some(slot) = tuned.get_mut(vr as usize) {
                *slot = convert(value);
            }
        }
        if let Err(error) = self.model.retune(&self.values, &mut tuned) {
            return self.fail_model(function, error);
        }
        self.values = tuned;
        self.outputs_current = false;
        self.statistics_current = false;
        Status::Ok
    }

    #[cold]
    fn refuse_set(&mut self, function: &str, vr: u32, before_init: bool, value: f64) -> Status {
        let message = match self.entry.spec.variable(vr) {
            Some(variable) => match Self::check_settable(variable, before_init, value) {
                Err(reason) => reason,
                Ok(()) => format!("value reference {vr} refused"),
            },
            None => format!("unknown value reference {vr}"),
        };
        self.fail(format!("{function}: {message}"))
    }

    fn check_settable(variable: &Variable, before_init: bool, value: f64) -> Result<(), String> {
        let name = variable.name;
        let allowed = if before_init {
            variable.settable_before_init()
        } else {
            variable.settable_after_init()
        };
        if !allowed {
            return Err(if variable.causality == Causality::Parameter {
                format!("\"{name}\" is a fixed parameter; it cannot be set after initialization")
            } else {
                format!(
                    "\"{name}\" ({}) cannot be set",
                    variable.causality.xml_name()
                )
            });
        }
        if !value.is_finite() {
            return Err(format!("\"{name}\" = {value} is not finite"));
        }
        Ok(())
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        for ((&vr, &order), &value) in vrs.iter().zip(orders).zip(values) {
            let (_, variable) = match self.lookup(vr, VarType::Real, F) {
                Ok(found) => found,
                Err(message) => return self.fail(message),
            };
            let name = variable.name;
            if variable.causality != Causality::Input {
                return self.fail(format!("{F}: \"{name}\" is not an input"));
            }
            if order != 1 {
                return self.fail(format!(
                    "{F}: order {order} for \"{name}\" is not supported; this FMU interpolates inputs linearly (order 1)"
                ));
            }
            if !value.is_finite() {
                return self.fail(format!(
                    "{F}: derivative of \"{name}\" = {value} is not finite"
                ));
            }
        }
        for (&vr, &value) in vrs.iter().zip(values) {
            self.input_slopes[vr as usize] = value;
        }
        if !vrs.is_empty() {
            self.outputs_current = false;
            self.statistics_current = false;
            self.slopes_active = self.input_slopes.iter().any(|&s| s != 0.0);
        }
        Status::Ok
    }

    // ----- Model Exchange -----

    pub fn enter_event_mode(&mut self) -> Status {
        self.state = InstanceState::EventMode;
        Status::Ok
    }

    pub fn enter_continuous_time_mode(&mut self) -> Status {
        self.state = InstanceState::ContinuousTimeMode;
        Status::Ok
    }

    pub fn set_time(&mut self, time: f64) -> Status {
        if !time.is_finite() {
            return self.fail(format!(
                "{}: time {time} is not finite",
                self.abi.named("SetTime")
            ));
        }
        self.time = time;
        self.model.set_time(time);
        self.outputs_current = false;
        self.statistics_current = false;
        Status::Ok
    }

    /// The importer completed an integrator step at the current time.
    pub fn completed_integrator_step(&mut self) -> Status {
        let function = self.abi.named("CompletedIntegratorStep");
        self.statistics_current = false;
        match self
            .model
            .completed_integrator_step(&self.values, self.time)
        {
            Ok(()) => Status::Ok,
            Err(error) => self.fail_model(function, error),
        }
    }

    /// Check the length of a state-sized array the importer passed.
    fn check_state_count(&mut self, function: impl Display, n: usize) -> Result<(), Status> {
        let expected = self.continuous.len();
        if n == expected {
            Ok(())
        } else {
            Err(self.fail(format!(
                "{function}: nx = {n}, but {} has {expected} continuous states",
                self.entry.spec.model_name
            )))
        }
    }

    pub fn set_continuous_states(&mut self, x: &[f64]) -> Status {
        let function = self.abi.named("SetContinuousStates");
        if let Err(status) = self.check_state_count(function, x.len()) {
            return status;
        }
        if let Some(i) = x.iter().position(|v| !v.is_finite()) {
            let name = self.entry.spec.variables[self.continuous[i].0].name;
            return self.fail(format!("{function}: \"{name}\" = {} is not finite", x[i]));
        }
        if let Err(error) = self.model.set_continuous_states(x) {
            return self.fail_model(function, error);
        }
        self.outputs_current = false;
        self.statistics_current = false;
        Status::Ok
    }

    /// The states (`derivatives` false) or their derivatives, from the current values.
    pub fn get_state_values(
        &mut self,
        function: &str,
        derivatives: bool,
        out: &mut [f64],
    ) -> Status {
        if let Err(status) = self.check_state_count(function, out.len()) {
            return status;
        }
        if let Err(status) = self.refresh_locals(function) {
            return status;
        }
        for (slot, &(state, derivative)) in out.iter_mut().zip(&self.continuous) {
            *slot = self.values[if derivatives { derivative } else { state }];
        }
        Status::Ok
    }

    pub fn get_nominals(&mut self, out: &mut [f64]) -> Status {
        if let Err(status) =
            self.check_state_count(self.abi.named("GetNominalsOfContinuousStates"), out.len())
        {
            return status;
        }
        out.fill(1.0);
        Status::Ok
    }

    pub fn get_event_indicators(&mut self, n: usize) -> Status {
        if n == 0 {
            Status::Ok
        } else {
            self.fail(format!(
                "{}: ni = {n}, but {} has no event indicators",
                self.abi.named("GetEventIndicators"),
                self.entry.spec.model_name
            ))
        }
    }

    // ----- directional derivatives -----

    /// dv_unknown = J dv_known for J = d unknowns / d knowns: unknowns are outputs or
    /// state derivatives, knowns inputs or continuous states.
    pub fn get_directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let function = self.abi.named("GetDirectionalDerivative");
        if let Err(status) = self.check_derivative_arguments(function, unknowns, knowns, seed) {
            return status;
        }
        let unknowns: Vec<usize> = unknowns.iter().map(|&vr| vr as usize).collect();
        let knowns: Vec<usize> = knowns.iter().map(|&vr| vr as usize).collect();
        let asked = Directional {
            unknowns: &unknowns,
            knowns: &knowns,
            seed,
        };
        match self.model.directional_derivative(asked, out) {
            Ok(()) => Status::Ok,
            Err(error) => self.fail_model(function, error),
        }
    }

    /// fmi3GetAdjointDerivative: `out` = Jᵀ `seed`, with J the partial derivatives of
    /// the unknowns with respect to the knowns; one column of J per known.
    pub fn get_adjoint_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        out: &mut [f64],
    ) -> Status {
        let function = self.abi.named("GetAdjointDerivative");
        let unit_seeds = vec![0.0; knowns.len()];
        if let Err(status) =
            self.check_derivative_arguments(function, unknowns, knowns, &unit_seeds)
        {
            return status;
        }
        if let Some(s) = seed.iter().find(|s| !s.is_finite()) {
            return self.fail(format!("{function}: a seed is {s}, not finite"));
        }
        let unknowns: Vec<usize> = unknowns.iter().map(|&vr| vr as usize).collect();
        let mut column = vec![0.0; unknowns.len()];
        for (slot, &known) in out.iter_mut().zip(knowns) {
            let asked = Directional {
                unknowns: &unknowns,
                knowns: &[known as usize],
                seed: &[1.0],
            };
            let result = self.model.directional_derivative(asked, &mut column);
            if let Err(error) = result {
                return self.fail_model(function, error);
            }
            *slot = column.iter().zip(seed).map(|(j, s)| j * s).sum();
        }
        Status::Ok
    }

    /// The unknowns must be outputs or state derivatives, the knowns inputs or states,
    /// their seeds finite; the outputs are brought up to date for the derivative.
    fn check_derivative_arguments(
        &mut self,
        function: FunctionName,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
    ) -> Result<(), Status> {
        let spec = self.entry.spec;
        let is_state = |vr: usize| self.continuous.iter().any(|&(state, _)| state == vr);
        for &vr in unknowns {
            match spec.variable(vr) {
                Some(v) if v.var_type == VarType::Real
                    && (v.causality == Causality::Output || v.derivative_of.is_some()) => {}
                Some(v) => {
                    return Err(self.fail(format!(
                        "{function}: unknown \"{}\" (value reference {vr}) is neither an output nor a state derivative",
                        v.name
                    )))
                }
                None => return Err(self.fail(format!("{function}: unknown value reference {vr}"))),
            }
        }
        for (&vr, &s) in knowns.iter().zip(seed) {
            match spec.variable(vr) {
                Some(v) if v.var_type == VarType::Real
                    && (v.causality == Causality::Input || is_state(vr as usize)) =>
                {
                    if !s.is_finite() {
                        return Err(self.fail(format!("{function}: the seed of \"{}\" = {s} is not finite", v.name)));
                    }
                }
                Some(v) => {
                    return Err(self.fail(format!(
                        "{function}: known \"{}\" (value reference {vr}) is neither an input nor a continuous state",
                        v.name
                    )))
                }
                None => return Err(self.fail(format!("{function}: unknown value reference {vr}"))),
            }
        }
        self.refresh_outputs(function)
    }

    // ----- stepping -----

    #[inline]
    pub fn do_step(&mut self, current_communication_point: f64, step_size: f64) -> Status {
        let function = self.abi.named("DoStep");
        let tc = current_communication_point;
        let h = step_size;
        if !(h.is_finite() && h > 0.0) {
            return self.fail(format!(
                "{function}: communicationStepSize {h} must be positive and finite"
            ));
        }
        let tolerance = TIME_RELATIVE_TOLERANCE * self.time.abs().max(1.0);
        if !tc.is_finite() || (tc - self.time).abs() > tolerance {
            return self.fail(format!(
                "{function}: currentCommunicationPoint {tc} does not match the instance's time {}",
                self.time
            ));
        }
        let end = tc + h;
        if !end.is_finite() {
            return self.fail(format!("{function}: the step end {tc} + {h} is not finite"));
        }
        if let Some(stop) = self.stop_time {
            if end - stop > TIME_RELATIVE_TOLERANCE * stop.abs().max(1.0) {
                return self.fail(format!(
                    "{function}: the step to {end} passes the stop time {stop}"
                ));
            }
        }
        // Inputs with a derivative move along their ramp; check before committing.
        if self.slopes_active {
            for (i, variable) in self.entry.spec.variables.iter().enumerate() {
                let value = self.values[i] + h * self.input_slopes[i];
                if !value.is_finite() {
                    return self.fail(format!(
                        "{function}: input \"{}\" would leave the finite range over the step",
                        variable.name
                    ));
                }
            }
        }
        if let Err(error) = self.model.do_step(&self.values, &self.input_slopes, tc, h) {
            return self.fail_model(function, error);
        }
        self.statistics_current = false;
        if self.slopes_active {
            for (value, slope) in self.values.iter_mut().zip(&self.input_slopes) {
                *value += h * slope;
            }
        }
        self.time = end;
        // The outputs are computed when they are read (and checked finite then); the
        // state the step wrote the solver has checked.
        self.outputs_current = false;
        Status::Ok
    }

    /// Refuse outputs that overflowed (finite inputs and states far out of range can
    /// still give infinite forces): never report fmi2OK with a non-finite value.
    #[inline]
    fn check_finite(&mut self, function: impl Display) -> Result<(), Status> {
        if self.values.iter().all(|v| v.is_finite()) {
            return Ok(());
        }
        Err(self.refuse_non_finite(function))
    }

    #[cold]
    fn refuse_non_finite(&mut self, function: impl Display) -> Status {
        let spec = self.entry.spec;
        let name = spec
            .variables
            .iter()
            .zip(&self.values)
            .find(|(_, v)| !v.is_finite())
            .map_or("?", |(variable, _)| variable.name);
        self.fail(format!(
            "{function}: \"{name}\" is not finite: the parameters, inputs or state are out of range"
        ))
    }

    // ----- FMU state -----

    /// The model's GUID, as fmi2Instantiate checked it.
    pub fn guid(&self) -> &'static str {
        self.entry.guid()
    }

    /// Everything needed to continue from here bit-exactly.
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            guid: self.guid().to_string(),
            state: self.state,
            time: self.time,
            stop_time: self.stop_time,
            outputs_current: self.outputs_current,
            values: self.values.clone(),
            input_slopes: self.input_slopes.clone(),
            model_state: self.model.save_state(),
        }
    }

    /// Check a snapshot as strictly as set values and initialization are checked, and
    /// build the model it holds. Nothing of the instance changes; the message names
    /// the offending field or variable.
    pub fn admit(&self, snapshot: &Snapshot) -> Result<Box<dyn Model>, String> {
        let spec = self.entry.spec;
        let n = spec.variables.len();
        if snapshot.guid != self.guid() {
            return Err(format!(
                "the state belongs to the model with GUID {}, not {}",
                snapshot.guid,
                self.guid()
            ));
        }
        if snapshot.values.len() != n || snapshot.input_slopes.len() != n {
            return Err(format!(
                "the state holds {} values and {} input derivatives, expected {n} of each",
                snapshot.values.len(),
                snapshot.input_slopes.len()
            ));
        }
        if !snapshot.time.is_finite() {
            return Err(format!("the state's time {} is not finite", snapshot.time));
        }
        if let Some(stop) = snapshot.stop_time {
            let tolerance = TIME_RELATIVE_TOLERANCE * stop.abs().max(1.0);
            if !stop.is_finite() || snapshot.time - stop > tolerance {
                return Err(format!(
                    "the state's stopTime {stop} is not finite or lies before its time {}",
                    snapshot.time
                ));
            }
        }
        if snapshot.state == InstanceState::Fatal {
            return Err("the state is fatal; a fatal instance cannot continue".into());
        }
        let model_exchange_only = matches!(
            snapshot.state,
            InstanceState::EventMode | InstanceState::ContinuousTimeMode
        );
        let co_simulation_only = matches!(
            snapshot.state,
            InstanceState::StepComplete | InstanceState::StepFailed
        );
        let fits = match self.interface {
            Interface::ModelExchange => !co_simulation_only,
            Interface::CoSimulation => !model_exchange_only,
        };
        if !fits {
            return Err(format!(
                "the state is \"{}\", which a {:?} instance cannot be in",
                snapshot.state.name(),
                self.interface
            ));
        }
        for ((variable, &value), &slope) in spec
            .variables
            .iter()
            .zip(&snapshot.values)
            .zip(&snapshot.input_slopes)
        {
            let name = variable.name;
            if !value.is_finite() {
                return Err(format!("\"{name}\" = {value} in the state is not finite"));
            }
            if variable.var_type != VarType::Real && value.fract() != 0.0 {
                return Err(format!(
                    "\"{name}\" = {value} in the state is not an integer"
                ));
            }
            if !slope.is_finite() || (slope != 0.0 && variable.causality != Causality::Input) {
                return Err(format!(
                    "the derivative of \"{name}\" in the state ({slope}) is not finite or \
                     belongs to a variable that is not an input"
                ));
            }
        }
        let mut model = (self.entry.create)();
        model
            .restore_state(&snapshot.values, &snapshot.model_state)
            .map_err(|error| error.to_string())?;
        let needs_model = matches!(
            snapshot.state,
            InstanceState::StepComplete
                | InstanceState::StepFailed
                | InstanceState::Terminated
                | InstanceState::EventMode
                | InstanceState::ContinuousTimeMode
        );
        if needs_model && !model.initialized() {
            return Err(format!(
                "the state is \"{}\" but holds no initialized model",
                snapshot.state.name()
            ));
        }
        Ok(model)
    }

    /// Continue from a snapshot; a snapshot that [`Instance::admit`] refuses changes
    /// nothing. Outputs are recomputed from the restored state before they are read.
    pub fn restore(&mut self, function: &str, snapshot: &Snapshot) -> Status {
        let model = match self.admit(snapshot) {
            Ok(model) => model,
            Err(reason) => return self.refuse(format!("{function}: {reason}")),
        };
        self.model = model;
        self.values.copy_from_slice(&snapshot.values);
        self.input_slopes.copy_from_slice(&snapshot.input_slopes);
        self.slopes_active = self.input_slopes.iter().any(|&s| s != 0.0);
        self.state = snapshot.state;
        self.time = snapshot.time;
        self.stop_time = snapshot.stop_time;
        self.outputs_current = false;
        self.statistics_current = false;
        Status::Ok
    }

    /// Keep a new FMU state on the instance's books and hand out its address (a boxed
    /// snapshot does not move when the list grows).
    pub fn adopt_state(&mut self, snapshot: Snapshot) -> *mut Snapshot {
        let mut boxed = Box::new(snapshot);
        let pointer: *mut Snapshot = &mut *boxed;
        self.owned_states.push(boxed);
        pointer
    }

    /// The state at `pointer` if this instance made it and has not freed it.
    pub fn owned_state(&mut self, pointer: *const Snapshot) -> Option<&mut Snapshot> {
        self.owned_states
            .iter_mut()
            .find(|b| std::ptr::eq(&***b, pointer))
            .map(|b| &mut **b)
    }

    /// Free a state this instance made; false (and nothing freed) for any other pointer.
    pub fn free_state(&mut self, pointer: *const Snapshot) -> bool {
        match self
            .owned_states
            .iter()
            .position(|b| std::ptr::eq(&**b, pointer))
        {
            Some(i) => {
                self.owned_states.swap_remove(i);
                true
            }
            None => false,
        }
    }

    /// Log an error and return fmi2Error without changing the instance: for refused
    /// FMU states, which leave the instance as it was.
    pub fn refuse(&self, message: impl Display) -> Status {
        self.log(Status::Error, Category::Error, &message.to_string());
        Status::Error
    }

    /// fmi2GetRealOutputDerivatives: first derivatives of outputs only.
    pub fn get_output_derivatives(
        &mut self,
        function: &str,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Status {
        for (&vr, &order) in vrs.iter().zip(orders) {
            let (_, variable) = match self.lookup(vr, VarType::Real, function) {
                Ok(found) => found,
                Err(message) => return self.fail(message),
            };
            if variable.causality != Causality::Output {
                return self.fail(format!(
                    "{function}: \"{}\" is not an output",
                    variable.name
                ));
            }
            if order != 1 {
                return self.fail(format!(
                    "{function}: order {order} for \"{}\" is not provided (maxOutputDerivativeOrder=\"1\")",
                    variable.name
                ));
            }
        }
        // The realisation in force must be the one for the inputs set since.
        if let Err(status) = self.refresh_outputs(function) {
            return status;
        }
        let mut derivatives = vec![0.0; self.values.len()];
        if let Err(error) =
            self.model
                .output_derivatives(&self.values, &self.input_slopes, &mut derivatives)
        {
            return self.fail_model(function, error);
        }
        for (slot, &vr) in out.iter_mut().zip(vrs) {
            *slot = derivatives[vr as usize];
        }
        Status::Ok
    }

    pub fn last_successful_time(&self) -> f64 {
        self.time
    }

    /// fmi2Get*Status for kinds this FMU does not answer.
    pub fn status_not_available(&self, function: &str, kind: i32) -> Status {
        self.discard(&format!(
            "{function}: status kind {kind} is not provided by this synchronous FMU"
        ))
    }

    /// The mask check for functions this FMU exports but does not offer.
    pub fn unsupported(&mut self, function: &str, reason: &str) -> Status {
        self.fail(format!("{function}: {reason}"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::models::quarter_car::{vr, ENTRY};

    fn instance() -> Instance {
        Instance::new(
            &ENTRY,
            Abi::Fmi2,
            Interface::CoSimulation,
            Box::new(NoLog),
            false,
        )
    }

    fn initialized() -> Instance {
        let mut inst = instance();
        assert_eq!(
            inst.setup_experiment("fmi2SetupExperiment", 0.0, Some(1.0)),
            Status::Ok
        );
        inst.enter_initialization_mode();
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        inst
    }

    #[test]
    fn fixed_parameter_refused_after_initialization() {
        let mut inst = initialized();
        let status = inst.set(
            "fmi2SetReal",
            VarType::Real,
            &[vr::Ms as u32],
            &[300.0],
            |v| v,
        );
        assert_eq!(status, Status::Error);
        assert_eq!(inst.state(), InstanceState::Error);
    }

    #[test]
    fn non_physical_parameter_refused_at_exit_initialization() {
        let mut inst = instance();
        inst.enter_initialization_mode();
        assert_eq!(
            inst.set(
                "fmi2SetReal",
                VarType::Real,
                &[vr::Kt as u32],
                &[0.0],
                |v| v
            ),
            Status::Ok
        );
        assert_eq!(inst.exit_initialization_mode(), Status::Error);
    }

    #[test]
    fn step_checks_time_and_stop_time() {
        let mut inst = initialized();
        assert_eq!(inst.do_step(0.0, 0.5), Status::Ok);
        assert_eq!(inst.do_step(0.5 + 1e-12, 0.5), Status::Ok);
        assert!((inst.time() - 1.0).abs() < 1e-11);
        let mut late = initialized();
        assert_eq!(late.do_step(0.1, 0.1), Status::Error);
        let mut past = initialized();
        assert_eq!(past.do_step(0.0, 1.5), Status::Error);
    }

    #[test]
    fn failed_set_writes_nothing() {
        let mut inst = initialized();
        assert_eq!(inst.do_step(0.0, 0.01), Status::Ok);
        let read = |inst: &mut Instance, vrs: &[u32]| {
            let mut out = vec![f64::NAN; vrs.len()];
            let status = inst.get("fmi2GetReal", VarType::Real, vrs, &mut out, |v| v);
            assert_eq!(status, Status::Ok);
            out
        };
        let watched = [vr::zr as u32, vr::Fa as u32, vr::zs as u32];
        let before = read(&mut inst, &watched);
        // zr and Fa are settable; the third reference (an output) is not.
        let status = inst.set(
            "fmi2SetReal",
            VarType::Real,
            &[vr::zr as u32, vr::Fa as u32, vr::zs as u32],
            &[0.1, 50.0, 1.0],
            |v| v,
        );
        assert_eq!(status, Status::Error);
        assert_eq!(inst.state(), InstanceState::Error);
        // fmi2GetReal is allowed in the error state: nothing was written.
        assert_eq!(read(&mut inst, &watched), before);
    }

    /// A restored state whose parameters are finite and of the right sign but stiff
    /// beyond any suspension (its checksum made anew) is refused, naming the parameter,
    /// before any step could take unbounded time; a stiff but physical one steps on.
    #[test]
    fn a_restored_state_with_a_stiff_parameter_is_refused_by_name() {
        let mut source = initialized();
        for k in 0..5 {
            assert_eq!(source.do_step(k as f64 * 0.01, 0.01), Status::Ok);
        }
        for (kt, refused) in [(1e15, true), (1e20, true), (1e9, false)] {
            let mut snapshot = source.snapshot();
            snapshot.values[vr::Kt] = kt;
            let bytes = snapshot.to_bytes();
            let mut target = initialized();
            let admitted = Snapshot::from_bytes(&bytes, target.guid())
                .and_then(|snapshot| target.admit(&snapshot).map(|_| snapshot));
            match admitted {
                Err(reason) => {
                    assert!(refused, "Kt = {kt}: {reason}");
                    assert!(
                        reason.contains("Kt = ") && reason.contains("fastest motion"),
                        "{reason}"
                    );
                }
                Ok(snapshot) => {
                    assert!(!refused, "Kt = {kt} was accepted");
                    assert_eq!(target.restore("fmi2SetFMUstate", &snapshot), Status::Ok);
                    assert_eq!(target.do_step(target.time(), 0.01), Status::Ok);
                }
            }
        }
    }

    /// A small deterministic generator for the fuzz test (splitmix64).
    struct Mixer(u64);

    impl Mixer {
        fn next(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        }

        fn below(&mut self, n: usize) -> usize {
            (self.next() % n as u64) as usize
        }

        fn hostile(&mut self) -> f64 {
            // Non-finite, zero, negative, ordinary, and magnitudes that pass a sign
            // check but would make a plant stiff beyond any suspension.
            const CHOICES: [f64; 12] = [
                f64::NAN,
                f64::INFINITY,
                f64::NEG_INFINITY,
                0.0,
                -1.0,
                0.5,
                1.0,
                2.0,
                1e308,
                -1e-300,
                1e15,
                1e20,
            ];
            CHOICES[self.below(CHOICES.len())]
        }
    }

    fn mutate_numbers(numbers: &mut Vec<f64>, rng: &mut Mixer) {
        match rng.below(4) {
            0 if !numbers.is_empty() => {
                numbers.pop();
            }
            1 => numbers.push(rng.hostile()),
            _ if !numbers.is_empty() => {
                let i = rng.below(numbers.len());
                numbers[i] = rng.hostile();
            }
            _ => {}
        }
    }

    /// Length and CRC written again after a byte was changed, as an editor would.
    fn reseal(bytes: &mut [u8]) {
        let n = bytes.len();
        bytes[12..20].copy_from_slice(&(n as u64).to_le_bytes());
        let crc = crc32fast::hash(&bytes[..n - 4]);
        bytes[n - 4..].copy_from_slice(&crc.to_le_bytes());
    }

    /// Structure-aware fuzzing of restored states: edit fields (or bytes) of a real
    /// snapshot, reseal it, and restore it. Either it is refused and the instance is
    /// as it was, or it is accepted and a step then gives finite outputs or an error,
    /// never fmi2OK with a non-finite number.
    #[test]
    fn edited_snapshots_are_refused_or_continue_finitely() {
        let mut source = initialized();
        source.set_real_input_derivatives(&[vr::zr as u32], &[1], &[0.2]);
        for k in 0..5 {
            assert_eq!(source.do_step(k as f64 * 0.01, 0.01), Status::Ok);
        }
        let original = source.snapshot();
        let pristine = original.to_bytes();
        let mut rng = Mixer(17);
        let (mut refused, mut accepted) = (0, 0);
        for _ in 0..20_000 {
            let bytes = if rng.below(4) == 0 {
                let mut bytes = pristine.clone();
                let at = 20 + rng.below(bytes.len() - 24);
                bytes[at] = rng.next() as u8;
                reseal(&mut bytes);
                bytes
            } else {
                let mut s = original.clone();
                match rng.below(7) {
                    0 => s.time = rng.hostile(),
                    1 => s.stop_time = Some(rng.hostile()),
                    2 => s.outputs_current = !s.outputs_current,
                    3 => mutate_numbers(&mut s.values, &mut rng),
                    4 => mutate_numbers(&mut s.input_slopes, &mut rng),
                    5 => mutate_numbers(&mut s.model_state, &mut rng),
                    _ => {
                        s.state = InstanceState::ALL[rng.below(InstanceState::ALL.len())];
                    }
                }
                s.to_bytes()
            };
            let mut target = initialized();
            let before = target.snapshot();
            let admitted = Snapshot::from_bytes(&bytes, target.guid())
                .and_then(|snapshot| target.admit(&snapshot).map(|_| snapshot));
            let snapshot = match admitted {
                Ok(snapshot) => snapshot,
                Err(reason) => {
                    assert!(!reason.is_empty());
                    assert_eq!(target.snapshot(), before);
                    refused += 1;
                    continue;
                }
            };
            accepted += 1;
            assert_eq!(target.restore("fmi2SetFMUstate", &snapshot), Status::Ok);
            let time = target.time();
            let step = target.do_step(time, 0.01);
            let mut out = vec![0.0; 10];
            let outputs: Vec<u32> = (vr::zs..=vr::tire_force).map(|i| i as u32).collect();
            let read = target.get("fmi2GetReal", VarType::Real, &outputs, &mut out, |v| v);
            if step == Status::Ok
                && read == Status::Ok
                && target.state() == InstanceState::StepComplete
            {
                assert!(
                    out.iter().all(|v| v.is_finite()),
                    "{snapshot:?} gave {out:?}"
                );
            }
        }
        assert!(
            refused > 5_000 && accepted > 1_000,
            "{refused} refused, {accepted} accepted"
        );
    }
}
