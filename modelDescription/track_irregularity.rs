//! TrackIrregularity: the displacement of both rails under the eight wheels of the
//! locomotive from the vehicle's distance along the track, synthetic (ERRI B176 spectra) or
//! measured (CSV file). Outputs are named as FlexiLoco's rail inputs (connect name to name):
//! the rails under each wheel `rail[i,j].*`, and each wheelset's rail window `railWindow[..]`
//! ([`crate::models::rail_window`]), which FlexiLoco interpolates itself at every evaluation.
//!
//! Indices: i = 1..4 wheelsets from the front, j = 1 right, 2 left in running direction;
//! track axes y left, z up. Wheelset i is at `s + axle[1].ahead − axle[i].behind` (`axle[1]`
//! has no `behind`): defaults from the default vehicle ([`VehicleParams::default`]).

use crate::fmi2::variables::{Enumeration, ModelInfo, Start, Variability, Variable};
use crate::models::{catalogued, irregularity, items, rail_window};
use crate::track::irregularity::SourceKind;
use crate::vehicle::params::VehicleParams;
use crate::vehicle::VehicleConfig;

pub const INFO: ModelInfo = ModelInfo {
    model_name: "TrackIrregularity",
    model_identifier: "TrackIrregularity",
    description: "Track irregularities under the eight wheels of a Bo'Bo' locomotive: \
                  synthetic from the ERRI B176 spectra (seeded) or from a measured file",
    default_experiment: (0.0, 20.0, 0.01),
    can_interpolate_inputs: true,
    held_inputs: &[],
};

pub const WHEELSETS: u32 = 4;

/// `source`.
pub static SOURCE: Enumeration = Enumeration {
    name: "IrregularitySource",
    items: &items(&SourceKind::CHOICES),
};

/// Value references. Real unless noted.
pub mod vr {
    pub const S: u32 = 0;
    /// `+ 2 i + j` for wheel (i + 1, j + 1).
    pub const RAIL_DY: u32 = 1;
    pub const RAIL_DZ: u32 = 9;
    pub const MIN_WAVELENGTH: u32 = 17;
    pub const MAX_WAVELENGTH: u32 = 18;
    pub const SCALE: u32 = 19;
    pub const AXLE1_AHEAD: u32 = 20;
    /// `+ k` for axle k + 2.
    pub const AXLE_BEHIND: u32 = 21;
    pub const FADE_IN_LENGTH: u32 = 24;
    /// The rail windows ([`crate::models::rail_window`] order).
    pub const WINDOWS: u32 = 25;
    /// Integer.
    pub const SOURCE: u32 = 0;
    pub const SPECTRUM: u32 = 1;
    pub const QUALITY: u32 = 2;
    pub const SEED: u32 = 3;
    pub const HARMONICS: u32 = 4;
    /// String.
    pub const FILE: u32 = 0;
}

/// Axle positions of the default vehicle: axle 1 ahead of the body centre, and axles 2–4
/// behind axle 1 \[m\] (half the pivot distance plus half the wheelbase, etc.).
pub fn default_axles() -> (f64, [f64; 3]) {
    let g = VehicleParams::default().geometry;
    let (a, b) = (g.pivot_distance, g.bogie_wheelbase);
    (0.5 * (a + b), [b, a, a + b])
}

#[rustfmt::skip]
pub fn variables() -> Vec<Variable> {
    // Start: FlexiLoco's default `track.startDistance`, so that a measured file starting
    // at 0 covers the wheels at the start.
    let mut v = vec![Variable::real("s", vr::S, "m").input(Start::Real(VehicleConfig::default().start))
        .describe("distance along the track of the vehicle's reference point (FlexiLoco's s: the car body centre)")];
    for (base, q, text) in [
        (vr::RAIL_DY, "dy", "lateral displacement of the rail under the wheel (track y, to the left)"),
        (vr::RAIL_DZ, "dz", "vertical displacement of the rail under the wheel (track z, up)"),
    ] {
        for n in 0..2 * WHEELSETS {
            let name = format!("rail[{},{}].{q}", n / 2 + 1, n % 2 + 1);
            v.push(Variable::real(name, base + n, "m").output(&["s"]).describe(text));
        }
    }
    let param = |name: &str, vr, unit, start, (min, max), text: &str| {
        Variable::real(name, vr, unit).parameter(Variability::Fixed, Start::Real(start))
            .range(Some(min), Some(max)).describe(text)
    };
    let vrs = irregularity::Vrs {
        real: [vr::MIN_WAVELENGTH, vr::MAX_WAVELENGTH, vr::SCALE, vr::FADE_IN_LENGTH],
        integer: [vr::SOURCE, vr::SPECTRUM, vr::QUALITY, vr::SEED, vr::HARMONICS],
        file: vr::FILE,
    };
    let mut rows = irregularity::rows("", &vrs, &SOURCE).into_iter();
    v.extend(rows.by_ref().take(3));
    // Axle positions within the length of the longest vehicle (FlexiLoco's ceiling of
    // `geometry.pivotDistance`).
    let body = catalogued(&VehicleParams::default(), "geometry.pivotDistance").0.max;
    let (ahead, behind) = default_axles();
    v.push(param("axle[1].ahead", vr::AXLE1_AHEAD, "m", ahead, (-body, body),
                 "distance of wheelset 1 ahead of the point s refers to (default vehicle: body centre to leading axle)"));
    for (k, b) in behind.iter().enumerate() {
        let name = format!("axle[{}].behind", k + 2);
        v.push(param(&name, vr::AXLE_BEHIND + k as u32, "m", *b, (0.0, body),
                     "distance of this wheelset behind wheelset 1 (default vehicle)"));
    }
    v.extend(rows);
    for ((name, unit, text), n) in rail_window::variables().into_iter().zip(0..) {
        v.push(Variable::real(name, vr::WINDOWS + n, unit).output(&["s"]).describe(text));
    }
    v
}
