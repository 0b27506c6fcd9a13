//! Accumulator of generalised forces per body, in each body's own frame.

use nalgebra::Vector3;

use super::layout::{STATIONS, WHEELSETS};

/// Forces \[N\] and moments about the centre of gravity \[N·m\] on every station's body, and
/// the torques about the axle of wheelsets and drive units \[N·m\].
#[derive(Debug, Clone, Copy, Default)]
pub struct Loads {
    /// Force per station.
    pub f: [Vector3<f64>; STATIONS],
    /// Moment per station.
    pub m: [Vector3<f64>; STATIONS],
    /// Spin torque on each wheelset.
    pub spin: [f64; WHEELSETS],
    /// Torque on each drive unit.
    pub drive: [f64; WHEELSETS],
}

impl Loads {
    /// Adds the force `f` acting at offset `r` from the centre of gravity of station `st`.
    pub fn add(&mut self, st: usize, r: &Vector3<f64>, f: &Vector3<f64>) {
        self.f[st] += f;
        self.m[st] += r.cross(f);
    }

    /// Adds a pure moment.
    pub fn add_moment(&mut self, st: usize, m: &Vector3<f64>) {
        self.m[st] += m;
    }
}
