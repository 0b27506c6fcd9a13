//! Errors of the suspension model: each names the parameter or quantity (or file, line and
//! column) and the rule that was broken.

use std::fmt;
use std::path::PathBuf;

/// The parameters of the spring/pad assembly as the errors name them: the structured name of
/// the parameter (`spring.E`, the name the parameter sets use), then the quantity with its
/// symbol and unit.
pub mod param {
    pub const SPRING_E: &str = "spring.E (Young's modulus E [Pa])";
    pub const SPRING_G: &str = "spring.G (shear modulus G [Pa])";
    pub const SPRING_WIRE_D: &str = "spring.d (wire diameter d [m])";
    pub const SPRING_COIL_D: &str = "spring.D (mean coil diameter D [m])";
    pub const SPRING_N: &str = "spring.n (number of active coils n [-])";
    pub const SPRING_H: &str = "spring.H (loaded height H [m])";
    pub const PAD_GAMMA: &str = "pad.gamma (pad angular stiffness γ_p [N·m/rad])";
    pub const PAD_GAMMA3: &str = "pad.gamma3 (pad cubic coefficient γ_3 [N·m/rad³])";
    pub const EP: &str = "Ep (lateral spring distance E_p [m])";
    pub const VP: &str = "Vp (longitudinal spring distance V_p [m])";
    /// Of assembly k = 1…4.
    pub const PAD_ORIENTATION: [&str; 4] = [
        "pad[1].orientation (tilting direction of pad 1 [rad])",
        "pad[2].orientation (tilting direction of pad 2 [rad])",
        "pad[3].orientation (tilting direction of pad 3 [rad])",
        "pad[4].orientation (tilting direction of pad 4 [rad])",
    ];
}

/// Everything that can go wrong when building or evaluating a suspension element.
#[derive(Clone, Debug, PartialEq)]
pub enum SuspensionError {
    /// A parameter or input breaks a rule, e.g. "must be finite and > 0".
    Invalid {
        /// The parameter (one of the names in the module `param`) or the quantity with its
        /// symbol and unit, e.g. `"vertical load F_z \[N\]"`.
        quantity: &'static str,
        /// The value given.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
    /// Eq. (4) needs F_z < S: at F_z ≥ S the equivalent column has no bending stiffness left.
    LoadAboveShear {
        /// Vertical load F_z \[N\].
        fz: f64,
        /// Gross shear stiffness S \[N\].
        s: f64,
    },
    /// kH ≥ π: beyond the sway-buckling load of the fixed-end spring, where eq. (3) with
    /// γ_p → ∞ has its pole tan(kH/2) → ∞; the formula is not used past it.
    Buckling {
        /// Vertical load F_z \[N\].
        fz: f64,
        /// kH of eq. (4) [-].
        kh: f64,
    },
    /// The total compliance of eq. (3) vanishes (the stiffness would be infinite).
    Singular {
        /// Vertical load F_z \[N\].
        fz: f64,
        /// Pad angular stiffness γ_p [N·m/rad].
        gamma: f64,
    },
    /// A query lies outside the range covered by a measured characteristic table.
    OutOfTable {
        /// The quantity, e.g. `"vertical load F_z \[N\]"`.
        quantity: &'static str,
        /// The value asked for.
        value: f64,
        /// Lowest value in the table.
        min: f64,
        /// Highest value in the table.
        max: f64,
    },
    /// A characteristic table file is malformed (line and column count from 1).
    Table {
        /// The file.
        path: PathBuf,
        /// Line number (1-based).
        line: usize,
        /// Column number (1-based, in CSV fields).
        column: usize,
        /// What is wrong there.
        message: String,
    },
    /// A characteristic table file could not be read or written.
    Io {
        /// The file.
        path: PathBuf,
        /// The operating-system message.
        message: String,
    },
}

impl fmt::Display for SuspensionError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Invalid {
                quantity,
                value,
                rule,
            } => write!(f, "{quantity} = {value}: {rule}"),
            Self::LoadAboveShear { fz, s } => write!(
                f,
                "vertical load F_z = {fz} N must stay below the shear stiffness S = {s} N (eq. 4)"
            ),
            Self::Buckling { fz, kh } => write!(
                f,
                "at vertical load F_z = {fz} N the spring's kH = {kh} reaches the limit π \
                 (sway buckling of the fixed-end spring; eq. 3 does not apply beyond it)"
            ),
            Self::Singular { fz, gamma } => write!(
                f,
                "eq. (3) is singular at vertical load F_z = {fz} N with pad stiffness \
                 γ_p = {gamma} N·m/rad (total compliance zero)"
            ),
            Self::OutOfTable {
                quantity,
                value,
                min,
                max,
            } => write!(
                f,
                "{quantity} = {value} lies outside the characteristic table's range {min} … {max}"
            ),
            Self::Table {
                path,
                line,
                column,
                message,
            } => {
                write!(f, "{}:{line}:{column}: {message}", path.display())
            }
            Self::Io { path, message } => write!(f, "{}: {message}", path.display()),
        }
    }
}

impl std::error::Error for SuspensionError {}

/// `Ok(value)` when `value` is finite and positive, else the error naming `quantity`.
pub(crate) fn positive(quantity: &'static str, value: f64) -> Result<f64, SuspensionError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(SuspensionError::Invalid {
            quantity,
            value,
            rule: "must be finite and > 0",
        })
    }
}

/// `Ok(value)` when `value` is finite and not negative, else the error naming `quantity`.
pub(crate) fn non_negative(quantity: &'static str, value: f64) -> Result<f64, SuspensionError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(SuspensionError::Invalid {
            quantity,
            value,
            rule: "must be finite and ≥ 0",
        })
    }
}

/// `Ok(value)` when `value` is finite, else the error naming `quantity`.
pub(crate) fn finite(quantity: &'static str, value: f64) -> Result<f64, SuspensionError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(SuspensionError::Invalid {
            quantity,
            value,
            rule: "must be finite",
        })
    }
}
