//! One file per FMU: binds a variable table (`modelDescription/`) to a library model through
//! [`crate::fmi2::model::Model`]. The parameters of the library's catalogues
//! ([`crate::catalogue`]) become table rows ([`parameters`]) and are bound back by name
//! ([`bind`], [`chosen`]).

pub mod flexiloco;
pub mod irregularity;
pub mod linear_oscillator;
pub mod rail_window;
pub mod secondary_suspension;
pub mod track_irregularity;
pub mod traction_drive;

use crate::catalogue::{Catalogue, Choice, ParamInfo};
use crate::fmi2::model::{ModelType, Named};
use crate::fmi2::variables::{Start, Variability, Variable};

/// Ceiling of a track's lengths and radius \[m\]: a radius of 10 000 km is straight track for
/// any vehicle, and no element of a line is longer (distances stay resolved to 2 nm in double
/// precision).
pub const TRACK_LENGTH: f64 = 1e7;

/// Every FMU this binary serves; fmi2Instantiate picks one by GUID.
pub static MODELS: &[&ModelType] = &[
    &flexiloco::TYPE,
    &secondary_suspension::TYPE,
    &linear_oscillator::TYPE,
    &track_irregularity::TYPE,
    &traction_drive::TYPE,
];

/// The enumeration items (name, description) of `choices`, item k + 1 for choice k.
pub const fn items<T: Copy, const N: usize>(
    choices: &[Choice<T>; N],
) -> [(&'static str, &'static str); N] {
    let mut out = [("", ""); N];
    let mut k = 0;
    while k < N {
        out[k] = (choices[k].name, choices[k].doc);
        k += 1;
    }
    out
}

/// The choice the enumeration `name` holds (item k + 1 for choice k); refuses any other value.
pub fn chosen<T: Copy>(p: &Named, name: &str, choices: &[Choice<T>]) -> Result<T, String> {
    let item = p.integer(name)?;
    usize::try_from(item)
        .ok()
        .and_then(|k| k.checked_sub(1))
        .and_then(|k| choices.get(k))
        .map(|c| c.value)
        .ok_or_else(|| {
            let names: Vec<String> = (1..)
                .zip(choices)
                .map(|(k, c)| format!("{k} = {}", c.name))
                .collect();
            format!("{name} = {item}: must be one of {}", names.join(", "))
        })
}

/// The item (1, 2, …) of `value` among `choices`, for a start value.
pub fn item_of<T: Copy + PartialEq>(choices: &[Choice<T>], value: T) -> i32 {
    (1..)
        .zip(choices)
        .find(|(_, c)| c.value == value)
        .map_or(0, |(k, _)| k)
}

/// The parameter rows of a catalogued set, numbered from the value reference `first`: start
/// value the set's, range and description the catalogue's.
pub fn parameters<C: Catalogue>(set: &C, first: u32) -> Vec<Variable> {
    (first..)
        .zip(set.entries())
        .map(|(vr, (info, value))| parameter(info, value, vr))
        .collect()
}

/// The parameter row of the catalogued value `name` of `set` at value reference `vr`.
pub fn parameter_named<C: Catalogue>(set: &C, name: &str, vr: u32) -> Variable {
    let (info, value) = catalogued(set, name);
    parameter(info, value, vr)
}

/// The catalogue entry `name` of `set`, with its value.
///
/// # Panics
/// If `set` has no parameter `name` (a fault of a variable table, caught by its tests).
pub fn catalogued<C: Catalogue>(set: &C, name: &str) -> (&'static ParamInfo, f64) {
    match set
        .entries()
        .into_iter()
        .find(|(info, _)| info.name == name)
    {
        Some(entry) => entry,
        None => panic!("{name} is not in the catalogue"),
    }
}

fn parameter(info: &ParamInfo, value: f64, vr: u32) -> Variable {
    Variable::real(info.name, vr, info.unit)
        .parameter(Variability::Fixed, Start::Real(value))
        .range(Some(info.min), Some(info.max))
        .describe(info.doc)
}

/// Sets every parameter of `set` from the value of the same name; the error names it.
pub fn bind<C: Catalogue>(p: &Named, set: &mut C) -> Result<(), String> {
    for (info, slot) in set.fields_mut() {
        *slot = info.check(p.real(info.name)?).map_err(|e| e.to_string())?;
    }
    Ok(())
}
