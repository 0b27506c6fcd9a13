//! `cargo xtask fmu`: builds and packages the FMUs ([`Args`] describes it); the packaging
//! the other commands use. One binary per platform serves every model: fmi2Instantiate picks
//! the model by GUID.

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use flexiloco::fmi2::model::ModelType;
use flexiloco::fmi2::variables::{Start, Variable};
use flexiloco::models::MODELS;
use zip::write::SimpleFileOptions;

use crate::equations;
use crate::{env, Result};

/// Builds and packages the FMUs into target/fmu.
///
/// Builds the library for linux64 and, where mingw-w64 is installed (or can be), for win64,
/// and packages every model it serves as target/fmu/<modelIdentifier>.fmu, then validates
/// each with fmpy and fails on any problem.
#[derive(clap::Args, Debug)]
pub struct Args {
    /// The dev profile the tests use, into target/fmu-dev/.
    #[arg(long)]
    pub dev: bool,
}

pub fn run(a: Args) -> Result<()> {
    build(a.dev).map(drop)
}

/// Builds and packages the FMUs (release, or the dev profile when `dev`); returns the folder
/// holding them.
pub fn build(dev: bool) -> Result<PathBuf> {
    env::python_venv()?;
    let (profile, folder) = if dev {
        ("dev", "debug")
    } else {
        ("release", "release")
    };
    env::cargo(&["build", "--lib", "-p", "flexiloco", "--profile", profile])?;
    let win64 = build_win64(profile, folder, env::win64_toolchain(false).build)?;
    package_all(folder, win64.as_deref())
}

/// With `toolchain` (see [`env::win64_toolchain`]), cross-builds the library of `profile`
/// for win64 and returns the DLL, `target/<WIN64_TARGET>/<folder>/flexiloco.dll`.
pub fn build_win64(profile: &str, folder: &str, toolchain: bool) -> Result<Option<PathBuf>> {
    if !toolchain {
        return Ok(None);
    }
    let target = env::WIN64_TARGET;
    env::cargo(&[
        "build",
        "--lib",
        "-p",
        "flexiloco",
        "--profile",
        profile,
        "--target",
        target,
    ])?;
    let dll = env::root()
        .join("target")
        .join(target)
        .join(folder)
        .join("flexiloco.dll");
    Ok(Some(dll))
}

/// Packages every model from `target/<folder>/deps/libflexiloco.so` (where both `cargo
/// build` and `cargo test` leave the cdylib) and, when given, the `win64` DLL into
/// `target/fmu` (`target/fmu-dev` for the debug folder), each validated by fmpy.
pub fn package_all(folder: &str, win64: Option<&Path>) -> Result<PathBuf> {
    let py = env::python_venv()?;
    let target = env::root().join("target");
    let so = target.join(folder).join("deps/libflexiloco.so");
    let out = target.join(if folder == "release" {
        "fmu"
    } else {
        "fmu-dev"
    });
    std::fs::create_dir_all(&out).map_err(|e| format!("{}: {e}", out.display()))?;
    for ty in MODELS {
        let path = out.join(format!("{}.fmu", ty.info.model_identifier));
        package(ty, &so, win64, &path)?;
        validate(&py, &path)?;
        println!("wrote {}", path.display());
    }
    Ok(out)
}

/// Builds the release FMUs and runs `xtask/python/<script>` with the venv's python on the
/// FMUs of `models`.
pub fn run_script(script: &str, models: &[&str]) -> Result<()> {
    let py = env::python_venv()?;
    let dir = build(false)?;
    let fmus = models.iter().map(|m| dir.join(format!("{m}.fmu")));
    let script = env::root().join("xtask/python").join(script);
    env::run(Command::new(py).arg(script).args(fmus))
}

