//! Bindings of flexmbd-fatigue: rainflow counting (one-shot and streaming), S–N curves, mean-stress
//! corrections, Miner damage and duty cycles. Stresses in Pa. Signals come in as numpy arrays
//! without copying. Every invalid input raises `FatigueInputError`, a `FlexmbdError` and a
//! `ValueError`.

use fatigue::{Cycle, MeanStressCorrection, ResiduePolicy, SnCurve, StressRange};
use flexmbd_fatigue as fatigue;
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArrayLikeDyn, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// A `FatigueInputError` with `message`.
fn input_error(message: impl Into<String>) -> PyErr {
    crate::errors::fatigue_input_error(message)
}

pub(crate) fn err(e: fatigue::FatigueError) -> PyErr {
    input_error(e.to_string())
}

/// `text` cut to 80 characters for a message.
fn truncated(text: &str) -> String {
    match text.char_indices().nth(80) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

/// `text` quoted for a message, cut to 80 characters.
fn echo(text: &str) -> String {
    format!("'{}'", truncated(text))
}

pub(crate) fn residue_policy(name: &str) -> PyResult<ResiduePolicy> {
    match name {
        "half_cycles" => Ok(ResiduePolicy::HalfCycles),
        "repeat" => Ok(ResiduePolicy::Repeat),
        "discard" => Ok(ResiduePolicy::Discard),
        "return" => Ok(ResiduePolicy::Return),
        other => Err(input_error(format!(
            "residue {} is not allowed; use 'half_cycles', 'repeat', 'discard' or 'return'",
            echo(other)
        ))),
    }
}

fn cycles_dict<'py>(py: Python<'py>, cycles: &[Cycle], residue: &fatigue::Residue) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("range", PyArray1::from_iter(py, cycles.iter().map(|c| c.range)))?;
    d.set_item("mean", PyArray1::from_iter(py, cycles.iter().map(|c| c.mean)))?;
    d.set_item("count", PyArray1::from_iter(py, cycles.iter().map(|c| c.count)))?;
    d.set_item(
        "start_index",
        PyArray1::from_iter(py, cycles.iter().map(|c| c.start_index as u64)),
    )?;
    d.set_item(
        "end_index",
        PyArray1::from_iter(py, cycles.iter().map(|c| c.end_index as u64)),
    )?;
    d.set_item("residue_values", PyArray1::from_slice(py, &residue.values))?;
    d.set_item(
        "residue_indices",
        PyArray1::from_iter(py, residue.indices.iter().map(|&i| i as u64)),
    )?;
    Ok(d)
}

/// Rainflow counting (ASTM E1049-85) of `signal` with a hysteresis gate and a residue policy.
#[pyfunction]
pub fn rainflow<'py>(
    py: Python<'py>,
    signal: PyReadonlyArray1<'py, f64>,
    hysteresis: f64,
    residue: &str,
) -> PyResult<Bound<'py, PyDict>> {
    let options = fatigue::RainflowOptions {
        hysteresis,
        residue: residue_policy(residue)?,
    };
    let values = signal.as_slice()?;
    let (cycles, rest) = py
        .detach(|| fatigue::count_cycles_with_residue(values, &options))
        .map_err(err)?;
    cycles_dict(py, &cycles, &rest)
}

/// Streaming rainflow counter: `push` chunks, then `finish(residue)`; equals the one-shot count.
#[pyclass(module = "flexmbd._core")]
pub struct RainflowCounter {
    inner: Option<fatigue::RainflowCounter>,
}

#[pymethods]
impl RainflowCounter {
    #[new]
    #[pyo3(signature = (hysteresis=0.0))]
    fn new(hysteresis: f64) -> PyResult<Self> {
        Ok(RainflowCounter {
            inner: Some(fatigue::RainflowCounter::new(hysteresis).map_err(err)?),
        })
    }

    fn push(&mut self, chunk: PyReadonlyArray1<'_, f64>) -> PyResult<()> {
        let counter = self
            .inner
            .as_mut()
            .ok_or_else(|| input_error("the counter is finished: make a new RainflowCounter"))?;
        counter.push_chunk(chunk.as_slice()?).map_err(err)
    }

