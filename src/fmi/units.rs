//! The units a model may use, with their SI base-unit exponents and display units, for the
//! `<UnitDefinitions>` of modelDescription.xml. A unit name outside this table is an error at
//! generation time, so a typo in a model's variable table is caught by its tests.

/// Exponents of the SI base units (FMI 2.0 `BaseUnit`), plus `rad`, which FMI counts as one.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BaseUnit {
    pub kg: i8,
    pub m: i8,
    pub s: i8,
    pub a: i8,
    pub k: i8,
    pub mol: i8,
    pub cd: i8,
    pub rad: i8,
}

/// A display unit: `display_value = factor * value + offset` (FMI 2.0, `DisplayUnit`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DisplayUnit {
    pub name: &'static str,
    pub factor: f64,
    pub offset: f64,
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct UnitDefinition {
    pub name: &'static str,
    pub base: BaseUnit,
    pub display_units: &'static [DisplayUnit],
}

/// Degrees per radian: `deg = DEG_PER_RAD * rad`.
pub const DEG_PER_RAD: f64 = 180.0 / std::f64::consts::PI;

const fn deg(name: &'static str) -> DisplayUnit {
    DisplayUnit {
        name,
        factor: DEG_PER_RAD,
        offset: 0.0,
    }
}

const fn unit(
    name: &'static str,
    base: BaseUnit,
    display_units: &'static [DisplayUnit],
) -> UnitDefinition {
    UnitDefinition {
        name,
        base,
        display_units,
    }
}

/// `BaseUnit` from exponents `(kg, m, s, A, rad)`; K, mol and cd are not used by mechanics
/// and electric drives.
const fn si(kg: i8, m: i8, s: i8, a: i8, rad: i8) -> BaseUnit {
    BaseUnit {
        kg,
        m,
        s,
        a,
        k: 0,
        mol: 0,
        cd: 0,
        rad,
    }
}

/// Every unit the writer knows, in the order they are emitted.
pub const UNITS: &[UnitDefinition] = &[
    unit("1", si(0, 0, 0, 0, 0), &[]),
    unit("s", si(0, 0, 1, 0, 0), &[]),
    unit("1/s", si(0, 0, -1, 0, 0), &[]),
    unit("1/s2", si(0, 0, -2, 0, 0), &[]),
    unit("rad", si(0, 0, 0, 0, 1), &[deg("deg")]),
    unit("rad/s", si(0, 0, -1, 0, 1), &[deg("deg/s")]),
    unit("rad/s2", si(0, 0, -2, 0, 1), &[deg("deg/s2")]),
    unit("rad/s3", si(0, 0, -3, 0, 1), &[deg("deg/s3")]),
    unit("rad/s4", si(0, 0, -4, 0, 1), &[deg("deg/s4")]),
    unit("m", si(0, 1, 0, 0, 0), &[]),
    unit("m/s", si(0, 1, -1, 0, 0), &[]),
    unit("m/s2", si(0, 1, -2, 0, 0), &[]),
    unit("kg", si(1, 0, 0, 0, 0), &[]),
    unit("kg.m2", si(1, 2, 0, 0, 0), &[]),
    unit("kg.m/s", si(1, 1, -1, 0, 0), &[]),
    unit("kg.m2/s", si(1, 2, -1, 0, 0), &[]),
    unit("N", si(1, 1, -2, 0, 0), &[]),
    unit("N/m", si(1, 0, -2, 0, 0), &[]),
    unit("N.s/m", si(1, 0, -1, 0, 0), &[]),
    unit("N.m", si(1, 2, -2, 0, 0), &[]),
    unit("N.m/rad", si(1, 2, -2, 0, -1), &[]),
    unit("N.m.s", si(1, 2, -1, 0, 0), &[]),
    unit("N.m.s/rad", si(1, 2, -1, 0, -1), &[]),
    unit("J", si(1, 2, -2, 0, 0), &[]),
    unit("W", si(1, 2, -3, 0, 0), &[]),
    unit("A", si(0, 0, 0, 1, 0), &[]),
    unit("A/s", si(0, 0, -1, 1, 0), &[]),
    unit("V", si(1, 2, -3, -1, 0), &[]),
    unit("V/rad", si(1, 2, -3, -1, -1), &[]),
    unit("V.s/rad", si(1, 2, -2, -1, -1), &[]),
    unit("V.s2/rad", si(1, 2, -1, -1, -1), &[]),
    unit("Ohm", si(1, 2, -3, -2, 0), &[]),
    unit("H", si(1, 2, -2, -2, 0), &[]),
    unit("N.m/A", si(1, 2, -2, -1, 0), &[]),
];

/// The definition of a unit by name.
pub fn unit_definition(name: &str) -> Option<&'static UnitDefinition> {
    UNITS.iter().find(|u| u.name == name)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_are_unique_and_display_units_unique() {
        let mut names: Vec<&str> = UNITS.iter().map(|u| u.name).collect();
        names.extend(
            UNITS
                .iter()
                .flat_map(|u| u.display_units.iter().map(|d| d.name)),
        );
        let count = names.len();
        names.sort_unstable();
        names.dedup();
        assert_eq!(names.len(), count, "duplicate unit or display unit name");
    }

    #[test]
    fn derived_units_are_consistent() {
        // Products of the table's own entries must agree: V = W/A, Ohm = V/A, J = N.m,
        // N.m/A = V.s/rad * rad (torque constant equals back-emf constant in SI).
        let b = |n: &str| unit_definition(n).unwrap().base;
        let mul = |x: BaseUnit, y: BaseUnit| {
            si(x.kg + y.kg, x.m + y.m, x.s + y.s, x.a + y.a, x.rad + y.rad)
        };
        let inv = |x: BaseUnit| si(-x.kg, -x.m, -x.s, -x.a, -x.rad);
        assert_eq!(b("V"), mul(b("W"), inv(b("A"))));
        assert_eq!(b("Ohm"), mul(b("V"), inv(b("A"))));
        assert_eq!(b("H"), mul(b("Ohm"), b("s")));
        assert_eq!(b("J"), mul(b("N"), b("m")));
        assert_eq!(b("N.m"), b("J"));
        assert_eq!(b("N.m/A"), mul(b("V.s/rad"), b("rad")));
        assert_eq!(b("N.m.s/rad"), mul(b("N.m/rad"), b("s")));
        assert_eq!(b("kg.m2/s"), mul(b("kg.m2"), b("1/s")));
        assert_eq!(b("kg.m/s"), mul(b("kg"), b("m/s")));
        assert_eq!(b("N.s/m"), mul(b("N/m"), b("s")));
    }

    #[test]
    fn degrees_follow_fmi_display_semantics() {
        // display value = factor * value + offset: pi rad shows as 180 deg.
        let d = unit_definition("rad").unwrap().display_units[0];
        assert_eq!(d.name, "deg");
        assert!((d.factor * std::f64::consts::PI + d.offset - 180.0).abs() < 1e-12);
    }
}
