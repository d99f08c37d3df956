//! Solver settings (SI units) with range checks.

use crate::error::{Error, Result};
use crate::linalg::LinearSolver;
use serde::{Deserialize, Serialize};

/// Newton iteration settings shared by the static and dynamic solvers.
///
/// An iteration has converged when the estimated error of the coordinates is below
/// `absolute_tolerance + relative_tolerance·|q_i|` for every coordinate i (m, rad or –), that of
/// the multipliers below `multiplier_tolerance·max|λ|`, and every constraint residual below
/// `constraint_tolerance`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct NewtonOptions {
    /// Relative tolerance rtol of the coordinates, in (0, 1).
    pub relative_tolerance: f64,
    /// Absolute tolerance atol of the coordinates (m, rad or –).
    pub absolute_tolerance: f64,
    /// Iteration limit per time step or load increment.
    pub max_iterations: usize,
    /// Estimated error of the multipliers (reactions) relative to the largest one seen; None:
    /// max(100 × `relative_tolerance`, 1e-9).
    pub multiplier_tolerance: Option<f64>,
    /// Largest constraint residual max_i |Φ_i| accepted at convergence (m for position rows).
    pub constraint_tolerance: f64,
    /// Keep the factorized iteration matrix across iterations and steps while convergence is
    /// fast (it is rebuilt when convergence slows or the step size changes); false rebuilds it
    /// at every iteration (full Newton).
    pub modified: bool,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            relative_tolerance: 1e-8,
            absolute_tolerance: 1e-10,
            max_iterations: 12,
            multiplier_tolerance: None,
            constraint_tolerance: 1e-11,
            modified: true,
        }
    }
}

impl NewtonOptions {
    /// Checks the ranges of the settings.
    pub fn validate(&self) -> Result<()> {
        if !(self.relative_tolerance > 0.0 && self.relative_tolerance < 1.0) {
            return Err(Error::options(
                "newton.relative_tolerance",
                format!("{} is not in (0, 1)", self.relative_tolerance),
            ));
        }
        if !(self.absolute_tolerance > 0.0 && self.absolute_tolerance.is_finite()) {
            return Err(Error::options(
                "newton.absolute_tolerance",
                format!("{} must be > 0", self.absolute_tolerance),
            ));
        }
        if let Some(tol) = self.multiplier_tolerance {
            if !(tol > 0.0 && tol < 1.0) {
                return Err(Error::options(
                    "newton.multiplier_tolerance",
                    format!("{tol} is not in (0, 1)"),
                ));
            }
        }
        if !(self.constraint_tolerance > 0.0 && self.constraint_tolerance.is_finite()) {
            return Err(Error::options(
                "newton.constraint_tolerance",
                format!("{} must be > 0", self.constraint_tolerance),
            ));
        }
        if self.max_iterations == 0 {
            return Err(Error::options("newton.max_iterations", "must be at least 1"));
        }
        Ok(())
    }

    /// Weighted max-norm of a multiplier increment Δλ = scale·Δλ̂ relative to `magnitude`, the
    /// largest multiplier seen: max_i |Δλ_i| / (tol_λ · magnitude), with tol_λ = `multiplier_tolerance`
    /// or max(100 rtol, 1e-9) (the floor keeps round-off in λ from stalling tight position tolerances).
    pub fn multiplier_error_norm(&self, dl_scaled: &[f64], magnitude: f64, scale: f64) -> f64 {
        let tolerance = self
            .multiplier_tolerance
            .unwrap_or((100.0 * self.relative_tolerance).max(1e-9));
        let largest = dl_scaled.iter().fold(0.0f64, |m, x| m.max(x.abs())) * scale;
        if largest == 0.0 {
            0.0
        } else {
            largest / (tolerance * magnitude)
        }
    }

    /// Weighted max-norm of an increment: max_i |Δq_i| / (atol + rtol |q_i|).
    pub fn error_norm(&self, dq: &[f64], q: &[f64]) -> f64 {
        dq.iter()
            .zip(q)
            .map(|(d, x)| self.coordinate_error(*d, *x))
            .fold(0.0, f64::max)
    }

