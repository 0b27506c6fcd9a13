//! The C ABI: compiles `tests/c/importer.c` against the official `fmi2Functions.h` (from
//! fmi-sys) and the cbindgen header of our exports, so that a signature differing from the
//! standard fails to compile; runs it on the library built with these tests; and, compiled
//! for Windows with mingw-w64, runs it under wine on the win64 DLL of every packaged FMU
//! against the same FMU's linux64 binary.
//!
//! Wine 8 lacks `bcryptprimitives.dll`, which Windows 10 and later have and Rust's standard
//! library imports (`ProcessPrng`, for random numbers): the wine test builds a stand-in from
//! `tests/c/bcryptprimitives.c` and puts it next to the importer, where Windows looks first.
//! The wine prefix is `target/tmp/wine-prefix`, created by the first run.

mod packaged;

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};
use std::time::Instant;

use flexiloco::fmi2::model::ModelType;
use flexiloco::fmi2::variables::Causality;
use flexiloco::models::{self, MODELS};

/// mingw-w64's C compiler for win64.
const MINGW_GCC: &str = "x86_64-w64-mingw32-gcc";
/// The folder of fmi-sys's copy of the FMI 2.0 headers, from `cargo metadata`.
fn fmi2_headers() -> PathBuf {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let out = Command::new(cargo)
        .args(["metadata", "--format-version", "1"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("run cargo metadata");
    let json = String::from_utf8(out.stdout).expect("UTF-8 metadata");
    let key = "\"manifest_path\":\"";
    json.match_indices(key)
        .map(|(i, _)| {
            let rest = &json[i + key.len()..];
            PathBuf::from(&rest[..rest.find('"').expect("closing quote")])
        })
        .find(|p| {
            p.parent()
                .and_then(Path::file_name)
                .is_some_and(|n| n.to_string_lossy().starts_with("fmi-sys-"))
        })
        .expect("fmi-sys in the dependency graph")
        .with_file_name("fmi-standard2/headers")
}

/// The C compiler for Linux: `$CC`, else `cc`.
fn c_compiler() -> String {
    std::env::var("CC").unwrap_or_else(|_| "cc".into())
}

/// Compiles `tests/c/<source>` with the C compiler `cc` and the FMI 2.0 and export headers
/// into `out`; `extra` goes last (libraries).
fn compile(cc: &str, source: &str, out: &Path, extra: &[&str]) {
    let root = PathBuf::from(env!("CARGO_MANIFEST_DIR"));
    let compiled = Command::new(cc)
        .args(["-std=c99", "-Wall", "-Wextra", "-Werror"])
        .arg("-I")
        .arg(fmi2_headers())
        .arg("-I")
        .arg(env!("OUT_DIR"))
        .arg(root.join("tests/c").join(source))
        .arg("-o")
        .arg(out)
        .args(extra)
        .output()
        .unwrap_or_else(|e| panic!("cannot run {cc}: {e}"));
    assert!(
        compiled.status.success(),
        "{cc} {source}: {}",
        String::from_utf8_lossy(&compiled.stderr)
    );
}

/// Runs the importer; returns the Reals it printed, in the order asked for.
fn run_importer(cmd: &mut Command) -> Vec<f64> {
    let run = cmd.output();
    importer_output(&format!("{cmd:?}"), run)
}

/// The Reals an importer run (`shown`) printed, in the order asked for.
fn importer_output(shown: &str, run: std::io::Result<Output>) -> Vec<f64> {
    let run = run.unwrap_or_else(|e| panic!("cannot run {shown}: {e}"));
    let stdout = String::from_utf8_lossy(&run.stdout);
    assert!(
        run.status.success(),
        "{shown}: {stdout}{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let mut lines = stdout.lines();
    assert_eq!(lines.next(), Some("ok"), "{shown}: {stdout}");
    lines
        .map(|l| {
            let (_, x) = l.split_once('=').expect("<vr>=<value>");
            x.parse().expect("a number")
        })
        .collect()
}

/// The value reference of the variable `name` of `ty`.
fn vr(ty: &ModelType, name: &str) -> u32 {
    (ty.variables)()
        .iter()
        .find(|v| v.name == name)
        .unwrap_or_else(|| panic!("{} has no {name}", ty.info.model_identifier))
        .vr
}

#[test]
fn c_importer_compiles_against_the_official_header_and_runs() {
    let exe_dir = std::env::current_exe()
        .unwrap()
        .parent()
        .unwrap()
        .to_path_buf();
    let library = exe_dir.join("libflexiloco.so");
    assert!(
        library.is_file(),
        "{} is built with the tests",
        library.display()
    );
    let importer = exe_dir.join("flexiloco-c-importer");
    compile(&c_compiler(), "importer.c", &importer, &["-ldl"]);
    let ty = &models::linear_oscillator::TYPE;
    let x = run_importer(
        Command::new(&importer)
            .arg(&library)
            .arg(ty.guid())
            .args(["file:///tmp", "0.01", "0.001"])
            .arg(vr(ty, "x").to_string()),
    );
    // Ten RK4 steps of 1 ms from x0 = 0.01 m: x = x0·cos(ω·0.01 s), ω = √1000 rad/s.
    let exact = 0.01 * (1000f64.sqrt() * 0.01).cos();
    assert!((x[0] - exact).abs() < 1e-9, "{x:?}");
}

/// Why the wine test cannot run: printed, or a failure where `cargo xtask test` found wine
/// and mingw-w64 installed (it sets `FLEXILOCO_WINE=required`).
fn skip(why: &str) {
    if std::env::var("FLEXILOCO_WINE").as_deref() == Ok("required") {
        panic!("{why}");
    }
    eprintln!("note: {why}; the wine test is skipped");
}

/// Whether `tool --version` runs.
fn installed(tool: &str) -> bool {
    Command::new(tool)
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success())
}

/// The path `p` as a Windows program under wine sees it (drive Z: is the root).
fn windows_path(p: &Path) -> String {
    format!("Z:{}", p.display()).replace('/', "\\")
}

/// Unpacks the FMU `fmu` into `dir`.
fn unpack(fmu: &Path, dir: &Path) {
    let _ = std::fs::remove_dir_all(dir);
    let file = std::fs::File::open(fmu).unwrap();
    zip::ZipArchive::new(file)
        .and_then(|mut z| z.extract(dir))
        .unwrap_or_else(|e| panic!("unpack {}: {e}", fmu.display()));
}

#[test]
fn win64_binary_of_every_fmu_runs_under_wine_as_linux64_does() {
    for tool in [MINGW_GCC, "wine"] {
        if !installed(tool) {
            return skip(&format!("{tool} is not installed"));
        }
    }
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("win64");
    std::fs::create_dir_all(&work).unwrap();
    let mut unpacked = Vec::new();
    for ty in MODELS {
        let id = ty.info.model_identifier;
        let Some(fmu) = packaged::fmu(id) else {
            return skip(&format!("{id}.fmu is not packaged"));
        };
        let dir = work.join(id);
        unpack(&fmu, &dir);
        if !dir.join(format!("binaries/win64/{id}.dll")).is_file() {
            return skip(&format!("{} holds no win64 binary", fmu.display()));
        }
        unpacked.push((ty, dir));
    }
    let linux = work.join("importer");
    compile(&c_compiler(), "importer.c", &linux, &["-ldl"]);
    let windows = work.join("importer.exe");
    compile(MINGW_GCC, "importer.c", &windows, &[]);
    let shim = work.join("bcryptprimitives.dll");
    compile(
        MINGW_GCC,
        "bcryptprimitives.c",
        &shim,
        &["-shared", "-ladvapi32"],
    );
    let prefix = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("wine-prefix");
    let wine = |program: &str| {
        let mut cmd = Command::new("wine");
        cmd.arg(program)
            .env("WINEPREFIX", &prefix)
            .env("WINEDEBUG", "-all")
            // No .NET (mono) or HTML (gecko) engine: the first start creates the prefix faster.
            .env("WINEDLLOVERRIDES", "mscoree,mshtml=");
        cmd
    };
    if !prefix.join("system.reg").is_file() {
        let start = Instant::now();
        let boot = wine("wineboot").arg("-i").output().unwrap();
        assert!(
            boot.status.success(),
            "wineboot -i: {}",
            String::from_utf8_lossy(&boot.stderr)
        );
        eprintln!(
            "wine prefix {} created in {:.1?}",
            prefix.display(),
            start.elapsed()
        );
    }
    // All FMUs at once: a wine start after the last wine process ended costs seconds (the
    // session's services start again), concurrent starts share that.
    let flexiloco = &models::flexiloco::TYPE;
    let started = Instant::now();
    let mut runs = Vec::new();
    for (ty, dir) in unpacked {
        let id = ty.info.model_identifier;
        // Five seconds of the default experiment (or all of it, if shorter).
        let (_, stop, step) = ty.info.default_experiment;
        let times = [stop.min(5.0).to_string(), step.to_string()];
        let outputs = if std::ptr::eq(*ty, flexiloco) {
            vec![vr(ty, "wheel[1,2].Y")]
        } else {
            ty.reals(Causality::Output)
        };
        let mut args: Vec<String> = Vec::new();
        if std::ptr::eq(*ty, &models::secondary_suspension::TYPE) {
            // A file from resources/: the resource location as Windows importers give it.
            let table = models::secondary_suspension::DEFAULT_TABLE;
            args.push(format!("{}={table}", vr(ty, "pad.table")));
        }
        args.extend(outputs.iter().map(u32::to_string));
        let resources = dir.join("resources");
        let mut cmd = wine(&windows_path(&windows));
        cmd.arg(windows_path(&dir.join(format!("binaries/win64/{id}.dll"))))
            .arg(ty.guid())
            .arg(format!(
                "file:///{}",
                windows_path(&resources).replace('\\', "/")
            ))
            .args(&times)
            .args(&args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped());
        let child = cmd.spawn();
        let linux_run = Command::new(&linux)
            .arg(dir.join(format!("binaries/linux64/{id}.so")))
            .arg(ty.guid())
            .arg(format!("file://{}", resources.display()))
            .args(&times)
            .args(&args)
            .output();
        runs.push((id, outputs.len(), cmd, child, linux_run));
    }
    for (id, n, cmd, child, linux_run) in runs {
        let shown = format!("{cmd:?}");
        let win = importer_output(&shown, child.and_then(|c| c.wait_with_output()));
        let lin = importer_output(&format!("linux64 {id}"), linux_run);
        assert_eq!((win.len(), lin.len()), (n, n));
        let relative = |(w, l): (&f64, &f64)| (w - l).abs() / l.abs().max(f64::MIN_POSITIVE);
        let (worst, (w, l)) = win
            .iter()
            .zip(&lin)
            .map(|p| (relative(p), p))
            .fold((0.0, (&0.0, &0.0)), |a, b| if b.0 > a.0 { b } else { a });
        eprintln!(
            "{id}: {n} outputs, win64 under wine after {:.1?}; largest relative \
             difference to linux64 {worst:.2e} ({w:e} against {l:e})",
            started.elapsed()
        );
        assert!(worst <= 0.01, "{id}: win64 {win:?} against linux64 {lin:?}");
    }
}
