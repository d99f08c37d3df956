//! The run's watch on its own quality, so that a result is never a silent wrong answer: the
//! energy balance, the smallest step taken and the constraint residuals, checked at every output.
//!
//! The balance E = T + U + V_g + V_s − W_ext + D (kinetic, strain, gravity and spring energy, work
//! of loads and drivers, energy dissipated by damping) is constant for the exact solution. Its
//! drift is measured against the largest energy exchanged so far,
//! S = max_t max(T, |U|, |V_s|, |V_g − V_g(0)|, |W_ext|, D). Generalized-α with ρ∞ < 1 only
//! removes energy, by well under 0.1 % of S on a resolved run (the seed case: 5e-7 at dt = 1e-4,
//! 6e-4 at dt = 1e-3 with ρ∞ = 0.5); a drift beyond [`ENERGY_WARNING`] of S is reported (a loss
//! beyond [`DAMPED_ENERGY_WARNING`] when numerical damping is asked for). Since
//! D ≥ 0, T + U + V − W can never exceed its initial value: a growth beyond [`ENERGY_FAILURE`] of
//! S — energy the model cannot have, whatever the accuracy of D — stops the run.

use super::options::DynamicOptions;
use super::results::SolverStats;
use crate::system::{Energies, System};

/// Relative energy drift |E − E(0)|/S above which a completed run carries a warning.
pub const ENERGY_WARNING: f64 = 0.01;
/// Relative energy loss accepted with numerical damping (ρ∞ < 1), which is meant to remove the
/// energy of frequencies the step does not resolve: the seed case with a 30 g tip body loses
/// 1.4 % over 3 s at dt = 1e-4 (1.0 % at 5e-5, 0.7 % at 2.5e-5) while its tip motion agrees to
/// 1e-5.
pub const DAMPED_ENERGY_WARNING: f64 = 0.02;
/// Relative energy growth (E − E(0))/S above which the run stops as unstable.
pub const ENERGY_FAILURE: f64 = 0.5;
/// A run whose smallest step fell below this fraction of `dt` carries a warning.
pub const STEP_WARNING: f64 = 1e-3;
/// A constraint residual above this multiple of `constraint_tolerance` at an output is reported.
pub const CONSTRAINT_WARNING: f64 = 100.0;
/// Steps rejected by Newton's method, as a share of the accepted steps, above which a run carries
/// a warning: a resolved run rejects none or a few, at a sudden event; many mean the step does
/// not resolve what happens (contacts closing and opening within a step, a point crossing
/// elements faster than the step follows). Steps the error control rejects are its own working.
pub const REJECTED_WARNING: f64 = 0.05;
/// A contact whose beam sinks into its obstacle by more than this share of its section's half
/// depth carries a warning: the penalty then shifts the contact by a visible part of the
/// section, and its line load ∝ the stiffness k is too soft for the force it carries.
pub const PENETRATION_WARNING: f64 = 0.1;

/// The warnings of the contacts whose beam sinks deeper than [`PENETRATION_WARNING`] of its
/// section's half depth at q (at rest).
pub fn penetration_warnings(system: &System, q: &[f64]) -> Vec<String> {
    let zeros = vec![0.0; q.len()];
    system
        .contact_resultants(q, &zeros)
        .iter()
        .zip(&system.contacts)
        .filter_map(|(r, c)| {
            let half_depth = system.beams[c.beam].section.surface();
            let share = -r.gap / half_depth;
            (share > PENETRATION_WARNING).then(|| {
                format!(
                    "contact '{}': the beam sinks {:.3e} m into the obstacle, {:.0} % of its section's half depth {half_depth:.3e} m (more than {:.0} %); raise the stiffness (now {:.3e} N/m²)",
                    c.name,
                    -r.gap,
                    100.0 * share,
                    100.0 * PENETRATION_WARNING,
                    c.stiffness
                )
            })
        })
        .collect()
}

/// Running extremes of the quality measures over the outputs of one run.
#[derive(Clone, Debug)]
pub struct QualityWatch {
    initial_balance: f64,
    initial_gravity: f64,
    scale: f64,
    /// Signed drift E − E(0) [J] of largest magnitude so far, and when.
    worst_drift: f64,
    worst_drift_time: f64,
    /// Dissipated energy D [J] when the worst drift was seen.
    dissipated_at_worst: f64,
    largest_violation: f64,
    largest_violation_time: f64,
}

impl QualityWatch {
    /// Starts from the energies of the initial state.
    pub fn new(initial: &Energies) -> Self {
        QualityWatch {
            initial_balance: initial.balance(),
            initial_gravity: initial.gravity,
            scale: 0.0,
            worst_drift: 0.0,
            worst_drift_time: 0.0,
            dissipated_at_worst: 0.0,
            largest_violation: 0.0,
            largest_violation_time: 0.0,
        }
    }

