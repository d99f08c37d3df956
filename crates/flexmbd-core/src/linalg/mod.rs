//! Linear algebra below the system and the solvers: a fixed sparsity pattern assembled through
//! precomputed value indices, and the direct solution of the Newton systems — faer's dense LU for
//! small systems, a bordered band LU for the beams' chains of nodes in dynamics, faer's sparse LU
//! (symbolic factorization once) otherwise, and the sparse LU of the pattern widened by entries
//! outside it while two beams touch.

mod band_lu;
mod bordered_lu;
mod dense_lu;
mod pattern;
mod sparse_lu;
mod widened_lu;

pub use band_lu::BandLu;
pub use bordered_lu::{BandLayout, BorderedLu, MAX_BANDWIDTH, MAX_BORDER};
pub use dense_lu::DenseLu;
pub use pattern::SparsityPattern;
pub use sparse_lu::SparseLu;
pub use widened_lu::{Coupling, WidenedLu};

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
    /// Newton, statics); otherwise banded where the model has a band layout (dynamics), sparse
    /// where it has none. Measured with 512 elements: the banded factorization takes 0.39 of the
    /// sparse one's time on the band of `benches/contact_cost.py` (280 against 720 µs, probe
    /// included), its solve 1.06 (35 against 33 µs); with bodies coupled with every element the
    /// sparse LU's factors fill, and the whole step takes half the time.
    #[default]
    Auto,
    /// Sparse LU (cost linear in the size of a beam chain).
    Sparse,
    /// Dense LU (cost cubic in the number of unknowns).
    Dense,
    /// Bordered band LU ([`BorderedLu`]) where the model has a band layout, sparse where it has
    /// none; once it fails a matrix (a zero pivot, or its probe), the sparse LU factorizes that
    /// matrix and the rest of the run.
    Banded,
}

/// Largest number of unknowns (coordinates and multipliers) that `Auto` solves densely. Measured
/// on the seed model with faer 0.24: with full Newton the dense path takes 0.65× the time of the
/// sparse one at 2 elements (23 unknowns), 0.72× at 4 (29), and breaks even at 8 (45); with
/// modified Newton, where triangular solves dominate, the sparse path is faster at every size
/// (dense 1.1–1.4×).
pub const DENSE_LIMIT: usize = 40;

/// An LU factorization of matrices sharing one sparsity pattern, widened while a matrix has
/// entries outside it (see [`WidenedLu`]).
pub struct Lu {
    factorization: Factorization,
    pattern: SparsityPattern,
    widened: Option<Box<WidenedLu>>,
    /// The last factorization was the widened one.
    widened_last: bool,
}

/// The factorization of the fixed pattern.
enum Factorization {
    /// Dense, see [`DenseLu`].
    Dense(DenseLu),
    /// Sparse, see [`SparseLu`].
    Sparse(Box<SparseLu>),
    /// Bordered band, see [`BorderedLu`], and the sparse LU that takes over for good once it
    /// fails a matrix.
    Banded {
        /// The bordered band factorization.
        lu: Box<BorderedLu>,
        /// The sparse LU, made when the band LU first fails.
        fallback: Option<Box<SparseLu>>,
    },
}

impl Lu {
    /// The factorization `choice` asks for, for matrices with `pattern` whose band layout, if it
    /// has one, is `band` (None for matrices without mass: statics); `every_iteration`: the matrix
    /// is factorized at every Newton iteration.
    pub fn new(
        pattern: &SparsityPattern,
        band: Option<&BandLayout>,
        choice: LinearSolver,
        every_iteration: bool,
    ) -> Self {
        let small = every_iteration && pattern.dim() <= DENSE_LIMIT;
        let factorization = match (choice, band) {
            (LinearSolver::Dense, _) => Factorization::Dense(DenseLu::new(pattern)),
            (LinearSolver::Auto, _) if small => Factorization::Dense(DenseLu::new(pattern)),
            (LinearSolver::Auto | LinearSolver::Banded, Some(layout)) => Factorization::Banded {
                lu: Box::new(BorderedLu::new(pattern, layout.clone())),
                fallback: None,
            },
            _ => Factorization::Sparse(Box::new(SparseLu::new(pattern))),
        };
        Lu {
            factorization,
            pattern: pattern.clone(),
            widened: None,
            widened_last: false,
        }
    }

