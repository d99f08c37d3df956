//! Seeded random bordered band systems solved by [`BorderedLu`] and the front end [`Lu`] against
//! faer's dense LU (see `random_lu`).

mod random_lu;

use random_lu::*;

/// The layout of a bordered matrix, checked to hold the border that [`random_bordered`] built.
fn bordered_layout(what: &str, pattern: &SparsityPattern, nb: usize, border: usize) -> BandLayout {
    let layout = BandLayout::new(pattern).unwrap_or_else(|| panic!("{what}: no band layout"));
    assert_eq!(layout.sizes(), (nb, border), "{what}: band and border");
    layout
}

/// BorderedLu's solution, None when it refuses the matrix (a zero pivot, a singular Schur
/// complement or a failed probe).
fn bordered_solve(
    what: &str,
    pattern: &SparsityPattern,
    layout: &BandLayout,
    values: &[f64],
    b: &[f64],
) -> Option<Vec<f64>> {
    let mut lu = BorderedLu::new(pattern, layout.clone());
    lu.factorize(values).ok()?;
    let mut x = b.to_vec();
    lu.solve_in_place(&mut x)
        .unwrap_or_else(|e| panic!("{what}: solve after factorization: {e:?}"));
    Some(x)
}

/// Rows r − 1 and r of the band part P made equal (P singular, A = [P B; C D] still regular
/// through its border), then δ added to P(r, r): σ_min(P) ~ δ.
fn make_band_singular(matrix: &mut Matrix, k: usize, r: usize, delta: f64) {
    matrix.dense[(r - 1, r - 1 - k)] = 0.0;
    matrix.dense[(r, r + k)] = 0.0;
    for j in r - k..r + k {
        matrix.dense[(r, j)] = matrix.dense[(r - 1, j)];
        matrix.entries.extend([(r - 1, j), (r, j)]);
    }
    matrix.dense[(r, r)] += delta;
}

/// BorderedLu and the front end (Banded, Sparse) on random bands bordered by dense rows and
/// columns, with zero, tiny and row-scaled band diagonals: η ≤ C n ε and ‖x̂ − x_dense‖ ≤
/// C n ε κ∞ ‖x_dense‖ whichever factorization answers; a dominant band must be accepted.
#[test]
fn bordered_lu_solves_random_bordered_bands_as_the_dense_lu() {
    let mut rng = Rng(0x5EED_0003);
    let (mut bordered, mut banded, mut sparse) = (Worst::default(), Worst::default(), Worst::default());
    let (mut refused, mut fell_back) = (0, 0);
    // (band, half-bandwidth, border, held by the border); the tiny diagonal only with k ≥ 2: a
    // tridiagonal of odd order with a tiny diagonal is a nearly singular P, see
    // `a_nearly_singular_band_is_solved_to_working_accuracy`
    let shapes = [
        (65, 2, 1, 0),
        (65, 3, 3, 1),
        (80, 7, 8, 2),
        (120, 2, 12, 0),
        (150, 7, 3, 3),
        (200, 4, 5, 1),
    ];
    for (nb, k, m, held) in shapes {
        for diagonal in DIAGONALS {
            let matrix = random_bordered(&mut rng, nb, k, m, held, diagonal);
            let b = rng.vector(matrix.n());
            let what = format!("band {nb} k {k} border {m} + {held} {diagonal:?}");
            let (pattern, values) = matrix.pattern_and_values();
            let layout = bordered_layout(&what, &pattern, nb, m + held);
            let dense = dense_reference(&matrix, &b).unwrap_or_else(|| panic!("{what}: singular"));
            match bordered_solve(&what, &pattern, &layout, &values, &b) {
                Some(x) => bordered.check(&what, &matrix, &b, &x, &dense),
                None => {
                    assert!(
                        diagonal != Diagonal::Dominant,
                        "{what}: refused, κ = {:.2e}",
                        dense.kappa
                    );
                    refused += 1;
                }
            }
            let (x, fallback) = front_end_solve(&what, &pattern, &layout, LinearSolver::Banded, &values, &b);
            banded.check(&what, &matrix, &b, &x, &dense);
            fell_back += usize::from(fallback);
            let (x, _) = front_end_solve(&what, &pattern, &layout, LinearSolver::Sparse, &values, &b);
            sparse.check(&what, &matrix, &b, &x, &dense);
        }
    }
    bordered.report("bordered LU, random borders");
    banded.report("front end Banded, random borders");
    sparse.report("front end Sparse, random borders");
    eprintln!("bordered LU, random borders: refused {refused}, front end fell back {fell_back}");
    assert_eq!(refused, fell_back);
    assert!(bordered.cases > 20);
}

