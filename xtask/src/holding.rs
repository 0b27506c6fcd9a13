//! `cargo xtask holding`: what holding the rail inputs costs ([`Args`] describes it).

use crate::{fmu, Result};

/// What holding FlexiLoco's rail inputs costs against input derivatives.
///
/// Builds the release FMUs and runs xtask/python/holding_cost.py on FlexiLoco.fmu: 120 km/h
/// over a sinusoidal rail irregularity of 3 m wavelength, the wheel forces at 10 ms and 1 ms
/// communication steps with held inputs and with first-order input derivatives (tangent and
/// secant), against a reference at 0.1 ms.
#[derive(clap::Args, Debug)]
pub struct Args {}

pub fn run(_: Args) -> Result<()> {
    fmu::run_script("holding_cost.py", &["FlexiLoco"])
}
