//! A rigid body in space: its orientation by Euler parameters p = (p₀, p̄) ∈ R⁴ with |p| = 1 (no
//! singular orientation; the normalization pᵀp − 1 = 0 is a constraint row), and the inertia
//! term of its rotation (Nikravesh 1988, §6): with ω̄ = 2Ḡ(p)ṗ the angular velocity in the body
//! frame, Ḡ(p) = [−p̄, p₀I − [p̄]×], the kinetic energy ½ω̄ᵀJω̄ = ½ṗᵀM(p)ṗ with M = 4ḠᵀJḠ, and
//! Lagrange's equations give the generalized inertia force M(p)p̈ + 8Ḡ(ṗ)ᵀJḠ(p)ṗ (Ḡ is linear,
//! Ḡ(p)x = −Ḡ(x)p, and Ḡ(ṗ)ṗ = 0). A torque n (global frame) does the work of the generalized
//! force 2G(p)ᵀn on p, G(p) = [−p̄, p₀I + [p̄]×]. SI units throughout.

use nalgebra::{Matrix3, Matrix4, SMatrix, Vector3, Vector4};

use crate::math::Vec3;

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

/// The quadratic forms Q_k(ū), symmetric, with (A(p)ū)_k = pᵀQ_k p for every p ∈ R⁴ (A(p)ū is
/// quadratic in p): from A = (p₀² − p̄·p̄)I + 2p̄p̄ᵀ + 2p₀[p̄]×, Q_k = diag(ū_k, −ū_k, −ū_k, −ū_k)
/// plus (e_k ūᵀ + ū e_kᵀ) on p̄ plus (p̄ × ū)_k's coefficients split over the p₀ row and column.
/// So ∂(A(p)ū)_k/∂p = 2pᵀQ_k and ∂²(w·A(p)ū)/∂p² = 2Σ_k w_k Q_k.
pub fn quadratic_forms(u: &Vec3) -> [Matrix4<f64>; 3] {
    core::array::from_fn(|k| {
        let mut q = Matrix4::from_diagonal(&Vector4::new(u[k], -u[k], -u[k], -u[k]));
        for j in 0..3 {
            q[(1 + k, 1 + j)] += u[j];
            q[(1 + j, 1 + k)] += u[j];
            if j != k {
                // (p̄ × ū)_k = Σ ε_kjl p̄_j ū_l, l the third index
                let l = 3 - k - j;
                let sign = if j == (k + 1) % 3 { 1.0 } else { -1.0 };
                q[(0, 1 + j)] += sign * u[l];
                q[(1 + j, 0)] += sign * u[l];
            }
        }
        q
    })
}

/// The Euler parameters (or their rates) of the body whose coordinates start at `first_dof`, out of
/// a system vector x: x[first_dof + 3 …].
pub fn parameters_at(x: &[f64], first_dof: usize) -> EulerParameters {
    EulerParameters::from_column_slice(&x[first_dof + 3..first_dof + 7])
}

/// A rigid body of a spatial model with coordinates [x, y, z, p₀, p₁, p₂, p₃] at `first_dof`:
/// its centre of mass [m] and the Euler parameters of its orientation.
#[derive(Clone, Debug)]
pub struct SpatialBody {
    /// Name of the body.
    pub name: String,
    /// Index of its x coordinate; y, z and p₀ … p₃ follow.
    pub first_dof: usize,
    /// Mass m [kg].
    pub mass: f64,
    /// Inertia about the centre of mass in the body frame.
    pub inertia: SpatialInertia,
}

impl SpatialBody {
    /// The Euler parameters (or their rates) out of a system vector.
    pub fn parameters(&self, x: &[f64]) -> EulerParameters {
        parameters_at(x, self.first_dof)
    }

    /// The centre of mass [m] (or its velocity, acceleration) out of a system vector.
    pub fn centre(&self, x: &[f64]) -> Vec3 {
        Vec3::from_column_slice(&x[self.first_dof..self.first_dof + 3])
    }

    /// Kinetic energy ½m|ẋ|² + ½ω̄ᵀJω̄ [J].
    pub fn kinetic_energy(&self, q: &[f64], v: &[f64]) -> f64 {
        0.5 * self.mass * self.centre(v).norm_squared()
            + self.inertia.kinetic_energy(&self.parameters(q), &self.parameters(v))
    }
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

    /// The rates ṗ = ½G(p)ᵀω of a turning at the angular velocity ω [rad/s] in the global frame
    /// (G(p)G(p)ᵀ = I and G(p)p = 0 for a unit p, so that 2G(p)ṗ = ω and pᵀṗ = 0) [1/s].
    pub fn parameter_rates(p: &EulerParameters, w: &Vector3<f64>) -> EulerParameters {
        transform(p, false).transpose() * w * 0.5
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
