//! The SI units the FMUs declare, with their base-unit exponents for `UnitDefinitions`.

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Unit {
    M,
    MPerS,
    MPerS2,
    Rad,
    RadPerS,
    RadPerS2,
    N,
    Kg,
    KgM2,
    NPerM,
    NSPerM,
    NMPerRad,
    PerS,
    S,
    /// Dimensionless.
    One,
    /// Road spectral density, m³.
    M3,
    /// Spatial frequency, cycles/m.
    PerM,
}

/// Exponents of the SI base units (kg, m, s, rad) of a unit.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct BaseUnits {
    pub kg: i32,
    pub m: i32,
    pub s: i32,
    pub rad: i32,
}

/// The exponents of kg, m and s: a dimension with radians counted as 1 (a lever arm in m turns
/// an angle into a length).
impl From<BaseUnits> for [i32; 3] {
    fn from(b: BaseUnits) -> [i32; 3] {
        [b.kg, b.m, b.s]
    }
}

impl Unit {
    pub const ALL: [Unit; 17] = [
        Unit::M,
        Unit::MPerS,
        Unit::MPerS2,
        Unit::Rad,
        Unit::RadPerS,
        Unit::RadPerS2,
        Unit::N,
        Unit::Kg,
        Unit::KgM2,
        Unit::NPerM,
        Unit::NSPerM,
        Unit::NMPerRad,
        Unit::PerS,
        Unit::S,
        Unit::One,
        Unit::M3,
        Unit::PerM,
    ];

    /// The unit written `name` (as FMI writes it).
    pub fn from_name(name: &str) -> Option<Unit> {
        Unit::ALL.into_iter().find(|u| u.name() == name)
    }

    /// The unit's name as FMI writes it.
    pub fn name(self) -> &'static str {
        match self {
            Unit::M => "m",
            Unit::MPerS => "m/s",
            Unit::MPerS2 => "m/s2",
            Unit::Rad => "rad",
            Unit::RadPerS => "rad/s",
            Unit::RadPerS2 => "rad/s2",
            Unit::N => "N",
            Unit::Kg => "kg",
            Unit::KgM2 => "kg.m2",
            Unit::NPerM => "N/m",
            Unit::NSPerM => "N.s/m",
            Unit::NMPerRad => "N.m/rad",
            Unit::PerS => "1/s",
            Unit::S => "s",
            Unit::One => "1",
            Unit::M3 => "m3",
            Unit::PerM => "1/m",
        }
    }

    pub fn base(self) -> BaseUnits {
        let (kg, m, s, rad) = match self {
            Unit::M => (0, 1, 0, 0),
            Unit::MPerS => (0, 1, -1, 0),
            Unit::MPerS2 => (0, 1, -2, 0),
            Unit::Rad => (0, 0, 0, 1),
            Unit::RadPerS => (0, 0, -1, 1),
            Unit::RadPerS2 => (0, 0, -2, 1),
            Unit::N => (1, 1, -2, 0),
            Unit::Kg => (1, 0, 0, 0),
            Unit::KgM2 => (1, 2, 0, 0),
            Unit::NPerM => (1, 0, -2, 0),
            Unit::NSPerM => (1, 0, -1, 0),
            Unit::NMPerRad => (1, 2, -2, -1),
            Unit::PerS => (0, 0, -1, 0),
            Unit::S => (0, 0, 1, 0),
            Unit::One => (0, 0, 0, 0),
            Unit::M3 => (0, 3, 0, 0),
            Unit::PerM => (0, -1, 0, 0),
        };
        BaseUnits { kg, m, s, rad }
    }
}