fn package(ty: &ModelType, so: &Path, dll: Option<&Path>, path: &Path) -> Result<()> {
    let id = ty.info.model_identifier;
    let description = ty.description()?;
    let read = |p: &Path| std::fs::read(p).map_err(|e| format!("{}: {e}", p.display()));
    let binary = read(so)?;
    let dll = dll.map(read).transpose()?;
    let resources = tempdir(id)?;
    (ty.write_resources)(&resources)?;
    let file = std::fs::File::create(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    let mut add = |name: &str, bytes: &[u8]| -> Result<()> {
        zip.start_file(name, opts)
            .map_err(|e| format!("{}: {name}: {e}", path.display()))?;
        zip.write_all(bytes)
            .map_err(|e| format!("{}: {name}: {e}", path.display()))
    };
    add("modelDescription.xml", description.xml.as_bytes())?;
    add(&format!("binaries/linux64/{id}.so"), &binary)?;
    if let Some(dll) = &dll {
        add(&format!("binaries/win64/{id}.dll"), dll)?;
    }
    add(
        "documentation/index.html",
        documentation(ty, dll.is_some()).as_bytes(),
    )?;
    let mut names: Vec<PathBuf> = std::fs::read_dir(&resources)
        .map_err(|e| format!("{}: {e}", resources.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .collect();
    names.sort();
    for f in names {
        let bytes = read(&f)?;
        let name = f
            .file_name()
            .expect("read_dir entries have names")
            .to_string_lossy();
        add(&format!("resources/{name}"), &bytes)?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    std::fs::remove_dir_all(&resources).map_err(|e| format!("{}: {e}", resources.display()))
}

fn tempdir(id: &str) -> Result<PathBuf> {
    let dir = env::root().join("target/fmu-resources").join(id);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    Ok(dir)
}

/// fmpy's validator: any problem fails the packaging.
fn validate(py: &Path, fmu: &Path) -> Result<()> {
    let script = "import sys\n\
                  from fmpy.validation import validate_fmu\n\
                  problems = validate_fmu(sys.argv[1])\n\
                  if problems: print(*problems, sep='\\n')\n\
                  sys.exit(1 if problems else 0)\n";
    env::run(Command::new(py).arg("-c").arg(script).arg(fmu))
        .map_err(|e| format!("fmpy finds problems in {}: {e}", fmu.display()))
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

/// documentation/index.html: the hand-written description, then every variable, then the
/// paper's equations where the text refers to them (each reference a link to its equation).
fn documentation(ty: &ModelType, win64: bool) -> String {
    let name = ty.info.model_name;
    let mut rows = String::new();
    for v in (ty.variables)() {
        rows += &row(&v);
    }
    let equations = if equations::refers_to_equations(ty.documentation)
        || equations::refers_to_equations(&rows)
    {
        equations::section()
    } else {
        String::new()
    };
    let platforms = if win64 {
        "<code>binaries/linux64</code> (x86_64 Linux, glibc) and <code>binaries/win64</code> \
         (x86_64 Windows 10 or later)"
    } else {
        "<code>binaries/linux64</code> (x86_64 Linux, glibc) only: this copy was built \
         without the mingw-w64 cross toolchain"
    };
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{name}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:auto}}\
         td,th{{padding:2px 8px;text-align:left;vertical-align:top}}\
         tr:target{{background:#ffd}}</style></head><body>\n\
         <h1>{name}</h1>\n<p>{}</p>\n<p>Part of flexiloco, a railway-vehicle-dynamics model after {}.</p>\n\
         <p>Binaries: {platforms}.</p>\n{}\n\
         <h2>Variables</h2>\n<p>SI units throughout.</p>\n\
         <table><tr><th>name</th><th>causality</th><th>type</th><th>unit</th>\
         <th>start</th><th>min</th><th>max</th><th>description</th></tr>\n{}</table>\n\
         {equations}<p>GUID {}</p>\n</body></html>\n",
        escape(ty.info.description),
        equations::CITATION,
        equations::link(ty.documentation),
        equations::link(&rows),
        ty.guid()
    )
}

fn row(v: &Variable) -> String {
    let num = |x: Option<f64>| x.map_or(String::new(), |x| x.to_string());
    let start = match &v.start {
        Some(Start::Real(x)) => x.to_string(),
        Some(Start::Integer(n)) => n.to_string(),
        Some(Start::Boolean(b)) => b.to_string(),
        Some(Start::String(s)) => format!("\"{}\"", escape(s)),
        None => String::new(),
    };
    let (min, max) = v.bounds();
    format!(
        "<tr><td><code>{}</code></td><td>{:?}</td><td>{}</td><td>{}</td><td>{start}</td>\
         <td>{}</td><td>{}</td><td>{}</td></tr>\n",
        escape(&v.name),
        v.causality,
        v.kind.base().name(),
        v.unit().unwrap_or(""),
        num(min),
        num(max),
        escape(&v.description)
    )
}
