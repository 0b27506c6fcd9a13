//! Whole-vehicle speed on the study's 300 m curve at 80 km/h:
//! `cargo bench --bench vehicle`.
//!
//! * `vehicle/advance 1 s in the arc/<method>` — simulated seconds per wall second =
//!   1 / median, for the explicit Bogacki–Shampine 3(2) at the former default tolerances
//!   (rtol 1e-4, atol 1e-6) and at the new ones (1e-3, 1e-5), and the Rosenbrock-W ROS34PW2
//!   (the default) in the same run; the steps, right-hand-side evaluations, Jacobians and
//!   factorisations of that second are printed once per method.
//! * `vehicle/lu factor` and `vehicle/lu solve` — one dense factorisation of the 120 × 120
//!   iteration matrix `I − h·γ·J` (the vehicle's finite-difference Jacobian in the arc) and
//!   one solve with it; `vehicle/W factor (reduced)` and `W solve (reduced)` — the same
//!   through the Schur complement on the 62 velocity and internal states, as the integrator
//!   does it. The Rosenbrock second's cost split: stage evaluations × `rhs`, Jacobians × 66 ×
//!   `rhs` (the coloured Jacobian), factorisations × `W factor`, 4 × steps × `W solve`.
//! * `vehicle/rhs` — one evaluation of the equations of motion in the arc;
//!   `vehicle/rhs on straight track` — at 120 km/h on straight track.
//! * `instantiation/Locomotive::new` — building the locomotive (what the FMU's
//!   instantiation and initialisation cost), beside its parts: the wheel–rail pair
//!   (`WheelRailSetup::build`), the contact table as built now (storage only, the nodes are
//!   searched on first use) and with every node searched (the former eager build), the
//!   bogie secondary suspension.
//! * `vehicle/contact` — the four wheelsets' contact forces from the table (the contact part
//!   of one evaluation); `vehicle/secondary` — the two bogies' spring/pad assemblies (the
//!   suspension part). The integrator's own cost is the second's median minus evaluations ×
//!   the rhs median.

#[path = "common/cases.rs"]
mod cases;
#[path = "../tests/common/jacobian.rs"]
mod jacobian;

use criterion::{criterion_group, criterion_main, Criterion};
use flexiloco::contact::{ContactTable, RailDisplacement, Running, WheelsetPose, WheelsetRates};
use flexiloco::solver::linalg::{IterationMatrix, Lu};
use flexiloco::solver::{Method, OdeSystem};
use flexiloco::suspension::{BogiePose, BogieSecondary};
use flexiloco::track::Track;
use flexiloco::vehicle::layout::{self, DOF, STATES};
use flexiloco::vehicle::{Locomotive, Model};
use jacobian::jacobian;
use std::hint::black_box;
use std::time::Duration;