    /// |Δq| / (atol + rtol |q|): an increment Δq of a coordinate q in units of its tolerance.
    pub fn coordinate_error(&self, dq: f64, q: f64) -> f64 {
        dq.abs() / (self.absolute_tolerance + self.relative_tolerance * q.abs())
    }
}

/// Memory the states of a run may take unless `state_interval` is given [bytes]: 256 MiB.
pub const STATE_BUDGET: f64 = 268_435_456.0;

/// Settings of a time integration with generalized-α.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DynamicOptions {
    /// End time [s].
    pub t_end: f64,
    /// Step size h [s]: the fixed step, or with a `tolerance` the first one.
    #[serde(default = "default_dt")]
    pub dt: f64,
    /// Relative tolerance of the error accumulated over the run (with the model's size as the
    /// absolute floor, see [`super::step_control`]); None: fixed steps of `dt`.
    #[serde(default)]
    pub tolerance: Option<f64>,
    /// Spectral radius at infinite frequency ρ∞ ∈ [0, 1] (1: no numerical damping).
    #[serde(default = "default_rho")]
    pub rho_inf: f64,
    /// Interval between outputs [s]; None: every step.
    #[serde(default)]
    pub output_interval: Option<f64>,
    /// Record the full state (q, q̇, q̈, λ) at the outputs; sensors are always recorded.
    #[serde(default = "yes")]
    pub record_state: bool,
    /// Interval between the full states kept [s]: a state is kept at the first output and at the
    /// first output at or after each multiple of it; None: at every output while the run's states
    /// take at most [`STATE_BUDGET`] bytes, else at the interval that keeps them within it.
    #[serde(default)]
    pub state_interval: Option<f64>,
    /// Smallest step size the step control may use [s]; None: dt / 2¹⁰.
    #[serde(default)]
    pub min_step: Option<f64>,
    /// Factorization of the Newton systems (auto: dense for small systems).
    #[serde(default)]
    pub linear_solver: LinearSolver,
    /// Newton settings.
    #[serde(default)]
    pub newton: NewtonOptions,
}

fn default_dt() -> f64 {
    1e-4
}
fn default_rho() -> f64 {
    0.9
}
fn yes() -> bool {
    true
}

impl DynamicOptions {
    /// The settings of a run to `t_end` [s] with nominal step `dt` [s], every other setting at its default.
    pub fn new(t_end: f64, dt: f64) -> Self {
        DynamicOptions {
            t_end,
            dt,
            tolerance: None,
            rho_inf: default_rho(),
            output_interval: None,
            record_state: true,
            state_interval: None,
            min_step: None,
            linear_solver: LinearSolver::Auto,
            newton: NewtonOptions::default(),
        }
    }

    /// Outputs of the run at most (every step of `dt`, or every `output_interval`, and the last).
    pub fn max_outputs(&self) -> f64 {
        (self.t_end / self.output_interval.unwrap_or(self.dt)).ceil() + 2.0
    }

    /// The interval between the states kept for states of `bytes` each (see `state_interval`;
    /// None: every output), None without `record_state`. Chosen, it is t_end·b/(B − b): the states
    /// at t = 0 and at its multiples up to t_end then take at most B = [`STATE_BUDGET`].
    pub fn kept_state_interval(&self, bytes: f64) -> Option<f64> {
        if !self.record_state {
            return None;
        }
        self.state_interval.or_else(|| {
            (self.max_outputs() * bytes > STATE_BUDGET).then(|| self.t_end * bytes / (STATE_BUDGET - bytes))
        })
    }

    /// The settings of a run to `t_end` [s] with every other setting at its default.
    pub fn until(t_end: f64) -> Self {
        Self::new(t_end, default_dt())
    }

