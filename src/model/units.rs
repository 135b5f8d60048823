//! The SI units the models declare in UnitDefinitions, as exponents of kg, m and s.

use super::UnitDef;

const fn unit(name: &'static str, kg: i32, m: i32, s: i32) -> UnitDef {
    UnitDef { name, kg, m, s }
}

pub const KILOGRAM: UnitDef = unit("kg", 1, 0, 0);
pub const METRE: UnitDef = unit("m", 0, 1, 0);
pub const SECOND: UnitDef = unit("s", 0, 0, 1);
pub const METRE_PER_SECOND: UnitDef = unit("m/s", 0, 1, -1);
pub const METRE_PER_SECOND_SQUARED: UnitDef = unit("m/s2", 0, 1, -2);
pub const NEWTON: UnitDef = unit("N", 1, 1, -2);
pub const NEWTON_PER_METRE: UnitDef = unit("N/m", 1, 0, -2);
pub const NEWTON_SECOND_PER_METRE: UnitDef = unit("N.s/m", 1, 0, -1);
pub const HERTZ: UnitDef = unit("Hz", 0, 0, -1);
