//! `Method::Auto`: the spectral-radius estimate against closed forms, the member it ends up
//! with on stiff and non-stiff problems and on one that turns stiff, the work against either
//! member alone, and snapshots taken while the explicit member is in use.

use super::stiff::ProtheroRobinson;
use super::*;
use crate::solver::integrator::spectral_radius;

#[test]
fn spectral_radius_of_known_matrices() {
    let mut a = [0.0; 3];
    let mut b = [0.0; 3];
    // Real eigenvalues −3, 1, 2 (a triangular matrix: the diagonal).
    let j = [-3.0, 1.0, 0.5, 0.0, 1.0, 2.0, 0.0, 0.0, 2.0];
    let r = spectral_radius(&j, 3, &mut a, &mut b);
    assert!((r - 3.0).abs() < 0.05, "{r}");
    // A dominant complex pair −0.3 ± 4i (|λ| = 4.011) beside 1: the power iteration's growth
    // oscillates, its geometric mean does not.
    let j = [-0.3, -4.0, 0.0, 4.0, -0.3, 0.0, 0.0, 0.0, 1.0];
    let r = spectral_radius(&j, 3, &mut a, &mut b);
    assert!((r - 4.011).abs() < 0.08, "{r}");
    // Nilpotent: 0.
    let j = [0.0, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0];
    assert_eq!(spectral_radius(&j, 3, &mut a, &mut b), 0.0);
}

/// Work of one run: evaluations plus solves counted as evaluations (one solve of these tiny
/// systems costs less than one evaluation, so this favours the implicit member).
fn run(
    system: impl OdeSystem,
    y0: &[f64],
    method: Method,
    t_end: f64,
) -> (Stats, Option<AutoState>) {
    let o = SolverOptions {
        method,
        ..opts(method, 1e-6)
    };
    let mut ig = Integrator::new(system, 0.0, y0, o).unwrap();
    let st = ig.advance_to(t_end).unwrap();
    (st, ig.save().auto)
}

#[test]
fn stiff_problem_stays_implicit() {
    let (auto, state) = run(ProtheroRobinson, &[1.0], Method::Auto, 1.0);
    let (ros, _) = run(ProtheroRobinson, &[1.0], Method::Ros34Pw2, 1.0);
    assert!(state.unwrap().implicit, "{state:?}");
    assert_eq!(
        auto.accepted, ros.accepted,
        "the same steps as ROS34PW2 alone"
    );
}

#[test]
fn non_stiff_problem_goes_explicit_and_costs_less() {
    let w = 2.0 * std::f64::consts::PI;
    let (auto, state) = run(Oscillator(w), &[1.0, 0.0], Method::Auto, 10.0);
    let (ros, _) = run(Oscillator(w), &[1.0, 0.0], Method::Ros34Pw2, 10.0);
    let state = state.unwrap();
    assert!(!state.implicit, "{state:?}");
    // Factorisations only in the first 20 (implicit) steps.
    assert!(auto.factorizations <= 12, "{auto:?}");
    // Fewer evaluations than ROS34PW2 alone, and no solves after the switch.
    assert!(
        auto.rhs_evaluations < ros.rhs_evaluations,
        "{auto:?} against {ros:?}"
    );
    assert!(
        auto.accepted > 10 * 20,
        "most steps explicit: {} accepted",
        auto.accepted
    );
    assert!(ros.factorizations > auto.factorizations);
    // |λ| = ω for the oscillator.
    assert!(
        (state.stiffness - w).abs() < 0.05 * w,
        "{}",
        state.stiffness
    );
}

/// `y' = −λ(t)·(y − cos t) − sin t`, `y = cos t` from 1, with `λ` growing from 1 to 1e4
/// around t = 1 (a smooth step): non-stiff first, stiff after.
const TURNS_STIFF: Scalar = Scalar(|t, y| {
    let lambda = 1.0 + 1e4 / (1.0 + (-20.0 * (t - 1.0)).exp());
    -lambda * (y - t.cos()) - t.sin()
});

