//! `cargo xtask study`: the 300 m curve study ([`Args`] describes it), and the runner of
//! the Python studies.

pub mod plots;
pub mod table;

use std::path::PathBuf;
use std::process::Command;

use crate::options::{finite, forward};
use crate::{env, fmu, Result};

/// The main job: the 300 m curve study through the FlexiLoco FMU.
///
/// Builds and validates the FMUs (release), runs the twelve cases of the 300 m curve study
/// through the FlexiLoco FMU with fmpy (python/flexiloco/study/, parallel over the cores),
/// then draws the figures from target/study/curve300.csv.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// Cant D [m] (flexiloco.study's default: 0.150).
    #[arg(long, value_name = "M", value_parser = finite, allow_negative_numbers = true)]
    pub cant: Option<f64>,
    /// Worker processes (flexiloco.study's default, or 0: one per core).
    #[arg(long, value_name = "N", allow_negative_numbers = true)]
    pub jobs: Option<u32>,
}

pub fn run(a: Args) -> Result<()> {
    let mut options = Vec::new();
    forward(&mut options, "--cant", a.cant);
    forward(&mut options, "--jobs", a.jobs);
    let out = run_python("flexiloco.study", &options)?;
    for path in plots::draw(&out)? {
        println!("wrote {}", path.display());
    }
    Ok(())
}

/// Builds the FMUs (release) and runs the Python module `module` on FlexiLoco.fmu with
/// `--out target/study` and the arguments `options`. Returns the output folder.
pub fn run_python(module: &str, options: &[String]) -> Result<PathBuf> {
    let py = env::python_venv()?;
    let dir = fmu::build(false)?;
    let out = env::root().join("target/study");
    env::run(
        Command::new(py)
            .args(["-m", module])
            .arg(dir.join("FlexiLoco.fmu"))
            .arg("--out")
            .arg(&out)
            .args(options),
    )?;
    Ok(out)
}
