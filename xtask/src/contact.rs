//! `cargo xtask contact`: rigid contact geometry of a wheel/rail pair, or the Manchester
//! contact benchmark A-2.2 ([`Args`] describes it; the case as
//! [`flexiloco::contact::manchester`] defines it).

use std::path::PathBuf;

use flexiloco::catalogue::Choice;
use flexiloco::contact::conicity::pair_conicity;
use flexiloco::contact::manchester::{a22, a22_setup, A22Point};
use flexiloco::contact::{
    ContactPoint, CreepLaw, RailSource, WheelRail, WheelRailSetup, WheelSource,
};

use crate::options::finite;

#[path = "../../tests/common/manchester_a22.rs"]
mod reference;

/// A creep law's name, one of [`CreepLaw::NAMED`].
fn law_name(s: &str) -> Result<String, String> {
    match CreepLaw::named(s) {
        Some(_) => Ok(s.to_string()),
        None => Err(format!(
            "unknown creep law {s:?}; one of: {}",
            CreepLaw::NAMED.map(|c| c.name).join(", ")
        )),
    }
}

/// Rigid wheel–rail contact geometry table, Δr, conicity; or the Manchester benchmark.
///
/// The rigid contact geometry (GENSYS "KPF") of a wheel/rail pair for lateral shifts
/// y = 0 … 10 mm: the flange-contact onset, Δr(3 mm) and the equivalent conicity, written
/// to target/contact/contact_geometry.csv and .svg.
///
/// With --manchester: the Manchester contact benchmark with forces, with one creep law
/// in target/contact/manchester_a22.csv, and every law against CONTACT's reference output in
/// target/contact/manchester_a22.md (also printed).
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Wheel profile file (.prw or CSV; flange back at -70 mm) instead of S1002.
    #[arg(long, value_name = "FILE", conflicts_with = "manchester")]
    pub wheel: Option<PathBuf>,
    /// Rail profile file (.prr or CSV, upright) instead of 60E1.
    #[arg(long, value_name = "FILE", conflicts_with = "manchester")]
    pub rail: Option<PathBuf>,
    /// Track gauge [mm], 14 mm below the top of rail.
    #[arg(long, value_name = "MM", default_value = "1435", value_parser = finite, conflicts_with = "manchester")]
    pub gauge: f64,
    /// Rail inclination 1:N as N (0: upright).
    #[arg(long, value_name = "N", default_value = "40", value_parser = finite, conflicts_with = "manchester")]
    pub inclination: f64,
    /// Flange-back distance [mm].
    #[arg(long = "flange-back", value_name = "MM", default_value = "1360", value_parser = finite, conflicts_with = "manchester")]
    pub flange_back: f64,
    /// Nominal wheel radius r0 [mm].
    #[arg(long, value_name = "MM", default_value = "625", value_parser = finite, conflicts_with = "manchester")]
    pub r0: f64,
    /// The Manchester contact benchmark with forces, against CONTACT.
    #[arg(long)]
    pub manchester: bool,
    /// Creep law of manchester_a22.csv (default: the default law).
    #[arg(long = "creep-law", value_name = "NAME", value_parser = law_name, requires = "manchester")]
    pub creep_law: Option<String>,
}

/// The columns of `contact_geometry.csv` (a contract: do not change).
const HEADER: &str = "y_mm, right_n, right_w1_mm, right_r1_mm, right_delta1_rad, right_w2_mm, right_r2_mm, right_delta2_rad, left_n, left_w1_mm, left_r1_mm, left_delta1_rad, dr_mm";

/// The columns of `manchester_a22.csv` (a contract: do not change).
const A22_HEADER: &str = "y_mm, side, w_mm, r_mm, delta_rad, fn_N, fx_N, fs_N";

/// Options → setup (lengths in mm, inclination as 1:N).
fn setup(o: &Args) -> WheelRailSetup {
    let mut setup = WheelRailSetup::default();
    if let Some(w) = &o.wheel {
        setup.wheel = WheelSource::File(w.clone());
    }
    if let Some(r) = &o.rail {
        setup.rail = RailSource::File(r.clone());
    }
    setup.track_gauge = o.gauge * 1e-3;
    setup.rail_inclination = if o.inclination == 0.0 {
        0.0
    } else {
        (1.0 / o.inclination).atan()
    };
    setup.flange_back_distance = o.flange_back * 1e-3;
    setup.wheel_radius = o.r0 * 1e-3;
    setup
}

