//! The one small trait the glue drives, and the value store it hands to a model.

use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::OnceLock;

use super::description::Description;

use super::variables::{Base, Causality, ModelInfo, Start, Variable};

/// Current values of all variables, indexed by value reference within each base type.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Values {
    pub real: Vec<f64>,
    pub integer: Vec<i32>,
    pub boolean: Vec<bool>,
    pub string: Vec<String>,
}

/// The value of Real `vr` at `dt` \[s\] into a step whose input derivatives are `rates`
/// (empty or zero: the value itself), computed exactly as the glue moves the inputs.
pub fn at(values: &Values, rates: &[f64], vr: usize, dt: f64) -> f64 {
    let x = values.real[vr];
    match rates.get(vr) {
        Some(r) if *r != 0.0 => x + r * dt,
        _ => x,
    }
}

impl Values {
    /// The start values of a table (zero / false / empty where a variable has none).
    pub fn start(vars: &[Variable]) -> Self {
        let mut v = Values::default();
        for var in vars {
            match (var.kind.base(), &var.start) {
                (Base::Real, Some(Start::Real(x))) => v.real.push(*x),
                (Base::Real, _) => v.real.push(0.0),
                (Base::Integer, Some(Start::Integer(n))) => v.integer.push(*n),
                (Base::Integer, _) => v.integer.push(0),
                (Base::Boolean, Some(Start::Boolean(b))) => v.boolean.push(*b),
                (Base::Boolean, _) => v.boolean.push(false),
                (Base::String, Some(Start::String(s))) => v.string.push(s.to_string()),
                (Base::String, _) => v.string.push(String::new()),
            }
        }
        v
    }

    /// The number of values of each base type, in the order of [`Base`].
    pub fn counts(&self) -> [usize; 4] {
        [
            self.real.len(),
            self.integer.len(),
            self.boolean.len(),
            self.string.len(),
        ]
    }
}

/// The values of a variable table looked up by variable name, to bind parameters by name.
pub struct Named<'a> {
    vars: &'a [Variable],
    values: &'a Values,
    /// Table index by variable name.
    by_name: HashMap<&'a str, usize>,
}

impl<'a> Named<'a> {
    /// `values` of the table `vars` (indexes the names once).
    pub fn new(vars: &'a [Variable], values: &'a Values) -> Self {
        let by_name = vars
            .iter()
            .enumerate()
            .map(|(i, v)| (v.name.as_str(), i))
            .collect();
        Self {
            vars,
            values,
            by_name,
        }
    }

    /// The index of `name` in the store of its base type, if `name` is of base type `base`.
    fn index(&self, name: &str, base: Base) -> Result<usize, String> {
        match self.by_name.get(name).map(|&i| &self.vars[i]) {
            Some(v) if v.kind.base() == base => Ok(v.vr as usize),
            Some(v) => Err(format!(
                "{name} is a {}, not a {}",
                v.kind.base().name(),
                base.name()
            )),
            None => Err(format!("the table has no variable {name:?}")),
        }
    }

    /// The Real `name`.
    pub fn real(&self, name: &str) -> Result<f64, String> {
        Ok(self.values.real[self.index(name, Base::Real)?])
    }

    /// The Integer (or Enumeration) `name`.
    pub fn integer(&self, name: &str) -> Result<i32, String> {
        Ok(self.values.integer[self.index(name, Base::Integer)?])
    }

    /// The Boolean `name`.
    pub fn boolean(&self, name: &str) -> Result<bool, String> {
        Ok(self.values.boolean[self.index(name, Base::Boolean)?])
    }

    /// The String `name`.
    pub fn string(&self, name: &str) -> Result<&'a str, String> {
        Ok(&self.values.string[self.index(name, Base::String)?])
    }
}

/// Where the FMU's `resources/` folder is, when the importer said so.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Resources(pub Option<PathBuf>);

impl Resources {
    /// Resolves a file name the user gave: absolute paths as they are, relative ones inside
    /// `resources/`.
    pub fn resolve(&self, name: &str) -> Result<PathBuf, String> {
        let p = Path::new(name);
        if p.is_absolute() {
            return Ok(p.to_path_buf());
        }
        match &self.0 {
            Some(dir) => Ok(dir.join(p)),
            None => Err(format!(
                "{name:?} is relative, but the importer gave no resource location"
            )),
        }
    }
}

/// Why [`Model::step`] did not complete its communication step.
#[derive(Clone, Debug, PartialEq)]
pub enum StepError {
    /// Bad input or a broken rule: the glue logs it and answers fmi2Error.
    Error(String),
    /// The model could not go on (for example its integration failed) and stopped
    /// `reached` \[s\] after the start of the step, with the outputs set there: the glue logs
    /// the reason, answers fmi2Discard and reports the time as fmi2LastSuccessfulTime.
    Discard {
        /// What stopped the model, and when.
        reason: String,
        /// Time advanced within the step \[s\], 0 ≤ reached < h.
        reached: f64,
    },
}

impl From<String> for StepError {
    fn from(e: String) -> Self {
        StepError::Error(e)
    }
}

