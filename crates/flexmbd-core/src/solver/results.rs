//! Time series produced by a simulation, in plain row-major arrays (one row per output time).

use crate::system::Energies;

/// Counters of the work the integrator did.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SolverStats {
    /// Accepted time steps.
    pub steps: usize,
    /// Rejected steps, each retried with half the step size.
    pub rejected_steps: usize,
    /// Newton iterations in all, those of rejected steps included.
    pub newton_iterations: usize,
    /// Iteration-matrix evaluations, each followed by a numeric LU factorization.
    pub jacobian_evaluations: usize,
    /// Smallest accepted step size [s].
    pub smallest_step: f64,
    /// Largest relative drift of the energy balance, signed (see [`super::quality`]).
    pub energy_error: f64,
    /// Largest constraint residual max |Φ| at an output.
    pub largest_constraint_violation: f64,
}

/// Everything recorded at the output times [SI units].
#[derive(Clone, Debug, Default)]
pub struct Results {
    /// Number of generalized coordinates (ndof).
    pub ndof: usize,
    /// Number of constraint rows (ncon).
    pub ncon: usize,
    /// Output times [s].
    pub times: Vec<f64>,
    /// Coordinates q, ndof per row; empty unless the full state was recorded.
    pub coordinates: Vec<f64>,
    /// Velocities q̇, ndof per row; empty unless the full state was recorded.
    pub velocities: Vec<f64>,
    /// Accelerations q̈, ndof per row; empty unless the full state was recorded.
    pub accelerations: Vec<f64>,
    /// Lagrange multipliers λ, ncon per row; empty unless the full state was recorded.
    pub multipliers: Vec<f64>,
    /// Names of the sensor columns.
    pub sensor_columns: Vec<String>,
    /// Sensor values, `sensor_columns.len()` per row.
    pub sensors: Vec<f64>,
    /// Reaction (F_x, F_y, M_z) of each joint on its first marker's body, 3 per joint per row.
    pub reactions: Vec<f64>,
    /// Energies at each output.
    pub energies: Vec<Energies>,
    /// max |Φ_i| over all constraint rows at each output.
    pub constraint_violation: Vec<f64>,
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

    /// A copy of the outputs from row `first` on (with the current statistics), for writing results
    /// while the run goes on.
    pub fn tail(&self, first: usize) -> Results {
        let rows = |v: &[f64], width: usize| -> Vec<f64> { v.get(first * width..).map_or(Vec::new(), <[f64]>::to_vec) };
        let state = if self.coordinates.is_empty() { 0 } else { self.ndof };
        let multipliers = if self.multipliers.is_empty() { 0 } else { self.ncon };
        Results {
            ndof: self.ndof,
            ncon: self.ncon,
            times: rows(&self.times, 1),
            coordinates: rows(&self.coordinates, state),
            velocities: rows(&self.velocities, state),
            accelerations: rows(&self.accelerations, state),
            multipliers: rows(&self.multipliers, multipliers),
            sensor_columns: self.sensor_columns.clone(),
            sensors: rows(&self.sensors, self.sensor_columns.len()),
            reactions: rows(&self.reactions, self.reactions.len() / self.times.len().max(1)),
            energies: self.energies.get(first..).map_or(Vec::new(), <[Energies]>::to_vec),
            constraint_violation: rows(&self.constraint_violation, 1),
            stats: self.stats,
            warnings: self.warnings.clone(),
        }
    }
}
