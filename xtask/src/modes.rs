//! `cargo xtask modes [--speeds A:B:STEP | --speeds V1,V2,…] [--amplitude MM]
//! [--set NAME=VALUE]… [--out DIR]`: linear modal analysis of the locomotive on straight
//! track over speed, with and without pads ([`flexiloco::vehicle::modes`]), in this process
//! (no FMU).
//!
//! Speeds in km/h (default 20:350:10), the amplitude of the wheelsets' harmonic
//! linearisation in mm (default 3), `--set` a vehicle parameter (`VehicleParams` names,
//! e.g. `yawDamper.damping=2e5`), `pad.gamma`, `pad.gamma3` or `friction`, for both
//! variants. Writes into DIR (default `target/study`): `modes.csv`
//! (`variant, v_kmh, freq_hz, damping_ratio, label`: the ten least-damped oscillatory
//! modes above 0.3 Hz per speed and variant), `modes_summary.csv`
//! (`variant, critical_kmh, freq_hz, label`), `modes.md` (tables, method, sensitivity,
//! interpretation), `modes_damping_{pads,nopads}.svg` and `modes_root_locus_{pads,nopads}.svg`.
//! A wrong option or value prints the usage and exits with status 2.

mod plots;
mod report;
mod sensitivity;

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use flexiloco::catalogue::Catalogue;
use flexiloco::vehicle::modes::{critical, track, Branch, ModalAnalysis, Spectrum};
use flexiloco::vehicle::VehicleConfig;

use crate::{env, Result};

const USAGE: &str = "usage: cargo xtask modes [--speeds A:B:STEP | --speeds V1,V2,...] \
[--amplitude MM] [--set NAME=VALUE]... [--out DIR]
  --speeds     speeds in km/h, a range A:B:STEP or a list (default 20:350:10)
  --amplitude  amplitude of the wheelsets' harmonic lateral linearisation in mm (default 3)
  --set        a vehicle parameter (e.g. yawDamper.damping=2e5), pad.gamma, pad.gamma3 or
               friction, for both variants (repeatable)
  --out        output folder (default target/study)";

/// Lowest frequency of the modes in the tables \[Hz\].
pub const MIN_HZ: f64 = 0.3;
/// Modes per speed and variant in modes.csv.
const PER_SPEED: usize = 10;
/// The two variants: name in the files, pads on.
pub const VARIANTS: [(&str, bool); 2] = [("pads", true), ("nopads", false)];

/// The command line, checked.
#[derive(Debug, Clone, PartialEq)]
struct Options {
    speeds_kmh: Vec<f64>,
    amplitude: f64,
    sets: Vec<(String, f64)>,
    out: Option<PathBuf>,
}

fn number(option: &str, text: &str) -> std::result::Result<f64, String> {
    text.trim()
        .parse::<f64>()
        .ok()
        .filter(|x| x.is_finite())
        .ok_or(format!("{option}: {text:?} is not a number"))
}

fn speeds(text: &str) -> std::result::Result<Vec<f64>, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let list = if parts.len() == 3 {
        let [a, b, step] = [0, 1, 2].map(|k| number("--speeds", parts[k]));
        let (a, b, step) = (a?, b?, step?);
        if !(step > 0.0 && b >= a) {
            return Err(format!("--speeds {text}: need A <= B and STEP > 0"));
        }
        let n = ((b - a) / step + 1e-9).floor() as usize;
        (0..=n).map(|k| a + k as f64 * step).collect()
    } else if parts.len() == 1 {
        let mut l = text
            .split(',')
            .map(|s| number("--speeds", s))
            .collect::<std::result::Result<Vec<f64>, String>>()?;
        l.sort_by(f64::total_cmp);
        l.dedup();
        l
    } else {
        return Err(format!(
            "--speeds {text}: expected A:B:STEP or a list V1,V2,..."
        ));
    };
    if list.iter().any(|v| *v * (1.0 / 3.6) < 0.5) {
        return Err(format!("--speeds {text}: every speed must be >= 1.8 km/h"));
    }
    Ok(list)
}

