//! Creep laws: tangential contact forces from creepages, with saturation by friction.
//!
//! Every law reduces to Kalker's linear theory ([`super::kalker`]) for small pure creepages and
//! to |F| → μN for large creepage. [`CreepLaw::PolachAddedSpin`] is the default: a closed form
//! (about 0.1 µs per contact, smooth in the creepages — what an implicit or adaptive integrator
//! wants) and of the three laws the closest to Kalker's exact theory (CONTACT) in the
//! Manchester benchmark with its large flange spin (see [`super`] for every law's
//! deviations). [`CreepLaw::Polach`] is Polach's method as published; [`CreepLaw::Fastsim`]
//! (Kalker's simplified theory on a fixed grid) is about 100× slower.

use super::creepage::CreepInput;
use super::fastsim::fastsim;
use super::polach::{polach, polach_added_spin, PolachParams};
use crate::catalogue::{choose, Choice};

/// Which creep law computes the tangential forces.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CreepLaw {
    /// Kalker's FASTSIM on a 60 × 60 grid over the contact ellipse.
    Fastsim,
    /// Polach's method as published (1999; 2005 with the kA/kS reduction and falling
    /// friction): spin through the resultant creepage `s_C` in the creep part.
    Polach(PolachParams),
    /// Polach's creep part from `|(ξ, η)|` with the spin part added apart and the sum limited
    /// to μN (see [`super::polach`]). The default: against CONTACT in the Manchester benchmark
    /// it keeps the forces of flange-root and flange contact within 12.5 % (FX), 1.1 %
    /// (FS) and 0.3 % (FN), where the published method, whose spin uses up friction in the
    /// creep part, gives up to 17 % too little lateral force and 9.6 % too much normal force.
    PolachAddedSpin(PolachParams),
}

impl Default for CreepLaw {
    fn default() -> Self {
        Self::PolachAddedSpin(PolachParams::default())
    }
}

impl CreepLaw {
    /// The laws by name, as `contact.creepLaw` and `cargo xtask contact --creep-law` name them
    /// (default parameters).
    pub const NAMED: [Choice<CreepLaw>; 3] = [
        Choice {
            name: "polachAddedSpin",
            doc: "Polach's creep part with the spin part added apart and the sum limited to mu N (fast, closed form; the closest of these to CONTACT in the Manchester benchmark A-2.2)",
            value: CreepLaw::PolachAddedSpin(PolachParams::DEFAULT),
        },
        Choice {
            name: "fastsim",
            doc: "Kalker's FASTSIM on a 60 x 60 grid (slow)",
            value: CreepLaw::Fastsim,
        },
        Choice {
            name: "polach",
            doc: "Polach's method as published: spin through the resultant creepage (fast, closed form)",
            value: CreepLaw::Polach(PolachParams::DEFAULT),
        },
    ];

    /// The law called `name` in [`CreepLaw::NAMED`].
    pub fn named(name: &str) -> Option<Self> {
        choose(&Self::NAMED, name)
    }

    /// Tangential force `[Fx, Fy]` \[N\] on the wheel in the contact plane (longitudinal,
    /// lateral), opposing the slip.
    pub fn forces(&self, input: &CreepInput) -> [f64; 2] {
        if input.normal_force <= 0.0 || input.a <= 0.0 || input.b <= 0.0 {
            return [0.0; 2];
        }
        match self {
            Self::Fastsim => fastsim(input),
            Self::Polach(p) => polach(input, p),
            Self::PolachAddedSpin(p) => polach_added_spin(input, p),
        }
    }
}
