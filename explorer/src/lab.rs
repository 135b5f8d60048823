//! What the design explorer computes, as plain Rust on JSON values: the CLI's analyses
//! (so the page shows what `suspension analyze --json` prints, to the bit), frequency
//! responses, native runs of the FMU's own instance, a carpet of designs and paper 2's
//! Table 1 on the rig. Every refusal comes back as a [`Refusal`] naming the parameter.
//! Nothing here spawns threads: the wasm32 target has none.

use serde_json::{json, Value};
use suspension_fmu::analysis::plant;
use suspension_fmu::fmu::{Causality, CornerPart, Role, VarType};
use suspension_fmu::simulation::{self, Experiment, RunError};

/// A model the page offers: the parameters it gives a slider, and the transfer
/// functions it plots against frequency (the body's displacement and acceleration
/// over the road, or the rig's travels over its valve).
pub struct Offer {
    pub name: &'static str,
    pub sliders: &'static [&'static str],
    pub gains: [&'static str; 2],
}

pub const MODELS: [Offer; 3] = [
    Offer {
        name: "QuarterCar",
        sliders: &["Ms", "Mu", "Ks", "Bs", "Kt", "Bt"],
        gains: ["zs/zr", "acc_s/zr"],
    },
    Offer {
        name: "HalfCar",
        sliders: &[
            "Ms", "Iyy", "a", "b", "Mu_f", "Ks_f", "Bs_f", "Kt_f", "Mu_r", "Ks_r", "Bs_r", "Kt_r",
        ],
        gains: ["zs/zr_f", "acc_s/zr_f"],
    },
    Offer {
        name: "Rig",
        sliders: &[
            "Ms",
            "Mu",
            "M_plate",
            "Ks",
            "K_gas",
            "Bs",
            "Kt",
            "bore",
            "rod",
            "supply_pressure",
            "pneumatic_lag",
            "B_up",
            "B_down",
            "F_plate",
            "F_wheel",
            "F_body",
        ],
        gains: ["susp_defl/valve", "tire_defl/valve"],
    },
];

/// Where the papers put a parameter: paper 1's quarter car is QuarterCar's defaults;
/// paper 2 gives the rig's masses and pressure.
const PAPER: [(&str, &str, f64, &str); 8] = [
    ("QuarterCar", "Ms", 250.0, "paper 1"),
    ("QuarterCar", "Mu", 35.0, "paper 1"),
    ("QuarterCar", "Ks", 16000.0, "paper 1"),
    ("QuarterCar", "Bs", 1500.0, "paper 1"),
    ("QuarterCar", "Kt", 160000.0, "paper 1"),
    ("Rig", "Ms", 4.29, "paper 2 (also 4.59, 4.79)"),
    ("Rig", "Mu", 1.48, "paper 2"),
    ("Rig", "supply_pressure", 400000.0, "paper 2"),
];

/// Paper 2's Table 1: (experiment, pulse width %, period s); 4 s each.
pub const TABLE1: [(&str, f64, f64); 4] = [
    ("A", 50.0, 1.0),
    ("B", 75.0, 1.0),
    ("C", 50.0, 2.0),
    ("D", 25.0, 2.0),
];
pub const TABLE1_MASSES: [f64; 3] = [4.29, 4.59, 4.79];

/// A refusal: the reason, and the parameter it is about when there is one.
#[derive(Debug, Clone, PartialEq)]
pub struct Refusal {
    pub parameter: Option<String>,
    pub message: String,
}

impl Refusal {
    fn about(parameter: &str, message: impl Into<String>) -> Self {
        Refusal {
            parameter: Some(parameter.to_string()),
            message: message.into(),
        }
    }
}

impl From<RunError> for Refusal {
    fn from(e: RunError) -> Self {
        Refusal {
            parameter: e.parameter,
            message: e.message,
        }
    }
}

/// The page's reply: the value, or `{"error", "parameter"}`.
pub fn reply(result: Result<Value, Refusal>) -> String {
    match result {
        Ok(value) => value.to_string(),
        Err(r) => json!({"error": r.message, "parameter": r.parameter}).to_string(),
    }
}