    #[pyo3(signature = (residue="half_cycles"))]
    fn finish<'py>(&mut self, py: Python<'py>, residue: &str) -> PyResult<Bound<'py, PyDict>> {
        let policy = residue_policy(residue)?;
        let counter = self
            .inner
            .take()
            .ok_or_else(|| input_error("the counter is finished: make a new RainflowCounter"))?;
        let (cycles, rest) = counter.finish_with_residue(policy);
        cycles_dict(py, &cycles, &rest)
    }
}

/// An S–N curve in stress RANGE (Pa); see flexmbd.fatigue for the constructors.
#[pyclass(module = "flexmbd._core", name = "SNCurve", frozen)]
#[derive(Clone)]
pub struct SnCurvePy {
    pub inner: SnCurve,
    description: String,
}

#[pymethods]
impl SnCurvePy {
    /// Piecewise log-linear: `reference_range` [Pa] at `reference_cycles`, slopes m_i separated by knees (cycles).
    #[staticmethod]
    fn piecewise(reference_range: f64, reference_cycles: f64, slopes: Vec<f64>, knees: Vec<f64>) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: SnCurve::new(StressRange(reference_range), reference_cycles, &slopes, &knees).map_err(err)?,
            description: format!("piecewise: Δσ = {reference_range:.4e} Pa at N = {reference_cycles:.3e}, slopes {slopes:?}, knees {knees:?}"),
        })
    }

    /// Basquin: σ_a = σ′_f (2N)^b (amplitude form; σ′_f in Pa, b < 0).
    #[staticmethod]
    fn basquin(sigma_f_prime: f64, b: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: SnCurve::basquin(sigma_f_prime, b).map_err(err)?,
            description: format!("Basquin: σ_a = {sigma_f_prime:.4e} Pa · (2N)^{b}"),
        })
    }

    /// Haibach: slope m to the knee, then 2m − 1.
    #[staticmethod]
    fn haibach(reference_range: f64, reference_cycles: f64, m: f64, knee_cycles: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: SnCurve::haibach(StressRange(reference_range), reference_cycles, m, knee_cycles).map_err(err)?,
            description: format!(
                "Haibach: Δσ = {reference_range:.4e} Pa at N = {reference_cycles:.3e}, m = {m}, knee {knee_cycles:.3e}"
            ),
        })
    }

    /// Eurocode 3 (EN 1993-1-9) detail category Δσ_C [Pa] at 2·10⁶ cycles (m = 3, 5, cut-off at 10⁸).
    #[staticmethod]
    fn eurocode3(detail_category: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: SnCurve::eurocode3(detail_category).map_err(err)?,
            description: format!(
                "Eurocode 3 (EN 1993-1-9) detail category {:.0} MPa",
                detail_category / 1e6
            ),
        })
    }

    /// IIW (Hobbacher 2016) FAT class [Pa] at 2·10⁶ cycles, m = 3 to 10⁷, then 22.
    #[staticmethod]
    fn iiw_steel(fat: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: SnCurve::iiw_steel(fat).map_err(err)?,
            description: format!("IIW FAT {:.0} (steel, normal stress)", fat / 1e6),
        })
    }

    /// Ranges strictly below `range` [Pa] do no damage.
    fn with_cutoff(&self, range: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: self.inner.clone().with_cutoff(StressRange(range)).map_err(err)?,
            description: format!("{}; cut-off {range:.4e} Pa", self.description),
        })
    }

    /// The range at `cycles` becomes the endurance limit.
    fn with_endurance_limit_at(&self, cycles: f64) -> PyResult<Self> {
        Ok(SnCurvePy {
            inner: self.inner.clone().with_endurance_limit_at(cycles).map_err(err)?,
            description: format!("{}; endurance limit at N = {cycles:.3e}", self.description),
        })
    }

    /// Cycles to failure N for a stress RANGE [Pa] or an array of them (∞ below a cut-off or for a
    /// zero range): a float for a float, else an array of the same shape.
    fn cycles_to_failure<'py>(&self, py: Python<'py>, ranges: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let ranges = ranges
            .extract::<PyArrayLikeDyn<'py, f64, AllowTypeChange>>()
            .map_err(|_| {
                let text = ranges.repr().map(|r| r.to_string()).unwrap_or_default();
                input_error(format!(
                    "stress ranges must be numbers in Pa (a float or an array of floats), got {}",
                    truncated(&text)
                ))
            })?;
        let ranges = ranges.as_array();
        if let Some((index, &r)) = ranges.iter().enumerate().find(|(_, r)| !(r.is_finite() && **r >= 0.0)) {
            return Err(input_error(format!(
                "stress range {r} Pa (element {index}, counted flat): expected a finite range >= 0 Pa"
            )));
        }
        let n = ranges.mapv(|r| self.inner.cycles_to_failure(StressRange(r)));
        match n.first() {
            Some(&value) if n.ndim() == 0 => Ok(value.into_pyobject(py)?.into_any()),
            _ => Ok(n.into_pyarray(py).into_any()),
        }
    }

    /// The stress range [Pa] at N cycles.
    fn range_at(&self, cycles: f64) -> PyResult<f64> {
        Ok(self.inner.range_at(cycles).map_err(err)?.0)
    }

    fn __repr__(&self) -> String {
        format!("SNCurve({})", self.description)
    }

    #[getter]
    fn description(&self) -> String {
        self.description.clone()
    }
}

