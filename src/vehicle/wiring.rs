//! A model's corners wired by the roles of its rows: which inputs feed corner `i`,
//! which outputs report it and which parameters it reads, found in the variable
//! table at compile time. Owns the lookups, so that a model names a corner by its
//! index instead of listing a dozen value references; a row a corner needs and the
//! table lacks stops the build.

#![forbid(unsafe_code)]

use super::effects::{CornerEffectParameters, EffectSwitches};
use super::semi_active::DamperCommand;
use super::CornerOutputs;
use crate::fmu::{Capability, CornerParameter, CornerPart, Role, Variable};

/// The row of `part` of corner `corner`, if the table has one.
pub const fn corner_row(table: &[Variable], corner: u8, part: CornerPart) -> Option<usize> {
    let mut i = 0;
    while i < table.len() {
        if let Role::Corner(c, p) = table[i].role {
            if c == corner && p as u8 == part as u8 {
                return Some(i);
            }
        }
        i += 1;
    }
    None
}

/// The row of `part` of corner `corner`; a table without it does not compile.
const fn required_row(table: &[Variable], corner: u8, part: CornerPart) -> usize {
    match corner_row(table, corner, part) {
        Some(row) => row,
        None => panic!("a corner row is missing from the variable table"),
    }
}

/// The row of `parameter` in corner parameter set `set`, if the table has one.
pub const fn parameter_row(
    table: &[Variable],
    set: u8,
    parameter: CornerParameter,
) -> Option<usize> {
    let mut i = 0;
    while i < table.len() {
        if let Role::CornerParameter(s, p) = table[i].role {
            if s == set && p as u8 == parameter as u8 {
                return Some(i);
            }
        }
        i += 1;
    }
    None
}

const fn required_parameter(table: &[Variable], set: u8, parameter: CornerParameter) -> usize {
    match parameter_row(table, set, parameter) {
        Some(row) => row,
        None => panic!("a corner parameter is missing from the variable table"),
    }
}

/// The Boolean parameter that switches `capability`; a table without it does not
/// compile.
pub const fn switch_row(table: &[Variable], capability: Capability) -> usize {
    let mut i = 0;
    while i < table.len() {
        if let Role::Switch(c) = table[i].role {
            if c as u8 == capability as u8 {
                return i;
            }
        }
        i += 1;
    }
    panic!("a capability's switch is missing from the variable table")
}

/// The rows of one corner: its inputs, its outputs and its damper command.
#[derive(Debug, Clone, Copy)]
pub struct CornerRows {
    pub road: usize,
    pub force: usize,
    pub outputs: CornerOutputs,
    pub damper_command: Option<DamperCommand>,
}

impl CornerRows {
    /// Corner `corner` of `table`.
    pub const fn of(table: &[Variable], corner: u8) -> Self {
        use CornerPart::*;
        let mount_motion = match (
            corner_row(table, corner, MountVelocity),
            corner_row(table, corner, MountAcceleration),
        ) {
            (Some(velocity), Some(acceleration)) => Some((velocity, acceleration)),
            _ => None,
        };
        let damper_command = match (
            corner_row(table, corner, DamperCommand),
            corner_row(table, corner, DamperApplied),
        ) {
            (Some(input), Some(applied)) => {
                Some(super::semi_active::DamperCommand { input, applied })
            }
            _ => None,
        };
        CornerRows {
            road: required_row(table, corner, Road),
            force: required_row(table, corner, Actuator),
            outputs: CornerOutputs {
                zu: required_row(table, corner, Zu),
                vu: required_row(table, corner, Vu),
                acc_u: required_row(table, corner, AccU),
                susp_defl: required_row(table, corner, SuspDefl),
                tire_defl: required_row(table, corner, TireDefl),
                susp_force: required_row(table, corner, SuspForce),
                tire_force: required_row(table, corner, TireForce),
                contact: required_row(table, corner, Contact),
                tire_force_total: required_row(table, corner, TireForceTotal),
                mount_force: corner_row(table, corner, MountForce),
                mount_motion,
            },
            damper_command,
        }
    }
}

/// The value references of corner parameter set `set`'s Mu, Ks, Bs, Kt and Bt.
pub const fn corner_parameters(table: &[Variable], set: u8) -> [usize; 5] {
    use CornerParameter::*;
    [
        required_parameter(table, set, Mu),
        required_parameter(table, set, Ks),
        required_parameter(table, set, Bs),
        required_parameter(table, set, Kt),
        required_parameter(table, set, Bt),
    ]
}

impl CornerEffectParameters {
    /// The effect parameters of corner parameter set `set`.
    pub const fn of(table: &[Variable], set: u8) -> Self {
        use CornerParameter::*;
        CornerEffectParameters {
            bs_rebound: required_parameter(table, set, BsRebound),
            bump_clearance: required_parameter(table, set, BumpClearance),
            rebound_clearance: required_parameter(table, set, ReboundClearance),
            k_stop: required_parameter(table, set, KStop),
            b_stop: required_parameter(table, set, BStop),
            f_strut: parameter_row(table, set, FStrut),
            f_wheel: parameter_row(table, set, FWheel),
        }
    }
}

impl EffectSwitches {
    /// The switches of `table`, with gravity at `gravity`.
    pub const fn of(table: &[Variable], gravity: usize) -> Self {
        EffectSwitches {
            tire_lift_off: switch_row(table, Capability::TireLiftOff),
            gravity,
            two_rate_damper: switch_row(table, Capability::TwoRateDamper),
            end_stops: switch_row(table, Capability::EndStops),
        }
    }
}
