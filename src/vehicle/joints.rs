//! Joint elements between pairs of bodies: where they attach, how far they are deflected,
//! and where their forces go. Each element is evaluated in the lower body's frame.

use nalgebra::Vector3;

use super::kinematics::{BodyMotion, Link, PointMotion};
use super::layout::{Stations, STATIONS};
use super::loads::Loads;

/// The kinematic state of all bodies with translational DOFs, and the frame links.
#[derive(Debug, Clone, Copy)]
pub struct Kin {
    /// Motion of each station's body in its own frame.
    pub m: [BodyMotion; STATIONS],
}

/// One attachment: the same physical point on body A (upper) and body B (lower).
#[derive(Debug, Clone, Copy)]
pub struct Joint {
    a: usize,
    b: usize,
    ra: Vector3<f64>,
    rb: Vector3<f64>,
}

impl Joint {
    /// The joint at the vehicle point `(X, Y, Z)` between stations `a` and `b`.
    pub fn new(st: &Stations, a: usize, b: usize, point: [f64; 3]) -> Self {
        Self {
            a,
            b,
            ra: st.offset(a, point).into(),
            rb: st.offset(b, point).into(),
        }
    }

    /// Offset of the point from B's centre of gravity \[m\].
    pub fn rb(&self) -> Vector3<f64> {
        self.rb
    }

    /// Offset of the point from A's centre of gravity \[m\].
    pub fn ra(&self) -> Vector3<f64> {
        self.ra
    }

    /// Deflection `p_A − p_B` and its rate, in B's frame; zero in the nominal position on
    /// straight track. Inlined, so that a caller pays only for the components it reads.
    #[inline(always)]
    pub fn delta(&self, kin: &Kin, link: &Link) -> PointMotion {
        let pa = link.to_b(&kin.m[self.a].point(&self.ra));
        let pb = kin.m[self.b].point(&self.rb);
        PointMotion {
            p: pa.p - pb.p,
            v: pa.v - pb.v,
        }
    }

    /// Applies the force `f` on A (B's axes) to A, and `−f` to B.
    #[inline(always)]
    pub fn load(&self, loads: &mut Loads, link: &Link, f: Vector3<f64>) {
        loads.add(self.b, &self.rb, &-f);
        loads.add(self.a, &self.ra, &link.vector_to_a(&f));
    }
}
