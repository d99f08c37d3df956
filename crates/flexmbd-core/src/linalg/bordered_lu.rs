//! LU of a bordered band matrix [P B; C D]: P, the beams' nodes and the joints beside them in
//! the order of [`BandLayout`], is a band matrix ([`BandLu`]); the border (bodies coupled with many
//! elements, sliding coordinates) is eliminated through the Schur complement S = D − C P⁻¹ B, a
//! small dense matrix ([`DenseLu`]). A border column of B that is zero at this matrix (a body that
//! touches no element now, in a pattern that allows every element) costs nothing.
//!
//! Without a border this is an LU with threshold partial pivoting, as faer's sparse LU is. With
//! one, the factors are accepted when they solve a probe system A x = A p to a componentwise backward
//! error max |A x̂ − b|ᵢ / (|A| |x̂| + |b|)ᵢ within [`BACKWARD_ERROR_LIMIT`]. Elimination through
//! the Schur complement is unstable where P is ill-conditioned, and such factors fail the test: a
//! band part held only by the border (a stiff beam hung on a body: its rigid motion stiff against
//! nothing but its mass), or a body in the border welded to a beam, whose weld's multipliers then
//! carry the beam's stiffness into S (a probe error of 0.12 where faer's sparse LU has 4e-11).

use super::{BandLu, DenseLu, LinearSolveError, SparsityPattern};

/// Widest band (kl or ku) the bordered factorization takes: beyond it a general sparse LU is
/// cheaper. A beam's elements couple nodes k and k + 1, four coordinates each: kl = ku = 7.
pub const MAX_BANDWIDTH: usize = 32;

/// Largest border: the Schur complement costs one band solve per nonzero border column and m³ for
/// its dense LU.
pub const MAX_BORDER: usize = 128;

/// Largest backward error of the probe solution (see the module's documentation). The Newton
/// systems are badly scaled (stiffness rows of 1e17 beside constraint rows of 1), and an LU's
/// componentwise backward error then depends on its elimination order: on the contact benchmark's
/// band sunk 20 µm into its rollers, faer's dense LU gives 6e-12, its sparse LU 1.9e-2 and the
/// band LU 3.7e-3 — all good enough for Newton's method, whose residual is exact. What the limit
/// catches is the Schur complement's instability (0.12 in the case of the module's documentation,
/// O(1) where P is singular to round-off).
pub const BACKWARD_ERROR_LIMIT: f64 = 1e-2;

/// [`BorderedLu`]'s slot of an entry outside the band storage.
const NOT_IN_BAND: u32 = u32::MAX;

/// Where a stored entry of the pattern goes.
#[derive(Clone, Copy, Debug)]
enum Block {
    /// P's entry at this index of the band storage.
    Band(usize),
    /// B(i, j): band row i, border column j.
    Right(usize, usize),
    /// C(i, j): border row i, band column j.
    Below(usize, usize),
    /// D(i, j), in border positions.
    Corner(usize, usize),
}

/// The unknowns of a pattern split into a band and a border. The border holds the unknowns
/// coupled with more than 2·[`MAX_BANDWIDTH`] others (a body that may touch every element of a
/// beam, a sliding joint's arc length), then those coupled with the border only (a body's
/// driving constraints); the band is the rest, in Cuthill–McKee order (breadth first from an
/// unknown of least degree, neighbours by increasing degree) or in the unknowns' own order by the
/// median of each neighbourhood, whichever band is narrower. Both follow a beam's chain of nodes and
/// place each joint's multipliers beside the coordinates they hold; the second keeps a node's
/// coordinates together where breadth-first levels mix them with multipliers (a beam with two
/// pins: 7 diagonals on either side where Cuthill–McKee gives 8).
#[derive(Clone, Debug)]
pub struct BandLayout {
    /// Unknown at each position: the band's, then the border's.
    order: Vec<usize>,
    band: usize,
    kl: usize,
    ku: usize,
}