const SINGULAR_BAND_SHAPES: [(usize, usize, usize); 4] = [(65, 1, 1), (101, 3, 2), (120, 2, 12), (150, 7, 4)];

/// A band singular to working precision (σ_min(P) = 0 or 1e-16, A regular through its border):
/// BorderedLu refuses it, the front end falls back to the sparse LU for it and for the next
/// matrix, and both answers meet η ≤ C n ε and ‖x̂ − x_dense‖ ≤ C n ε κ∞ ‖x_dense‖.
#[test]
fn a_band_singular_but_for_its_border_is_refused_and_solved_by_the_sparse_lu() {
    let mut rng = Rng(0x5EED_0004);
    let mut worst = Worst::default();
    for (nb, k, m) in SINGULAR_BAND_SHAPES {
        for delta in [0.0, 1e-16] {
            let mut matrix = random_bordered(&mut rng, nb, k, m, 0, Diagonal::Dominant);
            make_band_singular(&mut matrix, k, nb / 2, delta);
            let b = rng.vector(matrix.n());
            let what = format!("band {nb} k {k} border {m}, σ_min(P) ~ {delta:.0e}");
            let (pattern, values) = matrix.pattern_and_values();
            let layout = bordered_layout(&what, &pattern, nb, m);
            let dense = dense_reference(&matrix, &b).unwrap_or_else(|| panic!("{what}: singular"));
            assert!(
                dense.kappa < 1e8,
                "{what}: A itself ill-conditioned, κ = {:.2e}",
                dense.kappa
            );
            assert!(
                bordered_solve(&what, &pattern, &layout, &values, &b).is_none(),
                "{what}: accepted"
            );
            let mut lu = Lu::new(&pattern, Some(&layout), LinearSolver::Banded, false);
            lu.factorize(&values).unwrap_or_else(|e| panic!("{what}: {e:?}"));
            assert!(lu.fell_back(), "{what}: no fallback");
            let mut x = b.clone();
            lu.solve_in_place(&mut x).unwrap_or_else(|e| panic!("{what}: {e:?}"));
            worst.check(&what, &matrix, &b, &x, &dense);
            // the rest of the run: a regular matrix of the same pattern, through the sparse LU
            let mut next = Matrix {
                dense: matrix.dense.clone(),
                entries: matrix.entries.clone(),
            };
            next.dense[(nb / 2, nb / 2)] += 1.0;
            let (_, values) = next.pattern_and_values();
            let dense = dense_reference(&next, &b).unwrap_or_else(|| panic!("{what}: singular"));
            lu.factorize(&values).unwrap_or_else(|e| panic!("{what}: {e:?}"));
            assert!(lu.fell_back(), "{what}: fallback dropped");
            let mut x = b.clone();
            lu.solve_in_place(&mut x).unwrap_or_else(|e| panic!("{what}: {e:?}"));
            worst.check(&format!("{what}, next matrix"), &next, &b, &x, &dense);
        }
    }
    worst.report("front end Banded, singular band");
}

