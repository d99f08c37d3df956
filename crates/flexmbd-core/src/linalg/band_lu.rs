//! LU with partial pivoting of a band matrix (LAPACK's dgbtf2/dgbtrs, Golub & Van Loan §4.3),
//! each column worked only as far as the matrix's profile reaches: for the chain of a beam's nodes
//! its cost is about n·7·7, a hundred operations per unknown, where a general sparse LU spends
//! most of its time on bookkeeping. A wider spot of the band (a joint's multipliers, a body at a
//! beam's end) costs its own width only there.

use super::LinearSolveError;

/// Smallest |diagonal| / |largest candidate| of a column that keeps the diagonal as its pivot.
const PIVOT_THRESHOLD: f64 = 0.1;

/// An n×n band matrix with kl sub- and ku superdiagonals and its LU factors, in LAPACK's band
/// storage: column j holds rows j − kl − ku … j + kl, U taking the kl + ku rows above the
/// diagonal that the row interchanges can fill. The pivot is the diagonal unless a candidate
/// exceeds it [`PIVOT_THRESHOLD`]⁻¹ times (threshold partial pivoting, as UMFPACK's default):
/// fewer interchanges keep U at ku superdiagonals where it can.
#[derive(Clone, Debug)]
pub struct BandLu {
    n: usize,
    kl: usize,
    ku: usize,
    ab: Vec<f64>,
    pivots: Vec<usize>,
    /// Last row of each column of L that may be nonzero: the last row any column up to it
    /// reaches in the matrix.
    l_bottom: Vec<usize>,
    /// Last column each row reaches in the matrix, as a running maximum over the rows up to it.
    row_reach: Vec<usize>,
    /// First row of each column in the matrix, then of U: row interchanges widen U only where
    /// they happen.
    first_row: Vec<usize>,
    u_top: Vec<usize>,
    /// 1 / U(j, j): a product in the back substitution instead of a division on its chain.
    inverse_diagonal: Vec<f64>,
    /// L below the diagonal and U above it, column by column, each column's profile contiguous:
    /// the solves stream them in order, where in the band storage they lie a column's height
    /// (2kl + ku + 1 entries) apart.
    lower: Vec<f64>,
    upper: Vec<f64>,
    /// Where each column starts in `lower` and `upper` (n + 1 offsets).
    lower_start: Vec<usize>,
    upper_start: Vec<usize>,
}

impl BandLu {
    /// A zero n×n matrix whose nonzero entries may be (i, j) for the pairs of `entries` (and the
    /// diagonal); kl and ku are their largest i − j and j − i.
    pub fn new(n: usize, entries: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let (mut kl, mut ku) = (0, 0);
        let mut l_bottom: Vec<usize> = (0..n).collect();
        let mut row_reach: Vec<usize> = (0..n).collect();
        let mut first_row: Vec<usize> = (0..n).collect();
        for (i, j) in entries {
            kl = kl.max(i.saturating_sub(j));
            ku = ku.max(j.saturating_sub(i));
            l_bottom[j] = l_bottom[j].max(i);
            row_reach[i] = row_reach[i].max(j);
            first_row[j] = first_row[j].min(i);
        }
        for k in 1..n {
            l_bottom[k] = l_bottom[k].max(l_bottom[k - 1]);
            row_reach[k] = row_reach[k].max(row_reach[k - 1]);
        }
        BandLu {
            n,
            kl,
            ku,
            ab: vec![0.0; (2 * kl + ku + 1) * n],
            pivots: vec![0; n],
            l_bottom,
            row_reach,
            first_row,
            u_top: vec![0; n],
            inverse_diagonal: vec![0.0; n],
            lower: Vec::new(),
            upper: Vec::new(),
            lower_start: vec![0; n + 1],
            upper_start: vec![0; n + 1],
        }
    }

    fn ld(&self) -> usize {
        2 * self.kl + self.ku + 1
    }

    /// Index of entry (i, j) in the band storage; (i, j) must lie in the band: −kl ≤ i − j ≤ ku.
    pub fn index(&self, i: usize, j: usize) -> usize {
        debug_assert!(i + self.ku >= j && j + self.kl >= i, "({i}, {j}) outside the band");
        self.at(i, j)
    }

