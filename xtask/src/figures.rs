//! `cargo xtask figures`: the characteristic of the spring/pad assembly ([`Args`] describes
//! it).

use flexiloco::suspension::{
    BogieSecondary, Characteristic, CharacteristicSource, SecondaryParams,
};
use plotters::prelude::*;

use crate::{env, Result};

/// Vertical load of the figure [N] (the static load per spring).
const FZ: f64 = 73e3;

/// The characteristic of the spring/pad assembly at 73 kN as SVG.
///
/// The lateral characteristic of the default spring/pad assembly at F_z = 73 kN over
/// direction and deformation (like the paper's Fig. 3): target/figures/characteristic_73kN.svg.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_: Args) -> Result<()> {
    let s = BogieSecondary::new(&SecondaryParams::default(), CharacteristicSource::Physics)
        .map_err(|e| e.to_string())?;
    let c = s.characteristic();
    let dir = env::root().join("target/figures");
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let out = dir.join("characteristic_73kN.svg");
    draw(c, &out).map_err(|e| format!("{}: {e}", out.display()))?;
    println!("wrote {}", out.display());
    Ok(())
}

/// k [kN/m] at direction `beta_deg` and deformation `delta_mm`; errors become the message.
fn k_kn(c: &dyn Characteristic, beta_deg: f64, delta_mm: f64) -> std::result::Result<f64, String> {
    c.try_k(FZ, beta_deg.to_radians(), delta_mm * 1e-3)
        .map(|k| k * 1e-3)
        .map_err(|e| e.to_string())
}

fn draw(
    c: &dyn Characteristic,
    out: &std::path::Path,
) -> std::result::Result<(), Box<dyn std::error::Error>> {
    let betas: Vec<f64> = (0..=18).map(|i| 5.0 * f64::from(i)).collect();
    let deltas: Vec<f64> = (0..=12).map(|i| 5.0 * f64::from(i)).collect();
    let mut grid = Vec::with_capacity(betas.len() * deltas.len());
    for &b in &betas {
        for &d in &deltas {
            grid.push(k_kn(c, b, d)?);
        }
    }
    let (kmin, kmax) = grid
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &k| {
            (a.min(k), b.max(k))
        });
    let k_at = |b: f64, d: f64| {
        let (i, j) = ((b / 5.0).round() as usize, (d / 5.0).round() as usize);
        grid[i * deltas.len() + j]
    };

    let root = SVGBackend::new(out, (1200, 560)).into_drawing_area();
    root.fill(&WHITE)?;
    let root = root.titled(
        "Lateral stiffness of the flexi-coil spring on a tilting pad, F_z = 73 kN (eq. 3, 5)",
        ("sans-serif", 20),
    )?;
    let (left, right) = root.split_horizontally(620);

    let mut surf = ChartBuilder::on(&left)
        .margin(10)
        .caption(
            "k_Δ [kN/m] over direction β_p [°] and deformation Δ [mm]",
            ("sans-serif", 16),
        )
        .build_cartesian_3d(0.0..90.0, kmin.floor()..kmax.ceil(), 0.0..60.0)?;
    surf.with_projection(|mut p| {
        p.yaw = 0.6;
        p.pitch = 0.35;
        p.scale = 0.85;
        p.into_matrix()
    });
    surf.configure_axes()
        .light_grid_style(BLACK.mix(0.1))
        .max_light_lines(3)
        .draw()?;
    surf.draw_series(
        SurfaceSeries::xoz(betas.iter().copied(), deltas.iter().copied(), k_at).style_func(
            &|k: &f64| {
                HSLColor(0.66 * (1.0 - (k - kmin) / (kmax - kmin)), 0.7, 0.5)
                    .mix(0.85)
                    .filled()
            },
        ),
    )?;

    let mut lines = ChartBuilder::on(&right)
        .margin(15)
        .caption("k_Δ over direction for Δ = 0 … 60 mm", ("sans-serif", 16))
        .x_label_area_size(40)
        .y_label_area_size(60)
        .build_cartesian_2d(0.0..90.0, kmin.floor()..kmax.ceil())?;
    lines
        .configure_mesh()
        .x_desc("β_p [°] (0° = pad tilts)")
        .y_desc("k_Δ [kN/m]")
        .draw()?;
    for (n, d) in [0.0, 10.0, 20.0, 40.0, 60.0].into_iter().enumerate() {
        let colour = Palette99::pick(n).to_rgba();
        let pts: Vec<(f64, f64)> = (0..=90)
            .map(|b| (f64::from(b), k_kn(c, f64::from(b), d).unwrap_or(f64::NAN)))
            .collect();
        lines
            .draw_series(LineSeries::new(pts, colour.stroke_width(2)))?
            .label(format!("Δ = {d} mm"))
            .legend(move |(x, y)| {
                PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2))
            });
    }
    lines
        .configure_series_labels()
        .background_style(WHITE.mix(0.8))
        .border_style(BLACK)
        .draw()?;
    root.present()?;
    Ok(())
}
