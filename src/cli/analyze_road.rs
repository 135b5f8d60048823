//! `suspension analyze --road iso:C --speed 20 [--model M] [--param ...] [--json]`: the
//! exact stationary RMS of every output of a plant on an ISO 8608 road, and the
//! ISO 2631-1 comfort figure (Wk-weighted seat or body acceleration), from
//! [`crate::analysis::random_road`]; the tracks a model's road inputs form are
//! [`road_tracks`]'s.

use super::analyze::number;
use super::CliError;
use crate::analysis::random_road::{
    class_density, road_tracks, statistics, statistics_in_tracks, velocity_intensity, Statistic, N0,
};
use crate::fmu::VarType;
use crate::models::ModelEntry;
use crate::plant::linear::Ports;
use crate::plant::weighting::WK;
use serde_json::{json, Map, Value};
use std::fmt::Write as _;

/// The road: its class letter and Gd(n0), and the speed.
pub(super) struct Road {
    pub(super) class: char,
    pub(super) density: f64,
    pub(super) speed: f64,
}

/// The `--road` and `--speed` texts, when given.
type RoadArgs = Option<(String, String)>;

/// The options [`take_road`] takes.
pub(super) const OPTIONS: [&str; 2] = ["--road", "--speed"];

/// Take `--road iso:X` and `--speed V` out of the arguments (both or neither).
pub(super) fn take_road(args: &[String]) -> Result<(RoadArgs, Vec<String>), CliError> {
    let mut rest = Vec::new();
    let (mut road, mut speed) = (None, None);
    let mut iter = args.iter();
    while let Some(arg) = iter.next() {
        let slot = match arg.as_str() {
            "--road" => &mut road,
            "--speed" => &mut speed,
            _ => {
                rest.push(arg.clone());
                continue;
            }
        };
        let value = iter
            .next()
            .filter(|v| !v.starts_with("--") || v.parse::<f64>().is_ok())
            .ok_or_else(|| CliError::usage(format!("{arg} needs a value")))?;
        if slot.replace(value.clone()).is_some() {
            return Err(CliError::usage(format!("{arg} given twice")));
        }
    }
    match (road, speed) {
        (None, None) => Ok((None, rest)),
        (Some(road), Some(speed)) => Ok((Some((road, speed)), rest)),
        (Some(_), None) => Err(CliError::usage("--road needs --speed V (m/s)")),
        (None, Some(_)) => Err(CliError::usage("--speed needs --road iso:A..H")),
    }
}

pub(super) fn parse_road(road: &str, speed: &str) -> Result<Road, CliError> {
    let class = road
        .strip_prefix("iso:")
        .filter(|c| c.chars().count() == 1)
        .and_then(|c| c.chars().next())
        .and_then(|c| class_density(c).map(|d| (c.to_ascii_uppercase(), d)));
    let Some((class, density)) = class else {
        return Err(CliError::usage(format!(
            "--road {road}: expected iso:A to iso:H (an ISO 8608 class)"
        )));
    };
    let speed_value = number("--speed", speed)?;
    if speed_value.is_nan() || speed_value <= 0.0 {
        return Err(CliError::usage(format!(
            "--speed {speed}: the speed must be > 0 m/s"
        )));
    }
    Ok(Road {
        class,
        density,
        speed: speed_value,
    })
}

/// The output the comfort figure weights: the seat's acceleration where there is a
/// seat, else the body's.
fn comfort_output(entry: &ModelEntry) -> Option<&'static str> {
    ["acc_seat", "acc_s"]
        .into_iter()
        .find(|name| entry.spec.variables.iter().any(|v| v.name == *name))
}

