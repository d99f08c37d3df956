//! Seeded random band and bordered-band systems and the dense LU they are checked against, shared by
//! the tests `random_band_lu` and `random_bordered_lu`.
//!
//! Accuracy is judged by the normwise backward error (Rigal–Gaches)
//! η(x̂) = ‖A x̂ − b‖∞ / (‖A‖∞ ‖x̂‖∞ + ‖b‖∞), the smallest relative perturbation of A and b that x̂
//! solves exactly. LU with (threshold) partial pivoting is backward stable: η ≤ γ·ρ with
//! γ = O(w ε) for a band of width w ≤ n and a growth factor ρ that is O(1) for these random
//! matrices, so η ≤ C n ε with C = [`C`] leaves orders of magnitude for growth. The solution is
//! then compared with the dense one: both have a forward error ≤ 2 κ∞ η / (1 − κ∞ η), so their
//! difference is held to C n ε κ∞ (κ∞ = ‖A‖∞ ‖A⁻¹‖∞ from the dense inverse) where that bound says
//! anything (κ∞ ≤ [`WELL_CONDITIONED`]). The matrices come from a fixed SplitMix64 sequence, so
//! every run sees the same ones; the largest ratios of each family are printed (`--nocapture`).

#![allow(dead_code, unused_imports)] // each test binary uses a part

pub use faer::linalg::solvers::{DenseSolveCore, PartialPivLu, Solve};
pub use faer::Mat;
pub use flexmbd_core::linalg::{BandLayout, BandLu, BorderedLu, LinearSolver, Lu, SparsityPattern};

/// Constant of the backward error limit C n ε (and of the forward one, C n ε κ∞).
pub const C: f64 = 100.0;

/// Largest condition number at which the forward comparison with the dense solution is made.
pub const WELL_CONDITIONED: f64 = 1e10;

/// SplitMix64 (Steele, Lea & Flood 2014): a 64-bit state, a Weyl step and a mixing function.
pub struct Rng(pub u64);

impl Rng {
    pub fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [−1, 1).
    pub fn uniform(&mut self) -> f64 {
        2.0 * self.unit() - 1.0
    }

    /// A right-hand side of uniform entries.
    pub fn vector(&mut self, n: usize) -> Vec<f64> {
        (0..n).map(|_| self.uniform()).collect()
    }
}

/// What the diagonal of a random band holds.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Diagonal {
    /// Uniform plus the band's width: diagonally dominant, no interchange.
    Dominant,
    /// Uniform like the rest: some columns interchange (threshold 0.1).
    Random,
    /// Zero: the first column and every column whose diagonal is still zero must interchange.
    Zero,
    /// 1e-9 · uniform: below the pivot threshold, so interchanges; without them the growth is
    /// about 1e9 and η ≈ 1.7e6 n ε (measured with an unpivoted dense LU at n = 40, 97).
    Tiny,
    /// Uniform, then row i scaled by 10^(6 u), u uniform in [−1, 1): rows of 1e-6 to 1e6, as
    /// stiffness rows beside constraint rows.
    RowScaled,
}

pub const DIAGONALS: [Diagonal; 5] = [
    Diagonal::Dominant,
    Diagonal::Random,
    Diagonal::Zero,
    Diagonal::Tiny,
    Diagonal::RowScaled,
];

/// A test matrix: its (row, column) pairs, whose values it holds densely (zero elsewhere).
pub struct Matrix {
    pub dense: Mat<f64>,
    pub entries: Vec<(usize, usize)>,
}

impl Matrix {
    pub fn n(&self) -> usize {
        self.dense.nrows()
    }

    pub fn pattern_and_values(&self) -> (SparsityPattern, Vec<f64>) {
        let pattern = SparsityPattern::new(self.n(), self.entries.iter().copied());
        let mut values = vec![0.0; pattern.nnz()];
        for (r, c) in pattern.entries().collect::<Vec<_>>() {
            values[pattern.index(r, c)] = self.dense[(r, c)];
        }
        (pattern, values)
    }

    /// ‖A‖∞.
    pub fn norm(&self) -> f64 {
        inf_norm(&self.dense)
    }

    /// η(x̂) = ‖A x̂ − b‖∞ / (‖A‖∞ ‖x̂‖∞ + ‖b‖∞).
    pub fn backward_error(&self, x: &[f64], b: &[f64]) -> f64 {
        let mut r: Vec<f64> = b.iter().map(|v| -v).collect();
        for (j, xj) in x.iter().enumerate() {
            for (ri, a) in r.iter_mut().zip(self.dense.col_as_slice(j)) {
                *ri += a * xj;
            }
        }
        max_abs(&r) / (self.norm() * max_abs(x) + max_abs(b))
    }

