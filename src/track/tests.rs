//! Tests of the alignment and the frame kinematics against independent values.

use super::*;
use nalgebra::{Rotation3, Vector3};

fn curve(direction: CurveDirection) -> Track {
    Track::new(TrackParams {
        direction,
        ..TrackParams::curve_300m()
    })
    .unwrap()
}

/// Composite Simpson quadrature of (cos ψ, sin ψ) from 0 to `s`, panels inside sections.
fn quadrature_position(track: &Track, s: f64) -> (f64, f64) {
    let arc = track.arc_range();
    let lt = track.params().transition_length;
    let ends = [
        0.0,
        arc.start - lt,
        arc.start,
        arc.end,
        arc.end + lt,
        track.length(),
    ];
    let (mut x, mut y) = (0.0, 0.0);
    for w in ends.windows(2) {
        let (a, b) = (w[0], w[1].min(s));
        if b <= a {
            break;
        }
        let n = 2000;
        let h = (b - a) / n as f64;
        for k in 0..=n {
            let wk = if k == 0 || k == n {
                1.0
            } else if k % 2 == 1 {
                4.0
            } else {
                2.0
            };
            let psi = track.at(a + k as f64 * h).unwrap().heading;
            x += wk * h / 3.0 * psi.cos();
            y += wk * h / 3.0 * psi.sin();
        }
    }
    (x, y)
}

#[test]
fn transition_ends_at_arc_curvature_and_heading_l_over_2r() {
    let t = curve(CurveDirection::Right);
    let s2 = t.arc_range().start; // 200 m
    assert_eq!(s2, 200.0);
    let end = t.at(s2 - 1e-9).unwrap();
    assert_eq!(end.section, Section::EntryTransition);
    assert!(
        (end.curvature + 1.0 / 300.0).abs() < 1e-12,
        "κ → −1/R in a right-hand curve"
    );
    // Heading after the transition: −L/(2R) = −100/600.
    assert!((t.at(s2).unwrap().heading + 100.0 / 600.0).abs() < 1e-15);
    assert!((end.heading + 100.0 / 600.0).abs() < 1e-11);
    // Whole curve turns by (L_t + L_a)/R = 400/300 rad.
    assert!((t.at(1e4).unwrap().heading + 4.0 / 3.0).abs() < 1e-15);
    assert_eq!(t.at(1e4).unwrap().section, Section::ExitStraight);
    assert_eq!(t.at(-20.0).unwrap().curvature, 0.0);
}

#[test]
fn cant_ramp_is_linear_and_cant_angle_is_atan() {
    let t = curve(CurveDirection::Right);
    for frac in [0.0, 0.25, 0.5, 0.75] {
        let p = t.at(100.0 + 100.0 * frac).unwrap();
        assert!(
            (p.cant - 0.150 * frac).abs() < 1e-15,
            "D at {frac} of the ramp"
        );
        assert!((p.cant_rate - 0.0015).abs() < 1e-15, "ramp 1.5 mm/m");
        assert!(
            (p.cant_angle - (0.1 * frac).atan()).abs() < 1e-15,
            "right curve: left rail up"
        );
        assert!(
            (p.curvature + frac / 300.0).abs() < 1e-15,
            "curvature linear too"
        );
        assert!((p.curvature_rate + 1.0 / 30_000.0).abs() < 1e-18);
    }
    let exit = t.at(550.0).unwrap(); // middle of the exit transition
    assert_eq!(exit.section, Section::ExitTransition);
    assert!((exit.cant - 0.075).abs() < 1e-15 && (exit.cant_rate + 0.0015).abs() < 1e-15);
    // Finite-difference derivatives of φ_t agree with the closed forms.
    let h = 1e-3;
    let (a, b, c) = (
        t.at(150.0 - h).unwrap(),
        t.at(150.0).unwrap(),
        t.at(150.0 + h).unwrap(),
    );
    let d1 = (c.cant_angle - a.cant_angle) / (2.0 * h);
    let d2 = (c.cant_angle - 2.0 * b.cant_angle + a.cant_angle) / (h * h);
    assert!((d1 - b.cant_angle_rate).abs() < 1e-12);
    assert!(
        (d2 - b.cant_angle_rate2).abs() < 1e-9,
        "{d2} vs {}",
        b.cant_angle_rate2
    );
}

#[test]
fn plan_position_matches_quadrature_of_heading() {
    let t = curve(CurveDirection::Right);
    for s in [50.0, 130.0, 200.0, 290.0, 350.0, 420.0, 500.0, 577.0, 650.0] {
        let (x, y) = t.position(s).unwrap();
        let (xq, yq) = quadrature_position(&t, s);
        assert!(
            (x - xq).abs() < 1e-9 && (y - yq).abs() < 1e-9,
            "s = {s}: ({x}, {y}) vs ({xq}, {yq})"
        );
    }
}

