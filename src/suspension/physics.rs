//! The physics default of the characteristic of eq. (5): the spring of eq. (3) on a
//! progressive tilting pad.
//!
//! * **Pad.** Angular characteristic M(θ) = γ_p·θ + γ_3·θ³ (progressive for γ_3 > 0), tangent
//!   stiffness γ_t(θ) = γ_p + 3·γ_3·θ². With γ_3 = 0 the pad is linear.
//! * **0° (the direction in which the pad lets the end coil tilt).** Eq. (3) with the pad's
//!   tangent stiffness γ_t at the tilt θ that the deformation produces (incremental
//!   linearisation). The tilt is that of the beam-column behind eq. (3),
//!   θ = Δ·a/(b + c·γ_t(θ)) ([`CoilSpring::pad_tilt_ratio`] gives a/(b + c·γ)): a cubic in θ,
//!   solved by Newton's method from the linear-pad tilt, which converges monotonically.
//!   With γ_3 = 0 this is eq. (3) with γ_p exactly.
//! * **90° (no tilting).** The fixed-end spring, the closed-form γ_p → ∞ limit of eq. (3).
//! * **In between.** k(β_p) = k_0(F_z, Δ·|cos β_p|)·cos²β_p + k_90(F_z)·sin²β_p: the pad tilts
//!   with the component of the deformation along its tilting direction only. The rule is
//!   symmetric, k(β) = k(−β) = k(180° − β).
//! * A disabled pad gives the fixed-end spring in every direction.
//!
//! # Force, eq. (11)
//! With u = Δ·|cos β_p|, F_Δ = |cos β_p|·∫₀^u k_0 du' + k_90·sin²β_p·Δ. The remaining integral
//! is taken over the tilt instead of the deformation (u' = θ·(b + c·γ_p + 3c·γ_3·θ²)/a, so
//! du'/dθ = (b + c·γ_p + 9c·γ_3·θ²)/a is a polynomial) by 8-point Gauss–Legendre: one Newton
//! solve per force, none per node. A linear pad or none makes the force exactly k·Δ. Against
//! a 4000-panel Simpson rule in Δ the error stays below 1e-10·Δ·max|k| for F_z = 40…110 kN and
//! Δ ≤ 60 mm (test `quadrature_accuracy`).

use super::characteristic::{Characteristic, ForceK, PadParams, Query};
use super::error::{finite, non_negative, SuspensionError};
use super::grid::Grid;
use super::spring::{CoilSpring, Column, Stiffnesses};

/// Gauss–Legendre nodes on [0, 1] and weights (8 points).
const GL8: [(f64, f64); 8] = [
    (0.019_855_071_751_231_86, 0.050_614_268_145_188_09),
    (0.101_666_761_293_186_58, 0.111_190_517_226_687_23),
    (0.237_233_795_041_835_5, 0.156_853_322_938_943_7),
    (0.408_282_678_752_175_1, 0.181_341_891_689_181),
    (0.591_717_321_247_825, 0.181_341_891_689_181),
    (0.762_766_204_958_164_5, 0.156_853_322_938_943_7),
    (0.898_333_238_706_813_5, 0.111_190_517_226_687_23),
    (0.980_144_928_248_768_2, 0.050_614_268_145_188_09),
];

/// The physics default: eq. (3) for the spring on a (progressive) pad, see the module docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PhysicsCharacteristic {
    spring: CoilSpring,
    /// The spring's load-independent stiffnesses.
    stiffnesses: Stiffnesses,
    pad: PadParams,
}

/// The spring at one load with its fixed-end stiffness and pad tilt coefficients.
struct Loaded {
    fz: f64,
    col: Column,
    k90: f64,
    /// Tilt equation θ·(lin + cub·θ²) = a·u with lin = b + c·γ_p, cub = 3c·γ_3.
    a: f64,
    lin: f64,
    cub: f64,
}

impl PhysicsCharacteristic {
    /// The characteristic of `spring` on `pad`; both are validated.
    pub fn new(spring: CoilSpring, pad: PadParams) -> Result<Self, SuspensionError> {
        spring.validate()?;
        pad.validate()?;
        Ok(Self {
            spring,
            stiffnesses: spring.stiffnesses(),
            pad,
        })
    }

    fn load(&self, fz: f64) -> Result<Loaded, SuspensionError> {
        let col = self.stiffnesses.column(fz)?;
        let (a, b, c) = col.tilt_coefficients();
        let k90 = col.fixed_stiffness();
        Ok(Loaded {
            fz,
            col,
            k90,
            a,
            lin: b + c * self.pad.gamma,
            cub: 3.0 * c * self.pad.gamma3,
        })
    }