pub(crate) fn correction(kind: &str, parameter: Option<f64>) -> PyResult<MeanStressCorrection> {
    let need =
        |name: &str| parameter.ok_or_else(|| input_error(format!("mean-stress correction '{kind}' needs its {name}")));
    let c = match kind {
        "none" | "swt" if parameter.is_some() => {
            return Err(input_error(format!(
                "mean-stress correction '{kind}' takes no parameter, got {}",
                parameter.unwrap_or_default()
            )))
        }
        "none" => MeanStressCorrection::None,
        "goodman" => MeanStressCorrection::Goodman {
            ultimate: need("ultimate strength [Pa]")?,
        },
        "gerber" => MeanStressCorrection::Gerber {
            ultimate: need("ultimate strength [Pa]")?,
        },
        "soderberg" => MeanStressCorrection::Soderberg {
            yield_strength: need("yield strength [Pa]")?,
        },
        "morrow" => MeanStressCorrection::Morrow {
            sigma_f_prime: need("fatigue strength coefficient [Pa]")?,
        },
        "swt" => MeanStressCorrection::Swt,
        "walker" => MeanStressCorrection::Walker {
            gamma: need("exponent gamma (0 to 1)")?,
        },
        other => {
            return Err(input_error(format!(
                "mean-stress correction {} is not allowed; use none, goodman, gerber, soderberg, morrow, swt or walker",
                echo(other)
            )))
        }
    };
    c.validate().map_err(err)?;
    Ok(c)
}

/// Checks a mean-stress correction: `kind` and its parameter (a strength [Pa], γ for Walker).
#[pyfunction]
#[pyo3(signature = (kind, parameter=None))]
pub fn check_mean_stress(kind: &str, parameter: Option<f64>) -> PyResult<()> {
    correction(kind, parameter).map(drop)
}

fn cycles_from(range: &[f64], mean: &[f64], count: &[f64]) -> PyResult<Vec<Cycle>> {
    if range.len() != mean.len() || range.len() != count.len() {
        return Err(input_error(format!(
            "range, mean and count must have the same length, got {}, {} and {}",
            range.len(),
            mean.len(),
            count.len()
        )));
    }
    Ok((0..range.len())
        .map(|i| Cycle {
            range: range[i],
            mean: mean[i],
            count: count[i],
            start_index: 0,
            end_index: 0,
        })
        .collect())
}

/// Palmgren–Miner damage of cycles (range, mean [Pa], count) on a curve with a mean-stress
/// correction: (total, per-cycle damage array).
#[pyfunction]
#[pyo3(signature = (range, mean, count, curve, correction_kind="none", correction_parameter=None))]
#[allow(clippy::too_many_arguments)]
pub fn miner_damage<'py>(
    py: Python<'py>,
    range: PyReadonlyArray1<'py, f64>,
    mean: PyReadonlyArray1<'py, f64>,
    count: PyReadonlyArray1<'py, f64>,
    curve: &SnCurvePy,
    correction_kind: &str,
    correction_parameter: Option<f64>,
) -> PyResult<(f64, Bound<'py, PyArray1<f64>>)> {
    let cycles = cycles_from(range.as_slice()?, mean.as_slice()?, count.as_slice()?)?;
    let c = correction(correction_kind, correction_parameter)?;
    let d = fatigue::miner_damage(&cycles, &curve.inner, &c).map_err(err)?;
    Ok((d.total, PyArray1::from_vec(py, d.per_cycle)))
}