/// Parameters as the page sends them: a JSON object of name: number.
pub fn parameters(text: &str) -> Result<Vec<(String, f64)>, Refusal> {
    let value: Value = serde_json::from_str(text).map_err(|e| Refusal {
        parameter: None,
        message: format!("the parameters are not JSON: {e}"),
    })?;
    let Value::Object(map) = value else {
        return Err(Refusal {
            parameter: None,
            message: "the parameters must be a JSON object of name: number".into(),
        });
    };
    map.into_iter()
        .map(|(name, v)| match v.as_f64() {
            Some(x) if x.is_finite() => Ok((name, x)),
            _ => Err(Refusal::about(
                &name,
                format!("{name} = {v} is not a finite number"),
            )),
        })
        .collect()
}

fn offered(model: &str) -> Result<&'static [&'static str], Refusal> {
    MODELS
        .iter()
        .find(|offer| offer.name == model)
        .map(|offer| offer.sliders)
        .ok_or_else(|| Refusal::about("model", format!("the explorer offers no model \"{model}\"")))
}

/// Every model the page offers: its parameters (name, start, unit, description, a
/// slider's range, the paper's value), sliders first.
pub fn catalogue() -> Value {
    let models: Vec<Value> = MODELS
        .iter()
        .filter_map(|offer| {
            let name = offer.name;
            let entry = simulation::model(name).ok()?;
            let parameters: Vec<Value> = offer
                .sliders
                .iter()
                .filter_map(|p| {
                    let v = entry.spec.variables.iter().find(|v| v.name == *p)?;
                    let start = v.start?;
                    let (low, high) = if start > 0.0 {
                        (start / 5.0, start * 5.0)
                    } else {
                        (0.0, 1000.0)
                    };
                    let paper = PAPER
                        .iter()
                        .find(|(m, q, _, _)| *m == name && q == p)
                        .map(|(_, _, value, source)| json!({"value": value, "source": source}));
                    Some(json!({
                        "name": v.name, "start": start, "unit": v.unit.unwrap_or(""),
                        "description": v.description, "min": low, "max": high, "paper": paper,
                    }))
                })
                .collect();
            Some(json!({
                "name": name,
                "summary": entry.spec.summary,
                "parameters": parameters,
                "rig": name == "Rig",
                "gains": offer.gains,
            }))
        })
        .collect();
    json!({ "models": models, "table1": TABLE1.iter().map(|(e, w, p)| json!([e, w, p])).collect::<Vec<_>>(),
            "table1_masses": TABLE1_MASSES })
}

/// `suspension analyze` with these arguments and `--json`, parsed; the CLI's
/// "--param NAME: reason" names NAME.
fn cli_json(mut args: Vec<String>) -> Result<Value, Refusal> {
    args.insert(0, "analyze".into());
    args.push("--json".into());
    let text = suspension_fmu::cli::run(&args).map_err(|e| {
        let message = e.message.trim_end().to_string();
        let named = message
            .strip_prefix("--param ")
            .and_then(|rest| rest.split_once(": "))
            .filter(|(name, _)| !name.contains(' '))
            .map(|(name, reason)| (name.to_string(), reason.to_string()));
        match named {
            Some((name, reason)) => Refusal::about(&name, reason),
            None => Refusal {
                parameter: None,
                message,
            },
        }
    })?;
    serde_json::from_str(&text).map_err(|e| Refusal {
        parameter: None,
        message: format!("suspension analyze wrote JSON it cannot read: {e}"),
    })
}

fn model_and_params(model: &str, params: &[(String, f64)]) -> Result<Vec<String>, Refusal> {
    offered(model)?;
    let mut args = vec!["--model".to_string(), model.to_string()];
    for (name, value) in params {
        // {:?} writes the shortest text that parses back to the same bits.
        args.extend(["--param".to_string(), format!("{name}={value:?}")]);
    }
    Ok(args)
}

