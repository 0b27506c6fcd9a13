//! One Rosenbrock-W step (ROS34PW2, [`crate::solver::rosenbrock`]): finite-difference
//! Jacobian reused over steps, LU of `I − h_W·γ·J` reused while the step stays near `h_W`.

use super::step::combine;
use super::{system_error, Attempt, Integrator, Scheme, Source};
use crate::solver::colouring::Colouring;
use crate::solver::linalg::IterationMatrix;
use crate::solver::rosenbrock::STAGES;
use crate::solver::{OdeSystem, RhsError, SolveError};

/// The factorisation of `I − h_W·γ·J` is reused for steps `h` with `h/h_W` in this range
/// (a W-method keeps its order for `A = (h_W/h)·J`); outside it is factorised again.
const REUSE: std::ops::RangeInclusive<f64> = 0.8..=1.25;

/// Rosenbrock-W work space: the Jacobian, the factorised iteration matrix, scratch.
#[derive(Debug)]
pub(super) struct Linear {
    /// Row-major `dim × dim`.
    pub(super) jacobian: Vec<f64>,
    /// Whether `jacobian` is in use (else the next attempt evaluates it at `(t, y)`).
    pub(super) jacobian_valid: bool,
    /// Accepted steps since the Jacobian was evaluated.
    pub(super) age: u64,
    /// `I − h_w·γ·J`.
    pub(super) lu: IterationMatrix,
    /// The step of the factorisation \[s\]; 0 when not factorised.
    pub(super) h_w: f64,
    /// Solve scratch and the perturbed derivative of the finite differences.
    pub(super) scratch: Vec<f64>,
    pub(super) perturbed: Vec<f64>,
    /// The columns perturbed together in the finite differences.
    pub(super) colouring: Colouring,
}

impl Linear {
    /// For `n` states of which the first `positions` are positions, the Jacobian's columns
    /// coloured by `colouring`.
    pub(super) fn new(n: usize, positions: usize, colouring: Colouring) -> Self {
        Self {
            colouring,
            jacobian: vec![0.0; n * n],
            jacobian_valid: false,
            age: 0,
            lu: IterationMatrix::new(n, positions),
            h_w: 0.0,
            scratch: vec![0.0; n],
            perturbed: vec![0.0; n],
        }
    }

    /// Drops the Jacobian (and with it the factorisation).
    pub(super) fn invalidate(&mut self) {
        self.jacobian_valid = false;
        self.h_w = 0.0;
    }
}

impl<S: OdeSystem> Integrator<S> {
    /// Forward differences at `(t, y)` with stage 0 holding `f(t, y)`: column `j` from a
    /// perturbation `δ_j = √ε·max(|y_j|, atol_j/rtol)`, the columns of one colour
    /// ([`Colouring`]) perturbed in one evaluation, each writing only the rows it reaches.
    fn evaluate_jacobian(&mut self) -> Result<(), SolveError<S::Failure>> {
        let (n, t) = (self.dim, self.t_step);
        let scale = f64::EPSILON.sqrt();
        let rt = self.options.rel_tolerance;
        self.y_stage.copy_from_slice(&self.y);
        let lin = &mut self.linear;
        for colour in lin.colouring.colours() {
            for &j in colour {
                let yj = self.y[j];
                self.y_stage[j] = yj + scale * yj.abs().max(self.atol[j] / rt);
            }
            self.stats.rhs_evaluations += 1;
            self.last_eval_current = false;
            self.system
                .rhs(t, &self.y_stage, &mut lin.perturbed)
                .map_err(|e| system_error(t, e))?;
            if let Some(index) = lin.perturbed.iter().position(|v| !v.is_finite()) {
                return Err(SolveError::NonFiniteDerivative { t, index });
            }
            for &j in colour {
                let delta = self.y_stage[j] - self.y[j];
                self.y_stage[j] = self.y[j];
                for &i in lin.colouring.rows(j) {
                    lin.jacobian[i * n + j] = (lin.perturbed[i] - self.k[i]) / delta;
                }
            }
        }
        self.stats.jacobian_evaluations += 1;
        self.linear.jacobian_valid = true;
        self.linear.age = 0;
        self.linear.h_w = 0.0;
        self.measure_stiffness();
        Ok(())
    }

