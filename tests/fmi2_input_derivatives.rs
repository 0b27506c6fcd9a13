//! fmi2SetRealInputDerivatives through the glue's Rust API: the rules of the call (state,
//! value references, order 1 only, continuous Real inputs, held inputs), and the linear
//! extrapolation within a step checked on SecondarySuspension, whose outputs are algebraic
//! in its inputs: after a step of h with derivative u' the outputs are exactly those of the
//! input u + u'·h.

use flexiloco::fmi2::instance::Instance;
use flexiloco::fmi2::logger::Status;
use flexiloco::models::secondary_suspension::description::vr;
use flexiloco::models::{flexiloco as loco, linear_oscillator, secondary_suspension};

#[path = "common/collect.rs"]
mod collect;
use collect::Collect;

fn instance(guid: &str) -> (Instance, Collect) {
    collect::instance(guid, true)
}

fn started(guid: &str) -> (Instance, Collect) {
    let (mut i, log) = instance(guid);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    (i, log)
}

/// Every output of SecondarySuspension.
fn outputs(i: &mut Instance) -> Vec<f64> {
    let vrs: Vec<u32> = (vr::SPRING_OUT..=vr::BOGIE_GAMMA_LINEAR).collect();
    let mut out = vec![0.0; vrs.len()];
    assert_eq!(i.get_real(&vrs, &mut out), Status::Ok);
    out
}

fn yaw(i: &mut Instance) -> f64 {
    let mut y = [0.0];
    assert_eq!(i.get_real(&[vr::BOGIE_YAW], &mut y), Status::Ok);
    y[0]
}

#[test]
fn a_ramp_within_the_step_gives_exactly_the_outputs_of_the_input_at_its_end() {
    let guid = secondary_suspension::TYPE.guid();
    let (mut ramp, _) = started(guid);
    // β from 2 mrad at 0.04 rad/s over h = 0.25 s: 12 mrad at the end; bogie.y at −0.1 m/s.
    assert_eq!(
        ramp.set_real(&[vr::BOGIE_YAW, vr::BOGIE_Y], &[0.002, 0.0]),
        Status::Ok
    );
    let d = ramp.set_real_input_derivatives(&[vr::BOGIE_YAW, vr::BOGIE_Y], &[1, 1], &[0.04, -0.1]);
    assert_eq!(d, Status::Ok);
    assert_eq!(ramp.do_step(0.0, 0.25), Status::Ok);
    let (mut direct, _) = started(guid);
    let end = [0.002 + 0.04 * 0.25, 0.0 + -0.1 * 0.25];
    assert_eq!(
        direct.set_real(&[vr::BOGIE_YAW, vr::BOGIE_Y], &end),
        Status::Ok
    );
    assert_eq!(outputs(&mut ramp), outputs(&mut direct), "bit for bit");
    // The input now is its value at the end of the step; the derivative applied to that
    // step only: the next step holds it.
    assert_eq!(yaw(&mut ramp), end[0]);
    assert_eq!(ramp.do_step(0.25, 0.25), Status::Ok);
    assert_eq!(yaw(&mut ramp), end[0]);
    assert_eq!(outputs(&mut ramp), outputs(&mut direct));
    // Without derivatives the inputs are held: a step changes nothing.
    let before = outputs(&mut direct);
    assert_eq!(direct.do_step(0.0, 0.25), Status::Ok);
    assert_eq!(outputs(&mut direct), before);
}