fn parse(args: &[String]) -> std::result::Result<Options, String> {
    let mut o = Options {
        speeds_kmh: speeds("20:350:10")?,
        amplitude: 3e-3,
        sets: Vec::new(),
        out: None,
    };
    let mut it = args.iter();
    while let Some(a) = it.next() {
        let mut value = || it.next().ok_or(format!("{a} needs a value"));
        match a.as_str() {
            "--speeds" => o.speeds_kmh = speeds(value()?)?,
            "--amplitude" => {
                let mm = number(a, value()?)?;
                if mm <= 0.0 {
                    return Err(format!("--amplitude {mm}: must be > 0 mm"));
                }
                o.amplitude = mm * 1e-3;
            }
            "--set" => {
                let item = value()?;
                let (name, v) = item
                    .split_once('=')
                    .ok_or(format!("--set {item:?}: expected NAME=VALUE"))?;
                o.sets.push((name.to_string(), number("--set", v)?));
            }
            "--out" => o.out = Some(PathBuf::from(value()?)),
            other => return Err(format!("unknown option {other:?}")),
        }
    }
    Ok(o)
}

/// Applies one `--set` to a configuration; the error names the parameter.
pub fn apply(cfg: &mut VehicleConfig, name: &str, value: f64) -> std::result::Result<(), String> {
    let pad = &mut cfg.secondary.pad;
    match name {
        "pad.gamma" => pad.gamma = value,
        "pad.gamma3" => pad.gamma3 = value,
        "friction" => cfg.contact.friction = value,
        _ => {
            return cfg
                .params
                .set(name, value)
                .map_err(|e| format!("--set: {e}"))
        }
    }
    Ok(())
}

/// The configuration of a variant with the `--set` values.
pub fn variant(pads: bool, sets: &[(String, f64)]) -> std::result::Result<VehicleConfig, String> {
    let mut cfg = VehicleConfig::default();
    cfg.secondary.pad.enabled = pads;
    for (name, value) in sets {
        apply(&mut cfg, name, *value)?;
    }
    Ok(cfg)
}

/// One variant over speed.
pub struct Sweep {
    pub variant: &'static str,
    pub spectra: Vec<Spectrum>,
    pub branches: Vec<Branch>,
}

impl Sweep {
    /// `(critical speed [m/s], frequency [Hz], label)` of the branch that turns unstable at
    /// the lowest speed, among the branches at or above [`MIN_HZ`] there.
    pub fn critical(&self) -> Option<(f64, f64, &str)> {
        critical(&self.branches, MIN_HZ).map(|(v, f, b)| (v, f, b.label.as_str()))
    }

    /// The label of the branch each mode of speed `k` belongs to, in mode order.
    pub fn labels_at(&self, k: usize) -> Vec<&str> {
        let v = self.spectra[k].speed;
        self.spectra[k]
            .modes
            .iter()
            .map(|m| {
                self.branches
                    .iter()
                    .find(|b| {
                        b.points
                            .iter()
                            .any(|(s, p)| *s == v && p.eigenvalue == m.eigenvalue)
                    })
                    .map_or("", |b| b.label.as_str())
            })
            .collect()
    }
}

fn sweep(variant: &'static str, an: &ModalAnalysis, speeds_kmh: &[f64]) -> Result<Sweep> {
    let spectra = speeds_kmh
        .iter()
        .map(|v| {
            an.spectrum(v / 3.6)
                .map_err(|e| format!("{variant}, {v} km/h: {e}"))
        })
        .collect::<Result<Vec<_>>>()?;
    let branches = track(&spectra);
    Ok(Sweep {
        variant,
        spectra,
        branches,
    })
}

