//! Time series produced by a simulation, in plain row-major arrays (one row per output time).

use crate::system::Energies;

/// Counters of the work the integrator did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolverStats {
    /// Accepted time steps.
    pub steps: usize,
    /// Steps rejected because Newton failed, each retried with half the step size.
    pub newton_rejections: usize,
    /// Steps rejected by the error test of the step control, each retried with a smaller step.
    pub error_rejections: usize,
    /// Newton iterations in all, those of rejected steps included.
    pub newton_iterations: usize,
    /// Iteration-matrix evaluations, each followed by a numeric LU factorization.
    pub jacobian_evaluations: usize,
    /// Contact updates of a kept iteration matrix (its contact tangents at a new touching set,
    /// the rest kept), each followed by a numeric LU factorization.
    pub contact_updates: usize,
    /// Smallest accepted step size [s].
    pub smallest_step: f64,
    /// Largest accepted step size [s].
    pub largest_step: f64,
    /// Largest relative drift of the energy balance, signed (see [`super::quality`]).
    pub energy_error: f64,
    /// Largest constraint residual max |Φ| at an output.
    pub largest_constraint_violation: f64,
}

impl SolverStats {
    /// Steps rejected in all: by Newton and by the error test.
    pub fn rejected_steps(&self) -> usize {
        self.newton_rejections + self.error_rejections
    }
}

/// Why a step was rejected.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum RejectionCause {
    /// Newton's method did not converge.
    Newton,
    /// The estimated error was above the tolerance.
    Error,
}

/// A rejected step: where it started, how long it was and why it failed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rejection {
    /// Start of the step [s].
    pub time: f64,
    /// Its size [s].
    pub step: f64,
    /// Why it was rejected.
    pub cause: RejectionCause,
}

/// At most this many rejected steps are listed in [`Results::rejections`] (all are counted).
pub const REJECTIONS_KEPT: usize = 1000;

/// Everything recorded at the output times [SI units].
#[derive(Clone, Debug, Default)]
pub struct Results {
    /// Number of generalized coordinates (ndof).
    pub ndof: usize,
    /// Number of constraint rows (ncon).
    pub ncon: usize,
    /// Output times [s].
    pub times: Vec<f64>,
    /// Interval between the states kept [s] (None: every output).
    pub state_interval: Option<f64>,
    /// Whether the full state was kept at each output.
    pub state_recorded: Vec<bool>,
    /// Coordinates q, ndof per kept state; empty unless the full state was recorded.
    pub coordinates: Vec<f64>,
    /// Velocities q̇, ndof per kept state; empty unless the full state was recorded.
    pub velocities: Vec<f64>,
    /// Accelerations q̈, ndof per kept state; empty unless the full state was recorded.
    pub accelerations: Vec<f64>,
    /// Lagrange multipliers λ, ncon per kept state; empty unless the full state was recorded.
    pub multipliers: Vec<f64>,
    /// Names of the sensor columns.
    pub sensor_columns: Vec<String>,
    /// Sensor values, `sensor_columns.len()` per row (NaN where a sensor was not due).
    pub sensors: Vec<f64>,
    /// Whether each sensor was recorded, one per sensor per row.
    pub sensor_recorded: Vec<bool>,
    /// Reaction of each joint on its first marker's body, [`crate::system::System::reaction_width`] per joint per row:
    /// (F_x, F_y, M_z) in a planar model, (F_x, F_y, F_z, M_x, M_y, M_z) in a spatial one.
    pub reactions: Vec<f64>,
    /// Energies at each output.
    pub energies: Vec<Energies>,
    /// max |Φ_i| over all constraint rows at each output.
    pub constraint_violation: Vec<f64>,
    /// Size of the last step before each output [s] (the first step at t = 0).
    pub step_sizes: Vec<f64>,
    /// Accepted steps up to each output.
    pub accepted_steps: Vec<u64>,
    /// Rejected steps (both causes) up to each output.
    pub rejected_steps: Vec<u64>,
    /// The first [`REJECTIONS_KEPT`] rejected steps.
    pub rejections: Vec<Rejection>,
    /// Counters of the integrator's work.
    pub stats: SolverStats,
    /// What a completed run says about its own quality (energy drift, a collapsed step,
    /// constraint drift); empty when all is well.
    pub warnings: Vec<String>,
}

impl Results {
    /// Number of outputs.
    pub fn len(&self) -> usize {
        self.times.len()
    }

    /// Whether there are no outputs.
    pub fn is_empty(&self) -> bool {
        self.times.is_empty()
    }

    /// Number of sensors (of `sensor_recorded`'s entries per row).
    pub fn sensor_count(&self) -> usize {
        self.sensor_recorded.len() / self.times.len().max(1)
    }

    /// Lists a rejected step (the first [`REJECTIONS_KEPT`] are kept).
    pub(super) fn add_rejection(&mut self, rejection: Rejection) {
        if self.rejections.len() < REJECTIONS_KEPT {
            self.rejections.push(rejection);
        }
    }

    /// A copy of the outputs from row `first` on (with the current statistics), for writing results
    /// while the run goes on.
    pub fn tail(&self, first: usize) -> Results {
        let rows = |v: &[f64], width: usize| -> Vec<f64> { v.get(first * width..).map_or(Vec::new(), <[f64]>::to_vec) };
        let state = if self.coordinates.is_empty() { 0 } else { self.ndof };
        let multipliers = if self.multipliers.is_empty() { 0 } else { self.ncon };
        // the state rows of the outputs from `first` on
        let kept = self.state_recorded.iter().take(first).filter(|&&k| k).count();
        let states =
            |v: &[f64], width: usize| -> Vec<f64> { v.get(kept * width..).map_or(Vec::new(), <[f64]>::to_vec) };
        Results {
            ndof: self.ndof,
            ncon: self.ncon,
            times: rows(&self.times, 1),
            state_interval: self.state_interval,
            state_recorded: self.state_recorded.get(first..).map_or(Vec::new(), <[bool]>::to_vec),
            coordinates: states(&self.coordinates, state),
            velocities: states(&self.velocities, state),
            accelerations: states(&self.accelerations, state),
            multipliers: states(&self.multipliers, multipliers),
            sensor_columns: self.sensor_columns.clone(),
            sensors: rows(&self.sensors, self.sensor_columns.len()),
            sensor_recorded: self
                .sensor_recorded
                .get(first * self.sensor_count()..)
                .map_or(Vec::new(), <[bool]>::to_vec),
            reactions: rows(&self.reactions, self.reactions.len() / self.times.len().max(1)),
            energies: self.energies.get(first..).map_or(Vec::new(), <[Energies]>::to_vec),
            constraint_violation: rows(&self.constraint_violation, 1),
            step_sizes: rows(&self.step_sizes, 1),
            accepted_steps: self.accepted_steps.get(first..).map_or(Vec::new(), <[u64]>::to_vec),
            rejected_steps: self.rejected_steps.get(first..).map_or(Vec::new(), <[u64]>::to_vec),
            rejections: self.rejections.clone(),
            stats: self.stats,
            warnings: self.warnings.clone(),
        }
    }
}