pub(super) fn analyze(
    entry: &'static ModelEntry,
    road: &str,
    speed: &str,
    values: &[f64],
    json_out: bool,
) -> Result<String, CliError> {
    let road = parse_road(road, speed)?;
    let spec = entry.spec;
    let realise = entry
        .realise
        .ok_or_else(|| CliError::usage(format!("{} is not a linear model", spec.model_name)))?;
    let realisation = realise(values).map_err(|e| CliError::usage(format!("--param {e}")))?;
    // The realisation's rows: the linear outputs (not the running statistics).
    let all_outputs = Ports::of(spec).outputs;
    let outputs: Vec<usize> = all_outputs
        .iter()
        .copied()
        .filter(|&i| spec.variables[i].var_type == VarType::Real)
        .collect();
    let tracks = road_tracks(spec, values, road.speed);
    let delay = tracks
        .iter()
        .flat_map(|t| t.wheels.iter().map(|&(_, lag)| lag))
        .fold(0.0, f64::max);
    if tracks.is_empty() {
        return Err(CliError::usage(format!(
            "--road: {} has no road input (zr...)",
            spec.model_name
        )));
    }
    let comfort = comfort_output(entry).and_then(|name| {
        all_outputs
            .iter()
            .position(|&vr| spec.variables[vr].name == name)
            .map(|row| (name, row))
    });
    let wk = WK.filter();
    let weighted: Vec<(usize, &_)> = comfort.iter().map(|(_, row)| (*row, &wk)).collect();
    let q = velocity_intensity(road.density, road.speed);
    let stats = match &tracks[..] {
        // One wheel on one track: the Lyapunov equation, exact.
        [track] if track.wheels.len() == 1 => {
            statistics(&realisation, track.wheels[0].0, q, &weighted)
        }
        _ => statistics_in_tracks(&realisation, &tracks, q, &weighted),
    }
    .ok_or_else(|| {
        CliError::usage("the plant is singular or unstable: no stationary statistics")
    })?;
    // (name, unit, statistic of the deviation from rest, the value at rest if not 0).
    let named: Vec<(&str, Option<&str>, Statistic, f64)> = all_outputs
        .iter()
        .zip(&stats.outputs)
        .zip(&realisation.output_constants)
        .filter(|((vr, _), _)| outputs.contains(vr))
        .map(|((&vr, s), &mean)| (spec.variables[vr].name, spec.variables[vr].unit, *s, mean))
        .collect();
    let comfort_rms = comfort.zip(stats.weighted.first().copied());
    if json_out {
        let (mut rms, mut means) = (Map::new(), Map::new());
        let (mut follows, mut unbounded) = (Vec::new(), Vec::new());
        for (name, _, s, mean) in &named {
            if *mean != 0.0 {
                means.insert(name.to_string(), json!(mean));
            }
            match s {
                Statistic::Rms(v) => {
                    rms.insert(name.to_string(), json!(v));
                }
                Statistic::FollowsTheRoad(_) => follows.push(*name),
                Statistic::WhiteFeedthrough => unbounded.push(*name),
            }
        }
        let comfort_json = match comfort_rms {
            Some(((name, _), Statistic::Rms(v))) => {
                json!({"output": name, "weighting": "Wk", "rms": v})
            }
            _ => Value::Null,
        };
        let value = json!({
            "model": spec.model_name,
            "road": {"class": road.class.to_string(), "Gd_n0": road.density, "n0": N0,
                     "waviness": 2.0, "speed": road.speed, "velocity_intensity": q},
            "method": {"name": if tracks.len() == 1 && tracks[0].wheels.len() == 1 {
                "lyapunov" } else { "lyapunov with delays" },
                "tracks": tracks.len(), "rear_delay": delay},
            "rms": rms,
            "mean": means,
            "follows_the_road": follows,
            "unbounded": unbounded,
            "comfort": comfort_json,
        });
        let mut text = serde_json::to_string_pretty(&value)
            .map_err(|e| CliError::usage(format!("cannot write JSON: {e}")))?;
        text.push('\n');
        return Ok(text);
    }
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} on an ISO 8608 class {} road (Gd(n0) = {:e} m^3 at n0 = {N0} cycles/m, \
         waviness 2) at {} m/s: stationary RMS of the deviation from rest, {}\n",
        spec.model_name,
        road.class,
        road.density,
        road.speed,
        if tracks.len() == 1 && tracks[0].wheels.len() == 1 {
            "exact (Lyapunov)".to_string()
        } else {
            format!(
                "{} independent track(s), rear wheels {delay:.4} s behind the front \
                 (exact: Lyapunov equations along the delays)",
                tracks.len()
            )
        }
    );
    for (name, unit, s, mean) in &named {
        let unit = unit.unwrap_or("");
        let text = match s {
            Statistic::Rms(v) if *mean != 0.0 => {
                format!("{v:.6e} {unit} about its value at rest, {mean:.6e} {unit}")
            }
            Statistic::Rms(v) => format!("{v:.6e} {unit}"),
            Statistic::FollowsTheRoad(_) => "follows the road height (not stationary)".into(),
            Statistic::WhiteFeedthrough => {
                "unbounded (the tire damper passes the road's white velocity)".into()
            }
        };
        let _ = writeln!(out, "  {name:<20} {text}");
    }
    if let Some(((name, _), Statistic::Rms(v))) = comfort_rms {
        let _ = writeln!(
            out,
            "\ncomfort: {name} weighted by ISO 2631-1 Wk, RMS {v:.6e} m/s2"
        );
    }
    Ok(out)
}
