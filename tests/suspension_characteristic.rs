//! The directional characteristic of eq. (5) (physics default) and the force of eq. (11).

use std::f64::consts::{FRAC_PI_2, PI};

use flexiloco::suspension::{
    Characteristic, PadParams, PadStiffness, PhysicsCharacteristic, SecondaryParams,
};
use proptest::prelude::*;

fn physics(pad: PadParams) -> PhysicsCharacteristic {
    PhysicsCharacteristic::new(SecondaryParams::default().spring, pad).unwrap()
}

fn default_pad() -> PadParams {
    SecondaryParams::default().pad
}

fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

#[test]
fn linear_pad_at_0_deg_is_eq3_and_90_deg_is_the_fixed_end() {
    let spring = SecondaryParams::default().spring;
    let pad = PadParams {
        gamma3: 0.0,
        ..default_pad()
    };
    let c = physics(pad);
    for fz in [0.0, 30e3, 73e3, 110e3] {
        let k3 = spring
            .lateral_stiffness(fz, PadStiffness::Angular(pad.gamma))
            .unwrap()
            .k;
        let kf = spring.lateral_stiffness(fz, PadStiffness::Fixed).unwrap().k;
        for d in [0.0, 0.01, 0.05] {
            assert_eq!(c.k(fz, 0.0, d), k3);
            assert_eq!(c.k(fz, PI, d), k3);
            assert!(rel(c.k(fz, FRAC_PI_2, d), kf) < 1e-15);
            // in between: k0·cos²β + k90·sin²β
            let b = 30f64.to_radians();
            let want = k3 * 0.75 + kf * 0.25;
            assert!(rel(c.k(fz, b, d), want) < 1e-12);
            // force of a linear pad: k·Δ
            let (f, k) = c.force(fz, b, d).unwrap();
            assert!(
                (f - want * d).abs() <= 1e-12 * want.abs() * d.max(1e-3) && rel(k, want) < 1e-12
            );
        }
    }
}

#[test]
fn disabled_pad_is_the_fixed_end_spring_everywhere() {
    let spring = SecondaryParams::default().spring;
    let c = physics(PadParams {
        enabled: false,
        ..default_pad()
    });
    let kf = spring
        .lateral_stiffness(73e3, PadStiffness::Fixed)
        .unwrap()
        .k;
    for b in [0.0, 0.3, 1.0, FRAC_PI_2, 2.5] {
        assert_eq!(c.k(73e3, b, 0.02), kf);
    }
}

/// The tilt θ at deformation Δ for the progressive pad, by bisection on
/// θ = Δ·τ(γ_p + 3γ_3θ²), τ the linear-pad tilt ratio.
fn tilt(fz: f64, pad: PadParams, delta: f64) -> f64 {
    let spring = SecondaryParams::default().spring;
    let g = |th: f64| {
        th - delta
            * spring
                .pad_tilt_ratio(fz, pad.gamma + 3.0 * pad.gamma3 * th * th)
                .unwrap()
    };
    let (mut lo, mut hi) = (0.0, delta * spring.pad_tilt_ratio(fz, pad.gamma).unwrap());
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if g(mid) > 0.0 {
            hi = mid
        } else {
            lo = mid
        }
    }
    0.5 * (lo + hi)
}

#[test]
fn progressive_pad_uses_the_tangent_stiffness_at_its_tilt() {
    let spring = SecondaryParams::default().spring;
    let pad = default_pad();
    let c = physics(pad);
    let mut last = f64::NEG_INFINITY;
    for d in [0.0, 0.005, 0.01, 0.02, 0.04, 0.06] {
        let th = tilt(73e3, pad, d);
        let gt = pad.gamma + 3.0 * pad.gamma3 * th * th;
        let want = spring
            .lateral_stiffness(73e3, PadStiffness::Angular(gt))
            .unwrap()
            .k;
        let k = c.k(73e3, 0.0, d);
        assert!(rel(k, want) < 1e-10, "Δ {d}: {k} vs {want}");
        assert!(k > last, "progressive: k rises with Δ");
        last = k;
        // at 60° the pad sees the 0° component Δ·cos 60°
        let k60 = c.k(73e3, 60f64.to_radians(), 2.0 * d);
        let kf = spring
            .lateral_stiffness(73e3, PadStiffness::Fixed)
            .unwrap()
            .k;
        assert!(rel(k60, 0.25 * k + 0.75 * kf) < 1e-10);
    }
}

