//! Tests of the integrator against closed-form solutions and its own contract.

mod accuracy;
mod auto;
mod dense;
mod failures;
mod state;
mod stiff;

use super::*;
use std::convert::Infallible;

/// `y' = −λ·y`: `y = y0·e^(−λt)`.
#[derive(Debug)]
pub(super) struct Decay(pub(super) f64);

impl OdeSystem for Decay {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = -self.0 * y[0];
        Ok(())
    }
}

/// `x'' = −ω²·x` as `(x, v)`: `x = cos ωt` from `(1, 0)`.
#[derive(Debug)]
pub(super) struct Oscillator(pub(super) f64);

impl OdeSystem for Oscillator {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = y[1];
        dydt[1] = -self.0 * self.0 * y[0];
        Ok(())
    }
}

/// A scalar problem `y' = f(t, y)`.
#[derive(Debug, Clone, Copy)]
pub(super) struct Scalar(pub(super) fn(f64, f64) -> f64);

impl OdeSystem for Scalar {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = (self.0)(t, y[0]);
        Ok(())
    }
}

/// `y' = y·cos t`: `y = e^(sin t)` from 1 (non-autonomous, non-linear in t).
pub(super) const EXP_SIN: Scalar = Scalar(|t, y| y * t.cos());

/// `y' = 1`, failing physically once `y > limit` or returning NaN after `nan_after`.
#[derive(Debug)]
pub(super) struct Ramp {
    pub(super) limit: f64,
    pub(super) nan_after: f64,
}

impl OdeSystem for Ramp {
    type Failure = String;
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<String>> {
        if y[0] > self.limit {
            return Err(RhsError::Physical(format!(
                "wheel 12 lifted off (y = {:.3})",
                y[0]
            )));
        }
        dydt[0] = if t >= self.nan_after { f64::NAN } else { 1.0 };
        Ok(())
    }
}

pub(super) fn opts(method: Method, rtol: f64) -> SolverOptions {
    SolverOptions {
        method,
        rel_tolerance: rtol,
        abs_tolerance: rtol * 1e-3,
        ..SolverOptions::default()
    }
}

pub(super) const METHODS: [Method; 3] = [
    Method::DormandPrince54,
    Method::BogackiShampine32,
    Method::Ros34Pw2,
];
