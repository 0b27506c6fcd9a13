//! Failures come back as error values naming the cause and the time.

use super::*;
use crate::solver::*;
use std::convert::Infallible;

#[test]
fn step_size_underflow_is_reported_with_time() {
    // y' = y², y(0) = 1 has the solution 1/(1 − t), which blows up at t = 1.
    let blowup = Scalar(|_, y| y * y);
    let o = SolverOptions {
        min_step: 1e-8,
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(blowup, 0.0, &[1.0], o).unwrap();
    match ig.advance_to(2.0) {
        Err(SolveError::StepSizeUnderflow { t, h }) => {
            // The numerical pole sits within the accumulated error of t = 1.
            assert!((t - 1.0).abs() < 1e-4 && h < 1e-8, "t = {t}, h = {h}");
            assert!(ig.y()[0] > 1e6, "y = {}", ig.y()[0]);
            assert_eq!(ig.t(), t, "stays at the last accepted step");
        }
        other => panic!("expected underflow, got {other:?}"),
    }
}

#[test]
fn non_finite_derivative_and_state_are_reported_with_time() {
    let mut ig = Integrator::new(
        Ramp {
            limit: f64::INFINITY,
            nan_after: 0.5,
        },
        0.0,
        &[0.0],
        SolverOptions::default(),
    )
    .unwrap();
    let e = ig.advance_to(1.0).unwrap_err();
    let SolveError::NonFiniteDerivative { t, index: 0 } = e else {
        panic!("{e:?}")
    };
    assert!(
        (0.5..1.0).contains(&t) && ig.t() < 0.5 && ig.t() <= t,
        "t = {t}, last = {}",
        ig.t()
    );
    assert!(
        e.to_string().starts_with("non-finite derivative at t = "),
        "{e}"
    );
    // A finite derivative that overflows the state: y' = MAX from y = MAX/2, h = 1.
    #[derive(Debug)]
    struct Huge;
    impl OdeSystem for Huge {
        type Failure = Infallible;
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&mut self, _t: f64, _y: &[f64], d: &mut [f64]) -> Result<(), RhsError<Infallible>> {
            d[0] = f64::MAX;
            Ok(())
        }
    }
    let o = SolverOptions {
        fixed_step: Some(1.0),
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(Huge, 0.0, &[f64::MAX / 2.0], o).unwrap();
    assert!(
        matches!(ig.advance_to(3.0), Err(SolveError::NonFiniteState { t, index: 0 }) if t == 1.0)
    );
}

#[test]
fn physical_failure_comes_back_with_cause_and_time() {
    let mut ig = Integrator::new(
        Ramp {
            limit: 0.5,
            nan_after: f64::INFINITY,
        },
        0.0,
        &[0.0],
        SolverOptions::default(),
    )
    .unwrap();
    match ig.advance_to(2.0) {
        Err(SolveError::System { t, failure }) => {
            assert!(failure.starts_with("wheel 12 lifted off"), "{failure}");
            // y = t exactly, so the first state beyond the limit lies beyond t = 0.5.
            assert!(
                t > 0.5 && t <= 2.0 && ig.t() <= 0.5 + 1e-12,
                "t = {t}, last = {}",
                ig.t()
            );
        }
        other => panic!("expected a system failure, got {other:?}"),
    }
}

#[test]
fn step_too_large_is_retried_with_smaller_steps() {
    /// Decay that cannot be evaluated at negative states (e.g. outside a table).
    #[derive(Debug)]
    struct Positive;
    impl OdeSystem for Positive {
        type Failure = &'static str;
        fn dim(&self) -> usize {
            1
        }
        fn rhs(&mut self, _t: f64, y: &[f64], d: &mut [f64]) -> Result<(), RhsError<&'static str>> {
            if y[0] < 0.0 {
                return Err(RhsError::StepTooLarge("negative state"));
            }
            d[0] = -50.0 * y[0];
            Ok(())
        }
    }
    let o = SolverOptions {
        initial_step: Some(1.0),
        ..opts(Method::DormandPrince54, 1e-8)
    };
    let mut ig = Integrator::new(Positive, 0.0, &[1.0], o).unwrap();
    let st = ig.advance_to(0.2).unwrap();
    assert!(st.rejected >= 1);
    assert!(
        (ig.y()[0] - (-10.0_f64).exp()).abs() < 1e-9,
        "{}",
        ig.y()[0]
    );
}

#[test]
fn bad_requests_are_named() {
    let bad = SolverOptions {
        rel_tolerance: 0.0,
        ..SolverOptions::default()
    };
    let e = Integrator::new(Decay(1.0), 0.0, &[1.0], bad).unwrap_err();
    assert!(e.to_string().starts_with("solver.relTolerance = 0"), "{e}");
    let bad = SolverOptions {
        max_step: 0.0,
        ..SolverOptions::default()
    };
    assert!(Integrator::new(Decay(1.0), 0.0, &[1.0], bad)
        .unwrap_err()
        .to_string()
        .contains("solver.maxStep"));
    let bad = SolverOptions {
        fixed_step: Some(f64::NAN),
        ..SolverOptions::default()
    };
    assert!(Integrator::new(Decay(1.0), 0.0, &[1.0], bad).is_err());
    assert!(matches!(
        Integrator::new(Decay(1.0), 0.0, &[1.0, 2.0], SolverOptions::default()),
        Err(SolveError::DimensionMismatch {
            expected: 1,
            got: 2,
            ..
        })
    ));
    assert!(matches!(
        Integrator::new(Decay(1.0), 0.0, &[f64::NAN], SolverOptions::default()),
        Err(SolveError::NonFiniteInput { index: 0 })
    ));
    let mut ig = Integrator::new(Decay(1.0), 1.0, &[1.0], SolverOptions::default()).unwrap();
    assert!(matches!(
        ig.advance_to(0.5),
        Err(SolveError::InvalidTime { .. })
    ));
    assert!(ig.advance_to(f64::NAN).is_err());
    assert_eq!(ig.advance_to(1.0).unwrap(), Stats::default());
    assert!(ig.set_abs_tolerances(&[-1.0]).is_err());
    assert!(
        ig.set_abs_tolerances(&[0.0]).is_err(),
        "zero would divide by zero at y = 0"
    );
    let o = SolverOptions {
        max_steps: 3,
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(Decay(1.0), 0.0, &[1.0], o).unwrap();
    assert!(matches!(
        ig.advance_to(100.0),
        Err(SolveError::TooManySteps { steps: 3, .. })
    ));
}
