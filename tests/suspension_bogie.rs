//! Forces of one bogie's secondary (eq. 11) and the resistance against rotation (eq. 1, 2, 12).

use flexiloco::suspension::kinematics::body_end;
use flexiloco::suspension::{
    BogiePose, BogieSecondary, CharacteristicSource, ForceModel, PadStiffness, SecondaryParams,
    SuspensionError,
};

const FZ: [f64; 4] = [73e3; 4];

fn secondary(pads: bool, linear: bool, model: ForceModel) -> BogieSecondary {
    let mut p = SecondaryParams {
        model,
        ..SecondaryParams::default()
    };
    p.pad.enabled = pads;
    if linear {
        p.pad.gamma3 = 0.0;
    }
    BogieSecondary::new(&p, CharacteristicSource::Physics).unwrap()
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Eq. (3) at the static load: (k at pad 0° with the linear pad, fixed-end k at 90°) [N/m].
fn k0_k90(p: &SecondaryParams) -> (f64, f64) {
    let k = |pad| p.spring.lateral_stiffness(73e3, pad).unwrap().k;
    (
        k(PadStiffness::Angular(p.pad.gamma)),
        k(PadStiffness::Fixed),
    )
}

#[test]
fn without_pads_eq12_at_1_mrad_equals_eq2() {
    let s = secondary(false, false, ForceModel::Collinear);
    let f = s
        .evaluate(
            &BogiePose {
                x: 0.0,
                y: 0.0,
                yaw: 1e-3,
            },
            &FZ,
        )
        .unwrap();
    // eq. (2) by hand: k_x = two fixed-end springs of one side
    let p = SecondaryParams::default();
    let (_, k) = k0_k90(&p);
    let eq2 = 2.0 * (2.0 * k) * p.ep * p.ep;
    assert!(
        rel(f.gamma_linear, eq2) < 1e-12,
        "{} vs {eq2}",
        f.gamma_linear
    );
    assert!(rel(f.gamma, eq2) < 0.005, "{} vs {eq2}", f.gamma);
}

#[test]
fn with_linear_pads_small_rotation_gives_the_pad_stiffness() {
    let s = secondary(true, true, ForceModel::Collinear);
    let p = SecondaryParams::default();
    let (k0, k90) = k0_k90(&p);
    for yaw in [1e-3, 1e-7, 0.0] {
        let f = s
            .evaluate(
                &BogiePose {
                    x: 0.0,
                    y: 0.0,
                    yaw,
                },
                &FZ,
            )
            .unwrap();
        // deformation direction ≈ longitudinal (pad 0°) with a V_p/ρ lateral share
        let rho2 = p.ep * p.ep + p.vp * p.vp;
        let k_dir = (k0 * p.ep * p.ep + k90 * p.vp * p.vp) / rho2;
        let want = 4.0 * k_dir * p.ep * p.ep;
        assert!(rel(f.gamma, want) < 2e-3, "β {yaw}: {} vs {want}", f.gamma);
        assert!(rel(f.gamma_linear, 4.0 * k0 * p.ep * p.ep) < 1e-12);
    }
}

#[test]
fn translations_give_hand_calculated_forces() {
    let p = SecondaryParams::default();
    let (k0, k90) = k0_k90(&p);
    for model in [ForceModel::Collinear, ForceModel::Orthotropic] {
        let s = secondary(true, true, model);
        let f = s
            .evaluate(
                &BogiePose {
                    x: 0.0,
                    y: 0.02,
                    yaw: 0.0,
                },
                &FZ,
            )
            .unwrap();
        assert!(
            rel(f.fy, -4.0 * k90 * 0.02) < 1e-12 && f.fx.abs() < 1e-9,
            "{f:?}"
        );
        assert!(f.mz.abs() < 1e-9);
        let f = s
            .evaluate(
                &BogiePose {
                    x: -0.01,
                    y: 0.0,
                    yaw: 0.0,
                },
                &FZ,
            )
            .unwrap();
        assert!(
            rel(f.fx, 4.0 * k0 * 0.01) < 1e-12 && f.fy.abs() < 1e-9,
            "{f:?}"
        );
        for sp in f.springs {
            assert!(sp.beta_p().abs() < 1e-15 && rel(sp.k, k0) < 1e-12);
        }
    }
}

#[test]
fn orthotropic_is_the_tensor_and_differs_off_axis() {
    let p = SecondaryParams::default();
    let (k0, k90) = k0_k90(&p);
    let pose = BogiePose {
        x: -0.01,
        y: -0.01,
        yaw: 0.0,
    }; // deformation at 45°
    let o = secondary(true, true, ForceModel::Orthotropic)
        .evaluate(&pose, &FZ)
        .unwrap();
    let c = secondary(true, true, ForceModel::Collinear)
        .evaluate(&pose, &FZ)
        .unwrap();
    for (so, sc) in o.springs.iter().zip(&c.springs) {
        assert!(
            rel(so.fx, k0 * 0.01) < 1e-12 && rel(so.fy, k90 * 0.01) < 1e-12,
            "{so:?}"
        );
        // collinear: |F| = k(45°)·Δ with k(45°) = (k0 + k90)/2, along the deformation
        let kd = 0.5 * (k0 + k90);
        assert!(rel(sc.f, kd * 0.01 * 2f64.sqrt()) < 1e-12, "{sc:?}");
        assert!(rel(sc.fx, sc.fy) < 1e-12);
        // the orthotropic force is not along the deformation
        assert!(rel(so.fx, so.fy) > 0.1);
    }
}

#[test]
fn moments_balance_between_bogie_and_body() {
    let p = SecondaryParams::default();
    let s = secondary(true, false, ForceModel::Collinear);
    let pose = BogiePose {
        x: 0.004,
        y: 0.025,
        yaw: 0.012,
    };
    let fz = [70e3, 75e3, 71e3, 77e3];
    let f = s.evaluate(&pose, &fz).unwrap();
    // body: forces −f at the body ends (collinear: same line of action)
    let mut m_body = 0.0;
    let (mut sx, mut sy) = (0.0, 0.0);
    for (i, sp) in f.springs.iter().enumerate() {
        let [bx, by] = body_end(i, p.vp, p.ep);
        m_body += bx * -sp.fy - by * -sp.fx;
        sx += sp.fx;
        sy += sp.fy;
        assert!(rel(sp.fx.hypot(sp.fy), sp.f) < 1e-12);
    }
    assert!(
        (m_body - f.mz_body).abs() < 1e-9 * m_body.abs(),
        "{m_body} {}",
        f.mz_body
    );
    assert!((sx - f.fx).abs() < 1e-9 && (sy - f.fy).abs() < 1e-9);
    // bogie moment about its centre + translation moment = −body moment
    let about_pivot = f.mz + pose.x * f.fy - pose.y * f.fx;
    assert!((about_pivot + f.mz_body).abs() < 1e-9 * m_body.abs());
    assert!(f.mz < 0.0, "restoring yaw moment");
}

#[test]
fn resistance_rises_with_lateral_offset_only_with_pads() {
    // the paper's mechanism: lateral offset turns the deformations towards the pad's 90°
    let at = |pads: bool, y: f64| {
        secondary(pads, true, ForceModel::Collinear)
            .evaluate(
                &BogiePose {
                    x: 0.0,
                    y,
                    yaw: 0.014,
                },
                &FZ,
            )
            .unwrap()
            .gamma
    };
    let (p0, p29) = (at(true, 0.0), at(true, 0.029));
    let (n0, n29) = (at(false, 0.0), at(false, 0.029));
    assert!(p29 > 1.5 * p0, "{p0} → {p29}");
    assert!(rel(n29, n0) < 0.02, "{n0} → {n29}");
    assert!(p29 < n29);
}

#[test]
fn bad_inputs_are_errors() {
    let s = secondary(true, false, ForceModel::Collinear);
    let e = s
        .evaluate(
            &BogiePose {
                x: f64::NAN,
                y: 0.0,
                yaw: 0.0,
            },
            &FZ,
        )
        .unwrap_err();
    assert!(e.to_string().contains("R_bfx"), "{e}");
    let e = s
        .evaluate(&BogiePose::default(), &[73e3, -1.0, 73e3, 73e3])
        .unwrap_err();
    assert!(e.to_string().contains("vertical load"), "{e}");
    let e = s
        .evaluate(&BogiePose::default(), &[73e3, 73e3, 1e9, 73e3])
        .unwrap_err();
    assert!(matches!(
        e,
        SuspensionError::LoadAboveShear { .. } | SuspensionError::Buckling { .. }
    ));
    let bad = SecondaryParams {
        ep: 0.0,
        ..SecondaryParams::default()
    };
    let e = BogieSecondary::new(&bad, CharacteristicSource::Physics).unwrap_err();
    assert!(e.to_string().contains("E_p"), "{e}");
    let mut bad = SecondaryParams::default();
    bad.pad.gamma3 = f64::NAN;
    let e = BogieSecondary::new(&bad, CharacteristicSource::Physics).unwrap_err();
    assert!(e.to_string().contains("γ_3"), "{e}");
}

#[test]
fn orthotropic_force_has_a_symmetric_tangent_stiffness() {
    // force = gradient of a potential ⇒ ∂F_x/∂y = ∂F_y/∂x (progressive pad, pads turned by
    // 0.4 rad so that both cross terms are non-zero)
    let p = SecondaryParams {
        model: ForceModel::Orthotropic,
        orientation: [0.4; 4],
        ..SecondaryParams::default()
    };
    let s = BogieSecondary::new(&p, CharacteristicSource::Physics).unwrap();
    let f = |x: f64, y: f64| {
        let r = s.evaluate(&BogiePose { x, y, yaw: 0.0 }, &FZ).unwrap();
        (r.fx, r.fy)
    };
    let (x0, y0, h) = (-0.026, -0.015, 1e-6);
    let dfx_dy = (f(x0, y0 + h).0 - f(x0, y0 - h).0) / (2.0 * h);
    let dfy_dx = (f(x0 + h, y0).1 - f(x0 - h, y0).1) / (2.0 * h);
    assert!(dfx_dy.abs() > 1e4, "cross term {dfx_dy}");
    assert!(rel(dfx_dy, dfy_dx) < 1e-5, "{dfx_dy} {dfy_dx}");
}

#[test]
fn resistances_are_eq12_and_eq2_of_the_forces_alone() {
    // The equations of motion take `forces` alone and leave eqs. (12) and (2) to the
    // outputs. By hand from the four springs' states: γ = E_p·Σ s_j·F_xj/β (s_j = +1 on the
    // left), below 1e-6 rad E_p·dΣ/dβ by central differences over ±1e-6 rad; γ_linear =
    // E_p²·Σ_j k_Δ(F_zj, −orientation_j, 0).
    use flexiloco::suspension::kinematics::SIDES;
    for model in [ForceModel::Collinear, ForceModel::Orthotropic] {
        let s = secondary(true, false, model);
        let p = s.params();
        let fz = [71e3, 74e3, 69e3, 76e3];
        let sum = |yaw: f64| {
            let f = s
                .forces(
                    &BogiePose {
                        x: 2e-3,
                        y: -0.015,
                        yaw,
                    },
                    &fz,
                )
                .unwrap();
            assert_eq!((f.gamma, f.gamma_linear), (0.0, 0.0), "left to the outputs");
            let longitudinal: f64 = f
                .springs
                .iter()
                .zip(SIDES)
                .map(|(k, (_, side))| side * k.fx)
                .sum();
            (f, longitudinal)
        };
        let k_long: f64 = (0..4)
            .map(|i| {
                s.characteristic()
                    .force(fz[i], -p.orientation[i], 0.0)
                    .unwrap()
                    .1
            })
            .sum();
        for yaw in [0.0, 3e-7, -2e-3, 0.01] {
            let (forces, longitudinal) = sum(yaw);
            let gamma = if yaw.abs() >= 1e-6 {
                p.ep * longitudinal / yaw
            } else {
                p.ep * (sum(1e-6).1 - sum(-1e-6).1) / 2e-6
            };
            let pose = BogiePose {
                x: 2e-3,
                y: -0.015,
                yaw,
            };
            let (g, gl) = s.resistances(&pose, &fz, &forces).unwrap();
            assert!(
                rel(g, gamma) < 1e-12,
                "{model:?} at β = {yaw}: {g} vs {gamma}"
            );
            assert!(rel(gl, p.ep * p.ep * k_long) < 1e-12, "{gl}");
            assert!(g > 0.0, "{g}");
            let whole = s.evaluate(&pose, &fz).unwrap();
            assert_eq!((whole.gamma, whole.gamma_linear), (g, gl));
            assert_eq!(whole.springs, forces.springs);
        }
    }
}
