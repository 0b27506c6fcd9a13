//! Adhesion (slip) control: each wheelset's torque is reduced as its longitudinal slip
//! approaches a threshold and cut entirely at and above it.
//!
//! Slip of wheelset i: `σ = (ω r − v) / v` \[1\] (v ≥ [`MIN_SPEED`]). The state is the
//! torque reduction ρ ∈ [0, 1] of each wheelset (torque = (1 − ρ) · demanded torque), a
//! first-order lag towards the reduction the slip asks for,
//!
//! ```text
//! ρ∞(σ) = clamp((σ − (σ_max − Δσ)) / Δσ, 0, 1)     (Δσ > 0: a proportional band below σ_max)
//! ρ∞(σ) = 1 if σ > σ_max, else 0                 (Δσ = 0: all or nothing)
//! ```
//!
//! with the time constant τ_cut while the reduction grows (ρ∞ > ρ) and τ_restore while it
//! falls. Over a step h with the slip held, exactly `ρ(t + h) = ρ∞ + (ρ(t) − ρ∞)·exp(−h/τ)`.
//!
//! Defaults: σ_max = 0.03 (3 %: near the adhesion maximum of dry rail, 1–5 % in the
//! literature), Δσ = 0.01, τ_cut = 0.05 s (an inverter cuts torque within tens of ms),
//! τ_restore = 0.5 s (re-application slower, to avoid hunting).
//!
//! Why a band: with all or nothing, the controller in a co-simulation loop (torque held over
//! the communication step, slip read at its end) is a relay with a delay and chatters. In
//! the 300 m curve at full demand (`cargo xtask cosim`) it shook the leading wheelset's
//! guiding (largest Y/Q 0.65 at 5 ms communication steps against 0.37 coasting) and lifted
//! the leading inner wheel off at 10 ms. With the 1 % band the loop settles (largest slip
//! 2.05 %, Y/Q 0.26) and 5 ms and 10 ms give the same quasi-static forces to 0.01 kN.

use super::{check, TractionError, WHEELSETS};

/// Smallest speed at which slip is defined \[m/s\] (as FlexiLoco's `v`).
pub const MIN_SPEED: f64 = 0.5;

