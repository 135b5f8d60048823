//! The SI units the models use, as exponents of kg, m, s and rad: the catalogue from
//! which each modelDescription's UnitDefinitions are the units its variables name.

use super::UnitDef;

const fn unit(name: &'static str, kg: i32, m: i32, s: i32) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad: 0,
    }
}

const fn angular(name: &'static str, kg: i32, m: i32, s: i32, rad: i32) -> UnitDef {
    UnitDef {
        name,
        kg,
        m,
        s,
        rad,
    }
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
pub const KILOGRAM_METRE_SQUARED: UnitDef = unit("kg.m2", 1, 2, 0);
pub const NEWTON_METRE: UnitDef = unit("N.m", 1, 2, -2);
pub const RADIAN: UnitDef = angular("rad", 0, 0, 0, 1);
pub const RADIAN_PER_SECOND: UnitDef = angular("rad/s", 0, 0, -1, 1);
pub const RADIAN_PER_SECOND_SQUARED: UnitDef = angular("rad/s2", 0, 0, -2, 1);
pub const NEWTON_METRE_PER_RADIAN: UnitDef = angular("N.m/rad", 1, 2, -2, -1);
pub const PASCAL: UnitDef = unit("Pa", 1, -1, -2);
pub const PASCAL_PER_SECOND: UnitDef = unit("Pa/s", 1, -1, -3);

/// Every unit a variable may name, in the order UnitDefinitions lists them.
pub const ALL: [UnitDef; 17] = [
    KILOGRAM,
    KILOGRAM_METRE_SQUARED,
    METRE,
    METRE_PER_SECOND,
    METRE_PER_SECOND_SQUARED,
    NEWTON,
    NEWTON_PER_METRE,
    NEWTON_SECOND_PER_METRE,
    NEWTON_METRE,
    NEWTON_METRE_PER_RADIAN,
    RADIAN,
    RADIAN_PER_SECOND,
    RADIAN_PER_SECOND_SQUARED,
    SECOND,
    HERTZ,
    PASCAL,
    PASCAL_PER_SECOND,
];
