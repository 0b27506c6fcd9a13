//! The synthesis against its spectrum (Welch estimate), reproducibility, the rail relations
//! and the measured-file rules.

use std::f64::consts::{PI, TAU};
use std::path::Path;

use super::*;

/// Welch's estimate of the one-sided PSD \[unit²/(rad/m)\] of samples `x` spaced `ds` \[m\]:
/// Hann-windowed segments of `n` samples overlapping by half, periodograms averaged, at the
/// bins `bins` (frequency Ω_m = 2π m / (n ds)).
fn welch(x: &[f64], ds: f64, n: usize, bins: std::ops::Range<usize>) -> Vec<(f64, f64)> {
    let w: Vec<f64> = (0..n)
        .map(|k| 0.5 - 0.5 * (TAU * k as f64 / n as f64).cos())
        .collect();
    let w2: f64 = w.iter().map(|w| w * w).sum();
    let twiddle: Vec<(f64, f64)> = (0..n)
        .map(|q| (TAU * q as f64 / n as f64).sin_cos())
        .collect();
    let starts: Vec<usize> = (0..)
        .map(|j| j * n / 2)
        .take_while(|s| s + n <= x.len())
        .collect();
    bins.map(|m| {
        let mut p = 0.0;
        for &s0 in &starts {
            let seg = &x[s0..s0 + n];
            let mean = seg.iter().sum::<f64>() / n as f64;
            let (mut re, mut im) = (0.0, 0.0);
            for (k, v) in seg.iter().enumerate() {
                let (sin, cos) = twiddle[(m * k) % n];
                let y = w[k] * (v - mean);
                re += y * cos;
                im -= y * sin;
            }
            p += re * re + im * im;
        }
        let omega = TAU * m as f64 / (n as f64 * ds);
        (omega, p / starts.len() as f64 * ds / (PI * w2))
    })
    .collect()
}

/// The four components recovered from the rails of wheelset 1 along `len` samples.
fn from_rails(t: &mut TrackIrregularity, ds: f64, len: usize) -> [Vec<f64>; 4] {
    let mut c: [Vec<f64>; 4] = Default::default();
    for k in 0..len {
        let r = t.under_wheels(k as f64 * ds).unwrap()[0];
        let b = spectrum::HALF_SPACING;
        let got = [
            0.5 * (r.dy[0] + r.dy[1]),
            r.dy[1] - r.dy[0],
            0.5 * (r.dz[0] + r.dz[1]),
            (r.dz[1] - r.dz[0]) / (2.0 * b),
        ];
        for (v, g) in c.iter_mut().zip(got) {
            v.push(g);
        }
    }
    c
}

#[test]
fn welch_psd_of_the_rails_is_the_spectrum_within_3_db_for_two_seeds() {
    let (ds, n, segments) = (0.5, 2048, 24);
    let len = n / 2 * (segments + 1);
    for seed in [7, 2024] {
        let p = SyntheticParams {
            seed,
            ..SyntheticParams::default()
        };
        let spectrum = Spectrum::erri_b176(p.level);
        let mut t = TrackIrregularity::synthetic(&p, [0.0; 4]).unwrap();
        let comps = from_rails(&mut t, ds, len);
        // Bins of the band [2π/150, 2π/3] rad/m, three bins (the Hann main lobe and more)
        // away from its edges.
        let bin = TAU / (n as f64 * ds);
        let first = (TAU / p.max_wavelength / bin).ceil() as usize + 3;
        let last = (TAU / p.min_wavelength / bin).floor() as usize - 3;
        for (x, c) in comps.iter().zip(Component::ALL) {
            let mut worst: f64 = 0.0;
            for (omega, est) in welch(x, ds, n, first..last + 1) {
                let db = 10.0 * (est / spectrum.psd(c, omega)).log10();
                worst = worst.max(db.abs());
                assert!(
                    db.abs() < 3.0,
                    "seed {seed}, {c:?} at Ω = {omega:.4} rad/m: {db:.2} dB"
                );
            }
            println!("seed {seed} {c:?}: worst deviation {worst:.2} dB over bins {first}..={last}");
        }
    }
}

