//! modes.md: critical speeds, the least-damped mode per speed, the critical mode's shape,
//! the mechanism (resistance against bogie rotation against the yaw dampers' torque at the
//! hunting frequency), the sensitivity tables and the method.

use std::fmt::Write as _;
use std::path::Path;

use flexiloco::suspension::{BogiePose, BogieSecondary};
use flexiloco::vehicle::modes::{shape, Mode, DEFAULT_AMPLITUDE};
use flexiloco::vehicle::VehicleConfig;

use super::sensitivity::Table;
use super::{variant, Sweep, MIN_HZ};

pub struct Inputs<'a> {
    pub sweeps: &'a [Sweep],
    pub amplitude: f64,
    /// Equivalent conicities (harmonic linearisation, EN 15302 Klingel wavelength).
    pub conicity: (Option<f64>, Option<f64>),
    pub sets: &'a [(String, f64)],
    pub sensitivity: &'a [Table],
    pub swept_s: f64,
    pub dir: &'a Path,
}

fn kmh(v: Option<f64>) -> String {
    v.map_or("none up to 500".into(), |v| format!("{v:.0}"))
}

/// The resistance against bogie rotation of the linearisation \[N·m/rad\]: the yaw moment of
/// the four assemblies at β = ±1e-5 rad (central difference) under the static load.
fn gamma(cfg: &VehicleConfig) -> Option<f64> {
    let s = BogieSecondary::new(&cfg.secondary, cfg.characteristic.clone()).ok()?;
    let fz = [cfg.params.static_loads().secondary_spring; 4];
    let m = |b: f64| {
        s.forces(
            &BogiePose {
                x: 0.0,
                y: 0.0,
                yaw: b,
            },
            &fz,
        )
        .map(|f| f.mz)
    };
    Some(-(m(1e-5).ok()? - m(-1e-5).ok()?) / 2e-5)
}

/// The yaw dampers' moment on one bogie per unit yaw angle at frequency `f` \[Hz\], complex
/// [N·m/rad]: two Maxwell elements `k_s·iωc/(k_s + iωc)` at the lateral offset `d`, 2·d²·K.
fn yaw_damper_moment(cfg: &VehicleConfig, f: f64) -> (f64, f64) {
    let yd = cfg.params.yaw_damper;
    let w = 2.0 * std::f64::consts::PI * f;
    let (k, c) = (yd.series_stiffness, yd.damping);
    // k·iωc/(k + iωc) = k·(ωc)²/(k² + (ωc)²) + i·k²·ωc/(k² + (ωc)²)
    let den = k * k + (w * c) * (w * c);
    let d2 = 2.0 * yd.lateral_offset * yd.lateral_offset;
    (d2 * k * (w * c) * (w * c) / den, d2 * k * k * w * c / den)
}

fn shares(m: &Mode, coords: &[(shape::Coordinate, f64)]) -> String {
    let mut s: Vec<(f64, String)> = m
        .shares
        .iter()
        .zip(coords)
        .map(|(e, (c, _))| {
            let name = if c.kind == "body" {
                "body".to_string()
            } else {
                format!("{}{}", c.kind, c.number)
            };
            (*e, format!("{name} {}", c.motion))
        })
        .collect();
    s.sort_by(|a, b| b.0.total_cmp(&a.0));
    s.iter()
        .take(6)
        .map(|(e, n)| format!("{n} {:.0} %", e * 100.0))
        .collect::<Vec<_>>()
        .join(", ")
}

/// The heading of the section of modes.md that `cargo xtask stability` fills in (its
/// python/flexiloco/stability_report.py replaces the section up to the next heading).
pub const NON_LINEAR_HEADING: &str = "## Non-linear critical speeds";

