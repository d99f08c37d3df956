//! The sparse LU of a matrix whose pattern is widened by entries outside it: a contact between
//! two beams (or two parts of one) couples elements that no fixed pattern holds, and which ones
//! changes as the beams move. The widened pattern keeps the entries it has seen, so a contact
//! moving back and forth needs a new symbolic factorization only where it reaches new pairs.

use super::{LinearSolveError, SparseLu, SparsityPattern};

/// Entries (row, column, value) of a matrix outside its fixed pattern; a position may repeat
/// (the values add).
pub type Coupling = [(usize, usize, f64)];

/// The sparse LU of a fixed pattern widened by coupling entries.
pub struct WidenedLu {
    pattern: SparsityPattern,
    /// Coupling positions the pattern holds beyond the fixed one.
    extra: Vec<(usize, usize)>,
    /// Index in the widened values of each fixed-pattern value.
    fixed_index: Vec<usize>,
    values: Vec<f64>,
    lu: SparseLu,
}

impl WidenedLu {
    /// `fixed` widened by the positions of `coupling`.
    pub fn new(fixed: &SparsityPattern, coupling: &Coupling) -> Self {
        Self::with_extra(fixed, coupling.iter().map(|&(r, c, _)| (r, c)).collect())
    }

    fn with_extra(fixed: &SparsityPattern, mut extra: Vec<(usize, usize)>) -> Self {
        extra.sort_unstable();
        extra.dedup();
        let pattern = SparsityPattern::new(fixed.dim(), fixed.entries().chain(extra.iter().copied()));
        let fixed_index = fixed.entries().map(|(r, c)| pattern.index(r, c)).collect();
        WidenedLu {
            values: vec![0.0; pattern.nnz()],
            lu: SparseLu::new(&pattern),
            pattern,
            extra,
            fixed_index,
        }
    }

    /// True when the widened pattern holds every position of `coupling`.
    pub fn holds(&self, coupling: &Coupling) -> bool {
        coupling.iter().all(|&(r, c, _)| self.pattern.find(r, c).is_some())
    }

    /// This pattern widened further by `coupling`; the positions seen before are kept unless they
    /// outnumber the new ones fourfold (a contact that has moved on).
    pub fn widen(&self, fixed: &SparsityPattern, coupling: &Coupling) -> Self {
        let new: Vec<(usize, usize)> = coupling.iter().map(|&(r, c, _)| (r, c)).collect();
        if self.extra.len() > 4 * new.len() {
            return Self::with_extra(fixed, new);
        }
        Self::with_extra(fixed, self.extra.iter().copied().chain(new).collect())
    }

    /// Numeric factorization of the fixed pattern's `values` plus `coupling`, whose positions the
    /// pattern must hold.
    pub fn factorize(&mut self, values: &[f64], coupling: &Coupling) -> Result<(), LinearSolveError> {
        self.values.fill(0.0);
        for (&k, &v) in self.fixed_index.iter().zip(values) {
            self.values[k] = v;
        }
        for &(r, c, v) in coupling {
            self.values[self.pattern.index(r, c)] += v;
        }
        self.lu.factorize(&self.values)
    }

    /// Solves A x = b in place with the last factorization.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        self.lu.solve_in_place(rhs)
    }
}