#[test]
fn the_level_variance_is_the_integral_of_the_spectrum() {
    // ∫ A Ω_c² / ((Ω² + r²)(Ω² + c²)) dΩ = A c²/(c² − r²) [atan(Ω/r)/r − atan(Ω/c)/c].
    let p = SyntheticParams {
        level: Level::Low,
        seed: 3,
        ..SyntheticParams::default()
    };
    let (r, c, a) = (spectrum::OMEGA_R, spectrum::OMEGA_C, 4.032e-7);
    let f = |w: f64| a * c * c / (c * c - r * r) * ((w / r).atan() / r - (w / c).atan() / c);
    let want = f(TAU / p.min_wavelength) - f(TAU / p.max_wavelength);
    let syn = Synthetic::new(&p, [0.0; 4]).unwrap();
    let (ds, len) = (1.7, 40_000);
    let z: Vec<f64> = (0..len)
        .map(|k| syn.components(k as f64 * ds)[0][2])
        .collect();
    let mean = z.iter().sum::<f64>() / len as f64;
    let var = z.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / len as f64;
    // 68 km of track against the longest wavelength of 150 m: sampling scatter of a few %.
    assert!(
        (var / want - 1.0).abs() < 0.05,
        "variance {var:e} against {want:e}"
    );
    println!(
        "level σ = {:.3} mm (spectrum {:.3} mm)",
        1e3 * var.sqrt(),
        1e3 * want.sqrt()
    );
}

#[test]
fn the_same_seed_gives_the_same_signal_another_seed_another() {
    let p = SyntheticParams::default();
    let offsets = [5.6, 3.1, -3.1, -5.6];
    let mut a = TrackIrregularity::synthetic(&p, offsets).unwrap();
    let mut b = TrackIrregularity::synthetic(&p, offsets).unwrap();
    let mut c = TrackIrregularity::synthetic(&SyntheticParams { seed: 2, ..p }, offsets).unwrap();
    let mut differ = 0.0_f64;
    for k in 0..500 {
        let s = 0.37 * k as f64;
        let (ra, rb, rc) = (
            a.under_wheels(s).unwrap(),
            b.under_wheels(s).unwrap(),
            c.under_wheels(s).unwrap(),
        );
        assert_eq!(ra, rb, "same seed, s = {s}");
        differ = differ.max((ra[0].dz[0] - rc[0].dz[0]).abs());
    }
    assert!(differ > 1e-4, "another seed differs by {differ} m only");
}

#[test]
fn wheels_see_the_same_track_shifted_by_their_offsets() {
    let offsets = [5.6, 3.1, -3.1, -5.6];
    let mut t = TrackIrregularity::synthetic(&SyntheticParams::default(), offsets).unwrap();
    let mut front = TrackIrregularity::synthetic(&SyntheticParams::default(), [0.0; 4]).unwrap();
    for s in [0.0, 17.3, 812.9] {
        let got = t.under_wheels(s).unwrap();
        for (i, x) in offsets.iter().enumerate() {
            let want = front.under_wheels(s + x).unwrap()[0];
            for j in 0..2 {
                assert!((got[i].dy[j] - want.dy[j]).abs() < 1e-12);
                assert!((got[i].dz[j] - want.dz[j]).abs() < 1e-12);
            }
        }
    }
}

