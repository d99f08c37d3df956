//! Python bindings of flexmbd-core, imported as `flexmbd._core`. Models and options cross as
//! JSON text (the core's serde types), results come back as dicts of numpy arrays. Core errors
//! become the `ModelError`, `OptionsError`, `SolverError` of `flexmbd.errors` (with their fields as
//! attributes) or `KeyboardInterrupt`; a panic becomes an `InternalError` and never aborts the
//! interpreter.

use flexmbd_core::element::ancf_beam_2d::StressCurvature;
use flexmbd_core::model::ModelSpec;
use flexmbd_core::solver::{self, DynamicOptions, Results, StaticOptions};
use flexmbd_core::system::System;
use flexmbd_core::Error;
use numpy::PyArray1;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::time::{Duration, Instant};

mod errors;
mod fatigue;

use errors::{internal_error, model_error, options_error};

/// Runs `f`, turning a panic into an `InternalError` with its message.
fn guarded<T>(what: &str, f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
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

fn parse_model(model_json: &str) -> PyResult<System> {
    let spec: ModelSpec =
        serde_json::from_str(model_json).map_err(|e| model_error(format!("model description: {e}")))?;
    System::new(&spec).map_err(|e| errors::from_core(&e))
}

fn array<'py>(py: Python<'py>, v: Vec<f64>) -> Bound<'py, PyArray1<f64>> {
    PyArray1::from_vec(py, v)
}

/// Validates a model; returns its sizes and the names of its coordinates' owners.
#[pyfunction]
fn check_model<'py>(py: Python<'py>, model_json: &str) -> PyResult<Bound<'py, PyDict>> {
    guarded("check_model", || {
        let system = parse_model(model_json)?;
        let d = PyDict::new(py);
        d.set_item("ndof", system.ndof)?;
        d.set_item("ncon", system.ncon)?;
        d.set_item("nnz", system.pattern.nnz())?;
        let beams = PyDict::new(py);
        for b in &system.beams {
            beams.set_item(&b.name, (b.first_dof, b.elements.len()))?;
        }
        d.set_item("beams", beams)?;
        let bodies = PyDict::new(py);
        for r in &system.rigid_bodies {
            bodies.set_item(&r.name, r.first_dof)?;
        }
        d.set_item("rigid_bodies", bodies)?;
        let joints = PyDict::new(py);
        for c in &system.constraints {
            joints.set_item(&c.name, (c.row, c.kind.rows()))?;
        }
        d.set_item("joints", joints)?;
        d.set_item("q0", array(py, system.q0.clone()))?;
        d.set_item(
            "sensor_columns",
            system
                .sensors
                .iter()
                .flat_map(|s| s.columns.clone())
                .collect::<Vec<_>>(),
        )?;
        Ok(d)
    })
}

/// Static equilibrium: dict with `coordinates`, `multipliers`, `reactions` (3 per joint),
/// `load_increments`, `newton_iterations`.
#[pyfunction]
fn solve_static<'py>(py: Python<'py>, model_json: &str, options_json: &str) -> PyResult<Bound<'py, PyDict>> {
    guarded("solve_static", || {
        let system = parse_model(model_json)?;
        let opts: StaticOptions = serde_json::from_str(options_json).map_err(|e| options_error(e.to_string()))?;
        let sol = py
            .detach(|| solver::solve_static(&system, &opts))
            .map_err(|e| errors::from_core(&e))?;
        let mut reactions = Vec::new();
        system.reactions(&sol.coordinates, &sol.multipliers, &mut reactions);
        let d = PyDict::new(py);
        d.set_item("reactions", array(py, reactions))?;
        d.set_item("coordinates", array(py, sol.coordinates))?;
        d.set_item("multipliers", array(py, sol.multipliers))?;
        d.set_item("load_increments", sol.load_increments)?;
        d.set_item("newton_iterations", sol.newton_iterations)?;
        Ok(d)
    })
}

