//! A time integration run from Python: the GIL released while the core integrates, Ctrl-C,
//! progress and the outputs handed to Python about every 0.2 s of wall time.

use crate::errors;
use crate::results::results_dict;
use crate::system::CompiledSystem;
use flexmbd_core::solver::{self, DynamicOptions, Results};
use flexmbd_core::Error;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::time::{Duration, Instant};

/// Integrates `compiled`'s system with `opts`, from `start` if given. Returns (results,
/// error): the results up to the last converged output in every case, and None or the exception
/// the run ended with (a callback's, a callable time function's, or the core's).
pub(crate) fn simulate<'py>(
    py: Python<'py>,
    compiled: &CompiledSystem,
    opts: &DynamicOptions,
    start: Option<&solver::Start>,
    progress: Option<Py<PyAny>>,
    on_outputs: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyDict>, Option<PyErr>)> {
    let mut callback_error: Option<PyErr> = None;
    let mut delivered = 0usize;
    let system = &compiled.system;
    let joints = (system.constraints.len(), system.reaction_width());
    let started = Instant::now();
    let (results, status) = py.detach(|| {
        let mut last = Instant::now();
        let mut observer = |t: f64, so_far: &Results| {
            if last.elapsed() < Duration::from_millis(200) {
                return true;
            }
            last = Instant::now();
            Python::attach(|py| {
                let outcome = py
                    .check_signals()
                    .and_then(|_| match &progress {
                        Some(cb) => cb.call1(py, (t,)).map(|_| ()),
                        None => Ok(()),
                    })
                    .and_then(|_| match &on_outputs {
                        Some(cb) if so_far.len() > delivered => {
                            let chunk = results_dict(py, so_far.tail(delivered), joints)?;
                            delivered = so_far.len();
                            cb.call1(py, (chunk,)).map(|_| ())
                        }
                        _ => Ok(()),
                    });
                match outcome {
                    Ok(()) => true,
                    Err(e) => {
                        callback_error = Some(e);
                        false
                    }
                }
            })
        };
        solver::simulate_from(system, opts, start, &mut observer)
    });
    let raised = compiled.raised();
    let error = match status {
        Ok(()) => None,
        Err(Error::Interrupted { .. }) if callback_error.is_some() => callback_error,
        Err(_) if raised.is_some() => raised,
        Err(e) => Some(errors::from_core(&e)),
    };
    let wall_time = started.elapsed().as_secs_f64();
    let d = results_dict(py, results, joints)?;
    if let Some(stats) = d.get_item("stats")? {
        stats.set_item("wall_time", wall_time)?;
    }
    d.set_item("delivered", delivered)?;
    Ok((d, error))
}
