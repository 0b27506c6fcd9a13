//! Parameter catalogues: each parameter set of the library names its values once — structured
//! name, SI unit, rule, range and meaning — beside the field that holds it ([`Catalogue`]).
//! The FMUs' variable tables, their parameter binding and the documentation are read from
//! these catalogues, so that a parameter added to a set appears in all of them.

use std::fmt;

/// What a value must satisfy besides its range.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Rule {
    /// Finite and > 0.
    Positive,
    /// Finite and ≥ 0.
    NonNegative,
    /// Finite.
    Finite,
}

impl fmt::Display for Rule {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Self::Positive => "finite and > 0",
            Self::NonNegative => "finite and >= 0",
            Self::Finite => "finite",
        })
    }
}

/// Metadata of one parameter.
#[derive(Debug, PartialEq)]
pub struct ParamInfo {
    /// Structured name (FMU parameter name), e.g. `body.mass`.
    pub name: &'static str,
    /// SI unit.
    pub unit: &'static str,
    /// Validity rule.
    pub rule: Rule,
    /// Smallest value an importer may set, in `unit` (inclusive; the rule may exclude it).
    pub min: f64,
    /// Plausible ceiling, in `unit` (inclusive), with its reason where it is defined.
    pub max: f64,
    /// Meaning, and the source or reasoning of the default value.
    pub doc: &'static str,
}

impl ParamInfo {
    /// `Ok(value)` if the value satisfies the rule and lies in [`ParamInfo::min`],
    /// [`ParamInfo::max`].
    pub fn check(&'static self, value: f64) -> Result<f64, ParamError> {
        let ok = value.is_finite()
            && match self.rule {
                Rule::Positive => value > 0.0,
                Rule::NonNegative => value >= 0.0,
                Rule::Finite => true,
            };
        if !ok {
            return Err(ParamError::Invalid {
                name: self.name,
                value,
                rule: self.rule,
            });
        }
        if value < self.min {
            return Err(ParamError::BelowMin {
                name: self.name,
                value,
                min: self.min,
                unit: self.unit,
            });
        }
        if value > self.max {
            return Err(ParamError::AboveMax {
                name: self.name,
                value,
                max: self.max,
                unit: self.unit,
            });
        }
        Ok(value)
    }
}

/// A parameter broke its rule, or a name is unknown.
#[derive(Debug, Clone, PartialEq)]
pub enum ParamError {
    /// The value breaks the rule of the named parameter.
    Invalid {
        /// Structured name, e.g. `body.mass`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The rule.
        rule: Rule,
    },
    /// The value lies below the named parameter's minimum.
    BelowMin {
        /// Structured name, e.g. `spring.n`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The minimum ([`ParamInfo::min`]).
        min: f64,
        /// The parameter's SI unit.
        unit: &'static str,
    },
    /// The value lies above the named parameter's plausible ceiling.
    AboveMax {
        /// Structured name, e.g. `body.mass`.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The ceiling ([`ParamInfo::max`]).
        max: f64,
        /// The parameter's SI unit.
        unit: &'static str,
    },
    /// No parameter has this name.
    Unknown(String),
}

impl fmt::Display for ParamError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Invalid { name, value, rule } => write!(f, "{name} = {value}: must be {rule}"),
            Self::BelowMin {
                name,
                value,
                min,
                unit,
            } => write!(f, "{name} = {value}: must be at least {min} {unit}"),
            Self::AboveMax {
                name,
                value,
                max,
                unit,
            } => write!(
                f,
                "{name} = {value}: must be at most {max} {unit} (more than any locomotive of this kind)"
            ),
            Self::Unknown(name) => write!(f, "unknown parameter {name:?}"),
        }
    }
}

impl std::error::Error for ParamError {}

/// One value of an enumerated parameter: its name, meaning and value.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Choice<T> {
    /// The name, e.g. `collinear`.
    pub name: &'static str,
    /// What the choice means.
    pub doc: &'static str,
    /// The value it stands for.
    pub value: T,
}

/// The value called `name` among `choices`.
pub fn choose<T: Copy>(choices: &[Choice<T>], name: &str) -> Option<T> {
    choices.iter().find(|c| c.name == name).map(|c| c.value)
}

/// A parameter set whose every value is named in a catalogue.
pub trait Catalogue: Copy {
    /// Every parameter with a mutable reference to its value, in documentation order.
    fn fields_mut(&mut self) -> Vec<(&'static ParamInfo, &mut f64)>;

    /// Every parameter with its metadata and current value, in documentation order.
    fn entries(&self) -> Vec<(&'static ParamInfo, f64)> {
        let mut copy = *self;
        copy.fields_mut()
            .into_iter()
            .map(|(info, v)| (info, *v))
            .collect()
    }

    /// Value of the parameter `name`.
    fn get(&self, name: &str) -> Result<f64, ParamError> {
        self.entries()
            .into_iter()
            .find(|(info, _)| info.name == name)
            .map(|(_, v)| v)
            .ok_or_else(|| ParamError::Unknown(name.to_owned()))
    }

    /// Sets the parameter `name` after checking it; nothing changes on an error.
    fn set(&mut self, name: &str, value: f64) -> Result<(), ParamError> {
        let (info, slot) = self
            .fields_mut()
            .into_iter()
            .find(|(info, _)| info.name == name)
            .ok_or_else(|| ParamError::Unknown(name.to_owned()))?;
        *slot = info.check(value)?;
        Ok(())
    }

    /// Checks every value; the error names the first offender.
    fn check_all(&self) -> Result<(), ParamError> {
        self.entries()
            .into_iter()
            .try_for_each(|(info, value)| info.check(value).map(|_| ()))
    }
}

/// `name unit rule [min MIN] max MAX => field, doc;` (MIN, MAX: a literal, a constant or a
/// parenthesised expression) entries into the `(&'static ParamInfo,
/// &mut f64)` pairs of [`Catalogue::fields_mut`] (min 0 where none is given).
macro_rules! catalogue {
    (@min) => { 0.0 };
    (@min $min:tt) => { $min };
    ($($name:literal $unit:literal $rule:ident $(min $min:tt)? max $max:tt => $field:expr, $doc:expr;)*) => {
        vec![$((
            &$crate::catalogue::ParamInfo {
                name: $name,
                unit: $unit,
                rule: $crate::catalogue::Rule::$rule,
                min: $crate::catalogue::catalogue!(@min $($min)?),
                max: $max,
                doc: $doc,
            },
            &mut $field,
        )),*]
    };
}
pub(crate) use catalogue;