    pub fn scale_rows(&mut self, rng: &mut Rng) {
        for i in 0..self.n() {
            let s = 10f64.powf(6.0 * rng.uniform());
            for j in 0..self.n() {
                self.dense[(i, j)] *= s;
            }
        }
    }
}

/// ‖A‖∞, column by column (slices: fast in debug builds too).
pub fn inf_norm(a: &Mat<f64>) -> f64 {
    let mut rows = vec![0.0f64; a.nrows()];
    for j in 0..a.ncols() {
        for (row, v) in rows.iter_mut().zip(a.col_as_slice(j)) {
            *row += v.abs();
        }
    }
    max_abs(&rows)
}

pub fn max_abs(x: &[f64]) -> f64 {
    x.iter().fold(0.0f64, |m, v| m.max(v.abs()))
}

/// The pairs with −kl ≤ j − i ≤ ku, each kept with probability `density` (the diagonal and the
/// first sub- and superdiagonal always, so that the profile is ragged but the chain unbroken).
pub fn band_entries(rng: &mut Rng, n: usize, (kl, ku): (usize, usize), density: f64) -> Vec<(usize, usize)> {
    let mut entries = Vec::new();
    for i in 0..n {
        for j in i.saturating_sub(kl)..(i + ku + 1).min(n) {
            if i.abs_diff(j) <= 1 || rng.unit() < density {
                entries.push((i, j));
            }
        }
    }
    entries
}

/// Uniform values at `entries`, then the diagonal of the first `band` unknowns as `diagonal` says
/// (`width`: the shift of a dominant one); no row scaling yet.
pub fn fill(
    rng: &mut Rng,
    n: usize,
    entries: &[(usize, usize)],
    band: usize,
    width: f64,
    diagonal: Diagonal,
) -> Matrix {
    let mut dense = Mat::zeros(n, n);
    for &(i, j) in entries {
        dense[(i, j)] = rng.uniform();
    }
    for i in 0..band {
        dense[(i, i)] = match diagonal {
            Diagonal::Dominant => rng.uniform() + width,
            Diagonal::Random | Diagonal::RowScaled => rng.uniform(),
            Diagonal::Zero => 0.0,
            Diagonal::Tiny => 1e-9 * rng.uniform(),
        };
    }
    Matrix {
        dense,
        entries: entries.to_vec(),
    }
}

/// An n×n band matrix with kl sub- and ku superdiagonals.
pub fn random_band(rng: &mut Rng, n: usize, width: (usize, usize), density: f64, diagonal: Diagonal) -> Matrix {
    let entries = band_entries(rng, n, width, density);
    let mut matrix = fill(rng, n, &entries, n, (width.0 + width.1 + 1) as f64, diagonal);
    if diagonal == Diagonal::RowScaled {
        matrix.scale_rows(rng);
    }
    matrix
}

/// A band of `nb` unknowns (half-bandwidth k, 70 % of it stored) bordered by `m` unknowns coupled
/// with every band unknown and with each other (rigid bodies that may touch every element, their
/// mass dominating their rows of the corner), and `held` ≤ m more unknowns each coupled only with
/// one border unknown, zero on the diagonal (a body's driving constraints: a saddle point inside
/// the border).
pub fn random_bordered(rng: &mut Rng, nb: usize, k: usize, m: usize, held: usize, diagonal: Diagonal) -> Matrix {
    assert!(held <= m, "two constraints on one coordinate: singular");
    let n = nb + m + held;
    let mut entries = band_entries(rng, nb, (k, k), 0.7);
    for b in nb..nb + m {
        entries.extend((0..nb + m).flat_map(|i| [(i, b), (b, i)]));
    }
    for (g, b) in (nb + m..n).zip(nb..) {
        entries.extend([(g, b), (b, g)]);
    }
    let mut matrix = fill(rng, n, &entries, nb, (2 * k + 1) as f64, diagonal);
    for b in nb..nb + m {
        matrix.dense[(b, b)] += (nb + m) as f64;
    }
    for g in nb + m..n {
        matrix.dense[(g, g)] = 0.0;
    }
    if diagonal == Diagonal::RowScaled {
        matrix.scale_rows(rng);
    }
    matrix
}

/// The dense reference: faer's LU (partial pivoting) solution and κ∞; None where its U has a
/// zero pivot (an exactly singular matrix).
pub struct Dense {
    pub x: Vec<f64>,
    pub kappa: f64,
}

