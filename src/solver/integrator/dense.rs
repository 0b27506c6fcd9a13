//! Dense output ([`SolverOptions::interpolate`](crate::solver::SolverOptions::interpolate)):
//! while the system is left unchanged, `advance_to` takes its own steps past the target and
//! reports the state there from the cubic Hermite interpolant of the last step,
//!
//! `y(t_p + θh) = (1 − θ)²(1 + 2θ)·y_p + θ(1 − θ)²·h·f_p + θ²(3 − 2θ)·y + θ²(θ − 1)·h·f`,
//!
//! built from the step's end points and their derivatives (both at hand: the derivative at
//! the new state is the next step's first stage). Its error is `O(h⁴)`, one order above the
//! local error of the third-order methods it serves. A change of the system (new inputs)
//! takes the integrator back to the reported point first ([`Integrator::system_mut`]).

use super::Integrator;
use crate::solver::OdeSystem;

/// The accepted step before the current point: its start and the state and derivative there.
#[derive(Debug)]
pub(super) struct Previous {
    pub(super) t: f64,
    pub(super) y: Vec<f64>,
    pub(super) f: Vec<f64>,
    pub(super) valid: bool,
}

impl Previous {
    pub(super) fn new(dim: usize) -> Self {
        Self {
            t: 0.0,
            y: vec![0.0; dim],
            f: vec![0.0; dim],
            valid: false,
        }
    }
}

/// The cubic Hermite weights `(y_p, h·f_p, y, h·f)` at `θ` ∈ [0, 1].
pub(crate) fn hermite_weights(theta: f64) -> [f64; 4] {
    let s = 1.0 - theta;
    [
        s * s * (1.0 + 2.0 * theta),
        theta * s * s,
        theta * theta * (3.0 - 2.0 * theta),
        theta * theta * (theta - 1.0),
    ]
}

impl<S: OdeSystem> Integrator<S> {
    /// Whether the last step went past [`Integrator::t`] (whose state is then interpolated).
    pub fn ahead(&self) -> bool {
        self.t_out < self.t_step
    }

    /// Keeps `(t, y, f(t, y))` as the start of the step about to be accepted (dense output
    /// only).
    pub(super) fn keep_previous(&mut self) {
        if self.options.interpolate {
            let d = self.dim;
            self.prev.t = self.t_step;
            self.prev.y.copy_from_slice(&self.y);
            self.prev.f.copy_from_slice(&self.k[..d]);
            self.prev.valid = true;
        }
    }

    /// Reports the state at `t_end` (inside the last step) in `y_out`.
    pub(super) fn interpolate_to(&mut self, t_end: f64) {
        debug_assert!(self.prev.valid && self.prev.t <= t_end && t_end <= self.t_step);
        let h = self.t_step - self.prev.t;
        let [a, b, c, e] = hermite_weights((t_end - self.prev.t) / h);
        let d = self.dim;
        let f = &self.k[..d];
        for (i, out) in self.y_out.iter_mut().enumerate() {
            *out = a * self.prev.y[i] + b * h * self.prev.f[i] + c * self.y[i] + e * h * f[i];
        }
        self.t_out = t_end;
        self.last_eval_current = false;
    }

    /// Goes back to the reported point when the last step went past it (the Jacobian and the
    /// step proposal stay).
    pub(super) fn rewind(&mut self) {
        if self.ahead() {
            self.t_step = self.t_out;
            std::mem::swap(&mut self.y, &mut self.y_out);
            self.prev.valid = false;
            self.derivative_valid = false;
            self.last_eval_current = false;
        }
    }
}
