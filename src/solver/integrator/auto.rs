//! [`Method::Auto`](crate::solver::Method::Auto): ROS34PW2 where stiffness bounds the step,
//! Bogacki–Shampine 3(2) where the motion itself needs steps the explicit pair can take
//! stably. Both are of order 3 with an embedded order 2, share the step-size controller, the
//! derivative at the current state (first same as last) and the dense output, so a switch
//! costs nothing but the decision:
//!
//! * implicit → explicit: with the Jacobian's spectral radius ρ (power iteration each time a
//!   Jacobian is evaluated), the explicit pair can take steps up to about `2.5/ρ` (its
//!   stability region reaches 2.5 on the negative real axis) at half the cost per step, so it
//!   is the cheaper while the implicit step stays below `3/ρ` (`h·ρ < 3`, a margin for the
//!   rejections of an explicit method at its stability bound) for 20 accepted steps in a
//!   row;
//! * explicit → implicit: every 10 accepted steps one extra evaluation probes the stiffness
//!   in the direction of the step's error (at the stability bound the error is the growing
//!   stiff component; Hairer & Wanner II, §IV.2, estimate it from two stages at different
//!   times, which the smooth part of the motion spoils for Bogacki–Shampine's nodes). Two
//!   probes in a row with `h·ρ > 2` (the step at its stability bound) switch to the implicit
//!   member if it is expected to take steps more than twice as long (one implicit step costs
//!   about two explicit ones: four evaluations and four solves against three evaluations).
//!   Its expected step is the one it took when it was left, grown by 3 % per probe that finds
//!   the explicit step bound (doubling in 240 steps), so that a motion that has become smooth
//!   is tried implicitly again, each try from a Jacobian evaluated afresh. Where it has not,
//!   a try costs that Jacobian and about 20 implicit steps with their factorisations (on
//!   irregular track, where the motion keeps the steps short, about a tenth of the work when
//!   tried every 240 steps). A spell of the implicit member that ends without a step of
//!   `h·ρ ≥ 6` (twice what the explicit pair takes where it is the cheaper) is a failed try:
//!   each in a row halves the growth for the next, down to 1/64 of it after six (doubling in
//!   about 15 000 steps); a spell with such a step restores it.

use super::{AutoState, Integrator, Scheme, Source};
use crate::solver::rosenbrock::ROS34PW2;
use crate::solver::tableau::Tableau;
use crate::solver::{Method, OdeSystem};

/// `h·ρ` of an implicit step below which the explicit pair costs less.
const EXPLICIT_CHEAPER: f64 = 3.0;
/// Implicit steps in a row with `h·ρ` below [`EXPLICIT_CHEAPER`] that switch to the explicit
/// pair.
const TO_EXPLICIT: u64 = 20;
/// `h·ρ` above which an explicit step is bounded by stability (Hairer & Wanner II, §IV.2).
const EXPLICIT_BOUND: f64 = 2.0;
/// Probes in a row finding the explicit step bound that switch to the implicit member.
const TO_IMPLICIT: u64 = 2;
/// Ratio of implicit to explicit step above which the implicit member costs less.
const IMPLICIT_WORTH: f64 = 2.0;
/// Accepted explicit steps between two stiffness probes.
const PROBE_EVERY: u64 = 10;
/// Growth of the expected implicit step per probe that finds the explicit step bound.
const MEMORY_GROWTH: f64 = 1.03;
/// Failed tries in a row after which the growth is not halved further (1/64 of it).
const MAX_BACKOFF: u64 = 6;
/// Power iterations before and while measuring the growth rate.
const WARM_UP: usize = 10;
const MEASURE: usize = 10;

impl AutoState {
    /// The state at the start: the implicit member (safe for a stiff start).
    pub(super) fn start() -> Self {
        AutoState {
            implicit: true,
            // The start is not a try.
            paid: true,
            ..AutoState::default()
        }
    }
}

/// Spectral radius of the row-major `n × n` matrix `j` by power iteration (geometric mean
/// of the growth over [`MEASURE`] iterations after [`WARM_UP`], which also averages a
/// dominant complex pair), with `a`, `b` of length `n` as scratch; 0 for a nilpotent or
/// non-finite result.
pub(crate) fn spectral_radius(j: &[f64], n: usize, a: &mut [f64], b: &mut [f64]) -> f64 {
    for (i, x) in a.iter_mut().enumerate() {
        // A fixed start with every component present (deterministic).
        *x = 1.0 + ((i * 7) % 13) as f64 / 13.0;
    }
    let mut log_growth = 0.0;
    let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
    let n0 = norm(a);
    a.iter_mut().for_each(|x| *x /= n0);
    for it in 0..WARM_UP + MEASURE {
        for (r, out) in b.iter_mut().enumerate() {
            *out = j[r * n..(r + 1) * n]
                .iter()
                .zip(&*a)
                .map(|(x, y)| x * y)
                .sum();
        }
        let nb = norm(b);
        if !(nb.is_finite() && nb > 0.0) {
            return 0.0;
        }
        if it >= WARM_UP {
            log_growth += nb.ln();
        }
        for (x, y) in a.iter_mut().zip(&*b) {
            *x = y / nb;
        }
    }
    (log_growth / MEASURE as f64).exp()
}

