//! `suspension analyze --model HalfCar|FullCar`: paper 1's analyses of any linear model
//! but the quarter car (whose report keeps its own layout), with the same options and
//! the same JSON keys.

use super::analyze::{
    complex_pair, eigenvalue_text, finish, matrix_text, number, parse_options, polynomial,
    rank_sections, rows, stability_text, Options, Sci,
};
use super::CliError;
use crate::analysis::linear::Rank;
use crate::analysis::plant::{analyze as run_analysis, bode, split_corner, PlantAnalysis};
use crate::analysis::quarter_car::Stability;
use crate::fmu::{Causality, VarType};
use crate::models::ModelEntry;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;

/// The parameter values with the `--param` overrides, and the other options.
pub(super) fn parse(entry: &ModelEntry, args: &[String]) -> Result<(Vec<f64>, Options), CliError> {
    let spec = entry.spec;
    let settable: Vec<&str> = spec
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Parameter && v.var_type == VarType::Real)
        .map(|v| v.name)
        .collect();
    let mut values = spec.start_values();
    let options = parse_options(args, |name, text| {
        let Some(vr) = spec
            .variables
            .iter()
            .position(|v| v.name == name && settable.contains(&name))
        else {
            return Err(CliError::usage(format!(
                "--param: unknown parameter \"{name}\" of {} (expected one of {})",
                spec.model_name,
                settable.join(", ")
            )));
        };
        values[vr] = number(&format!("--param {name}"), text)?;
        Ok(())
    })?;
    Ok((values, options))
}

pub fn analyze(entry: &'static ModelEntry, args: &[String]) -> Result<String, CliError> {
    let (values, options) = parse(entry, args)?;
    let analysis =
        run_analysis(entry, &values).map_err(|e| CliError::usage(format!("--param {e}")))?;
    let csv = options.bode_csv(|frequencies| bode_csv(&analysis, frequencies))?;
    finish(&options, || report(&analysis), || to_json(&analysis), csv)
}

fn bode_csv(analysis: &PlantAnalysis, frequencies: &[f64]) -> Result<String, CliError> {
    let points = bode(analysis, frequencies).map_err(|e| CliError::usage(e.to_string()))?;
    let mut csv = String::from("frequency_hz");
    for (name, _, _, _) in &analysis.transfer_functions {
        let _ = write!(csv, ",{name}_magnitude_db,{name}_phase_deg");
    }
    csv.push('\n');
    for (f, responses) in frequencies.iter().zip(points) {
        let _ = write!(csv, "{f:?}");
        for (magnitude, phase) in responses {
            let _ = write!(csv, ",{magnitude:?},{phase:?}");
        }
        csv.push('\n');
    }
    Ok(csv)
}

fn rank_json(set: &[(String, Rank)], states: usize) -> Value {
    let mut map = Map::new();
    for (name, r) in set {
        map.insert(
            name.clone(),
            json!({
                "rank": r.rank,
                "full_rank": r.rank == states,
                "singular_values": r.singular_values,
                "tolerance": r.tolerance,
            }),
        );
    }
    Value::Object(map)
}

/// The static deflections: the deflection outputs at rest under gravity.
fn static_deflections(a: &PlantAnalysis) -> impl Iterator<Item = &(&'static str, f64)> {
    a.static_outputs
        .iter()
        .filter(|(name, _)| split_corner(name).0.ends_with("_defl"))
}

