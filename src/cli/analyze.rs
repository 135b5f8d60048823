//! `suspension analyze`: paper 1's analyses for a parameter set, as a readable report,
//! as JSON, and as Bode CSV.

use super::CliError;
use crate::analysis::linear::{Rank, C64};
use crate::analysis::quarter_car::{
    a_matrix, analyze as run_analysis, b_matrix, bode, c_matrix, d_matrix, log_frequencies,
    Analysis, Stability, TRANSFER_FUNCTIONS,
};
use crate::models::quarter_car::equations::{
    Parameters, INPUTS, INPUT_NAMES, OUTPUTS, OUTPUT_NAMES, STATES, STATE_NAMES,
};
use crate::models::{find, ModelEntry, MODELS};
use nalgebra::DMatrix;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;
use std::path::PathBuf;

const PARAMETER_NAMES: [&str; 6] = ["Ms", "Mu", "Ks", "Bs", "Kt", "Bt"];

/// The options every model's analysis takes besides its parameters.
#[derive(Debug)]
pub(super) struct Options {
    pub(super) json: bool,
    pub(super) bode: Option<PathBuf>,
    pub(super) fmin: f64,
    pub(super) fmax: f64,
    pub(super) points: usize,
}

impl Options {
    /// The Bode CSV `csv` writes over the options' frequencies, when --bode asks for it.
    pub(super) fn bode_csv(
        &self,
        csv: impl FnOnce(&[f64]) -> Result<String, CliError>,
    ) -> Result<Option<String>, CliError> {
        let frequencies = || log_frequencies(self.fmin, self.fmax, self.points);
        self.bode.as_ref().map(|_| csv(&frequencies())).transpose()
    }
}

/// Parse `--param NAME=VALUE` (handed to `param`), `--json` and the Bode options,
/// checking them all before any work starts.
pub(super) fn parse_options(
    args: &[String],
    mut param: impl FnMut(&str, &str) -> Result<(), CliError>,
) -> Result<Options, CliError> {
    let mut options = Options {
        json: false,
        bode: None,
        fmin: 0.1,
        fmax: 100.0,
        points: 400,
    };
    const TAKES_VALUE: [&str; 5] = ["--param", "--bode", "--fmin", "--fmax", "--points"];
    // Every option of `analyze`, for the hint: the ones taken out before these too.
    let known = [
        &["--model", "--json"][..],
        &TAKES_VALUE,
        &super::analyze_road::OPTIONS,
        &super::analyze_lqr::OPTIONS,
    ]
    .concat()
    .join(", ");
    let mut given: Vec<&str> = Vec::new();
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        if arg == "--json" {
            options.json = true;
            continue;
        }
        if !TAKES_VALUE.contains(&arg.as_str()) {
            return Err(CliError::usage(format!(
                "analyze: unknown argument \"{arg}\" (expected {known}; see --help)"
            )));
        }
        let Some(value) = iter.next().filter(|v| !v.starts_with("--")) else {
            return Err(CliError::usage(format!("{arg} needs a value")));
        };
        match arg.as_str() {
            "--param" => {
                let (name, text) = value.split_once('=').ok_or_else(|| {
                    CliError::usage(format!("--param {value}: expected NAME=VALUE"))
                })?;
                if given.contains(&name) {
                    return Err(CliError::usage(format!(
                        "--param {name} is given twice; give each parameter once"
                    )));
                }
                given.push(name);
                param(name, text)?;
            }
            _ => {
                let count = args.iter().filter(|a| *a == arg).count();
                if count > 1 {
                    return Err(CliError::usage(format!("{arg} is given {count} times")));
                }
                match arg.as_str() {
                    "--bode" => options.bode = Some(PathBuf::from(value)),
                    "--fmin" => options.fmin = number("--fmin", value)?,
                    "--fmax" => options.fmax = number("--fmax", value)?,
                    _ => {
                        options.points = value
                            .parse::<usize>()
                            .ok()
                            .filter(|&n| n >= 2)
                            .ok_or_else(|| {
                                CliError::usage(format!(
                                    "--points: \"{value}\" is not an integer >= 2"
                                ))
                            })?;
                    }
                }
            }
        }
    }
    if options.json && options.bode.as_deref() == Some(std::path::Path::new("-")) {
        return Err(CliError::usage(
            "--bode - and --json both write to standard output; give --bode a file",
        ));
    }
    if !(options.fmin > 0.0 && options.fmax > options.fmin) {
        return Err(CliError::usage(format!(
            "--fmin {} and --fmax {} must satisfy 0 < fmin < fmax",
            options.fmin, options.fmax
        )));
    }
    if options.bode.is_none()
        && args
            .iter()
            .any(|a| a == "--fmin" || a == "--fmax" || a == "--points")
    {
        return Err(CliError::usage(
            "--fmin, --fmax and --points need --bode FILE.csv",
        ));
    }
    Ok(options)
}

