//! The directional, deformation-dependent lateral characteristic k_Δ(F_z, β_p, Δ) of a
//! spring/pad assembly, eq. (5), and the force along the deformation, eq. (11), behind one
//! trait with two sources: [`super::PhysicsCharacteristic`] (eq. 3 on a progressive pad) and
//! [`super::TableCharacteristic`] (a measured table).

use super::error::{non_negative, param, SuspensionError};
use super::grid::Grid;

/// Parameters of the tilting rubber-metal pad under each spring.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PadParams {
    /// `false`: no pad, the spring end is fixed (fixed-end spring in every direction).
    pub enabled: bool,
    /// Angular stiffness at zero tilt γ_p [N·m/rad], ≥ 0.
    pub gamma: f64,
    /// Cubic coefficient γ_3 of M(θ) = γ_p·θ + γ_3·θ³ [N·m/rad³], ≥ 0; 0 = linear pad.
    pub gamma3: f64,
}

impl PadParams {
    /// Checks that both stiffness values are finite and not negative.
    pub fn validate(&self) -> Result<(), SuspensionError> {
        non_negative(param::PAD_GAMMA, self.gamma)?;
        non_negative(param::PAD_GAMMA3, self.gamma3)?;
        Ok(())
    }
}

/// One query of [`Characteristic::forces_at`]: (β_p \[rad\], Δ \[m\]).
pub type Query = (f64, f64);

/// The answer of [`Characteristic::force`]: (F_Δ \[N\], tangent stiffness k [N/m]).
pub type ForceK = (f64, f64);

/// The lateral characteristic k_Δ(F_z, β_p, Δ) of one spring/pad assembly, eq. (5).
///
/// Arguments: vertical load `fz` \[N\], direction of the deformation relative to the pad's
/// tilting direction `beta_p` \[rad\], deformation magnitude `delta` ≥ 0 \[m\].
pub trait Characteristic: Send + Sync {
    /// Tangent lateral stiffness [N/m], unchecked: outside the domain that
    /// [`Characteristic::try_k`] accepts the value is NaN; use `try_k` to learn why.
    fn k(&self, fz: f64, beta_p: f64, delta: f64) -> f64 {
        self.try_k(fz, beta_p, delta).unwrap_or(f64::NAN)
    }

    /// Tangent lateral stiffness [N/m], or the error naming the input out of its domain.
    fn try_k(&self, fz: f64, beta_p: f64, delta: f64) -> Result<f64, SuspensionError>;

    /// Eq. (11): the force along the deformation F_Δ = ∫₀^Δ k dδ \[N\] and the tangent
    /// stiffness at Δ [N/m].
    fn force(&self, fz: f64, beta_p: f64, delta: f64) -> Result<ForceK, SuspensionError>;

    /// [`Characteristic::force`] in the direction given as `(cos β_p, sin β_p)`, which
    /// sources that need only the cosine (the physics) use without forming the angle.
    fn force_along(
        &self,
        fz: f64,
        [c, s]: [f64; 2],
        delta: f64,
    ) -> Result<ForceK, SuspensionError> {
        self.force(fz, s.atan2(c), delta)
    }

    /// [`Characteristic::force`] for several queries `q` at one vertical load, into `out`
    /// (`out[i]` for `q[i]`; extra entries of `out` are left alone). Sources override it to
    /// share the work that depends on the load only.
    fn forces_at(&self, fz: f64, q: &[Query], out: &mut [ForceK]) -> Result<(), SuspensionError> {
        for (o, &(b, d)) in out.iter_mut().zip(q) {
            *o = self.force(fz, b, d)?;
        }
        Ok(())
    }

    /// The grid on which [`super::BogieSecondary::write_table`] writes this characteristic.
    fn grid(&self) -> Grid;
}
