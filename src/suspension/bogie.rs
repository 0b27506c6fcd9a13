//! The secondary suspension of one bogie: four spring/pad assemblies, their forces (eq. 11)
//! and the resistance against bogie rotation (eq. 1–2 and 12).

use std::f64::consts::FRAC_PI_2;
use std::fmt;
use std::path::{Path, PathBuf};

use super::characteristic::{Characteristic, PadParams};
use super::error::{finite, non_negative, param, positive, SuspensionError};
use super::kinematics::{assemblies, AssemblyGeometry, BogiePose, SIDES};
use super::physics::PhysicsCharacteristic;
use super::spring::CoilSpring;
use super::table::{self, TableCharacteristic};
use crate::catalogue::Choice;

/// How the force of an assembly follows from its deformation.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ForceModel {
    /// The paper's model: the force acts along the deformation, F_Δ = ∫₀^Δ k_Δ dδ (eq. 11).
    #[default]
    Collinear,
    /// Force = stiffness tensor in pad axes × deformation: the components along the pad's 0°
    /// and 90° axes each follow eq. (11) with the characteristic at β_p = 0° and 90°, so force
    /// and deformation need not be collinear (and the force derives from a potential).
    Orthotropic,
}

impl ForceModel {
    /// The models by name (as `pad.model` names them).
    pub const CHOICES: [Choice<ForceModel>; 2] = [
        Choice {
            name: "collinear",
            doc: "force along the deformation, F = integral of k_Δ (eq. 11)",
            value: ForceModel::Collinear,
        },
        Choice {
            name: "orthotropic",
            doc: "components along the pad's 0° and 90° axes, each by eq. (11)",
            value: ForceModel::Orthotropic,
        },
    ];
}

/// Where the lateral characteristic k_Δ(F_z, β_p, Δ) comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum CharacteristicSource {
    /// Eq. (3) for the spring on its pad (see [`super::characteristic`]).
    Physics,
    /// A measured table in the CSV format of [`super::table`].
    Table(PathBuf),
}

/// Parameters of the secondary suspension of one bogie.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SecondaryParams {
    /// Lateral distance of the assemblies from the bogie's longitudinal axis E_p \[m\].
    pub ep: f64,
    /// Longitudinal distance of the assemblies from the bogie's lateral axis V_p \[m\].
    pub vp: f64,
    /// The coil spring (same for all four).
    pub spring: CoilSpring,
    /// The pad under each spring.
    pub pad: PadParams,
    /// Angle of each pad's tilting (0°) direction from body x \[rad\], assemblies 1…4.
    pub orientation: [f64; 4],
    /// Collinear (paper) or orthotropic force.
    pub model: ForceModel,
}

impl Default for SecondaryParams {
    /// The project's locomotive secondary (90 t Bo'Bo', 73 kN static load per spring):
    /// * E_p = 1.0 m: springs on the side-frames, about the bogie's half-width.
    /// * V_p = 0.2 m: two springs per side 0.4 m apart; V_p hardly moves curving (0–0.25 m).
    /// * Spring E = 206 GPa, G = 79.3 GPa (spring steel), d = 45 mm, D = 230 mm, 5 active
    ///   coils, H = 0.53 m: k_z = 668 kN/m (about 0.11 m static deflection at 73 kN, 1.5 Hz body
    ///   bounce), and a fixed-end lateral stiffness of about 0.2 MN/m at 73 kN, giving a
    ///   resistance against bogie rotation without pads (eq. 2) of about 0.8 MN·m/rad.
    /// * Pad γ_p = 16.5 kN·m/rad, a soft rubber tilting pad (some ten to a few tens of
    ///   kN·m/rad soften the resistance against bogie rotation on straight track as the paper
    ///   describes); γ_3 = γ_p/(3·0.05²): the tangent angular stiffness doubles at 50 mrad
    ///   tilt (a progressive rubber pad). Calibrated in the 300 m curve study (`cargo xtask
    ///   study`): γ_p sets the numbers at zero cant deficiency; 22 kN·m/rad gave
    ///   Y12(no pads) − Y12(pads) = 2.2 kN against the paper's 3.3 ± 1.0, 16.5 gives 2.45 with
    ///   Y12 − Y32 with pads at 1.6 kN (paper 2.3 ± 1.0); 15 kN·m/rad would push the latter
    ///   to 1.4 kN, near its lower limit.
    /// * Pads tilt longitudinally (orientation 0): low resistance against bogie rotation,
    ///   lateral suspension stiffness kept.
    /// * Collinear force, as in the paper.
    fn default() -> Self {
        let gamma = 16.5e3;
        Self {
            ep: 1.0,
            vp: 0.2,
            spring: CoilSpring {
                e: 206.0e9,
                g: 79.3e9,
                d: 0.045,
                dm: 0.23,
                n: 5.0,
                h: 0.53,
            },
            pad: PadParams {
                enabled: true,
                gamma,
                gamma3: gamma / (3.0 * 0.05 * 0.05),
            },
            orientation: [0.0; 4],
            model: ForceModel::Collinear,
        }
    }
}