/// Print the report or the JSON, and write the Bode CSV when asked.
pub(super) fn finish(
    options: &Options,
    report: impl FnOnce() -> String,
    json: impl FnOnce() -> Value,
    csv: Option<String>,
) -> Result<String, CliError> {
    let mut out = if options.json {
        let mut text = serde_json::to_string_pretty(&json())
            .map_err(|e| CliError::usage(format!("cannot write JSON: {e}")))?;
        text.push('\n');
        text
    } else {
        report()
    };
    if let (Some(path), Some(csv)) = (&options.bode, csv) {
        if path.as_os_str() == "-" {
            return Ok(csv);
        }
        std::fs::write(path, csv)
            .map_err(|e| CliError::usage(format!("cannot write {}: {e}", path.display())))?;
        if !options.json {
            let _ = writeln!(out, "\nBode data written to {}", path.display());
        }
    }
    Ok(out)
}

fn set_parameter(p: &mut Parameters, name: &str, value: f64) {
    match name {
        "Ms" => p.ms = value,
        "Mu" => p.mu = value,
        "Ks" => p.ks = value,
        "Bs" => p.bs = value,
        "Kt" => p.kt = value,
        _ => p.bt = value,
    }
}

fn parameter_values(p: &Parameters) -> [f64; 6] {
    [p.ms, p.mu, p.ks, p.bs, p.kt, p.bt]
}

pub(super) fn number(option: &str, text: &str) -> Result<f64, CliError> {
    match text.trim().parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        _ => Err(CliError::usage(format!(
            "{option}: \"{text}\" is not a finite number"
        ))),
    }
}

fn parse(args: &[String]) -> Result<(Parameters, Options), CliError> {
    let mut parameters = Parameters::default();
    let options = parse_options(args, |name, text| {
        if !PARAMETER_NAMES.contains(&name) {
            return Err(CliError::usage(format!(
                "--param: unknown parameter \"{name}\" (expected one of {})",
                PARAMETER_NAMES.join(", ")
            )));
        }
        let v = number(&format!("--param {name}"), text)?;
        set_parameter(&mut parameters, name, v);
        Ok(())
    })?;
    parameters
        .validate()
        .map_err(|e| CliError::usage(format!("--param {e}")))?;
    Ok((parameters, options))
}

pub fn analyze(args: &[String]) -> Result<String, CliError> {
    let (lqr, args) = super::analyze_lqr::take_lqr(args)?;
    let (road, args) = super::analyze_road::take_road(&args)?;
    let (model, rest) = take_model(&args)?;
    if let Some(weights) = lqr {
        if road.is_some() {
            return Err(CliError::usage(
                "--lqr does not go with --road: run them separately",
            ));
        }
        if model.is_some_and(|e| e.spec.model_identifier != "QuarterCar") {
            return Err(CliError::usage(
                "--lqr is for the QuarterCar (a car's corners take its gains each)",
            ));
        }
        let (parameters, options) = parse(&rest)?;
        if options.bode.is_some() {
            return Err(CliError::usage(
                "--bode does not go with --lqr: run them separately",
            ));
        }
        return super::analyze_lqr::analyze(&parameters, &weights, options.json);
    }
    if let Some((road, speed)) = road {
        let entry = match model {
            Some(entry) => entry,
            None => find("QuarterCar").ok_or_else(|| CliError::usage("no QuarterCar"))?,
        };
        let (values, options) = super::analyze_plant::parse(entry, &rest)?;
        if options.bode.is_some() {
            return Err(CliError::usage(
                "--bode does not go with --road: run them separately",
            ));
        }
        return super::analyze_road::analyze(entry, &road, &speed, &values, options.json);
    }
    if let Some(entry) = model.filter(|e| e.spec.model_identifier != "QuarterCar") {
        return super::analyze_plant::analyze(entry, &rest);
    }
    let (parameters, options) = parse(&rest)?;
    let analysis = run_analysis(&parameters).map_err(|e| CliError::usage(e.to_string()))?;
    let csv = options.bode_csv(|frequencies| bode_csv(&parameters, frequencies))?;
    finish(&options, || report(&analysis), || to_json(&analysis), csv)
}

