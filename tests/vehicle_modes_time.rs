//! The full model's Jacobian-based hunting mode against a time-domain run of the same
//! equations from the mode's shape, one speed below and one above the linear critical speed.
//!
//! # Two wheel profiles
//! - **A cone** (1:4 tread with a flange, on the default 60E1 1:40 rails): its rolling-radius
//!   difference is linear in the lateral displacement, so the linearisation does not depend
//!   on the amplitude and the eigenvalue must predict the run's growth or decay rate. The
//!   test asserts it within 20 % and the frequency within 2 % (measured: within 1 % and
//!   0.6 %; the harmonic conicity of this pair is 0.328 at every amplitude).
//! - **S1002**: its equivalent conicity rises steeply towards small amplitudes (0.29 at
//!   1.4 mm, 0.36 at 1 mm, 0.47 at 0.7 mm), and the hunting mode's growth rate with it: at
//!   380 km/h +0.23 /s at 1.26 mm, +2.17 at 1 mm. A run whose amplitude moves by 20 %
//!   while it is measured has no single linear growth rate, and the describing function of
//!   one harmonic is only an approximation of such a strongly non-linear contact. The test
//!   asserts the sign at 380 and 320 km/h (either side of the linear critical speed of
//!   about 338 km/h at 1 mm) and prints the linear rates at the smallest and the largest
//!   amplitude the run passes. Measured: at 380 km/h the run's +0.85 /s lies between the
//!   linear +1.97 and +0.23 /s; at 320 km/h the run's −0.59 /s is less damped than the
//!   linear −1.18 … −2.38 /s; the frequencies agree within 2.1 %.

use std::path::PathBuf;

use flexiloco::contact::WheelSource;
use flexiloco::solver::{Integrator, Method, SolverOptions};
use flexiloco::vehicle::layout::{self, WHEELSETS};
use flexiloco::vehicle::modes::*;
use flexiloco::vehicle::{Model, VehicleConfig};

/// The mode of `an` at `v` \[m/s\] whose shape is most like `like` ([`shape::mac`]).
fn similar(an: &ModalAnalysis, v: f64, like: &Mode) -> Mode {
    let similarity = |m: &Mode| shape::mac(&m.weighted, &like.weighted);
    an.spectrum(v)
        .unwrap()
        .modes
        .into_iter()
        .max_by(|a, b| similarity(a).total_cmp(&similarity(b)))
        .unwrap()
}

/// The mode of `an` at `v` \[m/s\] most like `like` and its run from `start` \[m\]
/// ([`measured`]).
fn mode_and_run(
    an: &ModalAnalysis,
    cfg: &VehicleConfig,
    v: f64,
    like: &Mode,
    start: f64,
) -> (Mode, Run) {
    let mode = similar(an, v, like);
    let run = measured(an, cfg, v, &mode, start);
    (mode, run)
}

/// The least-damped oscillatory mode above 0.3 Hz at `v` \[m/s\].
fn least_damped_mode(an: &ModalAnalysis, v: f64) -> Mode {
    an.spectrum(v)
        .unwrap()
        .modes
        .into_iter()
        .filter(|m| m.frequency() > 0.3)
        .min_by(|a, b| a.damping_ratio().total_cmp(&b.damping_ratio()))
        .unwrap()
}

/// What a run measured.
struct Run {
    /// Growth rate of the modal amplitude \[1/s\].
    sigma: f64,
    /// Frequency \[Hz\].
    frequency: f64,
    /// Smallest and largest modal amplitude over the fit \[m\].
    range: [f64; 2],
}

