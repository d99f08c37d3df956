//! Checks of model values, each returning the value or an error that names the item and the
//! parameter, the value found and what is allowed.

use crate::error::{Error, Result};
use std::collections::HashSet;

/// `v` if it is finite.
pub(super) fn finite(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number"),
        ))
    }
}

/// `v` if it is finite and > 0.
pub(super) fn positive(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number > 0"),
        ))
    }
}

/// `v` if it is finite and ≥ 0.
pub(super) fn non_negative(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number ≥ 0"),
        ))
    }
}

/// The `kind` ("beams", "joints", …) named `names` must have non-empty, distinct names.
pub(super) fn unique<'a>(kind: &str, names: impl Iterator<Item = &'a str>) -> Result<()> {
    let mut seen = HashSet::new();
    for n in names {
        if n.trim().is_empty() {
            return Err(Error::model(kind, "name", "an empty name is not allowed"));
        }
        if !seen.insert(n) {
            return Err(Error::model(
                n,
                "name",
                format!("two {kind} are named '{n}'; names must be unique"),
            ));
        }
    }
    Ok(())
}
