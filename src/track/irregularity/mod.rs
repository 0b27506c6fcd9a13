//! Track irregularities: the displacement of both rails from the designed track under each
//! wheel, as a function of the distance s along the track.
//!
//! Two sources: a synthesis from the ERRI B176 spectra ([`spectrum`], [`synthesis`]) and a
//! measured file ([`measured`]). The synthesis makes four independent components — centre
//! line alignment `a`, gauge deviation `g`, centre line level `z` and cross-level angle `θ`
//! — and the rails follow (track axes: y left, z up; b = 0.75 m, [`spectrum::HALF_SPACING`]):
//!
//! ```text
//! right: dy = a − g/2,  dz = z − b θ        left: dy = a + g/2,  dz = z + b θ
//! ```
//!
//! so gauge = dy_left − dy_right and cross level = dz_left − dz_right = 2b θ.
//!
//! The rails are sampled on a fixed grid along the track and joined by cubics ([`mod@line`]), so
//! that every model that has the samples — the synthesis or file itself, or a window of them
//! handed over by a track model — sees the same rails.
//!
//! Wheel positions: wheelset i (from the front) is `offsets[i]` ahead of the reference point
//! whose distance `s` is given (for FlexiLoco the car body centre).

pub mod line;
pub mod measured;
pub mod spectrum;
pub mod synthesis;
#[cfg(test)]
mod tests;

use std::fmt;
use std::path::{Path, PathBuf};

pub use line::{RailLine, RailWindow, SPACING, WINDOW_POINTS};
pub use measured::Measured;
pub use spectrum::{Component, Level, Spectrum};
pub use synthesis::{Synthetic, SyntheticParams};

use super::wheels::WHEELSETS;
use crate::catalogue::Choice;
use line::Source;
use spectrum::HALF_SPACING;

/// The rails under one wheelset, `[right, left]` (FMU j = 1, 2) \[m\].
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct RailPoint {
    /// Lateral displacement (track y, to the left) \[m\].
    pub dy: [f64; 2],
    /// Vertical displacement (track z, up) \[m\].
    pub dz: [f64; 2],
}

impl RailPoint {
    /// The rails from the components `[alignment, gauge, level, cross-level angle]`.
    pub fn from_components([a, g, z, theta]: [f64; 4]) -> Self {
        let h = HALF_SPACING * theta;
        RailPoint {
            dy: [a - 0.5 * g, a + 0.5 * g],
            dz: [z - h, z + h],
        }
    }
}

/// A rule broken by a parameter, a file or a query.
#[derive(Debug, Clone, PartialEq)]
pub enum IrregularityError {
    /// A parameter outside its range.
    InvalidParameter {
        name: &'static str,
        value: f64,
        rule: &'static str,
    },
    /// A measured file that cannot be read or breaks the format (`line` 0: the whole file).
    File {
        file: PathBuf,
        line: usize,
        reason: String,
    },
    /// A distance outside the measured file's range.
    OutOfRange {
        file: PathBuf,
        s: f64,
        first: f64,
        last: f64,
    },
    /// A non-finite distance.
    NonFiniteDistance { s: f64 },
    /// A rail window's origin that is not a grid point.
    OffGrid { origin: f64 },
    /// A point outside the part of a rail window the cubics can serve.
    OutsideWindow { x: f64, from: f64, to: f64 },
}

impl fmt::Display for IrregularityError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter { name, value, rule } => {
                write!(f, "{name} = {value}: must be {rule}")
            }
            Self::File {
                file,
                line: 0,
                reason,
            } => write!(f, "{}: {reason}", file.display()),
            Self::File { file, line, reason } => {
                write!(f, "{}, line {line}: {reason}", file.display())
            }
            Self::OutOfRange {
                file,
                s,
                first,
                last,
            } => write!(
                f,
                "s = {s} m is outside {} (s from {first} to {last} m): measured irregularities \
                 are not extrapolated",
                file.display()
            ),
            Self::NonFiniteDistance { s } => write!(f, "s = {s}: must be finite"),
            Self::OffGrid { origin } => write!(
                f,
                "window origin {origin} m: must be a multiple of the sample spacing {SPACING} m"
            ),
            Self::OutsideWindow { x, from, to } => write!(
                f,
                "x = {x} m is outside the rail window ({from} to {to} m): the track model's \
                 window lags the vehicle by more than its preview"
            ),
        }
    }
}

impl std::error::Error for IrregularityError {}

/// A run-in: the irregularity grows from zero to its full size along the track,
/// `w(x) = ½·(1 − cos(π·(x − start)/length))` for `start < x < start + length`, 0 before and
/// 1 after (continuous with its slope), so that a vehicle in equilibrium on the designed
/// track does not start on displaced rails.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FadeIn {
    /// Track position \[m\] where the irregularity begins.
    pub start: f64,
    /// Length \[m\] of the ramp (> 0).
    pub length: f64,
}