    /// Takes in one output; `Err` with the reason when the energy has grown beyond
    /// [`ENERGY_FAILURE`] of the scale.
    pub fn observe(&mut self, t: f64, e: &Energies, violation: f64) -> Result<(), String> {
        if violation > self.largest_violation || violation.is_nan() {
            self.largest_violation = violation;
            self.largest_violation_time = t;
        }
        let exchanged = [
            e.kinetic,
            e.strain.abs(),
            e.spring.abs(),
            (e.gravity - self.initial_gravity).abs(),
            e.external_work.abs(),
            e.dissipated,
        ];
        self.scale = exchanged.iter().fold(self.scale, |m, x| m.max(*x));
        let drift = e.balance() - self.initial_balance;
        // round-off of the energies themselves, which may carry a large constant part (V_g)
        let magnitude = e.kinetic + e.strain.abs() + e.gravity.abs() + e.spring.abs();
        let noise = 1e-9 * (magnitude + e.external_work.abs() + e.dissipated) + 1e-12;
        if !drift.is_finite() {
            return Err(format!(
                "the energy balance became {drift} (the state is no longer finite)"
            ));
        }
        if drift.abs() <= noise || self.scale == 0.0 {
            return Ok(());
        }
        if drift.abs() > self.worst_drift.abs() {
            self.worst_drift = drift;
            self.worst_drift_time = t;
            self.dissipated_at_worst = e.dissipated;
        }
        let created = (drift - e.dissipated) / self.scale;
        if created > ENERGY_FAILURE {
            return Err(format!(
                "the integration is unstable: the energy T + U + V − W grew by {:.4e} J since t = 0, {:.1} % of the largest energy exchanged ({:.4e} J), energy the model cannot have; reduce dt or lower rho_inf",
                drift - e.dissipated,
                100.0 * created,
                self.scale
            ));
        }
        Ok(())
    }

    /// Signed largest relative energy drift (E − E(0))/S over the run so far, S the largest energy
    /// exchanged over the run; 0 when within round-off.
    pub fn energy_error(&self) -> f64 {
        if self.scale > 0.0 {
            self.worst_drift / self.scale
        } else {
            0.0
        }
    }

    /// Largest constraint residual max |Φ| seen at an output.
    pub fn largest_violation(&self) -> f64 {
        self.largest_violation
    }

