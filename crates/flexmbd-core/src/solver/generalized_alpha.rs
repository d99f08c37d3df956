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

use super::corotation::Corotation;
use super::newton_failure::NewtonFailure;
use super::options::DynamicOptions;
use super::recorder::Recorder;
use super::results::SolverStats;
use super::simulate::Start;
use super::start_up::StartUpCorrection;
use crate::error::{Error, Result};
use crate::linalg::Lu;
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
/// multipliers, and the step size the algorithmic accelerations belong to.
#[derive(Clone, Debug)]
pub(super) struct State {
    pub(super) t: f64,
    pub(super) step: f64,
    pub(super) q: Vec<f64>,
    pub(super) v: Vec<f64>,
    pub(super) acc: Vec<f64>,
    pub(super) a: Vec<f64>,
    pub(super) lambda: Vec<f64>,
}

impl State {
    /// Appends this state to the outputs; `work` and `stats` as in [`Recorder::record`].
    pub(super) fn record(&self, recorder: &mut Recorder, work: (f64, f64), stats: &SolverStats) {
        recorder.record(
            self.t,
            &self.q,
            &self.v,
            &self.acc,
            &self.lambda,
            work,
            stats,
            self.step,
        );
    }

    /// Refers the algorithmic accelerations to a step of size h: a − q̈ ≈ (α_m − α_f) h q⃛
    /// (a_n approximates q̈ at t_n + (α_m − α_f) h; Arnold & Brüls 2007, §3), so
    /// a ← q̈ + (h / h_old)(a − q̈), which keeps second order when the step size changes.
    pub(super) fn rescale_to(&mut self, h: f64) {
        if h != self.step {
            let ratio = h / self.step;
            for (a, acc) in self.a.iter_mut().zip(&self.acc) {
                *a = acc + ratio * (*a - acc);
            }
            self.step = h;
        }
    }
}

/// The cost of forming and factorizing the iteration matrix, in Newton iterations (a residual and
/// a solve each): 4.4 measured on the seed model at 8 and at 512 elements with the band LU (the
/// rules are insensitive to it: 3 to 8 change the seed model's cost by less than the noise).
const REFRESH_COST: f64 = 4.0;

/// The longest run of steps that form their matrix at the predictor before carrying one is tried
/// again.
const LONGEST_RUN: usize = 64;

/// A kept matrix whose first correction contracted by this or more is given a third correction
/// when the second rebounds (grows by less than [`LARGEST_REBOUND`]) before it is replaced: on
/// 16384 elements its first correction leaves an error that it maps partly into a mode near the
/// clamp, the second takes that back out (the same size, of opposite sign) and the third contracts
/// by 0.01 to 0.03, where a new matrix formed at that iterate left 0.04 to 0.09 of the tolerance.
const REBOUND_AFTER: f64 = 0.05;

/// Largest growth of a kept matrix's second correction that counts as a rebound (0.84 to 1.04
/// on 16384 elements); a larger one replaces the matrix at once.
const LARGEST_REBOUND: f64 = 2.0;

/// Whether a reused matrix is replaced after the correction of `iteration` (0 the first) that
/// contracted by `rate`, the one before by `previous_rate`: when it contracts by less than half, at
/// the fourth iteration, or when the iterations it still needs cost more than a new matrix
/// (`costly`); a second correction of a matrix `kept` from an earlier step that rebounds after a
/// first that contracted well is given a third ([`REBOUND_AFTER`]).
fn replaced(iteration: usize, rate: f64, previous_rate: f64, costly: bool, kept: bool) -> bool {
    let rebound = kept && iteration == 2 && previous_rate <= REBOUND_AFTER && rate < LARGEST_REBOUND;
    !rebound && (rate > 0.5 || iteration >= 3 || costly)
}

/// The corrections k a linearly converging iteration at contraction rate θ still needs from an
/// error e (units of the tolerance) until θ/(1 − θ)·θᵏ e ≤ b, the convergence test's bound.
fn remaining_iterations(rate: f64, error: f64, bound: f64) -> f64 {
    if rate >= 1.0 {
        return f64::INFINITY;
    }
    ((bound * (1.0 - rate) / (rate * error)).ln() / rate.ln()).max(0.0)
}

