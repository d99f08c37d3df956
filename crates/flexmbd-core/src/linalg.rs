//! Sparse linear algebra below the system and the solvers: a fixed sparsity pattern in
//! compressed column form, assembled through precomputed value indices, and the direct solution
//! of the Newton systems with faer's sparse LU, the symbolic factorization (fill-reducing
//! ordering, elimination structure) computed once.

use faer::dyn_stack::{MemBuffer, MemStack};
use faer::sparse::linalg::lu::{factorize_symbolic_lu, LuRef, NumericLu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMat};
use faer::{Conj, MatMut, Par};

/// Sparsity pattern of a square matrix, built from the (row, column) pairs that will ever be
/// written, with a lookup from a pair to its index in the value array.
#[derive(Clone, Debug)]
pub struct SparsityPattern {
    n: usize,
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
}

impl SparsityPattern {
    /// Pattern of an n×n matrix containing `entries` and the whole diagonal.
    pub fn new(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut columns: Vec<Vec<usize>> = (0..n).map(|i| vec![i]).collect();
        for (r, c) in entries {
            columns[c].push(r);
        }
        let mut col_ptr = Vec::with_capacity(n + 1);
        let mut row_idx = Vec::new();
        col_ptr.push(0);
        for col in &mut columns {
            col.sort_unstable();
            col.dedup();
            row_idx.extend_from_slice(col);
            col_ptr.push(row_idx.len());
        }
        SparsityPattern { n, col_ptr, row_idx }
    }

    /// Dimension n of the matrix.
    pub fn dim(&self) -> usize {
        self.n
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Index of entry (r, c) in the value array; the entry must be in the pattern.
    pub fn index(&self, r: usize, c: usize) -> usize {
        let col = &self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]];
        self.col_ptr[c] + col.binary_search(&r).expect("entry registered in the sparsity pattern")
    }

    /// Calls f(row, column, value) for every stored entry.
    pub fn for_each(&self, values: &[f64], mut f: impl FnMut(usize, usize, f64)) {
        for c in 0..self.n {
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                f(self.row_idx[k], c, values[k]);
            }
        }
    }

    /// y += A x for the values `values` of this pattern.
    pub fn mul_add(&self, values: &[f64], x: &[f64], y: &mut [f64]) {
        for c in 0..self.n {
            let xc = x[c];
            for k in self.col_ptr[c]..self.col_ptr[c + 1] {
                y[self.row_idx[k]] += values[k] * xc;
            }
        }
    }
}

/// Why a factorization failed.
#[derive(Clone, Debug, PartialEq)]
pub enum LinearSolveError {
    /// A zero or non-finite pivot: the iteration matrix is singular (redundant or missing
    /// constraints, zero mass) or contains NaN.
    Singular,
}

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
            pattern.n,
            pattern.n,
            pattern.col_ptr.clone(),
            None,
            pattern.row_idx.clone(),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_a_tridiagonal_saddle_point_system() {
        // [2 -1 0 1; -1 2 -1 0; 0 -1 2 0; 1 0 0 0] x = b, with x known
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
        let x = [0.5, -1.25, 2.0, 3.0];
        let mut b = vec![0.0; 4];
        pattern.mul_add(&values, &x, &mut b);
        let mut lu = SparseLu::new(&pattern);
        lu.factorize(&values).unwrap();
        lu.solve_in_place(&mut b).unwrap();
        for i in 0..4 {
            assert!((b[i] - x[i]).abs() < 1e-14);
        }
    }
}
