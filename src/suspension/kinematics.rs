//! Assembly kinematics, eq. (6)–(10): from the bogie frame's pose relative to the body to the
//! spring-end positions, the horizontal deformation Δ_i and its direction φ_i.
//!
//! Body axes: x forward, y left, z up, origin at the bogie pivot. Assemblies i = 1…4 sit at
//! (+V_p, +E_p), (+V_p, −E_p), (−V_p, +E_p), (−V_p, −E_p) on both the body (eq. 6) and, in
//! the bogie frame's own axes, on the frame. The frame end is found by the exact rigid-body
//! transform; [`frame_end_eq7_8`] is the paper's analytic-geometry form of the same point.

use crate::rotation;

/// Pose of a bogie frame relative to the body at the pivot.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct BogiePose {
    /// Longitudinal displacement R_bfx \[m\].
    pub x: f64,
    /// Lateral displacement R_bfy \[m\].
    pub y: f64,
    /// Angle of bogie rotation (yaw) β \[rad\], positive anticlockwise seen from above.
    pub yaw: f64,
}

/// Signs (of x, of y) of assembly i = 1…4 (index 0…3).
pub const SIDES: [(f64, f64); 4] = [(1.0, 1.0), (1.0, -1.0), (-1.0, 1.0), (-1.0, -1.0)];

/// The two ends and the deformation of one assembly, body axes.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct AssemblyGeometry {
    /// Body end [x_bi, y_bi] \[m\], eq. (6).
    pub body: [f64; 2],
    /// Frame end [x_fi, y_fi] \[m\].
    pub frame: [f64; 2],
    /// Horizontal deformation Δ_i \[m\], eq. (9).
    pub delta: f64,
    /// Direction of the deformation as (cos φ_i, sin φ_i), φ_i from body x, eq. (10);
    /// (1, 0) at Δ = 0.
    pub direction: [f64; 2],
}

impl AssemblyGeometry {
    /// Direction of the deformation φ_i \[rad\] from body x, eq. (10) with atan2 (0 at
    /// Δ = 0).
    pub fn phi(&self) -> f64 {
        self.direction[1].atan2(self.direction[0])
    }
}

/// Body end of assembly `i` (0…3), eq. (6).
pub fn body_end(i: usize, vp: f64, ep: f64) -> [f64; 2] {
    let (sx, sy) = SIDES[i];
    [sx * vp, sy * ep]
}

/// Geometry of the four assemblies for `pose`, by the exact rigid-body transform
/// x_f = R + Rot(β)·p_i, deformation body end − frame end (eq. 9–10).
pub fn assemblies(pose: &BogiePose, vp: f64, ep: f64) -> [AssemblyGeometry; 4] {
    let (s, c) = rotation::sin_cos(pose.yaw);
    core::array::from_fn(|i| {
        let body = body_end(i, vp, ep);
        let frame = [
            pose.x + c * body[0] - s * body[1],
            pose.y + s * body[0] + c * body[1],
        ];
        let (dx, dy) = (body[0] - frame[0], body[1] - frame[1]);
        let delta = (dx * dx + dy * dy).sqrt();
        AssemblyGeometry {
            body,
            frame,
            delta,
            direction: if delta > 0.0 {
                [dx / delta, dy / delta]
            } else {
                [1.0, 0.0]
            },
        }
    })
}

/// The frame end of assembly `i` (0…3) by the paper's eq. (7)–(8), with the ± branches
/// resolved per assembly: (outer sign of eq. 7, sign before β, outer sign of eq. 8) =
/// (+,+,+), (+,−,−), (−,−,−), (−,+,+) for i = 1…4. Valid for V_p > 0 and |arctan(E_p/V_p) ± β|
/// < π/2 (the square root of eq. 7 returns |cos|).
pub fn frame_end_eq7_8(i: usize, pose: &BogiePose, vp: f64, ep: f64) -> [f64; 2] {
    const BRANCHES: [(f64, f64, f64); 4] = [
        (1.0, 1.0, 1.0),
        (1.0, -1.0, -1.0),
        (-1.0, -1.0, -1.0),
        (-1.0, 1.0, 1.0),
    ];
    let (s7, sb, s8) = BRANCHES[i];
    let t = ((ep / vp).atan() + sb * pose.yaw).tan();
    let x = pose.x + s7 * ((ep * ep + vp * vp) / (1.0 + t * t)).sqrt();
    let y = pose.y + s8 * t * (x - pose.x);
    [x, y]
}
