//! The FMI layer's own cost per communication step, without an importer: set the inputs,
//! fmi2DoStep, get the outputs, through the Rust API of the glue (`cargo bench --bench fmi2`);
//! and TrackIrregularity's step as a track model in a system.
//! Compare with `cargo xtask bench`, the same round trip through fmpy.

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use flexiloco::fmi2::instance::Instance;
use flexiloco::fmi2::variables::Causality;
use flexiloco::models::{linear_oscillator, secondary_suspension, track_irregularity, MODELS};

/// An instance of the model `guid`, initialized.
fn initialized(guid: &str) -> Instance {
    let mut inst = Instance::new(MODELS, guid, None, None, false)
        .map_err(|(_, e)| e)
        .unwrap();
    inst.enter_initialization_mode();
    inst.exit_initialization_mode();
    inst
}

fn round_trip(c: &mut Criterion, name: &str, guid: &str) {
    let mut inst = initialized(guid);
    let inputs = inst.model_type().reals(Causality::Input);
    let outputs = inst.model_type().reals(Causality::Output);
    let mut values = vec![0.0; inputs.len()];
    inst.get_real(&inputs, &mut values);
    let mut out = vec![0.0; outputs.len()];
    let (mut t, h) = (0.0, 1e-3);
    c.bench_function(name, |b| {
        b.iter(|| {
            values[0] = black_box(values[0]);
            inst.set_real(&inputs, &values);
            inst.do_step(t, h);
            t += h;
            inst.get_real(&outputs, &mut out);
            black_box(&out);
        })
    });
}

/// TrackIrregularity with its distance advancing 0.333 m per step (120 km/h at 10 ms): the
/// rails under the wheels and the four rail windows, 404 outputs.
fn track(c: &mut Criterion) {
    let mut inst = initialized(track_irregularity::TYPE.guid());
    let outputs = inst.model_type().reals(Causality::Output);
    let mut out = vec![0.0; outputs.len()];
    let s = [track_irregularity::description::vr::S];
    let (mut t, mut x) = (0.0, 80.0);
    c.bench_function("TrackIrregularity set+step+get", |b| {
        b.iter(|| {
            x += 0.333;
            inst.set_real(&s, &[x]);
            inst.do_step(t, 0.01);
            t += 0.01;
            inst.get_real(&outputs, &mut out);
            black_box(&out);
        })
    });
}

fn bench(c: &mut Criterion) {
    track(c);
    round_trip(
        c,
        "SecondarySuspension set+step+get",
        secondary_suspension::TYPE.guid(),
    );
    round_trip(
        c,
        "LinearOscillator set+step+get",
        linear_oscillator::TYPE.guid(),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