pub fn modes(args: &[String]) -> Result<()> {
    let o = match parse(args) {
        Ok(o) => o,
        Err(e) => {
            eprintln!("xtask modes: {e}\n{USAGE}");
            std::process::exit(2);
        }
    };
    let mut analyses = Vec::new();
    for (name, pads) in VARIANTS {
        // A refused value (a parameter's rule, an amplitude beyond the flange) is bad input.
        let built = variant(pads, &o.sets).and_then(|cfg| {
            ModalAnalysis::new(&cfg, o.amplitude).map_err(|e| format!("{name}: {e}"))
        });
        match built {
            Ok(an) => analyses.push((name, an)),
            Err(e) => {
                eprintln!("xtask modes: {e}\n{USAGE}");
                std::process::exit(2);
            }
        }
    }
    let t0 = std::time::Instant::now();
    let sweeps: Vec<Sweep> = std::thread::scope(|s| {
        let jobs: Vec<_> = analyses
            .iter()
            .map(|(name, an)| s.spawn(|| sweep(name, an, &o.speeds_kmh)))
            .collect();
        jobs.into_iter()
            .map(|j| j.join().expect("the sweep does not panic"))
            .collect::<Result<Vec<_>>>()
    })?;
    let swept = t0.elapsed().as_secs_f64();
    let conicity = analyses[0].1.conicity().map_err(|e| e.to_string())?;
    let dir = o
        .out
        .clone()
        .unwrap_or_else(|| env::root().join("target/study"));
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    write(&dir.join("modes.csv"), &modes_csv(&sweeps))?;
    write(&dir.join("modes_summary.csv"), &summary_csv(&sweeps))?;
    for s in &sweeps {
        let c = s.critical();
        println!(
            "{}: linear critical speed {}",
            s.variant,
            c.map_or("none in the range".to_string(), |(v, f, l)| format!(
                "{:.0} km/h ({l}, {f:.2} Hz)",
                v * 3.6
            ))
        );
    }
    let sens = sensitivity::run(&o.sets, o.amplitude)?;
    let md = report::markdown(&report::Inputs {
        sweeps: &sweeps,
        amplitude: o.amplitude,
        conicity,
        sets: &o.sets,
        sensitivity: &sens,
        swept_s: swept,
        dir: &dir,
    });
    write(&dir.join("modes.md"), &md)?;
    for path in plots::draw(&sweeps, &dir)? {
        println!("wrote {}", path.display());
    }
    println!("wrote {}", dir.join("modes.md").display());
    Ok(())
}

fn write(path: &Path, text: &str) -> Result<()> {
    std::fs::write(path, text).map_err(|e| format!("{}: {e}", path.display()))?;
    println!("wrote {}", path.display());
    Ok(())
}

/// modes.csv: per variant and speed the ten least-damped oscillatory modes above 0.3 Hz.
fn modes_csv(sweeps: &[Sweep]) -> String {
    let mut out = String::from("variant,v_kmh,freq_hz,damping_ratio,label\n");
    for s in sweeps {
        for (k, sp) in s.spectra.iter().enumerate() {
            let labels = s.labels_at(k);
            let mut rows: Vec<(f64, f64, &str)> = sp
                .modes
                .iter()
                .zip(labels)
                .filter(|(m, _)| m.frequency() >= MIN_HZ)
                .map(|(m, l)| (m.frequency(), m.damping_ratio(), l))
                .collect();
            rows.sort_by(|a, b| a.1.total_cmp(&b.1));
            for (f, z, l) in rows.into_iter().take(PER_SPEED) {
                let _ = writeln!(out, "{},{:.1},{f:.4},{z:.5},{l}", s.variant, sp.speed * 3.6);
            }
        }
    }
    out
}

/// modes_summary.csv: per variant the lowest speed where a mode turns unstable.
fn summary_csv(sweeps: &[Sweep]) -> String {
    let mut out = String::from("variant,critical_kmh,freq_hz,label\n");
    for s in sweeps {
        match s.critical() {
            Some((v, f, l)) => {
                let _ = writeln!(out, "{},{:.1},{f:.3},{l}", s.variant, v * 3.6);
            }
            None => {
                let _ = writeln!(out, "{},,,", s.variant);
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    #[test]
    fn options_ranges_lists_and_refusals() {
        let o = parse(&[]).unwrap();
        assert_eq!(o.speeds_kmh.len(), 34);
        assert_eq!((o.speeds_kmh[0], o.speeds_kmh[33]), (20.0, 350.0));
        let o = parse(&args(
            "--speeds 200,100,150 --amplitude 2 --set yawDamper.damping=2e5",
        ))
        .unwrap();
        assert_eq!(o.speeds_kmh, vec![100.0, 150.0, 200.0]);
        assert_eq!(o.amplitude, 2e-3);
        assert_eq!(o.sets, vec![("yawDamper.damping".to_string(), 2e5)]);
        for bad in [
            "--speed 100",
            "--speeds 100:50:10",
            "--speeds 1:x:2",
            "--amplitude -1",
            "--amplitude",
            "--set a",
            "--set a=b",
            "--speeds 1",
        ] {
            assert!(parse(&args(bad)).is_err(), "{bad}");
        }
        let mut cfg = VehicleConfig::default();
        assert!(apply(&mut cfg, "nonsense", 1.0).is_err());
        assert!(apply(&mut cfg, "yawDamper.damping", -1.0).is_err());
        apply(&mut cfg, "pad.gamma", 1e4).unwrap();
        assert_eq!(cfg.secondary.pad.gamma, 1e4);
    }
}
