//! A fixed sparsity pattern in compressed column form, assembled through precomputed value
//! indices.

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

    /// Start of each column in [`Self::row_idx`], n + 1 entries.
    pub fn col_ptr(&self) -> &[usize] {
        &self.col_ptr
    }

    /// Row of each stored entry, column by column, rows ascending.
    pub fn row_idx(&self) -> &[usize] {
        &self.row_idx
    }

    /// Number of stored entries.
    pub fn nnz(&self) -> usize {
        self.row_idx.len()
    }

    /// Index of entry (r, c) in the value array; the entry must be in the pattern.
    pub fn index(&self, r: usize, c: usize) -> usize {
        self.find(r, c).expect("entry registered in the sparsity pattern")
    }

    /// Index of entry (r, c) in the value array, None where the pattern has no such entry.
    pub fn find(&self, r: usize, c: usize) -> Option<usize> {
        let col = &self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]];
        col.binary_search(&r).ok().map(|k| self.col_ptr[c] + k)
    }

    /// The (row, column) of every stored entry, column by column.
    pub fn entries(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..self.n).flat_map(move |c| {
            self.row_idx[self.col_ptr[c]..self.col_ptr[c + 1]]
                .iter()
                .map(move |&r| (r, c))
        })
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
