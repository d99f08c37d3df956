//! A rigid body in space: its orientation by Euler parameters p = (p₀, p̄) ∈ R⁴ with |p| = 1 (no
//! singular orientation; the normalization pᵀp − 1 = 0 is a constraint row), and the inertia
//! term of its rotation (Nikravesh 1988, §6): with ω̄ = 2Ḡ(p)ṗ the angular velocity in the body
//! frame, Ḡ(p) = [−p̄, p₀I − [p̄]×], the kinetic energy ½ω̄ᵀJω̄ = ½ṗᵀM(p)ṗ with M = 4ḠᵀJḠ, and
//! Lagrange's equations give the generalized inertia force M(p)p̈ + 8Ḡ(ṗ)ᵀJḠ(p)ṗ (Ḡ is linear,
//! Ḡ(p)x = −Ḡ(x)p, and Ḡ(ṗ)ṗ = 0). A torque n (global frame) does the work of the generalized
//! force 2G(p)ᵀn on p, G(p) = [−p̄, p₀I + [p̄]×]. SI units throughout.

use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3, Vector4};

/// Euler parameters (p₀, p₁, p₂, p₃).
pub type EulerParameters = Vector4<f64>;
/// ∂ω/∂ṗ / 2: the 3×4 matrices G and Ḡ.
type Transform = SMatrix<f64, 3, 4>;

/// Rotation matrix A(p) from the body frame to the global one (|p| = 1):
/// A = (p₀² − p̄·p̄)I + 2p̄p̄ᵀ + 2p₀[p̄]×.
pub fn rotation(p: &EulerParameters) -> Matrix3<f64> {
    let v = p.fixed_rows::<3>(1).into_owned();
    Matrix3::identity() * (p[0] * p[0] - v.norm_squared()) + v * v.transpose() * 2.0 + v.cross_matrix() * (2.0 * p[0])
}

/// Euler parameters of a rotation by `angle` [rad] about the unit `axis`: (cos ½φ, sin ½φ·n).
pub fn about_axis(axis: &Vector3<f64>, angle: f64) -> EulerParameters {
    let (s, c) = (0.5 * angle).sin_cos();
    Vector4::new(c, s * axis.x, s * axis.y, s * axis.z)
}

/// [−p̄, p₀I ∓ [p̄]×]: Ḡ (body frame, −) or G (global frame, +).
fn transform(p: &EulerParameters, body: bool) -> Transform {
    let v = p.fixed_rows::<3>(1).into_owned();
    let sign = if body { -1.0 } else { 1.0 };
    let mut g = Transform::zeros();
    g.set_column(0, &(-v));
    g.fixed_view_mut::<3, 3>(0, 1)
        .copy_from(&(Matrix3::identity() * p[0] + v.cross_matrix() * sign));
    g
}

/// L(u) with Ḡ(p)ᵀu = L(u)p for every p: [[0, −uᵀ], [u, −[u]×]].
fn transpose_product(u: &Vector3<f64>) -> Matrix4<f64> {
    let mut l = Matrix4::zeros();
    l.fixed_view_mut::<1, 3>(0, 1).copy_from(&(-u.transpose()));
    l.fixed_view_mut::<3, 1>(1, 0).copy_from(u);
    l.fixed_view_mut::<3, 3>(1, 1).copy_from(&(-u.cross_matrix()));
    l
}

/// The rotational inertia of a rigid body: J [kg·m²], the inertia tensor in the body frame about
/// the point whose position the body's coordinates hold (its centre of mass, or a fixed point).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpatialInertia {
    /// Inertia tensor J in the body frame [kg·m²].
    pub inertia: Matrix3<f64>,
}

impl SpatialInertia {
    /// Angular velocity in the body frame ω̄ = 2Ḡ(p)ṗ [rad/s].
    pub fn body_angular_velocity(p: &EulerParameters, p_dot: &EulerParameters) -> Vector3<f64> {
        transform(p, true) * p_dot * 2.0
    }

    /// Angular velocity in the global frame ω = 2G(p)ṗ [rad/s].
    pub fn angular_velocity(p: &EulerParameters, p_dot: &EulerParameters) -> Vector3<f64> {
        transform(p, false) * p_dot * 2.0
    }

    /// Mass matrix of the rotation M(p) = 4Ḡ(p)ᵀJḠ(p) [kg·m²] (rank 3: Ḡp = 0; the normalization
    /// row completes it).
    pub fn mass_matrix(&self, p: &EulerParameters) -> Matrix4<f64> {
        let g = transform(p, true);
        g.transpose() * self.inertia * g * 4.0
    }

    /// Kinetic energy of the rotation ½ω̄ᵀJω̄ [J].
    pub fn kinetic_energy(&self, p: &EulerParameters, p_dot: &EulerParameters) -> f64 {
        let w = Self::body_angular_velocity(p, p_dot);
        0.5 * w.dot(&(self.inertia * w))
    }

    /// Generalized inertia force M(p)p̈ + 8Ḡ(ṗ)ᵀJḠ(p)ṗ [N·m] (ṗ in 1/s, p̈ in 1/s²).
    pub fn inertia_force(
        &self,
        p: &EulerParameters,
        p_dot: &EulerParameters,
        p_ddot: &EulerParameters,
    ) -> Vector4<f64> {
        let (g, g_dot) = (transform(p, true), transform(p_dot, true));
        g.transpose() * (self.inertia * (g * p_ddot)) * 4.0 + g_dot.transpose() * (self.inertia * (g * p_dot)) * 8.0
    }

    /// Derivatives of [`Self::inertia_force`] f with respect to p and ṗ (∂f/∂p̈ is the mass
    /// matrix): ∂f/∂p = 4(L(JḠ(p)p̈) − Ḡ(p)ᵀJḠ(p̈)) − 8Ḡ(ṗ)ᵀJḠ(ṗ) and
    /// ∂f/∂ṗ = 8(L(JḠ(p)ṗ) + Ḡ(ṗ)ᵀJḠ(p)), with L of Ḡ(p)ᵀu = L(u)p.
    pub fn inertia_tangent(
        &self,
        p: &EulerParameters,
        p_dot: &EulerParameters,
        p_ddot: &EulerParameters,
    ) -> (Matrix4<f64>, Matrix4<f64>) {
        let j = self.inertia;
        let (g, g_dot, g_ddot) = (transform(p, true), transform(p_dot, true), transform(p_ddot, true));
        let by_p = (transpose_product(&(j * (g * p_ddot))) - g.transpose() * j * g_ddot) * 4.0
            - g_dot.transpose() * j * g_dot * 8.0;
        let by_p_dot = (transpose_product(&(j * (g * p_dot))) + g_dot.transpose() * j * g) * 8.0;
        (by_p, by_p_dot)
    }

    /// Generalized force on p of a torque n [N·m] in the global frame: 2G(p)ᵀn.
    pub fn torque_force(p: &EulerParameters, torque: &Vector3<f64>) -> Vector4<f64> {
        transform(p, false).transpose() * torque * 2.0
    }
}

#[cfg(test)]
mod tests;
