//! The eight wheels' forces of a vehicle output, for tests that compare runs.

use flexiloco::vehicle::Outputs;

/// `[Y11, Q11, Y12, Q12, …, Y42, Q42]` \[N\] (wheelsets from the front, right wheel first).
pub fn wheel_forces(o: &Outputs) -> [f64; 16] {
    let mut f = [0.0; 16];
    let wheels = o.wheelsets.iter().flat_map(|ws| ws.wheels.iter());
    for (n, w) in wheels.enumerate() {
        f[2 * n] = w.y;
        f[2 * n + 1] = w.q;
    }
    f
}
