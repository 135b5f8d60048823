//! The FMU contract: what every plant promises the FMI layer and what the model
//! description declares. Owns the variable table and its roles ([`variable`]), the
//! unit catalogue, the GUID computed from a table, the log categories and capability
//! flags, the [`Model`] trait and [`ModelError`]. It knows no plant and no C type.

#![forbid(unsafe_code)]

pub mod capabilities;
pub mod guid;
pub mod logging;
pub mod units;
pub mod variable;

pub use capabilities::{Capabilities, CAPABILITIES};
pub use variable::row_named;
pub use variable::{
    access_table, Access, Capability, Causality, CornerParameter, CornerPart, DefaultExperiment,
    Initial, ModalFigure, ModelSpec, Role, Statistic, UnitDef, VarType, Variability, Variable,
};

use std::fmt;

/// A directional derivative asked of a model: of the unknowns (outputs or state
/// derivatives) with respect to the knowns (inputs or continuous states) along
/// `seed`, one entry per known; value references the FMI layer has checked.
#[derive(Debug, Clone, Copy)]
pub struct Directional<'a> {
    pub unknowns: &'a [usize],
    pub knowns: &'a [usize],
    pub seed: &'a [f64],
}

/// Why a model refused a request; `variable` names the culprit when there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError {
    pub variable: Option<&'static str>,
    pub message: String,
}

impl ModelError {
    pub fn new(message: impl Into<String>) -> Self {
        ModelError {
            variable: None,
            message: message.into(),
        }
    }

    pub fn for_variable(variable: &'static str, message: impl Into<String>) -> Self {
        ModelError {
            variable: Some(variable),
            message: message.into(),
        }
    }
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.variable {
            Some(name) => write!(f, "{name}: {}", self.message),
            None => f.write_str(&self.message),
        }
    }
}

impl std::error::Error for ModelError {}

/// The behaviour the generic FMI layer needs from a plant.
///
/// `values` holds one entry per variable of the model's table, indexed by value
/// reference; `input_slopes` holds the first time derivative set for each input
/// (zero elsewhere). The FMI layer owns both; the model owns its internal state.
pub trait Model: Send {
    /// Check the parameters and take the initial state from them at `time`; called at
    /// fmi2ExitInitializationMode (and for outputs read during initialization). On
    /// error nothing is changed.
    fn initialize(&mut self, values: &mut [f64], time: f64) -> Result<(), ModelError>;

    /// Advance the internal state over `[t, t + h]`, the inputs starting at their
    /// current values and changing at `input_slopes` (zero-order hold when all
    /// slopes are zero). On error the state is unchanged.
    fn do_step(
        &mut self,
        values: &[f64],
        input_slopes: &[f64],
        t: f64,
        h: f64,
    ) -> Result<(), ModelError>;

    /// Write the outputs for the current state and inputs (calculated parameters are
    /// written once, by [`Model::initialize`]); whether every value written is finite,
    /// so that the caller checks what was written and nothing else.
    fn update_outputs(&mut self, values: &mut [f64], input_slopes: &[f64]) -> bool;

    /// Write the computed locals (a plant's continuous states and their derivatives,
    /// which Model Exchange reads and Co-Simulation seldom does) for the current state
    /// and inputs: apart from the outputs, so that a step's outputs do not pay for them;
    /// whether every value written is finite.
    fn update_locals(&mut self, values: &mut [f64], input_slopes: &[f64]) -> bool {
        let _ = (values, input_slopes);
        true
    }

    /// First time derivatives of the outputs, written at the outputs' value references
    /// of `out` (same length as `values`), from the state equations and input slopes.
    fn output_derivatives(
        &self,
        values: &[f64],
        input_slopes: &[f64],
        out: &mut [f64],
    ) -> Result<(), ModelError>;

    /// The internal state as numbers, enough to continue bit-exactly.
    fn save_state(&self) -> Vec<f64>;

    /// Take back a state from [`Model::save_state`] for the parameters in `values`,
    /// checking it as strictly as initialization checks parameters (the numbers may
    /// come from a blob someone edited).
    fn restore_state(&mut self, values: &[f64], saved: &[f64]) -> Result<(), ModelError>;

    /// Whether initialization has checked the parameters and set up the state.
    fn initialized(&self) -> bool;

    /// Why this model, as initialized, cannot run under Model Exchange (`None`: it
    /// can); asked at the end of initialization, so the importer learns before it
    /// integrates anything.
    fn model_exchange_refusal(&self) -> Option<ModelError> {
        None
    }

    /// Model Exchange: the continuous states, in the table order of the state rows
    /// (empty before initialization and for a model without states).
    fn continuous_states(&self) -> &[f64] {
        &[]
    }

    /// Model Exchange: take these continuous states from the integrator (as many as
    /// [`Model::continuous_states`] gives). On error nothing changes.
    fn set_continuous_states(&mut self, x: &[f64]) -> Result<(), ModelError> {
        if x.is_empty() {
            Ok(())
        } else {
            Err(ModelError::new("this model has no continuous states"))
        }
    }

    /// Model Exchange: the independent variable is now `time` (for models that read it).
    fn set_time(&mut self, time: f64) {
        let _ = time;
    }

    /// Write the running statistics into `values` (outputs `rms_*` and `max_*`: they
    /// are computed only when read, so a run that never reads them never pays).
    fn write_statistics(&mut self, values: &mut [f64]) -> Result<(), ModelError> {
        let _ = values;
        Ok(())
    }

    /// Model Exchange: the importer accepted its integration up to `time` with the
    /// inputs in `values` (for models that accumulate along the run).
    fn completed_integrator_step(&mut self, values: &[f64], time: f64) -> Result<(), ModelError> {
        let _ = (values, time);
        Ok(())
    }

    /// Directional derivative: `out[i]` = sum over j of d unknown_i / d known_j times
    /// `seed[j]` ([`Directional`]).
    fn directional_derivative(&self, ask: Directional, out: &mut [f64]) -> Result<(), ModelError> {
        let _ = (ask, out);
        Err(ModelError::new(
            "this model gives no directional derivatives",
        ))
    }

    /// Tunable parameters changed after initialization: `current` holds the values in
    /// force, `tuned` the same with the new parameter values. Check them as
    /// initialization does, keep the physical state continuous, and update the
    /// calculated parameters in `tuned`. On error nothing changes.
    fn retune(&mut self, current: &[f64], tuned: &mut [f64]) -> Result<(), ModelError> {
        let _ = (current, tuned);
        Err(ModelError::new("this model has no tunable parameters"))
    }
}

/// The "initialized" marker that saved model states begin with: exactly 0 or 1.
pub fn saved_flag(value: f64) -> Result<bool, ModelError> {
    match value {
        0.0 => Ok(false),
        1.0 => Ok(true),
        other => Err(ModelError::new(format!(
            "the saved model state's initialized flag is {other}, not 0 or 1"
        ))),
    }
}

/// Refuse a saved model state with a non-finite number, naming it.
pub fn check_saved_finite(names: &[&str], saved: &[f64]) -> Result<(), ModelError> {
    match names.iter().zip(saved).find(|(_, v)| !v.is_finite()) {
        Some((name, value)) => Err(ModelError::new(format!(
            "the saved model state's {name} = {value} is not finite"
        ))),
        None => Ok(()),
    }
}
