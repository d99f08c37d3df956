//! Generalized-α time integration of the index-3 DAE (Arnold & Brüls 2007, Multibody Syst.
//! Dyn. 18:185–202), with constraint scaling, consistent initial accelerations, a (modified)
//! Newton method with the analytic iteration matrix, and step halving on failure.
//!
//! With α_m = (2ρ∞ − 1)/(ρ∞ + 1), α_f = ρ∞/(ρ∞ + 1), γ = ½ + α_f − α_m, β = ¼(γ + ½)²:
//! (1 − α_m) a_{n+1} + α_m a_n = (1 − α_f) q̈_{n+1} + α_f q̈_n,
//! q_{n+1} = q_n + h q̇_n + h²(½ − β) a_n + h² β a_{n+1},  q̇_{n+1} = q̇_n + h(1 − γ) a_n + hγ a_{n+1},
//! and the equations of motion and Φ(q_{n+1}, t_{n+1}) = 0 hold at t_{n+1}. The dynamic
//! equations are scaled by 1/β′ (β′ = (1 − α_m)/(β h² (1 − α_f))) and the multipliers by β′,
//! which keeps the iteration matrix well conditioned as h → 0.

use super::newton_failure::NewtonFailure;
use super::options::DynamicOptions;
use super::quality::QualityWatch;
use super::recorder::Recorder;
use super::results::{Results, SolverStats};
use crate::error::{Error, Result};
use crate::linalg::SparseLu;
use crate::system::{MatrixCoefficients, System};

/// The method's coefficients for a spectral radius ρ∞.
#[derive(Clone, Copy, Debug)]
pub struct GeneralizedAlpha {
    /// α_m = (2ρ∞ − 1)/(ρ∞ + 1).
    pub alpha_m: f64,
    /// α_f = ρ∞/(ρ∞ + 1).
    pub alpha_f: f64,
    /// γ = ½ + α_f − α_m.
    pub gamma: f64,
    /// β = ¼(γ + ½)².
    pub beta: f64,
}

impl GeneralizedAlpha {
    /// The coefficients for spectral radius `rho_inf` ρ∞ ∈ [0, 1].
    pub fn new(rho_inf: f64) -> Self {
        let alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
        let alpha_f = rho_inf / (rho_inf + 1.0);
        let gamma = 0.5 + alpha_f - alpha_m;
        GeneralizedAlpha {
            alpha_m,
            alpha_f,
            gamma,
            beta: 0.25 * (gamma + 0.5).powi(2),
        }
    }

    /// (β′, γ′): ∂q̈/∂q and ∂q̇/∂q along a Newton correction at step size h.
    fn derivatives(&self, h: f64) -> (f64, f64) {
        (
            (1.0 - self.alpha_m) / (self.beta * h * h * (1.0 - self.alpha_f)),
            self.gamma / (self.beta * h),
        )
    }
}

/// State at one instant: coordinates, velocities, accelerations, algorithmic accelerations and
/// multipliers.
#[derive(Clone, Debug)]
struct State {
    t: f64,
    q: Vec<f64>,
    v: Vec<f64>,
    acc: Vec<f64>,
    a: Vec<f64>,
    lambda: Vec<f64>,
}

impl State {
    /// Appends this state to the outputs; `work` as in [`Recorder::record`].
    fn record(&self, recorder: &mut Recorder, work: (f64, f64)) {
        recorder.record(self.t, &self.q, &self.v, &self.acc, &self.lambda, work);
    }
}

struct Integrator<'a> {
    system: &'a System,
    opts: &'a DynamicOptions,
    method: GeneralizedAlpha,
    lu: SparseLu,
    values: Vec<f64>,
    r: Vec<f64>,
    /// Step size the current factorization was built for (None: no valid factorization).
    factored_for: Option<f64>,
    stats: SolverStats,
    last_residual: f64,
    /// Newton contraction rate observed last, used to judge a first iteration.
    last_rate: f64,
    /// Largest |λ| of the accepted states, the scale of the multipliers' tolerance.
    multiplier_scale: f64,
    /// Why the last rejected step failed.
    failure: NewtonFailure,
}

impl<'a> Integrator<'a> {
    fn factorize(&mut self, q: &[f64], v: &[f64], lambda: &[f64], t: f64, c: MatrixCoefficients) -> bool {
        self.system.iteration_matrix(q, v, lambda, t, 1.0, c, &mut self.values);
        self.stats.jacobian_evaluations += 1;
        self.lu.factorize(&self.values).is_ok()
    }

