//! `suspension sweep --grid NAME=LO:HI:COUNT ... --road iso:X --speed V [--model M]
//! [--param NAME=VALUE]... [--out FILE.csv]`: one CSV row per design of the grid with
//! its exact random-road figures ([`crate::analysis::sweep`]). Every argument, and the
//! grid's corner designs, are checked before the work starts; the CSV is written only
//! when every design succeeded.

use super::analyze::{number, take_model};
use super::analyze_road::{parse_road, take_road};
use super::CliError;
use crate::analysis::random_road::velocity_intensity;
use crate::analysis::sweep::{design, designs, evaluate, figures, linspace, run, Axis};
use crate::fmu::{Causality, VarType};
use crate::models::{find, ModelEntry};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// Above this many designs a sweep is refused (it would take hours, not seconds).
const MOST_DESIGNS: usize = 10_000_000;

pub const HELP: &str =
    "usage: suspension sweep --grid NAME=LO:HI:COUNT [--grid ...] --road iso:A..H --speed V
                        [--model MODEL] [--param NAME=VALUE]... [--out FILE.csv]

Evaluate every combination of the grid's parameter values with the exact random-road
statistics of `suspension analyze --road` and write one CSV row per design: the swept
parameters, then rms_acc_s_wk (or rms_acc_seat_wk: ride comfort, ISO 2631-1 Wk),
rms_tire_force* (road holding, each wheel) and rms_susp_defl* (travel, each corner).
Runs on all cores. The first --grid varies slowest.
  --grid NAME=LO:HI:COUNT  COUNT evenly spaced values of the real parameter NAME from LO
                           to HI (COUNT >= 1); at least one, each parameter once
  --road iso:X --speed V   the ISO 8608 road class and the speed [m/s]
  --model MODEL            {linear_models}
  --param NAME=VALUE       a fixed parameter that is not swept
  --out FILE.csv           write the CSV there (and the time taken to stderr) instead
                           of to standard output";

/// `NAME=LO:HI:COUNT` of a real parameter of `entry`.
fn parse_axis(entry: &ModelEntry, text: &str) -> Result<(&'static str, Axis), CliError> {
    let bad = |why: &str| CliError::usage(format!("--grid {text}: {why}"));
    let (name, range) = text
        .split_once('=')
        .ok_or_else(|| bad("expected NAME=LO:HI:COUNT"))?;
    let vr = entry
        .spec
        .variables
        .iter()
        .position(|v| {
            v.name == name && v.causality == Causality::Parameter && v.var_type == VarType::Real
        })
        .ok_or_else(|| {
            bad(&format!(
                "\"{name}\" is not a real parameter of {}",
                entry.spec.model_name
            ))
        })?;
    let parts: Vec<&str> = range.split(':').collect();
    let [low, high, count] = parts[..] else {
        return Err(bad("expected NAME=LO:HI:COUNT"));
    };
    let (low, high) = (
        number(&format!("--grid {name} LO"), low)?,
        number(&format!("--grid {name} HI"), high)?,
    );
    let count: usize = count
        .trim()
        .parse()
        .ok()
        .filter(|&c| c >= 1)
        .ok_or_else(|| bad("COUNT must be a whole number >= 1"))?;
    if count > MOST_DESIGNS {
        return Err(bad(&format!("COUNT must be at most {MOST_DESIGNS}")));
    }
    Ok((
        entry.spec.variables[vr].name,
        Axis {
            vr,
            values: linspace(low, high, count),
        },
    ))
}

