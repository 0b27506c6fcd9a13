//! TrackIrregularity: the displacement of both rails under the eight wheels of the
//! locomotive from the vehicle's distance along the track, synthetic (ERRI B176 spectra) or
//! measured (CSV file). Outputs are named as FlexiLoco's rail inputs (connect name to name).
//!
//! Indices: i = 1..4 wheelsets from the front, j = 1 right, 2 left in running direction;
//! track axes y left, z up. Wheelset i is at `s + axle[1].ahead − axle[i].behind` (`axle[1]`
//! has no `behind`): defaults from the default vehicle ([`VehicleParams::default`]).

use crate::fmi2::variables::{Enumeration, ModelInfo, Start, Variability, Variable};
use crate::models::catalogued;
use crate::models::flexiloco::description::TRACK_LENGTH;
use crate::vehicle::params::VehicleParams;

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
    items: &[
        (
            "synthetic",
            "sum of harmonics from the spectrum, seeded random phases",
        ),
        (
            "file",
            "measured CSV file s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m",
        ),
    ],
};

/// `spectrum`.
pub static SPECTRUM: Enumeration = Enumeration {
    name: "IrregularitySpectrum",
    items: &[(
        "erriB176",
        "ERRI (ORE) B176: vertical level, alignment, cross level, gauge",
    )],
};

/// `quality`.
pub static QUALITY: Enumeration = Enumeration {
    name: "IrregularityQuality",
    items: &[
        (
            "low",
            "low irregularity level (A_v 4.032e-7, A_a 2.119e-7, A_g 5.32e-8 m.rad)",
        ),
        (
            "high",
            "high irregularity level (A_v 1.080e-6, A_a 6.125e-7, A_g 1.032e-7 m.rad)",
        ),
    ],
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
    let mut v = vec![Variable::real("s", vr::S, "m").input(Start::Real(80.0))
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
    // Plausible ceilings: wavelengths of 1 km, beyond which an irregularity does not excite a
    // vehicle (EN 13848's wavelength ranges end at 200 m); ten times the spectrum's level,
    // rougher than any track in service (the high level is poor track already); axle
    // positions within the length of the longest vehicle (FlexiLoco's ceiling of
    // `geometry.pivotDistance`); a run-in on a track of FlexiLoco's longest.
    let band = (0.0, 1000.0);
    let body = catalogued(&VehicleParams::default(), "geometry.pivotDistance").0.max;
    v.extend([
        param("band.minWavelength", vr::MIN_WAVELENGTH, "m", 3.0, band,
              "shortest wavelength of the synthetic irregularity (> 0)"),
        param("band.maxWavelength", vr::MAX_WAVELENGTH, "m", 150.0, band,
              "longest wavelength of the synthetic irregularity (> band.minWavelength)"),
        param("scale", vr::SCALE, "1", 1.0, (0.0, 10.0),
              "amplitude factor of the synthetic irregularity (0 = designed track, 1 = the spectrum)"),
    ]);
    let (ahead, behind) = default_axles();
    v.push(param("axle[1].ahead", vr::AXLE1_AHEAD, "m", ahead, (-body, body),
                 "distance of wheelset 1 ahead of the point s refers to (default vehicle: body centre to leading axle)"));
    for (k, b) in behind.iter().enumerate() {
        let name = format!("axle[{}].behind", k + 2);
        v.push(param(&name, vr::AXLE_BEHIND + k as u32, "m", *b, (0.0, body),
                     "distance of this wheelset behind wheelset 1 (default vehicle)"));
    }
    v.push(param("fadeIn.length", vr::FADE_IN_LENGTH, "m", 50.0, (0.0, TRACK_LENGTH),
              "run-in: the irregularity grows from zero (cosine ramp) over this length of track, \
               from where wheelset 1 stands at initialization (the vehicle starts in equilibrium \
               on the designed track); 0 = none"));
    v.extend([
        Variable::enumeration("source", vr::SOURCE, &SOURCE)
            .parameter(Variability::Fixed, Start::Integer(1)).describe("where the irregularity comes from"),
        Variable::enumeration("spectrum", vr::SPECTRUM, &SPECTRUM)
            .parameter(Variability::Fixed, Start::Integer(1)).describe("spectrum of the synthetic irregularity"),
        Variable::enumeration("quality", vr::QUALITY, &QUALITY)
            .parameter(Variability::Fixed, Start::Integer(2)).describe("quality level of the spectrum"),
        Variable::integer("seed", vr::SEED).parameter(Variability::Fixed, Start::Integer(1))
            .range(Some(0.0), None).describe("seed of the random phases (the same seed gives the same track)"),
        Variable::integer("harmonics", vr::HARMONICS).parameter(Variability::Fixed, Start::Integer(1024))
            .range(Some(1.0), Some(100_000.0)).describe("number of harmonics of each component"),
        Variable::string("file", vr::FILE).parameter(Variability::Fixed, Start::String(""))
            .describe("measured CSV file (source = file): a file in resources/ or an absolute path"),
    ]);
    v
}
