//! TrackIrregularity FMU: binds the variable table of `modelDescription/track_irregularity.rs`
//! to [`crate::track::irregularity::TrackIrregularity`]. Memoryless: the outputs are a
//! function of the input `s` alone.

#[path = "../../modelDescription/track_irregularity.rs"]
pub mod description;

use std::path::Path;

use super::{chosen, irregularity, rail_window};
use crate::fmi2::model::{self, Algebraic, Memoryless, Model, ModelType, Named, Resources, Values};
use crate::track::irregularity::{SourceKind, SyntheticParams, TrackIrregularity};
use crate::track::WHEELSETS;
use description::vr;

pub static TYPE: ModelType = crate::model_type!("TrackIrregularity", build, write_resources);

/// The example measured file shipped in `resources/`.
pub const EXAMPLE_FILE: &str = "irregularity_example.csv";

/// Each wheelset's position ahead of the point `s` refers to \[m\].
pub fn offsets(p: &Named) -> Result<[f64; WHEELSETS], String> {
    let ahead = p.real("axle[1].ahead")?;
    let mut out = [ahead; WHEELSETS];
    for (i, o) in out.iter_mut().enumerate().skip(1) {
        *o = ahead - p.real(&format!("axle[{}].behind", i + 1))?;
    }
    Ok(out)
}

struct Irregular(TrackIrregularity);

fn build(values: &Values, resources: &Resources) -> Result<Box<dyn Model>, String> {
    let vars = description::variables();
    let p = Named::new(&vars, values);
    let kind = chosen(&p, "source", &SourceKind::CHOICES)?;
    let track = irregularity::build(&p, "", kind, offsets(&p)?, p.real("s")?, resources)?;
    Ok(Box::new(Memoryless(Irregular(track))))
}

/// Writes an example measured file: 0 … 1500 m every 0.5 m of the default synthesis.
fn write_resources(dir: &Path) -> Result<(), String> {
    let mut t = TrackIrregularity::synthetic(&SyntheticParams::default(), [0.0; WHEELSETS])
        .map_err(|e| e.to_string())?;
    let mut text = String::from("s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m\n");
    for k in 0..=3000 {
        let s = 0.5 * f64::from(k);
        let r = t.under_wheels(s).map_err(|e| e.to_string())?[0];
        text += &format!(
            "{s},{:.7},{:.7},{:.7},{:.7}\n",
            r.dy[0], r.dz[0], r.dy[1], r.dz[1]
        );
    }
    let path = dir.join(EXAMPLE_FILE);
    std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))
}

impl Algebraic for Irregular {
    /// The rails at `dt` \[s\] into a step with input derivatives `rates`.
    fn outputs(&mut self, values: &mut Values, rates: &[f64], dt: f64) -> Result<(), String> {
        let s = model::at(values, rates, vr::S as usize, dt);
        let rails = self.0.under_wheels(s).map_err(|e| format!("s: {e}"))?;
        for (i, p) in rails.iter().enumerate() {
            for j in 0..2 {
                values.real[(vr::RAIL_DY as usize) + 2 * i + j] = p.dy[j];
                values.real[(vr::RAIL_DZ as usize) + 2 * i + j] = p.dz[j];
            }
        }
        let windows = self.0.windows(s).map_err(|e| format!("s: {e}"))?;
        let at = vr::WINDOWS as usize;
        rail_window::write(&windows, &mut values.real[at..at + rail_window::VALUES]);
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi2::variables::check_table;
    use crate::track::irregularity::RailWindow;
    use crate::vehicle::params::VehicleParams;

    #[test]
    fn start_values_are_the_library_defaults() {
        let vars = description::variables();
        check_table(&vars).unwrap();
        let values = Values::start(&vars);
        // Wheelsets at ±(pivot distance ± wheelbase)/2 of the default vehicle from its centre.
        let g = VehicleParams::default().geometry;
        let (a, b) = (0.5 * g.pivot_distance, 0.5 * g.bogie_wheelbase);
        let p = Named::new(&vars, &values);
        assert_eq!(offsets(&p).unwrap(), [a + b, a - b, -a + b, -a - b]);
    }

    #[test]
    fn outputs_are_the_library_rails_under_each_wheel() {
        let vars = description::variables();
        let mut values = Values::start(&vars);
        let mut m = build(&values, &Resources(None)).unwrap();
        values.real[vr::S as usize] = 250.0;
        m.update(&mut values).unwrap();
        let offsets = offsets(&Named::new(&vars, &values)).unwrap();
        let mut lib = TrackIrregularity::synthetic(&SyntheticParams::default(), offsets).unwrap();
        let rails = lib.under_wheels(250.0).unwrap();
        // rail[3,2].dz is wheelset 3, left.
        assert_eq!(values.real[vr::RAIL_DZ as usize + 5], rails[2].dz[1]);
        assert_eq!(values.real[vr::RAIL_DY as usize], rails[0].dy[0]);
        // Wheelset 2's window holds the samples around its wheels: the same rails from them.
        let mut windows = [RailWindow::default(); WHEELSETS];
        let at = vr::WINDOWS as usize;
        rail_window::read(&values.real[at..at + rail_window::VALUES], &mut windows).unwrap();
        let (r, _) = windows[1].at(250.0 + offsets[1]).unwrap();
        assert_eq!(r, rails[1]);
    }

    #[test]
    fn a_file_source_needs_a_file() {
        let vars = description::variables();
        let mut values = Values::start(&vars);
        values.integer[vr::SOURCE as usize] = 2;
        let e = build(&values, &Resources(None)).err().unwrap();
        assert!(e.contains("file is empty"), "{e}");
        values.string[vr::FILE as usize] = "/nonexistent.csv".into();
        let e = build(&values, &Resources(None)).err().unwrap();
        assert!(
            e.starts_with("file: /nonexistent.csv: cannot be read"),
            "{e}"
        );
    }
}