impl BandLayout {
    /// The layout of `pattern`; None when its band is wider than [`MAX_BANDWIDTH`], its border
    /// larger than [`MAX_BORDER`] or its band smaller than its border.
    pub fn new(pattern: &SparsityPattern) -> Option<Self> {
        let n = pattern.dim();
        let mut neighbours: Vec<Vec<usize>> = vec![Vec::new(); n];
        for (r, c) in pattern.entries().filter(|(r, c)| r != c) {
            neighbours[r].push(c);
            neighbours[c].push(r);
        }
        for list in &mut neighbours {
            list.sort_unstable();
            list.dedup();
        }
        let mut border: Vec<bool> = neighbours.iter().map(|l| l.len() > 2 * MAX_BANDWIDTH).collect();
        loop {
            let held =
                (0..n).filter(|&u| !border[u] && !neighbours[u].is_empty() && neighbours[u].iter().all(|&w| border[w]));
            let held: Vec<usize> = held.collect();
            if held.is_empty() {
                break;
            }
            for u in held {
                border[u] = true;
            }
        }
        let mut order = Vec::with_capacity(n);
        let mut visited = border.clone();
        let degree = |u: usize| neighbours[u].len();
        while let Some(start) = (0..n).filter(|&u| !visited[u]).min_by_key(|&u| degree(u)) {
            visited[start] = true;
            let mut head = order.len();
            order.push(start);
            while head < order.len() {
                let u = order[head];
                head += 1;
                let mut next: Vec<usize> = neighbours[u].iter().copied().filter(|&w| !visited[w]).collect();
                next.sort_by_key(|&w| (degree(w), w));
                for &w in &next {
                    visited[w] = true;
                }
                order.extend(next);
            }
        }
        let band = order.len();
        if n - band > MAX_BORDER || band < n - band {
            return None;
        }
        // the band in the unknowns' own order, each placed by the median of its neighbourhood: a
        // beam's nodes in turn, a joint's multipliers beside the nodes they hold (between a corner's
        // two nodes, beside a clamped end), far-numbered multipliers no pull on the node they hold:
        // often narrower than the breadth-first order, whose levels hold a node's coordinates and
        // multipliers together
        let reach = |u: usize| {
            let mut inside: Vec<usize> = neighbours[u]
                .iter()
                .copied()
                .filter(|&w| !border[w])
                .chain([u])
                .collect();
            inside.sort_unstable();
            (inside[(inside.len() - 1) / 2], u)
        };
        let mut along = order.clone();
        along.sort_by_key(|&u| reach(u));
        let (kl, ku, order) = [order, along]
            .into_iter()
            .map(|mut order| {
                order.extend((0..n).filter(|&u| border[u]));
                let (kl, ku) = band_width(pattern, &order, band);
                (kl, ku, order)
            })
            .min_by_key(|(kl, ku, _)| kl + ku)
            .expect("two orders");
        (kl <= MAX_BANDWIDTH && ku <= MAX_BANDWIDTH).then_some(BandLayout { order, band, kl, ku })
    }

    /// Sub- and superdiagonals of the band.
    pub fn bandwidth(&self) -> (usize, usize) {
        (self.kl, self.ku)
    }

    /// Number of unknowns in the band and in the border.
    pub fn sizes(&self) -> (usize, usize) {
        (self.band, self.order.len() - self.band)
    }
}

/// The sub- and superdiagonals (kl, ku) of the first `band` unknowns of `order` in `pattern`.
fn band_width(pattern: &SparsityPattern, order: &[usize], band: usize) -> (usize, usize) {
    let mut position = vec![0; order.len()];
    for (k, &u) in order.iter().enumerate() {
        position[u] = k;
    }
    let (mut kl, mut ku) = (0, 0);
    for (r, c) in pattern.entries() {
        let (i, j) = (position[r], position[c]);
        if i < band && j < band {
            kl = kl.max(i.saturating_sub(j));
            ku = ku.max(j.saturating_sub(i));
        }
    }
    (kl, ku)
}