pub fn markdown(i: &Inputs) -> String {
    let mut o = String::new();
    let w = &mut o;
    let _ = writeln!(
        w,
        "# Linear modal analysis on straight track (`cargo xtask modes`)\n"
    );
    let sets = if i.sets.is_empty() {
        "default vehicle".to_string()
    } else {
        i.sets
            .iter()
            .map(|(n, v)| format!("`{n} = {v}`"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    let _ = writeln!(
        w,
        "Vehicle: {sets}. Wheelsets' lateral motion linearised harmonically at {:.1} mm{}; \
         equivalent conicity of the wheel–rail pair at that amplitude: λe = {} as the \
         linearisation sees it (first harmonic of the rigid Δr), {} from the Klingel \
         wavelength of the rigid Δr (EN 15302 integration, `pair_conicity`). \
         Speeds {:.0}…{:.0} km/h; {} modes per speed and variant; {:.1} s for the sweeps.\n",
        i.amplitude * 1e3,
        if (i.amplitude - DEFAULT_AMPLITUDE).abs() < 1e-12 {
            " (default)"
        } else {
            ""
        },
        i.conicity.0.map_or("none".into(), |c| format!("{c:.3}")),
        i.conicity.1.map_or("none".into(), |c| format!("{c:.3}")),
        i.sweeps[0].spectra.first().map_or(0.0, |s| s.speed * 3.6),
        i.sweeps[0].spectra.last().map_or(0.0, |s| s.speed * 3.6),
        i.sweeps[0].spectra.first().map_or(0, |s| s.modes.len()),
        i.swept_s,
    );
    let _ = writeln!(w, "## Critical speeds\n");
    let _ = writeln!(
        w,
        "| variant | linear critical speed [km/h] | frequency [Hz] | mode |\n|---|---|---|---|"
    );
    for s in i.sweeps {
        match s.critical() {
            Some((v, f, l)) => {
                let _ = writeln!(w, "| {} | {:.0} | {f:.2} | {l} |", s.variant, v * 3.6);
            }
            None => {
                let _ = writeln!(
                    w,
                    "| {} | none below {:.0} | | |",
                    s.variant,
                    s.spectra.last().map_or(0.0, |x| x.speed * 3.6)
                );
            }
        }
    }
    let crit: Vec<Option<f64>> = i
        .sweeps
        .iter()
        .map(|s| s.critical().map(|c| c.0 * 3.6))
        .collect();
    let finding = match (crit[0], crit[1]) {
        (Some(p), Some(n)) if p < n => format!(
            "with pads {:.0} km/h lower than without: the paper's finding (§4: the pads lower the \
             critical speed because they lower the resistance against bogie rotation) holds.",
            n - p
        ),
        (Some(p), Some(n)) => format!(
            "with pads {:.0} km/h against {:.0} km/h without: the paper's finding (pads lower the \
             critical speed) does not show on this vehicle; see the mechanism and the sensitivity \
             below for where it does.",
            p, n
        ),
        (None, None) => "neither variant has a critical speed in the range: every mode stays \
                         damped at this amplitude (the sensitivity below shows where that \
                         changes), so the paper's finding cannot show here."
            .to_string(),
        (p, _) => format!(
            "only the variant {} has a critical speed in the range.",
            if p.is_some() {
                "with pads"
            } else {
                "without pads"
            }
        ),
    };
    let _ = writeln!(w, "\nLinear result: {finding}\n");
    let _ = writeln!(
        w,
        "{NON_LINEAR_HEADING}\n\nNot run for this vehicle: `cargo xtask stability` runs these \
         modal analyses and the non-linear speed descent, and writes the non-linear critical \
         speeds here beside the linear ones.\n"
    );
    let _ = writeln!(w, "## The critical mode\n");
    if crit.iter().all(Option::is_none) {
        let _ = writeln!(w, "None in the range.\n");
    }
    let cfgs: Vec<VehicleConfig> = [true, false]
        .iter()
        .map(|&p| variant(p, i.sets).expect("checked before"))
        .collect();
    let coords = shape::coordinates(&cfgs[0].params);
    for (s, cfg) in i.sweeps.iter().zip(&cfgs) {
        let Some((v, f, label)) = s.critical() else {
            continue;
        };
        let b = s
            .branches
            .iter()
            .find(|b| b.label == label)
            .expect("the critical branch");
        let (_, m) = b
            .points
            .iter()
            .min_by(|x, y| (x.0 - v).abs().total_cmp(&(y.0 - v).abs()))
            .expect("a point");
        let g = gamma(cfg).unwrap_or(f64::NAN);
        let (kr, ki) = yaw_damper_moment(cfg, f);
        let _ = writeln!(
            w,
            "* **{}** at {:.0} km/h, {f:.2} Hz, `{label}`: kinetic energy {}. Resistance against \
             bogie rotation of the springs (small-yaw tangent) γ = {:.0} kN·m/rad; the yaw \
             dampers' moment per bogie at {f:.2} Hz: stiffness part {:.0} kN·m/rad, damping part \
             {:.0} kN·m/rad (|·| = {:.0}), {:.1} times γ.",
            s.variant,
            v * 3.6,
            shares(m, &coords),
            g / 1e3,
            kr / 1e3,
            ki / 1e3,
            kr.hypot(ki) / 1e3,
            kr.hypot(ki) / g,
        );
    }
    let _ = writeln!(w, "\n## Least-damped mode per speed (above {MIN_HZ} Hz)\n");
    let _ = writeln!(w, "| v [km/h] | pads: f [Hz] | ζ | mode | no pads: f [Hz] | ζ | mode |\n|---|---|---|---|---|---|---|");
    for k in 0..i.sweeps[0].spectra.len() {
        let cells: Vec<String> = i
            .sweeps
            .iter()
            .map(|s| {
                let labels = s.labels_at(k);
                s.spectra[k]
                    .modes
                    .iter()
                    .zip(labels)
                    .filter(|(m, _)| m.frequency() >= MIN_HZ)
                    .min_by(|a, b| a.0.damping_ratio().total_cmp(&b.0.damping_ratio()))
                    .map_or("| | |".into(), |(m, l)| {
                        format!("{:.2} | {:.4} | {l}", m.frequency(), m.damping_ratio())
                    })
            })
            .collect();
        let _ = writeln!(
            w,
            "| {:.0} | {} |",
            i.sweeps[0].spectra[k].speed * 3.6,
            cells.join(" | ")
        );
    }
    let _ = writeln!(w, "\n## Sensitivity of the linear critical speed\n");
    let _ = writeln!(
        w,
        "One parameter varied from the vehicle above, both variants; critical speed [km/h] \
         scanned in 30 km/h steps from 20 km/h and bisected to 1 km/h (the lowest speed at \
         which an oscillatory mode above {MIN_HZ} Hz has ζ ≤ 0).\n"
    );
    for t in i.sensitivity {
        let _ = writeln!(
            w,
            "| {} | with pads | without pads | |\n|---|---|---|---|",
            t.head
        );
        for r in &t.rows {
            let cell = |c: &Option<std::result::Result<Option<f64>, String>>| match c {
                None => "(no effect)".to_string(),
                Some(Ok(v)) => kmh(*v),
                Some(Err(e)) => format!("failed: {e}"),
            };
            let mark = if r.value == t.default {
                " (default)"
            } else {
                ""
            };
            let _ = writeln!(
                w,
                "| {}{mark} | {} | {} | {} |",
                r.value,
                cell(&r.critical[0]),
                cell(&r.critical[1]),
                r.note
            );
        }
        let _ = writeln!(w);
    }
    let _ = writeln!(w, "{}", finding_ranges(i.sensitivity));
    let _ = writeln!(w, "{}", METHOD);
    let _ = writeln!(
        w,
        "Files: `modes.csv`, `modes_summary.csv`, `modes_damping_pads.svg`, \
         `modes_damping_nopads.svg`, `modes_root_locus_pads.svg`, `modes_root_locus_nopads.svg` \
         in {}.",
        i.dir.display()
    );
    o
}

/// Where in the sensitivity tables the pads lower the critical speed by at least 5 km/h.
fn finding_ranges(tables: &[Table]) -> String {
    let mut holds = Vec::new();
    for t in tables {
        for r in &t.rows {
            if let [Some(Ok(Some(p))), Some(Ok(n))] = &r.critical {
                if n.is_none_or(|n| *p <= n - 5.0) {
                    let n = n.map_or("none up to 500".into(), |n| format!("{n:.0}"));
                    holds.push(format!(
                        "{} = {} ({:.0} against {n} km/h)",
                        t.head, r.value, p
                    ));
                }
            }
        }
    }
    if holds.is_empty() {
        "**Where the paper's finding holds:** nowhere in these tables do the pads lower the \
         linear critical speed by 5 km/h or more.\n"
            .to_string()
    } else {
        format!(
            "**Where the paper's finding holds** (pads at least 5 km/h lower): {}.\n",
            holds.join("; ")
        )
    }
}

const METHOD: &str = "## Method\n\n\
* The Jacobian is that of the equations of motion the FMU integrates (the library's \
  `Model`), about the equilibrium on straight track at speed v (the zero state): central \
  differences with a step ε^(1/3) times the typical size (1 mm or mrad, 10 mm/s).\n\
* The wheelsets' lateral displacement columns are linearised harmonically (describing \
  function, 32 points on the circle) at the amplitude above: every force the displacement \
  produces, by the same contact code, as its first harmonic — EN 15302's principle of the \
  equivalent conicity, so that the S1002/60E1 kink at the centred position does not decide the \
  result. Along the cycle each wheelset's height and roll settle in their quasi-static \
  balance and its spin rate rolls without net longitudinal creep (the wheel loads stay the \
  static ones); the columns of its other states are their tangents averaged over the cycle.\n\
* Eigenvalues from the real Schur decomposition (nalgebra), eigenvectors by inverse \
  iteration; frequency Im λ/2π, damping ratio −Re λ/|λ|. Label: the coordinate with the \
  largest share of the mode's kinetic energy (bodies of one kind named together when another \
  carries at least half as much, with their phase). Modes are traced from speed to speed by \
  the modal assurance criterion of their mass-weighted velocities (≥ 0.5, best pairs first), \
  and a branch keeps the label of its least-damped point.\n\
* Critical speed: the lowest speed where a branch's damping ratio crosses zero, linear \
  between neighbouring speeds.\n";
