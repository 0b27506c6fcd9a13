//! A communication step through the FMI layer — set the inputs (and, where the model
//! interpolates them, a derivative), fmi2DoStep, get the outputs — allocates nothing, for
//! every model this binary serves (counted by a global allocator).

#[path = "common/counting_alloc.rs"]
mod counting_alloc;

use counting_alloc::{allocations, Counting};
use flexiloco::fmi2::instance::Instance;
use flexiloco::fmi2::logger::Status;
use flexiloco::fmi2::variables::Causality;
use flexiloco::models::MODELS;

#[global_allocator]
static GLOBAL: Counting = Counting;

#[test]
fn set_step_get_allocates_nothing() {
    for ty in MODELS {
        let mut inst = Instance::new(MODELS, ty.guid(), None, None, true)
            .map_err(|(_, e)| e)
            .unwrap();
        assert_eq!(inst.enter_initialization_mode(), Status::Ok);
        assert_eq!(inst.exit_initialization_mode(), Status::Ok);
        let inputs = ty.reals(Causality::Input);
        let outputs = ty.reals(Causality::Output);
        let mut values = vec![0.0; inputs.len()];
        assert_eq!(inst.get_real(&inputs, &mut values), Status::Ok);
        let mut out = vec![0.0; outputs.len()];
        // An input the model extrapolates within a step, if any.
        let moving = inputs.iter().copied().find(|&vr| {
            let name = &(ty.variables)()
                .into_iter()
                .find(|v| v.vr == vr && v.causality == Causality::Input)
                .unwrap()
                .name;
            ty.info.can_interpolate_inputs && ty.info.held(name).is_none()
        });
        let before = allocations();
        let mut t = 0.0;
        for k in 0..200 {
            // Move the first input (a displacement or a force) off its start value.
            values[0] = 1e-4 * f64::from(k % 20);
            assert_eq!(inst.set_real(&inputs, &values), Status::Ok);
            if let Some(vr) = moving {
                let set = inst.set_real_input_derivatives(&[vr], &[1], &[1e-3]);
                assert_eq!(set, Status::Ok);
            }
            assert_eq!(inst.do_step(t, 1e-3), Status::Ok);
            t += 1e-3;
            assert_eq!(inst.get_real(&outputs, &mut out), Status::Ok);
        }
        let name = ty.info.model_identifier;
        assert_eq!(allocations() - before, 0, "{name} allocated while stepping");
    }
}