/// What the kept iteration matrix has cost since it was formed: the steps it served and the Newton
/// iterations they took, with [`REFRESH_COST`] for forming it.
#[derive(Clone, Copy, Debug)]
struct MatrixUse {
    steps: usize,
    cost: f64,
}

impl MatrixUse {
    /// Adds a step of `iterations` with the kept matrix; true when that step cost more than the
    /// average step since the matrix was formed. A matrix whose steps grow dearer is best replaced
    /// at that point: the average cost per step over a matrix's life, (F + Σ c_k)/L, is smallest
    /// for the L where the marginal step c_L first exceeds it (the age-replacement rule).
    fn served(&mut self, iterations: usize) -> bool {
        self.steps += 1;
        self.cost += iterations as f64;
        iterations as f64 * self.steps as f64 > self.cost
    }
}

/// The Newton solver of one step and its workspaces.
pub(super) struct Integrator<'a> {
    system: &'a System,
    opts: &'a DynamicOptions,
    pub(super) method: GeneralizedAlpha,
    pub(super) lu: Lu,
    values: Vec<f64>,
    /// The factorized matrix's entries outside the pattern (beams in contact with each other).
    coupling: Vec<(usize, usize, f64)>,
    /// The factorized matrix without its contact tangents (empty without contacts): a change of
    /// the touching set updates only those.
    base_values: Vec<f64>,
    r: Vec<f64>,
    /// Step size the current factorization was built for (None: no valid factorization).
    pub(super) factored_for: Option<f64>,
    /// The contacts touching where the factorized matrix was formed (see [`System::touching_contacts`]).
    formed_contacts: Option<u64>,
    /// The last step needed more than two iterations with contacts, and a factorization costs
    /// about an iteration: the next step starts with its contact tangents updated. (On the contact
    /// benchmark's band this takes 2.33 iterations per step to 2.04 for 0.08 updates; where bodies
    /// in the border make each update cost several iterations, it is not done.)
    contacts_stale: bool,
    pub(super) stats: SolverStats,
    pub(super) last_residual: f64,
    /// Newton contraction rate observed last, used to judge a first iteration.
    last_rate: f64,
    /// κ = ‖Δ₁‖/‖Δ₀‖² (errors in units of the tolerance) of the last step whose matrix was formed at
    /// its predictor: Newton's contraction θ₀ = ‖Δ₁‖/‖Δ₀‖ ≤ (ω/2)‖Δ₀‖ grows with the first
    /// correction (Deuflhard 2004, *Newton Methods for Nonlinear Problems*, §2.1), so a first
    /// correction ‖Δ₀‖ of a new step with a new matrix contracts by about κ‖Δ₀‖.
    /// It holds for the step size it was observed at until a step fails; it is not used with beam
    /// contacts, whose piecewise forces change the contraction from one step to the next (with
    /// under-resolved impacts the linear solvers' round-off then chose different steps).
    newton_kappa: Option<(f64, f64)>,
    /// The kept matrix's use since it was formed.
    matrix_use: MatrixUse,
    /// The last step cost more than the kept matrix's average: the next step forms a new one.
    refresh_due: bool,
    /// Steps still to form their matrix at the predictor, and the length of the next such run: a
    /// matrix carried into a step that had to be replaced within it (large steps, fast motion)
    /// starts a run, twice as long as the last one while carrying keeps failing, up to
    /// [`LONGEST_RUN`]; a carried matrix that serves its step in fewer residuals than
    /// [`REFRESH_COST`], or one that had served a step before, ends the doubling.
    predictor_run: usize,
    next_run: usize,
    /// Largest |λ| of the accepted states, the scale of the multipliers' tolerance.
    pub(super) multiplier_scale: f64,
    /// The kept matrix turned with the parts ([`Corotation`]).
    corotation: Corotation,
    /// Why the last rejected step failed.
    pub(super) failure: NewtonFailure,
    /// How far the start-up moved the initial velocities.
    pub(super) start_up: StartUpCorrection,
}

