//! The ERRI B176 (ORE B176) track irregularity spectra, "low" and "high" levels.
//!
//! One-sided power spectral densities over the spatial angular frequency Ω \[rad/m\]
//! (wavelength λ = 2π/Ω), so that the variance of a quantity is σ² = ∫₀^∞ S(Ω) dΩ:
//!
//! ```text
//! vertical level   S_v(Ω) = A_v Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²))                 [m²/(rad/m)]
//! alignment        S_a(Ω) = A_a Ω_c² / ((Ω² + Ω_r²)(Ω² + Ω_c²))                 [m²/(rad/m)]
//! cross level      S_c(Ω) = (A_v/b²) Ω_c² Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²))  [1/(rad/m)]
//! gauge            S_g(Ω) = A_g Ω_c² Ω² / ((Ω² + Ω_r²)(Ω² + Ω_c²)(Ω² + Ω_s²))      [m²/(rad/m)]
//! ```
//!
//! with Ω_c = 0.8246 rad/m, Ω_r = 0.0206 rad/m, Ω_s = 0.4380 rad/m, b = 0.75 m (half the
//! lateral distance of the rails' contact points) and
//!
//! | level | A_v [m·rad] | A_a [m·rad] | A_g [m·rad] |
//! |-------|-------------|-------------|-------------|
//! | low   | 4.032e-7    | 2.119e-7    | 5.32e-8     |
//! | high  | 1.080e-6    | 6.125e-7    | 1.032e-7    |
//!
//! Cross level is the angle of the line through both rails' contact points (rad), so the
//! height difference left − right is 2b times it. Source: ORE B176, *Bogies with steered or
//! steering wheelsets*, Report 1 vol. 2, Utrecht 1989 (the "German" spectrum of the
//! literature, e.g. Claus & Schiehlen, Vehicle System Dynamics 29 (1998) suppl.); the
//! constants were checked against several independent published implementations.

use crate::catalogue::Choice;
use crate::track::CONTACT_SPACING;

/// Ω_c \[rad/m\].
pub const OMEGA_C: f64 = 0.8246;
/// Ω_r \[rad/m\].
pub const OMEGA_R: f64 = 0.0206;
/// Ω_s \[rad/m\].
pub const OMEGA_S: f64 = 0.4380;
/// b \[m\]: half the lateral distance of the contact points, the spectrum's 0.75 m.
pub const HALF_SPACING: f64 = 0.5 * CONTACT_SPACING;

/// Quality level of the ERRI B176 spectrum.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Level {
    /// Low irregularity (well-maintained high-speed track).
    Low,
    /// High irregularity.
    High,
}

impl Level {
    /// The levels by name (as `quality` names them).
    pub const CHOICES: [Choice<Level>; 2] = [
        Choice {
            name: "low",
            doc: "low irregularity level (A_v 4.032e-7, A_a 2.119e-7, A_g 5.32e-8 m.rad)",
            value: Level::Low,
        },
        Choice {
            name: "high",
            doc: "high irregularity level (A_v 1.080e-6, A_a 6.125e-7, A_g 1.032e-7 m.rad)",
            value: Level::High,
        },
    ];
}

/// The four irregularity components the synthesis produces, in this order.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Component {
    /// Lateral position of the track centre line \[m\] (y, to the left).
    Alignment,
    /// Gauge deviation \[m\]: left rail minus right rail lateral displacement.
    Gauge,
    /// Vertical level of the track centre line \[m\] (z, up).
    Level,
    /// Cross-level angle \[rad\]: (left − right) vertical displacement / 2b.
    CrossLevel,
}

impl Component {
    /// All four, in synthesis order.
    pub const ALL: [Component; 4] = [
        Component::Alignment,
        Component::Gauge,
        Component::Level,
        Component::CrossLevel,
    ];
}

/// The ERRI B176 spectrum at one quality level.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Spectrum {
    /// A_v \[m·rad\].
    pub a_v: f64,
    /// A_a \[m·rad\].
    pub a_a: f64,
    /// A_g \[m·rad\].
    pub a_g: f64,
}

impl Spectrum {
    /// The spectra by name (as `spectrum` names them): ERRI B176, the one there is.
    pub const CHOICES: [Choice<()>; 1] = [Choice {
        name: "erriB176",
        doc: "ERRI (ORE) B176: vertical level, alignment, cross level, gauge",
        value: (),
    }];

    /// The published constants of `level`.
    pub fn erri_b176(level: Level) -> Self {
        match level {
            Level::Low => Spectrum {
                a_v: 4.032e-7,
                a_a: 2.119e-7,
                a_g: 5.32e-8,
            },
            Level::High => Spectrum {
                a_v: 1.080e-6,
                a_a: 6.125e-7,
                a_g: 1.032e-7,
            },
        }
    }

    /// One-sided PSD of `c` at Ω \[rad/m\] (units in [`Component`]'s squared per rad/m).
    pub fn psd(&self, c: Component, omega: f64) -> f64 {
        let w2 = omega * omega;
        let base = OMEGA_C * OMEGA_C / ((w2 + OMEGA_R * OMEGA_R) * (w2 + OMEGA_C * OMEGA_C));
        let roll = w2 / (w2 + OMEGA_S * OMEGA_S);
        match c {
            Component::Level => self.a_v * base,
            Component::Alignment => self.a_a * base,
            Component::CrossLevel => self.a_v / (HALF_SPACING * HALF_SPACING) * base * roll,
            Component::Gauge => self.a_g * base * roll,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn half_spacing_is_the_spectrum_b() {
        assert_eq!(HALF_SPACING, 0.75);
    }

    #[test]
    fn limits_of_the_formulas() {
        let s = Spectrum::erri_b176(Level::Low);
        // Between Ω_r and Ω_c the level spectrum falls as A_v / Ω²: at Ω = 0.1 rad/m the
        // full formula differs from it by the factors (1 + (Ω_r/Ω)²)(1 + (Ω/Ω_c)²).
        let w: f64 = 0.1;
        let approx = 4.032e-7 / (w * w);
        let factor = (1.0 + (OMEGA_R / w).powi(2)) * (1.0 + (w / OMEGA_C).powi(2));
        let got = s.psd(Component::Level, w);
        assert!((got * factor / approx - 1.0).abs() < 1e-12);
        // Far above Ω_c: A_v Ω_c² / Ω⁴.
        let w: f64 = 1e3;
        let far = 4.032e-7 * OMEGA_C * OMEGA_C / w.powi(4);
        assert!((s.psd(Component::Level, w) / far - 1.0).abs() < 1e-5);
        // Gauge and cross level vanish at Ω → 0 (rails in parallel at long wavelengths).
        assert_eq!(s.psd(Component::Gauge, 0.0), 0.0);
        assert_eq!(s.psd(Component::CrossLevel, 0.0), 0.0);
        // High over low is the ratio of the constants, frequency by frequency.
        let h = Spectrum::erri_b176(Level::High);
        let r = h.psd(Component::Alignment, 0.3) / s.psd(Component::Alignment, 0.3);
        assert!((r - 6.125 / 2.119).abs() < 1e-12);
    }
}
