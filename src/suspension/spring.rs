//! The flexi-coil spring as an equivalent column (Gross): axial, bending and shear stiffness
//! from the design, and the lateral stiffness of the spring on a tilting pad, eq. (3)–(4).
//!
//! # How eq. (3) is evaluated
//! Eq. (3) is the sway stiffness of a beam-column of bending stiffness B' = B·(1 − F_z/S)
//! under the axial load F_z, clamped at one end and held by a rotational spring γ_p at the
//! other, in series with the shear compliance H/S. With x = kH (eq. 4), y = x/2,
//! σ(u) = sin u / u, φ(u) = (σ(u) − cos u)/u² and r = γ_p·H/B', multiplying the numerator and
//! denominator of eq. (3) by cos kH·(F_z + γ_p·k·sin kH) gives the identical
//!
//! ```text
//! 1/k_x = H³/B' · N/D + H/S,   N = φ(x)·(1 + r·σ(x)) + r·σ(y)²/2 · (σ(y)²/2 − σ(x)),
//!                              D = cos x + r·σ(x)
//! ```
//!
//! which has no 0·∞ at cos kH = 0 (the printed form's tan kH and 1/cos kH cancel there for
//! every γ_p > 0) and no 0/0 at F_z → 0 (φ is summed as a series for small u). For γ_p → ∞ the
//! closed-form limit is N/D = φ(y)/(4·cos y), i.e. 1/k_x = (2·tan(kH/2)/k − H)/F_z + H/S.
//! The stiffness is formed as k_x = D/(H³/B'·N + H/S·D), which passes smoothly through zero
//! into the negative regime. Refused: F_z < 0, F_z ≥ S (eq. 4) and kH ≥ π, the sway-buckling
//! load of the fixed-end spring (the pole of tan(kH/2)), past which the formula is not used.

use std::f64::consts::PI;

use super::error::{non_negative, param, positive, SuspensionError};

/// A helical (flexi-coil) spring of round wire, described by its design. SI units.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CoilSpring {
    /// Young's modulus E \[Pa\].
    pub e: f64,
    /// Shear modulus G \[Pa\].
    pub g: f64,
    /// Wire diameter d \[m\].
    pub d: f64,
    /// Mean coil diameter D \[m\].
    pub dm: f64,
    /// Number of active coils n [-].
    pub n: f64,
    /// Loaded (working) height H \[m\].
    pub h: f64,
}

/// Angular stiffness of the pad under the spring end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum PadStiffness {
    /// No tilting: the closed-form γ_p → ∞ limit of eq. (3) (fixed-end spring).
    Fixed,
    /// A linear pad of angular stiffness γ_p [N·m/rad], γ_p ≥ 0 (0 = free tilting).
    Angular(f64),
}

/// A lateral stiffness from eq. (3), with the negative (laterally unstable) regime flagged.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct LateralStiffness {
    /// Lateral stiffness k_x [N/m]; may be negative.
    pub k: f64,
    /// `true` when `k < 0`: the assembly alone would not return to the centre.
    pub negative: bool,
}

impl CoilSpring {
    /// A spring from its design; every value must be finite and positive, the Poisson ratio
    /// E/(2G) − 1 must lie in (−1, 0.5] (E ≤ 3G), the wire must be thinner than the coil
    /// (d < D) and the active coils must not touch (H > n·d).
    pub fn new(e: f64, g: f64, d: f64, dm: f64, n: f64, h: f64) -> Result<Self, SuspensionError> {
        let s = Self { e, g, d, dm, n, h };
        s.validate()?;
        Ok(s)
    }

    /// Checks the rules of [`CoilSpring::new`] on a spring built field by field.
    pub fn validate(&self) -> Result<(), SuspensionError> {
        let s = self;
        for (q, v) in [
            (param::SPRING_E, s.e),
            (param::SPRING_G, s.g),
            (param::SPRING_WIRE_D, s.d),
            (param::SPRING_COIL_D, s.dm),
            (param::SPRING_N, s.n),
            (param::SPRING_H, s.h),
        ] {
            positive(q, v)?;
        }
        if s.e > 3.0 * s.g {
            return Err(SuspensionError::Invalid {
                quantity: param::SPRING_E,
                value: s.e,
                rule: "must not exceed 3·G (Poisson ratio E/(2G) − 1 ≤ 0.5)",
            });
        }
        if s.d >= s.dm {
            return Err(SuspensionError::Invalid {
                quantity: param::SPRING_WIRE_D,
                value: s.d,
                rule: "must be smaller than the mean coil diameter D",
            });
        }
        if s.h <= s.n * s.d {
            return Err(SuspensionError::Invalid {
                quantity: param::SPRING_H,
                value: s.h,
                rule: "must exceed the solid height of the active coils n·d",
            });
        }
        Ok(())
    }

