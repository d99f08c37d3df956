//! Linear algebra below the system and the solvers: a fixed sparsity pattern assembled through
//! precomputed value indices, and the direct solution of the Newton systems with faer's LU —
//! dense for small systems, sparse (symbolic factorization once) for large ones.

mod dense_lu;
mod pattern;
mod sparse_lu;

pub use dense_lu::DenseLu;
pub use pattern::SparsityPattern;
pub use sparse_lu::SparseLu;

use serde::{Deserialize, Serialize};

/// Why a factorization failed.
#[derive(Clone, Debug, PartialEq)]
pub enum LinearSolveError {
    /// A zero or non-finite pivot: the iteration matrix is singular (redundant or missing
    /// constraints, zero mass) or contains NaN.
    Singular,
}

/// Which factorization solves the Newton systems.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum LinearSolver {
    /// Dense up to [`DENSE_LIMIT`] unknowns when every Newton iteration factorizes (full
    /// Newton, statics), sparse otherwise.
    #[default]
    Auto,
    /// Sparse LU (cost linear in the size of a beam chain).
    Sparse,
    /// Dense LU (cost cubic in the number of unknowns).
    Dense,
}

/// Largest number of unknowns (coordinates and multipliers) that `Auto` solves densely. Measured
/// on the seed model with faer 0.24: with full Newton the dense path takes 0.65× the time of the
/// sparse one at 2 elements (23 unknowns), 0.72× at 4 (29), and breaks even at 8 (45); with
/// modified Newton, where triangular solves dominate, the sparse path is faster at every size
/// (dense 1.1–1.4×).
pub const DENSE_LIMIT: usize = 40;

/// An LU factorization of matrices sharing one sparsity pattern.
pub enum Lu {
    /// Dense, see [`DenseLu`].
    Dense(DenseLu),
    /// Sparse, see [`SparseLu`].
    Sparse(Box<SparseLu>),
}

impl Lu {
    /// The factorization `choice` asks for, for matrices with `pattern`; `every_iteration`: the
    /// matrix is factorized at every Newton iteration.
    pub fn new(pattern: &SparsityPattern, choice: LinearSolver, every_iteration: bool) -> Self {
        let dense = match choice {
            LinearSolver::Auto => every_iteration && pattern.dim() <= DENSE_LIMIT,
            LinearSolver::Dense => true,
            LinearSolver::Sparse => false,
        };
        if dense {
            Lu::Dense(DenseLu::new(pattern))
        } else {
            Lu::Sparse(Box::new(SparseLu::new(pattern)))
        }
    }

    /// Numeric factorization of the matrix with `values` (in pattern order).
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        match self {
            Lu::Dense(lu) => lu.factorize(values),
            Lu::Sparse(lu) => lu.factorize(values),
        }
    }

    /// Solves A x = b in place with the last factorization; the result is checked for finiteness.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        match self {
            Lu::Dense(lu) => lu.solve_in_place(rhs),
            Lu::Sparse(lu) => lu.solve_in_place(rhs),
        }
    }

    /// True for the dense factorization.
    pub fn is_dense(&self) -> bool {
        matches!(self, Lu::Dense(_))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// [2 -1 0 1; -1 2 -1 0; 0 -1 2 0; 1 0 0 0], a saddle-point matrix with a zero diagonal entry.
    fn saddle_point() -> (SparsityPattern, Vec<f64>) {
        let entries = [(0, 1), (1, 0), (1, 2), (2, 1), (0, 3), (3, 0)];
        let pattern = SparsityPattern::new(4, entries);
        let mut values = vec![0.0; pattern.nnz()];
        let dense = [
            [2.0, -1.0, 0.0, 1.0],
            [-1.0, 2.0, -1.0, 0.0],
            [0.0, -1.0, 2.0, 0.0],
            [1.0, 0.0, 0.0, 0.0],
        ];
        for (r, row) in dense.iter().enumerate() {
            for (c, &v) in row.iter().enumerate() {
                if v != 0.0 {
                    values[pattern.index(r, c)] = v;
                }
            }
        }
        (pattern, values)
    }

    #[test]
    fn both_factorizations_solve_a_saddle_point_system() {
        let (pattern, values) = saddle_point();
        let x = [0.5, -1.25, 2.0, 3.0];
        for choice in [LinearSolver::Dense, LinearSolver::Sparse] {
            let mut b = vec![0.0; 4];
            pattern.mul_add(&values, &x, &mut b);
            let mut lu = Lu::new(&pattern, choice, true);
            assert_eq!(lu.is_dense(), choice == LinearSolver::Dense);
            lu.factorize(&values).unwrap();
            lu.solve_in_place(&mut b).unwrap();
            for i in 0..4 {
                assert!((b[i] - x[i]).abs() < 1e-14, "{choice:?}: {b:?}");
            }
        }
    }

    #[test]
    fn both_factorizations_report_a_singular_matrix() {
        // the last row and column removed from the constraint: a zero row and column
        let (pattern, mut values) = saddle_point();
        values[pattern.index(0, 3)] = 0.0;
        values[pattern.index(3, 0)] = 0.0;
        for choice in [LinearSolver::Dense, LinearSolver::Sparse] {
            let mut lu = Lu::new(&pattern, choice, true);
            let singular = lu.factorize(&values).is_err() || lu.solve_in_place(&mut [1.0; 4]).is_err();
            assert!(singular, "{choice:?}");
        }
    }

    #[test]
    fn auto_is_dense_up_to_the_limit_for_full_newton() {
        let small = SparsityPattern::new(DENSE_LIMIT, []);
        let large = SparsityPattern::new(DENSE_LIMIT + 1, []);
        assert!(Lu::new(&small, LinearSolver::Auto, true).is_dense());
        assert!(!Lu::new(&small, LinearSolver::Auto, false).is_dense());
        assert!(!Lu::new(&large, LinearSolver::Auto, true).is_dense());
    }
}
