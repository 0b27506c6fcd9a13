//! Why an integration stopped: every variant names the cause and the time.

use std::fmt;

/// An integration failure or an invalid request. `F` is the system's failure type.
#[derive(Debug, Clone, PartialEq)]
pub enum SolveError<F> {
    /// A setting breaks a rule.
    InvalidOption {
        /// Option name.
        name: &'static str,
        /// The value given.
        value: f64,
        /// The rule.
        rule: &'static str,
    },
    /// A vector has the wrong length.
    DimensionMismatch {
        /// What the vector is.
        what: &'static str,
        /// The system's dimension.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// A time or state given by the caller is not finite, or the target lies in the past.
    InvalidTime {
        /// Current time \[s\].
        t: f64,
        /// Requested time \[s\].
        requested: f64,
    },
    /// A state given by the caller (initial, `set_state`, `restore`) is not finite.
    NonFiniteInput {
        /// Component index.
        index: usize,
    },
    /// The new state of a step has a non-finite component.
    NonFiniteState {
        /// Time of that state \[s\].
        t: f64,
        /// Component index.
        index: usize,
    },
    /// The system returned a non-finite derivative.
    NonFiniteDerivative {
        /// Time of the evaluation \[s\].
        t: f64,
        /// Component index.
        index: usize,
    },
    /// The error control wanted a step smaller than the minimum.
    StepSizeUnderflow {
        /// Time of the last accepted step \[s\].
        t: f64,
        /// The step that would have been needed \[s\].
        h: f64,
    },
    /// More steps than `max_steps` in one call.
    TooManySteps {
        /// Time reached \[s\].
        t: f64,
        /// Steps taken in the call.
        steps: u64,
    },
    /// The system's Jacobian structure ([`crate::solver::OdeSystem::jacobian_rows`]) is
    /// malformed (the reason).
    InvalidStructure(String),
    /// The system reported a failure.
    System {
        /// Time of the evaluation that failed \[s\].
        t: f64,
        /// The system's description.
        failure: F,
    },
}

impl<F: fmt::Display> fmt::Display for SolveError<F> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidOption { name, value, rule } => {
                write!(f, "{name} = {value}: must be {rule}")
            }
            Self::DimensionMismatch {
                what,
                expected,
                got,
            } => {
                write!(f, "{what} has {got} components, the system has {expected}")
            }
            Self::InvalidTime { t, requested } => {
                write!(
                    f,
                    "time {requested} s requested at t = {t} s: must be finite and not before t"
                )
            }
            Self::NonFiniteInput { index } => {
                write!(f, "state component {index} given is not finite")
            }
            Self::NonFiniteState { t, index } => {
                write!(f, "non-finite state at t = {t} s (component {index})")
            }
            Self::NonFiniteDerivative { t, index } => {
                write!(f, "non-finite derivative at t = {t} s (component {index})")
            }
            Self::StepSizeUnderflow { t, h } => {
                write!(
                    f,
                    "step size underflow at t = {t} s (step {h:e} s below the minimum)"
                )
            }
            Self::TooManySteps { t, steps } => {
                write!(f, "{steps} steps taken, stopped at t = {t} s")
            }
            Self::InvalidStructure(reason) => write!(f, "Jacobian structure: {reason}"),
            Self::System { t, failure } => write!(f, "at t = {t} s: {failure}"),
        }
    }
}

impl<F: fmt::Debug + fmt::Display> std::error::Error for SolveError<F> {}