    /// Numeric factorization of the matrix with `values` (in pattern order).
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        self.widened_last = false;
        match &mut self.factorization {
            Factorization::Dense(lu) => lu.factorize(values),
            Factorization::Sparse(lu) => lu.factorize(values),
            Factorization::Banded { lu, fallback } => {
                if fallback.is_none() && lu.factorize(values).is_ok() {
                    return Ok(());
                }
                fallback
                    .get_or_insert_with(|| Box::new(SparseLu::new(lu.pattern())))
                    .factorize(values)
            }
        }
    }

    /// Numeric factorization of the matrix with `values` (in pattern order) plus `coupling`, the
    /// entries outside the pattern: by the sparse LU of the pattern widened by them where there
    /// are any.
    pub fn factorize_coupled(&mut self, values: &[f64], coupling: &Coupling) -> Result<(), LinearSolveError> {
        if coupling.is_empty() {
            return self.factorize(values);
        }
        let widened = match self.widened.take() {
            Some(w) if w.holds(coupling) => w,
            Some(w) => Box::new(w.widen(&self.pattern, coupling)),
            None => Box::new(WidenedLu::new(&self.pattern, coupling)),
        };
        let widened = self.widened.insert(widened);
        self.widened_last = true;
        widened.factorize(values, coupling)
    }

    /// Solves A x = b in place with the last factorization; the result is checked for finiteness.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        if self.widened_last {
            return self
                .widened
                .as_mut()
                .expect("a widened factorization")
                .solve_in_place(rhs);
        }
        match &mut self.factorization {
            Factorization::Dense(lu) => lu.solve_in_place(rhs),
            Factorization::Sparse(lu) => lu.solve_in_place(rhs),
            Factorization::Banded { lu, fallback: None } => lu.solve_in_place(rhs),
            Factorization::Banded {
                fallback: Some(sparse), ..
            } => sparse.solve_in_place(rhs),
        }
    }

    /// True for the dense factorization.
    pub fn is_dense(&self) -> bool {
        matches!(self.factorization, Factorization::Dense(_))
    }

    /// The sparse LU for the rest of the run in place of a bordered band LU, whose factors pass
    /// only a lenient accuracy probe (see [`BorderedLu`]); the next call factorizes. No change for
    /// the others, nor for a band LU without a border: that is an LU with threshold partial
    /// pivoting, as the sparse LU is.
    pub fn fall_back(&mut self) {
        if let Factorization::Banded {
            lu,
            fallback: fallback @ None,
        } = &mut self.factorization
        {
            if lu.border() > 0 {
                *fallback = Some(Box::new(SparseLu::new(lu.pattern())));
            }
        }
    }

    /// True when a factorization costs about as much as a Newton iteration: a band LU without a
    /// border (for 2056 unknowns 280 µs, where the residual and a solve take 220), or a dense LU
    /// of a small system; never while the pattern is widened.
    pub fn refactorization_is_cheap(&self) -> bool {
        if self.widened_last {
            return false;
        }
        match &self.factorization {
            Factorization::Dense(_) => true,
            Factorization::Sparse(_) => false,
            Factorization::Banded { lu, fallback } => fallback.is_none() && lu.border() == 0,
        }
    }

    /// True once the sparse LU has taken over from the band LU.
    pub fn fell_back(&self) -> bool {
        matches!(self.factorization, Factorization::Banded { fallback: Some(_), .. })
    }

    /// True for the bordered band factorization.
    pub fn is_banded(&self) -> bool {
        matches!(self.factorization, Factorization::Banded { .. })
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

    /// Links of a chain coupled with each border unknown of [`bordered_chain`]: more than a band
    /// can hold.
    const REACH: usize = 2 * MAX_BANDWIDTH + 1;

    /// A chain of `border`·REACH unknowns and `border` unknowns, each coupled with its own REACH
    /// links of the chain.
    fn bordered_chain(border: usize) -> SparsityPattern {
        let chain = border * REACH;
        let links = (0..chain - 1).map(|i| (i, i + 1));
        let coupled = (0..border).flat_map(move |b| (b * REACH..(b + 1) * REACH).map(move |i| (chain + b, i)));
        let entries: Vec<_> = links.chain(coupled).flat_map(|(r, c)| [(r, c), (c, r)]).collect();
        SparsityPattern::new(chain + border, entries)
    }

    const CHOICES: [LinearSolver; 3] = [LinearSolver::Dense, LinearSolver::Sparse, LinearSolver::Banded];

    /// The saddle point's band: the chain 2, 1, 0, 3 (kl = ku = 1), no border.
    fn layout(pattern: &SparsityPattern) -> BandLayout {
        let layout = BandLayout::new(pattern).unwrap();
        assert_eq!((layout.bandwidth(), layout.sizes()), ((1, 1), (4, 0)));
        layout
    }

    #[test]
    fn every_factorization_solves_a_saddle_point_system() {
        let (pattern, values) = saddle_point();
        let band = layout(&pattern);
        let x = [0.5, -1.25, 2.0, 3.0];
        for choice in CHOICES {
            let mut b = vec![0.0; 4];
            pattern.mul_add(&values, &x, &mut b);
            let mut lu = Lu::new(&pattern, Some(&band), choice, true);
            assert_eq!(lu.is_dense(), choice == LinearSolver::Dense);
            assert_eq!(lu.is_banded(), choice == LinearSolver::Banded);
            lu.factorize(&values).unwrap();
            lu.solve_in_place(&mut b).unwrap();
            for i in 0..4 {
                assert!((b[i] - x[i]).abs() < 1e-14, "{choice:?}: {b:?}");
            }
        }
    }

    #[test]
    fn every_factorization_reports_a_singular_matrix() {
        // the last row and column removed from the constraint: a zero row and column
        let (pattern, mut values) = saddle_point();
        let band = layout(&pattern);
        values[pattern.index(0, 3)] = 0.0;
        values[pattern.index(3, 0)] = 0.0;
        for choice in CHOICES {
            let mut lu = Lu::new(&pattern, Some(&band), choice, true);
            let singular = lu.factorize(&values).is_err() || lu.solve_in_place(&mut [1.0; 4]).is_err();
            assert!(singular, "{choice:?}");
        }
    }

    #[test]
    fn auto_is_dense_up_to_the_limit_for_full_newton() {
        let small = SparsityPattern::new(DENSE_LIMIT, []);
        let large = SparsityPattern::new(DENSE_LIMIT + 1, []);
        assert!(Lu::new(&small, None, LinearSolver::Auto, true).is_dense());
        assert!(!Lu::new(&small, None, LinearSolver::Auto, false).is_dense());
        assert!(!Lu::new(&large, None, LinearSolver::Auto, true).is_dense());
    }

    #[test]
    fn auto_is_banded_where_there_is_a_band_layout() {
        let chain = SparsityPattern::new(DENSE_LIMIT + 1, (0..DENSE_LIMIT).map(|i| (i, i + 1)));
        let band = BandLayout::new(&chain).unwrap();
        for every_iteration in [true, false] {
            assert!(Lu::new(&chain, Some(&band), LinearSolver::Auto, every_iteration).is_banded());
        }
        assert!(!Lu::new(&chain, None, LinearSolver::Auto, false).is_banded());
        assert!(!Lu::new(&chain, None, LinearSolver::Banded, false).is_banded());
    }

    #[test]
    fn a_singular_band_is_solved_by_the_sparse_lu() {
        // a chain of 69 unknowns with a zero diagonal, [0 1; 1 0 1; …] (singular: odd order), and
        // a border unknown coupled with all of them: [T e; eᵀ 0] is regular
        let chain = 69;
        let entries: Vec<(usize, usize)> = (0..chain - 1)
            .flat_map(|i| [(i, i + 1), (i + 1, i)])
            .chain((0..chain).flat_map(|i| [(i, chain), (chain, i)]))
            .collect();
        let pattern = SparsityPattern::new(chain + 1, entries.iter().copied());
        let band = BandLayout::new(&pattern).unwrap();
        assert_eq!(band.sizes(), (chain, 1));
        let mut values = vec![0.0; pattern.nnz()];
        for &(r, c) in &entries {
            values[pattern.index(r, c)] = 1.0;
        }
        let x: Vec<f64> = (0..=chain).map(|i| (i as f64).cos()).collect();
        let mut b = vec![0.0; chain + 1];
        pattern.mul_add(&values, &x, &mut b);
        let mut bordered = BorderedLu::new(&pattern, band.clone());
        assert!(bordered.factorize(&values).is_err());
        let mut lu = Lu::new(&pattern, Some(&band), LinearSolver::Banded, false);
        lu.factorize(&values).unwrap();
        lu.solve_in_place(&mut b).unwrap();
        for i in 0..=chain {
            assert!((b[i] - x[i]).abs() < 1e-12, "{i}: {} against {}", b[i], x[i]);
        }
    }

    #[test]
    fn a_failed_step_keeps_a_band_lu_without_border() {
        // a band without a border pivots as the sparse LU does: a fine mesh that halves a few steps
        // from rest keeps it; a bordered one, whose factors pass only the probe, hands over for good
        let chain = SparsityPattern::new(DENSE_LIMIT + 1, (0..DENSE_LIMIT).map(|i| (i, i + 1)));
        let bordered = bordered_chain(2);
        for (pattern, border) in [(chain, false), (bordered, true)] {
            let band = BandLayout::new(&pattern).unwrap();
            assert_eq!(band.sizes().1 > 0, border);
            let mut lu = Lu::new(&pattern, Some(&band), LinearSolver::Auto, false);
            lu.fall_back();
            assert_eq!(lu.fell_back(), border);
        }
    }

    #[test]
    fn a_band_too_wide_or_a_border_too_large_has_no_layout() {
        // a clique of k unknowns has bandwidth k − 1 in any order
        let clique = |k: usize| SparsityPattern::new(k, (0..k).flat_map(|r| (0..k).map(move |c| (r, c))));
        assert_eq!(
            BandLayout::new(&clique(MAX_BANDWIDTH + 1)).unwrap().bandwidth(),
            (MAX_BANDWIDTH, MAX_BANDWIDTH)
        );
        assert!(BandLayout::new(&clique(MAX_BANDWIDTH + 2)).is_none());
        let layout = BandLayout::new(&bordered_chain(MAX_BORDER)).unwrap();
        assert_eq!(
            (layout.sizes(), layout.bandwidth()),
            ((MAX_BORDER * REACH, MAX_BORDER), (1, 1))
        );
        assert!(BandLayout::new(&bordered_chain(MAX_BORDER + 1)).is_none());
    }

    #[test]
    fn entries_outside_the_pattern_are_factorized_in_a_widened_pattern() {
        // the saddle point without its (0, 2) and (2, 0) entries in the pattern, given as coupling:
        // the same solution; a coupling at new positions widens the pattern again
        let (pattern, values) = saddle_point();
        let x = [0.5, -1.25, 2.0, 3.0];
        let dense_times = |extra: f64| {
            let mut b = vec![0.0; 4];
            pattern.mul_add(&values, &x, &mut b);
            b[0] += extra * x[2];
            b[2] += extra * x[0];
            b
        };
        for choice in CHOICES {
            let mut lu = Lu::new(&pattern, Some(&layout(&pattern)), choice, true);
            for (extra, coupling) in [
                (0.5, vec![(0, 2, 0.25), (2, 0, 0.5), (0, 2, 0.25)]),
                (-0.75, vec![(0, 2, -0.75), (2, 0, -0.75)]),
                (0.0, vec![]),
            ] {
                let mut b = dense_times(extra);
                lu.factorize_coupled(&values, &coupling).unwrap();
                lu.solve_in_place(&mut b).unwrap();
                for i in 0..4 {
                    assert!((b[i] - x[i]).abs() < 1e-14, "{choice:?} {extra}: {b:?}");
                }
            }
        }
    }
}