impl<S: OdeSystem> Integrator<S> {
    /// Auto, after a new Jacobian: its spectral radius.
    pub(super) fn measure_stiffness(&mut self) {
        if let Some(auto) = self.auto.as_mut() {
            let lin = &mut self.linear;
            auto.stiffness = spectral_radius(
                &lin.jacobian,
                self.dim,
                &mut lin.scratch,
                &mut lin.perturbed,
            );
        }
    }

    /// Auto, explicit step of size `h` just accepted (`y_new` the new state, the FSAL stage
    /// its derivative, `y_stage` the step's error vector), every [`PROBE_EVERY`] steps: the
    /// stiffness in the direction of the error, `‖f(y₁ + δ·ê) − f(y₁)‖ / δ` with `ê` the unit
    /// error vector (at the explicit pair's stability bound the error is the growing stiff
    /// component), one extra evaluation into the slot the explicit pair leaves free. Returns
    /// whether the system was evaluated, and the estimate.
    pub(super) fn probe_stiffness(&mut self, h: f64) -> (bool, Option<f64>) {
        let (Some(_), Scheme::Explicit(tab)) = (self.auto, self.scheme) else {
            return (false, None);
        };
        if self.stats.accepted % PROBE_EVERY != 0 {
            return (false, None);
        }
        (true, self.probe(tab, h))
    }

    fn probe(&mut self, tab: &Tableau, h: f64) -> Option<f64> {
        let (d, free) = (self.dim, tab.stages());
        let norm = |v: &[f64]| v.iter().map(|x| x * x).sum::<f64>().sqrt();
        let (ne, ny) = (norm(&self.y_stage), norm(&self.y_new));
        if !(ne > 0.0 && ne.is_finite()) {
            return None;
        }
        let delta = f64::EPSILON.sqrt() * (1.0 + ny);
        for (p, y) in self.y_stage.iter_mut().zip(&self.y_new) {
            *p = y + delta * *p / ne;
        }
        let t1 = self.t_step + h;
        self.eval(t1, free, Source::Stage).ok()?;
        let fsal = self.fsal_slot;
        let (lo, hi) = self.k.split_at(free * d);
        let diff: f64 = hi[..d]
            .iter()
            .zip(&lo[fsal * d..(fsal + 1) * d])
            .map(|(a, b)| (a - b) * (a - b))
            .sum();
        let rho = diff.sqrt() / delta;
        rho.is_finite().then_some(rho)
    }

    /// Auto, after an accepted step of size `h` (`explicit`: the explicit member's stiffness
    /// probe of that step, if one was made): counts the evidence and switches the member for
    /// the next step.
    pub(super) fn choose_member(&mut self, h: f64, explicit: Option<f64>) {
        let Some(auto) = self.auto.as_mut() else {
            return;
        };
        if auto.implicit {
            let cheaper = auto.stiffness > 0.0 && h * auto.stiffness < EXPLICIT_CHEAPER;
            auto.votes = if cheaper { auto.votes + 1 } else { 0 };
            auto.paid |= h * auto.stiffness >= IMPLICIT_WORTH * EXPLICIT_CHEAPER;
            if auto.votes >= TO_EXPLICIT {
                *auto = AutoState {
                    implicit: false,
                    votes: 0,
                    implicit_step: h,
                    paid: false,
                    failed_tries: if auto.paid { 0 } else { auto.failed_tries + 1 },
                    ..*auto
                };
                self.apply_member();
            }
        } else {
            let Some(rho) = explicit else {
                return;
            };
            let bound = h * rho > EXPLICIT_BOUND;
            if bound {
                auto.stiffness = rho;
                let halvings = auto.failed_tries.min(MAX_BACKOFF) as i32;
                auto.implicit_step *= MEMORY_GROWTH.powf(0.5_f64.powi(halvings));
            }
            let worth = auto.implicit_step == 0.0 || auto.implicit_step > IMPLICIT_WORTH * h;
            auto.votes = if bound && worth { auto.votes + 1 } else { 0 };
            if auto.votes >= TO_IMPLICIT {
                auto.implicit = true;
                auto.votes = 0;
                // The Jacobian kept from the last implicit spell is of an earlier state.
                self.linear.invalidate();
                self.apply_member();
            }
        }
    }

    /// The member the [`AutoState`] names (after a switch or a restore).
    pub(super) fn apply_member(&mut self) {
        if let Some(auto) = self.auto {
            if auto.implicit {
                self.scheme = Scheme::Rosenbrock(ROS34PW2.transformed());
                self.fsal_slot = 1;
            } else {
                let tab = Method::auto_explicit();
                self.scheme = Scheme::Explicit(tab);
                self.fsal_slot = tab.stages() - 1;
            }
        }
    }
}
