//! Both rails along the track as one function of the distance x: samples on the fixed grid
//! x_k = k·[`SPACING`] (k an integer, the same grid for every model), joined by Catmull-Rom
//! cubics, which pass through the samples and are continuous with their slope. Whoever holds
//! the four samples around x — the synthesis or file itself ([`RailLine`]), or a window of
//! samples handed over by a track model ([`RailWindow`]) — gets the same rails, to the bit.
//!
//! A sample is `[right dy, right dz, left dy, left dz]` \[m\] (track axes: y left, z up).

use std::collections::VecDeque;

use super::{FadeIn, IrregularityError, Measured, RailPoint, Synthetic};

/// Grid spacing of the samples \[m\]: eight per metre, so that the cubics keep the amplitude
/// of a 1 m wavelength within 0.9 % (3 m: 0.1 %).
pub const SPACING: f64 = 0.125;

/// Samples of a rail window ([`RailWindow`]): 3 m of track.
pub const WINDOW_POINTS: usize = 24;

/// Samples of a window behind the grid interval of the point it is made for: 0.5 m for a
/// master that hands a model inputs for a point it has already passed.
pub const WINDOW_BEHIND: i64 = 4;

/// Samples kept by a [`RailLine`] (128 m of track): a vehicle of 100 m is served without
/// recomputing.
const KEPT: usize = 1024;

/// Samples the synthesis makes at a time ([`Synthetic`] evaluates four points at once).
pub(super) const BLOCK: usize = 4;

/// One sample: `[right dy, right dz, left dy, left dz]` \[m\].
pub type Sample = [f64; 4];

/// The rails at x and their slope d/dx from the four samples around x: `p` at grid indices
/// k − 1 … k + 2, `u` = x/h − k in [0, 1).
pub fn catmull_rom(p: &[Sample; 4], u: f64) -> (RailPoint, RailPoint) {
    let (mut v, mut d) = ([0.0; 4], [0.0; 4]);
    for q in 0..4 {
        let [p0, p1, p2, p3] = [p[0][q], p[1][q], p[2][q], p[3][q]];
        let a = -p0 + p2;
        let b = 2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3;
        let c = -p0 + 3.0 * p1 - 3.0 * p2 + p3;
        v[q] = 0.5 * (2.0 * p1 + u * (a + u * (b + u * c)));
        d[q] = 0.5 * (a + u * (2.0 * b + 3.0 * u * c)) / SPACING;
    }
    let point = |s: [f64; 4]| RailPoint {
        dy: [s[0], s[2]],
        dz: [s[1], s[3]],
    };
    (point(v), point(d))
}

/// The grid interval of `x`: (k, u) with x = (k + u)·h, 0 ≤ u < 1.
fn interval(x: f64) -> Result<(i64, f64), IrregularityError> {
    if !x.is_finite() {
        return Err(IrregularityError::NonFiniteDistance { s: x });
    }
    let q = x / SPACING;
    let k = q.floor();
    Ok((k as i64, q - k))
}

/// Where the samples come from.
pub(super) enum Source {
    /// The synthesis, built for the offsets `[0, h, 2h, 3h]`: one evaluation at x_k gives the
    /// samples k … k + 3.
    Synthetic(Synthetic),
    Measured(Measured),
}

/// The rails of a synthesis or file along the track: samples made when first needed and kept
/// for the last 1024 grid points (allocates nothing after the first use).
pub struct RailLine {
    source: Source,
    fade_in: Option<FadeIn>,
    /// Grid index of `samples[0]`.
    first: i64,
    /// Consecutive samples; the index after the last is a multiple of [`BLOCK`].
    samples: VecDeque<Sample>,
}

impl RailLine {
    pub(super) fn new(source: Source) -> Self {
        RailLine {
            source,
            fade_in: None,
            first: 0,
            samples: VecDeque::with_capacity(KEPT + BLOCK),
        }
    }

    /// The same line with a run-in ([`FadeIn`]) applied to the samples.
    pub(super) fn with_fade_in(mut self, fade_in: FadeIn) -> Self {
        self.fade_in = Some(fade_in);
        self.samples.clear();
        self
    }

    /// The samples k … k + 3 (k a multiple of [`BLOCK`]).
    fn block(&self, k: i64) -> Result<[Sample; BLOCK], IrregularityError> {
        let x = k as f64 * SPACING;
        let mut out: [Sample; BLOCK] = match &self.source {
            Source::Synthetic(syn) => syn.components(x).map(|c| {
                let r = RailPoint::from_components(c);
                [r.dy[0], r.dz[0], r.dy[1], r.dz[1]]
            }),
            Source::Measured(m) => {
                let mut out = [[0.0; 4]; BLOCK];
                for (j, o) in out.iter_mut().enumerate() {
                    let r = m.at((k + j as i64) as f64 * SPACING)?;
                    *o = [r.dy[0], r.dz[0], r.dy[1], r.dz[1]];
                }
                out
            }
        };
        if let Some(f) = &self.fade_in {
            // The cubics at x reach two samples ahead: the samples' run-in begins two
            // intervals after its start, so that up to the start the rails are exactly the
            // designed track's.
            for (j, o) in out.iter_mut().enumerate() {
                let w = f.weight((k + j as i64 - 2) as f64 * SPACING);
                *o = o.map(|v| w * v);
            }
        }
        Ok(out)
    }