/// Paper 1's analyses: `suspension analyze --model MODEL --param ... --json`.
pub fn analyze(model: &str, params: &[(String, f64)]) -> Result<Value, Refusal> {
    cli_json(model_and_params(model, params)?)
}

/// The exact stationary RMS on an ISO 8608 road of class `class` (A..H) at `speed`.
pub fn random_road(
    model: &str,
    params: &[(String, f64)],
    class: &str,
    speed: f64,
) -> Result<Value, Refusal> {
    let mut args = model_and_params(model, params)?;
    args.extend([
        "--road".to_string(),
        format!("iso:{class}"),
        "--speed".to_string(),
        format!("{speed:?}"),
    ]);
    cli_json(args)
}

/// The magnitude of every transfer function (linear, not dB) at `points` log-spaced
/// frequencies from `fmin` to `fmax` Hz.
pub fn frequency_response(
    model: &str,
    params: &[(String, f64)],
    fmin: f64,
    fmax: f64,
    points: usize,
) -> Result<Value, Refusal> {
    offered(model)?;
    if !(fmin > 0.0 && fmax > fmin && fmax.is_finite() && (2..=2000).contains(&points)) {
        return Err(Refusal::about(
            "frequencies",
            "the band must be 0 < fmin < fmax with 2 to 2000 points",
        ));
    }
    let entry = simulation::model(model)?;
    let values = simulation::parameter_values(entry, params)?;
    let analysis = plant::analyze(entry, &values).map_err(|e| Refusal {
        parameter: None,
        message: e.0,
    })?;
    let ratio = (fmax / fmin).powf(1.0 / (points - 1) as f64);
    let frequencies: Vec<f64> = (0..points).map(|i| fmin * ratio.powi(i as i32)).collect();
    let points_db = plant::bode(&analysis, &frequencies).map_err(|e| Refusal {
        parameter: None,
        message: e.to_string(),
    })?;
    let functions: Vec<Value> = analysis
        .transfer_functions
        .iter()
        .enumerate()
        .map(|(k, (name, _, _, _))| {
            let magnitude: Vec<f64> = points_db
                .iter()
                .map(|row| 10f64.powf(row[k].0 / 20.0))
                .collect();
            json!({"name": name, "magnitude": magnitude})
        })
        .collect();
    Ok(json!({"frequencies": frequencies, "transfer_functions": functions}))
}

/// The output of `model` with role `part` of corner 0, if it has one.
fn corner_output(model: &str, part: CornerPart) -> Option<&'static str> {
    let entry = simulation::model(model).ok()?;
    entry
        .spec
        .variables
        .iter()
        .find(|v| v.causality == Causality::Output && v.role == Role::Corner(0, part))
        .map(|v| v.name)
}

/// Times 0, h, 2h, ... up to `stop`.
fn grid(stop: f64, h: f64) -> Vec<f64> {
    (0..=(stop / h).round() as usize)
        .map(|k| k as f64 * h)
        .collect()
}

/// The valve's square wave, open for the first `width` % of each `period` from
/// `start`, at each time (counted in microseconds, so that edges on the grid are exact).
fn valve(times: &[f64], width: f64, period: f64, start: f64) -> Vec<f64> {
    let micro = |t: f64| (t * 1e6).round() as i64;
    let (cycle, open, first) = (micro(period), micro(width / 100.0 * period), micro(start));
    times
        .iter()
        .map(|&t| {
            let k = micro(t) - first;
            f64::from(u8::from(k >= 0 && k.rem_euclid(cycle) < open))
        })
        .collect()
}