fn to_json(a: &PlantAnalysis) -> Value {
    let r = &a.realisation;
    let n = r.a.nrows();
    let mut parameters = Map::new();
    for (name, value) in &a.parameters {
        parameters.insert(name.to_string(), json!(value));
    }
    let mut tfs = Map::new();
    let mut dc = Map::new();
    for (name, _, _, tf) in &a.transfer_functions {
        tfs.insert(name.clone(), json!({"num": tf.num, "den": tf.den}));
        dc.insert(name.clone(), json!(tf.dc_gain()));
    }
    let motions: Vec<&str> = r
        .mechanics
        .as_ref()
        .map_or(Vec::new(), |m| m.motions.iter().map(|m| m.name).collect());
    let mut deflections = Map::new();
    for (name, value) in static_deflections(a) {
        deflections.insert(format!("{name}_m"), json!(value));
    }
    json!({
        "model": a.model,
        "parameters": parameters,
        "states": a.states,
        "inputs": a.inputs,
        "outputs": a.outputs,
        "A": rows(&r.a),
        "B": rows(&r.b),
        "C": rows(&r.c),
        "D": rows(&r.d),
        "E": rows(&r.e),
        "eigenvalues": a.eigenvalues.iter().map(complex_pair).collect::<Vec<_>>(),
        "modes": a.modes.iter().map(|m| json!({
            "name": m.name,
            "natural_frequency_hz": m.natural_frequency_hz,
            "damped_frequency_hz": m.damped_frequency_hz,
            "damping_ratio": m.damping_ratio,
            "oscillatory": m.oscillatory,
            "eigenvalues": m.eigenvalues.iter().map(complex_pair).collect::<Vec<_>>(),
            "participation": motions.iter().zip(&m.participation).map(|(k, v)| (k.to_string(), json!(v))).collect::<Map<_, _>>(),
        })).collect::<Vec<_>>(),
        "stable": a.stability == Stability::AsymptoticallyStable,
        "stability": a.stability.describe(),
        "largest_real_part": a.largest_real_part,
        "controllability": rank_json(&a.controllability, n),
        "observability": rank_json(&a.observability, n),
        "transfer_functions": tfs,
        "dc_gain": dc,
        "static_deflection": deflections,
    })
}

fn report(a: &PlantAnalysis) -> String {
    let mut out = String::new();
    let r = &a.realisation;
    let n = r.a.nrows();
    let _ = writeln!(
        out,
        "{} (paper 1's analyses): x' = A x + B u, y = C x + D u + E u'\n",
        a.model
    );
    let _ = write!(out, "parameters:");
    for (name, value) in &a.parameters {
        let _ = write!(out, "  {name} = {value}");
    }
    out.push_str("\n\n");
    let states: Vec<&str> = a.states.iter().map(|s| s.as_str()).collect();
    matrix_text(&mut out, "A", &r.a, &states, &states);
    matrix_text(&mut out, "B", &r.b, &states, &a.inputs);
    if r.e.iter().any(|v| *v != 0.0) {
        let _ = writeln!(out, "(C, D and E in --json: {} outputs)\n", a.outputs.len());
    }
    eigenvalue_text(&mut out, &a.eigenvalues);
    let _ = writeln!(
        out,
        "\nmodes (named by the motion with the largest share of the kinetic energy):\n  {:<14} {:>16} {:>15} {:>13} {:>8}",
        "mode", "natural f [Hz]", "damped f [Hz]", "damping ratio", "share"
    );
    for m in &a.modes {
        let share = m.participation.iter().fold(0.0, |x: f64, y| x.max(*y));
        let _ = writeln!(
            out,
            "  {:<14} {:>16.4} {:>15.4} {:>13.4} {:>8.3}{}",
            m.name,
            m.natural_frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio,
            share,
            if m.oscillatory {
                ""
            } else if m.natural_frequency_hz == 0.0 {
                "  (rigid-body motion: nothing restores it)"
            } else {
                "  (overdamped: real eigenvalues)"
            }
        );
    }
    stability_text(&mut out, &a.stability, a.largest_real_part);
    let sets = [&a.controllability, &a.observability];
    rank_sections(&mut out, sets, n, |out, name, rank, verdict| {
        let _ = writeln!(out, "  {name:<40} rank {:>2}/{n}  {verdict}", rank.rank);
    });
    let _ = writeln!(
        out,
        "\ntransfer functions (num / den, den monic) and DC gains:"
    );
    for (name, _, _, tf) in &a.transfer_functions {
        let _ = writeln!(
            out,
            "  {name}:\n    num: {}\n    DC gain: {}",
            polynomial(&tf.num),
            Sci(tf.dc_gain())
        );
    }
    if let Some((_, _, _, first)) = a.transfer_functions.first() {
        let _ = writeln!(out, "  (common denominator: {})", polynomial(&first.den));
    }
    let _ = writeln!(
        out,
        "\nstatic deflections under gravity (from unloaded springs; negative = compressed):"
    );
    for (name, value) in static_deflections(a) {
        let _ = writeln!(out, "  {name:<16} {value:.6} m");
    }
    out
}