/// LU of bordered band matrices sharing one pattern and layout; the blocks are allocated once.
pub struct BorderedLu {
    pattern: SparsityPattern,
    layout: BandLayout,
    /// The band storage index of each stored entry of the pattern that lies in P ([`NOT_IN_BAND`]
    /// for the others): 4 bytes an entry, read at every factorization.
    band_slots: Vec<u32>,
    /// The other entries (in B, C or D, or in P beyond a u32 index) with their blocks.
    border_blocks: Vec<(usize, Block)>,
    p: BandLu,
    /// B, column-major (band rows × border columns), then P⁻¹B in the nonzero columns.
    right: Vec<f64>,
    /// Whether each border column of B has a nonzero entry.
    coupled: Vec<bool>,
    /// C as (border row, band column, value).
    below: Vec<(usize, usize, f64)>,
    /// S = D − C P⁻¹ B in the order of a dense pattern, column by column.
    schur_values: Vec<f64>,
    schur: DenseLu,
    /// Work vector in layout order.
    work: Vec<f64>,
    /// The probe's right-hand side and solution.
    probe: (Vec<f64>, Vec<f64>),
    factored: bool,
}

impl BorderedLu {
    /// Blocks and workspaces for matrices with `pattern` split as `layout` says.
    pub fn new(pattern: &SparsityPattern, layout: BandLayout) -> Self {
        let (nb, m) = (layout.band, layout.order.len() - layout.band);
        let mut position = vec![0; layout.order.len()];
        for (k, &u) in layout.order.iter().enumerate() {
            position[u] = k;
        }
        let p = BandLu::new(
            nb,
            pattern
                .entries()
                .map(|(r, c)| (position[r], position[c]))
                .filter(|&(i, j)| i < nb && j < nb),
        );
        let mut band_slots = Vec::with_capacity(pattern.nnz());
        let mut border_blocks = Vec::new();
        for (e, (r, c)) in pattern.entries().enumerate() {
            let (i, j) = (position[r], position[c]);
            let block = match (i < nb, j < nb) {
                (true, true) => Block::Band(p.index(i, j)),
                (true, false) => Block::Right(i, j - nb),
                (false, true) => Block::Below(i - nb, j),
                (false, false) => Block::Corner(i - nb, j - nb),
            };
            match block {
                Block::Band(k) if k < NOT_IN_BAND as usize => band_slots.push(k as u32),
                _ => {
                    band_slots.push(NOT_IN_BAND);
                    border_blocks.push((e, block));
                }
            }
        }
        let corner = SparsityPattern::new(m, (0..m).flat_map(|r| (0..m).map(move |c| (r, c))));
        let n = pattern.dim();
        BorderedLu {
            pattern: pattern.clone(),
            p,
            probe: (vec![0.0; n], vec![0.0; n]),
            right: vec![0.0; nb * m],
            coupled: vec![false; m],
            below: Vec::new(),
            schur_values: vec![0.0; m * m],
            schur: DenseLu::new(&corner),
            work: vec![0.0; nb + m],
            band_slots,
            border_blocks,
            layout,
            factored: false,
        }
    }

