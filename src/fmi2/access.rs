//! fmi2Get… and fmi2Set…: every value reference, variable type, phase and value is checked
//! against the variable table before anything is read or written.

use super::instance::{allowed, Instance, Phase};
use super::logger::Status;
use super::variables::{Base, Causality, Variable};

impl Instance {
    /// The table index of each value reference, or the refusal.
    fn find(&self, base: Base, vr: u32) -> Result<&Variable, String> {
        match self.index[base as usize].get(vr as usize) {
            Some(&i) => Ok(&self.table[i]),
            None => {
                let other = self
                    .table
                    .iter()
                    .find(|v| v.vr == vr)
                    .map_or(String::new(), |v| {
                        format!(" ({} {:?} has it)", v.kind.base().name(), v.name)
                    });
                Err(format!(
                    "no {} variable has value reference {vr}{other}",
                    base.name()
                ))
            }
        }
    }

    /// Whether `v` may be set in the current phase.
    fn settable(&self, v: &Variable) -> Result<(), String> {
        let ok = match v.causality {
            Causality::Input => true,
            Causality::Parameter => {
                matches!(self.phase, Phase::Instantiated | Phase::InitializationMode)
            }
            _ => false,
        };
        if ok {
            return Ok(());
        }
        Err(match v.causality {
            Causality::Parameter => format!(
                "{:?} is a fixed parameter: set it before fmi2ExitInitializationMode",
                v.name
            ),
            c => format!("{:?} has causality {c:?} and cannot be set", v.name),
        })
    }

    /// Checks a call's phase and that `vrs` and the values are as many.
    fn check_call(
        &mut self,
        func: &str,
        phases: &[Phase],
        vrs: &[u32],
        n: usize,
    ) -> Result<(), Status> {
        self.guard(func, phases)?;
        if vrs.len() != n {
            let msg = format!("{} value references but {n} values", vrs.len());
            return Err(self.fail(func, msg));
        }
        Ok(())
    }

    /// Checks a get call, then makes the outputs it reads current.
    fn prepare(&mut self, func: &str, base: Base, vrs: &[u32], n: usize) -> Result<(), Status> {
        self.check_call(func, allowed::GET, vrs, n)?;
        for &vr in vrs {
            if let Err(e) = self.find(base, vr) {
                return Err(self.fail(func, e));
            }
        }
        if matches!(self.phase, Phase::InitializationMode | Phase::StepComplete) {
            if let Err(e) = self.refresh_for(base, vrs) {
                return Err(self.fail(func, e));
            }
        }
        Ok(())
    }

    /// Checks each value reference (settable now) and value (with `valid`) in one pass, then
    /// writes them all and marks the outputs stale; nothing is written if one is refused.
    fn write<T>(
        &mut self,
        func: &str,
        base: Base,
        vrs: &[u32],
        vals: &[T],
        valid: impl Fn(&Variable, &T) -> Result<(), String>,
        mut put: impl FnMut(&mut super::model::Values, usize, &T),
    ) -> Status {
        if let Err(s) = self.check_call(func, allowed::SET, vrs, vals.len()) {
            return s;
        }
        let mut parameter = false;
        for (&vr, x) in vrs.iter().zip(vals) {
            let checked = self.find(base, vr).and_then(|v| {
                self.settable(v)?;
                valid(v, x).map_err(|e| format!("{:?}: {e}", v.name))?;
                Ok(v.causality == Causality::Parameter)
            });
            match checked {
                Ok(p) => parameter |= p,
                Err(e) => return self.fail(func, e),
            }
        }
        for (&vr, x) in vrs.iter().zip(vals) {
            put(&mut self.values, vr as usize, x);
        }
        if parameter {
            self.model = None;
        }
        self.dirty = true;
        Status::Ok
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Status {
        if let Err(s) = self.prepare("fmi2GetReal", Base::Real, vrs, out.len()) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.real[vr as usize];
        }
        Status::Ok
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Status {
        if let Err(s) = self.prepare("fmi2GetInteger", Base::Integer, vrs, out.len()) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.integer[vr as usize];
        }
        Status::Ok
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Status {
        if let Err(s) = self.prepare("fmi2GetBoolean", Base::Boolean, vrs, out.len()) {
            return s;
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = self.values.boolean[vr as usize];
        }
        Status::Ok
    }

    /// The strings of `vrs`, in order.
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<&str>, Status> {
        self.prepare("fmi2GetString", Base::String, vrs, vrs.len())?;
        Ok(vrs
            .iter()
            .map(|&vr| self.values.string[vr as usize].as_str())
            .collect())
    }

    /// Refuses NaN, infinities and values outside [min, max].
    pub fn set_real(&mut self, vrs: &[u32], vals: &[f64]) -> Status {
        let valid = |v: &Variable, x: &f64| in_bounds(v, *x);
        self.write("fmi2SetReal", Base::Real, vrs, vals, valid, |s, i, x| {
            s.real[i] = *x
        })
    }

    /// Integers and enumerations; refuses values outside [min, max] (an enumeration's items).
    pub fn set_integer(&mut self, vrs: &[u32], vals: &[i32]) -> Status {
        let valid = |v: &Variable, x: &i32| in_bounds(v, f64::from(*x));
        self.write(
            "fmi2SetInteger",
            Base::Integer,
            vrs,
            vals,
            valid,
            |s, i, x| s.integer[i] = *x,
        )
    }

    pub fn set_boolean(&mut self, vrs: &[u32], vals: &[bool]) -> Status {
        let valid = |_: &Variable, _: &bool| Ok(());
        self.write(
            "fmi2SetBoolean",
            Base::Boolean,
            vrs,
            vals,
            valid,
            |s, i, x| s.boolean[i] = *x,
        )
    }

    pub fn set_string(&mut self, vrs: &[u32], vals: &[&str]) -> Status {
        let valid = |_: &Variable, _: &&str| Ok(());
        self.write(
            "fmi2SetString",
            Base::String,
            vrs,
            vals,
            valid,
            |s, i, x| (*x).clone_into(&mut s.string[i]),
        )
    }
}

/// A finite value inside the variable's [min, max].
pub(super) fn in_bounds(v: &Variable, x: f64) -> Result<(), String> {
    if !x.is_finite() {
        return Err(format!("{x} is not a finite number"));
    }
    let (min, max) = v.bounds();
    if let Some(m) = min.filter(|m| x < *m) {
        return Err(format!("{x} is below min = {m}"));
    }
    if let Some(m) = max.filter(|m| x > *m) {
        return Err(format!("{x} is above max = {m}"));
    }
    Ok(())
}
