//! The benchmarks' steady-curving case: the study's 300 m curve at 80 km/h, the vehicle
//! 20 m into the arc.

use flexiloco::track::TrackParams;
use flexiloco::vehicle::{Locomotive, VehicleConfig};

/// The default vehicle 10 m before the curve's entry transition at 80 km/h.
pub fn config() -> VehicleConfig {
    let track = TrackParams::curve_300m();
    VehicleConfig {
        start: track.straight_length - 10.0,
        track,
        speed: 80.0 / 3.6,
        ..VehicleConfig::default()
    }
}

/// The time \[s\] at which the vehicle of `cfg` is in the arc (it starts 110 m ahead).
pub fn t_arc(cfg: &VehicleConfig) -> f64 {
    130.0 / cfg.speed
}

/// The state at [`t_arc`], integrated from the start with the configuration's solver.
pub fn state(cfg: &VehicleConfig) -> Vec<f64> {
    let mut loco = Locomotive::new(cfg.clone()).expect("the default vehicle builds");
    loco.advance_to(t_arc(cfg))
        .expect("the default vehicle runs into the arc");
    loco.state().to_vec()
}
