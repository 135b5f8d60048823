//! `suspension_fmu._native`: the Python binding of the core crate. Thin on purpose:
//! each function checks its arguments through the core, runs the core's code with the
//! GIL released, and hands back plain values, tables as (columns, little-endian f64
//! bytes) that the Python package turns into numpy arrays and DataFrames.
//!
//! Errors: a refusal becomes `suspension_fmu.SuspensionError` (a `ValueError`) with
//! the parameter it names; a panic is caught here and becomes a `RuntimeError`, so no
//! panic crosses into Python.

use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;
use pyo3::types::{PyBytes, PyDict, PyList};
use std::panic::{catch_unwind, AssertUnwindSafe};
use suspension_fmu::analysis::plant;
use suspension_fmu::analysis::random_road::{class_density, velocity_intensity};
use suspension_fmu::analysis::sweep::{self, Axis};
use suspension_fmu::fmu::{Causality, VarType};
use suspension_fmu::models::MODELS;
use suspension_fmu::simulation::{self, metrics, Experiment, RunError};

/// A refusal from the core, or a caught panic.
enum Failure {
    Refused(RunError),
    Panicked(String),
}

impl From<RunError> for Failure {
    fn from(error: RunError) -> Self {
        Failure::Refused(error)
    }
}

type Outcome<T> = Result<T, Failure>;

/// Run `work` without the GIL, catching a panic.
fn guarded<T: Send>(py: Python<'_>, work: impl FnOnce() -> Outcome<T> + Send) -> PyResult<T> {
    let outcome = py.detach(|| match catch_unwind(AssertUnwindSafe(work)) {
        Ok(result) => result,
        Err(payload) => {
            let text = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".to_string());
            Err(Failure::Panicked(text))
        }
    });
    outcome.map_err(|failure| raise(py, failure))
}

/// The Python exception for `failure`.
fn raise(py: Python<'_>, failure: Failure) -> PyErr {
    match failure {
        Failure::Panicked(text) => PyRuntimeError::new_err(format!(
            "suspension_fmu internal error (a bug; please report it): {text}"
        )),
        Failure::Refused(error) => {
            let made = py
                .import("suspension_fmu._errors")
                .and_then(|module| module.getattr("SuspensionError"))
                .and_then(|class| class.call1((error.message.clone(), error.parameter.clone())));
            match made {
                Ok(exception) => PyErr::from_value(exception),
                Err(import_failed) => import_failed,
            }
        }
    }
}

/// A table as (columns, row-major f64 bytes, native byte order).
type TableBytes = (Vec<String>, Py<PyBytes>);

fn table_bytes(py: Python<'_>, columns: Vec<String>, values: &[f64]) -> TableBytes {
    let bytes: Vec<u8> = values.iter().flat_map(|v| v.to_ne_bytes()).collect();
    (columns, PyBytes::new(py, &bytes).unbind())
}

/// Every model's identifier, in registry order.
#[pyfunction]
fn models() -> Vec<&'static str> {
    MODELS.iter().map(|e| e.spec.model_identifier).collect()
}

fn causality_name(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::CalculatedParameter => "calculatedParameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// The variable table of `model`: one dict per variable, in value-reference order.
#[pyfunction]
fn variables<'py>(py: Python<'py>, model: &str) -> PyResult<Bound<'py, PyList>> {
    let entry = simulation::model(model).map_err(|e| raise(py, e.into()))?;
    let list = PyList::empty(py);
    for (vr, v) in entry.spec.variables.iter().enumerate() {
        let row = PyDict::new(py);
        row.set_item("name", v.name)?;
        row.set_item("value_reference", vr)?;
        row.set_item("causality", causality_name(v.causality))?;
        row.set_item("variability", format!("{:?}", v.variability).to_lowercase())?;
        row.set_item(
            "type",
            match v.var_type {
                VarType::Real => "Real",
                VarType::Integer => "Integer",
                VarType::Boolean => "Boolean",
            },
        )?;
        row.set_item("start", v.start)?;
        row.set_item("unit", v.unit.unwrap_or(""))?;
        row.set_item("description", v.description)?;
        list.append(row)?;
    }
    Ok(list)
}

/// A native run (see `suspension_fmu.simulate`).
#[pyfunction]
#[allow(clippy::too_many_arguments)] // Python's keyword arguments, one by one
fn simulate(
    py: Python<'_>,
    model: String,
    parameters: Vec<(String, f64)>,
    road: Option<Vec<(String, f64)>>,
    inputs: Vec<(String, Vec<f64>)>,
    held: Vec<String>,
    times: Vec<f64>,
    outputs: Vec<String>,
) -> PyResult<TableBytes> {
    let experiment = Experiment {
        model,
        parameters,
        road,
        inputs,
        held,
        times,
        outputs,
    };
    let table = guarded(py, || Ok(simulation::run(&experiment)?))?;
    Ok(table_bytes(py, table.columns, &table.values))
}