/// Equivalent fully reversed ranges [Pa] of (range, mean) pairs under a mean-stress correction.
#[pyfunction]
#[pyo3(signature = (range, mean, correction_kind, correction_parameter=None))]
pub fn equivalent_ranges<'py>(
    py: Python<'py>,
    range: PyReadonlyArray1<'py, f64>,
    mean: PyReadonlyArray1<'py, f64>,
    correction_kind: &str,
    correction_parameter: Option<f64>,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let c = correction(correction_kind, correction_parameter)?;
    let (r, m) = (range.as_slice()?, mean.as_slice()?);
    if r.len() != m.len() {
        return Err(input_error(format!(
            "range and mean must have the same length, got {} and {}",
            r.len(),
            m.len()
        )));
    }
    let out = r
        .iter()
        .zip(m)
        .map(|(&r, &m)| c.equivalent_range(StressRange(r), m).map(|x| x.0))
        .collect::<Result<Vec<_>, _>>()
        .map_err(err)?;
    Ok(PyArray1::from_vec(py, out))
}

/// Damage-equivalent range (Σ nᵢ Δσᵢᵐ / N_eq)^(1/m) [Pa].
#[pyfunction]
pub fn damage_equivalent_range(
    range: PyReadonlyArray1<'_, f64>,
    count: PyReadonlyArray1<'_, f64>,
    m: f64,
    n_eq: f64,
) -> PyResult<f64> {
    let r = range.as_slice()?;
    let cycles = cycles_from(r, &vec![0.0; r.len()], count.as_slice()?)?;
    Ok(fatigue::damage_equivalent_range(&cycles, m, n_eq).map_err(err)?.0)
}

/// A duty cycle of blocks, each a damage per repeat with a number of repeats or an exposure time.
#[pyclass(module = "flexmbd._core")]
#[derive(Default)]
pub struct DutyCycle {
    inner: fatigue::DutyCycle,
}

#[pymethods]
impl DutyCycle {
    #[new]
    fn new() -> Self {
        DutyCycle::default()
    }

    /// A block repeated `repeats` times.
    fn add_repeats(&mut self, damage_per_repeat: f64, repeats: f64) -> PyResult<()> {
        self.inner.add_repeats(damage_per_repeat, repeats).map_err(err)
    }

    /// A history of `history_duration` [s] run for `exposure_time` [s].
    fn add_exposure(&mut self, damage_per_repeat: f64, history_duration: f64, exposure_time: f64) -> PyResult<()> {
        self.inner
            .add_exposure(damage_per_repeat, history_duration, exposure_time)
            .map_err(err)
    }

    /// Damage of one duty cycle.
    fn damage(&self) -> f64 {
        self.inner.damage()
    }

    /// Life in repeats of the duty cycle, 1/D.
    fn life_repeats(&self) -> f64 {
        self.inner.life_repeats()
    }

    /// Life in hours for a duty cycle lasting `duty_cycle_duration` [s].
    fn life_hours(&self, duty_cycle_duration: f64) -> PyResult<f64> {
        self.inner.life_hours(duty_cycle_duration).map_err(err)
    }
}

/// Life in repeats of a history that does Miner damage D per repeat: 1/D (infinite for D = 0).
#[pyfunction]
pub fn life_repeats(damage: f64) -> f64 {
    fatigue::DamageResult {
        total: damage,
        per_cycle: Vec::new(),
    }
    .life_repeats()
}

/// Life in hours, (1/D) T/3600, of a history lasting T = `history_duration` [s] that does damage D.
#[pyfunction]
pub fn life_hours(damage: f64, history_duration: f64) -> PyResult<f64> {
    fatigue::DamageResult {
        total: damage,
        per_cycle: Vec::new(),
    }
    .life_hours(history_duration)
    .map_err(err)
}

/// Adds the fatigue functions and classes to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(life_repeats, m)?)?;
    m.add_function(wrap_pyfunction!(life_hours, m)?)?;
    m.add_function(wrap_pyfunction!(rainflow, m)?)?;
    m.add_function(wrap_pyfunction!(miner_damage, m)?)?;
    m.add_function(wrap_pyfunction!(equivalent_ranges, m)?)?;
    m.add_function(wrap_pyfunction!(damage_equivalent_range, m)?)?;
    m.add_function(wrap_pyfunction!(check_mean_stress, m)?)?;
    m.add_function(wrap_pyfunction!(crate::damage::history_damage, m)?)?;
    m.add_class::<RainflowCounter>()?;
    m.add_class::<SnCurvePy>()?;
    m.add_class::<DutyCycle>()?;
    Ok(())
}