/// The rigid geometry over y = 0 … 10 mm.
struct Geometry {
    csv: String,
    /// Δr [m] per 0.5 mm.
    dr: Vec<f64>,
    /// `(wheel position, rail position, flange?)` of every contact point [m].
    marks: Vec<(f64, f64, bool)>,
    /// First shift with flange contact [m].
    onset: Option<f64>,
}

fn geometry(wr: &WheelRail) -> Result<Geometry, String> {
    let mut g = Geometry {
        csv: format!("{HEADER}\n"),
        dr: Vec::new(),
        marks: Vec::new(),
        onset: None,
    };
    let touching = |p: &Option<ContactPoint>| p.filter(|p| p.gap < RIGID_TOUCH);
    let cols = |p: Option<ContactPoint>| {
        p.map_or(", , ".to_string(), |p| {
            format!(
                "{:.4}, {:.4}, {:.5}",
                p.wheel_position * 1e3,
                p.rail_position * 1e3,
                p.contact_angle
            )
        })
    };
    for k in 0..=20 {
        let y = k as f64 * 0.5e-3;
        let r = wr
            .rigid(-y, &Default::default())
            .ok_or(format!("rigid contact not found at y = {:.1} mm", y * 1e3))?;
        let [right, left] = r.contact.wheels;
        let (r1, r2) = (touching(&right.points[0]), touching(&right.points[1]));
        let l1 = touching(&left.points[0]).or(touching(&left.points[1]));
        let radius = |p: Option<ContactPoint>| p.map_or(f64::NAN, |p| p.rolling_radius);
        let dr = radius(r2.or(r1)) - radius(l1);
        if r2.is_some() && g.onset.is_none() {
            g.onset = Some(y);
        }
        g.dr.push(dr);
        for p in [r1, r2, l1].into_iter().flatten() {
            g.marks
                .push((p.wheel_position, p.rail_position, p.contact_angle > 0.5));
        }
        let n = |p: &[Option<ContactPoint>]| p.iter().filter(|p| p.is_some()).count();
        g.csv += &format!(
            "{:.1}, {}, {}, {}, {}, {}, {:.4}\n",
            y * 1e3,
            n(&[r1, r2]),
            cols(r1),
            cols(r2),
            n(&[l1]),
            cols(l1),
            dr * 1e3
        );
    }
    Ok(g)
}

/// A zone's closest point counts as a rigid contact point when its gap is below this [m].
const RIGID_TOUCH: f64 = 1e-8;

pub fn run(o: Args) -> Result<(), String> {
    if o.manchester {
        return manchester(o.creep_law.as_deref());
    }
    let setup = setup(&o);
    let wr = setup.build().map_err(|e| e.to_string())?;
    let g = geometry(&wr)?;
    let dir = out_dir()?;
    let csv = dir.join("contact_geometry.csv");
    std::fs::write(&csv, &g.csv).map_err(|e| format!("{}: {e}", csv.display()))?;
    let svg_path = dir.join("contact_geometry.svg");
    std::fs::write(&svg_path, svg(&wr, &g.dr, &g.marks))
        .map_err(|e| format!("{}: {e}", svg_path.display()))?;
    println!(
        "rigid contact geometry: gauge {:.1} mm, flange back {:.1} mm, r0 {:.1} mm, inclination {:.5} rad",
        setup.track_gauge * 1e3,
        setup.flange_back_distance * 1e3,
        setup.wheel_radius * 1e3,
        setup.rail_inclination
    );
    let onset = wr.flange_contact_onset(5e-5);
    let onset = onset.map_or("none up to 10 mm".into(), |y| {
        format!("y = {:.2} mm", y * 1e3)
    });
    println!("flange contact onset (0.05 mm scan): {onset}");
    println!("dr(3 mm) = {:.3} mm", g.dr[6] * 1e3);
    for a in 1..=6 {
        match pair_conicity(&wr, a as f64 * 1e-3) {
            Some(c) => {
                println!("equivalent conicity (EN 15302, Klingel wavelength) at {a} mm: {c:.3}")
            }
            None => println!("equivalent conicity at {a} mm: no oscillation"),
        }
    }
    println!("wrote {} and {}", csv.display(), svg_path.display());
    Ok(())
}

/// `target/contact`, created.
fn out_dir() -> Result<PathBuf, String> {
    let dir = crate::env::root().join("target/contact");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(dir)
}

