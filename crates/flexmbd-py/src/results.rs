//! The results of a simulation as a dict of numpy arrays, one row per output time (moved, not
//! copied, out of the core's vectors).

use flexmbd_core::solver::{RejectionCause, Results};
use flexmbd_core::system::Energies;
use numpy::{IntoPyArray, PyArray1, PyArrayMethods, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

/// The energy balance T + U + V_g + V_s − W_ext + D [J] of energy series [J] (a results file written
/// before the balance was stored holds the series only).
#[pyfunction]
pub fn energy_balance<'py>(
    py: Python<'py>,
    kinetic: PyReadonlyArray1<'py, f64>,
    strain: PyReadonlyArray1<'py, f64>,
    gravity: PyReadonlyArray1<'py, f64>,
    spring: PyReadonlyArray1<'py, f64>,
    external_work: PyReadonlyArray1<'py, f64>,
    dissipated: PyReadonlyArray1<'py, f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let series = [&kinetic, &strain, &gravity, &spring, &external_work, &dissipated].map(|s| s.as_array());
    let n = series[0].len();
    if series.iter().any(|s| s.len() != n) {
        return Err(crate::errors::options_error(
            "the energy series must have the same length",
        ));
    }
    let balance: Vec<f64> = (0..n)
        .map(|i| {
            Energies {
                kinetic: series[0][i],
                strain: series[1][i],
                gravity: series[2][i],
                spring: series[3][i],
                external_work: series[4][i],
                dissipated: series[5][i],
            }
            .balance()
        })
        .collect();
    Ok(balance.into_pyarray(py))
}

/// Keys `t` (n,), `q`, `v`, `a` (k, ndof) and `lambda` (k, ncon) (the k kept states; zero rows
/// unless the state was recorded), `state_recorded` (n,; whether each output kept its state),
/// `state_interval` [s] (None: every output), `sensors` (n, columns; NaN where a sensor was not due), `sensor_recorded` (n,
/// sensors; whether each was recorded), `reactions` (n, joints, width: 3 planar, 6 spatial), the energies and their
/// `balance` (n,), `constraint_violation` (n,), the step history `step_size` [s], `accepted_steps`
/// and `rejected_steps` (n,; counts so far), and `stats` (with `rejections`: (t [s], h [s],
/// "newton" | "error") of the first rejected steps).
pub fn results_dict<'py>(py: Python<'py>, r: Results, (joints, width): (usize, usize)) -> PyResult<Bound<'py, PyDict>> {
    let n = r.len();
    let d = PyDict::new(py);
    let state_rows = r.state_recorded.iter().filter(|&&k| k).count();
    let columns = r.sensor_columns.len();
    let sensors = r.sensor_count();
    d.set_item("t", r.times.into_pyarray(py))?;
    d.set_item("state_interval", r.state_interval)?;
    d.set_item("state_recorded", r.state_recorded.into_pyarray(py))?;
    d.set_item("q", r.coordinates.into_pyarray(py).reshape([state_rows, r.ndof])?)?;
    d.set_item("v", r.velocities.into_pyarray(py).reshape([state_rows, r.ndof])?)?;
    d.set_item("a", r.accelerations.into_pyarray(py).reshape([state_rows, r.ndof])?)?;
    d.set_item("lambda", r.multipliers.into_pyarray(py).reshape([state_rows, r.ncon])?)?;
    d.set_item("sensors", r.sensors.into_pyarray(py).reshape([n, columns])?)?;
    d.set_item(
        "sensor_recorded",
        r.sensor_recorded.into_pyarray(py).reshape([n, sensors])?,
    )?;
    d.set_item("reactions", r.reactions.into_pyarray(py).reshape([n, joints, width])?)?;
    let e = &r.energies;
    let series = |f: fn(&flexmbd_core::system::Energies) -> f64| e.iter().map(f).collect::<Vec<_>>();
    d.set_item("kinetic", series(|x| x.kinetic).into_pyarray(py))?;
    d.set_item("strain", series(|x| x.strain).into_pyarray(py))?;
    d.set_item("gravity", series(|x| x.gravity).into_pyarray(py))?;
    d.set_item("spring", series(|x| x.spring).into_pyarray(py))?;
    d.set_item("external_work", series(|x| x.external_work).into_pyarray(py))?;
    d.set_item("dissipated", series(|x| x.dissipated).into_pyarray(py))?;
    d.set_item("balance", series(|x| x.balance()).into_pyarray(py))?;
    d.set_item("constraint_violation", r.constraint_violation.into_pyarray(py))?;
    d.set_item("step_size", r.step_sizes.into_pyarray(py))?;
    d.set_item("accepted_steps", r.accepted_steps.into_pyarray(py))?;
    d.set_item("rejected_steps", r.rejected_steps.into_pyarray(py))?;
    let s = PyDict::new(py);
    s.set_item("steps", r.stats.steps)?;
    s.set_item("rejected_steps", r.stats.rejected_steps())?;
    s.set_item("newton_rejections", r.stats.newton_rejections)?;
    s.set_item("error_rejections", r.stats.error_rejections)?;
    s.set_item("newton_iterations", r.stats.newton_iterations)?;
    s.set_item("jacobian_evaluations", r.stats.jacobian_evaluations)?;
    s.set_item("contact_updates", r.stats.contact_updates)?;
    s.set_item("smallest_step", r.stats.smallest_step)?;
    s.set_item("largest_step", r.stats.largest_step)?;
    let rejections = PyList::empty(py);
    for x in &r.rejections {
        let cause = match x.cause {
            RejectionCause::Newton => "newton",
            RejectionCause::Error => "error",
        };
        rejections.append((x.time, x.step, cause))?;
    }
    s.set_item("rejections", rejections)?;
    s.set_item("energy_error", r.stats.energy_error)?;
    s.set_item("largest_constraint_violation", r.stats.largest_constraint_violation)?;
    s.set_item("warnings", r.warnings)?;
    d.set_item("stats", s)?;
    Ok(d)
}
