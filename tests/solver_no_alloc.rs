//! The integrator's stepping loop (and the track queries inside the right-hand side) allocate
//! nothing: counted by a global allocator, per thread.

mod common;

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use common::chain::Chain;
use counting_alloc::{allocations, Counting};
use flexiloco::solver::{Integrator, Method, SolverOptions};

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn advance_to_allocates_nothing() {
    for (method, interpolate) in [
        (Method::DormandPrince54, false),
        (Method::BogackiShampine32, false),
        (Method::Ros34Pw2, false),
        (Method::Ros34Pw2, true),
    ] {
        let o = SolverOptions {
            method,
            interpolate,
            ..SolverOptions::default()
        };
        let mut ig = Integrator::new(Chain::new(), 0.0, &Chain::initial_state(), o).unwrap();
        let before = allocations();
        // Through the curve's entry transition, including the starting-step choice, many
        // rejected and accepted steps and the FSAL refresh after system_mut (Rosenbrock-W:
        // Jacobians, factorisations and solves; with interpolation the steps past targets
        // and the return to the reported point on system_mut).
        let mut steps = 0;
        for k in 1..=20 {
            let st = ig.advance_to(0.1 * f64::from(k)).unwrap();
            steps += st.accepted + st.rejected;
            if k == 10 {
                ig.system_mut();
            }
        }
        let counted = allocations() - before;
        assert!(steps > 200, "{method:?}: only {steps} steps");
        assert_eq!(
            counted, 0,
            "{method:?}: {counted} allocations in {steps} steps"
        );
        assert!(
            ig.save().y.len() == 58 && allocations() > before,
            "the counter counts"
        );
    }
}