impl FadeIn {
    /// Checks the values; the error names `fadeIn.start` / `fadeIn.length`.
    pub fn new(start: f64, length: f64) -> Result<Self, IrregularityError> {
        let invalid = |name, value, rule| IrregularityError::InvalidParameter { name, value, rule };
        if !start.is_finite() {
            return Err(invalid("fadeIn.start", start, "finite"));
        }
        if !(length.is_finite() && length > 0.0) {
            return Err(invalid("fadeIn.length", length, "finite and > 0"));
        }
        Ok(FadeIn { start, length })
    }

    /// The weight `w(x)` at track position `x` \[m\].
    pub fn weight(&self, x: f64) -> f64 {
        let u = (x - self.start) / self.length;
        if u <= 0.0 {
            0.0
        } else if u >= 1.0 {
            1.0
        } else {
            0.5 * (1.0 - (std::f64::consts::PI * u).cos())
        }
    }
}

/// Where an irregularity comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SourceKind {
    /// The synthesis from the spectrum ([`synthesis`]).
    Synthetic,
    /// A measured file ([`measured`]).
    File,
}

impl SourceKind {
    /// The sources by name (as `source` names them).
    pub const CHOICES: [Choice<SourceKind>; 2] = [
        Choice {
            name: "synthetic",
            doc: "sum of harmonics from the spectrum, seeded random phases",
            value: SourceKind::Synthetic,
        },
        Choice {
            name: "file",
            doc: "measured CSV file s_m,right_dy_m,right_dz_m,left_dy_m,left_dz_m",
            value: SourceKind::File,
        },
    ];
}

/// An irregular track seen by the four wheelsets.
pub struct TrackIrregularity {
    line: RailLine,
    offsets: [f64; WHEELSETS],
}

/// The offsets of the synthesis's four points: one evaluation makes four samples.
const BLOCK_OFFSETS: [f64; line::BLOCK] = [0.0, SPACING, 2.0 * SPACING, 3.0 * SPACING];

impl TrackIrregularity {
    /// A synthesis from the spectrum; `offsets` \[m\]: each wheelset's position ahead of the
    /// reference point.
    pub fn synthetic(
        p: &SyntheticParams,
        offsets: [f64; WHEELSETS],
    ) -> Result<Self, IrregularityError> {
        Self::checked_offsets(offsets)?;
        let source = Source::Synthetic(Synthetic::new(p, BLOCK_OFFSETS)?);
        Ok(TrackIrregularity {
            line: RailLine::new(source),
            offsets,
        })
    }

    /// A measured file (see [`measured`]).
    pub fn measured(file: &Path, offsets: [f64; WHEELSETS]) -> Result<Self, IrregularityError> {
        Self::checked_offsets(offsets)?;
        let source = Source::Measured(Measured::read(file)?);
        Ok(TrackIrregularity {
            line: RailLine::new(source),
            offsets,
        })
    }

    fn checked_offsets(offsets: [f64; WHEELSETS]) -> Result<(), IrregularityError> {
        match offsets.iter().find(|x| !x.is_finite()) {
            Some(&value) => Err(IrregularityError::InvalidParameter {
                name: "axle positions",
                value,
                rule: "finite",
            }),
            None => Ok(()),
        }
    }

    /// The same track with a run-in ([`FadeIn`]) along the track.
    pub fn with_fade_in(self, fade_in: FadeIn) -> Self {
        TrackIrregularity {
            line: self.line.with_fade_in(fade_in),
            ..self
        }
    }

    /// The rails under each wheelset, the reference point at `s` \[m\]. Allocates nothing
    /// (but an error).
    pub fn under_wheels(&mut self, s: f64) -> Result<[RailPoint; WHEELSETS], IrregularityError> {
        Ok(self.under_wheels_with_slopes(s)?.map(|(r, _)| r))
    }

    /// The rails under each wheelset and their slopes d/ds, the reference point at `s` \[m\].
    pub fn under_wheels_with_slopes(
        &mut self,
        s: f64,
    ) -> Result<[(RailPoint, RailPoint); WHEELSETS], IrregularityError> {
        if !s.is_finite() {
            return Err(IrregularityError::NonFiniteDistance { s });
        }
        let mut out = [(RailPoint::default(), RailPoint::default()); WHEELSETS];
        for (o, x) in out.iter_mut().zip(self.offsets) {
            *o = self.at(s + x)?;
        }
        Ok(out)
    }

    /// The rails at track position `x` \[m\] and their slope d/dx.
    pub fn at(&mut self, x: f64) -> Result<(RailPoint, RailPoint), IrregularityError> {
        self.line.at(x)
    }

    /// The rail window of each wheelset ([`RailLine::window`]), the reference point at `s`.
    pub fn windows(&mut self, s: f64) -> Result<[RailWindow; WHEELSETS], IrregularityError> {
        if !s.is_finite() {
            return Err(IrregularityError::NonFiniteDistance { s });
        }
        let mut out = [RailWindow::default(); WHEELSETS];
        for (o, x) in out.iter_mut().zip(self.offsets) {
            *o = self.line.window(s + x)?;
        }
        Ok(out)
    }
}