/// Longitudinal slip `(ω r − v) / v` \[1\].
pub fn slip(omega: f64, radius: f64, v: f64) -> f64 {
    (omega * radius - v) / v
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdhesionParams {
    /// Slip above which the torque is cut, σ_max \[1\] (> 0).
    pub slip_threshold: f64,
    /// Time constant of the cut \[s\] (> 0).
    pub cut_time: f64,
    /// Time constant of the restoration \[s\] (> 0).
    pub restore_time: f64,
    /// Width Δσ of the proportional band below the threshold \[1\] (0 … σ_max; 0: all or
    /// nothing).
    pub slip_band: f64,
}

impl Default for AdhesionParams {
    fn default() -> Self {
        AdhesionParams {
            slip_threshold: 0.03,
            cut_time: 0.05,
            restore_time: 0.5,
            slip_band: 0.01,
        }
    }
}

/// The controller of the four wheelsets.
#[derive(Debug, Clone, PartialEq)]
pub struct AdhesionControl {
    p: AdhesionParams,
    /// Torque reduction ρ of each wheelset \[1\].
    reduction: [f64; WHEELSETS],
}

impl AdhesionControl {
    /// No reduction at the start.
    pub fn new(p: AdhesionParams) -> Result<Self, TractionError> {
        let pos = "finite and > 0";
        check(
            "adhesion.slipThreshold",
            p.slip_threshold,
            p.slip_threshold > 0.0,
            pos,
        )?;
        check("adhesion.cutTime", p.cut_time, p.cut_time > 0.0, pos)?;
        check(
            "adhesion.restoreTime",
            p.restore_time,
            p.restore_time > 0.0,
            pos,
        )?;
        check(
            "adhesion.slipBand",
            p.slip_band,
            (0.0..=p.slip_threshold).contains(&p.slip_band),
            "in 0 ... adhesion.slipThreshold",
        )?;
        Ok(AdhesionControl {
            p,
            reduction: [0.0; WHEELSETS],
        })
    }

    /// Torque reductions ρ \[1\].
    pub fn reduction(&self) -> &[f64; WHEELSETS] {
        &self.reduction
    }

    /// Sets the reductions (an FMU state); each must be in [0, 1].
    pub fn set_reduction(&mut self, r: [f64; WHEELSETS]) -> Result<(), TractionError> {
        for x in r {
            check(
                "adhesion reduction",
                x,
                (0.0..=1.0).contains(&x),
                "in 0 ... 1",
            )?;
        }
        self.reduction = r;
        Ok(())
    }

    /// Advances every wheelset by `h` \[s\] with its slip held.
    pub fn advance(&mut self, slip: &[f64; WHEELSETS], h: f64) -> Result<(), TractionError> {
        check("h", h, h >= 0.0, "finite and >= 0 s")?;
        for (i, s) in slip.iter().enumerate() {
            check("wheelset slip", *s, true, "finite (v >= 0.5 m/s)")?;
            let target = self.target(*s);
            let r = &mut self.reduction[i];
            let tau = if target > *r {
                self.p.cut_time
            } else {
                self.p.restore_time
            };
            *r = target + (*r - target) * (-h / tau).exp();
        }
        Ok(())
    }

    /// The reduction ρ∞ \[1\] the slip `s` asks for (module docs).
    pub fn target(&self, s: f64) -> f64 {
        let (max, band) = (self.p.slip_threshold, self.p.slip_band);
        if band > 0.0 {
            ((s - (max - band)) / band).clamp(0.0, 1.0)
        } else if s > max {
            1.0
        } else {
            0.0
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slip_by_hand() {
        // 20 m/s, r = 0.625 m: rolling is 32 rad/s; 33.6 rad/s is 5 % slip.
        assert!((slip(33.6, 0.625, 20.0) - 0.05).abs() < 1e-12);
        assert_eq!(slip(32.0, 0.625, 20.0), 0.0);
    }

    #[test]
    fn cuts_above_the_threshold_and_restores_below() {
        let mut c = AdhesionControl::new(AdhesionParams::default()).unwrap();
        // Wheelset 2 slips 5 % (> 3 %), the others 1 %.
        let slips = [0.01, 0.05, 0.01, 0.01];
        c.advance(&slips, 0.05).unwrap();
        // One cut time constant: 1 − e^-1 = 0.632 of the torque gone; the others untouched.
        let r = *c.reduction();
        assert!((r[1] - (1.0 - (-1.0f64).exp())).abs() < 1e-12);
        assert_eq!([r[0], r[2], r[3]], [0.0; 3]);
        // Exact over any split of the interval (a linear lag with the slip held).
        let mut d = AdhesionControl::new(AdhesionParams::default()).unwrap();
        for _ in 0..50 {
            d.advance(&slips, 0.001).unwrap();
        }
        assert!((d.reduction()[1] - r[1]).abs() < 1e-12);
        // Slip back at 1 %: restoration with 0.5 s.
        c.advance(&[0.01; 4], 0.5).unwrap();
        assert!((c.reduction()[1] - r[1] * (-1.0f64).exp()).abs() < 1e-12);
        // All or nothing (no band): at exactly the threshold there is no cut.
        let relay = AdhesionParams {
            slip_band: 0.0,
            ..AdhesionParams::default()
        };
        let mut e = AdhesionControl::new(relay).unwrap();
        e.advance(&[0.03; 4], 1.0).unwrap();
        assert_eq!(*e.reduction(), [0.0; 4]);
    }

    #[test]
    fn proportional_band_below_the_threshold() {
        let c = AdhesionControl::new(AdhesionParams::default()).unwrap();
        // Band 2 % … 3 %: none at 2 %, half at 2.5 %, all at 3 % and above.
        for (s, want) in [
            (0.0, 0.0),
            (0.02, 0.0),
            (0.025, 0.5),
            (0.0275, 0.75),
            (0.03, 1.0),
            (0.08, 1.0),
        ] {
            assert!(
                (c.target(s) - want).abs() < 1e-12,
                "slip {s}: {}",
                c.target(s)
            );
        }
        // At 2.5 % slip held the reduction settles at one half: growing with τ_cut from 0,
        // 0.5·(1 − e^-1) after 0.05 s; falling with τ_restore from 1, 0.5 + 0.5·e^-1 after
        // 0.5 s.
        let mut up = c.clone();
        up.advance(&[0.025; 4], 0.05).unwrap();
        assert!((up.reduction()[0] - 0.5 * (1.0 - (-1.0f64).exp())).abs() < 1e-12);
        let mut down = c.clone();
        down.set_reduction([1.0; 4]).unwrap();
        down.advance(&[0.025; 4], 0.5).unwrap();
        assert!((down.reduction()[0] - (0.5 + 0.5 * (-1.0f64).exp())).abs() < 1e-12);
        up.advance(&[0.025; 4], 10.0).unwrap();
        assert!((up.reduction()[0] - 0.5).abs() < 1e-12);
    }

    #[test]
    fn bad_values_are_named() {
        let p = AdhesionParams {
            cut_time: 0.0,
            ..AdhesionParams::default()
        };
        let e = AdhesionControl::new(p).unwrap_err().to_string();
        assert_eq!(e, "adhesion.cutTime = 0: must be finite and > 0");
        let wide = AdhesionParams {
            slip_band: 0.05,
            ..AdhesionParams::default()
        };
        let e = AdhesionControl::new(wide).unwrap_err().to_string();
        assert!(e.starts_with("adhesion.slipBand = 0.05"), "{e}");
        let mut c = AdhesionControl::new(AdhesionParams::default()).unwrap();
        assert!(c.set_reduction([0.0, 1.5, 0.0, 0.0]).is_err());
        assert!(c.advance(&[f64::NAN; 4], 0.1).is_err());
    }
}