impl<'a> Integrator<'a> {
    /// The solver of `system` with `opts`, its workspaces allocated.
    pub(super) fn new(system: &'a System, opts: &'a DynamicOptions) -> Self {
        Integrator {
            system,
            opts,
            method: GeneralizedAlpha::new(opts.rho_inf),
            lu: Lu::new(
                &system.pattern,
                system.band_layout.as_ref(),
                opts.linear_solver,
                !opts.newton.modified,
            ),
            values: vec![0.0; system.pattern.nnz()],
            coupling: Vec::new(),
            base_values: if !system.has_contacts() {
                Vec::new()
            } else {
                vec![0.0; system.pattern.nnz()]
            },
            r: vec![0.0; system.dim()],
            factored_for: None,
            formed_contacts: None,
            contacts_stale: false,
            stats: SolverStats {
                smallest_step: opts.dt,
                ..SolverStats::default()
            },
            last_residual: 0.0,
            last_rate: 0.5,
            newton_kappa: None,
            matrix_use: MatrixUse { steps: 0, cost: 0.0 },
            refresh_due: false,
            predictor_run: 0,
            next_run: 1,
            multiplier_scale: 0.0,
            failure: NewtonFailure::None,
            corotation: if opts.newton.modified {
                Corotation::new(system)
            } else {
                Corotation::default()
            },
            start_up: StartUpCorrection::default(),
        }
    }

    /// Forms the iteration matrix at (q, q̇, λ, t) and factorizes it (false: singular, the
    /// factorization and the failure recorded as such); with contacts, keeps it without their
    /// tangents for [`Self::update_contacts`].
    fn factorize(&mut self, q: &[f64], v: &[f64], lambda: &[f64], t: f64, c: MatrixCoefficients) -> bool {
        self.stats.jacobian_evaluations += 1;
        self.corotation.formed(q);
        if self.base_values.is_empty() {
            self.system
                .iteration_matrix(q, v, lambda, t, 1.0, c, &mut self.values, &mut self.coupling);
            return self.factorize_values();
        }
        self.system
            .iteration_matrix_without_contacts(q, v, lambda, t, 1.0, c, &mut self.base_values);
        self.update_contacts(q, v, c)
    }

    /// The kept matrix without contact tangents plus the contacts' tangents at (q, q̇), factorized
    /// as [`Self::factorize`] does.
    fn update_contacts(&mut self, q: &[f64], v: &[f64], c: MatrixCoefficients) -> bool {
        self.values.copy_from_slice(&self.base_values);
        self.system
            .add_contact_tangents(q, v, c.stiffness, c.damping, &mut self.values, &mut self.coupling);
        self.factorize_values()
    }

    fn factorize_values(&mut self) -> bool {
        let factorized = self.lu.factorize_coupled(&self.values, &self.coupling).is_ok();
        if !factorized {
            self.factored_for = None;
            self.failure = NewtonFailure::Singular;
        }
        factorized
    }