/// The bump or step response: a 5 cm (1 - cos) bump 2 m long at 10 m/s, or a 5 cm
/// step, both at 0.5 s; for the rig the valve opens at 0.5 s (for 0.25 s: "bump").
pub fn response(model: &str, params: &[(String, f64)], kind: &str) -> Result<Value, Refusal> {
    offered(model)?;
    let bump = match kind {
        "bump" => true,
        "step" => false,
        other => {
            return Err(Refusal::about(
                "kind",
                format!("the response is \"bump\" or \"step\", not \"{other}\""),
            ))
        }
    };
    let times = grid(3.0, 2e-3);
    let mut experiment = Experiment {
        model: model.to_string(),
        parameters: without_running_figures(model, params)?,
        times: times.clone(),
        ..Experiment::default()
    };
    let series: Vec<(&str, String, f64)> = if model == "Rig" {
        // One opening: 0.25 s for the "bump", for good for the step.
        let command = valve(&times, if bump { 0.25 } else { 100.0 }, 100.0, 0.5);
        experiment.inputs = vec![("valve".into(), command)];
        experiment.held = vec!["valve".into()];
        vec![
            ("body", "z_body".into(), 1.0),
            ("wheel", "z_wheel".into(), 1.0),
            ("travel", "susp_defl".into(), 1.0),
            ("road", "z_plate".into(), 1.0),
        ]
    } else {
        let road = if bump {
            vec![
                ("profile", 2.0),
                ("bump_height", 0.05),
                ("bump_length", 2.0),
                ("bump_start", 0.5),
                ("speed", 10.0),
            ]
        } else {
            vec![
                ("profile", 1.0),
                ("pulse_amplitude", 0.05),
                ("pulse_period", 100.0),
                ("pulse_width", 50.0),
                ("pulse_start", 0.5),
                ("pulse_time_constant", 0.0),
            ]
        };
        experiment.road = Some(road.into_iter().map(|(n, v)| (n.to_string(), v)).collect());
        let named = |part| corner_output(model, part).map(str::to_string);
        let missing = || Refusal::about("model", format!("{model} has no corner outputs"));
        vec![
            ("body", "zs".into(), 1.0),
            ("wheel", named(CornerPart::Zu).ok_or_else(missing)?, 1.0),
            (
                "travel",
                named(CornerPart::SuspDefl).ok_or_else(missing)?,
                1.0,
            ),
            (
                "tire force",
                named(CornerPart::TireForce).ok_or_else(missing)?,
                1.0,
            ),
        ]
    };
    experiment.outputs = series.iter().map(|(_, name, _)| name.clone()).collect();
    let table = simulation::run(&experiment)?;
    let width = table.columns.len();
    let column = |c: usize| -> Vec<f64> {
        table
            .values
            .iter()
            .skip(c)
            .step_by(width)
            .copied()
            .collect()
    };
    let out: Vec<Value> = series
        .iter()
        .enumerate()
        .map(|(i, (label, name, _))| json!({"label": label, "name": name, "values": column(i + 1)}))
        .collect();
    Ok(json!({"time": column(0), "series": out}))
}

/// `params` with the running statistics and the comfort filter off, unless given: the
/// responses plot the plant's own outputs, the same bits either way, and a run without
/// them costs a fraction.
fn without_running_figures(
    model: &str,
    params: &[(String, f64)],
) -> Result<Vec<(String, f64)>, Refusal> {
    let spec = simulation::model(model)?.spec;
    let mut params = params.to_vec();
    for switch in ["statistics", "comfort_filter"] {
        let offered = spec.variables.iter().any(|v| v.name == switch);
        if offered && !params.iter().any(|(name, _)| name == switch) {
            params.push((switch.to_string(), 0.0));
        }
    }
    Ok(params)
}

