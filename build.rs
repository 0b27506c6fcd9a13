//! With the `fmi` feature: the C header of the exports (cbindgen) into OUT_DIR, for the ABI
//! test against the official fmi2Functions.h. The modelDescription.xml files are written by
//! the library itself (`fmi2::description`) from the variable tables.

#[cfg(feature = "fmi")]
use std::path::{Path, PathBuf};

fn main() {
    println!("cargo:rerun-if-changed=build.rs");
    #[cfg(feature = "fmi")]
    write_header(&PathBuf::from(
        std::env::var("OUT_DIR").expect("cargo sets OUT_DIR"),
    ));
}

/// The C header of the exports, for the ABI test against the official fmi2Functions.h.
#[cfg(feature = "fmi")]
fn write_header(out: &Path) {
    println!("cargo:rerun-if-changed=src/fmi2");
    let crate_dir = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let mut config = cbindgen::Config {
        language: cbindgen::Language::C,
        no_includes: true,
        include_guard: Some("FLEXILOCO_FMI2_H".into()),
        header: Some("/* Exports of the flexiloco FMUs; include after fmi2Functions.h. */".into()),
        usize_is_size_t: true,
        ..Default::default()
    };
    config.export.item_types = vec![cbindgen::ItemType::Functions];
    cbindgen::Builder::new()
        .with_crate(crate_dir)
        .with_config(config)
        .generate()
        .expect("cbindgen: generate the C header of the exports")
        .write_to_file(out.join("flexiloco_fmi2.h"));
}
