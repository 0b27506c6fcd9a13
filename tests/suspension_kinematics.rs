//! Assembly kinematics, eq. (6)–(10).

use flexiloco::suspension::kinematics::{assemblies, body_end, frame_end_eq7_8};
use flexiloco::suspension::BogiePose;
use proptest::prelude::*;

const VP: f64 = 0.2;
const EP: f64 = 1.0;

#[test]
fn body_ends_are_eq6() {
    let want = [[VP, EP], [VP, -EP], [-VP, EP], [-VP, -EP]];
    for (i, w) in want.iter().enumerate() {
        assert_eq!(body_end(i, VP, EP), *w);
    }
}

#[test]
fn pure_translation_gives_equal_deformations() {
    let pose = BogiePose {
        x: 0.012,
        y: -0.029,
        yaw: 0.0,
    };
    for a in assemblies(&pose, VP, EP) {
        assert!((a.delta - 0.012f64.hypot(0.029)).abs() < 1e-15);
        assert!(
            (a.phi() - 0.029f64.atan2(-0.012)).abs() < 1e-14,
            "{}",
            a.phi()
        );
    }
}

#[test]
fn small_rotation_gives_beta_times_radius() {
    let rho = (EP * EP + VP * VP).sqrt();
    for beta in [1e-6, 1e-4, 1e-3, -2e-3] {
        for (i, a) in assemblies(
            &BogiePose {
                x: 0.0,
                y: 0.0,
                yaw: beta,
            },
            VP,
            EP,
        )
        .iter()
        .enumerate()
        {
            // chord of the arc: 2ρ·sin(|β|/2) = |β|·ρ·(1 − β²/24 …)
            let tol = beta * beta / 20.0 * beta.abs() * rho + 1e-15;
            assert!((a.delta - beta.abs() * rho).abs() < tol, "{i} {beta}");
            // direction perpendicular to the radius, against the rotation
            let [bx, by] = body_end(i, VP, EP);
            let dot = (a.phi().cos() * bx + a.phi().sin() * by) / rho;
            assert!(dot.abs() < 2.0 * beta.abs(), "{i}: {dot}");
            let cross = bx * a.phi().sin() - by * a.phi().cos();
            assert!(cross * beta < 0.0, "{i}");
        }
    }
}

proptest! {
    #[test]
    fn eq7_8_equal_the_rigid_transform(
        x in -0.1f64..0.1, y in -0.1f64..0.1, yaw in -0.15f64..0.15,
        vp in 0.05f64..0.5, ep in 0.5f64..1.2,
    ) {
        // eq. (7) takes |cos| from its square root: valid while |arctan(E_p/V_p) ± β| < π/2
        prop_assume!((ep / vp).atan() + yaw.abs() < std::f64::consts::FRAC_PI_2);
        let pose = BogiePose { x, y, yaw };
        for (i, a) in assemblies(&pose, vp, ep).iter().enumerate() {
            let [px, py] = frame_end_eq7_8(i, &pose, vp, ep);
            prop_assert!((px - a.frame[0]).abs() < 1e-12 && (py - a.frame[1]).abs() < 1e-12,
                "{} {:?} vs {:?}", i, [px, py], a.frame);
            // eq. (9)–(10) from the paper's points
            let (dx, dy) = (a.body[0] - px, a.body[1] - py);
            prop_assert!((dx.hypot(dy) - a.delta).abs() < 1e-12);
            if a.delta > 1e-9 {
                let dphi = (dy.atan2(dx) - a.phi()).sin();
                prop_assert!(dphi.abs() < 1e-9);
            }
        }
    }
}
