//! The time loop: generalized-α steps from the consistent initial state to the end time, with
//! fixed steps or steps chosen by the error control, every requested output time met exactly,
//! step halving when Newton fails, the energy balance and the outputs recorded as it goes.

use super::generalized_alpha::Integrator;
use super::options::DynamicOptions;
use super::quality::QualityWatch;
use super::recorder::Recorder;
use super::results::{Rejection, RejectionCause, Results};
use super::spikes::SpikeWatch;
use super::step_control::{StepControl, REDUCTION};
use crate::error::{Error, Result};
use crate::system::{System, WorkMeter};

/// Checks that `opts` can run on `system` before anything is computed: the options' ranges and
/// the memory the outputs will need.
pub fn check_run(system: &System, opts: &DynamicOptions) -> Result<()> {
    opts.validate()?;
    let outputs = opts.max_outputs();
    let state = if opts.record_state {
        let width = 3 * system.ndof + system.ncon;
        // the share of the outputs that keep their state
        let kept = opts
            .kept_state_interval(8.0 * width as f64)
            .map_or(1.0, |dt| ((opts.t_end / dt).ceil() + 2.0).min(outputs) / outputs);
        (width as f64 * kept).ceil() as usize
    } else {
        0
    };
    let per_row = 11 + state + system.sensor_width() + 3 * system.constraints.len();
    crate::memory::check_outputs(outputs, per_row)
}

/// Largest ρ∞ that sliding joints were seen to run with.
const SLIDING_RHO_INF: f64 = 0.95;

/// A warning when sliding joints run with ρ∞ above [`SLIDING_RHO_INF`]: with little numerical
/// damping their forces were seen to grow from round-off as the point crosses elements (at ρ∞ = 1
/// for every step size, at 0.97 for some).
fn sliding_damping_warning(system: &System, opts: &DynamicOptions) -> Option<String> {
    let sliding = system.constraints.iter().find(|c| c.kind.moves())?;
    (opts.rho_inf > SLIDING_RHO_INF).then(|| {
        format!(
            "rho_inf = {} leaves sliding joint '{}' almost without numerical damping: its forces can grow from round-off as its point crosses elements, until the run fails as unstable; use rho_inf ≤ {SLIDING_RHO_INF} (the default is 0.9)",
            opts.rho_inf, sliding.name
        )
    })
}

/// The next step from `t`: of size `h_nominal`, shortened so that `output_time` is met exactly.
/// Fixed steps take the nominal size and only the last one before an output is shortened (within a
/// relative 1e-6, so no sliver of a step is ever left); controlled steps divide the way to the
/// output into equal steps no larger than `h_nominal`, so the step stays the same from one output
/// interval to the next.
fn next_step(t: f64, output_time: f64, h_nominal: f64, controlled: bool) -> (f64, f64) {
    let to_output = output_time - t;
    if to_output <= h_nominal * (1.0 + 1e-6) {
        (to_output, output_time)
    } else if controlled {
        let steps = (to_output / h_nominal - 1e-6).ceil();
        (to_output / steps, t + to_output / steps)
    } else {
        (h_nominal, t + h_nominal)
    }
}

/// The state a run starts from instead of the model's initial one: a static equilibrium at rest
/// ([`super::solve_static`]), or the last state of an earlier run, which it continues.
#[derive(Clone, Copy, Debug)]
pub struct Start<'a> {
    /// The time t₀ [s] the run starts at; it runs on to `t_end`, its time functions from t₀.
    pub time: f64,
    /// Coordinates q(t₀).
    pub coordinates: &'a [f64],
    /// Velocities q̇(t₀) (None: the model's initial velocities, at rest unless the bodies and beams
    /// were given some: a pantograph's head at its running speed).
    pub velocities: Option<&'a [f64]>,
}