/// Comfort (the Wk RMS) and RMS tire force on a 5 x 5 grid of parameters `x` and `y`,
/// each at its design value times 1/2 .. 2, on an ISO 8608 road.
pub fn carpet(
    model: &str,
    params: &[(String, f64)],
    x: &str,
    y: &str,
    class: &str,
    speed: f64,
) -> Result<Value, Refusal> {
    offered(model)?;
    let entry = simulation::model(model)?;
    let values = simulation::parameter_values(entry, params)?;
    let value_of = |name: &str| -> Result<f64, Refusal> {
        entry
            .spec
            .variables
            .iter()
            .position(|v| {
                v.name == name && v.causality == Causality::Parameter && v.var_type == VarType::Real
            })
            .map(|vr| values[vr])
            .ok_or_else(|| {
                Refusal::about(name, format!("{model} has no real parameter \"{name}\""))
            })
    };
    let (x0, y0) = (value_of(x)?, value_of(y)?);
    let scales = [0.5, 0.5f64.sqrt(), 1.0, 2f64.sqrt(), 2.0];
    let tire = corner_output(model, CornerPart::TireForce)
        .ok_or_else(|| Refusal::about("model", format!("{model} has no tire force")))?;
    let mut comfort = Vec::new();
    let mut holding = Vec::new();
    for sy in scales {
        let (mut comfort_row, mut holding_row) = (Vec::new(), Vec::new());
        for sx in scales {
            let mut design: Vec<(String, f64)> = params
                .iter()
                .filter(|(n, _)| n != x && n != y)
                .cloned()
                .collect();
            design.push((x.to_string(), x0 * sx));
            design.push((y.to_string(), y0 * sy));
            let r = random_road(model, &design, class, speed)?;
            comfort_row.push(r["comfort"]["rms"].clone());
            holding_row.push(r["rms"][tire].clone());
        }
        comfort.push(comfort_row);
        holding.push(holding_row);
    }
    let xs: Vec<f64> = scales.iter().map(|s| x0 * s).collect();
    let ys: Vec<f64> = scales.iter().map(|s| y0 * s).collect();
    Ok(
        json!({"x": x, "y": y, "xs": xs, "ys": ys, "comfort": comfort, "tire_force": holding,
              "design": [x0, y0], "tire": tire}),
    )
}

/// One experiment of paper 2's Table 1 on the rig (`experiment` A..D), for the three
/// body masses: the body, tire and plate readings every 10 ms, stepped at 2 ms (the
/// valve's edges fall on that grid, held over each step), and the body's peak and
/// undershoot from every step. (scripts/seed2-experiments steps at 1 ms.)
pub fn table1(params: &[(String, f64)], experiment: &str) -> Result<Value, Refusal> {
    if let Some((name, _)) = params.iter().find(|(n, _)| n == "Ms") {
        return Err(Refusal::about(
            name,
            "Table 1 sets Ms (4.29, 4.59, 4.79 kg)",
        ));
    }
    let Some(&(_, width, period)) = TABLE1.iter().find(|(e, _, _)| *e == experiment) else {
        return Err(Refusal::about(
            "experiment",
            format!("Table 1 has experiments A to D, not \"{experiment}\""),
        ));
    };
    let step = 2e-3;
    let every = 5;
    let times = grid(4.0, step);
    let mut runs = Vec::new();
    for ms in TABLE1_MASSES {
        let mut parameters = params.to_vec();
        parameters.push(("Ms".into(), ms));
        let run = Experiment {
            model: "Rig".into(),
            parameters,
            inputs: vec![("valve".into(), valve(&times, width, period, 0.0))],
            held: vec!["valve".into()],
            times: times.clone(),
            outputs: vec!["z_body".into(), "z_wheel".into(), "z_plate".into()],
            ..Experiment::default()
        };
        let table = simulation::run(&run)?;
        let column =
            |c: usize| -> Vec<f64> { table.values.iter().skip(c).step_by(4).copied().collect() };
        let body = column(1);
        let thin = |v: Vec<f64>| -> Vec<f64> { v.into_iter().step_by(every).collect() };
        let peak = body.iter().copied().fold(f64::MIN, f64::max);
        let undershoot = -body.iter().copied().fold(f64::MAX, f64::min);
        runs.push(json!({
            "experiment": experiment, "Ms": ms, "peak": peak, "undershoot": undershoot,
            "body": thin(body), "wheel": thin(column(2)), "plate": thin(column(3)),
        }));
    }
    let time: Vec<f64> = times.iter().step_by(every).copied().collect();
    Ok(
        json!({"experiment": experiment, "width": width, "period": period, "time": time, "runs": runs}),
    )
}