#[test]
fn arc_points_lie_on_a_circle_of_radius_r() {
    let t = curve(CurveDirection::Right);
    let (x2, y2) = t.position(200.0).unwrap();
    let psi = t.at(200.0).unwrap().heading;
    // Centre on the right of the tangent for a right-hand curve.
    let (cx, cy) = (x2 + 300.0 * psi.sin(), y2 - 300.0 * psi.cos());
    for s in [200.0, 260.0, 350.0, 440.0, 500.0 - 1e-9] {
        let (x, y) = t.position(s).unwrap();
        assert!(((x - cx).hypot(y - cy) - 300.0).abs() < 1e-9, "s = {s}");
    }
}

#[test]
fn left_curve_mirrors_right_curve() {
    let (r, l) = (curve(CurveDirection::Right), curve(CurveDirection::Left));
    for s in [-5.0, 120.0, 333.0, 560.0, 700.0, 800.0] {
        let (pr, pl) = (r.at(s).unwrap(), l.at(s).unwrap());
        assert_eq!(pr.curvature, -pl.curvature);
        assert_eq!(pr.curvature_rate, -pl.curvature_rate);
        assert_eq!(pr.cant_angle, -pl.cant_angle);
        assert_eq!(pr.cant_angle_rate2, -pl.cant_angle_rate2);
        assert_eq!(pr.heading, -pl.heading);
        assert_eq!(pr.cant, pl.cant);
        let ((xr, yr), (xl, yl)) = (r.position(s).unwrap(), l.position(s).unwrap());
        assert!(
            (xr - xl).abs() < 1e-12 && (yr + yl).abs() < 1e-12,
            "s = {s}"
        );
    }
}

#[test]
fn geometry_is_continuous_across_section_ends() {
    let t = curve(CurveDirection::Right);
    for s in [100.0, 200.0, 500.0, 600.0] {
        let (a, b) = (t.at(s - 1e-7).unwrap(), t.at(s + 1e-7).unwrap());
        assert!((a.curvature - b.curvature).abs() < 1e-11, "κ at {s}");
        assert!((a.cant - b.cant).abs() < 1e-9, "D at {s}");
        assert!((a.heading - b.heading).abs() < 1e-9, "ψ at {s}");
        let (pa, pb) = (t.position(s - 1e-7).unwrap(), t.position(s + 1e-7).unwrap());
        assert!(
            ((pa.0 - pb.0).hypot(pa.1 - pb.1) - 2e-7).abs() < 1e-9,
            "position at {s}"
        );
    }
}

#[test]
fn straight_track_without_curve() {
    let t = Track::new(TrackParams {
        cant: 0.0,
        transition_length: 0.0,
        arc_length: 0.0,
        ..TrackParams::curve_300m()
    })
    .unwrap();
    for s in [-10.0, 0.0, 100.0, 150.0, 300.0] {
        let p = t.at(s).unwrap();
        assert_eq!((p.curvature, p.cant_angle, p.heading), (0.0, 0.0, 0.0));
        let (x, y) = t.position(s).unwrap();
        assert!(
            (x - s).abs() < 1e-12 && y.abs() < 1e-12,
            "s = {s}: ({x}, {y})"
        );
    }
}

#[test]
fn invalid_parameters_are_named() {
    let base = TrackParams::curve_300m();
    let cases = [
        (
            TrackParams {
                radius: -1.0,
                ..base
            },
            "track.radius",
        ),
        (
            TrackParams {
                radius: f64::NAN,
                ..base
            },
            "track.radius",
        ),
        (TrackParams { cant: 1.6, ..base }, "track.cant"),
        (
            TrackParams {
                straight_length: -1.0,
                ..base
            },
            "track.straightLength",
        ),
        (
            TrackParams {
                arc_length: f64::INFINITY,
                ..base
            },
            "track.arcLength",
        ),
        (
            TrackParams {
                transition_length: 0.0,
                ..base
            },
            "track.transitionLength",
        ),
        (
            TrackParams {
                transition_length: 1000.0,
                ..base
            },
            "track.transitionLength",
        ),
    ];
    for (p, name) in cases {
        let e = Track::new(p).unwrap_err();
        assert!(e.to_string().starts_with(name), "{e}");
    }
    assert!(CurveDirection::from_sign(0)
        .unwrap_err()
        .to_string()
        .contains("track.direction"));
    assert_eq!(CurveDirection::from_sign(-1), Ok(CurveDirection::Left));
    let t = curve(CurveDirection::Right);
    assert!(matches!(
        t.at(f64::NAN),
        Err(TrackError::NonFiniteDistance { .. })
    ));
    assert!(t.position(f64::INFINITY).is_err());
    assert!(t.frame_motion(100.0, f64::NAN, 0.0).is_err());
}