    /// Factorization of the matrix with `values` (in pattern order): P = LU, then S = D − C P⁻¹B
    /// and its LU. Singular when P or S is, or when the factors of a bordered matrix fail the probe.
    pub fn factorize(&mut self, values: &[f64]) -> Result<(), LinearSolveError> {
        self.factored = false;
        let nb = self.layout.band;
        let m = self.coupled.len();
        self.p.clear();
        self.right.fill(0.0);
        self.schur_values.fill(0.0);
        self.below.clear();
        let band = self.p.storage_mut();
        let mut finite = true;
        for (&k, &v) in self.band_slots.iter().zip(values) {
            finite &= v.is_finite();
            if k != NOT_IN_BAND {
                band[k as usize] = v;
            }
        }
        if !finite {
            return Err(LinearSolveError::Singular);
        }
        for &(e, block) in &self.border_blocks {
            let v = values[e];
            match block {
                Block::Band(k) => self.p.storage_mut()[k] = v,
                Block::Right(i, j) => self.right[j * nb + i] = v,
                Block::Below(i, j) if v != 0.0 => self.below.push((i, j, v)),
                Block::Below(..) => {}
                Block::Corner(i, j) => self.schur_values[j * m + i] = v,
            }
        }
        self.p.factorize()?;
        for (j, coupled) in self.coupled.iter_mut().enumerate() {
            let column = &mut self.right[j * nb..(j + 1) * nb];
            *coupled = column.iter().any(|&x| x != 0.0);
            if *coupled {
                self.p.solve_in_place(column);
            }
        }
        for &(i, k, c) in &self.below {
            for j in (0..m).filter(|&j| self.coupled[j]) {
                self.schur_values[j * m + i] -= c * self.right[j * nb + k];
            }
        }
        if m > 0 {
            self.schur.factorize(&self.schur_values)?;
        }
        self.factored = true;
        if m > 0 && self.probe_backward_error(values) > BACKWARD_ERROR_LIMIT {
            self.factored = false;
            return Err(LinearSolveError::Singular);
        }
        Ok(())
    }

    /// Number of unknowns in the border.
    pub fn border(&self) -> usize {
        self.coupled.len()
    }

    /// The matrices' pattern.
    pub fn pattern(&self) -> &SparsityPattern {
        &self.pattern
    }

    /// Componentwise backward error of the solution of A x = A p, p = (1, 8/7, …, 13/7, 1, …).
    fn probe_backward_error(&mut self, values: &[f64]) -> f64 {
        let (mut b, mut x) = std::mem::take(&mut self.probe);
        b.fill(0.0);
        self.pattern
            .for_each(values, |r, c, v| b[r] += v * (1.0 + (c % 7) as f64 / 7.0));
        x.copy_from_slice(&b);
        let error = if self.solve_in_place(&mut x).is_ok() {
            // residual and scale in one pass: r = A x̂ − b, s = |A| |x̂| + |b|
            let mut residual: Vec<f64> = b.iter().map(|v| -v).collect();
            let mut scale: Vec<f64> = b.iter().map(|v| v.abs()).collect();
            self.pattern.for_each(values, |r, c, v| {
                residual[r] += v * x[c];
                scale[r] += (v * x[c]).abs();
            });
            residual
                .iter()
                .zip(&scale)
                .fold(0.0f64, |m, (r, s)| m.max(if *s > 0.0 { r.abs() / s } else { r.abs() }))
        } else {
            f64::INFINITY
        };
        self.probe = (b, x);
        error
    }

    /// Solves A x = b in place: z = P⁻¹b₁, y = S⁻¹(b₂ − C z), x₁ = z − P⁻¹B y.
    pub fn solve_in_place(&mut self, rhs: &mut [f64]) -> Result<(), LinearSolveError> {
        assert!(self.factored, "solve before a successful factorization");
        let nb = self.layout.band;
        for (w, &u) in self.work.iter_mut().zip(&self.layout.order) {
            *w = rhs[u];
        }
        let (z, y) = self.work.split_at_mut(nb);
        self.p.solve_in_place(z);
        if !y.is_empty() {
            for &(i, k, c) in &self.below {
                y[i] -= c * z[k];
            }
            self.schur.solve_in_place(y)?;
            for (j, &yj) in y.iter().enumerate() {
                if self.coupled[j] && yj != 0.0 {
                    for (x, x_j) in z.iter_mut().zip(&self.right[j * nb..(j + 1) * nb]) {
                        *x -= x_j * yj;
                    }
                }
            }
        }
        let mut finite = true;
        for (&w, &u) in self.work.iter().zip(&self.layout.order) {
            rhs[u] = w;
            finite &= w.is_finite();
        }
        if finite {
            Ok(())
        } else {
            Err(LinearSolveError::Singular)
        }
    }
}
