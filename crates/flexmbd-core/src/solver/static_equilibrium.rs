//! Static equilibrium f(q) − s Q_e(q) + Φ_qᵀλ = 0, Φ(q) = 0 by Newton's method with the
//! analytic tangent, applying the loads in increments of the load factor s ∈ (0, 1] that are
//! halved when an increment fails and doubled again after easy ones.
//!
//! Without mass a Newton step can be long: a slack rope's first step is its bending deflection,
//! metres where it hangs by centimetres. Across a contact such a step would pass the beam through
//! the obstacle into an equilibrium beyond it, which the penalty cannot tell from a true one. So
//! an increment is cut as soon as one of its steps would take a beam deeper into an obstacle than
//! its section's half depth beyond where it was ([`System::contact_step_length`]); the shorter
//! increment's steps are shorter in proportion, and the contact meets the beam on its way.

use super::options::StaticOptions;
use super::quality::penetration_warnings;
use crate::error::{Error, Result};
use crate::linalg::Lu;
use crate::system::{MatrixCoefficients, System};

/// A static equilibrium: coordinates, multipliers and solver statistics.
#[derive(Clone, Debug)]
pub struct StaticSolution {
    /// Coordinates q of the equilibrium.
    pub coordinates: Vec<f64>,
    /// Lagrange multipliers λ.
    pub multipliers: Vec<f64>,
    /// Converged load increments.
    pub load_increments: usize,
    /// Newton iterations of the converged increments.
    pub newton_iterations: usize,
    /// What the equilibrium's checks found (contacts sunk too deep, see
    /// [`super::quality::penetration_warnings`]).
    pub warnings: Vec<String>,
}

/// Why an increment failed.
enum Failure {
    /// Newton's method did not converge: the last residual norm.
    Newton(f64),
    /// The iteration matrix was singular.
    Singular(f64),
    /// A step would have taken the beam of this contact into its obstacle.
    Contact(usize),
}

/// Newton iterations at a fixed load factor; Ok(iterations) or why not.
fn newton(
    system: &System,
    lu: &mut Lu,
    q: &mut [f64],
    lambda: &mut [f64],
    s: f64,
    opts: &StaticOptions,
) -> std::result::Result<usize, Failure> {
    let (n, dim) = (system.ndof, system.dim());
    let zeros = vec![0.0; n];
    let (mut values, mut coupling) = (vec![0.0; system.pattern.nnz()], Vec::new());
    let mut r = vec![0.0; dim];
    let coefficients = MatrixCoefficients {
        mass: 0.0,
        damping: 0.0,
        stiffness: 1.0,
    };
    let mut residual_norm = f64::INFINITY;
    for it in 1..=opts.newton.max_iterations {
        system.residual(q, &zeros, None, lambda, opts.time, s, &mut r);
        residual_norm = r.iter().map(|x| x * x).sum::<f64>().sqrt();
        system.iteration_matrix(
            q,
            &zeros,
            lambda,
            opts.time,
            s,
            coefficients,
            &mut values,
            &mut coupling,
        );
        if lu.factorize_coupled(&values, &coupling).is_err() || lu.solve_in_place(&mut r).is_err() {
            return Err(Failure::Singular(residual_norm));
        }
        if system.has_contacts() {
            let next: Vec<f64> = q.iter().zip(&r).map(|(q, dq)| q - dq).collect();
            if let (alpha, Some(contact)) = system.contact_step_length(q, &next) {
                if alpha < 1.0 {
                    return Err(Failure::Contact(contact));
                }
            }
        }
        for i in 0..n {
            q[i] -= r[i];
        }
        for i in 0..system.ncon {
            lambda[i] -= r[n + i];
        }
        if opts.newton.error_norm(&r[..n], q) <= 1.0 {
            return Ok(it);
        }
    }
    Err(Failure::Newton(residual_norm))
}

/// Solves for static equilibrium starting from the initial configuration, the loads (gravity,
/// forces) and the forming of beams installed in a shape other than their stress-free one
/// applied together in increments of the load factor s ∈ (0, 1].
pub fn solve_static(system: &System, opts: &StaticOptions) -> Result<StaticSolution> {
    opts.validate()?;
    // no band layout: without mass the band part of the matrix is singular where only constraints hold a beam
    let mut lu = Lu::new(&system.pattern, None, opts.linear_solver, true);
    let mut q = system.q0.clone();
    let mut lambda = vec![0.0; system.ncon];
    let (mut s, mut ds) = (0.0, 1.0 / opts.load_steps as f64);
    let (mut increments, mut iterations) = (0, 0);
    // a beam installed in a shape other than its stress-free one is formed along with the loads:
    // stress-free in its start shape at s = 0, the part as installed at s = 1
    let forming = system.is_formed();
    while s < 1.0 {
        let target = (s + ds).min(1.0);
        let (q_saved, l_saved) = (q.clone(), lambda.clone());
        let stage = forming.then(|| system.formed(target));
        match newton(
            stage.as_ref().unwrap_or(system),
            &mut lu,
            &mut q,
            &mut lambda,
            target,
            opts,
        ) {
            Ok(it) => {
                s = target;
                increments += 1;
                iterations += it;
                if it <= 4 {
                    ds *= 2.0;
                }
            }
            Err(failure) => {
                if let (Failure::Singular(_), Some(redundant)) =
                    (&failure, system.redundancy_error(&q_saved, opts.time))
                {
                    return Err(redundant);
                }
                q = q_saved;
                lambda = l_saved;
                ds *= 0.5;
                if ds < opts.min_load_increment {
                    return Err(static_failure(system, opts, &failure, target, 2.0 * ds));
                }
            }
        }
    }
    Ok(StaticSolution {
        warnings: penetration_warnings(system, &q),
        coordinates: q,
        multipliers: lambda,
        load_increments: increments,
        newton_iterations: iterations,
    })
}

/// The error of an increment that failed at the smallest load increment `ds`.
fn static_failure(system: &System, opts: &StaticOptions, failure: &Failure, target: f64, ds: f64) -> Error {
    let (residual, message) = match failure {
        Failure::Newton(residual) | Failure::Singular(residual) => (
            *residual,
            format!(
                "static equilibrium not found: Newton did not converge within {} iterations at load factor {target:.4} (last residual norm {residual:.3e}) even with load increment {ds:.2e}; the structure may be unstable or unconstrained",
                opts.newton.max_iterations
            ),
        ),
        Failure::Contact(k) => (
            f64::NAN,
            format!(
                "static equilibrium not found: at load factor {target:.4}, even with load increment {ds:.2e}, a Newton step would take beam '{}' deeper into the obstacle of contact '{}' than its section's half depth; the contact may be too soft for the load (stiffness {:.3e} N/m²)",
                system.beams[system.contacts[*k].beam].name,
                system.contacts[*k].name,
                system.contacts[*k].stiffness
            ),
        ),
    };
    Error::Solver {
        time: opts.time,
        step: None,
        residual,
        message,
    }
}
