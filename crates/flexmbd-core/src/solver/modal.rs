//! Linearized modal analysis of the constrained system about a configuration (q, λ):
//! K φ = ω² M φ on the null space of Φ_q, with K = ∂(f − Q_e + Φ_qᵀλ)/∂q (geometric and
//! constraint stiffness of a preloaded equilibrium included), with the modal damping ratios
//! ζ = φᵀCφ / (2ω) of the damping matrix C = ∂f/∂q̇ (exact for proportional damping, such as one
//! β for every beam and no dampers; otherwise the diagonal of the modal damping matrix). Dense: for
//! models up to a few thousand coordinates.

use crate::error::{Error, Result};
use crate::system::{MatrixCoefficients, System};
use faer::linalg::triangular_solve::solve_lower_triangular_in_place;
use faer::{Mat, Par, Side};

/// Natural frequencies (ascending) and mass-normalized mode shapes (ndof coordinates each).
#[derive(Clone, Debug)]
pub struct ModalResult {
    /// ω [rad/s]; a negative value −√|ω²| marks an unstable direction (ω² < 0).
    pub angular_frequencies: Vec<f64>,
    /// f = ω/2π [Hz].
    pub frequencies: Vec<f64>,
    /// Mode shapes φ, mass-normalized (φᵀ M φ = 1), one ndof vector per frequency.
    pub mode_shapes: Vec<Vec<f64>>,
    /// Damping ratio ζ = φᵀCφ / (2ω) of each mode (NaN where ω ≤ 0).
    pub damping_ratios: Vec<f64>,
}

fn dense_blocks(system: &System, q: &[f64], lambda: &[f64], c: MatrixCoefficients) -> (Mat<f64>, Mat<f64>) {
    let n = system.ndof;
    let (mut values, mut coupling) = (vec![0.0; system.pattern.nnz()], Vec::new());
    system.iteration_matrix(q, &vec![0.0; n], lambda, 0.0, 1.0, c, &mut values, &mut coupling);
    let mut k = Mat::<f64>::zeros(n, n);
    let mut g = Mat::<f64>::zeros(system.ncon, n);
    let coupled = coupling.into_iter().filter(|&(r, col, _)| r < n && col < n);
    for (r, col, v) in coupled {
        k[(r, col)] += v;
    }
    system.pattern.for_each(&values, |r, col, v| {
        if r < n && col < n {
            k[(r, col)] += v;
        } else if r >= n && col < n {
            g[(r - n, col)] += v;
        }
    });
    (k, g)
}

/// The `n_modes` lowest modes about (q, λ); λ from a static solution (zero if unloaded).
pub fn modal_analysis(system: &System, q: &[f64], lambda: &[f64], n_modes: usize) -> Result<ModalResult> {
    let n = system.ndof;
    let stiffness = MatrixCoefficients {
        mass: 0.0,
        damping: 0.0,
        stiffness: 1.0,
    };
    let mass = MatrixCoefficients {
        mass: 1.0,
        damping: 0.0,
        stiffness: 0.0,
    };
    let (k, g) = dense_blocks(system, q, lambda, stiffness);
    let (m, _) = dense_blocks(system, q, lambda, mass);
    let damping = MatrixCoefficients {
        mass: 0.0,
        damping: 1.0,
        stiffness: 0.0,
    };
    let (c, _) = dense_blocks(system, q, lambda, damping);
    let failure = |what: &str| Error::Solver {
        time: 0.0,
        step: None,
        residual: f64::NAN,
        message: format!("modal analysis: {what}"),
    };
    // null-space basis of Φ_q from its SVD (rank by a relative tolerance)
    let basis = if system.ncon == 0 {
        Mat::<f64>::identity(n, n)
    } else {
        let svd = g
            .svd()
            .map_err(|_| failure("the SVD of the constraint Jacobian did not converge"))?;
        let s = svd.S().column_vector();
        let smax = (0..s.nrows()).map(|i| s[i]).fold(0.0, f64::max);
        let rank = (0..s.nrows()).filter(|&i| s[i] > 1e-10 * smax).count();
        svd.V().subcols(rank, n - rank).to_owned()
    };
    let r = basis.ncols();
    if n_modes == 0 || n_modes > r {
        return Err(Error::options(
            "n_modes",
            format!("{n_modes} requested; the constrained system has {r} degrees of freedom"),
        ));
    }
    let kr = basis.transpose() * &k * &basis;
    let kr = (&kr + kr.transpose()) * 0.5;
    let mr = basis.transpose() * &m * &basis;
    let llt = mr
        .llt(Side::Lower)
        .map_err(|_| failure("the reduced mass matrix is not positive definite"))?;
    let l = llt.L();
    // A = L⁻¹ K_r L⁻ᵀ
    let mut x = kr.clone();
    solve_lower_triangular_in_place(l, x.as_mut(), Par::Seq);
    let mut a = x.transpose().to_owned();
    solve_lower_triangular_in_place(l, a.as_mut(), Par::Seq);
    let a = (&a + a.transpose()) * 0.5;
    let eig = a
        .self_adjoint_eigen(Side::Lower)
        .map_err(|_| failure("the eigenvalue solver did not converge"))?;
    let values = eig.S().column_vector();
    let vectors = eig.U();
    let mut angular = Vec::with_capacity(n_modes);
    let mut shapes = Vec::with_capacity(n_modes);
    let mut ratios = Vec::with_capacity(n_modes);
    for i in 0..n_modes {
        let w2 = values[i];
        angular.push(w2.signum() * w2.abs().sqrt());
        // φ = N L⁻ᵀ y
        let mut y = vectors.col(i).to_owned();
        faer::linalg::triangular_solve::solve_upper_triangular_in_place(l.transpose(), y.as_mat_mut(), Par::Seq);
        let phi = &basis * &y;
        let w = angular[i];
        let modal_damping: f64 = phi.transpose() * &c * &phi;
        ratios.push(if w > 0.0 { modal_damping / (2.0 * w) } else { f64::NAN });
        shapes.push((0..n).map(|j| phi[j]).collect());
    }
    Ok(ModalResult {
        frequencies: angular.iter().map(|w| w / (2.0 * std::f64::consts::PI)).collect(),
        angular_frequencies: angular,
        mode_shapes: shapes,
        damping_ratios: ratios,
    })
}
