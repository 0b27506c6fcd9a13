//! The coupling models per evaluation: the synthetic track irregularity under the eight
//! wheels (1024 harmonics, the FMU's default; the distance advancing 0.333 m per call, 120
//! km/h at 10 ms, so that the samples are made as they are needed), a measured file, and the
//! traction drive (torques and one adhesion-control step).

use std::hint::black_box;

use criterion::{criterion_group, criterion_main, Criterion};
use flexiloco::track::irregularity::{SyntheticParams, TrackIrregularity};
use flexiloco::traction::{Drive, DriveParams};

const AXLES: [f64; 4] = [5.6, 3.1, -3.1, -5.6];

fn irregularity(c: &mut Criterion) {
    let mut syn = TrackIrregularity::synthetic(&SyntheticParams::default(), AXLES).unwrap();
    let mut s = 100.0;
    c.bench_function("irregularity/synthetic_1024_harmonics_8_wheels", |b| {
        b.iter(|| {
            s += 0.333;
            black_box(syn.under_wheels(black_box(s)).unwrap())
        })
    });
    let dir = std::env::temp_dir().join("flexiloco-bench-irregularity.csv");
    let mut text = String::from("s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m\n");
    for k in 0..=40_000 {
        let x = 0.25 * f64::from(k);
        let r = syn.under_wheels(x).unwrap()[0];
        text += &format!("{x},{},{},{},{}\n", r.dy[0], r.dz[0], r.dy[1], r.dz[1]);
    }
    std::fs::write(&dir, text).unwrap();
    let mut file = TrackIrregularity::measured(&dir, AXLES).unwrap();
    let mut s = 100.0;
    c.bench_function("irregularity/measured_40001_points_8_wheels", |b| {
        b.iter(|| {
            s = if s > 9000.0 { 100.0 } else { s + 0.333 };
            black_box(file.under_wheels(black_box(s)).unwrap())
        })
    });
    let _ = std::fs::remove_file(&dir);
}

fn traction(c: &mut Criterion) {
    let mut d = Drive::new(DriveParams::default()).unwrap();
    let v = 30.0;
    let omega = [48.0, 49.0, 50.0, 48.5];
    c.bench_function("traction/torques_and_adhesion_step", |b| {
        b.iter(|| {
            d.advance(v, black_box(&omega), 1e-3).unwrap();
            black_box(d.torques(1.0, v, &omega).unwrap())
        })
    });
}

criterion_group!(benches, irregularity, traction);
criterion_main!(benches);