fn bench(c: &mut Criterion) {
    let arc = cases::arc();
    let (cfg, t_arc) = (arc.cfg.clone(), arc.t);
    let mut group = c.benchmark_group("vehicle");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(6));
    for (name, method, rtol, atol) in [
        (
            "bs32 1e-4 (former default)",
            Method::BogackiShampine32,
            1e-4,
            1e-6,
        ),
        ("bs32 1e-3", Method::BogackiShampine32, 1e-3, 1e-5),
        ("ros34pw2 1e-3", Method::Ros34Pw2, 1e-3, 1e-5),
        ("auto 1e-3 (default)", Method::Auto, 1e-3, 1e-5),
    ] {
        let mut c = cfg.clone();
        c.solver.method = method;
        c.solver.rel_tolerance = rtol;
        c.solver.abs_tolerance = atol;
        let mut loco = Locomotive::new(c).unwrap();
        loco.advance_to(t_arc).unwrap();
        let snap = loco.save();
        let st = loco.advance_to(t_arc + 1.0).unwrap();
        let w = loco.outputs().wheelsets[0].wheels[1];
        println!(
            "{name}: 1 s in the arc at 80 km/h: {} accepted, {} rejected steps, {} rhs evaluations \
             ({} for {} Jacobians), {} factorisations; wheel 12 Y = {:.2} kN, Q = {:.2} kN",
            st.accepted,
            st.rejected,
            st.rhs_evaluations,
            st.jacobian_evaluations * STATES as u64,
            st.jacobian_evaluations,
            st.factorizations,
            w.y * 1e-3,
            w.q * 1e-3
        );
        group.bench_function(format!("advance 1 s in the arc/{name}"), |b| {
            b.iter(|| {
                loco.restore(&snap).unwrap();
                black_box(loco.advance_to(t_arc + 1.0).unwrap())
            })
        });
    }
    // The parts of one evaluation, at the arc state.
    let y = arc.state();
    let mut model = Model::new(&cfg).unwrap();
    let mut dy = vec![0.0; STATES];
    group.bench_function("rhs", |b| {
        b.iter(|| model.rhs(black_box(t_arc), black_box(&y), &mut dy).unwrap())
    });
    let straight = cases::straight();
    let y_straight = straight.state();
    let mut on_straight = Model::new(&straight.cfg).unwrap();
    group.bench_function("rhs on straight track", |b| {
        b.iter(|| {
            on_straight
                .rhs(black_box(straight.t), black_box(&y_straight), &mut dy)
                .unwrap()
        })
    });
    // The linear algebra of the Rosenbrock-W step on the vehicle's own Jacobian.
    let jac = jacobian(&mut model, t_arc, &y);
    let mut lu = Lu::new(STATES);
    let h_gamma = 5e-3 * 0.4358665215;
    group.bench_function("lu factor", |b| {
        b.iter(|| lu.factor_shifted(black_box(&jac), h_gamma).unwrap())
    });
    let (mut x, mut scratch) = (vec![1.0; STATES], vec![0.0; STATES]);
    group.bench_function("lu solve", |b| {
        b.iter(|| lu.solve(black_box(&mut x), &mut scratch))
    });
    // What the integrator does: the Schur complement on the 62 velocity and internal states.
    let mut w = IterationMatrix::new(STATES, DOF);
    group.bench_function("W factor (reduced)", |b| {
        b.iter(|| w.factor(black_box(&jac), h_gamma).unwrap())
    });
    group.bench_function("W solve (reduced)", |b| {
        b.iter(|| w.solve(&jac, black_box(&mut x), &mut scratch))
    });
    let pair = cfg.contact.build().unwrap();
    let table = ContactTable::new(&pair, &cfg.table).unwrap();
    let track = Track::new(cfg.track).unwrap();
    let kappa = track.at(track.arc_range().start + 50.0).unwrap().curvature;
    let poses: Vec<(WheelsetPose, WheelsetRates)> = (0..4)
        .map(|i| {
            let o = layout::wheelset(i);
            let pose = WheelsetPose {
                y: y[o + 1],
                z: y[o + 2] - 1.0e-4,
                roll: y[o + 3],
                yaw: y[o + 4],
            };
            let rates = WheelsetRates {
                y_dot: y[DOF + o + 1],
                yaw_rate: y[DOF + o + 4],
                ..WheelsetRates::default()
            };
            (pose, rates)
        })
        .collect();
    let running = Running {
        speed: cfg.speed,
        curvature: kappa,
    };
    group.bench_function("contact", |b| {
        b.iter(|| {
            for (p, r) in &poses {
                black_box(
                    table
                        .forces(p, r, &running, &RailDisplacement::default())
                        .unwrap(),
                );
            }
        })
    });
    let sec = BogieSecondary::new(&cfg.secondary, cfg.characteristic.clone()).unwrap();
    let fz = [73e3; 4];
    let pose = BogiePose {
        x: 0.0,
        y: 0.025,
        yaw: y[layout::frame(0) + 5] - y[layout::BODY + 5],
    };
    group.bench_function("secondary", |b| {
        b.iter(|| {
            for _ in 0..2 {
                black_box(sec.evaluate(black_box(&pose), &fz).unwrap());
            }
        })
    });
    group.finish();
}

/// What `Locomotive::new` (the FMU's instantiation and initialisation) costs, and its parts.
fn instantiation(c: &mut Criterion) {
    let cfg = cases::arc().cfg;
    let mut group = c.benchmark_group("instantiation");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(4));
    group.bench_function("Locomotive::new", |b| {
        b.iter(|| black_box(Locomotive::new(cfg.clone()).unwrap()))
    });
    let pair = cfg.contact.build().unwrap();
    group.bench_function("contact pair build", |b| {
        b.iter(|| black_box(cfg.contact.build().unwrap()))
    });
    group.bench_function("ContactTable::new (lazy nodes)", |b| {
        b.iter(|| black_box(ContactTable::new(&pair, &cfg.table).unwrap()))
    });
    group.bench_function("ContactTable::new + fill (the former eager build)", |b| {
        b.iter(|| {
            let table = ContactTable::new(&pair, &cfg.table).unwrap();
            table.fill();
            black_box(table)
        })
    });
    group.bench_function("BogieSecondary::new", |b| {
        b.iter(|| {
            black_box(BogieSecondary::new(&cfg.secondary, cfg.characteristic.clone()).unwrap())
        })
    });
    group.finish();
}

criterion_group!(benches, bench, instantiation);
criterion_main!(benches);
