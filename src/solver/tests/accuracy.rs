//! Accuracy against closed-form solutions, order of convergence, tolerance proportionality.

use super::*;
use crate::solver::*;

#[test]
fn exponential_decay_matches_closed_form() {
    for m in METHODS {
        let mut ig = Integrator::new(Decay(2.0), 0.0, &[1.0], opts(m, 1e-10)).unwrap();
        let st = ig.advance_to(3.0).unwrap();
        assert_eq!(ig.t(), 3.0, "lands exactly on the target");
        let exact = (-6.0_f64).exp();
        assert!(
            (ig.y()[0] - exact).abs() < 1e-10 * 10.0,
            "{m:?}: {} vs {exact}",
            ig.y()[0]
        );
        assert!(st.accepted > 0 && st.rhs_evaluations > st.accepted);
    }
}

#[test]
fn harmonic_oscillator_matches_closed_form() {
    let w = 2.0 * std::f64::consts::PI; // period 1 s
    for m in METHODS {
        let mut ig = Integrator::new(Oscillator(w), 0.0, &[1.0, 0.0], opts(m, 1e-10)).unwrap();
        for t in [0.25, 1.0, 2.3, 5.0] {
            ig.advance_to(t).unwrap();
            let (x, v) = (ig.y()[0], ig.y()[1]);
            assert!((x - (w * t).cos()).abs() < 1e-8, "{m:?} t = {t}: x = {x}");
            assert!(
                (v + w * (w * t).sin()).abs() < 1e-7,
                "{m:?} t = {t}: v = {v}"
            );
        }
    }
}

#[test]
fn undamped_oscillator_energy_drift_is_bounded() {
    // Explicit RK pairs are not symplectic: energy drifts, but over 100 periods at
    // rtol 1e-8 the drift stays of the order of the tolerance times the number of periods.
    let w = 2.0 * std::f64::consts::PI;
    let mut ig = Integrator::new(
        Oscillator(w),
        0.0,
        &[1.0, 0.0],
        opts(Method::DormandPrince54, 1e-8),
    )
    .unwrap();
    let energy = |y: &[f64]| 0.5 * y[1] * y[1] + 0.5 * w * w * y[0] * y[0];
    let e0 = energy(ig.y());
    let mut worst: f64 = 0.0;
    for period in 1..=100 {
        ig.advance_to(f64::from(period)).unwrap();
        worst = worst.max((energy(ig.y()) / e0 - 1.0).abs());
    }
    assert!(worst < 1e-5, "relative energy drift {worst}");
    assert!(
        worst > 0.0,
        "an explicit method does not conserve energy exactly"
    );
}

/// Global error at t = 2 of `y' = y cos t` with `n` fixed steps (Rosenbrock-W: a new
/// Jacobian every `age` steps).
fn fixed_step_error(m: Method, n: u32, age: u64) -> f64 {
    let h = 2.0 / f64::from(n);
    let o = SolverOptions {
        method: m,
        fixed_step: Some(h),
        jacobian_max_age: age,
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(EXP_SIN, 0.0, &[1.0], o).unwrap();
    let st = ig.advance_to(2.0).unwrap();
    assert_eq!(st.accepted, u64::from(n));
    (ig.y()[0] - 2.0_f64.sin().exp()).abs()
}

#[test]
fn observed_order_of_convergence() {
    // The Rosenbrock-W method reaches its asymptotic ratio 2³ later (3.11 and 3.37 from 20 to
    // 80 steps, 3.14 and 3.11 from 80 to 320), both with the exact Jacobian at every step
    // (age 1) and with the one of t = 0 throughout (a W-method with a fixed matrix).
    for (m, p, n, age) in [
        (Method::DormandPrince54, 5.0, [20, 40, 80], 1),
        (Method::BogackiShampine32, 3.0, [20, 40, 80], 1),
        (Method::Ros34Pw2, 3.0, [80, 160, 320], 1),
        (Method::Ros34Pw2, 3.0, [80, 160, 320], 1000),
    ] {
        let e: Vec<f64> = n.iter().map(|&n| fixed_step_error(m, n, age)).collect();
        for w in e.windows(2) {
            let order = (w[0] / w[1]).log2();
            assert!(
                (order - p).abs() < 0.3,
                "{m:?}, age {age}: observed order {order}, errors {e:?}"
            );
        }
    }
}

#[test]
fn global_error_scales_with_tolerance() {
    for m in METHODS {
        let err = |tol: f64| {
            let mut ig = Integrator::new(EXP_SIN, 0.0, &[1.0], opts(m, tol)).unwrap();
            ig.advance_to(10.0).unwrap();
            (ig.y()[0] - 10.0_f64.sin().exp()).abs()
        };
        let (e4, e6, e8) = (err(1e-4), err(1e-6), err(1e-8));
        for (loose, tight) in [(e4, e6), (e6, e8)] {
            let ratio = loose / tight;
            assert!(
                (10.0..1000.0).contains(&ratio),
                "{m:?}: errors {e4:e} {e6:e} {e8:e}"
            );
        }
        assert!(e8 < 1e-6, "{m:?}: error {e8:e} at rtol 1e-8");
    }
}

#[test]
fn real_axis_stability_limits_stated_in_the_docs() {
    // y' = λy with fixed steps: |y| decays for h·|λ| below the stability boundary and grows
    // above it. Boundaries: ≈ 3.31 (Dormand–Prince, degree-6 polynomial), ≈ 2.51 (the cubic
    // 1 + z + z²/2 + z³/6 of Bogacki–Shampine).
    for (m, stable, unstable) in [
        (Method::DormandPrince54, 3.25, 3.4),
        (Method::BogackiShampine32, 2.45, 2.6),
    ] {
        let amplitude = |hl: f64| {
            let o = SolverOptions {
                method: m,
                fixed_step: Some(hl / 1000.0),
                ..SolverOptions::default()
            };
            let mut ig = Integrator::new(Decay(1000.0), 0.0, &[1.0], o).unwrap();
            ig.advance_to(hl / 10.0).unwrap(); // 100 steps
            ig.y()[0].abs()
        };
        assert!(amplitude(stable) < 1.0, "{m:?} at h|λ| = {stable}");
        assert!(amplitude(unstable) > 1.0, "{m:?} at h|λ| = {unstable}");
    }
}

#[test]
fn per_state_absolute_tolerance_is_used() {
    // A state of 1e-6 is controlled by atol alone when rtol·|y| ≪ atol: loosening its atol
    // from 1e-13 to 1e-8 must save steps and allow a larger, but still bounded, error.
    let run = |atol: f64| {
        let o = SolverOptions {
            rel_tolerance: 1e-12,
            ..SolverOptions::default()
        };
        let mut ig = Integrator::new(Decay(2.0), 0.0, &[1e-6], o).unwrap();
        ig.set_abs_tolerances(&[atol]).unwrap();
        let st = ig.advance_to(3.0).unwrap();
        (st.accepted, (ig.y()[0] - 1e-6 * (-6.0_f64).exp()).abs())
    };
    let ((tight_steps, tight_err), (loose_steps, loose_err)) = (run(1e-13), run(1e-8));
    assert!(
        loose_steps * 3 < tight_steps,
        "{loose_steps} vs {tight_steps} steps"
    );
    assert!(
        tight_err < 1e-12 && loose_err < 1e-7,
        "{tight_err:e} {loose_err:e}"
    );
}
