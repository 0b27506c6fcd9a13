//! fmi2Get/Set/FreeFMUstate and their serialization. States are owned by the instance and
//! handed out as addresses, so a handle the instance never gave is refused, not followed.

use super::access::in_bounds;
use super::instance::{allowed, Instance, Phase, Snapshot};
use super::logger::Status;
use super::state_bytes;
use super::variables::{Base, Causality};

/// An FMU state handle: the address of a snapshot owned by the instance.
pub type Handle = usize;

fn address(s: &Snapshot) -> Handle {
    s as *const Snapshot as Handle
}

impl Instance {
    pub fn snapshot(&self) -> Snapshot {
        Snapshot {
            phase: self.phase,
            time: self.time,
            values: self.values.clone(),
            model_state: self
                .model
                .as_ref()
                .map_or(Vec::new(), |m| m.state().to_vec()),
        }
    }

    fn position(&mut self, func: &str, handle: Handle) -> Result<usize, Status> {
        match self.states.iter().position(|s| address(s) == handle) {
            Some(i) => Ok(i),
            None => Err(self.fail(
                func,
                format!("{handle:#x} is not an FMU state of this instance"),
            )),
        }
    }

    /// fmi2GetFMUstate: overwrites `reuse` when given, else makes a new state.
    pub fn get_fmu_state(&mut self, reuse: Option<Handle>) -> Result<Handle, Status> {
        const F: &str = "fmi2GetFMUstate";
        self.guard(F, allowed::ANY)?;
        // The state holds every output.
        if let Err(e) = self.write_stale_outputs() {
            return Err(self.fail(F, e));
        }
        let snap = self.snapshot();
        match reuse {
            Some(h) => {
                let i = self.position(F, h)?;
                *self.states[i] = snap;
                Ok(h)
            }
            None => {
                let b = Box::new(snap);
                let h = address(&b);
                self.states.push(b);
                Ok(h)
            }
        }
    }

    pub fn set_fmu_state(&mut self, handle: Handle) -> Status {
        const F: &str = "fmi2SetFMUstate";
        if let Err(s) = self.guard(F, allowed::ANY) {
            return s;
        }
        let i = match self.position(F, handle) {
            Ok(i) => i,
            Err(s) => return s,
        };
        let snap = (*self.states[i]).clone();
        match self.restore(snap) {
            Ok(()) => Status::Ok,
            Err(e) => self.fail(F, e),
        }
    }

    pub fn free_fmu_state(&mut self, handle: Handle) -> Status {
        match self.position("fmi2FreeFMUstate", handle) {
            Ok(i) => {
                self.states.swap_remove(i);
                Status::Ok
            }
            Err(s) => s,
        }
    }

    pub fn serialize_fmu_state(&mut self, handle: Handle) -> Result<Vec<u8>, Status> {
        let i = self.position("fmi2SerializeFMUstate", handle)?;
        Ok(state_bytes::serialize(self.ty.guid(), &self.states[i]))
    }

    /// fmi2DeSerializeFMUstate: checks the bytes and their fit to this model, then keeps
    /// them as a new state.
    pub fn deserialize_fmu_state(&mut self, bytes: &[u8]) -> Result<Handle, Status> {
        const F: &str = "fmi2DeSerializeFMUstate";
        self.guard(F, allowed::ANY)?;
        let snap = state_bytes::deserialize(self.ty.guid(), bytes).and_then(|s| {
            self.check_snapshot(&s)?;
            Ok(s)
        });
        match snap {
            Ok(s) => {
                let b = Box::new(s);
                let h = address(&b);
                self.states.push(b);
                Ok(h)
            }
            Err(e) => Err(self.fail(F, e)),
        }
    }

    /// A snapshot fits this table: counts, phase, and every value as a set call would check.
    fn check_snapshot(&self, s: &Snapshot) -> Result<(), String> {
        if s.values.counts() != self.start.counts() {
            return Err(format!(
                "the state holds {:?} values (Real, Integer, Boolean, String), the model {:?}",
                s.values.counts(),
                self.start.counts()
            ));
        }
        if s.phase == Phase::Fatal || !s.time.is_finite() {
            return Err(format!(
                "state {:?} at time {} cannot be restored",
                s.phase, s.time
            ));
        }
        for v in &self.table {
            let x = match v.kind.base() {
                Base::Real => s.values.real[v.vr as usize],
                Base::Integer => f64::from(s.values.integer[v.vr as usize]),
                _ => continue,
            };
            in_bounds(v, x).map_err(|e| format!("{:?} in the state: {e}", v.name))?;
        }
        if s.model_state.iter().any(|x| !x.is_finite()) {
            return Err("the model state holds a non-finite number".into());
        }
        Ok(())
    }

    /// Puts the instance into the snapshot's state, rebuilding the model when the
    /// parameters differ.
    fn restore(&mut self, s: Snapshot) -> Result<(), String> {
        self.check_snapshot(&s)?;
        let same_parameters = self.table.iter().all(|v| {
            v.causality != Causality::Parameter || {
                let i = v.vr as usize;
                match v.kind.base() {
                    Base::Real => self.values.real[i].to_bits() == s.values.real[i].to_bits(),
                    Base::Integer => self.values.integer[i] == s.values.integer[i],
                    Base::Boolean => self.values.boolean[i] == s.values.boolean[i],
                    Base::String => self.values.string[i] == s.values.string[i],
                }
            }
        });
        self.values = s.values;
        self.rates.fill(0.0);
        self.time = s.time;
        self.phase = s.phase;
        if !same_parameters {
            self.model = None;
        }
        if matches!(s.phase, Phase::StepComplete | Phase::Terminated) {
            if self.model.is_none() {
                self.model = Some((self.ty.build)(&self.values, &self.resources)?);
            }
            let model = self.model.as_mut().expect("built above");
            model.set_state(&s.model_state)?;
            self.dirty = false;
        } else {
            self.model = None;
            self.dirty = true;
        }
        self.stale = false;
        Ok(())
    }
}