#[test]
fn fade_in_is_zero_before_its_start_full_after_and_half_at_its_middle() {
    let offsets = [5.6, 3.1, -3.1, -5.6];
    let mut full = TrackIrregularity::synthetic(&SyntheticParams::default(), offsets).unwrap();
    let fade = FadeIn::new(100.0, 40.0).unwrap();
    let mut t = TrackIrregularity::synthetic(&SyntheticParams::default(), offsets)
        .unwrap()
        .with_fade_in(fade);
    // Wheelset 1 at track position s + 5.6. The samples' ramp lags the run-in by two grid
    // intervals (0.25 m), so that the cubics are zero up to its start: nothing up to 100 m,
    // half at the sample 120.25 m (cos ramp: ½(1 − cos(π/2)) = ½), the track as it is from
    // the sample 140.25 m on; the others by their offsets.
    for (s, i, w) in [
        (94.4, 0, 0.0),
        (114.65, 0, 0.5),
        (134.65, 0, 1.0),
        (125.85, 3, 0.5),
    ] {
        let (got, want) = (
            t.under_wheels(s).unwrap()[i],
            full.under_wheels(s).unwrap()[i],
        );
        for j in 0..2 {
            assert!(
                (got.dy[j] - w * want.dy[j]).abs() < 1e-15,
                "s = {s}, wheelset {i}"
            );
            assert!(
                (got.dz[j] - w * want.dz[j]).abs() < 1e-15,
                "s = {s}, wheelset {i}"
            );
        }
        assert!(
            want.dy[0].abs() > 1e-5,
            "the comparison needs a non-zero rail at s = {s}"
        );
    }
    // The ramp's slope is continuous: zero at both ends (difference quotients).
    let h = 1e-4;
    for x in [100.0, 140.0] {
        let slope = (fade.weight(x + h) - fade.weight(x - h)) / (2.0 * h);
        assert!(slope.abs() < 1e-3, "slope {slope} at {x} m");
    }
    assert!(FadeIn::new(0.0, 0.0)
        .unwrap_err()
        .to_string()
        .contains("fadeIn.length"));
    assert!(FadeIn::new(f64::NAN, 1.0)
        .unwrap_err()
        .to_string()
        .contains("fadeIn.start"));
}

#[test]
fn zero_scale_is_the_designed_track_exactly() {
    let p = SyntheticParams {
        scale: 0.0,
        ..SyntheticParams::default()
    };
    let mut t = TrackIrregularity::synthetic(&p, [1.0; 4]).unwrap();
    assert_eq!(t.under_wheels(123.4).unwrap(), [RailPoint::default(); 4]);
}

#[test]
fn rails_from_components() {
    // Gauge 2 mm wider, centre line 1 mm left: right rail 0 mm, left rail 2 mm to the left.
    // Cross-level angle 1 mrad: left rail 0.75 mm up, right rail 0.75 mm down.
    let r = RailPoint::from_components([1e-3, 2e-3, 0.0, 1e-3]);
    assert_eq!(r.dy, [0.0, 2e-3]);
    assert!((r.dz[0] + 0.75e-3).abs() < 1e-18 && (r.dz[1] - 0.75e-3).abs() < 1e-18);
}

#[test]
fn bad_parameters_are_named() {
    let bad = |p: SyntheticParams, words: &str| {
        let e = Synthetic::new(&p, [0.0; 4]).unwrap_err().to_string();
        assert!(e.contains(words), "{e}");
    };
    let d = SyntheticParams::default();
    bad(
        SyntheticParams {
            min_wavelength: 0.0,
            ..d
        },
        "band.minWavelength = 0",
    );
    bad(
        SyntheticParams {
            max_wavelength: 2.0,
            ..d
        },
        "band.maxWavelength = 2",
    );
    bad(SyntheticParams { scale: -1.0, ..d }, "scale = -1");
    bad(SyntheticParams { harmonics: 0, ..d }, "harmonics = 0");
    let mut t = TrackIrregularity::synthetic(&d, [0.0; 4]).unwrap();
    assert!(t
        .under_wheels(f64::NAN)
        .unwrap_err()
        .to_string()
        .contains("s = NaN"));
}

const GOOD: &str = "s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m\n\
                    # a comment\n\
                    0.0, 0.001, 0.000, 0.001, 0.002\n\
                    2.0, 0.003, -0.002, 0.001, 0.000\n\
                    \n\
                    4.0, 0.000, 0.000, 0.000, 0.000\n";