#[test]
fn set_real_keeps_the_derivative_reset_and_fmu_state_clear_it() {
    let guid = secondary_suspension::TYPE.guid();
    let (mut i, _) = started(guid);
    // Derivative first, then the value: both refer to the start of the step.
    assert_eq!(
        i.set_real_input_derivatives(&[vr::BOGIE_YAW], &[1], &[0.1]),
        Status::Ok
    );
    let state = i.get_fmu_state(None).unwrap();
    assert_eq!(i.set_real(&[vr::BOGIE_YAW], &[0.001]), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    assert!((yaw(&mut i) - 0.011).abs() < 1e-15);
    // A derivative given, then the state set back: it is gone.
    assert_eq!(
        i.set_real_input_derivatives(&[vr::BOGIE_YAW], &[1], &[0.1]),
        Status::Ok
    );
    assert_eq!(i.set_fmu_state(state), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    assert_eq!(yaw(&mut i), 0.0);
    // And after fmi2Reset.
    assert_eq!(
        i.set_real_input_derivatives(&[vr::BOGIE_YAW], &[1], &[0.1]),
        Status::Ok
    );
    assert_eq!(i.reset(), Status::Ok);
    assert_eq!(i.enter_initialization_mode(), Status::Ok);
    assert_eq!(i.exit_initialization_mode(), Status::Ok);
    assert_eq!(i.do_step(0.0, 0.1), Status::Ok);
    assert_eq!(yaw(&mut i), 0.0);
}

#[test]
fn what_is_refused_and_why() {
    let guid = secondary_suspension::TYPE.guid();
    let refused = |vrs: &[u32], orders: &[i32], vals: &[f64], words: &str| {
        let (mut i, log) = started(guid);
        assert_eq!(
            i.set_real_input_derivatives(vrs, orders, vals),
            Status::Error
        );
        let msg = log.last();
        assert!(
            msg.starts_with("fmi2SetRealInputDerivatives: ") && msg.contains(words),
            "{msg}"
        );
    };
    refused(
        &[vr::BOGIE_YAW],
        &[2],
        &[1.0],
        "\"bogie.yaw\" order 2: only first derivatives (order 1)",
    );
    refused(&[vr::BOGIE_YAW], &[0], &[1.0], "order 0");
    refused(&[vr::EP], &[1], &[1.0], "\"Ep\" is not a continuous input");
    refused(
        &[vr::BOGIE_GAMMA],
        &[1],
        &[1.0],
        "\"bogie.gamma\" is not a continuous input",
    );
    refused(
        &[999],
        &[1],
        &[1.0],
        "no Real variable has value reference 999",
    );
    refused(
        &[vr::BOGIE_YAW],
        &[1],
        &[f64::NAN],
        "is not a finite number",
    );
    refused(
        &[vr::BOGIE_YAW, vr::BOGIE_X],
        &[1],
        &[1.0, 1.0],
        "2 value references, 1 orders",
    );
    // A model that does not interpolate.
    let (mut osc, log) = started(linear_oscillator::TYPE.guid());
    assert_eq!(
        osc.set_real_input_derivatives(&[5], &[1], &[1.0]),
        Status::Error
    );
    assert!(
        log.last().contains("canInterpolateInputs = false"),
        "{}",
        log.last()
    );
    // Outside the phases of fmi2SetReal.
    let (mut i, log) = started(guid);
    assert_eq!(i.terminate(), Status::Ok);
    assert_eq!(
        i.set_real_input_derivatives(&[vr::BOGIE_YAW], &[1], &[1.0]),
        Status::Error
    );
    assert!(
        log.last().contains("not allowed in state Terminated"),
        "{}",
        log.last()
    );
    // Allowed before initialization, as fmi2SetReal is.
    let (mut i, _) = instance(guid);
    assert_eq!(
        i.set_real_input_derivatives(&[vr::BOGIE_YAW], &[1], &[1.0]),
        Status::Ok
    );
}

#[test]
fn held_inputs_warn_and_a_bad_extrapolation_is_refused_before_the_step() {
    let (mut i, log) = started(loco::TYPE.guid());
    let rail = loco::description::vr::RAIL_DY;
    let v = loco::description::vr::V;
    // FlexiLoco holds v within a step: its derivative is ignored with a warning naming why.
    assert_eq!(
        i.set_real_input_derivatives(&[v, rail], &[1, 1], &[-100.0, 0.01]),
        Status::Warning
    );
    assert!(
        log.last().contains("\"v\" is held within a step"),
        "{}",
        log.last()
    );
    // An input extrapolated to a non-finite value (or outside [min, max]) at the end of
    // the step: the step is refused before it starts.
    let (mut s, log) = started(secondary_suspension::TYPE.guid());
    assert_eq!(
        s.set_real_input_derivatives(&[vr::SPRING_FZ], &[1], &[1e308]),
        Status::Ok
    );
    assert_eq!(s.do_step(0.0, 10.0), Status::Error);
    assert!(
        log.last().contains("\"spring[1].Fz\" extrapolated"),
        "{}",
        log.last()
    );
}

/// FlexiLoco's wheel forces after 10 ms of rail ramp (both rails of wheelset 1 moving
/// left at `rate` m/s), in `n` communication steps: with derivatives (`ramp`) or with the
/// ramp's values held over each step (a staircase).
fn flexiloco_after_ramp(n: u32, ramp: bool) -> Vec<f64> {
    let d = loco::description::vr::RAIL_DY;
    let (mut i, _) = started(loco::TYPE.guid());
    let rate = 0.1;
    let h = 0.01 / f64::from(n);
    for k in 0..n {
        let t = f64::from(k) * h;
        if ramp {
            assert_eq!(
                i.set_real_input_derivatives(&[d, d + 1], &[1, 1], &[rate; 2]),
                Status::Ok
            );
        } else {
            assert_eq!(i.set_real(&[d, d + 1], &[rate * t; 2]), Status::Ok);
        }
        assert_eq!(i.do_step(t, h), Status::Ok);
    }
    let out = loco::description::vr::WHEEL_OUT;
    let mut f = vec![0.0; 8];
    assert_eq!(
        i.get_real(&(out..out + 8).collect::<Vec<_>>(), &mut f),
        Status::Ok
    );
    f
}

#[test]
fn flexiloco_sees_the_ramp_within_the_step() {
    // One 10 ms step with the derivative and ten 1 ms steps with it drive the model with the
    // same continuous input: they agree to the integrator's tolerance. Held over ten steps
    // (a staircase lagging by half a step) the forces differ far more.
    let one = flexiloco_after_ramp(1, true);
    let ten = flexiloco_after_ramp(10, true);
    let held = flexiloco_after_ramp(10, false);
    let diff = |a: &[f64], b: &[f64]| {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (same, stairs) = (diff(&one, &ten), diff(&one, &held));
    println!("one step against ten: {same} N, against the staircase: {stairs} N");
    assert!(
        stairs > 100.0,
        "the ramp moves the wheel forces by {stairs} N only"
    );
    assert!(
        same < 0.02 * stairs,
        "derivatives: {same} N apart, staircase {stairs} N"
    );
}