    /// Consistent initial state from the model's initial coordinates and velocities at t = 0, or
    /// from `start` at its time: positions and velocities projected onto the constraints
    /// (smallest M-norm correction), then [M Φ_qᵀ; Φ_q 0][q̈; λ] = [Q_e − f; −(Φ_q q̇)_q q̇ − Φ_tt].
    pub(super) fn initial_state(&mut self, start: Option<&Start>) -> Result<State> {
        let s = self.system;
        let (n, m) = (s.ndof, s.ncon);
        let t0 = start.map_or(0.0, |start| start.time);
        let mut q = start.map_or_else(|| s.q0.clone(), |start| start.coordinates.to_vec());
        let mut v = match start {
            Some(start) => start.velocities.map_or_else(|| s.v0.clone(), <[f64]>::to_vec),
            None => s.v0.clone(),
        };
        let lambda0 = vec![0.0; m];
        let mass_only = MatrixCoefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 0.0,
        };
        // redundant constraints are named; otherwise the matrix's possible causes
        let dt = self.opts.dt;
        let fail = |what: &str, q: &[f64]| {
            s.redundancy_error(q, t0).unwrap_or_else(|| Error::Solver {
                time: t0,
                step: Some(dt),
                residual: f64::NAN,
                message: format!(
                    "{what}: the matrix [M Φ_qᵀ; Φ_q 0] is singular (a body without mass, or a body without inertia that is free to turn; the constraints are independent)"
                ),
            })
        };
        let mut rhs = vec![0.0; n + m];
        let mut phi = vec![0.0; m];
        for _ in 0..10 {
            s.constraint_values(&q, t0, &mut phi);
            if phi.iter().all(|x| x.abs() <= 1e-13) {
                break;
            }
            if !self.factorize(&q, &v, &lambda0, t0, mass_only) {
                return Err(fail("initial position projection", &q));
            }
            rhs.fill(0.0);
            for i in 0..m {
                rhs[n + i] = -phi[i];
            }
            self.lu
                .solve_in_place(&mut rhs)
                .map_err(|_| fail("initial position projection", &q))?;
            for i in 0..n {
                q[i] += rhs[i];
            }
        }
        if !self.factorize(&q, &v, &lambda0, t0, mass_only) {
            return Err(fail("consistent initial conditions", &q));
        }
        let (mut phi_t, mut phi_tt) = (vec![0.0; m], vec![0.0; m]);
        s.constraint_time_derivatives(&q, &v, t0, &mut phi_t, &mut phi_tt);
        let mut jv = vec![0.0; m];
        s.constraint_jacobian_mul(&q, t0, &v, &mut jv);
        rhs.fill(0.0);
        for i in 0..m {
            rhs[n + i] = -(jv[i] + phi_t[i]);
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|_| fail("initial velocity projection", &q))?;
        for i in 0..n {
            v[i] += rhs[i];
        }
        self.start_up = StartUpCorrection::new(&rhs[..n], &v);
        // Φ_tt + 2Φ_tq q̇ at the projected velocities
        s.constraint_time_derivatives(&q, &v, t0, &mut phi_t, &mut phi_tt);
        let mut conv = vec![0.0; m];
        s.constraint_convective_term(&q, &v, t0, &mut conv);
        s.residual(&q, &v, None, &lambda0, t0, 1.0, &mut rhs);
        for x in rhs[..n].iter_mut() {
            *x = -*x;
        }
        for i in 0..m {
            rhs[n + i] = -(conv[i] + phi_tt[i]);
        }
        self.lu
            .solve_in_place(&mut rhs)
            .map_err(|_| fail("consistent initial accelerations", &q))?;
        self.factored_for = None;
        Ok(State {
            t: t0,
            step: self.opts.dt,
            acc: rhs[..n].to_vec(),
            a: rhs[..n].to_vec(),
            lambda: rhs[n..].to_vec(),
            q,
            v,
        })
    }

    /// One step of size h from `s` to `t = s.t + h` (given exactly) into `next`, whose vectors
    /// are overwritten (it holds the new state when the step is accepted); false when Newton fails.
    pub(super) fn step(&mut self, s: &State, next: &mut State, h: f64, t: f64) -> bool {
        let sys = self.system;
        let n = sys.ndof;
        let g = self.method;
        let (bp, gp) = g.derivatives(h);
        next.t = t;
        next.step = h;
        next.acc.copy_from_slice(&s.acc);
        next.lambda.copy_from_slice(&s.lambda);
        let (q, v) = (next.q.iter_mut().zip(&s.q), next.v.iter_mut().zip(&s.v));
        for (((q, v), a), acc) in q.zip(v).zip(&s.a).zip(&s.acc) {
            let a_new = (acc - g.alpha_m * a) / (1.0 - g.alpha_m);
            *q.0 = q.1 + h * v.1 + h * h * ((0.5 - g.beta) * a + g.beta * a_new);
            *v.0 = v.1 + h * ((1.0 - g.gamma) * a + g.gamma * a_new);
        }
        let coefficients = MatrixCoefficients {
            mass: 1.0,
            damping: gp / bp,
            stiffness: 1.0 / bp,
        };
        let modified = self.opts.newton.modified;
        // the iteration whose iterate the matrix (or its contact tangents) was formed at, and the one
        // the whole matrix was
        let mut formed_at = None;
        let mut refreshed_at = None;
        let mut previous_error = f64::INFINITY;
        let mut previous_rate = f64::INFINITY;
        let mut first_q_error = f64::INFINITY;
        // the correction at the iterate the matrix (or its contact tangents) was formed at
        let mut formed_error = f64::INFINITY;
        let mut increment_converged = false;
        let mut refresh = self.factored_for.is_none_or(|hf| (hf - h).abs() > 1e-6 * h) || !modified || self.refresh_due;
        let carried = !refresh;
        if self.factored_for.is_none() {
            self.newton_kappa = None; // the last step failed
        }
        for iteration in 0..=self.opts.newton.max_iterations {
            if increment_converged && self.accept(s, next, t) {
                self.finished(iteration, refreshed_at, carried);
                return true;
            }
            let touching = sys.residual(&next.q, &next.v, Some(&next.acc), &next.lambda, t, 1.0, &mut self.r);
            // the equations of motion scaled by 1/β′, and the residual's norm in the same pass
            let (rq, rc) = self.r.split_at_mut(n);
            let mut squares = 0.0;
            for x in rq {
                *x /= bp;
                squares += *x * *x;
            }
            for x in rc.iter() {
                squares += x * x;
            }
            self.last_residual = f64::sqrt(squares);
            if !self.last_residual.is_finite() {
                self.failure = NewtonFailure::NotFinite;
                return false;
            }
            self.stats.newton_iterations += 1;
            // a contact that closed or opened since the matrix was formed, or contact tangents that
            // cost the last step a third iteration: the tangents at this iterate, the rest kept (a
            // whole new matrix when one is due anyway)
            let stale = iteration == 0 && self.contacts_stale;
            if !refresh && (touching != self.formed_contacts || stale) {
                self.stats.contact_updates += 1;
                if !self.update_contacts(&next.q, &next.v, coefficients) {
                    return false;
                }
                formed_at = Some(iteration);
                self.formed_contacts = touching;
                previous_error = f64::INFINITY;
                self.last_rate = 0.5;
            }
            if refresh {
                if !self.factorize(&next.q, &next.v, &next.lambda, t, coefficients) {
                    return false;
                }
                self.factored_for = Some(h);
                formed_at = Some(iteration);
                refreshed_at = Some(iteration);
                self.formed_contacts = touching;
                refresh = !modified;
                // modified Newton measures its contraction afresh with the new matrix; in full Newton
                // a matrix at each iterate is the method, and the corrections' ratio its contraction
                if modified {
                    previous_error = f64::INFINITY;
                    self.last_rate = 0.5;
                }
            }
            let (corotation, lu) = (&mut self.corotation, &mut self.lu);
            if corotation
                .solve(&next.q, &mut self.r, |r| lu.solve_in_place(r))
                .is_err()
            {
                self.failure = NewtonFailure::Singular;
                return false;
            }
            let newton = &self.opts.newton;
            let (dq, dl) = self.r.split_at(n);
            let mut q_error = 0.0;
            for (((q, v), a), &d) in next.q.iter_mut().zip(&mut next.v).zip(&mut next.acc).zip(dq) {
                *q -= d;
                *v -= gp * d;
                *a -= bp * d;
                q_error = f64::max(q_error, newton.coordinate_error(d, *q));
            }
            for (l, &d) in next.lambda.iter_mut().zip(dl) {
                *l -= bp * d;
            }
            // on the first correction of a matrix formed at the predictor, Newton's contraction κ‖Δ₀‖
            // from the last such step
            let kappa_rate = match (iteration, refreshed_at, self.newton_kappa) {
                (0, Some(0), Some((kappa, hk))) if (hk - h).abs() <= 1e-6 * h => Some(kappa * q_error),
                _ => None,
            };
            // with a matrix formed in this step the multipliers converge with the coordinates; with a
            // reused one they are checked too, and after a single correction (the matrix's constraint
            // Hessians hold the predictor's multipliers)
            let multiplier_error = if refreshed_at.is_some() && kappa_rate.is_none() {
                0.0
            } else {
                let magnitude = self
                    .multiplier_scale
                    .max(next.lambda.iter().fold(0.0f64, |m, x| m.max(x.abs())));
                self.opts.newton.multiplier_error_norm(&self.r[n..], magnitude, bp)
            };
            let error = q_error.max(multiplier_error);
            // contraction rate: observed, κ‖Δ₀‖, or the last one seen
            let rate = match kappa_rate {
                _ if !previous_error.is_infinite() => error / previous_error,
                Some(rate) => rate,
                None => self.last_rate,
            };
            if iteration == 0 {
                first_q_error = q_error;
            }
            if iteration == 1 && refreshed_at == Some(0) && !sys.has_contacts() {
                self.newton_kappa = Some((q_error / (first_q_error * first_q_error), h));
            }
            // the estimated remaining error must be a tenth of the tolerance: with a reused matrix the
            // iterates approach from one side, so a per-step error adds up over many steps; a hundredth
            // with a matrix kept from an earlier step and turned with the parts, which serves several
            // times more steps in a row with leftovers of one sign (about 24 on the seed model at
            // dt = 1e-4 s, against 5 unturned)
            let bound = if refreshed_at.is_none() && self.corotation.turns() {
                0.01
            } else {
                0.1
            };
            if formed_at == Some(iteration) {
                formed_error = error;
            }
            // corrections within the tolerance that a matrix formed in this step, at an iterate
            // whose correction was within it too, did not contract by half: from there Newton
            // converges quadratically (κ ≈ 5e-9 per tolerance on the seed model), so they are the round-off of
            // the Newton system (a tenth of the tolerance at 1e-8 on 16384 elements, where
            // iterating on failed the step and halved it)
            let round_off = refreshed_at.is_some()
                && refreshed_at == formed_at
                && !previous_error.is_infinite()
                && formed_error <= 1.0
                && rate >= 0.5
                && error <= 1.0;
            increment_converged = error <= 1e-3 || (rate < 1.0 && rate / (1.0 - rate) * error <= bound) || round_off;
            // converged with a contact closed or opened since the matrix was formed: iterate on (with a
            // new one, as the next residual sees), unless the correction is negligible (a damped contact
            // touching at the step's end has no solution in between: the iterates then flip between
            // touching and not, a hair apart)
            if increment_converged && error > 1e-3 && sys.touching_contacts(&next.q, &next.v) != self.formed_contacts {
                increment_converged = false;
            }
            if !previous_error.is_infinite() {
                self.last_rate = rate.clamp(0.01, 1.0);
            }
            if rate >= 1.0 && error > 1.0 && refreshed_at.is_some() && modified && !previous_error.is_infinite() {
                // diverging with a matrix of this step: fail fast, unless contacts, whose piecewise force
                // may first overshoot, want the matrix of this iterate; diverging from a matrix formed at
                // the previous iterate fails too (iterating on would carry the iterates off to where the
                // residual is NaN)
                if !sys.has_contacts() || formed_at == Some(iteration - 1) {
                    self.failure = NewtonFailure::Diverged { error, rate };
                    return false;
                }
                refresh = true;
            }
            self.failure = NewtonFailure::Increments { error, rate };
            // a reused matrix that converges slowly, or not within a few iterations, is rebuilt; with
            // contacts, whose forces change fast within a step, one formed earlier in the step too
            let reused = match formed_at {
                None => true,
                Some(k) => k < iteration && sys.has_contacts(),
            };
            // also when the iterations it still needs at its rate cost more than a new matrix (one formed
            // in this step that converges slowly is kept: the step fails and is halved)
            let costly = !previous_error.is_infinite() && remaining_iterations(rate, error, bound) > REFRESH_COST;
            let kept = formed_at.is_none();
            if reused && replaced(iteration, rate, previous_rate, costly && !increment_converged, kept) {
                refresh = true;
            }
            // the rate measured with the same matrix, for the next correction
            previous_rate = if previous_error.is_infinite() {
                f64::INFINITY
            } else {
                rate
            };
            previous_error = error;
        }
        // the last correction was small enough: accept if the constraints hold
        let accepted = increment_converged && self.accept(s, next, t);
        if accepted {
            self.finished(self.opts.newton.max_iterations + 1, refreshed_at, carried);
        }
        accepted
    }

    /// Books a converged step of `iterations` residuals whose whole matrix was formed at iteration
    /// `refreshed_at` (None: kept from an earlier step), `carried` into it or formed at its
    /// predictor, and decides whether the next step forms a new one: during a run of
    /// [`Self::predictor_run`], or when the kept matrix's step cost more than its average
    /// ([`MatrixUse::served`]). With contacts whose tangents cost this step a third iteration, the
    /// next step starts with them updated.
    fn finished(&mut self, iterations: usize, refreshed_at: Option<usize>, carried: bool) {
        self.contacts_stale = iterations > 2 && !self.base_values.is_empty() && self.lu.refactorization_is_cheap();
        if !self.opts.newton.modified {
            return;
        }
        if carried {
            // a carried matrix that took as many residuals as forming one costs has not served its
            // step: carrying, which sometimes fails at a cost of more, is not worth trying again soon;
            // one that had served a step before has aged instead, and is renewed as the kept matrix
            // is (at 16384 elements a kept matrix stalls every ten steps or so, and each stall cost a
            // second matrix at the next predictor)
            let aged = self.matrix_use.steps >= 2;
            if !aged && (refreshed_at.is_some() || iterations as f64 >= REFRESH_COST) {
                self.predictor_run = self.next_run;
                self.next_run = (2 * self.next_run).min(LONGEST_RUN);
            } else {
                self.next_run = 1;
            }
        } else {
            self.predictor_run = self.predictor_run.saturating_sub(1);
        }
        let renewal = match refreshed_at {
            Some(k) => {
                self.matrix_use = MatrixUse {
                    steps: 1,
                    cost: REFRESH_COST + (iterations - k) as f64,
                };
                false
            }
            None => self.matrix_use.served(iterations),
        };
        self.refresh_due = renewal || self.predictor_run > 0;
    }

    /// Accepts the converged iterate `next` of the step from `s` if the constraints hold at t (its
    /// algorithmic accelerations follow), else records the constraint failure.
    fn accept(&mut self, s: &State, next: &mut State, t: f64) -> bool {
        let (n, g) = (self.system.ndof, self.method);
        let tolerance = self.opts.newton.constraint_tolerance;
        self.system.constraint_values(&next.q, t, &mut self.r[n..]);
        let residual = self.r[n..].iter().fold(0.0f64, |m, x| m.max(x.abs()));
        self.failure = NewtonFailure::Constraints { residual, tolerance };
        if residual > tolerance {
            return false;
        }
        for (((a, acc), acc_before), a_before) in next.a.iter_mut().zip(&next.acc).zip(&s.acc).zip(&s.a) {
            *a = ((1.0 - g.alpha_f) * acc + g.alpha_f * acc_before - g.alpha_m * a_before) / (1.0 - g.alpha_m);
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::replaced;

    #[test]
    fn a_kept_matrix_whose_second_correction_rebounds_after_a_contraction_is_given_a_third() {
        // 16384 elements from 0.35 s: the first correction contracts by 3e-3, the second rebounds (1.02)
        assert!(!replaced(2, 1.02, 3e-3, true, true));
        // and is replaced if the third does not converge
        assert!(replaced(3, 0.3, 1.02, false, true));
    }

    #[test]
    fn a_kept_matrix_that_stalls_or_diverges_is_replaced() {
        // no contraction before the second correction to speak of
        assert!(replaced(2, 1.02, 0.2, true, true));
        // a second correction that grows: diverging, not a rebound
        assert!(replaced(2, 3.0, 3e-3, true, true));
        // a matrix formed earlier in the step (contacts) gets no third correction
        assert!(replaced(2, 1.02, 3e-3, true, false));
        // a slow first correction
        assert!(replaced(1, 0.6, f64::INFINITY, false, true));
        assert!(!replaced(1, 0.3, f64::INFINITY, false, true));
    }
}