#[test]
fn measured_file_interpolates_linearly_and_refuses_outside() {
    let m = Measured::parse(Path::new("m.csv"), GOOD).unwrap();
    assert_eq!(m.range(), (0.0, 4.0));
    // A quarter of the way from s = 0 to s = 2: right dy 0.001 + 0.25 · 0.002 = 0.0015.
    let r = m.at(0.5).unwrap();
    assert!((r.dy[0] - 0.0015).abs() < 1e-15 && (r.dz[0] + 0.0005).abs() < 1e-15);
    assert!((r.dy[1] - 0.001).abs() < 1e-15 && (r.dz[1] - 0.0015).abs() < 1e-15);
    assert_eq!(m.at(4.0).unwrap(), RailPoint::default());
    let e = m.at(4.5).unwrap_err().to_string();
    assert!(
        e.contains("s = 4.5 m is outside m.csv (s from 0 to 4 m)"),
        "{e}"
    );
    assert!(m.at(-0.1).is_err());
}

#[test]
fn measured_file_errors_name_file_and_line() {
    let bad = |text: &str, words: &str| {
        let e = Measured::parse(Path::new("track.csv"), text)
            .unwrap_err()
            .to_string();
        assert!(e.contains(words), "{e}");
    };
    bad("s,dy\n0,0\n", "track.csv, line 1: header \"s,dy\"");
    bad(
        &GOOD.replace(
            "2.0, 0.003, -0.002, 0.001, 0.000",
            "2.0, 0.003, -0.002, 0.001",
        ),
        "track.csv, line 4: 4 fields: expected 5",
    );
    bad(
        &GOOD.replace("-0.002", "NaN"),
        "track.csv, line 4: right_dz_m = \"NaN\": not a finite number",
    );
    bad(&GOOD.replace("-0.002", "x"), "line 4: right_dz_m = \"x\"");
    // Millimetres given for metres: 2 mm written as 2.
    bad(
        &GOOD.replace("-0.002", "-2"),
        "track.csv, line 4: right_dz_m = -2: more than 0.1 m from the designed track",
    );
    bad(&GOOD.replace("0.002\n", "0.5\n"), "line 3: left_dz_m = 0.5");
    assert!(Measured::parse(Path::new("t.csv"), &GOOD.replace("-0.002", "-0.1")).is_ok());
    bad(
        &GOOD.replace("4.0, 0.000", "1.0, 0.000"),
        "track.csv, line 6: s_m = 1 does not increase (previous 2)",
    );
    bad(
        "s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m\n0,0,0,0,0\n",
        "track.csv: has 1 points",
    );
    bad("", "track.csv: is empty");
    let e = Measured::read(Path::new("/nonexistent/t.csv"))
        .unwrap_err()
        .to_string();
    assert!(e.starts_with("/nonexistent/t.csv: cannot be read"), "{e}");
}

/// A window holding `f` at its grid points, origin at grid index `first`.
fn window_of(first: i64, f: impl Fn(f64) -> f64) -> RailWindow {
    let mut w = RailWindow {
        first,
        ..RailWindow::default()
    };
    for (j, s) in w.samples.iter_mut().enumerate() {
        *s = [f((first + j as i64) as f64 * SPACING); 4];
    }
    w
}

#[test]
fn the_cubics_keep_a_sine_as_their_frequency_response_says() {
    // Catmull-Rom at the middle of an interval, for samples of sin(Ωx): the value is
    // (9 cos(Ωh/2) − cos(3Ωh/2))/8 · sin(Ωx) (sum of the four weighted samples). 1 m
    // wavelength: 0.9916, the 0.9 % the spacing's documentation promises.
    for wavelength in [1.0, 3.0] {
        let k = TAU / wavelength;
        let w = window_of(-4, |x| (k * x).sin());
        let gain = (9.0 * (0.5 * k * SPACING).cos() - (1.5 * k * SPACING).cos()) / 8.0;
        for j in 0..12 {
            let x = (j as f64 + 0.5) * SPACING;
            let (r, _) = w.at(x).unwrap();
            assert!(
                (r.dy[0] - gain * (k * x).sin()).abs() < 1e-12,
                "λ {wavelength}, x {x}"
            );
        }
        if wavelength == 1.0 {
            assert!((gain - 0.9916).abs() < 1e-4, "{gain}");
        }
        // At the samples the cubics pass through them; the slope is continuous there.
        let (r, _) = w.at(5.0 * SPACING).unwrap();
        assert_eq!(r.dz[1], (k * 5.0 * SPACING).sin());
        let (_, left) = w.at(5.0 * SPACING - 1e-9).unwrap();
        let (_, right) = w.at(5.0 * SPACING).unwrap();
        assert!((left.dy[0] - right.dy[0]).abs() < 1e-6 * k);
    }
}