/// State of one assembly after an evaluation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SpringState {
    /// Horizontal deformation Δ \[m\], eq. (9).
    pub delta: f64,
    /// Direction of the deformation as (cos φ, sin φ), φ from body x, eq. (10).
    pub direction: [f64; 2],
    /// The pad's tilting direction from body x \[rad\] (the assembly's orientation).
    pub orientation: f64,
    /// Tangent stiffness k_Δ(F_z, β_p, Δ) [N/m], eq. (5).
    pub k: f64,
    /// Force component along the deformation \[N\] (F_Δ of eq. 11 for the collinear model).
    pub f: f64,
    /// Force on the bogie frame, body x \[N\].
    pub fx: f64,
    /// Force on the bogie frame, body y \[N\].
    pub fy: f64,
}

impl SpringState {
    /// Direction of the deformation φ \[rad\] from body x, eq. (10) (0 at Δ = 0).
    pub fn phi(&self) -> f64 {
        self.direction[1].atan2(self.direction[0])
    }

    /// Direction relative to the pad β_p = φ − orientation \[rad\].
    pub fn beta_p(&self) -> f64 {
        self.phi() - self.orientation
    }
}

/// Result of one evaluation of a bogie's secondary suspension.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BogieForces {
    /// The four assemblies.
    pub springs: [SpringState; 4],
    /// Resultant force on the bogie frame, body x \[N\] (the body gets −fx).
    pub fx: f64,
    /// Resultant force on the bogie frame, body y \[N\] (the body gets −fy).
    pub fy: f64,
    /// Yaw moment on the bogie frame about its centre (the point at the pivot in the
    /// reference pose, now at (R_bfx, R_bfy)) [N·m].
    pub mz: f64,
    /// Yaw moment on the body about the pivot [N·m], such that the moments of all forces on
    /// bogie and body cancel (for the collinear model exactly the moment of −f at the body
    /// ends).
    pub mz_body: f64,
    /// Resistance against bogie rotation from the actual forces, eq. (12) [N·m/rad]:
    /// γ = E_p/β·Σ s_j·F_Δj·cos φ_j with s_j = +1 on the left (+E_p), −1 on the right (the
    /// paper's φ is measured per side). For |β| < 1e-6 rad the ratio is replaced by its
    /// limit, the derivative E_p·dΣ/dβ by a central difference over ±1e-6 rad at the same
    /// translation (equal to the limit where the sum vanishes at β = 0, e.g. straight track).
    /// Zero from [`BogieSecondary::forces`] (see [`BogieSecondary::resistances`]).
    pub gamma: f64,
    /// Linear estimate of eq. (2) [N·m/rad]: 2·k_x·E_p² with k_x the longitudinal stiffness
    /// at Δ = 0 of the springs of one side, i.e. E_p²·Σ_j k_Δ(F_zj, −orientation_j, 0).
    /// Zero from [`BogieSecondary::forces`].
    pub gamma_linear: f64,
}

