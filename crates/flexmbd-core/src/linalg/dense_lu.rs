//! Dense LU with partial pivoting (faer) of a matrix given in a sparsity pattern's value order:
//! for small systems it beats the sparse factorization, whose bookkeeping costs more than the
//! arithmetic it saves.

use super::{LinearSolveError, SparsityPattern};
use faer::dyn_stack::{MemBuffer, MemStack, StackReq};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::perm::PermRef;
use faer::{Conj, Mat, MatMut, Par};

/// Dense LU of n×n matrices sharing one pattern; the matrix, the permutation and the buffers
/// are allocated once.
pub struct DenseLu {
    pattern: SparsityPattern,
    lu: Mat<f64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    buffer: MemBuffer,
    factored: bool,
}

impl DenseLu {
    /// Workspace for matrices with `pattern`.
    pub fn new(pattern: &SparsityPattern) -> Self {
        let n = pattern.dim();
        let scratch = StackReq::any_of(&[
            factor::lu_in_place_scratch::<usize, f64>(n, n, Par::Seq, Default::default()),
            solve::solve_in_place_scratch::<usize, f64>(n, 1, Par::Seq),
        ]);
        DenseLu {
            pattern: pattern.clone(),
            lu: Mat::zeros(n, n),
            perm: vec![0; n],
            perm_inv: vec![0; n],
            buffer: MemBuffer::new(scratch),
            factored: false,
        }
    }

    /// Factorization P A = L U of the matrix with `values` (in pattern order); a zero pivot
    /// means a singular matrix. (No relative threshold: the rows of the Newton systems have
    /// very different scales, stiffness against constraint rows.)
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        self.factored = false;
        if values.iter().any(|v| !v.is_finite()) {
            return Err(LinearSolveError::Singular);
        }
        self.lu.fill(0.0);
        let lu = &mut self.lu;
        self.pattern.for_each(values, |r, c, v| lu[(r, c)] = v);
        let n = self.pattern.dim();
        factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            MemStack::new(&mut self.buffer),
            Default::default(),
        );
        if (0..n).any(|i| self.lu[(i, i)] == 0.0 || !self.lu[(i, i)].is_finite()) {
            return Err(LinearSolveError::Singular);
        }
        self.factored = true;
        Ok(())
    }

    /// Solves A x = b in place; the result is checked for finiteness.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        assert!(self.factored, "solve before a successful factorization");
        let n = rhs.len();
        let perm = PermRef::new_checked(&self.perm, &self.perm_inv, n);
        solve::solve_in_place_with_conj(
            self.lu.as_ref(),
            self.lu.as_ref(),
            perm,
            Conj::No,
            MatMut::from_column_major_slice_mut(rhs, n, 1),
            Par::Seq,
            MemStack::new(&mut self.buffer),
        );
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearSolveError::Singular)
        }
    }
}
