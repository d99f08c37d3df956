//! Python callables as time functions: t ↦ f(t), or (f, f′, f″) if the callable returns three
//! numbers; f′ and f″ of a plain f(t) by five-point central differences with h = 5e-4 (1 + |t|) s
//! (errors (ωh)⁴/30 for a harmonic of ω: 3e-10 at 3 Hz). An exception stops the run: its first
//! occurrence is kept and raised.

use flexmbd_core::time_function::ExternalFunction;
use pyo3::prelude::*;
use std::sync::{Arc, Mutex};

/// The first exception a callable raised during a run.
pub type CallableError = Arc<Mutex<Option<PyErr>>>;

/// Calls `f(t)` and reads a number or three.
fn call(py: Python<'_>, f: &Py<PyAny>, t: f64) -> PyResult<Result<f64, (f64, f64, f64)>> {
    let value = f.call1(py, (t,))?;
    let value = value.bind(py);
    if let Ok(x) = value.extract::<f64>() {
        return Ok(Ok(x));
    }
    value.extract::<(f64, f64, f64)>().map(Err).map_err(|_| {
        pyo3::exceptions::PyTypeError::new_err(format!(
            "a time function must return a number f(t) or three numbers (f, f′, f″); it returned {}",
            value.repr().map_or_else(|_| "?".to_string(), |r| r.to_string())
        ))
    })
}

/// The core's function of the Python callable `f`; exceptions go to `error` and give NaN.
pub fn external(f: Py<PyAny>, error: CallableError) -> ExternalFunction {
    ExternalFunction(Arc::new(move |t| {
        Python::attach(|py| {
            let evaluate = || -> PyResult<(f64, f64, f64)> {
                match call(py, &f, t)? {
                    Err(all) => Ok(all),
                    Ok(value) => {
                        let h = 5e-4 * (1.0 + t.abs());
                        let at = |k: f64| call(py, &f, t + k * h).map(|v| v.unwrap_or_else(|all| all.0));
                        let (m2, m1, p1, p2) = (at(-2.0)?, at(-1.0)?, at(1.0)?, at(2.0)?);
                        let first = (m2 - 8.0 * m1 + 8.0 * p1 - p2) / (12.0 * h);
                        let second = (-m2 + 16.0 * m1 - 30.0 * value + 16.0 * p1 - p2) / (12.0 * h * h);
                        Ok((value, first, second))
                    }
                }
            };
            evaluate().unwrap_or_else(|e| {
                let mut slot = error.lock().unwrap_or_else(|p| p.into_inner());
                slot.get_or_insert(e);
                (f64::NAN, f64::NAN, f64::NAN)
            })
        })
    }))
}