/// Growth rate, frequency and amplitude range ([`Run`]) of `mode` in a run of the non-linear model of
/// `cfg` at `v` \[m/s\] from the real part of its shape with the largest wheelset lateral
/// displacement `start` \[m\], the wheelsets' height, roll and spin rate settled
/// ([`ModalAnalysis::settle`]). The motion is measured by its modal coordinate
/// `q = wᵀ·y` (`w` the left eigenvector, without the settled states, scaled so that `|q|`
/// is the largest wheelset amplitude at the start): `ln |q|` and `arg q` fitted by straight
/// lines from half a period (the other modes' start transient) over two periods, in which
/// `|q|` must stay within [`WINDOW`] × `start`.
fn measured(an: &ModalAnalysis, cfg: &VehicleConfig, v: f64, mode: &Mode, start: f64) -> Run {
    let left = eigen::eigenvector(&an.jacobian(v).unwrap().transpose(), mode.eigenvalue);
    let largest = (0..WHEELSETS)
        .map(|i| mode.shape[layout::wheelset(i) + 1])
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap();
    let phase = largest.conj() / largest.norm() * (start / largest.norm());
    let mut y0: Vec<f64> = mode.shape.iter().map(|s| (s * phase).re).collect();
    an.settle(v, &mut y0).unwrap();
    let settled: Vec<usize> = (0..WHEELSETS)
        .flat_map(|i| wheelset_cycle(i, an.amplitude()).followers)
        .collect();
    let q = |y: &[f64]| -> C64 {
        (0..y.len())
            .filter(|k| !settled.contains(k))
            .map(|k| left[k] * y[k])
            .sum()
    };
    let q0 = q(&y0);
    let opts = SolverOptions {
        method: Method::Ros34Pw2,
        rel_tolerance: 1e-5,
        abs_tolerance: 1e-8,
        ..SolverOptions::default()
    };
    let model = Model::new(&on_straight(cfg, v)).unwrap();
    let mut ig = Integrator::new(model, 0.0, &y0, opts).unwrap();
    let period = 1.0 / mode.frequency();
    let (from, samples) = (0.5 * period, 40);
    let dt = 2.0 * period / samples as f64;
    let (mut ts, mut logs, mut args): (Vec<f64>, Vec<f64>, Vec<f64>) = Default::default();
    let mut range = [f64::INFINITY, 0.0];
    for k in 0..=samples {
        let t = from + k as f64 * dt;
        ig.advance_to(t).unwrap();
        let z = q(ig.y()) / q0 * start;
        range = [range[0].min(z.norm()), range[1].max(z.norm())];
        let mut arg = z.arg();
        if let Some(&last) = args.last() {
            arg += (2.0 * std::f64::consts::PI)
                * ((last - arg) / (2.0 * std::f64::consts::PI)).round();
        }
        ts.push(t);
        logs.push(z.norm().ln());
        args.push(arg);
    }
    Run {
        sigma: slope(&ts, &logs),
        frequency: slope(&ts, &args).abs() / (2.0 * std::f64::consts::PI),
        range,
    }
}

/// Least-squares slope of `y` over `x`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let cov: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    cov / x.iter().map(|a| (a - mx).powi(2)).sum::<f64>()
}

/// A wheel profile file (CSV, mm) with a tread cone of slope `slope` from 30 mm on the
/// flange side of the taping line outwards and a rounded flange (rise `d²/8`, then slope 2,
/// `d` the distance \[mm\] beyond the cone's end), from the flange back at −70 mm to +60 mm.
fn conical_wheel(slope: f64) -> PathBuf {
    let mut text = String::from("y_mm, z_mm\n");
    for k in 0..=260 {
        let y = -70.0 + 0.5 * k as f64;
        let d = (-30.0 - y).max(0.0);
        text += &format!("{y}, {}\n", -slope * y + (d * d / 8.0).min(2.0 * d));
    }
    let path = std::env::temp_dir().join(format!("flexiloco-cone-{}.csv", std::process::id()));
    std::fs::write(&path, text).unwrap();
    path
}

