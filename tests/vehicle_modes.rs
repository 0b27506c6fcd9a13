//! Modal analysis and the reduced systems of the vehicle's own contact code against closed
//! forms: Klingel's kinematic frequency of a free wheelset, the rigid bogie's kinematic
//! wavelength, in the time domain (the non-linear system) and linearised.

use std::f64::consts::PI;

use flexiloco::contact::conicity::pair_conicity;
use flexiloco::solver::{Integrator, Method, SolverOptions};
use flexiloco::vehicle::modes::*;
use flexiloco::vehicle::VehicleConfig;

/// The lowest-frequency oscillatory eigenvalue above 0.01 Hz (the kinematic mode of a
/// reduced system: its other oscillations are the contact's vertical and roll modes at
/// hundreds of Hz; the free spin angles give zero eigenvalues, split by round-off).
fn kinematic(l: &[C64]) -> C64 {
    *l.iter()
        .filter(|l| oscillatory(**l) && frequency(**l) > 0.01)
        .min_by(|a, b| a.im.total_cmp(&b.im))
        .expect("an oscillatory mode")
}

/// Frequency \[Hz\] of the first two periods of the carrier's lateral motion from a lateral
/// displacement `a` \[m\] at rest (zero crossings of `y`), integrated tightly.
fn time_domain_frequency(sys: WheelsetCarrier, a: f64) -> f64 {
    let mut y0 = vec![0.0; flexiloco::solver::OdeSystem::dim(&sys)];
    y0[0] = a;
    let opts = SolverOptions {
        method: Method::Ros34Pw2,
        rel_tolerance: 1e-6,
        abs_tolerance: 1e-9,
        ..SolverOptions::default()
    };
    let mut ig = Integrator::new(sys, 0.0, &y0, opts).unwrap();
    let (mut last, mut crossings) = ((0.0, a), Vec::new());
    let mut t = 0.0;
    while crossings.len() < 5 && t < 30.0 {
        t += 0.002;
        ig.advance_to(t).unwrap();
        let y = ig.y()[0];
        if (y > 0.0) != (last.1 > 0.0) {
            crossings.push(last.0 + (t - last.0) * last.1 / (last.1 - y));
        }
        last = (t, y);
    }
    assert_eq!(crossings.len(), 5, "no oscillation within 30 s");
    2.0 / (crossings[4] - crossings[0])
}

fn conicity(cfg: &VehicleConfig) -> f64 {
    pair_conicity(&cfg.contact.build().unwrap(), DEFAULT_AMPLITUDE).unwrap()
}

#[test]
fn free_wheelset_runs_at_klingels_frequency() {
    let cfg = VehicleConfig::default();
    let lambda = conicity(&cfg);
    let v = 5.0;
    let w = WheelsetCarrier::free_wheelset(&cfg, v).unwrap();
    let (b0, r0) = w.contact_geometry().unwrap();
    // Half the contact distance of S1002 on 60E1 1:40 near 0.75 m; r0 near 0.625 m.
    assert!(
        (b0 - 0.75).abs() < 0.01 && (r0 - 0.625).abs() < 1e-3,
        "{b0} {r0}"
    );
    let f = time_domain_frequency(w, DEFAULT_AMPLITUDE);
    let klingel = v / (2.0 * PI) * (lambda / (r0 * b0)).sqrt();
    println!("free wheelset at 3 mm, {v} m/s: {f:.4} Hz, Klingel {klingel:.4} Hz (λe {lambda:.4})");
    assert!((f / klingel - 1.0).abs() < 0.05, "{f} vs {klingel}");
}

#[test]
fn rigid_bogie_runs_at_its_kinematic_wavelength() {
    let cfg = VehicleConfig::default();
    let lambda = conicity(&cfg);
    let v = 5.0;
    let b = WheelsetCarrier::rigid_bogie(&cfg, v).unwrap();
    let (b0, r0) = b.contact_geometry().unwrap();
    let a = b.half_wheelbase();
    assert_eq!(a, 1.25);
    let wavelength = v / time_domain_frequency(b, DEFAULT_AMPLITUDE);
    let closed = 2.0 * PI * (r0 * b0 / lambda * (1.0 + (a / b0).powi(2))).sqrt();
    println!("rigid bogie at 3 mm, {v} m/s: {wavelength:.2} m, closed form {closed:.2} m");
    assert!(
        (wavelength / closed - 1.0).abs() < 0.10,
        "{wavelength} vs {closed}"
    );
}

#[test]
fn harmonic_conicity_of_the_default_pair_is_close_to_en_15302s() {
    // The default pair: the first harmonic of its rigid Δr at 3 mm is close to EN 15302's
    // Klingel-wavelength conicity (both near 0.18 for S1002 on 60E1 1:40).
    let pair = VehicleConfig::default().contact.build().unwrap();
    let h = harmonic_conicity(&pair, DEFAULT_AMPLITUDE).unwrap();
    let en = pair_conicity(&pair, DEFAULT_AMPLITUDE).unwrap();
    assert!((h / en - 1.0).abs() < 0.05, "{h} vs {en}");
}

/// Klingel's frequency of a free wheelset at `v` \[m/s\] and its linearised kinematic
/// frequency \[Hz\].
fn free_wheelset_linearised(cfg: &VehicleConfig, v: f64) -> (f64, f64) {
    let mut w = WheelsetCarrier::free_wheelset(cfg, v).unwrap();
    let (b0, r0) = w.contact_geometry().unwrap();
    let f = frequency(kinematic(&w.eigenvalues(DEFAULT_AMPLITUDE).unwrap()));
    (v / (2.0 * PI) * (conicity(cfg) / (r0 * b0)).sqrt(), f)
}

#[test]
fn linearised_free_wheelset_runs_at_klingels_frequency() {
    let cfg = VehicleConfig::default();
    for v in [5.0, 10.0] {
        let (klingel, f) = free_wheelset_linearised(&cfg, v);
        println!("free wheelset linearised, {v} m/s: {f:.4} Hz, Klingel {klingel:.4} Hz");
        assert!(
            (f / klingel - 1.0).abs() < 0.05,
            "{v} m/s: {f} vs {klingel}"
        );
    }
}

#[test]
fn linearised_rigid_bogie_runs_at_its_kinematic_wavelength() {
    let cfg = VehicleConfig::default();
    let lambda = conicity(&cfg);
    for v in [5.0, 10.0] {
        let mut b = WheelsetCarrier::rigid_bogie(&cfg, v).unwrap();
        let (b0, r0) = b.contact_geometry().unwrap();
        let a = b.half_wheelbase();
        let wavelength = v / frequency(kinematic(&b.eigenvalues(DEFAULT_AMPLITUDE).unwrap()));
        let closed = 2.0 * PI * (r0 * b0 / lambda * (1.0 + (a / b0).powi(2))).sqrt();
        println!("rigid bogie linearised, {v} m/s: {wavelength:.2} m, closed form {closed:.2} m");
        assert!(
            (wavelength / closed - 1.0).abs() < 0.10,
            "{v} m/s: {wavelength} vs {closed}"
        );
    }
}
