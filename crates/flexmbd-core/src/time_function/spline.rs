//! The cubic spline through tabulated or measured samples (tᵢ, yᵢ) with zero end slopes (scipy's
//! `CubicSpline(bc_type="clamped")`), held constant beyond the ends: C² inside, C¹ everywhere, so a
//! prescribed motion through measured positions has finite accelerations (a piecewise-linear
//! table has impulses at its samples). Second derivatives Mᵢ from the tridiagonal system
//! hᵢ₋₁Mᵢ₋₁ + 2(hᵢ₋₁ + hᵢ)Mᵢ + hᵢMᵢ₊₁ = 6(Δᵢ − Δᵢ₋₁), Δᵢ = (yᵢ₊₁ − yᵢ)/hᵢ, with
//! 2h₀M₀ + h₀M₁ = 6Δ₀ and hₙ₋₁Mₙ₋₁ + 2hₙ₋₁Mₙ = −6Δₙ₋₁ at the clamped ends.

use super::expression::Jet;

/// The spline's second derivatives at the samples (`times` strictly increasing, ≥ 2 samples).
pub fn moments(times: &[f64], values: &[f64]) -> Vec<f64> {
    let n = times.len();
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|i| (values[i + 1] - values[i]) / h[i]).collect();
    // tridiagonal rows (sub, diagonal, super, right-hand side), solved by the Thomas algorithm
    let (mut sub, mut diag, mut sup, mut rhs) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    diag[0] = 2.0 * h[0];
    sup[0] = h[0];
    rhs[0] = 6.0 * slope[0];
    for i in 1..n - 1 {
        sub[i] = h[i - 1];
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        sup[i] = h[i];
        rhs[i] = 6.0 * (slope[i] - slope[i - 1]);
    }
    sub[n - 1] = h[n - 2];
    diag[n - 1] = 2.0 * h[n - 2];
    rhs[n - 1] = -6.0 * slope[n - 2];
    for i in 1..n {
        let w = sub[i] / diag[i - 1];
        diag[i] -= w * sup[i - 1];
        rhs[i] -= w * rhs[i - 1];
    }
    let mut m = vec![0.0; n];
    m[n - 1] = rhs[n - 1] / diag[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = (rhs[i] - sup[i] * m[i + 1]) / diag[i];
    }
    m
}

/// (S, S′, S″) at t of the spline with second derivatives `m` (from [`moments`]).
pub fn evaluate(times: &[f64], values: &[f64], m: &[f64], t: f64) -> Jet {
    let n = times.len();
    let hold = |i: usize| Jet {
        value: values[i],
        first: 0.0,
        second: 0.0,
    };
    if t < times[0] {
        return hold(0);
    }
    if t > times[n - 1] {
        return hold(n - 1);
    }
    // the piece [tᵢ, tᵢ₊₁] holding t, the last one for t = tₙ
    let i = (times.partition_point(|&ti| ti <= t) - 1).min(n - 2);
    let h = times[i + 1] - times[i];
    let (a, b) = ((times[i + 1] - t) / h, (t - times[i]) / h);
    Jet {
        value: a * values[i] + b * values[i + 1] + ((a * a * a - a) * m[i] + (b * b * b - b) * m[i + 1]) * h * h / 6.0,
        first: (values[i + 1] - values[i]) / h - (3.0 * a * a - 1.0) / 6.0 * h * m[i]
            + (3.0 * b * b - 1.0) / 6.0 * h * m[i + 1],
        second: a * m[i] + b * m[i + 1],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_cubic_with_zero_end_slopes_is_reproduced() {
        // f = 3t² − 2t³ on [0, 1] has f′(0) = f′(1) = 0: the clamped spline through any samples of it is f
        let times = [0.0, 0.2, 0.45, 0.7, 1.0];
        let f = |t: f64| 3.0 * t * t - 2.0 * t * t * t;
        let values: Vec<f64> = times.iter().map(|&t| f(t)).collect();
        let m = moments(&times, &values);
        for t in [0.05, 0.3, 0.5, 0.99] {
            let s = evaluate(&times, &values, &m, t);
            assert!((s.value - f(t)).abs() < 1e-14, "t={t}");
            assert!((s.first - (6.0 * t - 6.0 * t * t)).abs() < 1e-13, "t={t}");
            assert!((s.second - (6.0 - 12.0 * t)).abs() < 1e-12, "t={t}");
        }
        let beyond = evaluate(&times, &values, &m, 2.0);
        assert_eq!((beyond.value, beyond.first, beyond.second), (1.0, 0.0, 0.0));
    }

    #[test]
    fn it_is_twice_continuously_differentiable_at_the_samples() {
        let times = [0.0, 0.1, 0.35, 0.4, 0.9];
        let values = [0.0, 1.0, -0.5, 0.2, 0.3];
        let m = moments(&times, &values);
        for &ti in &times[1..4] {
            let (left, right) = (
                evaluate(&times, &values, &m, ti - 1e-9),
                evaluate(&times, &values, &m, ti + 1e-9),
            );
            assert!((left.value - right.value).abs() < 1e-7);
            assert!((left.first - right.first).abs() < 1e-6);
            assert!((left.second - right.second).abs() < 1e-5);
        }
    }
}