    fn at(&self, i: usize, j: usize) -> usize {
        j * self.ld() + self.kl + self.ku + i - j
    }

    /// The band storage, to set entries at [`Self::index`].
    pub fn storage_mut(&mut self) -> &mut [f64] {
        &mut self.ab
    }

    /// Sets every entry to zero.
    pub fn clear(&mut self) {
        self.ab.fill(0.0);
    }

    /// P A = L U in place, with threshold partial pivoting among the kl + 1 candidates of each
    /// column; singular at a zero pivot. (No relative threshold: the rows of the Newton systems have very
    /// different scales, stiffness against constraint rows.)
    pub fn factorize(&mut self) -> Result<(), LinearSolveError> {
        let (n, kl, ku, ld) = (self.n, self.kl, self.ku, self.ld());
        let kv = kl + ku;
        // the last column that the rows eliminated so far reach
        let mut ju = 0;
        self.u_top.copy_from_slice(&self.first_row);
        for j in 0..n {
            let km = self.l_bottom[j] - j;
            let diag = j * ld + kv;
            let largest = (0..=km)
                .max_by(|&a, &b| self.ab[diag + a].abs().total_cmp(&self.ab[diag + b].abs()))
                .unwrap_or(0);
            let jp = if self.ab[diag].abs() >= PIVOT_THRESHOLD * self.ab[diag + largest].abs() {
                0
            } else {
                largest
            };
            let pivot = self.ab[diag + jp];
            if !pivot.is_finite() || pivot == 0.0 {
                return Err(LinearSolveError::Singular);
            }
            self.pivots[j] = j + jp;
            let reach = self.row_reach[j + jp];
            for c in ju.max(j) + 1..=reach {
                self.u_top[c] = self.u_top[c].min(j);
            }
            ju = ju.max(reach);
            if jp != 0 {
                for c in j..=ju {
                    let (a, b) = (self.at(j, c), self.at(j + jp, c));
                    self.ab.swap(a, b);
                }
            }
            let inverse = 1.0 / self.ab[diag];
            self.inverse_diagonal[j] = inverse;
            if km == 0 {
                continue;
            }
            for x in &mut self.ab[diag + 1..=diag + km] {
                *x *= inverse;
            }
            for c in j + 1..=ju {
                let top = self.at(j, c);
                let u = self.ab[top];
                if u == 0.0 {
                    continue;
                }
                let (head, tail) = self.ab.split_at_mut(top + 1);
                let multipliers = &head[diag + 1..=diag + km];
                for (x, l) in tail[..km].iter_mut().zip(multipliers) {
                    *x -= l * u;
                }
            }
        }
        self.compact();
        Ok(())
    }

    /// Copies the factors' profiles out of the band storage into `lower` and `upper`.
    fn compact(&mut self) {
        let (kv, ld) = (self.kl + self.ku, self.ld());
        self.lower.clear();
        self.upper.clear();
        for j in 0..self.n {
            let diag = j * ld + kv;
            self.lower
                .extend_from_slice(&self.ab[diag + 1..=diag + self.l_bottom[j] - j]);
            self.upper.extend_from_slice(&self.ab[diag - (j - self.u_top[j])..diag]);
            self.lower_start[j + 1] = self.lower.len();
            self.upper_start[j + 1] = self.upper.len();
        }
    }

