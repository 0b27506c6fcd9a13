//! Property tests of the FMI layer through its Rust API: the FMU-state deserializer fed
//! random and mutated bytes, and the state machine fed random call sequences. Nothing may
//! panic; every answer is fmi2OK or fmi2Error, and every fmi2Error is logged with its reason.

use flexiloco::fmi2::instance::{Instance, Phase};
use flexiloco::fmi2::logger::Status;
use flexiloco::fmi2::state_bytes::{deserialize, serialize};
use flexiloco::models::{linear_oscillator, secondary_suspension};
use proptest::prelude::*;

#[path = "common/collect.rs"]
mod collect;
use collect::Collect;

fn instance(guid: &str) -> (Instance, Collect) {
    collect::instance(guid, false)
}

/// A valid serialized state of LinearOscillator after a few steps.
fn valid_bytes() -> Vec<u8> {
    let (mut inst, _) = instance(linear_oscillator::TYPE.guid());
    assert_eq!(inst.enter_initialization_mode(), Status::Ok);
    assert_eq!(inst.exit_initialization_mode(), Status::Ok);
    assert_eq!(inst.do_step(0.0, 0.01), Status::Ok);
    let h = inst.get_fmu_state(None).unwrap();
    inst.serialize_fmu_state(h).unwrap()
}

#[test]
fn serialized_state_round_trips() {
    let bytes = valid_bytes();
    let guid = linear_oscillator::TYPE.guid();
    let snap = deserialize(guid, &bytes).unwrap();
    assert_eq!(snap.phase, Phase::StepComplete);
    assert_eq!(serialize(guid, &snap), bytes);
    assert!(deserialize(secondary_suspension::TYPE.guid(), &bytes)
        .unwrap_err()
        .contains("model"));
}

proptest! {
    #[test]
    fn random_bytes_are_refused(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
        prop_assert!(deserialize(linear_oscillator::TYPE.guid(), &bytes).is_err());
        let (mut inst, log) = instance(linear_oscillator::TYPE.guid());
        prop_assert_eq!(inst.deserialize_fmu_state(&bytes), Err(Status::Error));
        prop_assert!(log.0.borrow().iter().any(|(_, m)| m.starts_with("fmi2DeSerializeFMUstate")));
    }

    /// FNV-1a detects every single-byte change (each step is a bijection of the hash).
    #[test]
    fn any_changed_byte_is_refused(at in any::<prop::sample::Index>(), flip in 1u8..=255) {
        let mut bytes = valid_bytes();
        let i = at.index(bytes.len());
        bytes[i] ^= flip;
        prop_assert!(deserialize(linear_oscillator::TYPE.guid(), &bytes).is_err());
    }

    #[test]
    fn truncated_or_extended_bytes_are_refused(cut in 1usize..60, extra in proptest::collection::vec(any::<u8>(), 1..20)) {
        let bytes = valid_bytes();
        let guid = linear_oscillator::TYPE.guid();
        prop_assert!(deserialize(guid, &bytes[..bytes.len() - cut.min(bytes.len())]).is_err());
        let mut longer = bytes.clone();
        longer.extend(extra);
        prop_assert!(deserialize(guid, &longer).is_err());
    }
}

#[derive(Clone, Debug)]
enum Call {
    Setup(f64),
    Enter,
    Exit,
    Step(f64, f64),
    /// A well-formed step of 1 ms from the end of the last one.
    StepOn,
    Terminate,
    Reset,
    SetReal(u32, f64),
    GetReal(u32),
    SetInteger(u32, i32),
    GetState,
    SetState(usize),
    FreeState(usize),
    RoundTripState(usize),
    Logging(bool),
}

