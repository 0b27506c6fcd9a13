//! Polach's creep-force method (Polach 1999 "A fast wheel–rail forces calculation computer
//! code", VSD 33 suppl.; 2005 "Creep forces in simulations of traction vehicles running on
//! adhesion limit", Wear 258), and a variant of it that treats spin apart.
//!
//! # The method as published ([`polach`])
//! Spin enters the resultant creepage: `s_yC = η + φa` where `|η + φa| > |η|`, else `η`;
//! `s_C = √(ξ² + s_yC²)`, `s = √(ξ² + η²)`.
//! Creep part: `F = 2Nμ/π · [kA·ε/(1 + (kA·ε)²) + atan(kS·ε)]`, `ε = (2/3)·C·π·a²·b·s_C/(N·μ)`,
//! `C = (3/8)·(G/a)·√((C11·ξ/s)² + (C22·η/s)²)`, components `F·ξ/s_C` and `F·η/s_C` — so a
//! large spin uses up friction and lowers both creep components.
//! Spin part (lateral), added to the lateral component:
//! `F_yS = −(9/16)·a·N·μ·K_M·[1 + 6.3(1 − e^{−a/b})]·φ/s_C`,
//! `K_M = |ε_S|(δ³/3 − δ²/2 + 1/6) − (1/3)√((1 − δ²)³)`, `δ = (ε_S² − 1)/(ε_S² + 1)`,
//! `ε_S = (8/3)·G·b·√(ab)·C23·|s_yC| / (N·μ·[1 + 6.3(1 − e^{−a/b})])`.
//! Friction falls with slip velocity `w = s_C·v`: `μ = μ0·[(1 − A)·e^{−B·w} + A]`.
//! For small creepage the creep part is Kalker's linear theory; the spin part is Kalker's
//! `C23` term times `|s_yC|/s_C` (exactly Kalker's where ξ = 0).
//!
//! # Spin added apart ([`polach_added_spin`])
//! The creep part from `s` instead of `s_C` (ε from `s`, components `F·ξ/s`, `F·η/s`), the spin
//! part as above but with `ε_S` from `s_C` (Kalker's `C23` term for small creepage whatever ξ),
//! added on top, and the sum limited to μN. Against CONTACT (`cargo xtask contact
//! --manchester`) the longitudinal force of a spinning contact keeps the creep part's full
//! value here, where the published method lowers it by `s/s_C`.
//!
//! The formulas give forces in the direction of the creepage; the wheel gets the opposite.

use super::creepage::CreepInput;

/// Polach 2005 parameters. The default (`kA = kS = 1`, `A = 1`) is the 1999 law with constant
/// friction, whose initial slope is exactly Kalker's linear theory.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PolachParams {
    /// Reduction of the initial creep slope in the adhesion area, 0 < kA ≤ 1.
    pub k_a: f64,
    /// Reduction in the slip area, 0 < kS ≤ kA.
    pub k_s: f64,
    /// Ratio of friction at infinite to zero slip velocity, 0 < A ≤ 1.
    pub friction_ratio: f64,
    /// Exponential friction decrease B \[s/m\] with slip velocity, ≥ 0.
    pub friction_decay: f64,
}

impl PolachParams {
    /// `kA = kS = 1`, `A = 1`, `B = 0`.
    pub const DEFAULT: Self = Self {
        k_a: 1.0,
        k_s: 1.0,
        friction_ratio: 1.0,
        friction_decay: 0.0,
    };
}

impl Default for PolachParams {
    fn default() -> Self {
        Self::DEFAULT
    }
}

/// |(x, y)| without `hypot`'s care for overflow, which creepages and forces never near
/// (`hypot` costs several times more).
fn norm(x: f64, y: f64) -> f64 {
    (x * x + y * y).sqrt()
}

/// Friction coefficient at slip velocity `w` \[m/s\].
fn friction(mu0: f64, w: f64, p: &PolachParams) -> f64 {
    if p.friction_ratio < 1.0 {
        mu0 * ((1.0 - p.friction_ratio) * (-p.friction_decay * w).exp() + p.friction_ratio)
    } else {
        mu0
    }
}

/// The creep part's magnitude per unit of `sr` (the resultant creepage it is computed from),
/// finite as `sr` → 0.
fn creep_per_creepage(c: &CreepInput, p: &PolachParams, mu: f64, sr: f64) -> f64 {
    let (a, b, n) = (c.a, c.b, c.normal_force);
    let s = norm(c.xi, c.eta);
    let (cx, cy) = if s > 0.0 {
        (c.kalker.c11 * c.xi / s, c.kalker.c22 * c.eta / s)
    } else {
        (c.kalker.c11, 0.0)
    };
    let stiff = 3.0 / 8.0 * c.shear_modulus / a * norm(cx, cy);
    // ε per unit creepage.
    let eps_per_s = 2.0 / 3.0 * stiff * std::f64::consts::PI * a * a * b / (n * mu);
    let eps = eps_per_s * sr;
    let atan_term = if eps > 1e-8 {
        (p.k_s * eps).atan() / sr
    } else {
        p.k_s * eps_per_s
    };
    2.0 * n * mu / std::f64::consts::PI
        * (p.k_a * eps_per_s / (1.0 + (p.k_a * eps).powi(2)) + atan_term)
}

