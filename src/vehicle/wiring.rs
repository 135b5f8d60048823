//! A model's corners wired by the roles of its rows: which inputs feed corner `i`,
//! which outputs report it and which parameters it reads, found in the variable
//! table at compile time. Owns the lookups, so that a model names a corner by its
//! index instead of listing a dozen value references; a row a corner needs and the
//! table lacks stops the build. [`VehicleRows`] gathers what a vehicle model reads and
//! reads it in one place.

#![forbid(unsafe_code)]

use super::effects::{read_gravity, CornerEffectParameters, CornerEffects, EffectSwitches};
use super::semi_active::{DamperCommand, SemiActive, SemiActiveParameters};
use super::{BodyOutputs, BodyParameters, Corner, CornerOutputs, RollParameters};
use crate::fmu::{
    row_named, Capability, CornerParameter, CornerPart, ModelError, ModelSpec, Role, Variable,
};

/// Whether two roles are the same (`PartialEq` is not const).
const fn same(a: Role, b: Role) -> bool {
    match (a, b) {
        (Role::Corner(c, p), Role::Corner(d, q)) => c == d && p as u8 == q as u8,
        (Role::CornerParameter(c, p), Role::CornerParameter(d, q)) => c == d && p as u8 == q as u8,
        (Role::Switch(c), Role::Switch(d)) => c as u8 == d as u8,
        _ => false,
    }
}

/// The first row of `table` with this role.
const fn find(table: &[Variable], role: Role) -> Option<usize> {
    let mut i = 0;
    while i < table.len() {
        if same(table[i].role, role) {
            return Some(i);
        }
        i += 1;
    }
    None
}

/// The row with this role; a table without it does not compile (the lookups run in
/// constants).
const fn required(table: &[Variable], role: Role) -> usize {
    match find(table, role) {
        Some(row) => row,
        None => panic!("a row a corner or a capability needs is missing from the variable table"),
    }
}

/// The row of `part` of corner `corner`, if the table has one.
pub const fn corner_row(table: &[Variable], corner: u8, part: CornerPart) -> Option<usize> {
    find(table, Role::Corner(corner, part))
}

const fn required_row(table: &[Variable], corner: u8, part: CornerPart) -> usize {
    required(table, Role::Corner(corner, part))
}

/// The row of `parameter` in corner parameter set `set`, if the table has one.
pub const fn parameter_row(
    table: &[Variable],
    set: u8,
    parameter: CornerParameter,
) -> Option<usize> {
    find(table, Role::CornerParameter(set, parameter))
}

const fn required_parameter(table: &[Variable], set: u8, parameter: CornerParameter) -> usize {
    required(table, Role::CornerParameter(set, parameter))
}

