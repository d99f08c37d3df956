//! Output recorder of a time integration: appends one row per output time to the [`Results`]
//! (time, optionally the state q, q̇, q̈, λ, the sensor values, the joint reactions, the
//! energies of the balance T + U + V_g + V_s − W_ext + D, the constraint residual max |Φ_i| and
//! the step history: the last step size and the accepted and rejected steps so far).
//! Its workspaces are sized once, so recording allocates only when a result vector grows.

use super::results::{Results, SolverStats};
use crate::system::section_forces::State;
use crate::system::{Energies, System};

/// Output buffer that appends one row per output time.
pub(super) struct Recorder<'a> {
    system: &'a System,
    record_state: bool,
    /// The outputs recorded so far.
    pub(super) results: Results,
    /// Workspace for M q̇ (ndof).
    mass_times_velocity: Vec<f64>,
    /// Workspace for Φ(q, t) (ncon).
    constraint_values: Vec<f64>,
    /// When each sensor's next output is due [s].
    next_due: Vec<f64>,
    /// Which sensors are due at the output being recorded.
    due: Vec<bool>,
}

impl<'a> Recorder<'a> {
    /// An empty recorder for `system`; with `record_state` the full state is kept at each output.
    pub(super) fn new(system: &'a System, record_state: bool) -> Self {
        Recorder {
            system,
            record_state,
            results: Results {
                ndof: system.ndof,
                ncon: system.ncon,
                sensor_columns: system.sensors.iter().flat_map(|s| s.columns.iter().cloned()).collect(),
                ..Results::default()
            },
            mass_times_velocity: vec![0.0; system.ndof],
            constraint_values: vec![0.0; system.ncon],
            next_due: vec![0.0; system.sensors.len()],
            due: vec![true; system.sensors.len()],
        }
    }

    /// Appends the state (q, q̇, q̈, λ) at time `t`; `work` = (work of loads and drivers,
    /// dissipated energy) since t = 0, `stats` the integrator's counters and `step` the size of the
    /// last step [s].
    #[allow(clippy::too_many_arguments)]
    pub(super) fn record(
        &mut self,
        t: f64,
        q: &[f64],
        v: &[f64],
        acc: &[f64],
        lambda: &[f64],
        work: (f64, f64),
        stats: &SolverStats,
        step: f64,
    ) {
        let sys = self.system;
        let energies = Energies {
            external_work: work.0,
            dissipated: work.1,
            ..sys.energies_with(q, v, &mut self.mass_times_velocity)
        };
        let r = &mut self.results;
        r.times.push(t);
        if self.record_state {
            r.coordinates.extend_from_slice(q);
            r.velocities.extend_from_slice(v);
            r.accelerations.extend_from_slice(acc);
            r.multipliers.extend_from_slice(lambda);
        }
        let state = State {
            q,
            v,
            a: acc,
            lambda,
            t,
        };
        for ((sensor, next), due) in sys.sensors.iter().zip(&mut self.next_due).zip(&mut self.due) {
            let at = sensor.due(t, *next);
            *due = at.is_some();
            *next = at.unwrap_or(*next);
        }
        sys.record_sensors(&state, &self.due, &mut r.sensors);
        r.sensor_recorded.extend_from_slice(&self.due);
        sys.reactions(q, lambda, &mut r.reactions);
        r.energies.push(energies);
        let phi = &mut self.constraint_values;
        sys.constraint_values(q, t, phi);
        r.constraint_violation.push(phi.iter().fold(0.0, |m, x| m.max(x.abs())));
        r.step_sizes.push(step);
        r.accepted_steps.push(stats.steps as u64);
        r.rejected_steps
            .push((stats.rejected_steps + stats.error_rejections) as u64);
    }
}