#[test]
fn quadrature_accuracy() {
    // eq. (11) against a 4000-panel Simpson rule of the same k, up to Δ = 60 mm
    let c = physics(default_pad());
    let mut worst = 0.0f64;
    for fz in [40e3, 73e3, 110e3] {
        for b in [0.0, 0.5, 1.2] {
            for d in [0.001, 0.02, 0.06] {
                let n = 4000;
                let h = d / f64::from(n);
                let simpson: f64 = (0..=n)
                    .map(|i| {
                        let w = if i == 0 || i == n {
                            1.0
                        } else if i % 2 == 1 {
                            4.0
                        } else {
                            2.0
                        };
                        w * c.k(fz, b, h * f64::from(i))
                    })
                    .sum::<f64>()
                    * h
                    / 3.0;
                let (f, _) = c.force(fz, b, d).unwrap();
                // relative to the scale Δ·max|k| (the force itself may pass through zero)
                let scale = d * c.k(fz, b, 0.0).abs().max(c.k(fz, b, d).abs());
                worst = worst.max((f - simpson).abs() / scale);
            }
        }
    }
    println!("eq. (11) quadrature: worst relative error {worst:.2e}");
    assert!(worst < 1e-10, "{worst}");
}

#[test]
fn out_of_domain_is_an_error_and_k_is_nan_there() {
    let c = physics(default_pad());
    assert!(c.try_k(-1.0, 0.0, 0.0).is_err());
    assert!(c
        .try_k(73e3, f64::NAN, 0.0)
        .unwrap_err()
        .to_string()
        .contains("β_p"));
    assert!(c
        .force(73e3, 0.0, -0.01)
        .unwrap_err()
        .to_string()
        .contains("deformation"));
    assert!(c.k(1e9, 0.0, 0.0).is_nan());
}

proptest! {
    #[test]
    fn symmetric_in_direction(fz in 0.0f64..120e3, b in -4.0f64..4.0, d in 0.0f64..0.06) {
        let c = physics(default_pad());
        let k = c.k(fz, b, d);
        prop_assert!(k.is_finite());
        for other in [-b, PI - b, b + PI] {
            let ko = c.k(fz, other, d);
            prop_assert!((k - ko).abs() <= 1e-9 * k.abs().max(1.0), "{} vs {}", k, ko);
        }
    }
}

proptest! {
    /// The direction given by its cosine and sine is the direction given by its angle, for
    /// the physics and for a table (the trait's own conversion), in every quadrant.
    #[test]
    fn force_along_a_direction_is_the_force_at_its_angle(
        fz in 40e3f64..110e3, beta in -PI..PI, delta in 0.0f64..0.05,
    ) {
        let ch = physics(default_pad());
        let (s, c) = beta.sin_cos();
        let (a, b) = (ch.force_along(fz, [c, s], delta).unwrap(), ch.force(fz, beta, delta).unwrap());
        prop_assert!((a.0 - b.0).abs() <= 1e-12 * b.0.abs().max(1.0), "{a:?} {b:?}");
        prop_assert!((a.1 - b.1).abs() <= 1e-12 * b.1.abs().max(1.0), "{a:?} {b:?}");
        let t = &*TABLE;
        let (a, b) = (t.force_along(fz, [c, s], delta).unwrap(), t.force(fz, beta, delta).unwrap());
        prop_assert!((a.0 - b.0).abs() <= 1e-9 * b.0.abs().max(1.0), "{a:?} {b:?}");
        prop_assert!((a.1 - b.1).abs() <= 1e-9 * b.1.abs().max(1.0), "{a:?} {b:?}");
    }
}

/// The physics default written as a table and read back.
static TABLE: std::sync::LazyLock<flexiloco::suspension::TableCharacteristic> =
    std::sync::LazyLock::new(|| {
        let secondary = flexiloco::suspension::BogieSecondary::new(
            &SecondaryParams::default(),
            flexiloco::suspension::CharacteristicSource::Physics,
        )
        .unwrap();
        let path = std::env::temp_dir().join(format!("flexiloco-along-{}.csv", std::process::id()));
        secondary.write_table(&path).unwrap();
        let table = flexiloco::suspension::TableCharacteristic::load(&path).unwrap();
        std::fs::remove_file(&path).unwrap();
        table
    });
