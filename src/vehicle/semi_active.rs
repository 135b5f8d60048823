//! The semi-active damper: a corner's damping coefficient Bs taken from a command
//! input instead of the parameter, clamped to [Bs_min, Bs_max] and held over each
//! step. Owns reading and checking the switch and the bounds, and what a command the
//! damper cannot follow becomes.
//!
//! A semi-active damper only changes how hard it resists: its force is c (Z_u' -
//! Z_s') with c >= 0, so it can only dissipate. A command below Bs_min (a negative
//! one included, which would ask it to push energy in) gives Bs_min, one above Bs_max
//! gives Bs_max; the coefficient in force is an output so a controller can see it.

#![forbid(unsafe_code)]

use super::require;
use super::wiring::switch_row;
use crate::fmu::{Capability, ModelError, ModelSpec, Variable};

/// Value references of a model's semi-active switch and bounds.
#[derive(Debug, Clone, Copy)]
pub struct SemiActiveParameters {
    /// The Boolean parameter that puts the dampers under command.
    pub switch: usize,
    pub min: usize,
    pub max: usize,
}

impl SemiActiveParameters {
    /// The switch of `table` and its bounds at `min` and `max`.
    pub const fn of(table: &[Variable], min: usize, max: usize) -> Self {
        SemiActiveParameters {
            switch: switch_row(table, Capability::SemiActive),
            min,
            max,
        }
    }
}

/// Value references of one damper's command input and of the output that reports the
/// coefficient in force (Bs while the damper is passive).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperCommand {
    pub input: usize,
    pub applied: usize,
}

/// The bounds of a semi-active damper, checked.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SemiActive {
    pub min: f64,
    pub max: f64,
}

impl SemiActive {
    /// The bounds at these value references; `None` while the switch is off.
    pub fn read(
        spec: &ModelSpec,
        values: &[f64],
        at: &SemiActiveParameters,
    ) -> Result<Option<Self>, ModelError> {
        if values[at.switch] == 0.0 {
            return Ok(None);
        }
        let name = |vr: usize| spec.variables[vr].name;
        let (min, max) = (values[at.min], values[at.max]);
        require(
            name(at.min),
            min,
            min >= 0.0,
            "a semi-active damper's least coefficient must be >= 0 N.s/m (it can only dissipate)",
        )?;
        require(
            name(at.max),
            max,
            max >= min,
            &format!(
                "the largest coefficient must be >= {} = {min}",
                name(at.min)
            ),
        )?;
        Ok(Some(SemiActive { min, max }))
    }

    /// The coefficient the damper takes for `command`: the nearest it can do.
    pub fn coefficient(&self, command: f64) -> f64 {
        if command.is_nan() {
            return self.min;
        }
        command.clamp(self.min, self.max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn commands_outside_the_bounds_take_the_nearest_bound() {
        let damper = SemiActive {
            min: 300.0,
            max: 4000.0,
        };
        assert_eq!(damper.coefficient(-1e6), 300.0);
        assert_eq!(damper.coefficient(1234.5), 1234.5);
        assert_eq!(damper.coefficient(f64::INFINITY), 4000.0);
        assert_eq!(damper.coefficient(f64::NAN), 300.0);
    }
}