/// The benchmark for every law; the CSV for `law` (default: the default law).
fn manchester(law: Option<&str>) -> Result<(), String> {
    let default = CreepLaw::default();
    let chosen = law.and_then(CreepLaw::named).unwrap_or(default);
    let mut runs = Vec::new();
    for Choice { name, value: l, .. } in CreepLaw::NAMED {
        let pair = a22_setup(l).build().map_err(|e| e.to_string())?;
        runs.push((name, l, a22(&pair).map_err(|e| e.to_string())?));
    }
    let (name, _, points) = runs
        .iter()
        .find(|(_, l, _)| *l == chosen)
        .ok_or("the chosen law is not among the named laws")?;
    let dir = out_dir()?;
    let csv = dir.join("manchester_a22.csv");
    std::fs::write(&csv, a22_csv(points)).map_err(|e| format!("{}: {e}", csv.display()))?;
    let md = a22_markdown(&runs, default);
    let md_path = dir.join("manchester_a22.md");
    std::fs::write(&md_path, &md).map_err(|e| format!("{}: {e}", md_path.display()))?;
    print!("{md}");
    println!(
        "wrote {} (creep law {name}) and {}",
        csv.display(),
        md_path.display()
    );
    Ok(())
}

/// `manchester_a22.csv`: one row per shift and wheel.
fn a22_csv(points: &[A22Point]) -> String {
    let mut csv = format!("{A22_HEADER}\n");
    for p in points {
        for (side, w) in ["right", "left"].iter().zip(&p.wheels) {
            csv += &format!(
                "{:.1}, {side}, {:.4}, {:.4}, {:.5}, {:.1}, {:.1}, {:.1}\n",
                p.shift * 1e3,
                w.wheel_position * 1e3,
                w.rail_position * 1e3,
                w.contact_angle,
                w.normal,
                w.fx,
                w.fs
            );
        }
    }
    csv
}

/// The comparison with CONTACT's reference output.
fn a22_markdown(runs: &[(&str, CreepLaw, Vec<A22Point>)], default: CreepLaw) -> String {
    use reference::{deviation_ratio, tangential_tolerance, A22, NORMAL_TOLERANCE};
    let mut md = String::from("# Manchester contact benchmark A-2.2 against CONTACT\n\n");
    md += "Reference: CONTACT's published output (open CONTACT distribution, repository eve70a/CONTACT, \
        `examples/mbench_a22_right.ref_out` and `_left.ref_out`, commit d431cdb). Forces on the rail \
        in the contact plane: FX along the track, FS lateral (to the right of the track on both rails). \
        Positions w (wheel, from the taping line) and r (rail, from its highest point) positive towards \
        the field side, δ positive leaning towards the track centre. Targets: FN within 3 %; FX, FS \
        within 15 % or 300 N (y ≤ 4.5 mm), 25 % or 500 N (flange root and flange, y ≥ 5 mm); \
        the ratio columns give deviation / allowed (≤ 1: within).\n\n";
    // Positions (the geometry is that of every law).
    md += "## Contact positions\n\n| y mm | side | w mm | CONTACT | r mm | CONTACT | δ rad | CONTACT | roll mrad | CONTACT | a × b mm |\n|---|---|---|---|---|---|---|---|---|---|---|\n";
    let geometry = &runs.iter().find(|r| r.1 == default).unwrap_or(&runs[0]).2;
    for (p, c) in geometry.iter().zip(A22.iter()) {
        for (k, side) in ["right", "left"].iter().enumerate() {
            let w = &p.wheels[k];
            let (cw, cr, cd) = [c.right, c.left][k].position(k == 0);
            md += &format!(
                "| {:.1} | {side} | {:.2} | {cw:.2} | {:.2} | {cr:.2} | {:.4} | {cd:.4} | {:.3} | {:.3} | {:.2} × {:.2} |\n",
                c.y,
                w.wheel_position * 1e3,
                w.rail_position * 1e3,
                w.contact_angle,
                p.pose.roll * 1e3,
                c.roll * 1e3,
                w.semi_axes[0] * 1e3,
                w.semi_axes[1] * 1e3
            );
        }
    }
    let mut summary = String::from("## Summary: largest deviation / allowed\n\n| law | FN (3 %) | FX tread | FS tread | FX flange | FS flange | within |\n|---|---|---|---|---|---|---|\n");
    for (name, law, points) in runs {
        let mark = if *law == default { " (default)" } else { "" };
        md += &format!("\n## Forces: {name}{mark}\n\n| y mm | side | FN N | CONTACT | ΔFN % | FX N | CONTACT | ΔFX N | ratio | FS N | CONTACT | ΔFS N | ratio |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
        let mut worst = [0.0f64; 5];
        for (p, c) in points.iter().zip(A22.iter()) {
            let tol = tangential_tolerance(c.y);
            let flange = usize::from(c.y > 4.5 + 1e-9);
            for (k, side) in ["right", "left"].iter().enumerate() {
                let w = &p.wheels[k];
                let r = [c.right, c.left][k];
                let dn = (w.normal / r.fn_n - 1.0) * 100.0;
                let (rx, rs) = (
                    deviation_ratio(w.fx, r.fx, tol),
                    deviation_ratio(w.fs, r.fs, tol),
                );
                worst[0] = worst[0].max(dn.abs() / (NORMAL_TOLERANCE * 100.0));
                worst[1 + 2 * flange] = worst[1 + 2 * flange].max(rx);
                worst[2 + 2 * flange] = worst[2 + 2 * flange].max(rs);
                md += &format!(
                    "| {:.1} | {side} | {:.0} | {:.0} | {dn:+.1} | {:.0} | {:.0} | {:+.0} | {rx:.2} | {:.0} | {:.0} | {:+.0} | {rs:.2} |\n",
                    c.y,
                    w.normal,
                    r.fn_n,
                    w.fx,
                    r.fx,
                    w.fx - r.fx,
                    w.fs,
                    r.fs,
                    w.fs - r.fs
                );
            }
        }
        let ok = if worst.iter().all(|&w| w <= 1.0) {
            "yes"
        } else {
            "no"
        };
        summary += &format!(
            "| {name}{mark} | {:.2} | {:.2} | {:.2} | {:.2} | {:.2} | {ok} |\n",
            worst[0], worst[1], worst[2], worst[3], worst[4]
        );
    }
    md + "\n" + &summary
}

/// Left edge, x and y ranges, title, x label and the profile function of a profile panel.
type PanelSpec<'a> = (
    f64,
    [f64; 2],
    [f64; 2],
    &'a str,
    &'a str,
    &'a dyn Fn(f64) -> Option<f64>,
);

