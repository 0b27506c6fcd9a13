//! Secondary suspension: the flexi-coil spring on a tilting rubber-metal pad, paper eqs.
//! (1)–(12), and the four assemblies of one bogie.
//!
//! | equation | where |
//! |---|---|
//! | (1)–(2) resistance against bogie rotation, linear estimate | [`BogieForces::gamma_linear`] |
//! | (3)–(4) lateral stiffness of spring on pad | [`CoilSpring::lateral_stiffness`] |
//! | (5) directional characteristic k_Δ(F_z, β_p, Δ) | [`Characteristic`], [`physics`], [`table`] |
//! | (6)–(10) assembly kinematics | [`kinematics`] |
//! | (11) force along the deformation | [`Characteristic::force`], [`BogieSecondary::evaluate`] |
//! | (12) resistance against bogie rotation from forces | [`BogieForces::gamma`] |
//!
//! SI units throughout (m, N, rad; the table's direction column is in degrees, as named).
//! Body axes: x forward, y left, z up, origin at the bogie pivot.
//!
//! ```
//! use flexiloco::suspension::{BogiePose, BogieSecondary, CharacteristicSource, SecondaryParams};
//!
//! let secondary = BogieSecondary::new(&SecondaryParams::default(), CharacteristicSource::Physics)?;
//! // bogie turned by 14 mrad under the body, as in a 300 m curve
//! let pose = BogiePose { x: 0.0, y: 0.0, yaw: 0.014 };
//! let f = secondary.evaluate(&pose, &[73e3; 4])?;
//! assert!(f.mz < 0.0); // the springs resist the rotation
//! assert!(f.gamma > 0.0 && f.gamma < f.gamma_linear * 1.5); // eq. (12) vs eq. (2), N·m/rad
//! # Ok::<(), flexiloco::suspension::SuspensionError>(())
//! ```

mod bogie;
mod catalogue;
pub mod characteristic;
mod error;
mod grid;
pub mod kinematics;
pub mod physics;
mod spring;
pub mod table;
mod table_parse;

pub use bogie::{
    BogieForces, BogieSecondary, CharacteristicSource, ForceModel, SecondaryParams, SpringState,
    GAMMA_BETA_MIN,
};
pub use characteristic::{Characteristic, ForceK, PadParams, Query};
pub use error::SuspensionError;
pub use grid::Grid;
pub use kinematics::BogiePose;
pub use physics::PhysicsCharacteristic;
pub use spring::{CoilSpring, LateralStiffness, PadStiffness};
pub use table::TableCharacteristic;
