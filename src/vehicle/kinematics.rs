//! Kinematics in the track-following frames.
//!
//! Every body with translational DOFs has its own reference frame: the frame of
//! [`crate::track::frame`] at its station `s + X` (all frames move at the same speed `v`). Its
//! coordinates are small displacements from the nominal position in that frame, and its
//! rotations small angles (linearised rotation matrix `I + [θ×]`).
//!
//! A force element joins a point of body A to a point of body B. It is evaluated in B's
//! frame: A's point is carried over with a [`Link`], the relative pose of the two frames —
//! lateral offset of the centre line (versine) `V`, heading difference `Δψ_t`, cant-angle
//! difference `Δφ_t` and their rates. Small-angle simplifications of the link: the frames'
//! relative rotation is linearised, and `V` is integrated from the headings with Simpson's rule
//! (exact for a clothoid, whose heading is quadratic in `s`).

use nalgebra::Vector3;

use crate::track::TrackPoint;

/// Position and velocity of a point, in one frame \[m, m/s\].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct PointMotion {
    /// Position relative to the frame origin (centre line at rail level) \[m\].
    pub p: Vector3<f64>,
    /// Velocity relative to the frame \[m/s\].
    pub v: Vector3<f64>,
}

/// Pose of a rigid body in its frame: translation of the centre of gravity from its
/// nominal position, small rotation angles, and their rates.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct BodyMotion {
    /// `[x, y, z]` \[m\].
    pub q: Vector3<f64>,
    /// `[roll, pitch, yaw]` \[rad\].
    pub r: Vector3<f64>,
    /// Translational velocity \[m/s\].
    pub dq: Vector3<f64>,
    /// Angular velocity \[rad/s\].
    pub dr: Vector3<f64>,
    /// Nominal height of the centre of gravity above rail \[m\].
    pub height: f64,
}

impl BodyMotion {
    /// Position of the centre of gravity relative to the frame origin \[m\].
    pub fn centre(&self) -> Vector3<f64> {
        Vector3::new(self.q.x, self.q.y, self.height + self.q.z)
    }

    /// Motion of the body point at offset `r` \[m\] from the centre of gravity (body axes):
    /// `p = c + r + θ×r`, `v = q̇ + θ̇×r`.
    pub fn point(&self, r: &Vector3<f64>) -> PointMotion {
        PointMotion {
            p: self.centre() + r + self.r.cross(r),
            v: self.dq + self.dr.cross(r),
        }
    }
}

/// Pose of frame B relative to frame A (B's station `d` \[m\] ahead of A's).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Link {
    /// Station distance `d = X_B − X_A` \[m\].
    pub d: f64,
    /// Lateral position of the centre line at B in frame A (versine) \[m\].
    pub versine: f64,
    /// Heading difference `ψ_t(B) − ψ_t(A)` \[rad\].
    pub dpsi: f64,
    /// Cant-angle difference `φ_t(B) − φ_t(A)` \[rad\].
    pub dphi: f64,
    /// Rates of `versine`, `dpsi`, `dphi` at speed `v`.
    pub rates: [f64; 3],
}

impl Link {
    /// From the track points at A, halfway, and at B, `d` \[m\] apart, at speed `v` \[m/s\].
    pub fn new(a: &TrackPoint, mid: &TrackPoint, b: &TrackPoint, d: f64, v: f64) -> Self {
        let dpsi = b.heading - a.heading;
        let dmid = mid.heading - a.heading;
        // V = ∫₀^d (ψ(u) − ψ_A) du by Simpson; dV/dt = v·∫₀^d (κ(u) − κ_A) du likewise.
        let versine = d / 6.0 * (4.0 * dmid + dpsi);
        let dk = b.curvature - a.curvature;
        let dk_mid = mid.curvature - a.curvature;
        Self {
            d,
            versine,
            dpsi,
            dphi: b.cant_angle - a.cant_angle,
            rates: [
                v * d / 6.0 * (4.0 * dk_mid + dk),
                v * dk,
                v * (b.cant_angle_rate - a.cant_angle_rate),
            ],
        }
    }

    /// Small rotation of B's axes relative to A's, `Δθ = (Δφ_t, 0, Δψ_t)` \[rad\].
    pub fn rotation(&self) -> Vector3<f64> {
        Vector3::new(self.dphi, 0.0, self.dpsi)
    }

    /// Its rate \[rad/s\].
    pub fn rotation_rate(&self) -> Vector3<f64> {
        Vector3::new(self.rates[2], 0.0, self.rates[1])
    }