    /// Tilt θ \[rad\] at deformation `u` ≥ 0 along the pad's tilting direction: root of
    /// θ·(lin + cub·θ²) = a·u by Newton's method from θ₀/(1 + cub·θ₀²/lin), θ₀ = a·u/lin the
    /// linear tilt. θ₀ bounds the root from above, so the start bounds it from below, within
    /// about 2·(cub·θ₀²/lin)² relative; the function is convex for θ > 0, so from the first
    /// iterate on the iterates fall monotonically.
    fn tilt(l: &Loaded, u: f64) -> f64 {
        let rhs = l.a * u;
        let linear = rhs / l.lin;
        if l.cub == 0.0 {
            return linear;
        }
        let mut th = linear / (1.0 + l.cub * linear * linear / l.lin);
        for _ in 0..60 {
            let step = (th * (l.lin + l.cub * th * th) - rhs) / (l.lin + 3.0 * l.cub * th * th);
            th -= step;
            if step.abs() <= 1e-15 * th {
                break;
            }
        }
        th
    }

    /// k_0 at tilt θ: eq. (3) with the pad's tangent stiffness there.
    fn k0_at_tilt(&self, l: &Loaded, th: f64) -> f64 {
        l.col
            .pad_stiffness(self.pad.gamma + 3.0 * self.pad.gamma3 * th * th)
    }

    /// (F_Δ, k) at Δ for the loaded spring in the direction `c` = |cos β_p|.
    fn force_loaded(&self, l: &Loaded, c: f64, delta: f64) -> Result<(f64, f64), SuspensionError> {
        non_negative("deformation Δ [m]", delta)?;
        if !self.pad.enabled {
            return Ok((l.k90 * delta, l.k90));
        }
        let (c2, s2) = (c * c, 1.0 - c * c);
        let u = delta * c;
        let th_end = Self::tilt(l, u);
        let k = self.k0_at_tilt(l, th_end) * c2 + l.k90 * s2;
        let f = if self.pad.gamma3 == 0.0 || u == 0.0 {
            k * delta // k does not depend on Δ
        } else {
            let mut f0 = 0.0;
            for (t, w) in GL8 {
                let th = t * th_end;
                f0 += w * self.k0_at_tilt(l, th) * (l.lin + 3.0 * l.cub * th * th);
            }
            c * f0 * th_end / l.a + l.k90 * s2 * delta
        };
        if f.is_finite() && k.is_finite() {
            Ok((f, k))
        } else {
            Err(SuspensionError::Singular {
                fz: l.fz,
                gamma: self.pad.gamma,
            })
        }
    }
}

impl Characteristic for PhysicsCharacteristic {
    fn try_k(&self, fz: f64, beta_p: f64, delta: f64) -> Result<f64, SuspensionError> {
        Ok(self.force(fz, beta_p, delta)?.1)
    }

    fn force(&self, fz: f64, beta_p: f64, delta: f64) -> Result<ForceK, SuspensionError> {
        let c = finite("pad direction β_p [rad]", beta_p)?.cos().abs();
        self.force_loaded(&self.load(fz)?, c, delta)
    }

    fn force_along(
        &self,
        fz: f64,
        [c, s]: [f64; 2],
        delta: f64,
    ) -> Result<ForceK, SuspensionError> {
        finite("pad direction cos β_p", c)?;
        finite("pad direction sin β_p", s)?;
        self.force_loaded(&self.load(fz)?, c.abs(), delta)
    }

    fn forces_at(&self, fz: f64, q: &[Query], out: &mut [ForceK]) -> Result<(), SuspensionError> {
        let l = self.load(fz)?;
        for (o, &(b, d)) in out.iter_mut().zip(q) {
            let c = finite("pad direction β_p [rad]", b)?.cos().abs();
            *o = self.force_loaded(&l, c, d)?;
        }
        Ok(())
    }

    /// F_z every 5 kN from 5 kN up to 150 kN or the last load eq. (3) accepts, β_p every 5°,
    /// Δ every 2.5 mm up to 60 mm.
    fn grid(&self) -> Grid {
        let fz = (1..=30)
            .map(|i| 5.0e3 * f64::from(i))
            .take_while(|&f| self.spring.column(f).is_ok())
            .collect();
        Grid {
            fz,
            beta_deg: (0..=18).map(|i| 5.0 * f64::from(i)).collect(),
            delta: (0..=24).map(|i| 2.5e-3 * f64::from(i)).collect(),
        }
    }
}
