//! SI units known to the units, with their exponents of the SI base units, for the
//! `UnitDefinitions` element of modelDescription.xml (FMI 2.0 §2.2.2).

/// A unit name from [`UNITS`], e.g. `"N.m"`.
pub type UnitName = &'static str;

/// A unit and its base-unit exponents (kg, m, s, A, K, mol, cd, rad) and factor to SI.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDef {
    /// Name as it appears in `unit="…"`.
    pub name: UnitName,
    /// Exponent of kg.
    pub kg: i32,
    /// Exponent of m.
    pub m: i32,
    /// Exponent of s.
    pub s: i32,
    /// Exponent of rad.
    pub rad: i32,
}

const fn u(name: UnitName, kg: i32, m: i32, s: i32, rad: i32) -> UnitDef {
    UnitDef { name, kg, m, s, rad }
}

/// Every unit a variable may carry.
pub const UNITS: &[UnitDef] = &[
    u("m", 0, 1, 0, 0),
    u("m2", 0, 2, 0, 0),
    u("m3", 0, 3, 0, 0),
    u("s", 0, 0, 1, 0),
    u("kg", 1, 0, 0, 0),
    u("m/s", 0, 1, -1, 0),
    u("m/s2", 0, 1, -2, 0),
    u("rad", 0, 0, 0, 1),
    u("rad/s", 0, 0, -1, 1),
    u("rad/s2", 0, 0, -2, 1),
    u("N", 1, 1, -2, 0),
    u("N.m", 1, 2, -2, 0),
    u("N.m/rad", 1, 2, -2, -1),
    u("N.m.s/rad", 1, 2, -1, -1),
    u("J", 1, 2, -2, 0),
    u("W", 1, 2, -3, 0),
    u("Pa", 1, -1, -2, 0),
    u("J/m2", 1, 0, -2, 0),
    u("J/m3", 1, -1, -2, 0),
    u("N/m", 1, 0, -2, 0),
    u("N.s/m", 1, 0, -1, 0),
    u("N/m3", 1, -2, -2, 0),
    u("kg/m3", 1, -3, 0, 0),
    u("kg/m2", 1, -2, 0, 0),
    u("kg.m2", 1, 2, 0, 0),
];

/// Looks a unit up by name.
pub fn unit_def(name: &str) -> Option<&'static UnitDef> {
    UNITS.iter().find(|d| d.name == name)
}