/// `start` holds one finite number per coordinate (and velocity) of `system`, at a time before
/// `t_end`.
fn check_start(system: &System, opts: &DynamicOptions, start: Option<&Start>) -> Result<()> {
    let Some(start) = start else { return Ok(()) };
    for (what, values) in [
        ("coordinates", Some(start.coordinates)),
        ("velocities", start.velocities),
    ] {
        match values {
            Some(x) if x.len() != system.ndof => {
                return Err(Error::options(
                    "initial",
                    format!("the start has {} {what}; this model has {}", x.len(), system.ndof),
                ))
            }
            Some(x) if !x.iter().all(|x| x.is_finite()) => {
                return Err(Error::options("initial", format!("the start's {what} must be finite")))
            }
            _ => {}
        }
    }
    if !(start.time.is_finite() && start.time >= 0.0 && start.time < opts.t_end) {
        return Err(Error::options(
            "initial",
            format!(
                "the start is at t = {} s; a run from it needs t_end = {} s after it",
                start.time, opts.t_end
            ),
        ));
    }
    Ok(())
}

/// Integrates from the initial state to `opts.t_end`.
///
/// `observer(t, results)` is called after every step with the outputs so far and stops the run (as
/// [`Error::Interrupted`]) when it returns false. The results up to the last converged output are
/// returned in every case, with the error that ended the run early, if any.
pub fn simulate(
    system: &System,
    opts: &DynamicOptions,
    observer: &mut dyn FnMut(f64, &Results) -> bool,
) -> (Results, Result<()>) {
    simulate_from(system, opts, None, observer)
}