    /// Axial stiffness k_z = G·d⁴/(8·n·D³) [N/m].
    pub fn axial_stiffness(&self) -> f64 {
        self.g * self.d.powi(4) / (8.0 * self.n * self.dm.powi(3))
    }

    /// Gross bending stiffness of the equivalent column B = 2·E·G·d⁴·H/(32·n·D·(2G + E))
    /// [N·m²].
    pub fn bending_stiffness(&self) -> f64 {
        2.0 * self.e * self.g * self.d.powi(4) * self.h
            / (32.0 * self.n * self.dm * (2.0 * self.g + self.e))
    }

    /// Gross shear stiffness of the equivalent column S = E·d⁴·H/(8·n·D³) \[N\].
    pub fn shear_stiffness(&self) -> f64 {
        self.e * self.d.powi(4) * self.h / (8.0 * self.n * self.dm.powi(3))
    }

    /// The constant k of eq. (4) [1/m] at the vertical load `fz` \[N\].
    pub fn k_constant(&self, fz: f64) -> Result<f64, SuspensionError> {
        Ok(self.column(fz)?.kh / self.h)
    }

    /// Lateral stiffness of the spring on a pad, eq. (3) with (4), at vertical load `fz` \[N\].
    pub fn lateral_stiffness(
        &self,
        fz: f64,
        pad: PadStiffness,
    ) -> Result<LateralStiffness, SuspensionError> {
        let col = self.column(fz)?;
        let k = match pad {
            PadStiffness::Fixed => col.fixed_stiffness(),
            PadStiffness::Angular(g) => {
                let gamma = non_negative("pad angular stiffness γ_p [N·m/rad]", g)?;
                let k = col.pad_stiffness(gamma);
                if !k.is_finite() {
                    return Err(SuspensionError::Singular { fz, gamma });
                }
                k
            }
        };
        Ok(LateralStiffness {
            k,
            negative: k < 0.0,
        })
    }

    /// Tilt of a linear pad of angular stiffness `gamma` [N·m/rad] per unit lateral
    /// deformation in its tilting direction, θ/Δ [rad/m], at vertical load `fz` \[N\]: the end
    /// rotation of the beam-column behind eq. (3),
    /// θ/Δ = (σ(y)²/2)/(H·(φ(x) + r·σ(y)·φ(y)/4)) (symbols in the module documentation).
    pub fn pad_tilt_ratio(&self, fz: f64, gamma: f64) -> Result<f64, SuspensionError> {
        let gamma = non_negative("pad angular stiffness γ_p [N·m/rad]", gamma)?;
        let (a, b, c) = self.column(fz)?.tilt_coefficients();
        Ok(a / (b + c * gamma))
    }

    /// The spring as a loaded column at `fz` \[N\]: all trigonometry of eq. (3) done once, so
    /// that stiffness and tilt for any pad stiffness are a few multiplications.
    pub(crate) fn column(&self, fz: f64) -> Result<Column, SuspensionError> {
        self.stiffnesses().column(fz)
    }

    /// The load-independent stiffnesses the loaded column starts from.
    pub(crate) fn stiffnesses(&self) -> Stiffnesses {
        Stiffnesses {
            b: self.bending_stiffness(),
            s: self.shear_stiffness(),
            h: self.h,
        }
    }
}

/// Bending stiffness B \[N·m²\], shear stiffness S \[N\] and height H \[m\] of a spring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Stiffnesses {
    b: f64,
    s: f64,
    h: f64,
}

