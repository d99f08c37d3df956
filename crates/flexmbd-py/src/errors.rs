//! The exceptions of `flexmbd.errors` (one tree under `FlexmbdError`), raised from Rust with the
//! core error's fields as attributes: `item` and `parameter` of a `ModelError`, `option` of an
//! `OptionsError`, `time`, `step` and `residual` of a `SolverError`.

use flexmbd_core::Error;
use pyo3::exceptions::PyKeyboardInterrupt;
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// An exception of class `class` of `flexmbd.errors`: `class(message, **fields)`.
fn new_error(class: &str, message: String, fields: impl FnOnce(&Bound<'_, PyDict>) -> PyResult<()>) -> PyErr {
    Python::attach(|py| {
        let made = (|| -> PyResult<Bound<'_, PyAny>> {
            let kwargs = PyDict::new(py);
            fields(&kwargs)?;
            py.import("flexmbd.errors")?
                .getattr(class)?
                .call((message,), Some(&kwargs))
        })();
        match made {
            Ok(error) => PyErr::from_value(error),
            Err(e) => e,
        }
    })
}

/// `ModelError` without a known item.
pub fn model_error(message: impl Into<String>) -> PyErr {
    new_error("ModelError", message.into(), |_| Ok(()))
}

/// `OptionsError` without a known option.
pub fn options_error(message: impl Into<String>) -> PyErr {
    new_error("OptionsError", message.into(), |_| Ok(()))
}

/// `InternalError`: a bug in flexmbd.
pub fn internal_error(message: impl Into<String>) -> PyErr {
    new_error("InternalError", message.into(), |_| Ok(()))
}

/// `FatigueInputError`: invalid input to the fatigue functions.
pub fn fatigue_input_error(message: impl Into<String>) -> PyErr {
    new_error("FatigueInputError", message.into(), |_| Ok(()))
}

/// The Python exception of a core error, with its fields; `KeyboardInterrupt` for an interrupted run.
pub fn from_core(e: &Error) -> PyErr {
    let message = e.to_string();
    match e {
        Error::Model {
            item,
            parameter,
            message: reason,
        } => new_error("ModelError", message, |k| {
            k.set_item("item", item)?;
            k.set_item("parameter", parameter)?;
            k.set_item("reason", reason)
        }),
        Error::Options { option, .. } => new_error("OptionsError", message, |k| k.set_item("option", option)),
        Error::Solver {
            time, step, residual, ..
        } => new_error("SolverError", message, |k| {
            k.set_item("time", time)?;
            k.set_item("step", step)?;
            k.set_item("residual", residual)
        }),
        Error::Interrupted { .. } => PyKeyboardInterrupt::new_err(message),
    }
}