/// Integrates as [`simulate`] does, from `start` instead of the model's initial state when given:
/// from its time t₀ to `opts.t_end`, with outputs at t₀ + k·`output_interval`.
pub fn simulate_from(
    system: &System,
    opts: &DynamicOptions,
    start: Option<&Start>,
    observer: &mut dyn FnMut(f64, &Results) -> bool,
) -> (Results, Result<()>) {
    let state_bytes = 8.0 * (3 * system.ndof + system.ncon) as f64;
    let mut recorder = Recorder::new(system, opts.record_state, opts.kept_state_interval(state_bytes));
    if let Err(e) = check_run(system, opts).and_then(|()| check_start(system, opts, start)) {
        return (recorder.results, Err(e));
    }
    let mut integrator = Integrator::new(system, opts);
    let mut state = match integrator.initial_state(start) {
        Ok(s) => s,
        Err(e) => return (recorder.results, Err(e)),
    };
    let mut control = opts
        .tolerance
        .map(|tol| StepControl::new(tol, opts.t_end, &state.q, &integrator.method));
    let largest = |l: &[f64]| l.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    integrator.multiplier_scale = largest(&state.lambda);
    // the workspace of the next state, allocated once
    let mut next = state.clone();
    let mut work = WorkMeter::new(system, &state.q, &state.v, &state.lambda, state.t);
    state.record(&mut recorder, work.work(), &integrator.stats);
    let mut watch = QualityWatch::new(&recorder.results.energies[0]);
    let mut spikes = SpikeWatch::new(system);
    spikes.observe(system, state.t, &state.q, &state.lambda);

    let output_interval = opts.output_interval.unwrap_or(opts.dt);
    let t_start = state.t;
    let min_step = opts.min_step.unwrap_or(opts.dt / 1024.0);
    let time_tol = 1e-9 * opts.dt;
    let mut next_output = 1usize;
    let mut h_nominal = opts.dt;
    let mut easy_steps = 0usize;
    // (t, h, ε) of the first error-test failure from the current state
    let mut retry: Option<(f64, f64, f64)> = None;
    let outcome = loop {
        if state.t >= opts.t_end - time_tol {
            break Ok(());
        }
        let output_time = (t_start + next_output as f64 * output_interval).min(opts.t_end);
        let (h, t_next) = next_step(state.t, output_time, h_nominal, control.is_some());
        if control.is_some() {
            state.rescale_to(h);
        } else {
            state.step = h;
        }
        let converged = integrator.step(&state, &mut next, h, t_next);
        // the error test of controlled steps (a step of min_step is accepted as it is), and the
        // step it asks for next
        let mut factor = 1.0;
        if let (Some(c), true) = (&control, converged) {
            let error = c.error(h, next.t, &next.q);
            factor = c.factor(error);
            // retried smaller, the estimate must fall as h²; one that does not measures the
            // correction of the index-3 velocities (O(h)), not the truncation error: accepted
            let truncation = retry.is_none_or(|(t0, h0, e0)| t0 != state.t || error <= 4.0 * e0 * (h / h0).powi(2));
            if !error.is_finite() || (error > 1.0 && h > min_step && truncation) {
                integrator.stats.error_rejections += 1;
                recorder.results.add_rejection(Rejection {
                    time: state.t,
                    step: h,
                    cause: RejectionCause::Error,
                });
                if retry.is_none_or(|(t0, ..)| t0 != state.t) {
                    retry = Some((state.t, h, error));
                }
                h_nominal = (h * if error.is_finite() { factor } else { REDUCTION }).max(min_step);
                continue;
            }
            // a step accepted after a rejection does not let the next one grow
            if !truncation || retry.is_some_and(|(t0, ..)| t0 == state.t) {
                factor = factor.min(1.0);
            }
        }
        if converged {
            integrator.stats.steps += 1;
            integrator.stats.smallest_step = integrator.stats.smallest_step.min(h);
            integrator.stats.largest_step = integrator.stats.largest_step.max(h);
            work.step(system, h, &state.q, (&next.q, &next.v, &next.lambda, next.t));
            integrator.multiplier_scale = integrator.multiplier_scale.max(largest(&next.lambda));
            if let Some(c) = &mut control {
                c.accept(next.t, &next.q);
            }
            // the accepted state becomes the current one; the old one is the next step's workspace
            std::mem::swap(&mut state, &mut next);
            if state.t == output_time {
                state.record(&mut recorder, work.work(), &integrator.stats);
                next_output += 1;
                let r = &recorder.results;
                let (e, phi) = (r.energies[r.len() - 1], r.constraint_violation[r.len() - 1]);
                spikes.observe(system, state.t, &state.q, &state.lambda);
                if let Err(message) = watch.observe(state.t, &e, phi) {
                    break Err(Error::Solver {
                        time: state.t,
                        step: Some(h),
                        residual: f64::NAN,
                        message,
                    });
                }
            }
            if control.is_some() {
                // a step shortened to meet an output does not shorten the next ones
                h_nominal = if factor >= 1.0 {
                    h_nominal.max(h * factor)
                } else {
                    h * factor
                };
            } else {
                easy_steps += 1;
                if h_nominal < opts.dt && easy_steps >= 4 {
                    h_nominal = (2.0 * h_nominal).min(opts.dt);
                    easy_steps = 0;
                }
            }
            if !observer(state.t, &recorder.results) {
                break Err(Error::Interrupted { time: state.t });
            }
        } else {
            integrator.stats.newton_rejections += 1;
            recorder.results.add_rejection(Rejection {
                time: state.t,
                step: h,
                cause: RejectionCause::Newton,
            });
            integrator.factored_for = None;
            // a bordered band LU's factors pass a lenient accuracy probe (see BorderedLu): after a
            // failed step the sparse LU takes over, pivoting across the whole matrix
            integrator.lu.fall_back();
            easy_steps = 0;
            h_nominal = 0.5 * h;
            if h_nominal < min_step {
                break Err(Error::Solver {
                    time: state.t,
                    step: Some(h),
                    residual: integrator.last_residual,
                    message: format!(
                        "Newton's method did not converge within {} iterations ({}), and the step cannot be halved below min_step = {min_step:.3e} s",
                        opts.newton.max_iterations, integrator.failure
                    ),
                });
            }
        }
    };
    // the last converged state is always kept, even between output times
    if recorder.results.times.last() != Some(&state.t) {
        state.record(&mut recorder, work.work(), &integrator.stats);
    }
    let mut stats = integrator.stats;
    stats.energy_error = watch.energy_error();
    stats.largest_constraint_violation = watch.largest_violation();
    if outcome.is_ok() {
        recorder.results.warnings = watch.warnings(opts, &stats);
        recorder.results.warnings.extend(spikes.warnings(system));
    }
    recorder.results.warnings.extend(integrator.start_up.warning(system));
    recorder.results.warnings.extend(sliding_damping_warning(system, opts));
    recorder.results.stats = stats;
    (recorder.results, outcome)
}
