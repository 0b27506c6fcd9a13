//! The catalogue of the spring/pad assembly's parameters (eqs. 3–5, 11): the coil spring, the
//! pad and the pads' tilting directions, with their rules and ranges. The defaults are
//! [`SecondaryParams::default`]'s.
//!
//! The ceilings are plausible, finite bounds above any secondary coil of a rail vehicle: E and
//! G above tungsten's 411 and 161 GPa (stiffer than any spring material); the wire thicker
//! than any hot-coiled spring wire (up to about 80 mm); the coil wider, and taller, than the
//! space between bogie frame and body; the pad stiffer than a fixed end within this model
//! (`pad.enabled` = false is that limit; 1e9 N·m/rad is 1e5 times the default column's bending
//! stiffness over its height, B/H ≈ 1e4 N·m/rad), and its cubic term as stiff again at 10 mrad
//! tilt (γ_3·θ² = 1e9 N·m/rad).

use std::f64::consts::PI;

/// The meaning of `pad[k].orientation`.
const ORIENTATION: &str = "direction, from body x, in which the pad lets the coil tilt";

use super::bogie::SecondaryParams;
use crate::catalogue::{catalogue, Catalogue, ParamInfo};

impl Catalogue for SecondaryParams {
    fn fields_mut(&mut self) -> Vec<(&'static ParamInfo, &mut f64)> {
        let (c, pad, o) = (&mut self.spring, &mut self.pad, &mut self.orientation);
        let [o1, o2, o3, o4] = o;
        catalogue! {
            "spring.E" "Pa" Positive max 5e11 => c.e, "Young's modulus E of the secondary coil wire";
            "spring.G" "Pa" Positive max 2e11 => c.g, "shear modulus G of the secondary coil wire";
            "spring.d" "m" Positive max 0.1 => c.d, "wire diameter d of the secondary coil";
            "spring.D" "m" Positive max 1.0 => c.dm, "mean coil diameter D of the secondary coil";
            "spring.H" "m" Positive max 2.0 => c.h, "loaded height H of the secondary coil (eq. 3)";
            "spring.n" "1" Positive min 1.0 max 50.0 => c.n, "number of active coils n (>= 1)";
            "pad.gamma" "N.m/rad" NonNegative max 1e9 => pad.gamma,
                "pad angular stiffness γ_p at zero tilt (eq. 3)";
            "pad.gamma3" "N.m/rad3" NonNegative max 1e13 => pad.gamma3,
                "cubic coefficient γ_3 of the pad moment γ_p·θ + γ_3·θ³ (0 = linear pad)";
            "pad[1].orientation" "rad" Finite min (-PI) max PI => *o1, ORIENTATION;
            "pad[2].orientation" "rad" Finite min (-PI) max PI => *o2, ORIENTATION;
            "pad[3].orientation" "rad" Finite min (-PI) max PI => *o3, ORIENTATION;
            "pad[4].orientation" "rad" Finite min (-PI) max PI => *o4, ORIENTATION;
        }
    }
}
