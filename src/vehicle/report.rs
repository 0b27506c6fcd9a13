//! What one evaluation of the equations of motion found (for the outputs).

use super::layout::WHEELSETS;
use super::params::{BOGIES, SECONDARY_SPRINGS_PER_BOGIE};
use crate::suspension::{BogieForces, BogiePose};

/// Element forces of the last evaluation.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Report {
    /// Rail-on-wheel force `[X, Y, Q]` \[N\], track axes, `[wheelset][0 right, 1 left]`.
    pub wheels: [[[f64; 3]; 2]; WHEELSETS],
    /// Secondary suspension of each bogie (eqs. 9–11; the resistances of eqs. 12 and 2 are
    /// left to [`super::Model::outputs`], which alone needs them).
    pub secondary: [BogieForces; BOGIES],
    /// Pose of each bogie frame relative to the body that the secondary was evaluated at.
    pub secondary_pose: [BogiePose; BOGIES],
    /// Vertical load of each spring/pad assembly \[N\] (assembly order of
    /// [`crate::suspension::kinematics::SIDES`]).
    pub spring_fz: [[f64; SECONDARY_SPRINGS_PER_BOGIE]; BOGIES],
    /// Bogie yaw relative to the body β \[rad\].
    pub beta: [f64; BOGIES],
    /// Lateral bump-stop force on the body from each bogie \[N\].
    pub stop_force: [f64; BOGIES],
    /// Longitudinal force of the speed hold on the body \[N\].
    pub hold_force: f64,
}