    /// Solves A x = b in place with the factors.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        for j in 0..self.n {
            let p = self.pivots[j];
            if p != j {
                b.swap(p, j);
            }
            let bj = b[j];
            if bj != 0.0 {
                let l = &self.lower[self.lower_start[j]..self.lower_start[j + 1]];
                for (x, l) in b[j + 1..=j + l.len()].iter_mut().zip(l) {
                    *x -= l * bj;
                }
            }
        }
        for j in (0..self.n).rev() {
            b[j] *= self.inverse_diagonal[j];
            let bj = b[j];
            if bj != 0.0 {
                let u = &self.upper[self.upper_start[j]..self.upper_start[j + 1]];
                for (x, u) in b[j - u.len()..j].iter_mut().zip(u) {
                    *x -= u * bj;
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A pseudo-random band matrix (a fixed linear congruential sequence), with its dense copy.
    fn band_matrix(n: usize, kl: usize, ku: usize, diagonal: f64) -> (BandLu, Vec<Vec<f64>>) {
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        let in_band = |i: usize, j: usize| i <= j + kl && j <= i + ku;
        let entries = (0..n).flat_map(|i| (0..n).map(move |j| (i, j)));
        let mut band = BandLu::new(n, entries.filter(|&(i, j)| in_band(i, j)));
        let mut dense = vec![vec![0.0; n]; n];
        for (i, row) in dense.iter_mut().enumerate() {
            for (j, a) in row
                .iter_mut()
                .enumerate()
                .take((i + ku + 1).min(n))
                .skip(i.saturating_sub(kl))
            {
                *a = next() + if i == j { diagonal } else { 0.0 };
                let k = band.index(i, j);
                band.storage_mut()[k] = *a;
            }
        }
        (band, dense)
    }

    /// Largest error of the band LU's solution of A x = A·(sin 0.7i) against that x, A = `dense`.
    fn solve_error(band: &mut BandLu, dense: &[Vec<f64>]) -> f64 {
        band.factorize().unwrap();
        let x: Vec<f64> = (0..dense.len()).map(|i| (i as f64 * 0.7).sin()).collect();
        let mut b: Vec<f64> = dense
            .iter()
            .map(|row| row.iter().zip(&x).map(|(a, x)| a * x).sum())
            .collect();
        band.solve_in_place(&mut b);
        b.iter().zip(&x).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()))
    }

    fn check_solves(n: usize, kl: usize, ku: usize, diagonal: f64) {
        let (mut band, dense) = band_matrix(n, kl, ku, diagonal);
        let error = solve_error(&mut band, &dense);
        assert!(
            error < 1e-11,
            "n {n} kl {kl} ku {ku} diagonal {diagonal}: error {error}"
        );
    }

    #[test]
    fn solves_band_systems_with_and_without_row_interchanges() {
        // a dominant diagonal needs no interchange; a zero one needs them at every column, which
        // fill U up to kl + ku superdiagonals
        for (kl, ku) in [(0, 0), (1, 1), (7, 7), (3, 5), (5, 2)] {
            for diagonal in [10.0, 0.0] {
                check_solves(40, kl, ku, diagonal);
            }
        }
        check_solves(1, 0, 0, 1.0);
        check_solves(5, 7, 7, 0.0); // a band wider than the matrix
    }

    #[test]
    fn solves_a_band_with_a_wider_spot() {
        // tridiagonal but for a full 6×6 block at rows 20–25: the profile is wide there only
        let n: usize = 40;
        let entries: Vec<(usize, usize)> = (0..n)
            .flat_map(|i| (0..n).map(move |j| (i, j)))
            .filter(|&(i, j): &(usize, usize)| i.abs_diff(j) <= 1 || (20..26).contains(&i) && (20..26).contains(&j))
            .collect();
        let mut band = BandLu::new(n, entries.iter().copied());
        assert_eq!((band.kl, band.ku), (5, 5));
        let mut dense = vec![vec![0.0; n]; n];
        for (k, &(i, j)) in entries.iter().enumerate() {
            // a zero diagonal in the block forces interchanges there
            dense[i][j] = if i == j && (20..26).contains(&i) {
                0.0
            } else {
                1.0 + (k % 5) as f64 * 0.3
            };
            let at = band.index(i, j);
            band.storage_mut()[at] = dense[i][j];
        }
        let error = solve_error(&mut band, &dense);
        assert!(error < 1e-10, "error {error}");
    }

    #[test]
    fn reports_a_singular_matrix() {
        let mut band = BandLu::new(3, [(0, 1), (1, 0), (1, 2), (2, 1)]);
        for (i, j, v) in [(0, 0, 1.0), (0, 1, 2.0), (1, 0, 2.0), (1, 1, 4.0), (2, 2, 1.0)] {
            let k = band.index(i, j);
            band.storage_mut()[k] = v;
        }
        assert_eq!(band.factorize(), Err(LinearSolveError::Singular));
    }
}