/// A polyline panel: data `(x, y)` mapped into the box `(left, top, width, height)`.
struct Panel {
    rect: [f64; 4],
    x: [f64; 2],
    y: [f64; 2],
}

impl Panel {
    fn map(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let [l, t, w, h] = self.rect;
        (
            l + (x - self.x[0]) / (self.x[1] - self.x[0]) * w,
            t + h - (y - self.y[0]) / (self.y[1] - self.y[0]) * h,
        )
    }

    fn line(&self, pts: &[(f64, f64)], colour: &str) -> String {
        let d: Vec<String> = pts
            .iter()
            .map(|&p| self.map(p))
            .map(|(x, y)| format!("{x:.1},{y:.1}"))
            .collect();
        format!(
            "<polyline fill=\"none\" stroke=\"{colour}\" stroke-width=\"1.5\" points=\"{}\"/>\n",
            d.join(" ")
        )
    }

    fn frame(&self, title: &str, xlabel: &str) -> String {
        let [l, t, w, h] = self.rect;
        format!(
            "<rect x=\"{l}\" y=\"{t}\" width=\"{w}\" height=\"{h}\" fill=\"none\" stroke=\"#888\"/>\n<text x=\"{l}\" y=\"{}\" font-size=\"13\">{title}</text>\n<text x=\"{}\" y=\"{}\" font-size=\"11\" text-anchor=\"middle\">{xlabel} ({:.0} … {:.0})</text>\n",
            t - 6.0,
            l + w / 2.0,
            t + h + 15.0,
            self.x[0],
            self.x[1]
        )
    }

    fn dot(&self, p: (f64, f64), colour: &str) -> String {
        let (x, y) = self.map(p);
        format!("<circle cx=\"{x:.1}\" cy=\"{y:.1}\" r=\"3\" fill=\"{colour}\"/>\n")
    }
}