/// `--model NAME` out of the arguments: the registered model (None when not given).
pub(super) fn take_model(
    args: &[String],
) -> Result<(Option<&'static ModelEntry>, Vec<String>), CliError> {
    let mut rest = Vec::new();
    let mut model = None;
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        if arg != "--model" {
            rest.push(arg.clone());
            continue;
        }
        let linear: Vec<&str> = MODELS
            .iter()
            .filter(|e| e.realise.is_some())
            .map(|e| e.spec.model_identifier)
            .collect();
        let name = iter
            .next()
            .filter(|v| !v.starts_with("--"))
            .ok_or_else(|| CliError::usage("--model needs a value"))?;
        let entry = find(name).filter(|e| e.realise.is_some()).ok_or_else(|| {
            CliError::usage(format!(
                "--model: \"{name}\" is not a linear model (expected one of {})",
                linear.join(", ")
            ))
        })?;
        if model.replace(entry).is_some() {
            return Err(CliError::usage("--model given twice"));
        }
    }
    Ok((model, rest))
}

fn bode_csv(parameters: &Parameters, frequencies: &[f64]) -> Result<String, CliError> {
    let points = bode(parameters, frequencies).map_err(|e| CliError::usage(e.to_string()))?;
    let mut csv = String::from("frequency_hz");
    for (name, _, _) in TRANSFER_FUNCTIONS {
        let _ = write!(csv, ",{name}_magnitude_db,{name}_phase_deg");
    }
    csv.push('\n');
    for point in points {
        let _ = write!(csv, "{:?}", point.frequency_hz);
        for (magnitude, phase) in point.responses {
            let _ = write!(csv, ",{magnitude:?},{phase:?}");
        }
        csv.push('\n');
    }
    Ok(csv)
}

pub(super) fn rows(m: &DMatrix<f64>) -> Value {
    Value::Array(
        (0..m.nrows())
            .map(|i| json!((0..m.ncols()).map(|j| m[(i, j)]).collect::<Vec<f64>>()))
            .collect(),
    )
}

pub(super) fn complex_pair(l: &C64) -> Value {
    json!([l.re, l.im])
}

fn rank_json(set: &[(&str, Rank)]) -> Value {
    let mut map = Map::new();
    for (name, r) in set {
        map.insert(
            name.to_string(),
            json!({
                "rank": r.rank,
                "full_rank": r.rank == STATES,
                "singular_values": r.singular_values,
                "tolerance": r.tolerance,
            }),
        );
    }
    Value::Object(map)
}