    /// What a completed run must say about its own quality (empty when all is well).
    pub fn warnings(&self, opts: &DynamicOptions, stats: &SolverStats) -> Vec<String> {
        let mut warnings = Vec::new();
        let drift = self.energy_error();
        let accepted = if drift < 0.0 && opts.rho_inf < 1.0 {
            DAMPED_ENERGY_WARNING
        } else {
            ENERGY_WARNING
        };
        if drift.abs() > accepted {
            let (verb, advice) = if drift > 0.0 && self.dissipated_at_worst > 0.5 * self.worst_drift {
                (
                    "grew",
                    "most of it is energy counted as dissipated by damping that the step does not resolve (stiff damping, or initial velocities the joints had to correct); reduce dt",
                )
            } else if drift > 0.0 {
                ("grew", "reduce dt")
            } else {
                (
                    "fell",
                    "numerical damping (rho_inf < 1) or an unresolved motion removed it; reduce dt, or raise rho_inf towards 1 if numerical damping is not wanted",
                )
            };
            warnings.push(format!(
                "energy balance: the total energy {verb} by {:.2} % of the largest energy exchanged ({:.4e} J, at t = {:.6} s), beyond the {:.0} % the solver accepts; {advice}",
                100.0 * drift.abs(),
                self.worst_drift.abs(),
                self.worst_drift_time,
                100.0 * accepted
            ));
        }
        let min_step = opts.min_step.unwrap_or(opts.dt / 1024.0);
        if opts.tolerance.is_some() && stats.steps > 0 && stats.smallest_step <= min_step * (1.0 + 1e-9) {
            warnings.push(format!(
                "step size: the error control reached min_step = {min_step:.3e} s ({} steps rejected by the error test, {} by Newton); the tolerance may not be met there",
                stats.error_rejections, stats.newton_rejections
            ));
        } else if opts.tolerance.is_none() && stats.steps > 0 && stats.smallest_step < STEP_WARNING * opts.dt {
            warnings.push(format!(
                "step size: the step had to be cut to {:.3e} s ({:.1e} of dt = {:.3e} s) after {} rejected steps; the motion there may be unresolved",
                stats.smallest_step,
                stats.smallest_step / opts.dt,
                opts.dt,
                stats.rejected_steps()
            ));
        }
        if stats.newton_rejections as f64 > REJECTED_WARNING * stats.steps as f64 {
            warnings.push(format!(
                "rejected steps: Newton's method failed in {} steps, {:.1} % of the {} accepted ones, beyond the {:.0} % of a resolved run; the results are those of the smaller steps taken there, but the step does not follow what happens (contacts closing and opening, a point crossing elements); reduce dt",
                stats.newton_rejections,
                100.0 * stats.newton_rejections as f64 / stats.steps as f64,
                stats.steps,
                100.0 * REJECTED_WARNING
            ));
        }
        let limit = CONSTRAINT_WARNING * opts.newton.constraint_tolerance;
        if self.largest_violation > limit || self.largest_violation.is_nan() {
            warnings.push(format!(
                "constraints: a residual reached {:.3e} at t = {:.6} s, above {CONSTRAINT_WARNING} × constraint_tolerance = {limit:.3e}",
                self.largest_violation, self.largest_violation_time
            ));
        }
        warnings
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn energies(kinetic: f64, gravity: f64) -> Energies {
        Energies {
            kinetic,
            gravity,
            ..Energies::default()
        }
    }

    fn options() -> DynamicOptions {
        DynamicOptions::new(1.0, 1e-3)
    }

    #[test]
    fn an_exchange_of_energy_that_balances_is_not_reported() {
        let mut w = QualityWatch::new(&energies(0.0, 10.0));
        for k in 0..100 {
            let t = k as f64 / 100.0;
            let ke = 5.0 * (1.0 - (6.0 * t).cos());
            assert!(w.observe(t, &energies(ke, 10.0 - ke), 0.0).is_ok());
        }
        assert!(w
            .warnings(
                &options(),
                &SolverStats {
                    steps: 100,
                    smallest_step: 1e-3,
                    ..Default::default()
                }
            )
            .is_empty());
        assert_eq!(w.energy_error(), 0.0);
    }

    #[test]
    fn a_loss_of_two_percent_is_a_warning_without_numerical_damping() {
        let mut w = QualityWatch::new(&energies(0.0, 10.0));
        assert!(w.observe(0.5, &energies(4.9, 5.0), 0.0).is_ok()); // 0.1 J lost of 5 J exchanged
        assert!((w.energy_error() + 0.02).abs() < 1e-12);
        let stats = SolverStats {
            steps: 1,
            smallest_step: 1e-3,
            ..Default::default()
        };
        let undamped = DynamicOptions {
            rho_inf: 1.0,
            ..options()
        };
        let warnings = w.warnings(&undamped, &stats);
        assert_eq!(warnings.len(), 1);
        assert!(warnings[0].contains("fell by 2.00 %"), "{}", warnings[0]);
        // with numerical damping (ρ∞ = 0.9) up to 2 % may go
        assert!(w.warnings(&options(), &stats).is_empty());
        assert!(w.observe(0.6, &energies(4.8, 5.0), 0.0).is_ok());
        assert_eq!(w.warnings(&options(), &stats).len(), 1);
    }

    #[test]
    fn energy_the_model_cannot_have_stops_the_run() {
        let mut w = QualityWatch::new(&energies(0.0, 9.5));
        assert!(w.observe(0.1, &energies(1.0, 8.5), 0.0).is_ok());
        let e = w.observe(0.2, &energies(3.9e6, 8.0), 0.0).unwrap_err();
        assert!(e.contains("unstable"), "{e}");
    }

    #[test]
    fn dissipation_that_the_step_overestimates_is_a_warning_not_a_failure() {
        let mut w = QualityWatch::new(&energies(5e-4, 0.0));
        let e = Energies {
            kinetic: 3.6e-3,
            dissipated: 0.1157,
            ..Energies::default()
        };
        assert!(w.observe(5e-3, &e, 0.0).is_ok());
        let warnings = w.warnings(
            &options(),
            &SolverStats {
                steps: 10,
                smallest_step: 1e-3,
                ..Default::default()
            },
        );
        assert_eq!(warnings.len(), 1);
        assert!(warnings[0].contains("dissipated by damping"), "{}", warnings[0]);
    }

    #[test]
    fn a_collapsed_step_and_drifting_constraints_are_warnings() {
        let w = QualityWatch {
            largest_violation: 1e-6,
            ..QualityWatch::new(&energies(0.0, 0.0))
        };
        let stats = SolverStats {
            steps: 10,
            newton_rejections: 3423,
            smallest_step: 8e-12,
            ..Default::default()
        };
        let warnings = w.warnings(&options(), &stats);
        assert_eq!(warnings.len(), 3, "{warnings:?}");
        assert!(warnings[0].contains("3423 rejected steps"));
        assert!(warnings[1].starts_with("rejected steps: Newton's method failed in 3423 steps"));
        assert!(warnings[2].contains("constraints"));
    }

    #[test]
    fn many_steps_rejected_by_newton_are_a_warning_and_the_error_controls_are_not() {
        let w = QualityWatch::new(&energies(0.0, 0.0));
        let stats = |newton_rejections, error_rejections| SolverStats {
            steps: 1000,
            newton_rejections,
            error_rejections,
            smallest_step: 1e-3,
            ..SolverStats::default()
        };
        let warned = |s: SolverStats| {
            w.warnings(&options(), &s)
                .iter()
                .any(|m| m.starts_with("rejected steps"))
        };
        assert!(warned(stats(170, 0)));
        assert!(!warned(stats(50, 0)) && !warned(stats(3, 400)));
    }
}
