//! A campaign's figures of one design: one native run on its road, then the model's
//! own running statistics at the end (the Wk comfort, the RMS tire force, the RMS and
//! peak travel: exact over every step), and per corner the time in the air and the
//! number of stop hits, read at each communication time. Owns which figures a
//! campaign reports and their names.

use super::{Experiment, RunError, Simulation};
use crate::fmu::{Capability, CornerParameter, CornerPart, Role, Statistic};
use crate::models::ModelEntry;

/// A corner's rows the per-step figures read.
struct CornerWatch {
    suffix: String,
    contact: Option<u32>,
    travel: Option<u32>,
    /// The bump and rebound clearances when the stops are on.
    clearances: Option<(f64, f64)>,
}

/// The name's corner suffix (`contact_fl` -> `_fl`), "" for a single corner.
fn suffix_of(name: &str, stem: &str) -> String {
    name.strip_prefix(stem).unwrap_or("").to_string()
}

/// The corners of `entry` and what each one's figures read; `values` are the design's.
fn corners(entry: &ModelEntry, values: &[f64]) -> Vec<CornerWatch> {
    let table = entry.spec.variables;
    let row = |role: Role| table.iter().position(|v| v.role == role);
    // How many corners, and parameter sets, the rows number from 0.
    let count = |index_of: fn(Role) -> Option<u8>| {
        (0..=u8::MAX)
            .take_while(|&i| table.iter().any(|v| index_of(v.role) == Some(i)))
            .count()
    };
    let corner_count = count(|role| match role {
        Role::Corner(k, _) => Some(k),
        _ => None,
    });
    let set_count = count(|role| match role {
        Role::CornerParameter(k, _) => Some(k),
        _ => None,
    });
    let stops_on = row(Role::Switch(Capability::EndStops)).is_some_and(|vr| values[vr] != 0.0);
    (0..corner_count)
        .map(|c| {
            let corner = c as u8;
            let contact = row(Role::Corner(corner, CornerPart::Contact));
            let travel = row(Role::Corner(corner, CornerPart::SuspDefl));
            // An axle's two corners share its parameter set.
            let set = (c * set_count / corner_count.max(1)) as u8;
            let clearance = |p| row(Role::CornerParameter(set, p)).map(|vr| values[vr]);
            let clearances = match (
                stops_on,
                clearance(CornerParameter::BumpClearance),
                clearance(CornerParameter::ReboundClearance),
            ) {
                (true, Some(bump), Some(rebound)) => Some((bump, rebound)),
                _ => None,
            };
            let suffix = match (contact, travel) {
                (Some(vr), _) => suffix_of(table[vr].name, "contact"),
                (_, Some(vr)) => suffix_of(table[vr].name, "susp_defl"),
                _ => format!("_{c}"),
            };
            CornerWatch {
                suffix,
                contact: contact.map(|vr| vr as u32),
                travel: travel.map(|vr| vr as u32),
                clearances,
            }
        })
        .collect()
}

/// Which stop the travel `defl` (Zs - Zu from static equilibrium) is on: -1 bump,
/// 1 rebound, 0 none.
fn stop_side(defl: f64, (bump, rebound): (f64, f64)) -> i8 {
    if -defl > bump {
        -1
    } else if defl > rebound {
        1
    } else {
        0
    }
}

/// Run `experiment` and return its figures by name: every running statistic the
/// model keeps (`rms_acc_s_wk`, `rms_tire_force`, `rms_susp_defl`, `max_susp_defl`,
/// ...), then per corner `time_in_air<suffix>` [s] (the steps whose ends both have
/// the wheel off the road, and half of those with one end off) and
/// `stop_hits<suffix>` (the communication times at which the travel has reached a
/// stop it was not on at the time before; 0 with the stops off).
pub fn measure(experiment: &Experiment) -> Result<Vec<(String, f64)>, RunError> {
    let entry = super::model(&experiment.model)?;
    let values = super::parameter_values(entry, &experiment.parameters)?;
    let mut simulation = Simulation::start(experiment)?;
    let watches = corners(entry, &values);
    let mut air = vec![0.0; watches.len()];
    let mut hits = vec![0.0; watches.len()];
    let mut previous: Vec<(f64, i8)> = Vec::with_capacity(watches.len());
    for watch in &watches {
        previous.push(read_corner(&mut simulation, watch)?);
    }
    let mut time = simulation.time();
    while simulation.advance()? {
        let now = simulation.time();
        for (k, watch) in watches.iter().enumerate() {
            let (contact, side) = read_corner(&mut simulation, watch)?;
            let (contact_before, side_before) = previous[k];
            air[k] += (now - time) * ((1.0 - contact_before) + (1.0 - contact)) / 2.0;
            if side != 0 && side != side_before {
                hits[k] += 1.0;
            }
            previous[k] = (contact, side);
        }
        time = now;
    }
    let mut figures = Vec::new();
    for (vr, variable) in entry.spec.variables.iter().enumerate() {
        if let Role::Statistic(Statistic::Rms | Statistic::Max, _) = variable.role {
            figures.push((variable.name.to_string(), simulation.value(vr as u32)?));
        }
    }
    for (k, watch) in watches.iter().enumerate() {
        if watch.contact.is_some() {
            figures.push((format!("time_in_air{}", watch.suffix), air[k]));
        }
        if watch.travel.is_some() {
            figures.push((format!("stop_hits{}", watch.suffix), hits[k]));
        }
    }
    Ok(figures)
}

/// A corner's contact (1 on the road) and the stop its travel is on.
fn read_corner(simulation: &mut Simulation, watch: &CornerWatch) -> Result<(f64, i8), RunError> {
    let contact = match watch.contact {
        Some(vr) => simulation.value(vr)?,
        None => 1.0,
    };
    let side = match (watch.travel, watch.clearances) {
        (Some(vr), Some(clearances)) => stop_side(simulation.value(vr)?, clearances),
        _ => 0,
    };
    Ok((contact, side))
}
