//! The Manchester contact benchmark, case A-2.2 (Shackleton & Iwnicki 2008, with the tangential
//! problem as the open CONTACT distribution defines it): an S1002 wheelset (r0 = 460 mm) on
//! 60E1 rails inclined 1:40, gauge 1435 mm, flange-back distance 1360 mm, shifted laterally by
//! y = 0 … 10 mm towards the right rail in 0.5 mm steps with yaw 2.4 mrad per mm of shift,
//! 10 kN vertical load on each wheel, μ = 0.30, G = 82 GPa, ν = 0.28, rolling at 2 m/s.
//!
//! The wheelset's vertical position and roll are solved for the two wheel loads and its spin
//! for a zero net moment about the axle (no traction), by Newton's method on the same contact
//! search and force functions the time integration uses ([`WheelRail::search`],
//! [`WheelRail::forces`]).
//!
//! # Conventions of the results (CONTACT's)
//! The shift `y` and the yaw are positive towards the right rail (the case turns the wheelset's
//! nose towards the rail it shifts to); in the track axes of [`WheelsetPose`] (y left, z up)
//! the pose is `y = −shift`, `yaw = −2.4 rad/m · shift`. Per wheel, `normal` is the normal
//! force and `fx`, `fs` the tangential forces **on the rail** in the contact plane: `fx` along
//! the track (forward), `fs` along the contact plane's lateral axis, which points to the right
//! of the track on both rails (it is the track's y-axis of CONTACT, y to the right and z down,
//! turned by the contact angle) — the rail-on-wheel forces of [`super::ContactForce`] with
//! `fx = −Fx` and `fs = +Fy` (its `t2 = n × x` is CONTACT's `−s`). Patches are summed; the
//! positions are those of the patch with the largest normal force.

use super::creep::CreepLaw;
use super::error::ContactError;
use super::geometry::{RailDisplacement, WheelsetPose};
use super::setup::{WheelRail, WheelRailSetup};
use super::wheelset::{Running, WheelsetForces, WheelsetRates};

/// Lateral shifts of the case: 0 … 10 mm in 0.5 mm.
pub const SHIFTS: usize = 21;
/// Step of the lateral shift \[m\].
pub const SHIFT_STEP: f64 = 0.5e-3;
/// Yaw per lateral shift \[rad/m\] (2.4 mrad per mm).
pub const YAW_PER_SHIFT: f64 = 2.4;
/// Vertical load on each wheel \[N\].
pub const WHEEL_LOAD: f64 = 10e3;
/// Rolling speed \[m/s\].
pub const SPEED: f64 = 2.0;
/// Shear modulus \[Pa\].
pub const SHEAR_MODULUS: f64 = 82e9;
/// Poisson ratio.
pub const POISSON_RATIO: f64 = 0.28;
/// Friction coefficient.
pub const FRICTION: f64 = 0.30;

/// The case's wheel–rail pair with creep law `law` (S1002 / 60E1 from the standards).
pub fn a22_setup(law: CreepLaw) -> WheelRailSetup {
    WheelRailSetup {
        wheel_radius: 0.46,
        young_modulus: 2.0 * SHEAR_MODULUS * (1.0 + POISSON_RATIO),
        poisson_ratio: POISSON_RATIO,
        friction: FRICTION,
        creep_law: law,
        ..WheelRailSetup::default()
    }
}

/// One wheel's result (SI units; forces in CONTACT's conventions, see the module docs).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct A22Wheel {
    /// Contact patches carrying load.
    pub patches: usize,
    /// Position on the wheel profile \[m\] (as [`super::ContactPoint::wheel_position`]).
    pub wheel_position: f64,
    /// Position on the rail profile \[m\] (as [`super::ContactPoint::rail_position`]).
    pub rail_position: f64,
    /// Contact angle \[rad\] (as [`super::ContactPoint::contact_angle`]).
    pub contact_angle: f64,
    /// Hertz semi-axes `[a, b]` \[m\] (as [`super::ContactPoint::semi_axes`]).
    pub semi_axes: [f64; 2],
    /// Normal force \[N\].
    pub normal: f64,
    /// Longitudinal tangential force on the rail \[N\].
    pub fx: f64,
    /// Lateral tangential force on the rail in the contact plane \[N\].
    pub fs: f64,
}

/// The solved case at one lateral shift.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct A22Point {
    /// Lateral shift towards the right rail \[m\].
    pub shift: f64,
    /// Solved pose (track axes of [`WheelsetPose`]).
    pub pose: WheelsetPose,
    /// Solved spin deviation from v/r0 \[rad/s\].
    pub spin_deviation: f64,
    /// `[right, left]`.
    pub wheels: [A22Wheel; 2],
}