#[test]
fn the_slope_is_the_derivative_of_the_rails() {
    let mut t = TrackIrregularity::synthetic(&SyntheticParams::default(), [0.0; 4]).unwrap();
    for s in [100.03, 250.5, 731.2] {
        let (_, slope) = t.under_wheels_with_slopes(s).unwrap()[0];
        let d = 1e-6;
        let (a, b) = (
            t.under_wheels(s - d).unwrap()[0],
            t.under_wheels(s + d).unwrap()[0],
        );
        for j in 0..2 {
            let fd = (b.dy[j] - a.dy[j]) / (2.0 * d);
            assert!(
                (slope.dy[j] - fd).abs() < 1e-7,
                "s {s}: {} vs {fd}",
                slope.dy[j]
            );
            let fd = (b.dz[j] - a.dz[j]) / (2.0 * d);
            assert!(
                (slope.dz[j] - fd).abs() < 1e-7,
                "s {s}: {} vs {fd}",
                slope.dz[j]
            );
        }
    }
}

#[test]
fn sampled_rails_are_the_synthesis_at_the_grid_points_and_close_between() {
    let p = SyntheticParams::default();
    let direct = Synthetic::new(&p, [0.0; 4]).unwrap();
    let mut t = TrackIrregularity::synthetic(&p, [0.0; 4]).unwrap();
    let (mut worst, mut rms) = (0.0_f64, 0.0);
    for n in 0..4000 {
        let s = 200.0 + n as f64 * 0.0371;
        let want = RailPoint::from_components(direct.components(s)[0]);
        let got = t.under_wheels(s).unwrap()[0];
        worst = worst.max((got.dy[0] - want.dy[0]).abs());
        rms += want.dy[0] * want.dy[0];
    }
    let rms = (rms / 4000.0).sqrt();
    // Down to 3 m wavelengths: within 0.1 % of the signal's size (the cubics' 3 m gain).
    assert!(worst < 1e-3 * rms, "worst {worst:e} m, rms {rms:e} m");
    let k = 2000;
    let at_grid = t.under_wheels(k as f64 * SPACING).unwrap()[0];
    let want = RailPoint::from_components(direct.components(k as f64 * SPACING)[0]);
    assert!(
        (at_grid.dy[0] - want.dy[0]).abs() < 1e-15 && (at_grid.dz[1] - want.dz[1]).abs() < 1e-15
    );
}

#[test]
fn a_window_gives_the_rails_of_the_line_it_was_taken_from_to_the_bit() {
    let offsets = [5.6, 3.1, -3.1, -5.6];
    let mut t = TrackIrregularity::synthetic(&SyntheticParams::default(), offsets).unwrap();
    let windows = t.windows(300.0).unwrap();
    let ahead = (WINDOW_POINTS as f64 - 2.0 - 4.0 - 1.0) * SPACING;
    for (i, w) in windows.iter().enumerate() {
        for n in 0..200 {
            // From the wheel's position on to the end of the window's preview.
            let s = 300.0 + ahead * n as f64 / 200.0;
            let line = t.under_wheels_with_slopes(s).unwrap()[i];
            assert_eq!(
                w.at(s + offsets[i]).unwrap(),
                line,
                "wheelset {} at s {s}",
                i + 1
            );
        }
        let e = w.at(300.0 + offsets[i] + 3.0).unwrap_err().to_string();
        assert!(e.contains("outside the rail window"), "{e}");
    }
    // Far ahead and back again: the samples are made anew, the same.
    let back = t.under_wheels(300.0).unwrap();
    t.under_wheels(5_000.0).unwrap();
    assert_eq!(t.under_wheels(300.0).unwrap(), back);
    assert!(RailWindow::at_origin(0.3).is_err());
    assert_eq!(RailWindow::at_origin(-0.375).unwrap().first, -3);
}