fn to_json(a: &Analysis) -> Value {
    let ss = &a.state_space;
    let e = DMatrix::from_iterator(OUTPUTS, INPUTS, ss.e.iter().copied());
    let mut parameters = Map::new();
    for (name, value) in PARAMETER_NAMES.iter().zip(parameter_values(&a.parameters)) {
        parameters.insert(name.to_string(), json!(value));
    }
    let mut tfs = Map::new();
    let mut dc = Map::new();
    for (name, tf) in &a.transfer_functions {
        tfs.insert(name.to_string(), json!({"num": tf.num, "den": tf.den}));
        dc.insert(name.to_string(), json!(tf.dc_gain()));
    }
    json!({
        "parameters": parameters,
        "states": STATE_NAMES,
        "inputs": INPUT_NAMES,
        "outputs": OUTPUT_NAMES,
        "A": rows(&a_matrix(ss)),
        "B": rows(&b_matrix(ss)),
        "C": rows(&c_matrix(ss)),
        "D": rows(&d_matrix(ss)),
        "E": rows(&e),
        "eigenvalues": a.eigenvalues.iter().map(complex_pair).collect::<Vec<_>>(),
        "modes": a.modes.iter().map(|m| json!({
            "name": m.name,
            "natural_frequency_hz": m.natural_frequency_hz,
            "damped_frequency_hz": m.damped_frequency_hz,
            "damping_ratio": m.damping_ratio,
            "oscillatory": m.oscillatory,
            "eigenvalues": m.eigenvalues.iter().map(complex_pair).collect::<Vec<_>>(),
            "body_participation": m.participation[0],
        })).collect::<Vec<_>>(),
        "stable": a.stability == Stability::AsymptoticallyStable,
        "stability": a.stability.describe(),
        "largest_real_part": a.largest_real_part,
        "controllability": rank_json(&a.controllability),
        "observability": rank_json(&a.observability),
        "transfer_functions": tfs,
        "dc_gain": dc,
        "static_deflection": {
            "spring_m": a.static_spring_deflection,
            "tire_m": a.static_tire_deflection,
        },
    })
}

/// The eigenvalues, one a line.
pub(super) fn eigenvalue_text(out: &mut String, eigenvalues: &[C64]) {
    let _ = writeln!(out, "eigenvalues:");
    for l in eigenvalues {
        let _ = writeln!(out, "  {:>12.6} {:+12.6} j", l.re, l.im);
    }
}

/// The stability verdict and the largest real part of an eigenvalue.
pub(super) fn stability_text(out: &mut String, stability: &Stability, largest_real_part: f64) {
    let _ = writeln!(
        out,
        "\nstability: {} (largest real part {largest_real_part:.6})",
        stability.describe()
    );
}

/// The controllability and observability sections of `n` states: a heading each,
/// then a line per input or output set, written by `line` from its name, its rank and
/// the verdict.
pub(super) fn rank_sections<N: std::fmt::Display>(
    out: &mut String,
    [controllability, observability]: [&Vec<(N, Rank)>; 2],
    n: usize,
    line: impl Fn(&mut String, &N, &Rank, &str),
) {
    for (title, set, what) in [
        ("controllability from", controllability, "controllable"),
        ("observability from", observability, "observable"),
    ] {
        let _ = writeln!(
            out,
            "\n{title} (rank of the scaled Krylov matrix, tolerance max(m,n) eps s_max):"
        );
        for (name, rank) in set {
            let verdict = if rank.rank == n {
                what.to_string()
            } else {
                format!("not {what}")
            };
            line(out, name, rank, &verdict);
        }
    }
}

pub(super) fn matrix_text(
    out: &mut String,
    title: &str,
    m: &DMatrix<f64>,
    row_names: &[&str],
    col_names: &[&str],
) {
    let width = col_names.iter().map(|n| n.len()).max().unwrap_or(0).max(12);
    let label = row_names.iter().map(|n| n.len()).max().unwrap_or(0);
    let _ = writeln!(out, "{title}");
    let _ = write!(out, "  {:label$}", "");
    for name in col_names {
        let _ = write!(out, " {name:>width$}");
    }
    out.push('\n');
    for (i, row_name) in row_names.iter().enumerate() {
        let _ = write!(out, "  {row_name:label$}");
        for j in 0..m.ncols() {
            let _ = write!(out, " {:>width$}", Sci(m[(i, j)]));
        }
        out.push('\n');
    }
    out.push('\n');
}

/// A number in a compact form that lines up: plain for moderate magnitudes.
pub(super) struct Sci(pub(super) f64);