/// Δr(y) and the contact points on wheel and rail profile (red: flange contact).
fn svg(wr: &WheelRail, dr: &[f64], marks: &[(f64, f64, bool)]) -> String {
    let mut out = String::from("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"900\" height=\"330\" font-family=\"sans-serif\">\n");
    let dmax = dr.iter().cloned().fold(1e-3, f64::max) * 1e3;
    let p = Panel {
        rect: [40.0, 30.0, 260.0, 260.0],
        x: [0.0, 10.0],
        y: [0.0, dmax * 1.05],
    };
    out += &p.frame(&format!("Δr [mm] (max {dmax:.1})"), "y [mm]");
    out += &p.line(
        &dr.iter()
            .enumerate()
            .map(|(i, &d)| (i as f64 * 0.5, d * 1e3))
            .collect::<Vec<_>>(),
        "#036",
    );
    let profile = |left: f64,
                   x: [f64; 2],
                   y: [f64; 2],
                   title: &str,
                   label: &str,
                   f: &dyn Fn(f64) -> Option<f64>| {
        let panel = Panel {
            rect: [left, 30.0, 250.0, 260.0],
            x,
            y,
        };
        let pts: Vec<(f64, f64)> = (0..=400)
            .filter_map(|k| {
                let v = x[0] + (x[1] - x[0]) * k as f64 / 400.0;
                f(v * 1e-3).map(|z| (v, z * 1e3))
            })
            .collect();
        let text = panel.frame(title, label) + &panel.line(&pts, "#333");
        (panel, text)
    };
    let wheel = |s: f64| wr.wheel_profile().rise(s).map(|f| f[0]);
    let rail = |u: f64| wr.rail_profile().height(u).map(|h| h[0]);
    let specs: [PanelSpec; 2] = [
        (
            340.0,
            [-70.0, 60.0],
            [-5.0, 32.0],
            "wheel profile F(s) [mm]",
            "s [mm]",
            &wheel,
        ),
        (
            630.0,
            [-45.0, 35.0],
            [-20.0, 2.0],
            "rail profile H(u) [mm]",
            "u [mm]",
            &rail,
        ),
    ];
    let [(w, wt), (r, rt)] = specs.map(|(l, x, y, t, lab, f)| profile(l, x, y, t, lab, f));
    out += &wt;
    out += &rt;
    for &(s, u, flange) in marks {
        let colour = if flange { "#c00" } else { "#06c" };
        if let Some(f) = wr.wheel_profile().rise(s) {
            out += &w.dot((s * 1e3, f[0] * 1e3), colour);
        }
        if let Some(h) = wr.rail_profile().height(u) {
            out += &r.dot((u * 1e3, h[0] * 1e3), colour);
        }
    }
    out + "</svg>\n"
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn csv_has_the_contract_columns_and_one_row_per_half_millimetre() {
        let wr = WheelRailSetup::default().build().unwrap();
        let g = geometry(&wr).unwrap();
        let lines: Vec<&str> = g.csv.lines().collect();
        assert_eq!(lines[0], HEADER);
        assert_eq!(lines.len(), 22);
        for (k, line) in lines[1..].iter().enumerate() {
            let f: Vec<&str> = line.split(',').map(str::trim).collect();
            assert_eq!(f.len(), 13, "{line}");
            assert_eq!(f[0].parse::<f64>().unwrap(), k as f64 * 0.5);
            // Left wheel: one tread point; right: n equals the filled point groups.
            let filled = [2, 5].iter().filter(|&&i| !f[i].is_empty()).count();
            assert_eq!(f[1].parse::<usize>().unwrap(), filled);
        }
        assert!(g.onset.is_some_and(|y| (6e-3..=6.5e-3 + 1e-9).contains(&y)));
        let parse = |a: &[&str]| crate::tests::parse("contact", a);
        for bad in [
            &["--gauge", "x"][..],
            &["--gauge"],
            &["--anything"],
            &["--r0", "nan"],
            &["--creep-law", "polach"],
            &["--manchester", "--creep-law", "none"],
            &["--manchester", "--r0", "460"],
        ] {
            let e = parse(bad).unwrap_err();
            assert_eq!(e.exit_code(), 2, "{bad:?}: {e}");
        }
        let Ok(crate::Command::Contact(o)) = parse(&["--gauge", "1440", "--inclination", "0"])
        else {
            panic!("contact options")
        };
        let s = setup(&o);
        assert!((s.track_gauge - 1.44).abs() < 1e-12 && s.rail_inclination == 0.0);
    }
}
