//! The designed alignment: straight, clothoid with linear cant ramp, arc, clothoid, straight.
//!
//! Along the transition of length `L_t` the curvature grows linearly, `|κ| = u/(R·L_t)`, and the
//! cant linearly, `D = D_arc·u/L_t` (the usual straight-line ramp; the cant angle follows from
//! `tan φ_t = D/2s0`, see [`super::cant`]). The layout is symmetric about the middle of the
//! arc; the plan position of the second half is the mirror image of the first.

use super::cant::CONTACT_SPACING;
use super::clothoid::{local_position, MAX_TRANSITION_HEADING};
use super::error::{check, TrackError};

/// Direction of the curve in running direction.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CurveDirection {
    /// Right-hand curve (turns towards −y); `track.direction = +1`.
    Right,
    /// Left-hand curve (turns towards +y); `track.direction = −1`.
    Left,
}

impl CurveDirection {
    /// From the FMU convention: +1 right-hand, −1 left-hand.
    pub fn from_sign(sign: i32) -> Result<Self, TrackError> {
        match sign {
            1 => Ok(Self::Right),
            -1 => Ok(Self::Left),
            _ => Err(TrackError::InvalidParameter {
                name: "track.direction",
                value: f64::from(sign),
                rule: "+1 (right-hand curve) or -1 (left-hand curve)",
            }),
        }
    }

    /// +1 for right-hand, −1 for left-hand.
    pub fn sign(self) -> f64 {
        match self {
            Self::Right => 1.0,
            Self::Left => -1.0,
        }
    }
}

/// Parameters of the designed track (FlexiLoco's parameters `track.*`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackParams {
    /// Radius of the circular arc `R` \[m\], > 0.
    pub radius: f64,
    /// Cant in the arc `D` \[m\]: height of the outer rail above the inner, 0 ≤ D < 2s0.
    pub cant: f64,
    /// Length of each straight (entry and exit) \[m\], ≥ 0.
    pub straight_length: f64,
    /// Length of each clothoid transition `L_t` \[m\], ≥ 0; > 0 when the cant is > 0.
    pub transition_length: f64,
    /// Length of the constant-radius arc \[m\], ≥ 0.
    pub arc_length: f64,
    /// Curve direction.
    pub direction: CurveDirection,
}

impl TrackParams {
    /// The 300 m curve study's track: R = 300 m right-hand, D = 150 mm, 100 m straights,
    /// 100 m transitions (ramp 1.5 mm/m, heading change 0.167 rad) and a 300 m arc.
    pub fn curve_300m() -> Self {
        Self {
            radius: 300.0,
            cant: 0.150,
            straight_length: 100.0,
            transition_length: 100.0,
            arc_length: 300.0,
            direction: CurveDirection::Right,
        }
    }

    /// Checks every rule; the error names the first parameter that breaks one.
    pub fn validate(&self) -> Result<(), TrackError> {
        let r = check("track.radius", self.radius, "finite and > 0 m", |r| r > 0.0)?;
        check(
            "track.cant",
            self.cant,
            "finite, >= 0 m and < 2s0 = 1.5 m",
            |d| (0.0..CONTACT_SPACING).contains(&d),
        )?;
        check(
            "track.straightLength",
            self.straight_length,
            "finite and >= 0 m",
            |l| l >= 0.0,
        )?;
        check(
            "track.arcLength",
            self.arc_length,
            "finite and >= 0 m",
            |l| l >= 0.0,
        )?;
        let lt = check(
            "track.transitionLength",
            self.transition_length,
            "finite and >= 0 m",
            |l| l >= 0.0,
        )?;
        if self.cant > 0.0 && lt == 0.0 {
            return Err(TrackError::InvalidParameter {
                name: "track.transitionLength",
                value: lt,
                rule: "> 0 m when track.cant > 0 (the cant is ramped along the transition)",
            });
        }
        if lt / (2.0 * r) > MAX_TRANSITION_HEADING {
            return Err(TrackError::InvalidParameter {
                name: "track.transitionLength",
                value: lt,
                rule: "<= pi * track.radius (a transition turns the track by at most 90 degrees)",
            });
        }
        Ok(())
    }
}

