//! The Rosenbrock-W method on stiff problems: stability, work against the explicit pair,
//! Jacobian reuse, snapshot/restore.

use super::*;
use crate::solver::*;

/// `y' = λ·(y − cos t) − sin t` with `λ = −1e5`: `y = cos t` from `y(0) = 1` (Hairer &
/// Wanner II, the Prothero–Robinson test).
#[derive(Debug)]
pub(super) struct ProtheroRobinson;

impl OdeSystem for ProtheroRobinson {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        1
    }
    fn rhs(&mut self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = -1e5 * (y[0] - t.cos()) - t.sin();
        Ok(())
    }
}

/// Non-linear with a stiff component: `y₁' = −y₁²`, `y₂' = −1e4·(y₂ − y₁) − y₁²`; from
/// `(1, 1)` both equal `1/(1 + t)`. The Jacobian changes along the solution.
#[derive(Debug)]
struct StiffRiccati;

impl OdeSystem for StiffRiccati {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = -y[0] * y[0];
        dydt[1] = -1e4 * (y[1] - y[0]) - y[0] * y[0];
        Ok(())
    }
}

#[test]
fn stiff_linear_problem_needs_far_fewer_steps_than_the_explicit_pair() {
    let run = |m: Method| {
        let mut ig = Integrator::new(ProtheroRobinson, 0.0, &[1.0], opts(m, 1e-6)).unwrap();
        let st = ig.advance_to(1.0).unwrap();
        (st, (ig.y()[0] - 1.0_f64.cos()).abs())
    };
    let (ros, ros_err) = run(Method::Ros34Pw2);
    let (bs, bs_err) = run(Method::BogackiShampine32);
    // Bogacki–Shampine is bounded by h·|λ| ≤ 2.51: about 1e5/2.51 = 39 800 steps.
    assert!(bs.accepted > 35_000, "{bs:?}");
    assert!(ros.accepted * 100 < bs.accepted, "{ros:?} vs {bs:?}");
    assert!(ros_err < 1e-5 && bs_err < 1e-5, "{ros_err:e} {bs_err:e}");
    // One Jacobian per 50 steps at most, plus those after rejections.
    assert!(ros.jacobian_evaluations <= 1 + ros.accepted / 50 + ros.rejected);
}

