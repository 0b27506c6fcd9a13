//! FlexiLoco computes its outputs when they are read, group by group: what the state gives
//! costs no evaluation, the wheel forces one, γ the resistances on top. Reading fewer
//! outputs changes neither the trajectory nor the values read, and FMU states and
//! fmi2Terminate see every output.

use flexiloco::fmi2::instance::Instance;
use flexiloco::fmi2::logger::Status;
use flexiloco::fmi2::variables::{Causality, Variable};
use flexiloco::models::{flexiloco::TYPE, MODELS};

const STEP: f64 = 1e-3;
const STEPS: usize = 400;

fn vr(vars: &[Variable], name: &str) -> u32 {
    vars.iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("no {name}"))
        .vr
}

fn instance() -> Instance {
    let mut inst = Instance::new(MODELS, TYPE.guid(), None, None, false)
        .map_err(|(_, e)| e)
        .unwrap();
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    inst
}

fn evaluations(inst: &mut Instance, vars: &[Variable]) -> i32 {
    let mut n = [0];
    let at = vr(vars, "solver.evaluations");
    assert_eq!(inst.get_integer(&[at], &mut n), Status::Ok);
    n[0]
}

/// Steps `STEPS` times from the default experiment's start, reading `read` after every
/// step; returns what was read and the evaluations counted at the end.
fn run(read: &[u32], vars: &[Variable]) -> (Vec<Vec<f64>>, i32) {
    let mut inst = instance();
    let mut out = vec![0.0; read.len()];
    let mut seen = Vec::new();
    for k in 0..STEPS {
        assert_eq!(inst.do_step(k as f64 * STEP, STEP), Status::Ok);
        assert_eq!(inst.get_real(read, &mut out), Status::Ok);
        seen.push(out.clone());
    }
    (seen, evaluations(&mut inst, vars))
}

#[test]
fn each_group_costs_only_what_it_needs_and_gives_the_same_values() {
    let vars = (TYPE.variables)();
    let state = [vr(&vars, "s"), vr(&vars, "wheelset[1].y")];
    let forces = [vr(&vars, "wheel[1,2].Y"), vr(&vars, "wheel[1,2].Q")];
    let gamma = [vr(&vars, "bogie[1].gamma")];
    let all: Vec<u32> = state.iter().chain(&forces).chain(&gamma).copied().collect();
    let (seen_all, n_all) = run(&all, &vars);
    let (seen_state, n_state) = run(&state, &vars);
    let (seen_forces, n_forces) = run(&forces, &vars);
    println!(
        "evaluations over {STEPS} steps of {STEP} s: state read {n_state}, forces {n_forces}, \
         forces and γ {n_all}"
    );
    // The same trajectory and the same values, whatever is read.
    for k in 0..STEPS {
        assert_eq!(seen_state[k][..], seen_all[k][..2], "state, step {k}");
        assert_eq!(seen_forces[k][..], seen_all[k][2..4], "forces, step {k}");
    }
    // The curve entry's steps run past the 1 ms points: the state there is interpolated and
    // its forces need one evaluation each, its position none.
    assert!(
        n_forces - n_state >= STEPS as i32 / 2,
        "{n_state} {n_forces}"
    );
    // γ adds no evaluation of the equations of motion.
    assert_eq!(n_all, n_forces);
    // Reading a parameter after a step evaluates nothing either.
    let mut inst = instance();
    let before = evaluations(&mut inst, &vars);
    for k in 0..10 {
        assert_eq!(inst.do_step(f64::from(k) * STEP, STEP), Status::Ok);
        let mut p = [0.0];
        assert_eq!(inst.get_real(&[vr(&vars, "v")], &mut p), Status::Ok);
    }
    let stepped = evaluations(&mut inst, &vars) - before;
    let mut again = instance();
    for k in 0..10 {
        assert_eq!(again.do_step(f64::from(k) * STEP, STEP), Status::Ok);
    }
    assert_eq!(stepped, evaluations(&mut again, &vars) - before);
}

#[test]
fn fmu_states_and_terminate_hold_every_output() {
    let outputs = TYPE.reals(Causality::Output);
    // Reference: all outputs read after every step.
    let mut eager = instance();
    let mut lazy = instance();
    let mut want = vec![0.0; outputs.len()];
    let mut got = vec![0.0; outputs.len()];
    for k in 0..50 {
        let t = f64::from(k) * STEP;
        assert_eq!(eager.do_step(t, STEP), Status::Ok);
        assert_eq!(eager.get_real(&outputs, &mut want), Status::Ok);
        assert_eq!(lazy.do_step(t, STEP), Status::Ok);
    }
    // An FMU state taken with nothing read holds the outputs of its time.
    let state = lazy.get_fmu_state(None).unwrap();
    assert_eq!(lazy.do_step(50.0 * STEP, STEP), Status::Ok);
    assert_eq!(lazy.set_fmu_state(state), Status::Ok);
    assert_eq!(lazy.get_real(&outputs, &mut got), Status::Ok);
    assert_eq!(got, want);
    // After fmi2Terminate the outputs of the last step are readable.
    assert_eq!(lazy.do_step(50.0 * STEP, STEP), Status::Ok);
    assert_eq!(eager.do_step(50.0 * STEP, STEP), Status::Ok);
    assert_eq!(eager.get_real(&outputs, &mut want), Status::Ok);
    assert_eq!(lazy.terminate(), Status::Ok);
    assert_eq!(lazy.get_real(&outputs, &mut got), Status::Ok);
    assert_eq!(got, want);
}

#[test]
fn a_step_with_moving_rails_keeps_the_outputs_it_wrote() {
    // With `rails.ramp` the rails move over the step and their rates enter the forces: the
    // step writes its outputs itself, and an FMU state taken afterwards leaves them as read.
    let vars = (TYPE.variables)();
    let outputs = TYPE.reals(Causality::Output);
    let mut inst = Instance::new(MODELS, TYPE.guid(), None, None, false)
        .map_err(|(_, e)| e)
        .unwrap();
    assert_eq!(
        inst.set_boolean(&[vr(&vars, "rails.ramp")], &[true]),
        Status::Ok
    );
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    let rail = vr(&vars, "rail[1,1].dz");
    let (mut before, mut after) = (vec![0.0; outputs.len()], vec![0.0; outputs.len()]);
    for k in 0..20 {
        assert_eq!(inst.set_real(&[rail], &[1e-4 * f64::from(k)]), Status::Ok);
        assert_eq!(inst.do_step(f64::from(k) * STEP, STEP), Status::Ok);
    }
    assert_eq!(inst.get_real(&outputs, &mut before), Status::Ok);
    inst.get_fmu_state(None).unwrap();
    assert_eq!(inst.get_real(&outputs, &mut after), Status::Ok);
    assert_eq!(before, after);
}
