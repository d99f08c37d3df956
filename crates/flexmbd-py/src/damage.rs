//! Palmgren–Miner damage of many stress histories in one call: the damage at every point and
//! fibre of a beam, each history rainflow-counted and summed on the S–N curve in Rust.

use crate::fatigue::{correction, residue_policy, SnCurvePy};
use flexmbd_fatigue as fatigue;
use numpy::{PyArray1, PyReadonlyArray2};
use pyo3::prelude::*;

/// D_j = Σ_i n_i / N(Δσ_i) of every column j of `histories` (times × histories, Pa): its rainflow
/// cycles (hysteresis gate, residue policy) on `curve` with the mean-stress correction. A column
/// that cannot be assessed raises `FatigueInputError` starting with "history j:".
#[pyfunction]
#[pyo3(signature = (histories, curve, hysteresis=0.0, residue="repeat", correction_kind="none", correction_parameter=None))]
pub fn history_damage<'py>(
    py: Python<'py>,
    histories: PyReadonlyArray2<'py, f64>,
    curve: &SnCurvePy,
    hysteresis: f64,
    residue: &str,
    correction_kind: &str,
    correction_parameter: Option<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let options = fatigue::RainflowOptions {
        hysteresis,
        residue: residue_policy(residue)?,
    };
    let correction = correction(correction_kind, correction_parameter)?;
    let columns: Vec<Vec<f64>> = histories.as_array().columns().into_iter().map(|c| c.to_vec()).collect();
    let curve = &curve.inner;
    let damage = py.detach(|| {
        columns
            .iter()
            .enumerate()
            .map(|(j, signal)| {
                let (cycles, _) = fatigue::count_cycles_with_residue(signal, &options).map_err(|e| (j, e))?;
                fatigue::miner_damage(&cycles, curve, &correction)
                    .map(|d| d.total)
                    .map_err(|e| (j, e))
            })
            .collect::<Result<Vec<f64>, _>>()
    });
    match damage {
        Ok(d) => Ok(PyArray1::from_vec(py, d)),
        Err((j, e)) => Err(crate::errors::fatigue_input_error(format!("history {j}: {e}"))),
    }
}