/// A library model bound to a variable table. Errors are messages that name the variable and
/// the rule broken; the glue logs them and answers fmi2Error.
pub trait Model {
    /// Sets the outputs from the current inputs and state, without advancing time.
    fn update(&mut self, values: &mut Values) -> Result<(), String>;
    /// Advances from `t` to `t + h` \[s\], then sets the outputs. Within the step each
    /// continuous input u is `u + rates[vr]·(τ − t)` (`rates` by Real value reference, in the
    /// input's unit per second; zero: held). Only a model that declares
    /// `canInterpolateInputs` gets rates other than zero; the glue moves the inputs in
    /// `values` to the end of the step afterwards.
    fn step(&mut self, values: &mut Values, rates: &[f64], t: f64, h: f64)
        -> Result<(), StepError>;
    /// Internal state beyond the variables (for FMU states); empty for a memoryless model.
    fn state(&self) -> &[f64];
    /// Whether the last successful [`Model::step`] left its outputs to [`Model::read_outputs`],
    /// which the glue then calls before each read until the next step or change (false: the
    /// step wrote them all). Asked right after each step.
    fn lazy_outputs(&self) -> bool {
        false
    }
    /// After a step of a model with [`Model::lazy_outputs`]: writes at least the outputs among
    /// the value references `vrs` of base `base` that are about to be read. The default
    /// writes them all ([`Model::update`]).
    fn read_outputs(&mut self, values: &mut Values, base: Base, vrs: &[u32]) -> Result<(), String> {
        let _ = (base, vrs);
        self.update(values)
    }
    /// Restores what [`Model::state`] returned.
    fn set_state(&mut self, state: &[f64]) -> Result<(), String>;
}

/// A model without state: its outputs are a function of the inputs and parameters alone.
/// [`Memoryless`] makes it a [`Model`].
pub trait Algebraic {
    /// Sets the outputs for the inputs at `dt` \[s\] into a step with input derivatives
    /// `rates` (read the inputs with [`at`]).
    fn outputs(&mut self, values: &mut Values, rates: &[f64], dt: f64) -> Result<(), String>;
}

/// The [`Model`] of an [`Algebraic`] one: every step evaluates it at the inputs of the end
/// of the step; its FMU state is empty.
pub struct Memoryless<A>(pub A);

impl<A: Algebraic> Model for Memoryless<A> {
    fn update(&mut self, values: &mut Values) -> Result<(), String> {
        self.0.outputs(values, &[], 0.0)
    }

    fn step(
        &mut self,
        values: &mut Values,
        rates: &[f64],
        _t: f64,
        h: f64,
    ) -> Result<(), StepError> {
        Ok(self.0.outputs(values, rates, h)?)
    }

    fn state(&self) -> &[f64] {
        &[]
    }

    fn set_state(&mut self, state: &[f64]) -> Result<(), String> {
        match state {
            [] => Ok(()),
            _ => Err(format!(
                "the model has no state, the FMU state has {} numbers",
                state.len()
            )),
        }
    }
}

/// Builds a model from the parameter values (at fmi2ExitInitializationMode).
pub type Build = fn(&Values, &Resources) -> Result<Box<dyn Model>, String>;

/// The [`ModelType`] of the FMU `$id` (its modelIdentifier), from the module `description`
/// in scope (the variable table), the documentation `modelDescription/$id.html`, and the
/// model's `build` and `write_resources` functions.
#[macro_export]
macro_rules! model_type {
    ($id:literal, $build:expr, $write_resources:expr) => {
        $crate::fmi2::model::ModelType {
            info: &description::INFO,
            variables: description::variables,
            build: $build,
            write_resources: $write_resources,
            documentation: include_str!(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/modelDescription/",
                $id,
                ".html"
            )),
            description: std::sync::OnceLock::new(),
        }
    };
}

/// One FMU this binary serves: found by its GUID at fmi2Instantiate.
pub struct ModelType {
    pub info: &'static ModelInfo,
    pub variables: fn() -> Vec<Variable>,
    pub build: Build,
    /// Writes the files of the FMU's `resources/` folder into the given folder.
    pub write_resources: fn(&Path) -> Result<(), String>,
    /// The hand-written part of `documentation/index.html` (HTML body content).
    pub documentation: &'static str,
    /// modelDescription.xml and GUID, written from the table at first use.
    pub description: OnceLock<Result<Description, String>>,
}

impl ModelType {
    /// modelDescription.xml and the GUID, or why the variable table is refused.
    pub fn description(&self) -> Result<&Description, &str> {
        let d = self
            .description
            .get_or_init(|| Description::of(self.info, &(self.variables)()));
        d.as_ref().map_err(String::as_str)
    }

    /// The GUID (empty if the variable table is refused, so that no GUID matches it).
    pub fn guid(&self) -> &str {
        self.description().map_or("", |d| d.guid.as_str())
    }

    /// The value references of the Real variables of causality `c`, in table order.
    pub fn reals(&self, c: Causality) -> Vec<u32> {
        (self.variables)()
            .iter()
            .filter(|v| v.causality == c && v.kind.base() == Base::Real)
            .map(|v| v.vr)
            .collect()
    }
}
