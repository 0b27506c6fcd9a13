//! # flexiloco
//!
//! Railway vehicle dynamics of a 90 t four-axle (Bo'Bo') electric locomotive whose secondary
//! suspension uses flexi-coil springs standing on tilting rubber-metal pads.
//!
//! The model library (`catalogue`, `contact`, `suspension`, `track`, `vehicle`, `traction`, `solver`) is
//! plain Rust and knows nothing of FMI. The generic `fmi2` glue knows no model; `models`
//! binds each FMU's variable table to a library model, and this crate root hands the list of
//! models to the glue's one export that needs it, `fmi2Instantiate`.
//!
//! Equations (1)–(12) referred to in the documentation are those of T. Michálek, J. Zelenka:
//! *Modelling of flexi-coil springs with rubber-metal pads in a locomotive running gear*,
//! Applied and Computational Mechanics 9 (2015), no. 1, pp. 21–30.

pub mod catalogue;
pub mod contact;
pub mod fmi2;
pub mod models;
pub mod rotation;
pub mod solver;
pub mod suspension;
pub mod track;
pub mod traction;
pub mod vehicle;

/// The one export that needs the list of models: `fmi2Instantiate` serving
/// [`models::MODELS`] through the generic glue.
///
/// # Safety
/// FMI 2.0 contract: the strings are NUL-terminated or NULL, `functions` valid or NULL.
#[cfg(feature = "fmi")]
#[no_mangle]
#[allow(non_snake_case)]
pub unsafe extern "C" fn fmi2Instantiate(
    instanceName: fmi_sys::fmi2::fmi2String,
    fmuType: fmi_sys::fmi2::fmi2Type,
    fmuGUID: fmi_sys::fmi2::fmi2String,
    fmuResourceLocation: fmi_sys::fmi2::fmi2String,
    functions: *const fmi_sys::fmi2::fmi2CallbackFunctions,
    visible: fmi_sys::fmi2::fmi2Boolean,
    loggingOn: fmi_sys::fmi2::fmi2Boolean,
) -> fmi_sys::fmi2::fmi2Component {
    // SAFETY: the caller's FMI 2.0 contract, passed on unchanged.
    unsafe {
        fmi2::export::instantiate(
            models::MODELS,
            instanceName,
            fmuType,
            fmuGUID,
            fmuResourceLocation,
            functions,
            visible,
            loggingOn,
        )
    }
}

/// `fmi2Instantiate` has exactly the type of the official header's `fmi2InstantiateTYPE`.
#[cfg(feature = "fmi")]
const _: fmi_sys::fmi2::fmi2InstantiateTYPE = Some(fmi2Instantiate);