/// Modal analysis about (q, λ): dict with `frequencies` [Hz], `angular_frequencies`, `mode_shapes`.
#[pyfunction]
fn modal<'py>(
    py: Python<'py>,
    model_json: &str,
    coordinates: Vec<f64>,
    multipliers: Vec<f64>,
    n_modes: usize,
) -> PyResult<Bound<'py, PyDict>> {
    guarded("modal", || {
        let system = parse_model(model_json)?;
        if coordinates.len() != system.ndof || multipliers.len() != system.ncon {
            return Err(options_error(format!(
                "modal: {} coordinates and {} multipliers given; the model has {} and {}",
                coordinates.len(),
                multipliers.len(),
                system.ndof,
                system.ncon
            )));
        }
        let m = py
            .detach(|| solver::modal_analysis(&system, &coordinates, &multipliers, n_modes))
            .map_err(|e| errors::from_core(&e))?;
        let d = PyDict::new(py);
        d.set_item("frequencies", array(py, m.frequencies))?;
        d.set_item("angular_frequencies", array(py, m.angular_frequencies))?;
        d.set_item("mode_shapes", array(py, m.mode_shapes.concat()))?;
        Ok(d)
    })
}

/// Section quantities and fibre stresses of beam `beam` at the points (elements[i], xi[i]) and
/// fibres y [m] for each row of `states` (ndof coordinates per row); `curvature` is "exact"
/// (Eq. 16) or "small_strain" (Eq. 17). Arrays are row-major [state][point] and
/// [state][point][fibre].
#[pyfunction]
#[allow(clippy::too_many_arguments)]
fn beam_stress<'py>(
    py: Python<'py>,
    model_json: &str,
    beam: &str,
    elements: Vec<usize>,
    xi: Vec<f64>,
    fibres: Vec<f64>,
    states: Vec<f64>,
    curvature: &str,
) -> PyResult<Bound<'py, PyDict>> {
    guarded("beam_stress", || {
        let system = parse_model(model_json)?;
        let kind: StressCurvature = serde_json::from_value(serde_json::Value::String(curvature.into()))
            .map_err(|_| options_error(format!("curvature '{curvature}' must be 'exact' or 'small_strain'")))?;
        let bi = system
            .beams
            .iter()
            .position(|b| b.name == beam)
            .ok_or_else(|| model_error(format!("no beam named '{beam}'")))?;
        let n_el = system.beams[bi].elements.len();
        if elements.len() != xi.len()
            || elements.iter().any(|&e| e >= n_el)
            || xi.iter().any(|x| !(0.0..=1.0).contains(x))
        {
            return Err(options_error(format!(
                "points must pair element indices below {n_el} with ξ in [0, 1]"
            )));
        }
        let points: Vec<(usize, f64)> = elements.into_iter().zip(xi).collect();
        if system.ndof == 0 || !states.len().is_multiple_of(system.ndof) {
            return Err(options_error(format!(
                "states must hold whole rows of {} coordinates",
                system.ndof
            )));
        }
        let t = py.detach(|| system.beam_stress(bi, &points, &fibres, &states, kind));
        let d = PyDict::new(py);
        d.set_item("strain", array(py, t.strain))?;
        d.set_item("curvature", array(py, t.curvature))?;
        d.set_item("axial_force", array(py, t.axial_force))?;
        d.set_item("bending_moment", array(py, t.bending_moment))?;
        d.set_item("stress", array(py, t.stress))?;
        d.set_item("bending_stress", array(py, t.bending_stress))?;
        Ok(d)
    })
}

