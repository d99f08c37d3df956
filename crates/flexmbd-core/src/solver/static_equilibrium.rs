//! Static equilibrium f(q) − s Q_e(q) + Φ_qᵀλ = 0, Φ(q) = 0 by Newton's method with the
//! analytic tangent, applying the loads in increments of the load factor s ∈ (0, 1] that are
//! halved when an increment fails and doubled again after easy ones.

use super::options::StaticOptions;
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
}

/// Newton iterations at a fixed load factor; Ok(iterations) or Err(residual norm).
fn newton(
    system: &System,
    lu: &mut Lu,
    q: &mut [f64],
    lambda: &mut [f64],
    s: f64,
    opts: &StaticOptions,
) -> std::result::Result<usize, f64> {
    let (n, dim) = (system.ndof, system.dim());
    let zeros = vec![0.0; n];
    let mut values = vec![0.0; system.pattern.nnz()];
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
        system.iteration_matrix(q, &zeros, lambda, opts.time, s, coefficients, &mut values);
        if lu.factorize(&values).is_err() {
            return Err(residual_norm);
        }
        if lu.solve_in_place(&mut r).is_err() {
            return Err(residual_norm);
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
    Err(residual_norm)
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
            Err(residual) => {
                q = q_saved;
                lambda = l_saved;
                ds *= 0.5;
                if ds < opts.min_load_increment {
                    return Err(Error::Solver {
                        time: opts.time,
                        step: None,
                        residual,
                        message: format!(
                            "static equilibrium not found: Newton did not converge within {} iterations at load factor {:.4} (last residual norm {residual:.3e}) even with load increment {:.2e}; the structure may be unstable or unconstrained",
                            opts.newton.max_iterations,
                            target,
                            2.0 * ds
                        ),
                    });
                }
            }
        }
    }
    Ok(StaticSolution {
        coordinates: q,
        multipliers: lambda,
        load_increments: increments,
        newton_iterations: iterations,
    })
}
