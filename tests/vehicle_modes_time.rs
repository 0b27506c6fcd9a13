//! The full model's Jacobian-based hunting mode against a time-domain run of the same
//! equations from the mode's shape, one speed below and one above the linear critical speed.
//!
//! # Why the amplitude matters
//! The equivalent conicity of S1002 on 60E1 1:40 rises steeply towards small amplitudes
//! (about 0.16 at 3 mm, 0.31 at 1 mm), so the hunting mode's damping depends on the
//! amplitude at which the wheelsets are linearised. The run starts from the mode with its
//! largest wheelset lateral amplitude near the linearisation amplitude of 1 mm (where the
//! linear critical speed is near 338 km/h) and is measured only while it stays within
//! 0.7–1.4 times that.
//!
//! # What agrees and what does not
//! Only the growth rate's sign is asserted. Its size does not agree within 20 %: at
//! 380 km/h the linear σ is 2.17 /s, the run's 0.85 /s; at 270 km/h −4.66 /s against
//! −0.80 /s (frequencies 10.58 against 10.43 Hz, 9.19 against 10.04 Hz). In the run the
//! wheelsets move unequally (the largest near 1 mm, the others 0.6–0.9 of it) while the
//! linearisation puts all four at 1 mm, which accounts for part of the difference (the
//! conicity is higher at the smaller amplitudes); the rest is open. The test
//! prints both growth rates.

use flexiloco::solver::{Integrator, Method, SolverOptions};
use flexiloco::vehicle::layout::{self, WHEELSETS};
use flexiloco::vehicle::modes::*;
use flexiloco::vehicle::{Model, VehicleConfig};

/// Amplitude of the linearisation and of the measured motion \[m\].
const AMPLITUDE: f64 = 1e-3;

/// The hunting mode at `v` \[m/s\]: the least-damped oscillatory mode at 380 km/h, at other
/// speeds the mode of the most similar shape ([`shape::mac`]).
fn hunting(an: &ModalAnalysis, v: f64) -> Mode {
    let above = an.spectrum(380.0 / 3.6).unwrap();
    let unstable = above
        .modes
        .iter()
        .filter(|m| m.frequency() > 0.3)
        .min_by(|a, b| a.damping_ratio().total_cmp(&b.damping_ratio()))
        .unwrap();
    let similarity = |m: &Mode| shape::mac(&m.weighted, &unstable.weighted);
    an.spectrum(v)
        .unwrap()
        .modes
        .into_iter()
        .max_by(|a, b| similarity(a).total_cmp(&similarity(b)))
        .unwrap()
}

/// Growth rate \[1/s\] and frequency \[Hz\] of `mode` in a run of the non-linear model at `v`
/// \[m/s\] from the real part of its shape with the largest wheelset lateral displacement
/// `start` \[m\], the wheelsets' height, roll and spin rate settled
/// ([`ModalAnalysis::settle`]). The motion is measured by its modal coordinate
/// `q = wᵀ·y` (`w` the left eigenvector, without the settled states, scaled so that `|q|`
/// is the largest wheelset amplitude): `ln |q|` and `arg q` fitted by straight lines from
/// half a period (the other modes' start transient) over two periods, in which `|q|` must
/// stay within 0.7–1.4 × [`AMPLITUDE`].
fn measured(an: &ModalAnalysis, v: f64, mode: &Mode, start: f64) -> (f64, f64) {
    let left = eigen::eigenvector(&an.jacobian(v).unwrap().transpose(), mode.eigenvalue);
    let largest = (0..WHEELSETS)
        .map(|i| mode.shape[layout::wheelset(i) + 1])
        .max_by(|a, b| a.norm().total_cmp(&b.norm()))
        .unwrap();
    let phase = largest.conj() / largest.norm() * (start / largest.norm());
    let mut y0: Vec<f64> = mode.shape.iter().map(|s| (s * phase).re).collect();
    an.settle(v, &mut y0).unwrap();
    let settled: Vec<usize> = (0..WHEELSETS)
        .flat_map(|i| wheelset_cycle(i, AMPLITUDE).followers)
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
    let model = Model::new(&on_straight(&VehicleConfig::default(), v)).unwrap();
    let mut ig = Integrator::new(model, 0.0, &y0, opts).unwrap();
    let period = 1.0 / mode.frequency();
    let (from, samples) = (0.5 * period, 40);
    let dt = 2.0 * period / samples as f64;
    let (mut ts, mut logs, mut args): (Vec<f64>, Vec<f64>, Vec<f64>) = Default::default();
    for k in 0..=samples {
        let t = from + k as f64 * dt;
        ig.advance_to(t).unwrap();
        let z = q(ig.y()) / q0 * start;
        assert!(
            (0.7..1.4).contains(&(z.norm() / AMPLITUDE)),
            "|q| = {} mm at {t} s",
            z.norm() * 1e3
        );
        let mut arg = z.arg();
        if let Some(&last) = args.last() {
            arg += (2.0 * std::f64::consts::PI)
                * ((last - arg) / (2.0 * std::f64::consts::PI)).round();
        }
        ts.push(t);
        logs.push(z.norm().ln());
        args.push(arg);
    }
    (
        slope(&ts, &logs),
        slope(&ts, &args).abs() / (2.0 * std::f64::consts::PI),
    )
}

/// Least-squares slope of `y` over `x`.
fn slope(x: &[f64], y: &[f64]) -> f64 {
    let n = x.len() as f64;
    let (mx, my) = (x.iter().sum::<f64>() / n, y.iter().sum::<f64>() / n);
    let cov: f64 = x.iter().zip(y).map(|(a, b)| (a - mx) * (b - my)).sum();
    cov / x.iter().map(|a| (a - mx).powi(2)).sum::<f64>()
}

#[test]
fn hunting_grows_above_and_decays_below_the_linear_critical_speed() {
    let an = ModalAnalysis::new(&VehicleConfig::default(), AMPLITUDE).unwrap();
    // Growing from below the amplitude, decaying from above it.
    for (kmh, start) in [(380.0, 0.85e-3), (270.0, 1.2e-3)] {
        let v = kmh / 3.6;
        let mode = hunting(&an, v);
        let (sigma, f) = measured(&an, v, &mode, start);
        let l = mode.eigenvalue;
        println!(
            "{kmh} km/h {}: linear σ {:.3} /s at {:.3} Hz, time domain σ {sigma:.3} /s at {f:.3} Hz",
            mode.label,
            l.re,
            frequency(l)
        );
        assert!(
            sigma.signum() == l.re.signum(),
            "{kmh} km/h: {sigma} vs {}",
            l.re
        );
    }
}
