//! Value parsers of the commands' options, and how options are handed on to Python modules.

use std::fmt::Display;

/// A finite number.
pub fn finite(s: &str) -> Result<f64, String> {
    match s.parse::<f64>() {
        Ok(v) if v.is_finite() => Ok(v),
        Ok(v) => Err(format!("{v} is not a finite number")),
        Err(e) => Err(format!("{s:?} is not a number ({e})")),
    }
}

/// A finite number > 0.
pub fn positive(s: &str) -> Result<f64, String> {
    let v = finite(s)?;
    if v > 0.0 {
        Ok(v)
    } else {
        Err(format!("{v} is not > 0"))
    }
}

/// `NAME=VALUE` with a finite number as VALUE (blanks around it allowed).
pub fn assignment(s: &str) -> Result<(String, f64), String> {
    let (name, value) = s
        .split_once('=')
        .ok_or(format!("{s:?} is not NAME=VALUE"))?;
    Ok((name.to_string(), finite(value.trim())?))
}

/// Appends `name value` to `out` when the option is given.
pub fn forward(out: &mut Vec<String>, name: &str, value: Option<impl Display>) {
    if let Some(v) = value {
        out.extend([name.to_string(), v.to_string()]);
    }
}