    /// A point's motion given in frame A, expressed in frame B: relative to B's origin `o`,
    /// `r = p − o` and `u = v − ȯ` turned back by the heading difference about z and the cant
    /// difference about x, linearised: `p_B = r − Δθ×r`, `v_B = u − Δθ×u − Δθ̇×r` with
    /// `Δθ = (Δφ_t, 0, Δψ_t)`. Written out by components: the cross products with their zero
    /// components cost three times the operations, and their sums round differently (the
    /// step-size control carries a change in the last bit on to the results).
    pub fn to_b(&self, m: &PointMotion) -> PointMotion {
        let (ps, ph) = (self.dpsi, self.dphi);
        let [dv, dps, dph] = self.rates;
        let r = m.p - Vector3::new(self.d, self.versine, 0.0);
        let (x, y, z) = (r.x, r.y, r.z);
        let (vx, vy, vz) = (m.v.x, m.v.y - dv, m.v.z);
        PointMotion {
            p: Vector3::new(x + ps * y, y - ps * x + ph * z, z - ph * y),
            v: Vector3::new(
                vx + ps * vy + dps * y,
                vy - ps * vx - dps * x + ph * vz + dph * z,
                vz - ph * vy - dph * y,
            ),
        }
    }

    /// A vector given in frame B's axes, expressed in frame A's axes: `f + Δθ×f`, by
    /// components as in [`Link::to_b`].
    pub fn vector_to_a(&self, f: &Vector3<f64>) -> Vector3<f64> {
        let (ps, ph) = (self.dpsi, self.dphi);
        Vector3::new(f.x - ps * f.y, f.y + ps * f.x - ph * f.z, f.z + ph * f.y)
    }

    /// Rotation angles `[roll, pitch, yaw]` given relative to frame A, relative to frame B.
    pub fn angles_to_b(&self, r: &Vector3<f64>) -> Vector3<f64> {
        r - self.rotation()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::track::{Track, TrackParams};

    #[test]
    fn versine_of_an_arc_is_kappa_d2_over_2() {
        let track = Track::new(TrackParams::curve_300m()).unwrap();
        let s = track.arc_range().start + 20.0;
        let d = 4.35;
        let at = |s: f64| track.at(s).unwrap();
        let l = Link::new(&at(s), &at(s + d / 2.0), &at(s + d), d, 20.0);
        // Right-hand curve: κ = −1/300, the centre line ahead lies to the right.
        assert!((l.versine + d * d / 600.0).abs() < 1e-12);
        assert!((l.dpsi + d / 300.0).abs() < 1e-12);
        assert!(l.rates.iter().all(|r| r.abs() < 1e-12));
    }

    #[test]
    fn versine_in_the_transition_matches_the_plan_position() {
        // Plan positions are independent (Fresnel series); compare the lateral offset of B's
        // centre line in A's frame.
        let track = Track::new(TrackParams::curve_300m()).unwrap();
        let s = 140.0;
        let d = 4.35;
        let at = |s: f64| track.at(s).unwrap();
        let l = Link::new(&at(s), &at(s + d / 2.0), &at(s + d), d, 20.0);
        let (xa, ya) = track.position(s).unwrap();
        let (xb, yb) = track.position(s + d).unwrap();
        let h = at(s).heading;
        let lateral = -(xb - xa) * h.sin() + (yb - ya) * h.cos();
        assert!(
            (l.versine - lateral).abs() < 1e-6,
            "{} vs {lateral}",
            l.versine
        );
    }

    #[test]
    fn link_rates_are_the_time_derivatives() {
        // Central differences along s (ds = v·dt) in the entry transition, independent of
        // the closed-form rates.
        let track = Track::new(TrackParams::curve_300m()).unwrap();
        let (d, v, h) = (4.35, 20.0, 1e-3);
        let at = |s: f64| track.at(s).unwrap();
        let link = |s: f64| Link::new(&at(s), &at(s + d / 2.0), &at(s + d), d, v);
        let s = 150.0;
        let (lp, lm, l) = (link(s + h), link(s - h), link(s));
        let fd = [
            (lp.versine - lm.versine) / (2.0 * h) * v,
            (lp.dpsi - lm.dpsi) / (2.0 * h) * v,
            (lp.dphi - lm.dphi) / (2.0 * h) * v,
        ];
        for k in 0..3 {
            assert!(
                (fd[k] - l.rates[k]).abs() < 1e-6 * (1.0 + l.rates[k].abs()),
                "{k}: {fd:?} vs {:?}",
                l.rates
            );
        }
        assert!(l.rates[0].abs() > 1e-4 && l.rates[1].abs() > 1e-4);
    }

    #[test]
    fn a_point_fixed_in_space_keeps_its_place() {
        // A point on B's centre line at rail level in frame A is B's origin.
        let l = Link {
            d: 4.0,
            versine: 0.03,
            dpsi: 0.014,
            dphi: 0.01,
            rates: [0.0; 3],
        };
        let m = PointMotion {
            p: Vector3::new(4.0, 0.03, 0.0),
            v: Vector3::zeros(),
        };
        let b = l.to_b(&m);
        assert!(b.p.amax() < 1e-15, "{:?}", b.p);
        // Vectors: round trip to first order.
        let fa = l.vector_to_a(&Vector3::new(1.0, 2.0, 3.0));
        assert!((fa[1] - (2.0 + 0.014 - 0.03)).abs() < 1e-15);
    }
}
