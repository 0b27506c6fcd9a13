//! Integrator settings and their validation.

use super::rosenbrock::{RosenbrockTableau, ROS34PW2};
use super::tableau::{Tableau, BOGACKI_SHAMPINE_32, DORMAND_PRINCE_54};
use super::SolveError;
use crate::catalogue::Choice;

/// The integration method: an explicit embedded pair or a linearly implicit Rosenbrock-W
/// method.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Method {
    /// Dormand–Prince 5(4), explicit, FSAL, 6 evaluations per step.
    #[default]
    DormandPrince54,
    /// Bogacki–Shampine 3(2), explicit, FSAL, 3 evaluations per step.
    BogackiShampine32,
    /// ROS34PW2, Rosenbrock-W 3(2), linearly implicit, L-stable: 3 evaluations per step plus
    /// the derivative at the new state, one LU factorisation of `I − h·γ·J` whenever the step
    /// or the Jacobian changes, four solves ([`super::rosenbrock`]).
    Ros34Pw2,
    /// ROS34PW2 where the step is bounded by stiffness, Bogacki–Shampine 3(2) where the motion
    /// itself needs steps short enough for the explicit pair (half the work per step);
    /// switched by a stiffness estimate (see the module docs of [`super`], "Automatic choice").
    Auto,
}

impl Method {
    /// The methods by name (as `solver.method` names them).
    pub const CHOICES: [Choice<Method>; 4] = [
        Choice {
            name: "ros34pw2",
            doc: "Rosenbrock-W ROS34PW2 3(2), linearly implicit: no stability bound from the stiff wheel-rail modes",
            value: Method::Ros34Pw2,
        },
        Choice {
            name: "bogackiShampine32",
            doc: "explicit Bogacki-Shampine 3(2): bounded by the stiff wheel-rail modes to steps near 1 ms, about half the work per step (pays where the motion needs such steps anyway, e.g. on irregular track)",
            value: Method::BogackiShampine32,
        },
        Choice {
            name: "dormandPrince54",
            doc: "explicit Dormand-Prince 5(4) (tight tolerances)",
            value: Method::DormandPrince54,
        },
        Choice {
            name: "auto",
            doc: "ROS34PW2 where stiffness bounds the step, Bogacki-Shampine 3(2) where the motion needs steps short enough for it (e.g. on irregular track), switched by a stiffness estimate",
            value: Method::Auto,
        },
    ];

    /// The Butcher tableau of an explicit pair (`None` for a Rosenbrock method).
    pub fn tableau(self) -> Option<&'static Tableau> {
        match self {
            Self::DormandPrince54 => Some(&DORMAND_PRINCE_54),
            Self::BogackiShampine32 => Some(&BOGACKI_SHAMPINE_32),
            Self::Ros34Pw2 | Self::Auto => None,
        }
    }

    /// The coefficients of a Rosenbrock-W method (`None` for an explicit pair; for
    /// [`Method::Auto`] its implicit member).
    pub fn rosenbrock(self) -> Option<&'static RosenbrockTableau> {
        match self {
            Self::Ros34Pw2 | Self::Auto => Some(&ROS34PW2),
            _ => None,
        }
    }

    /// The explicit member of [`Method::Auto`].
    pub fn auto_explicit() -> &'static Tableau {
        &BOGACKI_SHAMPINE_32
    }

    /// Orders of the propagated and the embedded solution ([`Method::Auto`]: those of both
    /// members, 3 and 2).
    pub fn orders(self) -> (u32, u32) {
        match (self.tableau(), self.rosenbrock()) {
            (Some(t), _) => (t.order, t.embedded_order),
            (_, Some(r)) => (r.order, r.embedded_order),
            (None, None) => unreachable!("every method has coefficients"),
        }
    }

    /// Exponents `(α, β)` of the PI step-size controller: with `k` the order of the error
    /// estimate, `β = 0.2/k` and `α = 1/k − 0.75·β` (Hairer's 0.17 and 0.04 for
    /// Dormand–Prince).
    pub fn controller_exponents(self) -> (f64, f64) {
        let k = f64::from(self.orders().1 + 1);
        let beta = 0.2 / k;
        (1.0 / k - 0.75 * beta, beta)
    }
}