    /// Makes the samples `lo` … `hi` present: on from the present ones (through a gap
    /// shorter than the samples kept), or anew from `lo`.
    fn ensure(&mut self, lo: i64, hi: i64) -> Result<(), IrregularityError> {
        let end = self.first + self.samples.len() as i64;
        if self.samples.is_empty() || lo < self.first || lo > end + KEPT as i64 {
            let start = lo.div_euclid(BLOCK as i64) * BLOCK as i64;
            self.samples.clear();
            self.first = start;
        }
        while self.first + (self.samples.len() as i64) <= hi {
            let k = self.first + self.samples.len() as i64;
            for s in self.block(k)? {
                self.samples.push_back(s);
            }
            while self.samples.len() > KEPT {
                self.samples.pop_front();
                self.first += 1;
            }
        }
        Ok(())
    }

    /// The rails at track position `x` \[m\] and their slope d/dx.
    pub fn at(&mut self, x: f64) -> Result<(RailPoint, RailPoint), IrregularityError> {
        let (k, u) = interval(x)?;
        self.ensure(k - 1, k + 2)?;
        let at = |j: i64| self.samples[(k + j - self.first) as usize];
        Ok(catmull_rom(&[at(-1), at(0), at(1), at(2)], u))
    }

    /// The window of samples for a point at `x` \[m\]: [`WINDOW_POINTS`] samples from
    /// [`WINDOW_BEHIND`] intervals behind x's.
    pub fn window(&mut self, x: f64) -> Result<RailWindow, IrregularityError> {
        let (k, _) = interval(x)?;
        let first = k - WINDOW_BEHIND;
        self.ensure(first, first + WINDOW_POINTS as i64 - 1)?;
        let mut w = RailWindow {
            first,
            samples: [[0.0; 4]; WINDOW_POINTS],
        };
        for (j, s) in w.samples.iter_mut().enumerate() {
            *s = self.samples[(first + j as i64 - self.first) as usize];
        }
        Ok(w)
    }
}

/// A window of consecutive samples from grid index `first` on, as a track model hands it
/// over (its origin x = first·h).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RailWindow {
    /// Grid index of `samples[0]`.
    pub first: i64,
    pub samples: [Sample; WINDOW_POINTS],
}

impl Default for RailWindow {
    fn default() -> Self {
        RailWindow {
            first: 0,
            samples: [[0.0; 4]; WINDOW_POINTS],
        }
    }
}

impl RailWindow {
    /// The window whose origin is at `origin` \[m\] (a grid point: within 1e-6 of k·h).
    pub fn at_origin(origin: f64) -> Result<Self, IrregularityError> {
        let q = origin / SPACING;
        let k = q.round();
        if !(q.is_finite() && (q - k).abs() < 1e-6 / SPACING) {
            return Err(IrregularityError::OffGrid { origin });
        }
        Ok(RailWindow {
            first: k as i64,
            ..RailWindow::default()
        })
    }

    /// Its origin \[m\].
    pub fn origin(&self) -> f64 {
        self.first as f64 * SPACING
    }

    /// Whether the samples both windows hold are the same (windows cut from one line).
    pub fn agrees_with(&self, other: &RailWindow) -> bool {
        let shift = other.first - self.first;
        let n = WINDOW_POINTS as i64;
        (shift.max(0)..n.min(n + shift))
            .all(|j| self.samples[j as usize] == other.samples[(j - shift) as usize])
    }

    /// The rails at `x` \[m\] and their slope d/dx, if the window holds the samples around x.
    pub fn at(&self, x: f64) -> Result<(RailPoint, RailPoint), IrregularityError> {
        let (k, u) = interval(x)?;
        let j = k - 1 - self.first;
        if j < 0 || j + 3 >= WINDOW_POINTS as i64 {
            let from = (self.first + 1) as f64 * SPACING;
            let to = (self.first + WINDOW_POINTS as i64 - 2) as f64 * SPACING;
            return Err(IrregularityError::OutsideWindow { x, from, to });
        }
        let p = &self.samples[j as usize..j as usize + 4];
        Ok(catmull_rom(&[p[0], p[1], p[2], p[3]], u))
    }
}