impl std::fmt::Display for Sci {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        let text = if v == 0.0 {
            "0".to_string()
        } else if (1e-3..1e6).contains(&v.abs()) {
            format!("{v:.6}")
                .trim_end_matches('0')
                .trim_end_matches('.')
                .to_string()
        } else {
            format!("{v:.4e}")
        };
        f.pad(&text)
    }
}

pub(super) fn polynomial(coefficients: &[f64]) -> String {
    let n = coefficients.len().saturating_sub(1);
    let terms: Vec<String> = coefficients
        .iter()
        .enumerate()
        .filter(|(_, c)| **c != 0.0)
        .map(|(i, c)| match n - i {
            0 => format!("{}", Sci(*c)),
            1 => format!("{} s", Sci(*c)),
            p => format!("{} s^{p}", Sci(*c)),
        })
        .collect();
    if terms.is_empty() {
        "0".to_string()
    } else {
        terms.join(" + ").replace("+ -", "- ")
    }
}

fn report(a: &Analysis) -> String {
    let mut out = String::new();
    let ss = &a.state_space;
    let _ = writeln!(
        out,
        "Quarter car (paper 1): x' = A x + B u, y = C x + D u\n"
    );
    let _ = write!(out, "parameters:");
    for (name, value) in PARAMETER_NAMES.iter().zip(parameter_values(&a.parameters)) {
        let _ = write!(out, "  {name} = {value}");
    }
    out.push_str("\n\n");
    matrix_text(&mut out, "A", &a_matrix(ss), &STATE_NAMES, &STATE_NAMES);
    matrix_text(&mut out, "B", &b_matrix(ss), &STATE_NAMES, &INPUT_NAMES);
    matrix_text(&mut out, "C", &c_matrix(ss), &OUTPUT_NAMES, &STATE_NAMES);
    matrix_text(&mut out, "D", &d_matrix(ss), &OUTPUT_NAMES, &INPUT_NAMES);
    if ss.e.iter().any(|v| *v != 0.0) {
        let e = DMatrix::from_iterator(OUTPUTS, INPUTS, ss.e.iter().copied());
        matrix_text(
            &mut out,
            "E (feedthrough of the inputs' derivatives, y += E u')",
            &e,
            &OUTPUT_NAMES,
            &INPUT_NAMES,
        );
    }
    eigenvalue_text(&mut out, &a.eigenvalues);
    let _ = writeln!(
        out,
        "\nmodes:\n  {:<12} {:>16} {:>15} {:>13} {:>14}",
        "mode", "natural f [Hz]", "damped f [Hz]", "damping ratio", "body share"
    );
    for m in &a.modes {
        let _ = writeln!(
            out,
            "  {:<12} {:>16.4} {:>15.4} {:>13.4} {:>14.3}{}",
            m.name,
            m.natural_frequency_hz,
            m.damped_frequency_hz,
            m.damping_ratio,
            m.participation[0],
            if m.oscillatory {
                ""
            } else {
                "  (overdamped: real eigenvalues)"
            }
        );
    }
    stability_text(&mut out, &a.stability, a.largest_real_part);
    let sets = [&a.controllability, &a.observability];
    rank_sections(&mut out, sets, STATES, |out, name, r, verdict| {
        let sv: Vec<String> = r
            .singular_values
            .iter()
            .map(|s| format!("{s:.3e}"))
            .collect();
        let _ = writeln!(
            out,
            "  {name:<12} rank {}/{STATES}  {verdict:<17} singular values {}",
            r.rank,
            sv.join(" ")
        );
    });
    let _ = writeln!(
        out,
        "\ntransfer functions (num / den, den monic) and DC gains:"
    );
    for (name, tf) in &a.transfer_functions {
        let _ = writeln!(
            out,
            "  {name}:\n    num: {}\n    den: {}\n    DC gain: {}",
            polynomial(&tf.num),
            polynomial(&tf.den),
            Sci(tf.dc_gain())
        );
    }
    let _ = writeln!(
        out,
        "\nstatic deflection under gravity: spring Ms g / Ks = {:.6} m, tire (Ms + Mu) g / Kt = {:.6} m",
        a.static_spring_deflection, a.static_tire_deflection
    );
    out
}