/// The Boolean parameter that switches `capability`.
pub const fn switch_row(table: &[Variable], capability: Capability) -> usize {
    required(table, Role::Switch(capability))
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

/// The row named `name`; a table without it does not compile.
const fn named(table: &[Variable], name: &str) -> usize {
    match row_named(table, name) {
        Some(row) => row,
        None => panic!("a row the rigid body or the kit needs is missing from the variable table"),
    }
}

impl BodyParameters {
    /// The body of a table that names its parameters as HalfCar and FullCar do (Ms,
    /// Iyy, a, b, x_seat; with roll also Ixx, tw_f, tw_r, y_seat).
    pub const fn of(table: &[Variable]) -> Self {
        let roll = match row_named(table, "Ixx") {
            Some(ixx) => Some(RollParameters {
                ixx,
                tw_f: named(table, "tw_f"),
                tw_r: named(table, "tw_r"),
                y_seat: named(table, "y_seat"),
            }),
            None => None,
        };
        BodyParameters {
            ms: named(table, "Ms"),
            iyy: named(table, "Iyy"),
            a: named(table, "a"),
            b: named(table, "b"),
            x_seat: named(table, "x_seat"),
            roll,
        }
    }
}

impl BodyOutputs {
    /// The body's outputs of a table that names them as HalfCar and FullCar do.
    pub const fn of(table: &[Variable]) -> Self {
        let roll = match row_named(table, "roll") {
            Some(roll) => Some([roll, named(table, "roll_rate"), named(table, "roll_acc")]),
            None => None,
        };
        BodyOutputs {
            heave: [
                named(table, "zs"),
                named(table, "vs"),
                named(table, "acc_s"),
            ],
            pitch: [
                named(table, "pitch"),
                named(table, "pitch_rate"),
                named(table, "pitch_acc"),
            ],
            roll,
            acc_seat: named(table, "acc_seat"),
            acc_seat_wk: named(table, "acc_seat_wk"),
        }
    }
}

/// What the kit reads from a vehicle model's table, found at compile time: its
/// `CORNERS` corners' rows, the Mu, Ks, Bs, Kt, Bt and effect parameters of its `SETS`
/// corner parameter sets (FullCar's four corners read two), the effect switches with
/// gravity, and the semi-active bounds Bs_min, Bs_max.
#[derive(Debug, Clone, Copy)]
pub struct VehicleRows<const CORNERS: usize, const SETS: usize> {
    pub corners: [CornerRows; CORNERS],
    pub sets: [[usize; 5]; SETS],
    pub effects: [CornerEffectParameters; SETS],
    pub switches: EffectSwitches,
    pub semi_active: SemiActiveParameters,
}

/// A vehicle's switched effects and semi-active bounds, read and checked.
#[derive(Debug, Clone, Copy)]
pub struct VehicleEffects<const SETS: usize> {
    /// Each corner parameter set's effects.
    pub sets: [CornerEffects; SETS],
    /// g [m/s2].
    pub gravity: f64,
    pub semi_active: Option<SemiActive>,
}

impl<const CORNERS: usize, const SETS: usize> VehicleRows<CORNERS, SETS> {
    /// The rows of `table`.
    pub const fn of(table: &[Variable]) -> Self {
        let mut corners = [CornerRows::of(table, 0); CORNERS];
        let mut i = 1;
        while i < CORNERS {
            corners[i] = CornerRows::of(table, i as u8);
            i += 1;
        }
        let mut sets = [corner_parameters(table, 0); SETS];
        let mut effects = [CornerEffectParameters::of(table, 0); SETS];
        let mut set = 1;
        while set < SETS {
            sets[set] = corner_parameters(table, set as u8);
            effects[set] = CornerEffectParameters::of(table, set as u8);
            set += 1;
        }
        VehicleRows {
            corners,
            sets,
            effects,
            switches: EffectSwitches::of(table, named(table, "gravity")),
            semi_active: SemiActiveParameters::of(
                table,
                named(table, "Bs_min"),
                named(table, "Bs_max"),
            ),
        }
    }

    /// Each parameter set's corner, checked, naming a parameter that is not physical.
    pub fn read_corners(
        &self,
        spec: &ModelSpec,
        values: &[f64],
    ) -> Result<[Corner; SETS], ModelError> {
        let mut corners = [Corner::read(values, self.sets[0]); SETS];
        for (corner, vrs) in corners.iter_mut().zip(self.sets) {
            *corner = Corner::read(values, vrs);
            corner.validate(vrs.map(|vr| spec.variables[vr].name))?;
        }
        Ok(corners)
    }

    /// The effects each set switches on, gravity and the semi-active bounds, checked.
    pub fn read_effects(
        &self,
        spec: &ModelSpec,
        values: &[f64],
    ) -> Result<VehicleEffects<SETS>, ModelError> {
        let mut sets = [CornerEffects::default(); SETS];
        for (effects, at) in sets.iter_mut().zip(&self.effects) {
            *effects = CornerEffects::read(spec, values, &self.switches, at)?;
        }
        Ok(VehicleEffects {
            sets,
            gravity: read_gravity(spec, values, &self.switches)?,
            semi_active: SemiActive::read(spec, values, &self.semi_active)?,
        })
    }
}
