//! Scalar and small fixed-size types shared by the elements and constraints.

use nalgebra::{SMatrix, SVector, Vector2, Vector3};

/// Planar vector (x, y), SI units of whatever it holds.
pub type Vec2 = Vector2<f64>;
/// Nodal coordinates of one planar ANCF beam element: [r_A, r'_A, r_B, r'_B].
pub type Vec8 = SVector<f64, 8>;
/// Element matrix of a planar ANCF beam (mass, stiffness).
pub type Mat8 = SMatrix<f64, 8, 8>;
/// Spatial vector (x, y, z), SI units of whatever it holds.
pub type Vec3 = Vector3<f64>;
/// Nodal coordinates of one spatial ANCF cable element: [r_A, r′_A, r_B, r′_B].
pub type Vec12 = SVector<f64, 12>;
/// Element matrix of a spatial ANCF cable (mass, stiffness, damping).
pub type Mat12 = SMatrix<f64, 12, 12>;

/// Rotation of `v` by +90° about e_z: e_z × v = (−v_y, v_x).
#[inline]
pub fn perp(v: Vec2) -> Vec2 {
    Vec2::new(-v.y, v.x)
}

/// Scalar planar cross product e_z · (a × b) = a_x b_y − a_y b_x.
#[inline]
pub fn cross(a: Vec2, b: Vec2) -> f64 {
    a.x * b.y - a.y * b.x
}

/// Rotation matrix A(θ) applied to `v`.
#[inline]
pub fn rotate(theta: f64, v: Vec2) -> Vec2 {
    let (s, c) = theta.sin_cos();
    Vec2::new(c * v.x - s * v.y, s * v.x + c * v.y)
}

/// Gauss–Legendre points and weights on [0, 1] for 1 to 5 points.
pub fn gauss_legendre_unit(n: usize) -> (&'static [f64], &'static [f64]) {
    const P1: [f64; 1] = [0.5];
    const W1: [f64; 1] = [1.0];
    const P2: [f64; 2] = [0.211_324_865_405_187_1, 0.788_675_134_594_812_9];
    const W2: [f64; 2] = [0.5, 0.5];
    const P3: [f64; 3] = [0.112_701_665_379_258_3, 0.5, 0.887_298_334_620_741_7];
    const W3: [f64; 3] = [
        0.277_777_777_777_777_8,
        0.444_444_444_444_444_4,
        0.277_777_777_777_777_8,
    ];
    const P4: [f64; 4] = [
        0.069_431_844_202_973_7,
        0.330_009_478_207_571_9,
        0.669_990_521_792_428_1,
        0.930_568_155_797_026_3,
    ];
    const W4: [f64; 4] = [
        0.173_927_422_568_726_9,
        0.326_072_577_431_273_1,
        0.326_072_577_431_273_1,
        0.173_927_422_568_726_9,
    ];
    const P5: [f64; 5] = [
        0.046_910_077_030_668,
        0.230_765_344_947_158_5,
        0.5,
        0.769_234_655_052_841_5,
        0.953_089_922_969_332,
    ];
    const W5: [f64; 5] = [
        0.118_463_442_528_094_5,
        0.239_314_335_249_683_2,
        0.284_444_444_444_444_4,
        0.239_314_335_249_683_2,
        0.118_463_442_528_094_5,
    ];
    match n {
        1 => (&P1, &W1),
        2 => (&P2, &W2),
        3 => (&P3, &W3),
        4 => (&P4, &W4),
        _ => (&P5, &W5),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn gauss_rules_integrate_polynomials_exactly() {
        for n in 1..=5 {
            let (p, w) = gauss_legendre_unit(n);
            for k in 0..(2 * n) {
                let integral: f64 = p.iter().zip(w).map(|(x, w)| w * x.powi(k as i32)).sum();
                assert!((integral - 1.0 / (k as f64 + 1.0)).abs() < 1e-15, "n={n} k={k}");
            }
        }
    }
}
