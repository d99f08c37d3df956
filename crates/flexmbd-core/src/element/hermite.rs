//! Cubic Hermite shape functions of a beam or cable element of length l (ξ = x/l ∈ [0, 1]):
//! S1 = 1 − 3ξ² + 2ξ³, S2 = l(ξ − 2ξ² + ξ³), S3 = 3ξ² − 2ξ³, S4 = l(−ξ² + ξ³), so that
//! r(x) = S1 r_A + S2 r′_A + S3 r_B + S4 r′_B interpolates the nodal positions and slopes
//! e = [r_A, r′_A, r_B, r′_B] (the position field of the ANCF cable element, Gerstmayr &
//! Irschik 2008).

use crate::math::{Vec2, Vec8};
use nalgebra::Matrix4;

/// Hermite shape functions of one element at ξ: values, d/dx and d²/dx² (scalars; each acts on
/// one nodal vector of coordinates, in the plane or in space).
#[derive(Clone, Copy, Debug)]
pub struct HermiteShape {
    /// Shape functions S1…S4 at ξ.
    pub s: [f64; 4],
    /// First derivatives dS/dx [1/m, –, 1/m, –].
    pub sx: [f64; 4],
    /// Second derivatives d²S/dx² [1/m², 1/m, 1/m², 1/m].
    pub sxx: [f64; 4],
}

impl HermiteShape {
    /// Shape functions at ξ ∈ [0, 1] of an element of length `l` [m].
    pub fn at(xi: f64, l: f64) -> Self {
        let (x2, x3) = (xi * xi, xi * xi * xi);
        HermiteShape {
            s: [
                1.0 - 3.0 * x2 + 2.0 * x3,
                l * (xi - 2.0 * x2 + x3),
                3.0 * x2 - 2.0 * x3,
                l * (-x2 + x3),
            ],
            sx: [
                (-6.0 * xi + 6.0 * x2) / l,
                1.0 - 4.0 * xi + 3.0 * x2,
                (6.0 * xi - 6.0 * x2) / l,
                -2.0 * xi + 3.0 * x2,
            ],
            sxx: [
                (-6.0 + 12.0 * xi) / (l * l),
                (-4.0 + 6.0 * xi) / l,
                (6.0 - 12.0 * xi) / (l * l),
                (-2.0 + 6.0 * xi) / l,
            ],
        }
    }

    /// The consistent mass ∫ ρA S_i S_j dx of an element of length `l` [m] and mass per length
    /// `mass_per_length` [kg/m] over the four shape functions (exact): the block that each
    /// direction's coordinates share (the element's mass matrix is this ⊗ I).
    pub fn mass_block(l: f64, mass_per_length: f64) -> Matrix4<f64> {
        #[rustfmt::skip]
        let m = Matrix4::new(
            156.0, 22.0 * l, 54.0, -13.0 * l,
            22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l,
            54.0, 13.0 * l, 156.0, -22.0 * l,
            -13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l,
        );
        m * (mass_per_length * l / 420.0)
    }

    /// ∫ S_i dx of an element of length `l` [m]: the weights of a uniform load's generalized force.
    pub fn load_weights(l: f64) -> [f64; 4] {
        [0.5 * l, l * l / 12.0, 0.5 * l, -l * l / 12.0]
    }

    /// Σ_i w_i e_i for scalar weights w and the four nodal 2-vectors of e.
    #[inline]
    pub fn combine(w: &[f64; 4], e: &Vec8) -> Vec2 {
        Vec2::new(
            w[0] * e[0] + w[1] * e[2] + w[2] * e[4] + w[3] * e[6],
            w[0] * e[1] + w[1] * e[3] + w[2] * e[5] + w[3] * e[7],
        )
    }

    /// Position r = S e [m].
    pub fn position(&self, e: &Vec8) -> Vec2 {
        Self::combine(&self.s, e)
    }
    /// Slope r′ = S′ e (dimensionless).
    pub fn slope(&self, e: &Vec8) -> Vec2 {
        Self::combine(&self.sx, e)
    }
    /// Second derivative r″ = S″ e [1/m].
    pub fn second_derivative(&self, e: &Vec8) -> Vec2 {
        Self::combine(&self.sxx, e)
    }
}
