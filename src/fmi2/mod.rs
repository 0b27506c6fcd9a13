//! FMI 2.0 co-simulation glue, generic over [`model::Model`]; knows nothing of railways.
//!
//! * [`variables`] — the variable table, the source of modelDescription.xml ([`description`],
//!   with the SI units of [`units`])
//! * [`model`] — the trait a model implements and the value store
//! * [`instance`], [`access`], [`state`] — the state machine, get/set checks, FMU states
//! * [`derivatives`] — input derivatives (fmi2SetRealInputDerivatives)
//! * [`state_bytes`] — serialized FMU states
//! * `export` — the C ABI (feature `fmi`)

pub mod access;
pub mod derivatives;
pub mod description;
#[cfg(feature = "fmi")]
pub(crate) mod export;
pub mod instance;
pub mod logger;
pub mod model;
pub mod state;
pub mod state_bytes;
pub mod units;
pub mod uri;
pub mod variables;