/// Residuals `[Q_right − load, Q_left − load, M_axle / r0]` \[N\] and the forces.
fn residual(pair: &WheelRail, pose: &WheelsetPose, spin: f64) -> ([f64; 3], WheelsetForces) {
    let rails = RailDisplacement::default();
    let rates = WheelsetRates {
        spin_deviation: spin,
        ..Default::default()
    };
    let running = Running {
        speed: SPEED,
        curvature: 0.0,
    };
    let f = pair.forces(&pair.search(pose, &rails), pose, &rates, &running, &rails);
    let axle = pose.axle();
    let moment: f64 = f.wheels.iter().map(|w| w.moment.dot(&axle)).sum();
    (
        [
            f.wheels[0].force[2] - WHEEL_LOAD,
            f.wheels[1].force[2] - WHEEL_LOAD,
            moment / pair.wheel_radius(),
        ],
        f,
    )
}

/// Solves `a·x = b` (3 × 3, Cramer's rule); `None` if singular.
fn solve3(a: [[f64; 3]; 3], b: [f64; 3]) -> Option<[f64; 3]> {
    let det = |m: [[f64; 3]; 3]| {
        m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1])
            - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0])
            + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0])
    };
    let d = det(a);
    if !d.is_normal() {
        return None;
    }
    Some(std::array::from_fn(|j| {
        let mut m = a;
        for (row, &bi) in m.iter_mut().zip(&b) {
            row[j] = bi;
        }
        det(m) / d
    }))
}

fn norm(r: &[f64; 3]) -> f64 {
    r.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The case at lateral shift `shift` \[m\] towards the right rail.
pub fn a22_point(pair: &WheelRail, shift: f64) -> Result<A22Point, ContactError> {
    let fail = |reason: String| ContactError::Unsolved {
        problem: format!("Manchester case A-2.2 at y = {:.1} mm", shift * 1e3),
        reason,
    };
    let rigid = pair
        .rigid(-shift, &RailDisplacement::default())
        .ok_or_else(|| fail("no rigid contact".into()))?;
    // Unknowns: z, roll, spin deviation; start pressed 0.05 mm into the rails.
    let mut x = [rigid.pose.z - 5e-5, rigid.pose.roll, 0.0];
    let pose_of = |x: &[f64; 3]| WheelsetPose {
        y: -shift,
        z: x[0],
        roll: x[1],
        yaw: -YAW_PER_SHIFT * shift,
    };
    let steps = [1e-8, 1e-8, 1e-5];
    let limit = [1e-4, 1e-3, 1.0];
    let (mut r, mut forces) = residual(pair, &pose_of(&x), x[2]);
    for _ in 0..100 {
        if norm(&r) < 1e-3 {
            let wheels = std::array::from_fn(|j| wheel_result(&forces, pair, &pose_of(&x), j));
            return Ok(A22Point {
                shift,
                pose: pose_of(&x),
                spin_deviation: x[2],
                wheels,
            });
        }
        let mut jac = [[0.0; 3]; 3];
        for k in 0..3 {
            let mut xp = x;
            xp[k] += steps[k];
            let (rp, _) = residual(pair, &pose_of(&xp), xp[2]);
            for i in 0..3 {
                jac[i][k] = (rp[i] - r[i]) / steps[k];
            }
        }
        let dx = solve3(jac, r.map(|v| -v)).ok_or_else(|| fail("singular Jacobian".into()))?;
        let scale = (0..3)
            .map(|k| (limit[k] / dx[k].abs()).min(1.0))
            .fold(1.0, f64::min);
        // Halve the step until the residual falls.
        let mut t = scale;
        loop {
            let xt: [f64; 3] = std::array::from_fn(|k| x[k] + t * dx[k]);
            let (rt, ft) = residual(pair, &pose_of(&xt), xt[2]);
            if norm(&rt) < norm(&r) || t < 1e-4 {
                (x, r, forces) = (xt, rt, ft);
                break;
            }
            t *= 0.5;
        }
    }
    Err(fail(format!(
        "Newton's method did not converge (residual {:.3e} N)",
        norm(&r)
    )))
}

/// A wheel's result from the solved forces.
fn wheel_result(f: &WheelsetForces, pair: &WheelRail, pose: &WheelsetPose, j: usize) -> A22Wheel {
    let contact = pair.search(pose, &RailDisplacement::default()).wheels[j];
    let mut out = A22Wheel::default();
    let mut largest = 0.0;
    for (point, force) in contact.points.iter().zip(&f.wheels[j].points) {
        let (Some(p), Some(c)) = (point, force) else {
            continue;
        };
        out.patches += 1;
        out.normal += c.normal_force;
        out.fx -= c.tangential[0];
        out.fs += c.tangential[1];
        if c.normal_force > largest {
            largest = c.normal_force;
            out.wheel_position = p.wheel_position;
            out.rail_position = p.rail_position;
            out.contact_angle = p.contact_angle;
            out.semi_axes = p.semi_axes;
        }
    }
    out
}

/// The case over all shifts, 0 … 10 mm.
pub fn a22(pair: &WheelRail) -> Result<Vec<A22Point>, ContactError> {
    (0..SHIFTS)
        .map(|k| a22_point(pair, k as f64 * SHIFT_STEP))
        .collect()
}
