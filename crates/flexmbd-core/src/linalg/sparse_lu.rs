//! faer's sparse LU of the Newton systems, the symbolic factorization (fill-reducing ordering,
//! elimination structure) computed once per pattern.

use super::{LinearSolveError, SparsityPattern};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

/// Sparse LU of matrices sharing one pattern; buffers are sized once.
pub struct SparseLu {
    pattern: SymbolicSparseColMat<usize>,
    symbolic: SymbolicLu<usize>,
    numeric: NumericLu<usize, f64>,
    factor_buffer: MemBuffer,
    solve_buffer: MemBuffer,
    factored: bool,
}

impl SparseLu {
    /// Symbolic factorization and buffers for matrices with `pattern`.
    pub fn new(pattern: &SparsityPattern) -> Self {
        let symbolic_pattern = SymbolicSparseColMat::new_checked(
            pattern.dim(),
            pattern.dim(),
            pattern.col_ptr().to_vec(),
            None,
            pattern.row_idx().to_vec(),
        );
        let symbolic = factorize_symbolic_lu(symbolic_pattern.as_ref(), Default::default())
            .expect("symbolic LU of a square pattern");
        let factor_buffer = MemBuffer::new(symbolic.factorize_numeric_lu_scratch::<f64>(Par::Seq, Default::default()));
        let solve_buffer = MemBuffer::new(symbolic.solve_in_place_scratch::<f64>(1, Par::Seq));
        SparseLu {
            pattern: symbolic_pattern,
            symbolic,
            numeric: NumericLu::new(),
            factor_buffer,
            solve_buffer,
            factored: false,
        }
    }

    /// Numeric factorization of the matrix with `values` (in pattern order).
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        self.factored = false;
        if values.iter().any(|v| !v.is_finite()) {
            return Err(LinearSolveError::Singular);
        }
        let a = SparseColMatRef::new(self.pattern.as_ref(), values);
        let stack = MemStack::new(&mut self.factor_buffer);
        self.symbolic
            .factorize_numeric_lu(&mut self.numeric, a, Par::Seq, stack, Default::default())
            .map_err(|_| LinearSolveError::Singular)?;
        self.factored = true;
        Ok(())
    }

    /// Solves A x = b in place; the result is checked for finiteness.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        assert!(self.factored, "solve before a successful factorization");
        let n = rhs.len();
        let lu = LuRef::new_unchecked(&self.symbolic, &self.numeric);
        let stack = MemStack::new(&mut self.solve_buffer);
        let mat = MatMut::from_column_major_slice_mut(rhs, n, 1);
        lu.solve_in_place_with_conj(Conj::No, mat, Par::Seq, stack);
        if rhs.iter().all(|v| v.is_finite()) {
            Ok(())
        } else {
            Err(LinearSolveError::Singular)
        }
    }
}