pub fn dense_reference(matrix: &Matrix, b: &[f64]) -> Option<Dense> {
    // sequential: the tests run in parallel already, and threads cost more than they save here
    faer::set_global_parallelism(faer::Par::Seq);
    let n = matrix.n();
    let lu = PartialPivLu::new(matrix.dense.as_ref());
    if (0..n).any(|i| lu.U()[(i, i)] == 0.0) {
        return None;
    }
    let x = lu.solve(Mat::from_fn(n, 1, |i, _| b[i]));
    let inverse = lu.inverse();
    Some(Dense {
        x: (0..n).map(|i| x[(i, 0)]).collect(),
        kappa: matrix.norm() * inf_norm(&inverse),
    })
}

/// The largest ratios met in one family of tests.
#[derive(Default)]
pub struct Worst {
    pub cases: usize,
    /// max η / (n ε)
    pub backward: f64,
    /// max ‖x̂ − x_dense‖∞ / (n ε κ∞ ‖x_dense‖∞) over the well-conditioned cases
    pub forward: f64,
    pub kappa: f64,
}

impl Worst {
    /// Asserts η(x̂) ≤ C n ε and, where κ∞ ≤ [`WELL_CONDITIONED`], ‖x̂ − x_dense‖∞ ≤ C n ε κ∞
    /// ‖x_dense‖∞; records the ratios.
    pub fn check(&mut self, what: &str, matrix: &Matrix, b: &[f64], x: &[f64], dense: &Dense) {
        if let Err(message) = self.measure(what, matrix, b, x, dense) {
            panic!("{message}");
        }
    }

    /// The checks of [`Self::check`], the first one failed as Err.
    pub fn measure(&mut self, what: &str, matrix: &Matrix, b: &[f64], x: &[f64], dense: &Dense) -> Result<(), String> {
        let n = matrix.n() as f64;
        let eta = matrix.backward_error(x, b);
        let ratio = eta / (n * f64::EPSILON);
        self.cases += 1;
        self.backward = self.backward.max(ratio);
        if ratio.is_nan() || ratio > C {
            return Err(format!("{what}: backward error {eta:.3e} = {ratio:.3e} n ε > {C} n ε"));
        }
        if dense.kappa <= WELL_CONDITIONED {
            let difference = x.iter().zip(&dense.x).fold(0.0f64, |m, (a, b)| m.max((a - b).abs())) / max_abs(&dense.x);
            let ratio = difference / (n * f64::EPSILON * dense.kappa);
            self.forward = self.forward.max(ratio);
            self.kappa = self.kappa.max(dense.kappa);
            if ratio.is_nan() || ratio > C {
                return Err(format!(
                    "{what}: differs from the dense solution by {difference:.3e} = {ratio:.3e} n ε κ, κ = {:.2e}",
                    dense.kappa
                ));
            }
        }
        Ok(())
    }

    pub fn report(&self, family: &str) {
        eprintln!(
            "{family}: {} solves, max η/(nε) = {:.3}, max |x̂ − x_dense|/(nε κ |x_dense|) = {:.2e} (κ up to {:.1e})",
            self.cases, self.backward, self.forward, self.kappa
        );
    }
}

/// The band LU's solution of `matrix` x = b, None when it reports the matrix singular.
pub fn band_solve(matrix: &Matrix, b: &[f64]) -> Option<Vec<f64>> {
    let mut band = BandLu::new(matrix.n(), matrix.entries.iter().copied());
    for &(i, j) in &matrix.entries {
        let k = band.index(i, j);
        band.storage_mut()[k] = matrix.dense[(i, j)];
    }
    band.factorize().ok()?;
    let mut x = b.to_vec();
    band.solve_in_place(&mut x);
    Some(x)
}

/// The front end's solution (factorize and solve_in_place must succeed) and whether it fell back
/// to the sparse LU.
pub fn front_end_solve(
    what: &str,
    pattern: &SparsityPattern,
    layout: &BandLayout,
    choice: LinearSolver,
    values: &[f64],
    b: &[f64],
) -> (Vec<f64>, bool) {
    let mut lu = Lu::new(pattern, Some(layout), choice, false);
    assert_eq!(lu.is_banded(), choice == LinearSolver::Banded, "{what}");
    lu.factorize(values)
        .unwrap_or_else(|e| panic!("{what}: {choice:?} factorization failed: {e:?}"));
    let mut x = b.to_vec();
    lu.solve_in_place(&mut x)
        .unwrap_or_else(|e| panic!("{what}: {choice:?} solve failed: {e:?}"));
    (x, lu.fell_back())
}