/// Part of the alignment a distance lies in.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Section {
    /// Before the entry transition (including s < 0).
    EntryStraight,
    /// Curvature and cant growing.
    EntryTransition,
    /// Constant radius and cant.
    Arc,
    /// Curvature and cant decreasing.
    ExitTransition,
    /// After the exit transition (including beyond the end).
    ExitStraight,
}

/// Track geometry at one distance `s`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackPoint {
    /// Section the point lies in.
    pub section: Section,
    /// Signed curvature `κ = dψ/ds` [1/m] (negative in a right-hand curve).
    pub curvature: f64,
    /// `dκ/ds` [1/m²].
    pub curvature_rate: f64,
    /// Cant `D` \[m\] ≥ 0.
    pub cant: f64,
    /// `dD/ds` \[1\].
    pub cant_rate: f64,
    /// Signed cant angle `φ_t` \[rad\] (roll about +x, positive left rail up).
    pub cant_angle: f64,
    /// `(sin, cos)` of [`TrackPoint::cant_angle`].
    pub cant_angle_sin_cos: (f64, f64),
    /// `dφ_t/ds` [rad/m].
    pub cant_angle_rate: f64,
    /// `d²φ_t/ds²` [rad/m²] (inside a section; the kinks at section ends are not impulses here).
    pub cant_angle_rate2: f64,
    /// Heading `ψ` \[rad\] of the tangent, from +x towards +y.
    pub heading: f64,
}

/// The validated designed track.
#[derive(Debug, Clone, PartialEq)]
pub struct Track {
    params: TrackParams,
    /// Section ends s1..s4 and the total length \[m\].
    ends: [f64; 5],
    /// The arc's cant angle φ = σ·atan(D/2s0) \[rad\] and its (sin, cos), computed once (the
    /// straights have none).
    arc_cant_angle: (f64, (f64, f64)),
}

/// The cant angle atan(σ·q) \[rad\] for the signed `σ·q` = σ·D/2s0, with its (sin, cos).
fn cant_angle(signed_q: f64) -> (f64, (f64, f64)) {
    let phi = signed_q.atan();
    (phi, phi.sin_cos())
}