struct Request {
    entry: &'static ModelEntry,
    base: Vec<f64>,
    axes: Vec<(&'static str, Axis)>,
    q: f64,
    speed: f64,
    out: Option<PathBuf>,
}

fn parse(args: &[String]) -> Result<Request, CliError> {
    let (road, args) = take_road(args)?;
    let (model, rest) = take_model(&args)?;
    let entry = match model {
        Some(entry) => entry,
        None => find("QuarterCar").ok_or_else(|| CliError::usage("no QuarterCar"))?,
    };
    let (mut grids, mut params, mut out) = (Vec::new(), Vec::new(), None);
    let mut iter = rest.iter();
    while let Some(arg) = iter.next() {
        if !["--grid", "--param", "--out"].contains(&arg.as_str()) {
            return Err(CliError::usage(format!(
                "sweep: unknown argument \"{arg}\" (expected --grid, --road, --speed, --model, --param, --out; see --help)"
            )));
        }
        let value = iter
            .next()
            .cloned()
            .ok_or_else(|| CliError::usage(format!("{arg} needs a value")))?;
        match arg.as_str() {
            "--grid" => grids.push(value),
            "--param" => params.extend([arg.clone(), value]),
            _ => {
                if out.replace(PathBuf::from(value)).is_some() {
                    return Err(CliError::usage("--out given twice"));
                }
            }
        }
    }
    let Some((road, speed)) = road else {
        return Err(CliError::usage("sweep needs --road iso:A..H and --speed V"));
    };
    let road = parse_road(&road, &speed)?;
    if grids.is_empty() {
        return Err(CliError::usage(
            "sweep needs at least one --grid NAME=LO:HI:COUNT",
        ));
    }
    let (base, _) = super::analyze_plant::parse(entry, &params)?;
    let mut axes: Vec<(&'static str, Axis)> = Vec::new();
    for text in &grids {
        let (name, axis) = parse_axis(entry, text)?;
        if axes.iter().any(|(n, _)| *n == name) {
            return Err(CliError::usage(format!(
                "--grid {name} given twice; sweep each parameter once"
            )));
        }
        if params
            .chunks(2)
            .any(|p| p[1].split('=').next() == Some(name))
        {
            return Err(CliError::usage(format!(
                "{name} is both swept (--grid) and fixed (--param)"
            )));
        }
        axes.push((name, axis));
    }
    let total = axes
        .iter()
        .try_fold(1usize, |n, (_, a)| n.checked_mul(a.values.len()));
    if total.is_none_or(|n| n > MOST_DESIGNS) {
        return Err(CliError::usage(format!(
            "the grid has more than {MOST_DESIGNS} designs"
        )));
    }
    if entry.realise.is_none() {
        return Err(CliError::usage(format!(
            "{} is not a linear model",
            entry.spec.model_name
        )));
    }
    Ok(Request {
        entry,
        base,
        axes,
        q: velocity_intensity(road.density, road.speed),
        speed: road.speed,
        out,
    })
}

/// The parameter values of a design, for a message.
fn describe(names: &[&str], axes: &[Axis], values: &[f64]) -> String {
    names
        .iter()
        .zip(axes)
        .map(|(n, a)| format!("{n}={}", values[a.vr]))
        .collect::<Vec<_>>()
        .join(", ")
}

pub fn sweep(args: &[String]) -> Result<String, CliError> {
    let request = parse(args)?;
    let spec = request.entry.spec;
    let realise = request
        .entry
        .realise
        .ok_or_else(|| CliError::usage("not a linear model"))?;
    let names: Vec<&str> = request.axes.iter().map(|(n, _)| *n).collect();
    let axes: Vec<Axis> = request.axes.iter().map(|(_, a)| a.clone()).collect();
    let columns = figures(spec);
    if columns.is_empty() {
        return Err(CliError::usage(format!(
            "{} has no comfort, tire force or travel output to sweep",
            spec.model_name
        )));
    }
    let rows: Vec<usize> = columns.iter().map(|(_, r)| *r).collect();
    // The grid's corners first: a bad range is found before the work.
    for corner in 0..(1usize << axes.len().min(16)) {
        let mut index = 0;
        for (k, axis) in axes.iter().enumerate() {
            let last = if corner >> k & 1 == 1 {
                axis.values.len() - 1
            } else {
                0
            };
            index = index * axis.values.len() + last;
        }
        let values = design(&request.base, &axes, index);
        evaluate(spec, realise, &values, &rows, request.q, request.speed).map_err(|e| {
            CliError::usage(format!(
                "the design {}: {e}",
                describe(&names, &axes, &values)
            ))
        })?;
    }
    let started = Instant::now();
    let results = run(
        spec,
        realise,
        &request.base,
        &axes,
        &rows,
        request.q,
        request.speed,
    )
    .map_err(|(index, e)| {
        let values = design(&request.base, &axes, index);
        CliError::usage(format!(
            "the design {}: {e}",
            describe(&names, &axes, &values)
        ))
    })?;
    let elapsed = started.elapsed().as_secs_f64();
    let mut csv = names.join(",");
    for (name, _) in &columns {
        let _ = write!(csv, ",{name}");
    }
    csv.push('\n');
    for (index, figures) in results.iter().enumerate() {
        let values = design(&request.base, &axes, index);
        let cells: Vec<String> = axes
            .iter()
            .map(|a| values[a.vr])
            .chain(figures.iter().copied())
            .map(|v| format!("{v:?}"))
            .collect();
        csv.push_str(&cells.join(","));
        csv.push('\n');
    }
    match &request.out {
        None => Ok(csv),
        Some(path) => {
            std::fs::write(path, &csv).map_err(|e| {
                CliError::usage(format!("--out {}: cannot write: {e}", path.display()))
            })?;
            let count = designs(&axes);
            eprintln!(
                "sweep: {count} designs in {elapsed:.3} s ({:.0} designs/s on {} threads), written to {}",
                count as f64 / elapsed.max(1e-9),
                rayon::current_num_threads(),
                path.display()
            );
            Ok(String::new())
        }
    }
}