/// A campaign's run: one design on one road (the road model's parameters, or a
/// profile given as sampled road inputs), every output left unrecorded.
fn on_road(
    model: String,
    parameters: Vec<(String, f64)>,
    road: Option<Vec<(String, f64)>>,
    inputs: Vec<(String, Vec<f64>)>,
    times: Vec<f64>,
) -> Experiment {
    Experiment {
        model,
        parameters,
        road,
        inputs,
        times,
        outputs: Vec::new(),
        ..Experiment::default()
    }
}

/// Check a run as `simulate` would and initialize it, without stepping: how a
/// campaign checks every design before it sends any work.
#[pyfunction]
fn check_run(
    py: Python<'_>,
    model: String,
    parameters: Vec<(String, f64)>,
    road: Option<Vec<(String, f64)>>,
    inputs: Vec<(String, Vec<f64>)>,
    times: Vec<f64>,
) -> PyResult<()> {
    let experiment = on_road(model, parameters, road, inputs, times);
    guarded(py, || {
        simulation::Simulation::start(&experiment)?;
        Ok(())
    })
}

/// The campaign figures of one design (see `suspension_fmu.campaign`).
#[pyfunction]
fn design_metrics<'py>(
    py: Python<'py>,
    model: String,
    parameters: Vec<(String, f64)>,
    road: Option<Vec<(String, f64)>>,
    inputs: Vec<(String, Vec<f64>)>,
    times: Vec<f64>,
) -> PyResult<Bound<'py, PyDict>> {
    let experiment = on_road(model, parameters, road, inputs, times);
    let figures = guarded(py, || Ok(metrics::measure(&experiment)?))?;
    let dict = PyDict::new(py);
    for (name, value) in figures {
        dict.set_item(name, value)?;
    }
    Ok(dict)
}

/// The JSON of `suspension analyze ... --json`, as Python objects.
#[pyfunction]
fn analyze_json(py: Python<'_>, args: Vec<String>) -> PyResult<Py<PyAny>> {
    let value = guarded(py, || {
        let mut full = vec!["analyze".to_string()];
        full.extend(args);
        full.push("--json".to_string());
        let text = suspension_fmu::cli::run(&full).map_err(|e| refusal_of(&e.message))?;
        serde_json::from_str::<serde_json::Value>(&text).map_err(|e| {
            Failure::Panicked(format!("suspension analyze wrote JSON it cannot read: {e}"))
        })
    })?;
    to_python(py, &value)
}

/// The CLI's refusal as a [`RunError`]: `--param NAME: reason` names NAME.
fn refusal_of(message: &str) -> RunError {
    let message = message.trim_end();
    match message
        .strip_prefix("--param ")
        .and_then(|rest| rest.split_once(": "))
    {
        Some((name, reason)) if !name.contains(' ') => RunError {
            parameter: Some(name.to_string()),
            message: reason.to_string(),
        },
        _ => RunError {
            parameter: None,
            message: message.to_string(),
        },
    }
}

fn to_python(py: Python<'_>, value: &serde_json::Value) -> PyResult<Py<PyAny>> {
    use serde_json::Value;
    Ok(match value {
        Value::Null => py.None(),
        Value::Bool(b) => b.into_pyobject(py)?.to_owned().into_any().unbind(),
        Value::Number(n) => match (n.as_i64(), n.as_f64()) {
            (Some(i), _) if !n.is_f64() => i.into_pyobject(py)?.into_any().unbind(),
            (_, Some(f)) => f.into_pyobject(py)?.into_any().unbind(),
            _ => py.None(),
        },
        Value::String(s) => s.into_pyobject(py)?.into_any().unbind(),
        Value::Array(items) => {
            let list = PyList::empty(py);
            for item in items {
                list.append(to_python(py, item)?)?;
            }
            list.into_any().unbind()
        }
        Value::Object(map) => {
            let dict = PyDict::new(py);
            for (key, item) in map {
                dict.set_item(key, to_python(py, item)?)?;
            }
            dict.into_any().unbind()
        }
    })
}

/// Magnitude [dB] and phase [deg] of every transfer function of a linear model at
/// `frequencies` [Hz].
#[pyfunction]
fn frequency_response(
    py: Python<'_>,
    model: String,
    parameters: Vec<(String, f64)>,
    frequencies: Vec<f64>,
) -> PyResult<TableBytes> {
    let (columns, values) = guarded(py, || {
        let entry = simulation::model(&model)?;
        let values = simulation::parameter_values(entry, &parameters)?;
        if let Some(bad) = frequencies.iter().find(|f| !(f.is_finite() && **f >= 0.0)) {
            return Err(RunError {
                parameter: Some("frequencies".into()),
                message: format!("frequencies: {bad} Hz is not a finite frequency >= 0"),
            }
            .into());
        }
        let analysis = plant::analyze(entry, &values).map_err(|e| RunError {
            parameter: None,
            message: e.0,
        })?;
        let points = plant::bode(&analysis, &frequencies).map_err(|e| RunError {
            parameter: None,
            message: e.to_string(),
        })?;
        let mut columns = vec!["frequency_hz".to_string()];
        for (name, _, _, _) in &analysis.transfer_functions {
            columns.push(format!("{name}_magnitude_db"));
            columns.push(format!("{name}_phase_deg"));
        }
        let mut table = Vec::with_capacity(columns.len() * frequencies.len());
        for (f, responses) in frequencies.iter().zip(points) {
            table.push(*f);
            for (magnitude, phase) in responses {
                table.push(magnitude);
                table.push(phase);
            }
        }
        Ok((columns, table))
    })?;
    Ok(table_bytes(py, columns, &values))
}