#[test]
fn zero_cant_deficiency_gives_zero_lateral_specific_force_in_the_arc() {
    for dir in [CurveDirection::Right, CurveDirection::Left] {
        let t = curve(dir);
        let v = cant::speed_for_cant_deficiency(0.0, 300.0, 0.150).unwrap();
        let f = t.frame_motion(350.0, v, 0.0).unwrap().specific_force();
        assert!(f[1].abs() < 1e-14, "{dir:?}: lateral {}", f[1]);
        // Normal to the track plane: g / cos φ_t (gravity plus centrifugal, exact).
        assert!((f[2] - STANDARD_GRAVITY * (1.0_f64 + 0.01).sqrt()).abs() < 1e-13);
        // At I = 165 mm the rails must push the body towards the curve centre with a_q.
        let v = cant::speed_for_cant_deficiency(0.165, 300.0, 0.150).unwrap();
        let f = t.frame_motion(350.0, v, 0.0).unwrap().specific_force();
        let aq = cant::uncompensated_lateral_acceleration(v, 300.0, 0.150).unwrap();
        assert!((f[1] + dir.sign() * aq).abs() < 1e-13);
    }
}

/// Orientation `R = R_z(ψ)·R_x(φ_t)` of the frame at `s`.
fn orientation(t: &Track, s: f64) -> Rotation3<f64> {
    let p = t.at(s).unwrap();
    Rotation3::from_euler_angles(p.cant_angle, 0.0, p.heading)
}

/// World position of a point at `r` in frame axes of the frame at `s`.
fn world_point(t: &Track, s: f64, r: &Vector3<f64>) -> Vector3<f64> {
    let (x, y) = t.position(s).unwrap();
    Vector3::new(x, y, 0.0) + orientation(t, s) * r
}

#[test]
fn transport_acceleration_matches_numerical_differentiation() {
    // A point 1.7 m above rail level, 0.4 m left, moving relative to the frame, on the entry
    // transition where κ, φ_t and both derivatives are non-zero; the vehicle accelerates.
    let t = curve(CurveDirection::Right);
    let (s0, v, a) = (150.0, 20.0, 0.7);
    let (r0, u) = (Vector3::new(0.3, 0.4, 1.7), Vector3::new(0.05, -0.2, 0.1));
    let at_time = |tau: f64| world_point(&t, s0 + v * tau + 0.5 * a * tau * tau, &(r0 + u * tau));
    let h = 1e-3;
    let (m, z, p) = (at_time(-h), at_time(0.0), at_time(h));
    let acc_world = (p - 2.0 * z + m) / (h * h);
    // Into frame axes: Rᵀ·a.
    let acc_frame = orientation(&t, s0).inverse() * acc_world;
    let tp = t.at(s0).unwrap();
    let fm = t.frame_motion(s0, v, a).unwrap();
    let model = fm.transport_acceleration(&r0, &u); // r̈ = 0
    for i in 0..3 {
        assert!(
            (acc_frame[i] - model[i]).abs() < 2e-6,
            "axis {i}: {} vs {}",
            acc_frame[i],
            model[i]
        );
    }
    assert!((fm.yaw_rate - v * tp.curvature).abs() < 1e-15);
    assert!((fm.roll_rate - v * tp.cant_angle_rate).abs() < 1e-15);
}

#[test]
fn point_fixed_at_lateral_offset_in_flat_arc_has_centripetal_acceleration() {
    // Flat right-hand arc: a point 0.75 m left of the centre line runs on radius R + 0.75 with
    // angular speed v/R, so its acceleration is v²(R + 0.75)/R² towards the centre (−y).
    let t = Track::new(TrackParams {
        cant: 0.0,
        ..TrackParams::curve_300m()
    })
    .unwrap();
    let v = 25.0;
    let a = t
        .frame_motion(350.0, v, 0.0)
        .unwrap()
        .transport_acceleration(&Vector3::new(0.0, 0.75, 0.0), &Vector3::zeros());
    let expected = -v * v * 300.75 / (300.0 * 300.0);
    assert!((a[1] - expected).abs() < 1e-13 && a[0].abs() < 1e-15 && a[2].abs() < 1e-15);
}