    /// Consistent initial state: positions and velocities projected onto the constraints
    /// (smallest M-norm correction), then [M Φ_qᵀ; Φ_q 0][q̈; λ] = [Q_e − f; −(Φ_q q̇)_q q̇ − Φ_tt].
    fn initial_state(&mut self) -> Result<State> {
        let s = self.system;
        let (n, m) = (s.ndof, s.ncon);
        let mut q = s.q0.clone();
        let mut v = s.v0.clone();
        let lambda0 = vec![0.0; m];
        let mass_only = MatrixCoefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 0.0,
        };
        let fail = |what: &str| Error::Solver {
            time: 0.0,
            step: self.opts.dt,
            residual: f64::NAN,
            message: format!(
                "{what}: the matrix [M Φ_qᵀ; Φ_q 0] is singular (redundant constraints or a body without mass)"
            ),
        };
        let mut rhs = vec![0.0; n + m];
        let mut phi = vec![0.0; m];
        for _ in 0..10 {
            s.constraint_values(&q, 0.0, &mut phi);
            if phi.iter().all(|x| x.abs() <= 1e-13) {
                break;
            }
            if !self.factorize(&q, &v, &lambda0, 0.0, mass_only) {
                return Err(fail("initial position projection"));
            }
            rhs.fill(0.0);
            for i in 0..m {
                rhs[n + i] = -phi[i];
            }
            self.lu
                .solve_in_place(&mut rhs)
                .map_err(|_| fail("initial position projection"))?;
            for i in 0..n {
                q[i] += rhs[i];
            }
        }
        if !self.factorize(&q, &v, &lambda0, 0.0, mass_only) {
            return Err(fail("consistent initial conditions"));
        }
        let (mut phi_t, mut phi_tt) = (vec![0.0; m], vec![0.0; m]);
        s.constraint_time_derivatives(0.0, &mut phi_t, &mut phi_tt);
        let mut jv = vec![0.0; m];
        s.constraint_jacobian_mul(&q, 0.0, &v, &mut jv);
        rhs.fill(0.0);
        for i in 0..m {
            rhs[n + i] = -(jv[i] + phi_t[i]);
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|_| fail("initial velocity projection"))?;
        for i in 0..n {
            v[i] += rhs[i];
        }
        let mut conv = vec![0.0; m];
        s.constraint_convective_term(&q, &v, &mut conv);
        s.residual(&q, &v, None, &lambda0, 0.0, 1.0, &mut rhs);
        for x in rhs[..n].iter_mut() {
            *x = -*x;
        }
        for i in 0..m {
            rhs[n + i] = -(conv[i] + phi_tt[i]);
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|_| fail("consistent initial accelerations"))?;
        self.factored_for = None;
        Ok(State {
            t: 0.0,
            acc: rhs[..n].to_vec(),
            a: rhs[..n].to_vec(),
            lambda: rhs[n..].to_vec(),
            q,
            v,
        })
    }

    /// One step of size h from `s` to `t = s.t + h` (given exactly) into `next`, whose vectors
    /// are overwritten (it holds the new state when the step is accepted); false when Newton fails.
    fn step(&mut self, s: &State, next: &mut State, h: f64, t: f64) -> bool {
        let sys = self.system;
        let (n, m) = (sys.ndof, sys.ncon);
        let g = self.method;
        let (bp, gp) = g.derivatives(h);
        next.t = t;
        next.acc.copy_from_slice(&s.acc);
        next.lambda.copy_from_slice(&s.lambda);
        for i in 0..n {
            let a_new = (s.acc[i] - g.alpha_m * s.a[i]) / (1.0 - g.alpha_m);
            next.q[i] = s.q[i] + h * s.v[i] + h * h * ((0.5 - g.beta) * s.a[i] + g.beta * a_new);
            next.v[i] = s.v[i] + h * ((1.0 - g.gamma) * s.a[i] + g.gamma * a_new);
        }
        let coefficients = MatrixCoefficients {
            mass: 1.0,
            damping: gp / bp,
            stiffness: 1.0 / bp,
        };
        let modified = self.opts.newton.modified;
        let constraint_tolerance = self.opts.newton.constraint_tolerance;
        let mut fresh = false;
        let mut previous_error = f64::INFINITY;
        let mut increment_converged = false;
        let mut refresh = self.factored_for.is_none_or(|hf| (hf - h).abs() > 1e-6 * h) || !modified;
        for iteration in 0..=self.opts.newton.max_iterations {
            if increment_converged {
                // the increments are small enough: accept once the constraints hold too
                sys.constraint_values(&next.q, t, &mut self.r[n..]);
                let residual = self.r[n..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
                self.failure = NewtonFailure::Constraints {
                    residual,
                    tolerance: constraint_tolerance,
                };
                if residual <= constraint_tolerance {
                    for i in 0..n {
                        next.a[i] = ((1.0 - g.alpha_f) * next.acc[i] + g.alpha_f * s.acc[i] - g.alpha_m * s.a[i])
                            / (1.0 - g.alpha_m);
                    }
                    return true;
                }
            }
            sys.residual(&next.q, &next.v, Some(&next.acc), &next.lambda, t, 1.0, &mut self.r);
            for x in self.r[..n].iter_mut() {
                *x /= bp;
            }
            self.last_residual = self.r.iter().map(|x| x * x).sum::<f64>().sqrt();
            if !self.last_residual.is_finite() {
                self.failure = NewtonFailure::NotFinite;
                return false;
            }
            self.stats.newton_iterations += 1;
            if refresh {
                if !self.factorize(&next.q, &next.v, &next.lambda, t, coefficients) {
                    self.factored_for = None;
                    self.failure = NewtonFailure::Singular;
                    return false;
                }
                self.factored_for = Some(h);
                fresh = true;
                refresh = !modified;
                previous_error = f64::INFINITY; // contraction is measured afresh with the new matrix
                self.last_rate = 0.5;
            }
            if self.lu.solve_in_place(&mut self.r).is_err() {
                self.failure = NewtonFailure::Singular;
                return false;
            }
            for i in 0..n {
                let d = self.r[i];
                next.q[i] -= d;
                next.v[i] -= gp * d;
                next.acc[i] -= bp * d;
            }
            for i in 0..m {
                next.lambda[i] -= bp * self.r[n + i];
            }
            // with a current matrix the multipliers converge with the coordinates; with a reused one
            // they are checked too
            let multiplier_error = if fresh {
                0.0
            } else {
                let magnitude = self
                    .multiplier_scale
                    .max(next.lambda.iter().fold(0.0f64, |m, x| m.max(x.abs())));
                self.opts.newton.multiplier_error_norm(&self.r[n..], magnitude, bp)
            };
            let error = self.opts.newton.error_norm(&self.r[..n], &next.q).max(multiplier_error);
            // contraction rate: observed, or on the first iteration the last one seen
            let rate = if previous_error.is_infinite() {
                self.last_rate
            } else {
                error / previous_error
            };
            // the estimated remaining error must be a tenth of the tolerance: with a reused matrix the
            // iterates approach from one side, so a per-step error adds up over many steps
            increment_converged = error <= 1e-3 || (rate < 1.0 && rate / (1.0 - rate) * error <= 0.1);
            if !previous_error.is_infinite() {
                self.last_rate = rate.clamp(0.01, 1.0);
            }
            if rate >= 1.0 && error > 1.0 && fresh && modified && !previous_error.is_infinite() {
                self.failure = NewtonFailure::Diverged { error, rate };
                return false; // diverging even with a current iteration matrix
            }
            self.failure = NewtonFailure::Increments { error, rate };
            // a reused matrix that converges slowly, or not within a few iterations, is rebuilt
            if !fresh && (rate > 0.5 || iteration >= 3) {
                refresh = true;
            }
            previous_error = error;
        }
        if increment_converged {
            // the last correction was small enough: what failed is the constraints
            sys.constraint_values(&next.q, t, &mut self.r[n..]);
            self.failure = NewtonFailure::Constraints {
                residual: self.r[n..].iter().fold(0.0f64, |m, x| m.max(x.abs())),
                tolerance: constraint_tolerance,
            };
        }
        false
    }
}

