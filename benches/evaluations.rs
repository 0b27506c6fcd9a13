//! `cargo bench --bench evaluations -- [arc|straight] [N]`: N evaluations (default 20 000)
//! of the locomotive's equations of motion at one state, the fixed workload whose
//! instructions `cargo xtask profile` counts: `arc` (default) the steady-curving state of
//! `cargo bench --bench vehicle` (the 300 m arc at 80 km/h), `straight` the default vehicle
//! at 120 km/h on straight track. One evaluation before them builds the contact table's
//! nodes the state touches (they are searched on first use), so that N = 0 holds every
//! one-off cost. Prints the sum of one derivative over the evaluations, so that none is
//! optimised away.

#[path = "common/cases.rs"]
mod cases;

use std::hint::black_box;
use std::process::ExitCode;

use flexiloco::solver::OdeSystem;
use flexiloco::vehicle::layout::STATES;
use flexiloco::vehicle::Model;

fn main() -> ExitCode {
    // cargo passes --bench to a bench target without a harness.
    let args: Vec<String> = std::env::args()
        .skip(1)
        .filter(|a| a != "--bench")
        .collect();
    let mut rest = args.as_slice();
    let case = match rest.first().map(String::as_str) {
        Some("straight") => {
            rest = &rest[1..];
            cases::straight()
        }
        Some("arc") => {
            rest = &rest[1..];
            cases::arc()
        }
        _ => cases::arc(),
    };
    let n = match rest {
        [] => 20_000,
        [n] => match n.parse::<u64>() {
            Ok(n) => n,
            Err(_) => {
                eprintln!("evaluations: '{n}' is neither a case (arc, straight) nor a count of evaluations (0, 1, 2, …)");
                return ExitCode::from(2);
            }
        },
        _ => {
            eprintln!("evaluations: expected [arc|straight] [N]; got {args:?}");
            return ExitCode::from(2);
        }
    };
    let (cfg, t, y) = (&case.cfg, case.t, case.state());
    let mut model = Model::new(cfg).expect("the default vehicle builds");
    let mut dy = vec![0.0; STATES];
    model
        .rhs(t, &y, &mut dy)
        .expect("the case's state evaluates");
    let mut sum = 0.0;
    for _ in 0..n {
        model
            .rhs(black_box(t), black_box(&y), &mut dy)
            .expect("the case's state evaluates");
        sum += dy[0];
    }
    println!("{n} evaluations, Σ dy[0] = {sum}");
    ExitCode::SUCCESS
}