/// Settings of the integrator. The error of a step is accepted when the RMS over the states
/// of `err_i / (atol_i + rtol·max(|y_i|, |y_new_i|))` is ≤ 1.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverOptions {
    /// The embedded pair.
    pub method: Method,
    /// Relative tolerance `rtol` \[1\], > 0.
    pub rel_tolerance: f64,
    /// Absolute tolerance `atol` for every state (state units), > 0 (a zero would divide by
    /// zero for a state at rest at 0); per-state values can be set with
    /// [`super::Integrator::set_abs_tolerances`].
    pub abs_tolerance: f64,
    /// Smallest step \[s\] before [`SolveError::StepSizeUnderflow`], ≥ 0. A final step shortened
    /// to hit the target time exactly may be smaller.
    pub min_step: f64,
    /// Largest step \[s\], > `min_step` (may be infinite).
    pub max_step: f64,
    /// First step \[s\]; `None` chooses it from the derivatives (Hairer's starting-step rule).
    pub initial_step: Option<f64>,
    /// `Some(h)`: constant steps of `h` \[s\] without error control (for convergence studies).
    pub fixed_step: Option<f64>,
    /// Most steps (accepted and rejected) one `advance_to` call may take.
    pub max_steps: u64,
    /// Rosenbrock-W only: accepted steps after which the finite-difference Jacobian is
    /// evaluated again, ≥ 1 (it is also evaluated again after a rejected step that used an
    /// older one).
    pub jacobian_max_age: u64,
    /// Dense output: while the system is left unchanged between calls, `advance_to` does not
    /// shorten its steps to land on each target; the state there is interpolated (cubic
    /// Hermite, [`super::Integrator::y`]). A changed system lands on the next target exactly.
    pub interpolate: bool,
}

impl Default for SolverOptions {
    fn default() -> Self {
        Self {
            method: Method::DormandPrince54,
            rel_tolerance: 1e-6,
            abs_tolerance: 1e-9,
            min_step: 1e-12,
            max_step: f64::INFINITY,
            initial_step: None,
            fixed_step: None,
            max_steps: 10_000_000,
            jacobian_max_age: 200,
            interpolate: false,
        }
    }
}

fn invalid<F>(name: &'static str, value: f64, rule: &'static str) -> SolveError<F> {
    SolveError::InvalidOption { name, value, rule }
}

impl SolverOptions {
    /// Checks every rule; the error names the option.
    pub fn validate<F>(&self) -> Result<(), SolveError<F>> {
        let rt = self.rel_tolerance;
        if !(rt.is_finite() && rt > 0.0 && rt < 1.0) {
            return Err(invalid("solver.relTolerance", rt, "finite, > 0 and < 1"));
        }
        let at = self.abs_tolerance;
        if !(at.is_finite() && at > 0.0) {
            return Err(invalid("solver.absTolerance", at, "finite and > 0"));
        }
        let hmin = self.min_step;
        if !(hmin.is_finite() && hmin >= 0.0) {
            return Err(invalid("solver.minStep", hmin, "finite and >= 0 s"));
        }
        if self.max_step.is_nan() || self.max_step <= hmin {
            return Err(invalid("solver.maxStep", self.max_step, "> solver.minStep"));
        }
        for (name, h) in [
            ("solver.initialStep", self.initial_step),
            ("solver.fixedStep", self.fixed_step),
        ] {
            if let Some(h) = h {
                if !(h.is_finite() && h > 0.0 && h <= self.max_step) {
                    return Err(invalid(name, h, "finite, > 0 s and <= solver.maxStep"));
                }
            }
        }
        if self.max_steps == 0 {
            return Err(invalid("solver.maxSteps", 0.0, ">= 1"));
        }
        if self.jacobian_max_age == 0 {
            return Err(invalid("solver.jacobianMaxAge", 0.0, ">= 1"));
        }
        Ok(())
    }
}