/// Checks that `opts` can run on `system` before anything is computed: the options' ranges and
/// the memory the outputs will need.
pub fn check_run(system: &System, opts: &DynamicOptions) -> Result<()> {
    opts.validate()?;
    let outputs = (opts.t_end / opts.output_interval.unwrap_or(opts.dt)).ceil() + 2.0;
    let state = if opts.record_state {
        3 * system.ndof + system.ncon
    } else {
        0
    };
    let per_row = 8 + state + system.sensor_width() + 3 * system.constraints.len();
    crate::memory::check_outputs(outputs, per_row)
}

/// Integrates from the initial state to `opts.t_end`.
///
/// `observer(t, results)` is called after every step with the outputs so far and stops the run (as [`Error::Interrupted`]) when it
/// returns false. The results up to the last converged output are returned in every case, with
/// the error that ended the run early, if any.
pub fn simulate(
    system: &System,
    opts: &DynamicOptions,
    observer: &mut dyn FnMut(f64, &Results) -> bool,
) -> (Results, Result<()>) {
    let mut recorder = Recorder::new(system, opts.record_state);
    if let Err(e) = check_run(system, opts) {
        return (recorder.results, Err(e));
    }
    let mut integrator = Integrator {
        system,
        opts,
        method: GeneralizedAlpha::new(opts.rho_inf),
        lu: SparseLu::new(&system.pattern),
        values: vec![0.0; system.pattern.nnz()],
        r: vec![0.0; system.dim()],
        factored_for: None,
        stats: SolverStats {
            smallest_step: opts.dt,
            ..SolverStats::default()
        },
        last_residual: 0.0,
        last_rate: 0.5,
        multiplier_scale: 0.0,
        failure: NewtonFailure::None,
    };
    let mut state = match integrator.initial_state() {
        Ok(s) => s,
        Err(e) => return (recorder.results, Err(e)),
    };
    let largest = |l: &[f64]| l.iter().fold(0.0f64, |m, x| m.max(x.abs()));
    integrator.multiplier_scale = largest(&state.lambda);
    let work_terms = system.has_work_terms();
    // workspaces of the step loop, allocated once: the next state and the loads' Q_e
    let mut next = state.clone();
    let mut load_forces = vec![0.0; system.ndof];
    // (work of loads and drivers, dissipated energy) since t = 0, trapezoidal rule per step
    let mut work = (0.0, 0.0);
    let mut power = if work_terms {
        system.powers_with(&state.q, &state.v, &state.lambda, 0.0, &mut load_forces)
    } else {
        (0.0, 0.0)
    };
    state.record(&mut recorder, work);
    let mut watch = QualityWatch::new(&recorder.results.energies[0]);

    let output_interval = opts.output_interval.unwrap_or(opts.dt);
    let min_step = opts.min_step.unwrap_or(opts.dt / 1024.0);
    let time_tol = 1e-9 * opts.dt;
    let mut next_output = 1usize;
    let mut h_nominal = opts.dt;
    let mut easy_steps = 0usize;
    let outcome = loop {
        if state.t >= opts.t_end - time_tol {
            break Ok(());
        }
        let output_time = (next_output as f64 * output_interval).min(opts.t_end);
        // the nominal step, or exactly to the next output time when that is closer (within a
        // relative 1e-6, so no sliver of a step is ever left)
        let to_output = output_time - state.t;
        let (h, t_next) = if to_output <= h_nominal * (1.0 + 1e-6) {
            (to_output, output_time)
        } else {
            (h_nominal, state.t + h_nominal)
        };
        if integrator.step(&state, &mut next, h, t_next) {
            integrator.stats.steps += 1;
            integrator.stats.smallest_step = integrator.stats.smallest_step.min(h);
            if work_terms {
                let p = system.powers_with(&next.q, &next.v, &next.lambda, next.t, &mut load_forces);
                work.0 += 0.5 * h * (power.0 + p.0);
                work.1 += 0.5 * h * (power.1 + p.1);
                power = p;
            }
            integrator.multiplier_scale = integrator.multiplier_scale.max(largest(&next.lambda));
            // the accepted state becomes the current one; the old one is the next step's workspace
            std::mem::swap(&mut state, &mut next);
            if state.t == output_time {
                state.record(&mut recorder, work);
                next_output += 1;
                let r = &recorder.results;
                let (e, phi) = (r.energies[r.len() - 1], r.constraint_violation[r.len() - 1]);
                if let Err(message) = watch.observe(state.t, &e, phi) {
                    break Err(Error::Solver {
                        time: state.t,
                        step: h,
                        residual: f64::NAN,
                        message,
                    });
                }
            }
            easy_steps += 1;
            if h_nominal < opts.dt && easy_steps >= 4 {
                h_nominal = (2.0 * h_nominal).min(opts.dt);
                easy_steps = 0;
            }
            if !observer(state.t, &recorder.results) {
                break Err(Error::Interrupted { time: state.t });
            }
        } else {
            integrator.stats.rejected_steps += 1;
            integrator.factored_for = None;
            easy_steps = 0;
            h_nominal = 0.5 * h;
            if h_nominal < min_step {
                break Err(Error::Solver {
                    time: state.t,
                    step: h,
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
        state.record(&mut recorder, work);
    }
    let mut stats = integrator.stats;
    stats.energy_error = watch.energy_error();
    stats.largest_constraint_violation = watch.largest_violation();
    if outcome.is_ok() {
        recorder.results.warnings = watch.warnings(opts, &stats);
    }
    recorder.results.stats = stats;
    (recorder.results, outcome)
}