    /// Checks every setting and that the step fits in the run.
    pub fn validate(&self) -> Result<()> {
        if !(self.t_end > 0.0 && self.t_end.is_finite()) {
            return Err(Error::options(
                "t_end",
                format!("{} s must be a finite time > 0", self.t_end),
            ));
        }
        if self.dt > self.t_end {
            return Err(Error::options(
                "dt",
                format!("{} s must not be larger than t_end = {} s", self.dt, self.t_end),
            ));
        }
        self.validate_settings()
    }

    /// Checks the settings that do not depend on the end time.
    pub fn validate_settings(&self) -> Result<()> {
        if !(self.dt > 0.0 && self.dt.is_finite()) {
            return Err(Error::options("dt", format!("{} s must be > 0", self.dt)));
        }
        if !(0.0..=1.0).contains(&self.rho_inf) {
            return Err(Error::options("rho_inf", format!("{} is not in [0, 1]", self.rho_inf)));
        }
        for (name, interval) in [
            ("output_interval", self.output_interval),
            ("state_interval", self.state_interval),
        ] {
            if let Some(o) = interval {
                if !(o > 0.0 && o.is_finite()) {
                    return Err(Error::options(name, format!("{o} s must be > 0")));
                }
            }
        }
        if let Some(tol) = self.tolerance {
            if !(tol > 0.0 && tol < 1.0) {
                return Err(Error::options("tolerance", format!("{tol} is not in (0, 1)")));
            }
        }
        if let Some(m) = self.min_step {
            if !(m > 0.0 && m <= self.dt) {
                return Err(Error::options("min_step", format!("{m} s must be > 0 and ≤ dt")));
            }
        }
        self.newton.validate()
    }
}

/// Settings of a static equilibrium solution.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct StaticOptions {
    /// Number of equal load increments to start with (halved automatically on failure).
    pub load_steps: usize,
    /// Smallest load increment before giving up.
    pub min_load_increment: f64,
    /// Time at which loads and drivers are evaluated [s].
    pub time: f64,
    /// Factorization of the Newton systems (auto: dense for small systems).
    pub linear_solver: LinearSolver,
    /// Newton settings (the static solver always rebuilds the tangent at every iteration).
    pub newton: NewtonOptions,
}

impl Default for StaticOptions {
    fn default() -> Self {
        StaticOptions {
            load_steps: 1,
            min_load_increment: 1e-4,
            time: 0.0,
            linear_solver: LinearSolver::Auto,
            newton: NewtonOptions {
                max_iterations: 25,
                ..NewtonOptions::default()
            },
        }
    }
}

impl StaticOptions {
    /// Checks the ranges of the settings.
    pub fn validate(&self) -> Result<()> {
        if self.load_steps == 0 {
            return Err(Error::options("load_steps", "must be at least 1"));
        }
        if !(self.min_load_increment > 0.0 && self.min_load_increment <= 1.0) {
            return Err(Error::options(
                "min_load_increment",
                format!("{} is not in (0, 1]", self.min_load_increment),
            ));
        }
        if !self.time.is_finite() {
            return Err(Error::options("time", "must be finite"));
        }
        self.newton.validate()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn states_are_kept_at_every_output_within_the_budget_and_thinned_beyond_it() {
        let mut opts = DynamicOptions::new(1.0, 1e-4);
        // 10002 outputs at most: states of 26 kB fit (260 MB), of 27 kB not
        assert_eq!(opts.kept_state_interval(26_000.0), None);
        let dt = opts.kept_state_interval(27_000.0).expect("thinned");
        assert!((dt - 27_000.0 / (STATE_BUDGET - 27_000.0)).abs() < 1e-18);
        assert!(((1.0 / dt).floor() + 1.0) * 27_000.0 <= STATE_BUDGET);
        opts.output_interval = Some(1e-3);
        assert_eq!(opts.kept_state_interval(27_000.0), None);
        opts.state_interval = Some(0.25);
        assert_eq!(opts.kept_state_interval(1.0), Some(0.25));
        opts.record_state = false;
        assert_eq!(opts.kept_state_interval(27_000.0), None);
        opts.state_interval = Some(-1.0);
        assert!(opts.validate().is_err());
    }
}
