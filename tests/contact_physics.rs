//! Normal and tangential contact against independent values.

use flexiloco::contact::{
    CreepInput, CreepLaw, HertzCoefficients, KalkerCoefficients, PolachParams,
};

#[test]
fn hertz_semi_axes_match_classic_m_n_table() {
    // Hertz coefficients m, n (Timoshenko & Goodier): a = m·(3N/(4E*(A+B)))^{1/3},
    // cos θ = (B − A)/(A + B).
    let table = [
        (30.0, 2.731, 0.493),
        (40.0, 2.136, 0.567),
        (50.0, 1.754, 0.641),
        (60.0, 1.486, 0.717),
        (70.0, 1.284, 0.802),
        (80.0, 1.128, 0.893),
        (90.0, 1.0, 1.0),
    ];
    let (e_star, n) = (1.15e11, 1e5);
    for &(theta, m, nn) in &table {
        let ct = f64::cos(f64::to_radians(theta));
        let (a_c, b_c) = ((1.0 - ct) / 2.0, (1.0 + ct) / 2.0);
        let h = HertzCoefficients::new(a_c, b_c, e_star);
        let root = h.approach(n).sqrt();
        let scale = (3.0 * n / (4.0 * e_star * (a_c + b_c))).cbrt();
        let (mm, nm) = (h.alpha_a * root / scale, h.alpha_b * root / scale);
        println!("θ = {theta}°: m {mm:.4} (table {m}), n {nm:.4} (table {nn})");
        assert!(
            (mm / m - 1.0).abs() < 0.005 && (nm / nn - 1.0).abs() < 0.005,
            "θ = {theta}"
        );
    }
}

fn case(xi: f64, eta: f64, phi: f64) -> CreepInput {
    // The published FASTSIM check: a = 8 mm, b = 4 mm, N = 82 kN, μ = 0.3, G = 82 GPa, ν = 0.25 (a node of Kalker's table).
    let (a, b) = (8e-3, 4e-3);
    CreepInput {
        a,
        b,
        normal_force: 82e3,
        mu: 0.3,
        xi,
        eta,
        phi,
        kalker: KalkerCoefficients::new(a / b, 0.25),
        shear_modulus: 82e9,
        speed: 30.0,
    }
}

#[test]
fn fastsim_published_case() {
    // η = −0.000625, φ = 0.000625 1/mm: exact theory Fy = −14.94 kN; FASTSIM within ±6 %.
    let fy = CreepLaw::Fastsim.forces(&case(0.0, -0.000625, 0.625))[1];
    let polach = CreepLaw::Polach(PolachParams::default()).forces(&case(0.0, -0.000625, 0.625))[1];
    println!("Polach on the same case: Fy = {:.3} kN", polach / 1e3);
    println!(
        "FASTSIM published case: Fy = {:.3} kN (exact −14.94 kN), deviation {:+.2} %",
        fy / 1e3,
        (fy / -14.94e3 - 1.0) * 100.0
    );
    assert!((fy / -14.94e3 - 1.0).abs() < 0.06, "{fy}");
}

#[test]
fn small_creepage_is_kalker_linear_theory() {
    for law in CreepLaw::NAMED.map(|c| c.value) {
        // Pure creepages (Polach combines ξ and η through one resultant coefficient, so only
        // these are Kalker's limit for both laws).
        for &(xi, eta, phi) in &[
            (1e-6, 0.0, 0.0),
            (0.0, 1e-6, 0.0),
            (0.0, 0.0, 1e-4),
            (0.0, -1e-6, 0.0),
        ] {
            let c = case(xi, eta, phi);
            let (f, lin) = (law.forces(&c), c.linear());
            for k in 0..2 {
                if lin[k].abs() > 1e-9 {
                    assert!(
                        (f[k] / lin[k] - 1.0).abs() < 0.01,
                        "{law:?} {:?}: {} vs {}",
                        (xi, eta, phi),
                        f[k],
                        lin[k]
                    );
                }
            }
        }
    }
}

#[test]
fn large_creepage_saturates_at_mu_n_and_mirror_symmetry() {
    for law in CreepLaw::NAMED.map(|c| c.value) {
        let f = law.forces(&case(3.0, 4.0, 0.0));
        let mag = f[0].hypot(f[1]);
        assert!((mag / (0.3 * 82e3) - 1.0).abs() < 0.01, "{law:?}: {mag}");
        // Opposes the slip (Polach: exactly along it; FASTSIM with separate flexibilities
        // L1 ≠ L2 tilts the sliding traction towards the stiffer direction).
        assert!(f[0] < 0.0 && f[1] < 0.0);
        if matches!(law, CreepLaw::Polach(_) | CreepLaw::PolachAddedSpin(_)) {
            assert!((f[1] / f[0] - 4.0 / 3.0).abs() < 1e-6);
        }
        // Mirror y → −y: η and φ change sign, Fy changes sign, Fx stays.
        let p = law.forces(&case(0.002, 0.001, 0.5));
        let m = law.forces(&case(0.002, -0.001, -0.5));
        assert!((p[0] - m[0]).abs() < 1e-9 * p[0].abs() && (p[1] + m[1]).abs() < 1e-9 * p[1].abs());
    }
}