impl Track {
    /// Validates the parameters and builds the track.
    pub fn new(params: TrackParams) -> Result<Self, TrackError> {
        params.validate()?;
        let s1 = params.straight_length;
        let s2 = s1 + params.transition_length;
        let s3 = s2 + params.arc_length;
        let s4 = s3 + params.transition_length;
        Ok(Self {
            params,
            ends: [s1, s2, s3, s4, s4 + params.straight_length],
            arc_cant_angle: cant_angle(params.direction.sign() * params.cant / CONTACT_SPACING),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// Length of the designed layout from the start of the entry straight to the end of the exit
    /// straight \[m\].
    pub fn length(&self) -> f64 {
        self.ends[4]
    }

    /// Range of `s` \[m\] with constant radius and cant (the study's evaluation window).
    pub fn arc_range(&self) -> std::ops::Range<f64> {
        self.ends[1]..self.ends[2]
    }

    /// Section containing `s` (half-open: a section end belongs to the following section).
    pub fn section(&self, s: f64) -> Section {
        let [s1, s2, s3, s4, _] = self.ends;
        if s < s1 {
            Section::EntryStraight
        } else if s < s2 {
            Section::EntryTransition
        } else if s < s3 {
            Section::Arc
        } else if s < s4 {
            Section::ExitTransition
        } else {
            Section::ExitStraight
        }
    }

    /// Signed arc curvature `κ_arc = −direction/R` [1/m].
    fn arc_curvature(&self) -> f64 {
        -self.params.direction.sign() / self.params.radius
    }

    /// Geometry at distance `s` \[m\]; fails only for non-finite `s`.
    #[inline]
    pub fn at(&self, s: f64) -> Result<TrackPoint, TrackError> {
        if !s.is_finite() {
            return Err(TrackError::NonFiniteDistance { s });
        }
        let [s1, s2, _, s4, _] = self.ends;
        let p = &self.params;
        let lt = p.transition_length;
        let ka = self.arc_curvature();
        let turn = ka * (lt + p.arc_length); // heading change of the whole curve
        let section = self.section(s);
        // (κ, dκ/ds, D, dD/ds, ψ) per section.
        let (kappa, dkappa, cant, dcant, heading) = match section {
            Section::EntryStraight => (0.0, 0.0, 0.0, 0.0, 0.0),
            Section::EntryTransition => {
                let u = s - s1;
                (
                    ka * u / lt,
                    ka / lt,
                    p.cant * u / lt,
                    p.cant / lt,
                    ka * u * u / (2.0 * lt),
                )
            }
            Section::Arc => (ka, 0.0, p.cant, 0.0, ka * (0.5 * lt + (s - s2))),
            Section::ExitTransition => {
                let u = s4 - s;
                let psi = turn - ka * u * u / (2.0 * lt);
                (ka * u / lt, -ka / lt, p.cant * u / lt, -p.cant / lt, psi)
            }
            Section::ExitStraight => (0.0, 0.0, 0.0, 0.0, turn),
        };
        // φ = σ·atan(q), q = D/2s0: φ' = σ q'/(1+q²), φ'' = −2σ q q'²/(1+q²)² (q'' = 0).
        let sigma = p.direction.sign();
        let q = cant / CONTACT_SPACING;
        let dq = dcant / CONTACT_SPACING;
        let w = 1.0 / (1.0 + q * q);
        let (cant_angle, cant_angle_sin_cos) = match section {
            Section::Arc => self.arc_cant_angle,
            Section::EntryStraight | Section::ExitStraight => (0.0, (0.0, 1.0)),
            _ => cant_angle(sigma * q),
        };
        Ok(TrackPoint {
            section,
            curvature: kappa,
            curvature_rate: dkappa,
            cant,
            cant_rate: dcant,
            cant_angle,
            cant_angle_sin_cos,
            cant_angle_rate: sigma * dq * w,
            cant_angle_rate2: -2.0 * sigma * q * dq * dq * w * w,
            heading,
        })
    }

    /// Plan position `(x, y)` \[m\] of the centre line at `s` \[m\], origin at the start of the
    /// entry straight, x along it. Closed form: straight lines, Fresnel series on the
    /// transitions ([`super::clothoid`]), exact chords on the arc, mirror image for the second
    /// half.
    pub fn position(&self, s: f64) -> Result<(f64, f64), TrackError> {
        if !s.is_finite() {
            return Err(TrackError::NonFiniteDistance { s });
        }
        let mid = 0.5 * self.ends[4];
        if s <= mid {
            return Ok(self.first_half_position(s));
        }
        // Mirror of the point at S − s about the normal to the track at the middle of the arc.
        let (px, py) = self.first_half_position(self.ends[4] - s);
        let (mx, my) = self.first_half_position(mid);
        let psi_m =
            0.5 * self.arc_curvature() * (self.params.transition_length + self.params.arc_length);
        let (tx, ty) = (psi_m.cos(), psi_m.sin());
        let along = (px - mx) * tx + (py - my) * ty;
        Ok((px - 2.0 * along * tx, py - 2.0 * along * ty))
    }

    /// Position for `s` up to the middle of the arc.
    fn first_half_position(&self, s: f64) -> (f64, f64) {
        let [s1, s2, ..] = self.ends;
        let p = &self.params;
        let lt = p.transition_length;
        let side = -p.direction.sign(); // +1: curve turns left (towards +y)
        let spiral = |u: f64| {
            let (x, y) = local_position(u, u * u / (2.0 * p.radius * lt));
            (s1 + x, side * y)
        };
        if s <= s1 {
            (s, 0.0)
        } else if s <= s2 {
            spiral(s - s1)
        } else {
            // Chord from the arc start: length 2R·sin(Δψ/2) along ψ2 + Δψ/2.
            let (x2, y2) = if lt > 0.0 { spiral(lt) } else { (s1, 0.0) };
            let ka = self.arc_curvature();
            let psi2 = 0.5 * ka * lt;
            let dpsi = ka * (s - s2);
            let chord = 2.0 * p.radius * (0.5 * dpsi.abs()).sin();
            let dir = psi2 + 0.5 * dpsi;
            (x2 + chord * dir.cos(), y2 + chord * dir.sin())
        }
    }
}