impl Stiffnesses {
    /// [`CoilSpring::column`] of the spring with these stiffnesses.
    pub(crate) fn column(&self, fz: f64) -> Result<Column, SuspensionError> {
        let fz = non_negative("vertical load F_z [N]", fz)?;
        let (b, s, h) = (self.b, self.s, self.h);
        if fz >= s {
            return Err(SuspensionError::LoadAboveShear { fz, s });
        }
        let b_eff = b * (1.0 - fz / s);
        let x = (fz / b_eff).sqrt() * h;
        if x >= PI {
            return Err(SuspensionError::Buckling { fz, kh: x });
        }
        let y = 0.5 * x;
        let (sy, cy) = y.sin_cos();
        let cos_x = 1.0 - 2.0 * sy * sy;
        let sig_y = if y < 1e-4 { 1.0 - y * y / 6.0 } else { sy / y };
        let sig_x = sig_y * cy; // sin x / x = (2 sin y cos y)/(2y)
        let half_sig_y2 = 0.5 * sig_y * sig_y;
        let (phi_x, phi_y) = (phi(x, sig_x, cos_x), phi(y, sig_y, cy));
        let (n0, n1) = (phi_x, phi_x * sig_x + half_sig_y2 * (half_sig_y2 - sig_x));
        let (h3_b, h_s) = (h * h * h / b_eff, h / s);
        Ok(Column {
            pad_coefficients: [
                cos_x,
                sig_x,
                h3_b * n0 + h_s * cos_x,
                h3_b * n1 + h_s * sig_x,
            ],
            h,
            kh: x,
            h3_b,
            h_s,
            h_b: h / b_eff,
            cos_y: cy,
            sig_y,
            phi_x,
            phi_y,
        })
    }
}

/// The spring of eq. (3) at one vertical load (see the module documentation for symbols).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Column {
    /// [d₀, d₁, c₀, c₁] of [`Column::pad_stiffness`].
    pad_coefficients: [f64; 4],
    h: f64,
    kh: f64,
    h3_b: f64,
    h_s: f64,
    h_b: f64,
    cos_y: f64,
    sig_y: f64,
    phi_x: f64,
    phi_y: f64,
}

impl Column {
    /// Eq. (3) in its γ_p → ∞ closed form (fixed-end spring) [N/m].
    pub(crate) fn fixed_stiffness(&self) -> f64 {
        let (n, d) = (0.25 * self.phi_y, self.cos_y);
        d / (self.h3_b * n + self.h_s * d)
    }

    /// Eq. (3) for a linear pad of angular stiffness `gamma` ≥ 0 [N·m/rad], in [N/m]: with
    /// N = n₀ + r·n₁ and D = d₀ + r·d₁ (r = γ_p·H/B') it is the ratio of two linear functions
    /// of γ_p, k = (d₀ + r·d₁)/(c₀ + r·c₁). Infinite (or NaN) only where the total compliance
    /// vanishes; callers check.
    pub(crate) fn pad_stiffness(&self, gamma: f64) -> f64 {
        let [d0, d1, c0, c1] = self.pad_coefficients;
        let r = gamma * self.h_b;
        (d0 + r * d1) / (c0 + r * c1)
    }

    /// Tilt of the pad per unit lateral deformation, θ/Δ [rad/m], for a linear pad `gamma`,
    /// from the same beam-column as eq. (3): θ/Δ = (σ(y)²/2)/(H·(φ(x) + r·σ(y)·φ(y)/4)).
    /// Returned as (a, b, c) with θ/Δ = a/(b + c·γ_p), all > 0 for kH < π.
    pub(crate) fn tilt_coefficients(&self) -> (f64, f64, f64) {
        let a = 0.5 * self.sig_y * self.sig_y / self.h;
        (a, self.phi_x, 0.25 * self.h_b * self.sig_y * self.phi_y)
    }
}

/// φ(u) = (σ(u) − cos u)/u² from σ(u) = sin u / u and cos u, summed as its series below
/// u = 0.1 where the difference cancels (relative error below 1e-13 on either side).
fn phi(u: f64, sig: f64, cos: f64) -> f64 {
    if u < 0.1 {
        let u2 = u * u;
        1.0 / 3.0 - u2 / 30.0 + u2 * u2 / 840.0 - u2 * u2 * u2 / 45360.0
    } else {
        (sig - cos) / (u * u)
    }
}
