//! Python bindings of flexmbd-core, imported as `flexmbd._core`. A model (a dict of the core's
//! model description) is compiled once into a `System` that the solvers and the post-processing
//! call with numpy arrays; options cross as dicts, results come back as dicts of numpy arrays. Core errors
//! become the `ModelError`, `OptionsError`, `SolverError` of `flexmbd.errors` (with their fields as
//! attributes) or `KeyboardInterrupt`; a panic becomes an `InternalError` and never aborts the
//! interpreter.

#![warn(missing_docs)]

use pyo3::prelude::*;
use std::panic::{catch_unwind, AssertUnwindSafe};

mod callables;
mod damage;
mod description;
mod errors;
mod fatigue;
mod geometry;
mod inputs;
mod options;
mod results;
mod run;
mod system;
mod time_function;

use errors::internal_error;

/// Runs `f`, turning a panic into an `InternalError` with its message.
pub(crate) fn guarded<T>(what: &str, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let msg = payload
                .downcast_ref::<String>()
                .cloned()
                .or_else(|| payload.downcast_ref::<&str>().map(|s| s.to_string()))
                .unwrap_or_default();
            Err(internal_error(format!("internal error in {what}: {msg}")))
        }
    }
}

/// The JSON Schema of a model description (the core's types): fields, defaults, docs and the SI
/// unit of every number under `"unit"`.
#[pyfunction]
fn model_schema(py: Python<'_>) -> PyResult<Bound<'_, PyAny>> {
    Ok(pythonize::pythonize(py, &flexmbd_core::model::model_schema())?)
}

/// The items (a model description's collections, SI units) of the catenary `catenary` (its
/// description as a dict) without its shape finding: straight wires, no preloads.
#[pyfunction]
fn expand_catenary<'py>(py: Python<'py>, catenary: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    guarded("expand_catenary", || {
        let spec: flexmbd_core::model::CatenarySpec = pythonize::depythonize(catenary)
            .map_err(|e| errors::model_error(format!("not a catenary's description: {e}")))?;
        let items = flexmbd_core::catenary::expand(&spec).map_err(|e| errors::from_core(&e))?;
        Ok(pythonize::pythonize(py, &items)?)
    })
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<system::CompiledSystem>()?;
    m.add_class::<geometry::BeamGeometry>()?;
    m.add_function(wrap_pyfunction!(time_function::evaluate_time_function, m)?)?;
    m.add_function(wrap_pyfunction!(results::energy_balance, m)?)?;
    m.add_function(wrap_pyfunction!(options::option_defaults, m)?)?;
    m.add_function(wrap_pyfunction!(model_schema, m)?)?;
    m.add_function(wrap_pyfunction!(expand_catenary, m)?)?;
    m.add_function(wrap_pyfunction!(options::check_options, m)?)?;
    fatigue::register(m)?;
    m.add("DENSE_LIMIT", flexmbd_core::linalg::DENSE_LIMIT)?;
    m.add("FIELD_UNIT_TYPES", flexmbd_core::model::FIELD_UNIT_TYPES)?;
    m.add("STATE_BUDGET", flexmbd_core::solver::options::STATE_BUDGET)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