/// The exact random-road figures of every design on a grid (see `suspension_fmu.sweep`).
#[pyfunction]
fn sweep_grid(
    py: Python<'_>,
    model: String,
    parameters: Vec<(String, f64)>,
    grid: Vec<(String, Vec<f64>)>,
    road_class: char,
    speed: f64,
) -> PyResult<TableBytes> {
    let (columns, values) = guarded(py, || {
        let entry = simulation::model(&model)?;
        let refuse = |parameter: &str, message: String| RunError {
            parameter: Some(parameter.to_string()),
            message,
        };
        let Some(realise) = entry.realise else {
            return Err(refuse(
                "model",
                format!("{model} is not a linear plant; sweeps need one"),
            )
            .into());
        };
        let base = simulation::parameter_values(entry, &parameters)?;
        let density = class_density(road_class.to_ascii_uppercase()).ok_or_else(|| {
            refuse(
                "road",
                format!("road class \"{road_class}\" is not one of ISO 8608's A to H"),
            )
        })?;
        if !(speed.is_finite() && speed > 0.0) {
            return Err(refuse(
                "speed",
                format!("speed = {speed} m/s must be positive and finite"),
            )
            .into());
        }
        let mut axes = Vec::new();
        for (name, values) in &grid {
            let vr = entry
                .spec
                .variables
                .iter()
                .position(|v| {
                    v.name == name
                        && v.causality == Causality::Parameter
                        && v.var_type == VarType::Real
                })
                .ok_or_else(|| {
                    refuse(
                        name,
                        format!("\"{name}\" is not a real parameter of {model}"),
                    )
                })?;
            if values.is_empty() {
                return Err(refuse(name, format!("the grid gives {name} no values")).into());
            }
            if let Some(bad) = values.iter().find(|v| !v.is_finite()) {
                return Err(refuse(name, format!("{name} = {bad} is not finite")).into());
            }
            axes.push(Axis {
                vr,
                values: values.clone(),
            });
        }
        let figures = sweep::figures(entry.spec);
        let rows: Vec<usize> = figures.iter().map(|(_, r)| *r).collect();
        let q = velocity_intensity(density, speed);
        let results = sweep::run(entry.spec, realise, &base, &axes, &rows, q, speed).map_err(
            |(index, e)| {
                let values = sweep::design(&base, &axes, index);
                let described: Vec<String> = grid
                    .iter()
                    .zip(&axes)
                    .map(|((name, _), axis)| format!("{name} = {}", values[axis.vr]))
                    .collect();
                RunError {
                    parameter: grid.first().map(|(n, _)| n.clone()),
                    message: format!("the design {}: {e}", described.join(", ")),
                }
            },
        )?;
        let mut columns: Vec<String> = grid.iter().map(|(n, _)| n.clone()).collect();
        columns.extend(figures.iter().map(|(n, _)| n.clone()));
        let mut table = Vec::with_capacity(columns.len() * results.len());
        for (index, figures) in results.iter().enumerate() {
            let values = sweep::design(&base, &axes, index);
            table.extend(axes.iter().map(|a| values[a.vr]));
            table.extend(figures.iter().copied());
        }
        Ok((columns, table))
    })?;
    Ok(table_bytes(py, columns, &values))
}

/// A panic inside the boundary: the test that no panic crosses into Python calls it.
#[pyfunction]
fn panic_inside_the_boundary(py: Python<'_>) -> PyResult<()> {
    guarded(py, || -> Outcome<()> {
        panic!("the panic boundary's own test")
    })
}

#[pymodule]
fn _native(module: &Bound<'_, PyModule>) -> PyResult<()> {
    module.add_function(wrap_pyfunction!(models, module)?)?;
    module.add_function(wrap_pyfunction!(variables, module)?)?;
    module.add_function(wrap_pyfunction!(simulate, module)?)?;
    module.add_function(wrap_pyfunction!(check_run, module)?)?;
    module.add_function(wrap_pyfunction!(design_metrics, module)?)?;
    module.add_function(wrap_pyfunction!(analyze_json, module)?)?;
    module.add_function(wrap_pyfunction!(frequency_response, module)?)?;
    module.add_function(wrap_pyfunction!(sweep_grid, module)?)?;
    module.add_function(wrap_pyfunction!(panic_inside_the_boundary, module)?)?;
    Ok(())
}