/// Below this |β| \[rad\] eq. (12) is replaced by its derivative limit (see [`BogieForces`]).
pub const GAMMA_BETA_MIN: f64 = 1e-6;

/// The secondary suspension of one bogie (four assemblies) with its characteristic.
pub struct BogieSecondary {
    params: SecondaryParams,
    /// (cos, sin) of each assembly's orientation.
    orientation_cs: [[f64; 2]; 4],
    ch: Box<dyn Characteristic>,
}

impl fmt::Debug for BogieSecondary {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("BogieSecondary")
            .field("params", &self.params)
            .finish_non_exhaustive()
    }
}

impl BogieSecondary {
    /// Builds the suspension; validates the parameters and, for a table, loads the file.
    pub fn new(
        params: &SecondaryParams,
        source: CharacteristicSource,
    ) -> Result<Self, SuspensionError> {
        let ch: Box<dyn Characteristic> = match source {
            CharacteristicSource::Physics => {
                Box::new(PhysicsCharacteristic::new(params.spring, params.pad)?)
            }
            CharacteristicSource::Table(path) => Box::new(TableCharacteristic::load(&path)?),
        };
        Self::with_characteristic(params, ch)
    }

    /// Builds the suspension around any characteristic (the spring and pad parameters are
    /// then used only for validation).
    pub fn with_characteristic(
        params: &SecondaryParams,
        ch: Box<dyn Characteristic>,
    ) -> Result<Self, SuspensionError> {
        positive(param::EP, params.ep)?;
        non_negative(param::VP, params.vp)?;
        for (o, name) in params.orientation.iter().zip(param::PAD_ORIENTATION) {
            finite(name, *o)?;
        }
        params.spring.validate()?;
        params.pad.validate()?;
        Ok(Self {
            params: *params,
            orientation_cs: params.orientation.map(|o| {
                let (s, c) = o.sin_cos();
                [c, s]
            }),
            ch,
        })
    }

    /// The parameters in use.
    pub fn params(&self) -> &SecondaryParams {
        &self.params
    }

    /// The characteristic in use.
    pub fn characteristic(&self) -> &dyn Characteristic {
        &*self.ch
    }

    /// Forces of the four assemblies for the frame's `pose` relative to the body and the
    /// vertical loads `fz` \[N\] of assemblies 1…4, with the resistances against bogie
    /// rotation of eqs. (12) and (2). No heap allocation.
    pub fn evaluate(
        &self,
        pose: &BogiePose,
        fz: &[f64; 4],
    ) -> Result<BogieForces, SuspensionError> {
        let mut out = self.forces(pose, fz)?;
        (out.gamma, out.gamma_linear) = self.resistances(pose, fz, &out)?;
        Ok(out)
    }

    /// [`BogieSecondary::evaluate`] without the resistances (`gamma` and `gamma_linear` left
    /// zero): what the equations of motion need, about a third of the work where |β| is
    /// below [`GAMMA_BETA_MIN`]. No heap allocation.
    pub fn forces(&self, pose: &BogiePose, fz: &[f64; 4]) -> Result<BogieForces, SuspensionError> {
        finite("bogie displacement R_bfx [m]", pose.x)?;
        finite("bogie displacement R_bfy [m]", pose.y)?;
        finite("bogie rotation β [rad]", pose.yaw)?;
        let mut out = BogieForces::default();
        self.fill(pose, fz, &mut out)?;
        Ok(out)
    }