/// Lateral creepage with spin `s_yC`.
fn spin_lateral(c: &CreepInput) -> f64 {
    let eta_c = c.eta + c.phi * c.a;
    if eta_c.abs() > c.eta.abs() {
        eta_c
    } else {
        c.eta
    }
}

/// The spin part `F_yS` (in the direction of φ) with `ε_S` from creepage `se` and the
/// division by `s_c`.
fn spin_part(c: &CreepInput, mu: f64, se: f64, s_c: f64) -> f64 {
    let (a, b, n) = (c.a, c.b, c.normal_force);
    let shape = 1.0 + 6.3 * (1.0 - (-a / b).exp());
    let eps_s =
        8.0 / 3.0 * c.shear_modulus * b * (a * b).sqrt() * c.kalker.c23 * se / (n * mu * shape);
    let d = (eps_s * eps_s - 1.0) / (eps_s * eps_s + 1.0);
    let k_m = eps_s.abs() * (d.powi(3) / 3.0 - d * d / 2.0 + 1.0 / 6.0)
        - (1.0 - d * d).powi(3).sqrt() / 3.0;
    -9.0 / 16.0 * a * n * mu * k_m * shape * c.phi / s_c
}

/// Polach's method as published: tangential force `[Fx, Fy]` \[N\] on the wheel.
pub fn polach(c: &CreepInput, p: &PolachParams) -> [f64; 2] {
    let s_yc = spin_lateral(c);
    let s_c = norm(c.xi, s_yc);
    if s_c == 0.0 {
        return [0.0; 2];
    }
    let mu = friction(c.mu, s_c * c.speed.abs(), p);
    let f = creep_per_creepage(c, p, mu, s_c);
    let mut fy = f * c.eta;
    if c.phi != 0.0 {
        fy += spin_part(c, mu, s_yc.abs(), s_c);
    }
    [-f * c.xi, -fy]
}

/// Polach's creep part with the spin part added apart and the sum limited to μN (see the
/// module docs): tangential force `[Fx, Fy]` \[N\] on the wheel.
pub fn polach_added_spin(c: &CreepInput, p: &PolachParams) -> [f64; 2] {
    let s = norm(c.xi, c.eta);
    let mu = friction(c.mu, s * c.speed.abs(), p);
    let f = creep_per_creepage(c, p, mu, s);
    let mut fx = f * c.xi;
    let mut fy = f * c.eta;
    if c.phi != 0.0 {
        let s_yc = spin_lateral(c);
        let s_c = if s_yc != c.eta { norm(c.xi, s_yc) } else { s };
        fy += spin_part(c, mu, s_c, s_c);
    }
    // Never above the friction limit in total (the spin part is added on top of the creep part).
    let total = norm(fx, fy);
    if total > mu * c.normal_force {
        fx *= mu * c.normal_force / total;
        fy *= mu * c.normal_force / total;
    }
    [-fx, -fy]
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::contact::KalkerCoefficients;

    fn case(xi: f64, eta: f64, phi: f64) -> CreepInput {
        let (a, b) = (6e-3, 4e-3);
        CreepInput {
            a,
            b,
            normal_force: 50e3,
            mu: 0.3,
            xi,
            eta,
            phi,
            kalker: KalkerCoefficients::new(a / b, 0.28),
            shear_modulus: 82e9,
            speed: 20.0,
        }
    }

    #[test]
    fn pure_spin_is_kalker_c23_for_small_spin() {
        let c = case(0.0, 0.0, 1e-3);
        let lin = c.linear()[1];
        for f in [
            polach(&c, &PolachParams::DEFAULT),
            polach_added_spin(&c, &PolachParams::DEFAULT),
        ] {
            assert!(
                f[0] == 0.0 && (f[1] / lin - 1.0).abs() < 0.01,
                "{f:?} {lin}"
            );
        }
    }

    #[test]
    fn spin_uses_up_friction_in_the_published_method() {
        // Large ξ with a spin that doubles the lateral creepage: the creep part saturates at
        // μN and is split over s_C = √(ξ² + (φa)²), so Fx = −μN·ξ/s_C (hand calculation:
        // ξ = φa = 0.1 → Fx = −μN/√2).
        let a = 6e-3;
        let c = case(0.1, 0.0, 0.1 / a);
        let mu_n = 0.3 * 50e3;
        let f = polach(&c, &PolachParams::DEFAULT);
        assert!((f[0] / (-mu_n / 2f64.sqrt()) - 1.0).abs() < 0.01, "{f:?}");
        // Added apart, the creep part keeps its full value μN along ξ (the spin part vanishes
        // in full sliding: K_M → 0 for large ε_S).
        let g = polach_added_spin(&c, &PolachParams::DEFAULT);
        assert!(
            (g[0] / -mu_n - 1.0).abs() < 0.01 && g[1].abs() < 0.01 * mu_n,
            "{g:?}"
        );
        // Without spin both are the same law.
        let c = case(2e-3, -1e-3, 0.0);
        assert_eq!(
            polach(&c, &PolachParams::DEFAULT),
            polach_added_spin(&c, &PolachParams::DEFAULT)
        );
    }
}