#[test]
fn problem_turning_stiff_goes_back_to_the_implicit_member() {
    let (auto, state) = run(TURNS_STIFF, &[1.0], Method::Auto, 5.0);
    let (bs, _) = run(TURNS_STIFF, &[1.0], Method::BogackiShampine32, 5.0);
    assert!(state.unwrap().implicit, "{state:?}");
    // The explicit pair alone is bounded by h ≤ 2.5/1e4 over the last 4 s: about 16 000
    // steps.
    assert!(bs.accepted > 12_000, "{bs:?}");
    assert!(auto.accepted * 5 < bs.accepted, "{auto:?} against {bs:?}");
}

/// A snapshot while the explicit member is in use repeats the run bit for bit, the member
/// included.
#[test]
fn snapshot_with_the_explicit_member_repeats_bit_for_bit() {
    let o = SolverOptions {
        method: Method::Auto,
        ..opts(Method::Auto, 1e-6)
    };
    let mut ig = Integrator::new(TURNS_STIFF, 0.0, &[1.0], o).unwrap();
    ig.advance_to(0.7).unwrap();
    let snap = ig.save();
    assert!(!snap.auto.unwrap().implicit, "{:?}", snap.auto);
    let trace = |ig: &mut Integrator<Scalar>| {
        (1..=30)
            .map(|k| {
                ig.advance_to(0.7 + 0.1 * f64::from(k)).unwrap();
                (ig.y()[0].to_bits(), ig.save().auto)
            })
            .collect::<Vec<_>>()
    };
    let first = trace(&mut ig);
    assert!(
        first.last().unwrap().1.unwrap().implicit,
        "switched back within the trace"
    );
    let mut other = Integrator::new(TURNS_STIFF, 0.0, &[1.0], o).unwrap();
    other.restore(&snap).unwrap();
    assert_eq!(trace(&mut other), first);
    // The switching state belongs to the method: refused for another one.
    let mut ros = Integrator::new(TURNS_STIFF, 0.0, &[1.0], opts(Method::Ros34Pw2, 1e-6)).unwrap();
    let e = ros.restore(&snap).unwrap_err().to_string();
    assert!(e.contains("automatic method choice"), "{e}");
}

/// The oscillator, remembering the state of its last evaluation.
#[derive(Debug)]
struct Recording {
    last: Vec<f64>,
}

impl OdeSystem for Recording {
    type Failure = Infallible;
    fn dim(&self) -> usize {
        2
    }
    fn rhs(&mut self, _t: f64, y: &[f64], dydt: &mut [f64]) -> Result<(), RhsError<Infallible>> {
        self.last = y.to_vec();
        dydt[0] = y[1];
        dydt[1] = -40.0 * y[0];
        Ok(())
    }
}

/// With the explicit member's stiffness probes (an evaluation after the new state's), the
/// integrator still says truly whether the system's last evaluation was at the current state.
#[test]
fn last_evaluation_is_reported_truly_with_probes() {
    let o = SolverOptions {
        method: Method::Auto,
        ..opts(Method::Auto, 1e-6)
    };
    let sys = Recording { last: Vec::new() };
    let mut ig = Integrator::new(sys, 0.0, &[1.0, 0.0], o).unwrap();
    let (mut current, mut stale) = (0, 0);
    for k in 1..=400 {
        ig.advance_to(0.01 * f64::from(k)).unwrap();
        if ig.last_evaluation_is_current() {
            assert_eq!(ig.system().last, ig.y(), "at step {k}");
            current += 1;
        } else {
            stale += 1;
        }
    }
    assert!(!ig.save().auto.unwrap().implicit, "the explicit member ran");
    assert!(
        current > 0 && stale > 0,
        "both cases met: {current} current, {stale} stale"
    );
}
