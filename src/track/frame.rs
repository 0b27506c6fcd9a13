//! Kinematics of the reference frame that follows the designed track.
//!
//! The frame's origin runs along the centre line at rail level at speed `v = ds/dt`; its axes
//! are the track axes rolled by the cant: orientation `R = R_z(ψ)·R_x(φ_t)` (yaw, then roll
//! about the rolled x axis). The track has no gradient. Everything is exact — no small-angle
//! simplification — and expressed in the frame's own (cant-plane) axes:
//!
//! * angular velocity `ω = (φ̇_t, ψ̇·sin φ_t, ψ̇·cos φ_t)` with `ψ̇ = v·κ`, `φ̇_t = v·dφ_t/ds`;
//! * origin acceleration `a₀ = (v̇, v²κ·cos φ_t, −v²κ·sin φ_t)`;
//! * gravity `g = (0, −g·sin φ_t, −g·cos φ_t)`.
//!
//! A body at rest in the frame needs the specific support force `a₀ − g`, whose y component
//! `v²κ·cos φ_t + g·sin φ_t` equals `−direction·a_q` with the uncompensated lateral
//! acceleration `a_q` of [`super::cant`] (the rails push towards the curve centre): zero at
//! zero cant deficiency.

use nalgebra::Vector3;

use super::alignment::{Track, TrackPoint};
use super::cant::STANDARD_GRAVITY;
use super::error::TrackError;

/// Motion of the track-following frame at one instant, in frame axes (x forward, y left in the
/// cant plane, z normal to it).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameMotion {
    /// Yaw rate `ψ̇ = v·κ` [rad/s] about the vertical.
    pub yaw_rate: f64,
    /// Roll (cant) rate `φ̇_t = v·dφ_t/ds` [rad/s].
    pub roll_rate: f64,
    /// Angular velocity `ω` [rad/s].
    pub angular_velocity: Vector3<f64>,
    /// Angular acceleration `dω/dt` [rad/s²] (inside a section).
    pub angular_acceleration: Vector3<f64>,
    /// Acceleration of the origin `a₀` [m/s²].
    pub acceleration: Vector3<f64>,
    /// Gravity vector [m/s²].
    pub gravity: Vector3<f64>,
}

impl FrameMotion {
    /// Frame motion at the track point `p` for speed `v` [m/s] and `v̇` [m/s²].
    pub fn new(p: &TrackPoint, v: f64, v_dot: f64) -> Self {
        // The vertical and the level lateral direction in frame axes: u = R_x(φ_t)ᵀ·z =
        // (0, sin φ_t, cos φ_t) and n = u × x = (0, cos φ_t, −sin φ_t).
        let (sp, cp) = p.cant_angle_sin_cos;
        let x = Vector3::x();
        let up = Vector3::new(0.0, sp, cp);
        let lateral = up.cross(&x);
        let k = p.curvature;
        let dphi = p.cant_angle_rate;
        // ω = v·w(s) with w = φ'·x + κ·u; dω/dt = v̇·w + v²·dw/ds with du/ds = φ'·n.
        let w = x * dphi + up * k;
        let dw = x * p.cant_angle_rate2 + up * p.curvature_rate + lateral * k * dphi;
        Self {
            yaw_rate: v * k,
            roll_rate: v * dphi,
            angular_velocity: w * v,
            angular_acceleration: w * v_dot + dw * (v * v),
            acceleration: x * v_dot + lateral * (v * v * k),
            gravity: up * -STANDARD_GRAVITY,
        }
    }

    /// Specific force [m/s²] the supports must give a body at rest at the origin: `a₀ − g`.
    pub fn specific_force(&self) -> Vector3<f64> {
        self.acceleration - self.gravity
    }

    /// Absolute acceleration [m/s²] of a point at `r` \[m\] relative to the origin moving with
    /// `r_dot` [m/s] relative to the frame, minus its relative acceleration `r̈`:
    /// `a₀ + ω̇×r + ω×(ω×r) + 2ω×ṙ` (all in frame axes). Equations of motion in the frame
    /// then read `m·(r̈ + this) = F + m·g`.
    pub fn transport_acceleration(&self, r: &Vector3<f64>, r_dot: &Vector3<f64>) -> Vector3<f64> {
        let w = &self.angular_velocity;
        let euler = self.angular_acceleration.cross(r);
        let centripetal = w.cross(&w.cross(r));
        let coriolis = w.cross(r_dot);
        self.acceleration + euler + centripetal + coriolis * 2.0
    }
}

impl Track {
    /// Frame motion at distance `s` \[m\], speed `v` [m/s], acceleration `v_dot` [m/s²].
    pub fn frame_motion(&self, s: f64, v: f64, v_dot: f64) -> Result<FrameMotion, TrackError> {
        if !v.is_finite() {
            return Err(TrackError::InvalidParameter {
                name: "v",
                value: v,
                rule: "finite",
            });
        }
        if !v_dot.is_finite() {
            return Err(TrackError::InvalidParameter {
                name: "dv/dt",
                value: v_dot,
                rule: "finite",
            });
        }
        Ok(FrameMotion::new(&self.at(s)?, v, v_dot))
    }
}