#[test]
fn l_stable_for_very_stiff_decay_at_large_fixed_steps() {
    // y' = −1e6·y with h = 0.1 (h·|λ| = 1e5): an explicit method explodes, the L-stable
    // method damps every step (R(−∞) = 0 with the exact Jacobian).
    let o = SolverOptions {
        method: Method::Ros34Pw2,
        fixed_step: Some(0.1),
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(Decay(1e6), 0.0, &[1.0], o).unwrap();
    let mut last = 1.0;
    for k in 1..=10 {
        ig.advance_to(0.1 * f64::from(k)).unwrap();
        let now = ig.y()[0].abs();
        assert!(now < 1e-3 * last, "step {k}: {now:e} after {last:e}");
        last = now;
    }
}

#[test]
fn embedded_estimate_controls_the_error_of_a_stiff_nonlinear_problem() {
    for rtol in [1e-4, 1e-6, 1e-8] {
        let mut ig =
            Integrator::new(StiffRiccati, 0.0, &[1.0, 1.0], opts(Method::Ros34Pw2, rtol)).unwrap();
        ig.advance_to(10.0).unwrap();
        let exact = 1.0 / 11.0;
        for y in ig.y() {
            // Global error of a few times the tolerance (10 time units, error accumulates).
            assert!(
                (y - exact).abs() < 10.0 * rtol * exact.max(1e-3),
                "rtol {rtol}: {y}"
            );
        }
    }
}

#[test]
fn jacobian_reuse_does_not_change_the_converged_answer() {
    let run = |age: u64| {
        let o = SolverOptions {
            jacobian_max_age: age,
            ..opts(Method::Ros34Pw2, 1e-8)
        };
        let mut ig = Integrator::new(StiffRiccati, 0.0, &[1.0, 1.0], o).unwrap();
        let st = ig.advance_to(10.0).unwrap();
        (ig.y()[1], st)
    };
    let (fresh, fresh_st) = run(1);
    let (reused, reused_st) = run(1000);
    let exact = 1.0 / 11.0;
    assert!((fresh - exact).abs() < 1e-8 && (reused - exact).abs() < 1e-8);
    assert!((fresh - reused).abs() < 1e-8, "{fresh} vs {reused}");
    assert_eq!(
        fresh_st.jacobian_evaluations,
        fresh_st.accepted + fresh_st.rejected
    );
    assert!(reused_st.jacobian_evaluations * 10 < fresh_st.jacobian_evaluations);
}

#[test]
fn snapshot_with_a_jacobian_in_use_restores_bit_identically() {
    let o = opts(Method::Ros34Pw2, 1e-7);
    let mut ig = Integrator::new(StiffRiccati, 0.0, &[1.0, 1.0], o).unwrap();
    ig.advance_to(0.7).unwrap();
    let snap = ig.save();
    assert_eq!(snap.jacobian.len(), 4);
    assert!(
        snap.jacobian_step > 0.0 && snap.jacobian_age > 0,
        "{snap:?}"
    );
    ig.advance_to(3.0).unwrap();
    let (first, first_stats) = (ig.y().to_vec(), ig.stats());
    let mut other = Integrator::new(StiffRiccati, 0.0, &[0.0, 0.0], o).unwrap();
    other.restore(&snap).unwrap();
    other.advance_to(3.0).unwrap();
    let bits = |v: &[f64]| v.iter().map(|x| x.to_bits()).collect::<Vec<_>>();
    assert_eq!(bits(other.y()), bits(&first));
    assert_eq!(other.stats(), first_stats);
    let bad = SolverState {
        jacobian: vec![0.0; 3],
        ..snap
    };
    assert!(matches!(
        other.restore(&bad),
        Err(SolveError::DimensionMismatch { .. })
    ));
}

/// `x'' = −k·x − c·x'` with `k = 1e6 1/s²`, `c = 2e3 1/s` (critically damped, double root
/// −1000 1/s) plus a slow forcing `sin t`, optionally declared as second order.
#[derive(Debug)]
struct StiffMass {
    declared: bool,
}

impl OdeSystem for StiffMass {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        dydt[0] = y[1];
        dydt[1] = -1e6 * y[0] - 2e3 * y[1] + t.sin();
        Ok(())
    }
    fn second_order_positions(&self) -> usize {
        usize::from(self.declared)
    }
}

#[test]
fn second_order_structure_gives_the_dense_answer() {
    let run = |declared: bool, fixed_step: Option<f64>| {
        let o = SolverOptions {
            fixed_step,
            ..opts(Method::Ros34Pw2, 1e-8)
        };
        let mut ig = Integrator::new(StiffMass { declared }, 0.0, &[0.0, 0.0], o).unwrap();
        ig.advance_to(3.0).unwrap();
        ig.y()[0]
    };
    let (dense, reduced) = (run(false, None), run(true, None));
    // Quasi-static response once the transient (e^(−1000 t)) has died, from
    // x = (sin t − c·x' − x'')/k iterated: x ≈ sin t/k − c·cos t/k² + (c²/k³ − 1/k²)·sin t
    // (next terms of order c³/k⁴ = 1e-14).
    let (t, k, c): (f64, f64, f64) = (3.0, 1e6, 2e3);
    let expected =
        t.sin() / k - c * t.cos() / (k * k) + (c * c / (k * k * k) - 1.0 / (k * k)) * t.sin();
    for x in [dense, reduced] {
        assert!((x - expected).abs() < 1e-11, "{x:e} vs {expected:e}");
    }
    // With error control, rounding may flip an accept / reject decision and so the path;
    // on the same steps the two solves agree to rounding.
    let (dense, reduced) = (run(false, Some(1e-3)), run(true, Some(1e-3)));
    assert!((reduced - dense).abs() < 1e-20, "{reduced:e} vs {dense:e}");
}
