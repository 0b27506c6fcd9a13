//! FlexiLoco fed by TrackIrregularity's rail windows is FlexiLoco with the same irregularity
//! inside: the windows carry the samples the rails are made of, so the wheels see the same
//! rails whatever the master's exchange delay (here a Jacobi exchange: the track model gets
//! the distance of the previous communication point) — unlike rails sampled under the
//! wheels at the communication points.

#[path = "common/collect.rs"]
mod collect;

use collect::instance;
use flexiloco::fmi2::instance::Instance;
use flexiloco::fmi2::logger::Status;
use flexiloco::fmi2::variables::{Base, Variable};
use flexiloco::models::{flexiloco as loco, rail_window, track_irregularity as track};

/// The value reference of `name` in `vars`.
fn vr(vars: &[Variable], name: &str) -> u32 {
    vars.iter().find(|v| v.name == name).unwrap().vr
}

const FORCES: [&str; 4] = [
    "wheel[1,1].Y",
    "wheel[1,2].Q",
    "wheel[3,1].Y",
    "wheel[4,2].Y",
];

/// Steps of 10 ms for 1.5 s; per step the forces of [`FORCES`].
fn run(mut inst: Instance, mut exchange: impl FnMut(&mut Instance, f64)) -> Vec<[f64; 4]> {
    let vars = (loco::TYPE.variables)();
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let out: Vec<u32> = FORCES.iter().map(|n| vr(&vars, n)).collect();
    let mut rows = Vec::new();
    for k in 0..150 {
        let t = 0.01 * f64::from(k);
        exchange(&mut inst, t);
        assert_eq!(inst.do_step(t, 0.01), Status::Ok, "step at {t}");
        let mut f = [0.0; 4];
        assert_eq!(inst.get_real(&out, &mut f), Status::Ok);
        rows.push(f);
    }
    rows
}

/// FlexiLoco at 120 km/h with `setup` applied before initialization.
fn flexiloco(setup: impl FnOnce(&mut Instance, &[Variable])) -> Instance {
    let vars = (loco::TYPE.variables)();
    let (mut inst, _) = instance(loco::TYPE.guid(), false);
    assert_eq!(inst.set_real(&[vr(&vars, "v")], &[120.0 / 3.6]), Status::Ok);
    setup(&mut inst, &vars);
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    inst
}

/// Largest |a − b| over all steps and forces, relative to the largest |b − mean| (the
/// forces' variation).
fn deviation(a: &[[f64; 4]], b: &[[f64; 4]]) -> f64 {
    let mut worst = 0.0_f64;
    for q in 0..4 {
        let mean = b.iter().map(|r| r[q]).sum::<f64>() / b.len() as f64;
        let spread = b.iter().map(|r| (r[q] - mean).abs()).fold(0.0, f64::max);
        let err = a
            .iter()
            .zip(b)
            .map(|(x, y)| (x[q] - y[q]).abs())
            .fold(0.0, f64::max);
        worst = worst.max(err / spread);
    }
    worst
}

#[test]
fn windows_under_a_jacobi_exchange_give_the_forces_of_the_irregularity_inside() {
    let reference = run(
        flexiloco(|inst, vars| {
            let at = vr(vars, "irregularity.source");
            assert_eq!(inst.set_integer(&[at], &[2]), Status::Ok);
        }),
        |_, _| {},
    );
    let tvars = (track::TYPE.variables)();
    let (mut ti, _) = instance(track::TYPE.guid(), false);
    let s_in = vr(&tvars, "s");
    let lvars = (loco::TYPE.variables)();
    let start = lvars
        .iter()
        .find(|v| v.name == "track.startDistance")
        .unwrap();
    let Some(flexiloco::fmi2::variables::Start::Real(s0)) = start.start else {
        panic!()
    };
    assert_eq!(ti.set_real(&[s_in], &[s0]), Status::Ok);
    assert_eq!(ti.enter_initialization_mode(), Status::Ok);
    assert_eq!(ti.exit_initialization_mode(), Status::Ok);
    let first = vr(&tvars, "railWindow[1].s0");
    let window_out: Vec<u32> = (first..first + rail_window::VALUES as u32).collect();
    let window_in: Vec<u32> = {
        let f = vr(&lvars, "railWindow[1].s0");
        (f..f + rail_window::VALUES as u32).collect()
    };
    assert!(lvars.iter().filter(|v| v.kind.base() == Base::Real).count() > window_in.len());
    let s_out = vr(&lvars, "s");
    let mut s_prev = s0;
    let mut windows = vec![0.0; rail_window::VALUES];
    let coupled = run(
        flexiloco(|inst, vars| {
            assert_eq!(
                inst.set_boolean(&[vr(vars, "rails.window")], &[true]),
                Status::Ok
            );
        }),
        |inst, _| {
            // Jacobi: the track model's outputs for the distance of the previous point.
            assert_eq!(ti.set_real(&[s_in], &[s_prev]), Status::Ok);
            assert_eq!(ti.get_real(&window_out, &mut windows), Status::Ok);
            assert_eq!(inst.set_real(&window_in, &windows), Status::Ok);
            let mut s = [0.0];
            assert_eq!(inst.get_real(&[s_out], &mut s), Status::Ok);
            s_prev = s[0];
        },
    );
    let d = deviation(&coupled, &reference);
    println!(
        "windows, Jacobi, 10 ms: largest deviation {:.2e} of the variation",
        d
    );
    assert!(d < 1e-6, "{d}");
    // The forces do vary: the irregularity is there.
    let flat = run(flexiloco(|_, _| {}), |_, _| {});
    assert!(deviation(&flat, &reference) > 0.1);
}
