//! Seeded random band systems solved by [`BandLu`] against faer's dense LU (see `random_lu`).

mod random_lu;

use random_lu::*;

/// BandLu on full bands of every size n ≤ 200, width (kl, ku) and diagonal: η ≤ C n ε and
/// ‖x̂ − x_dense‖ ≤ C n ε κ∞ ‖x_dense‖, the zero and tiny diagonals forcing row interchanges; a
/// matrix the dense LU finds exactly singular must be reported singular, and only one with
/// κ∞ ε > 1 may be.
#[test]
fn band_lu_solves_random_full_bands_as_the_dense_lu() {
    let mut rng = Rng(0x5EED_0001);
    let mut worst = Worst::default();
    let mut singular = 0;
    let widths = [(0, 0), (1, 1), (0, 3), (4, 0), (2, 5), (7, 7), (16, 3), (32, 32)];
    for n in [1, 2, 5, 13, 40, 97, 200] {
        // n = 200 (the runtime in debug builds) only for a beam's band (7, 7) and the widest one
        let widths = widths.iter().filter(|w| n < 200 || matches!(w, (7, 7) | (32, 32)));
        for &width in widths {
            for diagonal in DIAGONALS {
                if (width.0 == 0 || width.1 == 0) && diagonal == Diagonal::Tiny {
                    continue; // a triangle with a 1e-9 diagonal: κ ~ 1e9ⁿ, x overflows
                }
                let matrix = random_band(&mut rng, n, width, 1.0, diagonal);
                let b = rng.vector(n);
                let what = format!("n {n} (kl, ku) {width:?} {diagonal:?}");
                let x = band_solve(&matrix, &b);
                let Some(dense) = dense_reference(&matrix, &b) else {
                    // a zero diagonal in a triangle, or in a tridiagonal of odd order
                    assert!(x.is_none(), "{what}: a singular matrix factorized");
                    singular += 1;
                    continue;
                };
                let Some(x) = x else {
                    // a zero pivot in round-off is fair only where the matrix is singular to
                    // working precision (a lower triangle of 200 with a random diagonal)
                    assert!(
                        dense.kappa * f64::EPSILON > 1.0,
                        "{what}: reported singular, κ = {:.2e}",
                        dense.kappa
                    );
                    singular += 1;
                    continue;
                };
                worst.check(&what, &matrix, &b, &x, &dense);
            }
        }
    }
    worst.report("band LU, full bands");
    eprintln!("band LU, full bands: {singular} (numerically) singular matrices reported singular");
    assert!(worst.cases > 150 && singular > 0);
}

/// BandLu on ragged profiles (entries of the band dropped at random, so that the profile it
/// tracks — `l_bottom`, `row_reach`, `u_top` — varies from column to column) with and without
/// interchanges: η ≤ C n ε and ‖x̂ − x_dense‖ ≤ C n ε κ∞ ‖x_dense‖.
#[test]
fn band_lu_solves_random_ragged_profiles_as_the_dense_lu() {
    let mut rng = Rng(0x5EED_0002);
    let mut worst = Worst::default();
    for n in [13, 40, 97, 150] {
        for width in [(2, 5), (7, 7), (16, 3), (3, 16), (32, 32)] {
            for density in [0.2, 0.5] {
                if n == 150 && (density == 0.2 || matches!(width, (2, 5) | (3, 16))) {
                    continue; // the runtime in debug builds
                }
                // no interchanges (dominant) only up to n = 40: the runtime in debug builds
                let diagonals = [Diagonal::Random, Diagonal::Tiny, Diagonal::Zero, Diagonal::Dominant];
                for diagonal in diagonals.into_iter().filter(|&d| n <= 40 || d != Diagonal::Dominant) {
                    let matrix = random_band(&mut rng, n, width, density, diagonal);
                    let b = rng.vector(n);
                    let what = format!("n {n} (kl, ku) {width:?} density {density} {diagonal:?}");
                    let dense = dense_reference(&matrix, &b).unwrap_or_else(|| panic!("{what}: singular"));
                    let x = band_solve(&matrix, &b)
                        .unwrap_or_else(|| panic!("{what}: reported singular, κ = {:.2e}", dense.kappa));
                    worst.check(&what, &matrix, &b, &x, &dense);
                }
            }
        }
    }
    worst.report("band LU, ragged profiles");
}
