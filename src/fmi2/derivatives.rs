//! fmi2SetRealInputDerivatives: first derivatives of continuous Real inputs, for a model
//! that declares `canInterpolateInputs`.
//!
//! FMI 2.0 (§4.1.2, §4.2.1): "inputs and their derivatives are set with respect to the
//! beginning of a communication time step"; within step i the input is
//! `u(t) = Σ_j u_i^(j) (t − tc_i)^j / j!`, the derivatives belonging to the communication
//! point tc_i; restrictions as for fmi2SetReal. So here:
//! * allowed where fmi2SetReal is (Instantiated, InitializationMode, StepComplete), only for
//!   Real inputs of variability continuous, order 1 (0 is not allowed by the standard;
//!   orders above 1 are refused: the extrapolation is linear);
//! * a derivative applies to the next fmi2DoStep only and is reset to zero after it (also
//!   after a failed or discarded one), at fmi2Reset and when an FMU state is set — without a
//!   new derivative the input is held;
//! * fmi2SetReal of the input keeps its derivative (both refer to the same point);
//! * after the step the input's value is the extrapolated one, u + u'·h (the input at the
//!   FMU's current time), so that it stays continuous when the master sets nothing new.

use super::instance::{allowed, Instance};
use super::logger::Status;
use super::variables::{Base, Causality, Variability};

impl Instance {
    /// fmi2SetRealInputDerivatives.
    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        vals: &[f64],
    ) -> Status {
        const F: &str = "fmi2SetRealInputDerivatives";
        if let Err(s) = self.guard(F, allowed::SET) {
            return s;
        }
        if !self.ty.info.can_interpolate_inputs {
            let id = self.ty.info.model_identifier;
            return self.fail(
                F,
                format!("{id} does not interpolate inputs (canInterpolateInputs = false)"),
            );
        }
        if orders.len() != vrs.len() || vals.len() != vrs.len() {
            let msg = format!(
                "{} value references, {} orders, {} values",
                vrs.len(),
                orders.len(),
                vals.len()
            );
            return self.fail(F, msg);
        }
        let mut held = Vec::new();
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(vals) {
            let Some(&i) = self.index[Base::Real as usize].get(vr as usize) else {
                return self.fail(F, format!("no Real variable has value reference {vr}"));
            };
            let v = &self.table[i];
            let rule = if v.causality != Causality::Input
                || v.variability != Variability::Continuous
            {
                Some("is not a continuous input".to_string())
            } else if order != 1 {
                Some(format!("order {order}: only first derivatives (order 1) are supported, the inputs are extrapolated linearly"))
            } else if !x.is_finite() {
                Some(format!("derivative {x} is not a finite number"))
            } else {
                None
            };
            if let Some(rule) = rule {
                let msg = format!("{:?} {rule}", v.name);
                return self.fail(F, msg);
            }
            if let Some((name, why)) = self.ty.info.held(&v.name) {
                held.push(format!(
                    "{name:?} is held within a step ({why}): its derivative is ignored"
                ));
            }
        }
        for (&vr, &x) in vrs.iter().zip(vals) {
            let name = &self.table[self.index[Base::Real as usize][vr as usize]].name;
            if self.ty.info.held(name).is_none() {
                self.rates[vr as usize] = x;
            }
        }
        if held.is_empty() {
            Status::Ok
        } else {
            self.log
                .log(Status::Warning, &format!("{F}: {}", held.join("; ")));
            Status::Warning
        }
    }

    /// The inputs at `dt` \[s\] into the step, checked against their ranges before the step.
    pub(super) fn check_extrapolated(&self, dt: f64) -> Result<(), String> {
        for (vr, r) in self.rates.iter().enumerate().filter(|(_, r)| **r != 0.0) {
            let v = &self.table[self.index[Base::Real as usize][vr]];
            let x = self.values.real[vr] + r * dt;
            super::access::in_bounds(v, x).map_err(|e| {
                format!(
                    "{:?} extrapolated with its derivative {r} to the end of the step: {e}",
                    v.name
                )
            })?;
        }
        Ok(())
    }

    /// Moves the inputs `dt` \[s\] along their derivatives, then resets the derivatives.
    pub(super) fn finish_extrapolation(&mut self, dt: f64) {
        for (x, r) in self.values.real.iter_mut().zip(&mut self.rates) {
            if *r != 0.0 {
                *x += *r * dt;
                *r = 0.0;
            }
        }
    }
}