#[test]
fn hunting_on_a_cone_grows_and_decays_at_the_eigenvalues_rate() {
    let profile = conical_wheel(0.25);
    let cfg = VehicleConfig {
        contact: flexiloco::contact::WheelRailSetup {
            wheel: WheelSource::File(profile.clone()),
            ..VehicleConfig::default().contact
        },
        ..VehicleConfig::default()
    };
    let flange = cfg
        .contact
        .build()
        .unwrap()
        .flange_contact_onset(5e-5)
        .unwrap();
    let amplitude = 1e-3;
    let an = ModalAnalysis::new(&cfg, amplitude).unwrap();
    // The cone's conicity is the same at every amplitude.
    let cone = |a: f64| {
        ModalAnalysis::new(&cfg, a)
            .unwrap()
            .conicity()
            .unwrap()
            .0
            .unwrap()
    };
    assert!((cone(0.5e-3) / cone(3e-3) - 1.0).abs() < 1e-3);
    let critical = an
        .critical_speed([200.0 / 3.6, 800.0 / 3.6, 50.0 / 3.6, 0.5 / 3.6], 0.3)
        .unwrap()
        .expect("a linear critical speed below 800 km/h");
    let hunting = least_damped_mode(&an, 1.2 * critical);
    let lambda = cone(amplitude);
    for (factor, start) in [(1.2, 0.75e-3), (0.8, 1.3e-3)] {
        let v = factor * critical;
        let (mode, run) = mode_and_run(&an, &cfg, v, &hunting, start);
        let (l, sigma, f, range) = (mode.eigenvalue, run.sigma, run.frequency, run.range);
        println!(
            "cone (λe {:.3}), critical {:.1} km/h; at {:.1} km/h {}: linear σ {:.3} /s at {:.3} Hz, time domain σ {sigma:.3} /s at {f:.3} Hz",
            lambda,
            critical * 3.6,
            v * 3.6,
            mode.label,
            l.re,
            frequency(l)
        );
        // Well clear of the flange contact.
        assert!(range[1] < 0.5 * flange, "{range:?} against {flange}");
        assert!((sigma / l.re - 1.0).abs() < 0.2, "{sigma} vs {}", l.re);
        assert!(
            (f / frequency(l) - 1.0).abs() < 0.02,
            "{f} vs {}",
            frequency(l)
        );
    }
    std::fs::remove_file(&profile).unwrap();
}

#[test]
fn hunting_on_s1002_grows_above_and_decays_below_the_linear_critical_speed() {
    let cfg = VehicleConfig::default();
    let amplitude = 1e-3;
    let at = |a: f64| ModalAnalysis::new(&cfg, a).unwrap();
    let an = at(amplitude);
    let hunting = least_damped_mode(&an, 380.0 / 3.6);
    // Growing from below the amplitude, decaying from above it.
    for (kmh, start) in [(380.0, 0.85e-3), (320.0, 1.2e-3)] {
        let v = kmh / 3.6;
        let (mode, run) = mode_and_run(&an, &cfg, v, &hunting, start);
        let (l, sigma, f, range) = (mode.eigenvalue, run.sigma, run.frequency, run.range);
        let rates: Vec<f64> = range
            .iter()
            .map(|&a| similar(&at(a), v, &mode).eigenvalue.re)
            .collect();
        println!(
            "S1002 at {kmh} km/h {}: linear σ {:.3} /s at {:.3} Hz ({:.3} at {:.3} mm, {:.3} at {:.3} mm), time domain σ {sigma:.3} /s at {f:.3} Hz",
            mode.label,
            l.re,
            frequency(l),
            rates[0],
            range[0] * 1e3,
            rates[1],
            range[1] * 1e3
        );
        assert!(
            sigma.signum() == l.re.signum(),
            "{kmh} km/h: {sigma} vs {}",
            l.re
        );
        // Measured near the amplitude of the linearisation.
        assert!(
            range[0] > 0.7 * amplitude && range[1] < 1.4 * amplitude,
            "{range:?}"
        );
    }
}
