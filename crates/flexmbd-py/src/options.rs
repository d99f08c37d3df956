//! The solver options' defaults and range checks, from the core (the one definition of both).

use crate::errors;
use crate::inputs::options;
use flexmbd_core::solver::{DynamicOptions, NewtonOptions, StaticOptions};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Every option's default (SI units): {"dynamic": …, "static": …}, each with its "newton" table;
/// the dynamic defaults have no end time.
#[pyfunction]
pub fn option_defaults<'py>(py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let dynamic = pythonize::pythonize(py, &DynamicOptions::until(f64::INFINITY))?;
    dynamic.del_item("t_end")?;
    d.set_item("dynamic", dynamic)?;
    d.set_item("static", pythonize::pythonize(py, &StaticOptions::default())?)?;
    Ok(d)
}

/// Checks the ranges of options of `kind` "dynamic" (without an end time), "static" or
/// "newton"; `OptionsError` naming the option otherwise.
#[pyfunction]
pub fn check_options(kind: &str, settings: &Bound<'_, PyDict>) -> PyResult<()> {
    let checked = match kind {
        "dynamic" => {
            let settings = settings.copy()?;
            settings.set_item("t_end", f64::INFINITY)?;
            options::<DynamicOptions>(settings.as_any())?.validate_settings()
        }
        "static" => options::<StaticOptions>(settings.as_any())?.validate(),
        "newton" => options::<NewtonOptions>(settings.as_any())?.validate(),
        other => {
            return Err(errors::options_error(format!(
                "options of kind '{other}' do not exist; use 'dynamic', 'static' or 'newton'"
            )))
        }
    };
    checked.map_err(|e| errors::from_core(&e))
}