    /// The resistances against bogie rotation `(γ, γ_linear)` \[N·m/rad\] of eqs. (12) and
    /// (2) (see [`BogieForces`]) for `forces`, the result of [`BogieSecondary::forces`] at
    /// the same `pose` and `fz`.
    pub fn resistances(
        &self,
        pose: &BogiePose,
        fz: &[f64; 4],
        forces: &BogieForces,
    ) -> Result<(f64, f64), SuspensionError> {
        let ep = self.params.ep;
        let gamma = if pose.yaw.abs() >= GAMMA_BETA_MIN {
            ep * eq12_sum(&forces.springs) / pose.yaw
        } else {
            let h = GAMMA_BETA_MIN;
            let (mut plus, mut minus) = (BogieForces::default(), BogieForces::default());
            self.fill(&BogiePose { yaw: h, ..*pose }, fz, &mut plus)?;
            self.fill(&BogiePose { yaw: -h, ..*pose }, fz, &mut minus)?;
            ep * (eq12_sum(&plus.springs) - eq12_sum(&minus.springs)) / (2.0 * h)
        };
        // The longitudinal stiffness at Δ = 0 of each assembly, for eq. (2).
        let mut k_long = 0.0;
        for (&f, &o) in fz.iter().zip(&self.params.orientation) {
            k_long += self.ch.force(f, -o, 0.0)?.1;
        }
        Ok((gamma, ep * ep * k_long))
    }

    /// Everything of [`BogieForces`] but the resistances, into `out` (which starts at zero).
    fn fill(
        &self,
        pose: &BogiePose,
        fz: &[f64; 4],
        out: &mut BogieForces,
    ) -> Result<(), SuspensionError> {
        let geo = assemblies(pose, self.params.vp, self.params.ep);
        for (i, g) in geo.iter().enumerate() {
            let s = self.spring(i, g, fz[i])?;
            out.springs[i] = s;
            out.fx += s.fx;
            out.fy += s.fy;
            out.mz += (g.frame[0] - pose.x) * s.fy - (g.frame[1] - pose.y) * s.fx;
            out.mz_body -= g.frame[0] * s.fy - g.frame[1] * s.fx;
        }
        Ok(())
    }

    /// One assembly's state.
    fn spring(
        &self,
        i: usize,
        g: &AssemblyGeometry,
        fz: f64,
    ) -> Result<SpringState, SuspensionError> {
        let ([cp, sp], [co, so]) = (g.direction, self.orientation_cs[i]);
        let mut s = SpringState {
            delta: g.delta,
            direction: g.direction,
            orientation: self.params.orientation[i],
            ..SpringState::default()
        };
        match self.params.model {
            ForceModel::Collinear => {
                // (cos β_p, sin β_p) of β_p = φ − orientation.
                let pad = [cp * co + sp * so, sp * co - cp * so];
                let (f, k) = self.ch.force_along(fz, pad, g.delta)?;
                (s.f, s.k, s.fx, s.fy) = (f, k, f * cp, f * sp);
                Ok(s)
            }
            ForceModel::Orthotropic => {
                let (dx, dy) = (g.body[0] - g.frame[0], g.body[1] - g.frame[1]);
                let (d0, d90) = (dx * co + dy * so, dy * co - dx * so);
                let q = [
                    (0.0, d0.abs()),
                    (FRAC_PI_2, d90.abs()),
                    (s.beta_p(), g.delta),
                ];
                let mut r = [(0.0, 0.0); 3];
                self.ch.forces_at(fz, &q, &mut r)?;
                let (f0, f90) = (r[0].0.copysign(d0), r[1].0.copysign(d90));
                s.fx = f0 * co - f90 * so;
                s.fy = f0 * so + f90 * co;
                s.f = s.fx * cp + s.fy * sp;
                s.k = r[2].1;
                Ok(s)
            }
        }
    }

    /// Writes the characteristic in use as a CSV table that
    /// [`CharacteristicSource::Table`] reads back (format in [`super::table`]).
    pub fn write_table(&self, path: &Path) -> Result<(), SuspensionError> {
        table::write(&*self.ch, &self.ch.grid(), path)
    }
}

/// Σ_j s_j·F_Δj·cos φ_j of eq. (12) (s_j = side sign), using the longitudinal force.
fn eq12_sum(springs: &[SpringState; 4]) -> f64 {
    springs
        .iter()
        .zip(SIDES)
        .map(|(s, (_, side))| side * s.fx)
        .sum()
}
