//! `cargo xtask ssp`: the SSP 1.0 system FlexiLocoOnTrack ([`Args`] describes it).

mod ssd;
mod system;
#[cfg(test)]
mod tests;

use std::io::Write;
use std::path::{Path, PathBuf};

use zip::write::SimpleFileOptions;

use crate::{env, fmu, Result};

/// The SSP 1.0 system FlexiLocoOnTrack (track, locomotive, traction drive).
///
/// Builds the FMUs and writes the SSP 1.0 archive target/ssp/FlexiLocoOnTrack.ssp:
/// SystemStructure.ssd and the three FMUs under resources/.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The FMUs of the dev profile, the archive in target/ssp-dev/.
    #[arg(long)]
    pub dev: bool,
}

pub fn run(a: Args) -> Result<()> {
    let fmus = fmu::build(a.dev)?;
    let path = write(&fmus, a.dev)?;
    println!("wrote {}", path.display());
    Ok(())
}

/// Writes FlexiLocoOnTrack.ssp from the FMUs in `fmus` into `target/ssp` (`target/ssp-dev`
/// when `dev`); returns its path.
pub fn write(fmus: &Path, dev: bool) -> Result<PathBuf> {
    let system = system::flexiloco_on_track()?;
    let ssd = system.ssd()?;
    let out = env::root().join(if dev { "target/ssp-dev" } else { "target/ssp" });
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    let path = out.join(format!("{}.ssp", system.name));
    let file = std::fs::File::create(&path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<()> {
        zip.start_file(name, opts)
            .and_then(|()| zip.write_all(bytes).map_err(Into::into))
            .map_err(|e| format!("{}: {name}: {e}", path.display()))
    };
    add("SystemStructure.ssd", ssd.as_bytes())?;
    for c in &system.components {
        let fmu = fmus.join(c.file());
        let bytes = std::fs::read(&fmu).map_err(|e| format!("{}: {e}", fmu.display()))?;
        add(&format!("resources/{}", c.file()), &bytes)?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}
