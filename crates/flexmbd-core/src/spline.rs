//! The cubic spline through samples (tᵢ, yᵢ), held constant beyond the ends: C² inside. Its second
//! derivatives Mᵢ solve the tridiagonal system
//! hᵢ₋₁Mᵢ₋₁ + 2(hᵢ₋₁ + hᵢ)Mᵢ + hᵢMᵢ₊₁ = 6(Δᵢ − Δᵢ₋₁), Δᵢ = (yᵢ₊₁ − yᵢ)/hᵢ, closed by the [`Ends`].

use crate::time_function::Jet;

/// How a spline ends.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Ends {
    /// Zero end slopes (scipy's `CubicSpline(bc_type="clamped")`): a prescribed motion through
    /// measured positions starts and ends at rest, with finite accelerations (a piecewise-linear
    /// table has impulses at its samples); 2h₀M₀ + h₀M₁ = 6Δ₀ and hₙ₋₁Mₙ₋₁ + 2hₙ₋₁Mₙ = −6Δₙ₋₁.
    Flat,
    /// Not-a-knot (scipy's default): the third derivative is continuous at the second and the
    /// last but one sample, so a cubic through its samples is reproduced; three samples give
    /// their parabola, two their line.
    NotAKnot,
}

/// The solution of the tridiagonal system (`sub`[i], `diag`[i], `sup`[i]) x = `rhs` (Thomas
/// algorithm; `sub`[0] and `sup`[n − 1] are not used).
fn tridiagonal(sub: &[f64], mut diag: Vec<f64>, sup: &[f64], mut rhs: Vec<f64>) -> Vec<f64> {
    let n = diag.len();
    for i in 1..n {
        let w = sub[i] / diag[i - 1];
        diag[i] -= w * sup[i - 1];
        rhs[i] -= w * rhs[i - 1];
    }
    let mut x = vec![0.0; n];
    x[n - 1] = rhs[n - 1] / diag[n - 1];
    for i in (0..n - 1).rev() {
        x[i] = (rhs[i] - sup[i] * x[i + 1]) / diag[i];
    }
    x
}

/// The spline's second derivatives at the samples (`times` strictly increasing, ≥ 2 samples).
pub fn moments(times: &[f64], values: &[f64], ends: Ends) -> Vec<f64> {
    let n = times.len();
    let h: Vec<f64> = times.windows(2).map(|w| w[1] - w[0]).collect();
    let slope: Vec<f64> = (0..n - 1).map(|i| (values[i + 1] - values[i]) / h[i]).collect();
    let (mut sub, mut diag, mut sup, mut rhs) = (vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    for i in 1..n - 1 {
        sub[i] = h[i - 1];
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        sup[i] = h[i];
        rhs[i] = 6.0 * (slope[i] - slope[i - 1]);
    }
    match ends {
        Ends::Flat => {
            diag[0] = 2.0 * h[0];
            sup[0] = h[0];
            rhs[0] = 6.0 * slope[0];
            sub[n - 1] = h[n - 2];
            diag[n - 1] = 2.0 * h[n - 2];
            rhs[n - 1] = -6.0 * slope[n - 2];
            tridiagonal(&sub, diag, &sup, rhs)
        }
        Ends::NotAKnot if n == 2 => vec![0.0; 2],
        Ends::NotAKnot if n == 3 => vec![2.0 * (slope[1] - slope[0]) / (h[0] + h[1]); 3],
        Ends::NotAKnot => {
            // M₀ = ((h₀ + h₁)M₁ − h₀M₂)/h₁ and its mirror at the last sample, put into rows 1 and n − 2
            let (a, b) = (h[0], h[1]);
            diag[1] += a * (a + b) / b;
            sup[1] -= a * a / b;
            let (a, b) = (h[n - 2], h[n - 3]);
            diag[n - 2] += a * (a + b) / b;
            sub[n - 2] -= a * a / b;
            let inner = tridiagonal(
                &sub[1..n - 1],
                diag[1..n - 1].to_vec(),
                &sup[1..n - 1],
                rhs[1..n - 1].to_vec(),
            );
            let mut m = vec![0.0; n];
            m[1..n - 1].copy_from_slice(&inner);
            m[0] = ((h[0] + h[1]) * m[1] - h[0] * m[2]) / h[1];
            m[n - 1] = ((h[n - 3] + h[n - 2]) * m[n - 2] - h[n - 2] * m[n - 3]) / h[n - 3];
            m
        }
    }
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
        let m = moments(&times, &values, Ends::Flat);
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
        let m = moments(&times, &values, Ends::Flat);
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

    #[test]
    fn not_a_knot_ends_reproduce_a_cubic_a_parabola_and_a_line() {
        let f = |t: f64| 1.0 - 2.0 * t + 0.5 * t * t - 1.5 * t * t * t;
        let times = [0.0, 0.3, 0.45, 1.1, 1.4, 2.0];
        let values: Vec<f64> = times.iter().map(|&t| f(t)).collect();
        let m = moments(&times, &values, Ends::NotAKnot);
        for t in [0.1, 0.4, 0.8, 1.9] {
            let s = evaluate(&times, &values, &m, t);
            assert!((s.value - f(t)).abs() < 1e-13, "t={t}");
            assert!((s.second - (1.0 - 9.0 * t)).abs() < 1e-11, "t={t}");
        }
        // four samples: the cubic through them
        let m4 = moments(&times[..4], &values[..4], Ends::NotAKnot);
        assert!((evaluate(&times[..4], &values[..4], &m4, 0.7).value - f(0.7)).abs() < 1e-13);
        let (t3, y3) = ([0.0, 1.0, 3.0], [0.0, 1.0, 9.0]);
        assert_eq!(moments(&t3, &y3, Ends::NotAKnot), vec![2.0; 3]);
        assert_eq!(moments(&[0.0, 2.0], &[1.0, 3.0], Ends::NotAKnot), vec![0.0; 2]);
    }
}
