//! The benchmarks' running cases: the vehicle, and the time at which its state is taken.

use flexiloco::track::TrackParams;
use flexiloco::vehicle::modes::on_straight;
use flexiloco::vehicle::{Locomotive, VehicleConfig};

/// A vehicle configuration and a time \[s\] on its track.
pub struct Case {
    pub cfg: VehicleConfig,
    pub t: f64,
}

/// Steady curving: the default vehicle on the study's 300 m curve at 80 km/h, 20 m into the
/// arc (it starts 10 m before the entry transition).
pub fn arc() -> Case {
    let track = TrackParams::curve_300m();
    let cfg = VehicleConfig {
        start: track.straight_length - 10.0,
        track,
        speed: 80.0 / 3.6,
        ..VehicleConfig::default()
    };
    let t = 130.0 / cfg.speed;
    Case { cfg, t }
}

/// Straight track: the default vehicle at 120 km/h on a long straight without cant
/// ([`on_straight`], as the modal analysis has it), 5 s after the start.
pub fn straight() -> Case {
    Case {
        cfg: on_straight(&VehicleConfig::default(), 120.0 / 3.6),
        t: 5.0,
    }
}

impl Case {
    /// The state at `t`, integrated from the start with the configuration's solver.
    pub fn state(&self) -> Vec<f64> {
        let mut loco = Locomotive::new(self.cfg.clone()).expect("the default vehicle builds");
        loco.advance_to(self.t).expect("the default vehicle runs");
        loco.state().to_vec()
    }
}