fn results_dict<'py>(py: Python<'py>, r: Results) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("ndof", r.ndof)?;
    d.set_item("ncon", r.ncon)?;
    d.set_item("t", array(py, r.times))?;
    d.set_item("q", array(py, r.coordinates))?;
    d.set_item("v", array(py, r.velocities))?;
    d.set_item("a", array(py, r.accelerations))?;
    d.set_item("lambda", array(py, r.multipliers))?;
    d.set_item("sensor_columns", r.sensor_columns)?;
    d.set_item("sensors", array(py, r.sensors))?;
    d.set_item("reactions", array(py, r.reactions))?;
    let e = &r.energies;
    d.set_item("kinetic", array(py, e.iter().map(|x| x.kinetic).collect()))?;
    d.set_item("strain", array(py, e.iter().map(|x| x.strain).collect()))?;
    d.set_item("gravity", array(py, e.iter().map(|x| x.gravity).collect()))?;
    d.set_item("spring", array(py, e.iter().map(|x| x.spring).collect()))?;
    d.set_item("external_work", array(py, e.iter().map(|x| x.external_work).collect()))?;
    d.set_item("dissipated", array(py, e.iter().map(|x| x.dissipated).collect()))?;
    d.set_item("constraint_violation", array(py, r.constraint_violation))?;
    let s = PyDict::new(py);
    s.set_item("steps", r.stats.steps)?;
    s.set_item("rejected_steps", r.stats.rejected_steps)?;
    s.set_item("newton_iterations", r.stats.newton_iterations)?;
    s.set_item("jacobian_evaluations", r.stats.jacobian_evaluations)?;
    s.set_item("smallest_step", r.stats.smallest_step)?;
    s.set_item("energy_error", r.stats.energy_error)?;
    s.set_item("largest_constraint_violation", r.stats.largest_constraint_violation)?;
    s.set_item("warnings", r.warnings)?;
    d.set_item("stats", s)?;
    Ok(d)
}

/// Refuses `elements` beam elements for `item` when they cannot fit in memory (`ModelError` with
/// the estimate), before the model description is built.
#[pyfunction]
fn check_elements(item: &str, elements: f64) -> PyResult<()> {
    flexmbd_core::memory::check_elements(item, elements).map_err(|e| errors::from_core(&e))
}

/// Checks that a simulation with these options can run on the model (option ranges, memory for the
/// outputs) without starting it.
#[pyfunction]
fn check_run(model_json: &str, options_json: &str) -> PyResult<()> {
    guarded("check_run", || {
        let system = parse_model(model_json)?;
        let opts: DynamicOptions = serde_json::from_str(options_json).map_err(|e| options_error(e.to_string()))?;
        solver::check_run(&system, &opts).map_err(|e| errors::from_core(&e))
    })
}

/// Time integration. Returns (results, error): results up to the last converged output in every
/// case, and None or the exception the run ended with. About every 0.2 s of wall time the run
/// checks for Ctrl-C, calls `progress(t)` if given, and passes the outputs added since the last
/// call to `on_outputs(dict)` if given (the same keys as the results).
#[pyfunction]
#[pyo3(signature = (model_json, options_json, progress=None, on_outputs=None))]
fn simulate<'py>(
    py: Python<'py>,
    model_json: &str,
    options_json: &str,
    progress: Option<Py<PyAny>>,
    on_outputs: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyDict>, Option<PyErr>)> {
    guarded("simulate", || {
        let system = parse_model(model_json)?;
        let opts: DynamicOptions = serde_json::from_str(options_json).map_err(|e| options_error(e.to_string()))?;
        let mut callback_error: Option<PyErr> = None;
        let mut delivered = 0usize;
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
                                let chunk = results_dict(py, so_far.tail(delivered))?;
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
            solver::simulate(&system, &opts, &mut observer)
        });
        let error = match status {
            Ok(()) => None,
            Err(Error::Interrupted { .. }) if callback_error.is_some() => callback_error,
            Err(e) => Some(errors::from_core(&e)),
        };
        let d = results_dict(py, results)?;
        d.set_item("delivered", delivered)?;
        Ok((d, error))
    })
}

#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(check_model, m)?)?;
    m.add_function(wrap_pyfunction!(solve_static, m)?)?;
    m.add_function(wrap_pyfunction!(modal, m)?)?;
    m.add_function(wrap_pyfunction!(simulate, m)?)?;
    m.add_function(wrap_pyfunction!(beam_stress, m)?)?;
    m.add_function(wrap_pyfunction!(check_elements, m)?)?;
    m.add_function(wrap_pyfunction!(check_run, m)?)?;
    fatigue::register(m)?;
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    Ok(())
}