    /// One step of size `h` from `(t, y)` with slot 0 = `f(t, y)`: fills `y_new` and, when the
    /// error is accepted, slot 1 with `f(t + h, y_new)`; returns the scaled error norm.
    pub(super) fn attempt_rosenbrock(
        &mut self,
        h: f64,
    ) -> Result<Attempt<S::Failure>, SolveError<S::Failure>> {
        let Scheme::Rosenbrock(tr) = self.scheme else {
            unreachable!("Rosenbrock attempt with Rosenbrock coefficients")
        };
        if !self.linear.jacobian_valid {
            self.evaluate_jacobian()?;
        }
        let lin = &mut self.linear;
        if lin.h_w == 0.0 || !REUSE.contains(&(h / lin.h_w)) {
            self.stats.factorizations += 1;
            if lin.lu.factor(&lin.jacobian, h * tr.gamma).is_err() {
                lin.h_w = 0.0;
                return Ok(Attempt::Singular);
            }
            lin.h_w = h;
        }
        let n = self.dim;
        for i in 0..STAGES {
            let slot = i + 1;
            if i == 0 {
                self.k.copy_within(..n, n);
            } else {
                self.y_stage.copy_from_slice(&self.y);
                combine_into(&mut self.y_stage, &self.k[n..slot * n], &tr.a[i][..i], 1.0);
                let ts = self.t_step + tr.nodes[i] * h;
                match self.eval(ts, slot, Source::Stage) {
                    Ok(()) => {}
                    Err(RhsError::StepTooLarge(f)) => return Ok(Attempt::Retry(f)),
                    Err(e) => return Err(system_error(ts, e)),
                }
                self.check_derivative(ts, slot)?;
            }
            // u_i = W⁻¹·(h·γ·f_i + γ·Σ c_ij·u_j)
            let (done, rest) = self.k.split_at_mut(slot * n);
            let u = &mut rest[..n];
            u.iter_mut().for_each(|v| *v *= h * tr.gamma);
            combine_into(u, &done[n..], &tr.c[i][..i], tr.gamma);
            let lin = &mut self.linear;
            lin.lu.solve(&lin.jacobian, u, &mut lin.scratch);
        }
        let us = &self.k[n..];
        combine(&mut self.y_new, &self.y, us, &tr.m, 1.0);
        if let Some(index) = self.y_new.iter().position(|v| !v.is_finite()) {
            return Err(SolveError::NonFiniteState {
                t: self.t_step + h,
                index,
            });
        }
        let err = if self.options.fixed_step.is_some() {
            0.0
        } else {
            combine(&mut self.y_stage, &[], us, &tr.e, 1.0);
            self.error_norm()
        };
        if err <= 1.0 {
            // The derivative at the new state (the next step's first stage) into slot 1.
            let t1 = self.t_step + h;
            match self.eval(t1, 1, Source::New) {
                Ok(()) => {}
                Err(RhsError::StepTooLarge(f)) => return Ok(Attempt::Retry(f)),
                Err(e) => return Err(system_error(t1, e)),
            }
            self.check_derivative(t1, 1)?;
        }
        Ok(Attempt::Done(err))
    }
}

/// `out += scale·Σ_j w_j·u_j`, `u` holding the vectors one after the other.
fn combine_into(out: &mut [f64], u: &[f64], weights: &[f64], scale: f64) {
    for (uj, &w) in u.chunks_exact(out.len()).zip(weights) {
        if w != 0.0 {
            let sw = scale * w;
            for (o, v) in out.iter_mut().zip(uj) {
                *o += sw * v;
            }
        }
    }
}