/// A nearly singular Schur complement S = D − C P⁻¹ B (D set to C P⁻¹ B + nb (u vᵀ + δ I), P
/// well conditioned, so A is as ill-conditioned as S): the Schur elimination is then backward
/// stable, and BorderedLu must accept and meet η ≤ C n ε (and ‖x̂ − x_dense‖ ≤ C n ε κ∞ ‖x_dense‖
/// where κ∞ ≤ 1e10), as must the front end.
#[test]
fn a_nearly_singular_schur_complement_is_solved_backward_stably() {
    let mut rng = Rng(0x5EED_0006);
    let (mut bordered, mut banded) = (Worst::default(), Worst::default());
    for (nb, k, m) in [(65, 1, 1), (101, 3, 2), (120, 2, 12), (150, 7, 4)] {
        for delta in [0.0, 1e-14, 1e-10, 1e-6] {
            let mut matrix = random_bordered(&mut rng, nb, k, m, 0, Diagonal::Dominant);
            let block =
                |r: usize, c: usize, rows: usize, cols: usize| matrix.dense.as_ref().submatrix(r, c, rows, cols);
            let p_inverse_b = PartialPivLu::new(block(0, 0, nb, nb)).solve(block(0, nb, nb, m));
            let c_p_inverse_b = block(nb, 0, m, nb) * &p_inverse_b;
            let (u, v) = (rng.vector(m), rng.vector(m));
            for i in 0..m {
                for j in 0..m {
                    // rank one (zero for m = 1) plus δ I: m − 1 singular values of S are ~ nb δ
                    let s = if m > 1 { u[i] * v[j] } else { 0.0 } + if i == j { delta } else { 0.0 };
                    matrix.dense[(nb + i, nb + j)] = c_p_inverse_b[(i, j)] + nb as f64 * s;
                }
            }
            let b = rng.vector(matrix.n());
            let what = format!("band {nb} k {k} border {m}, S ~ u vᵀ + {delta:.0e} I");
            let (pattern, values) = matrix.pattern_and_values();
            let layout = bordered_layout(&what, &pattern, nb, m);
            let dense = dense_reference(&matrix, &b).unwrap_or_else(|| panic!("{what}: singular"));
            let x = bordered_solve(&what, &pattern, &layout, &values, &b)
                .unwrap_or_else(|| panic!("{what}: refused, κ = {:.2e}", dense.kappa));
            bordered.check(&what, &matrix, &b, &x, &dense);
            let (x, fallback) = front_end_solve(&what, &pattern, &layout, LinearSolver::Banded, &values, &b);
            assert!(!fallback, "{what}: fell back");
            banded.check(&what, &matrix, &b, &x, &dense);
        }
    }
    bordered.report("bordered LU, nearly singular Schur complement");
    banded.report("front end Banded, nearly singular Schur complement");
}

/// One BorderedLu and one front end refactorized along a sequence of matrices of one pattern
/// whose border couplings come and go (a body touching every element, some, or none: zero
/// columns of B, rows of C): each solve meets η ≤ C n ε and ‖x̂ − x_dense‖ ≤ C n ε κ∞ ‖x_dense‖,
/// so no state of an earlier factorization leaks into a later one.
#[test]
fn refactorizations_with_border_couplings_coming_and_going_stay_accurate() {
    let mut rng = Rng(0x5EED_0007);
    let mut worst = Worst::default();
    let (nb, k, m, held) = (90, 3, 4, 2);
    let template = random_bordered(&mut rng, nb, k, m, held, Diagonal::Dominant);
    let (pattern, _) = template.pattern_and_values();
    let layout = bordered_layout("template", &pattern, nb, m + held);
    let mut bordered = BorderedLu::new(&pattern, layout.clone());
    let mut lu = Lu::new(&pattern, Some(&layout), LinearSolver::Banded, false);
    for step in 0..12 {
        let mut matrix = random_bordered(&mut Rng(0x5EED_0100 + step), nb, k, m, held, Diagonal::Dominant);
        matrix.entries.clone_from(&template.entries);
        // keep only the template's pattern
        let mut kept = Mat::zeros(matrix.n(), matrix.n());
        for &(i, j) in template
            .entries
            .iter()
            .chain((0..matrix.n()).map(|i| (i, i)).collect::<Vec<_>>().iter())
        {
            kept[(i, j)] = matrix.dense[(i, j)];
        }
        matrix.dense = kept;
        // border unknown j couples with the band at steps where bit j of `step` is set, with
        // a zero column of B only (C kept) at odd steps
        for j in 0..m {
            if (step >> j) & 1 == 0 {
                for i in 0..nb {
                    matrix.dense[(i, nb + j)] = 0.0;
                    if step % 2 == 0 {
                        matrix.dense[(nb + j, i)] = 0.0;
                    }
                }
            }
        }
        let b = rng.vector(matrix.n());
        let what = format!("step {step}");
        let (_, values) = matrix.pattern_and_values();
        let dense = dense_reference(&matrix, &b).unwrap_or_else(|| panic!("{what}: singular"));
        bordered
            .factorize(&values)
            .unwrap_or_else(|e| panic!("{what}: refused: {e:?}"));
        let mut x = b.clone();
        bordered
            .solve_in_place(&mut x)
            .unwrap_or_else(|e| panic!("{what}: {e:?}"));
        worst.check(&format!("{what}, bordered"), &matrix, &b, &x, &dense);
        lu.factorize(&values).unwrap_or_else(|e| panic!("{what}: {e:?}"));
        assert!(lu.is_banded() && !lu.fell_back(), "{what}: fell back");
        let mut x = b.clone();
        lu.solve_in_place(&mut x).unwrap_or_else(|e| panic!("{what}: {e:?}"));
        worst.check(&format!("{what}, front end"), &matrix, &b, &x, &dense);
    }
    worst.report("bordered LU and front end, refactorized");
}