fn call() -> impl Strategy<Value = Call> {
    let x = prop_oneof![any::<f64>(), -1.0..1.0f64, Just(73e3), Just(0.0)];
    prop_oneof![
        1 => (-1.0..1.0f64).prop_map(Call::Setup),
        3 => Just(Call::Enter),
        3 => Just(Call::Exit),
        6 => Just(Call::StepOn),
        1 => (prop_oneof![Just(0.0), -1.0..1.0f64], prop_oneof![Just(1e-3), -1.0..1.0f64])
            .prop_map(|(t, h)| Call::Step(t, h)),
        1 => Just(Call::Terminate),
        3 => Just(Call::Reset),
        1 => (0u32..60, x.clone()).prop_map(|(v, x)| Call::SetReal(v, x)),
        1 => (0u32..60).prop_map(Call::GetReal),
        1 => (0u32..3, -2i32..4).prop_map(|(v, n)| Call::SetInteger(v, n)),
        1 => Just(Call::GetState),
        1 => (0usize..4).prop_map(Call::SetState),
        1 => (0usize..4).prop_map(Call::FreeState),
        1 => (0usize..4).prop_map(Call::RoundTripState),
        1 => any::<bool>().prop_map(Call::Logging),
    ]
}

fn drive(guid: &str, calls: &[Call]) -> Result<(), TestCaseError> {
    let (mut inst, log) = instance(guid);
    let mut states = Vec::new();
    // Errors are logged unless fmi2SetDebugLogging switched every category off.
    let mut errors_logged = true;
    let pick = |states: &Vec<usize>, i: usize| states.get(i).copied().unwrap_or(0xdead_beef);
    for c in calls {
        let before = log.0.borrow().len();
        let status = match c {
            Call::Setup(t) => inst.setup_experiment(*t),
            Call::Enter => inst.enter_initialization_mode(),
            Call::Exit => inst.exit_initialization_mode(),
            Call::Step(t, h) => inst.do_step(*t, *h),
            Call::StepOn => {
                let t = inst.last_successful_time().unwrap_or(0.0);
                inst.do_step(t, 1e-3)
            }
            Call::Terminate => inst.terminate(),
            Call::Reset => inst.reset(),
            Call::SetReal(v, x) => inst.set_real(&[*v], &[*x]),
            Call::GetReal(v) => inst.get_real(&[*v], &mut [0.0]),
            Call::SetInteger(v, n) => inst.set_integer(&[*v], &[*n]),
            Call::GetState => match inst.get_fmu_state(None) {
                Ok(h) => {
                    states.push(h);
                    Status::Ok
                }
                Err(s) => s,
            },
            Call::SetState(i) => inst.set_fmu_state(pick(&states, *i)),
            Call::FreeState(i) => {
                let s = inst.free_fmu_state(pick(&states, *i));
                if s == Status::Ok {
                    states.remove(*i);
                }
                s
            }
            Call::RoundTripState(i) => match inst.serialize_fmu_state(pick(&states, *i)) {
                Ok(b) => inst.deserialize_fmu_state(&b).map_or_else(
                    |s| s,
                    |h| {
                        states.push(h);
                        Status::Ok
                    },
                ),
                Err(s) => s,
            },
            Call::Logging(on) => {
                errors_logged = *on;
                inst.set_debug_logging(*on, &[])
            }
        };
        prop_assert!(
            matches!(status, Status::Ok | Status::Error),
            "{c:?} gave {status:?}"
        );
        if status == Status::Error {
            prop_assert_eq!(inst.phase(), Phase::Error);
            if !errors_logged {
                continue;
            }
            let logged = log.0.borrow();
            prop_assert!(
                logged[before..]
                    .iter()
                    .any(|(s, m)| *s == Status::Error && m.starts_with("fmi2")),
                "{:?} refused without a message",
                c
            );
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn oscillator_state_machine(calls in proptest::collection::vec(call(), 0..40)) {
        drive(linear_oscillator::TYPE.guid(), &calls)?;
    }

    #[test]
    fn suspension_state_machine(calls in proptest::collection::vec(call(), 0..40)) {
        drive(secondary_suspension::TYPE.guid(), &calls)?;
    }
}
