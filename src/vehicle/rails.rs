//! The rails along the track beyond the point inputs: an irregularity the model evaluates
//! itself ([`TrackIrregularity`]) and the rail windows a track model hands over
//! ([`RailWindow`]), both read at each wheelset's own track position at every evaluation of
//! the equations of motion; their displacements add to those of the point inputs.

use crate::track::irregularity::{IrregularityError, RailPoint, RailWindow, TrackIrregularity};
use crate::track::WHEELSETS;

/// What the rails along the track are made of (neither: the designed track).
#[derive(Default)]
pub struct RailsAlong {
    /// An irregularity evaluated by the model itself.
    pub irregularity: Option<TrackIrregularity>,
    /// Each wheelset's rail window from a track model.
    pub windows: Option<[RailWindow; WHEELSETS]>,
}

impl RailsAlong {
    /// The rails of wheelset `i` at track position `x` \[m\] and their slope d/dx, the sum of
    /// the irregularity and the window.
    pub fn at(&mut self, i: usize, x: f64) -> Result<(RailPoint, RailPoint), IrregularityError> {
        let mut sum = (RailPoint::default(), RailPoint::default());
        let mut add = |(r, d): (RailPoint, RailPoint)| {
            for j in 0..2 {
                sum.0.dy[j] += r.dy[j];
                sum.0.dz[j] += r.dz[j];
                sum.1.dy[j] += d.dy[j];
                sum.1.dz[j] += d.dz[j];
            }
        };
        if let Some(t) = &mut self.irregularity {
            add(t.at(x)?);
        }
        if let Some(w) = &self.windows {
            add(w[i].at(x)?);
        }
        Ok(sum)
    }
}

impl std::fmt::Debug for RailsAlong {
    /// Which of the two is present (the samples are not printed).
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("RailsAlong")
            .field("irregularity", &self.irregularity.is_some())
            .field("windows", &self.windows.is_some())
            .finish()
    }
}
