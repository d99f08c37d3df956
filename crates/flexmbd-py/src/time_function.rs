//! Time functions evaluated for Python: f(t), f′(t), f″(t) at an array of times, as the solver
//! sees them.

use crate::errors::model_error;
use crate::guarded;
use flexmbd_core::time_function::TimeFunction;
use numpy::{IntoPyArray, PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;

/// (f, f′, f″) of the time function `function` (the core's description, a dict) at `times` [s];
/// `ModelError` with the reason for an invalid function.
#[pyfunction]
#[allow(clippy::type_complexity)]
pub fn evaluate_time_function<'py>(
    py: Python<'py>,
    function: &Bound<'py, PyAny>,
    times: PyReadonlyArray1<'py, f64>,
) -> PyResult<(
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
    Bound<'py, PyArray1<f64>>,
)> {
    guarded("evaluate_time_function", || {
        let f: TimeFunction =
            pythonize::depythonize(function).map_err(|e| model_error(format!("time function: {e}")))?;
        f.validate().map_err(|e| model_error(format!("time function: {e}")))?;
        let (mut v, mut d1, mut d2) = (vec![], vec![], vec![]);
        for &t in times.as_array() {
            let (a, b, c) = f.evaluate(t);
            v.push(a);
            d1.push(b);
            d2.push(c);
        }
        Ok((v.into_pyarray(py), d1.into_pyarray(py), d2.into_pyarray(py)))
    })
}
