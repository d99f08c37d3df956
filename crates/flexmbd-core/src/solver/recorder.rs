//! Output recorder of a time integration: appends one row per output time to the [`Results`]
//! (time, optionally the state q, q̇, q̈, λ, the sensor values, the joint reactions, the
//! energies of the balance T + U + V_g + V_s − W_ext + D, the constraint residual max |Φ_i| and
//! the step history: the last step size and the accepted and rejected steps so far).
//! Its workspaces are sized once, so recording allocates only when a result vector grows.

use super::results::{Results, SolverStats};
use crate::system::section_forces::State;
use crate::system::{Energies, System};

/// Whether an output at time `t` is due for a series kept every `interval` (None: at every output)
/// whose next output is due at `next` [s]: the first output, then the first at or after each
/// multiple of the interval; if so `next` moves on to the next multiple.
pub(super) fn due(interval: Option<f64>, t: f64, next: &mut f64) -> bool {
    match interval {
        None => true,
        Some(dt) if t >= *next - 1e-9 * dt => {
            *next = ((t / dt + 1e-9).floor() + 1.0) * dt;
            true
        }
        Some(_) => false,
    }
}

/// Output buffer that appends one row per output time.
pub(super) struct Recorder<'a> {
    system: &'a System,
    record_state: bool,
    /// When the next state is due [s] (kept `results.state_interval` apart).
    next_state: f64,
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
    /// An empty recorder for `system`; with `record_state` the full state is kept at the outputs
    /// `state_interval` apart (None: at each output).
    pub(super) fn new(system: &'a System, record_state: bool, state_interval: Option<f64>) -> Self {
        Recorder {
            system,
            record_state,
            next_state: 0.0,
            results: Results {
                ndof: system.ndof,
                ncon: system.ncon,
                sensor_columns: system.sensors.iter().flat_map(|s| s.columns.iter().cloned()).collect(),
                state_interval,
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
        let keep = self.record_state && due(r.state_interval, t, &mut self.next_state);
        r.state_recorded.push(keep);
        if keep {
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
        for ((sensor, next), taken) in sys.sensors.iter().zip(&mut self.next_due).zip(&mut self.due) {
            *taken = due(sensor.output_interval, t, next);
        }
        sys.record_sensors(&state, &self.due, &mut r.sensors);
        r.sensor_recorded.extend_from_slice(&self.due);
        sys.reactions(q, t, lambda, &mut r.reactions);
        r.energies.push(energies);
        let phi = &mut self.constraint_values;
        sys.constraint_values(q, t, phi);
        r.constraint_violation.push(phi.iter().fold(0.0, |m, x| m.max(x.abs())));
        r.step_sizes.push(step);
        r.accepted_steps.push(stats.steps as u64);
        r.rejected_steps.push(stats.rejected_steps() as u64);
    }
}

#[cfg(test)]
mod tests {
    use super::due;

    #[test]
    fn a_series_is_due_at_the_first_output_at_or_after_each_multiple_of_its_interval() {
        let mut next = 0.0;
        // outputs every 1 ms, and 7.3 ms: the step control's output times need not meet the multiples
        let times = [
            0.0,
            1e-3,
            2e-3,
            3e-3,
            4e-3,
            5e-3 - 1e-16,
            6e-3,
            7.3e-3,
            9e-3,
            10.2e-3,
            11e-3,
        ];
        let kept: Vec<f64> = times.into_iter().filter(|&t| due(Some(5e-3), t, &mut next)).collect();
        assert_eq!(kept, [0.0, 5e-3 - 1e-16, 10.2e-3]);
        assert!((next - 15e-3).abs() < 1e-15);
        assert!([0.0, 1e-7, 3.0].iter().all(|&t| due(None, t, &mut 0.0)));
    }
}
