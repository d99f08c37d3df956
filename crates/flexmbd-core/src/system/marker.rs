//! Markers resolved to coordinates: a point with a direction and an angle, with their
//! Jacobians and Hessian–vector products with respect to the marker's own coordinates.

use crate::element::hermite::HermiteShape;
use crate::math::{cross, perp, rotate, Vec2, Vec8};
use nalgebra::{Matrix2, SMatrix, SVector};

/// Jacobian of a marker vector w.r.t. its (at most 8) coordinates.
pub type MarkerJacobian = SMatrix<f64, 2, 8>;
/// Gradient of a marker scalar.
pub type MarkerGradient = SVector<f64, 8>;
/// Hessian of a marker scalar.
pub type MarkerHessian = SMatrix<f64, 8, 8>;

/// A marker resolved to the coordinates it depends on.
#[derive(Clone, Debug)]
pub enum Marker {
    /// Fixed point with direction angle α.
    Ground {
        /// Position [m].
        position: Vec2,
        /// Direction angle α [rad].
        angle: f64,
        /// Direction (cos α, sin α).
        direction: Vec2,
    },
    /// p = R + A(θ) s, direction A(θ)(cos α, sin α), angle θ + α.
    Rigid {
        /// Global indices of the body's coordinates [x, y, θ].
        dofs: [usize; 3],
        /// Point s in body coordinates, relative to the centre of mass [m].
        local: Vec2,
        /// Direction angle α relative to the body [rad].
        angle: f64,
    },
    /// p = S(ξ) e, direction r′ = S_x(ξ) e, angle φ_ref + ∠(d_ref, r′). At a node (ξ = 0 or 1)
    /// it depends on that node's four coordinates only (the other node's weights are exactly
    /// zero there), which keeps a joint at a node out of the next node's band.
    Beam {
        /// Global indices of the element's eight coordinates.
        dofs: [usize; 8],
        /// Local coordinate ξ ∈ [0, 1] of the point in the element.
        xi: f64,
        /// Shape functions at the marker's ξ.
        shape: HermiteShape,
        /// Unit tangent d_ref in the initial configuration.
        reference_direction: Vec2,
        /// Angle φ_ref of d_ref [rad].
        reference_angle: f64,
    },
}

/// Position and direction of a marker with their Jacobians.
#[derive(Clone, Debug)]
pub struct MarkerKinematics {
    /// Position p [m].
    pub position: Vec2,
    /// ∂p/∂q.
    pub position_jacobian: MarkerJacobian,
    /// Direction d: a unit vector, or the slope r′ on a beam.
    pub direction: Vec2,
    /// ∂d/∂q.
    pub direction_jacobian: MarkerJacobian,
}

/// Angle of a marker's direction with its gradient (apart from its kinematics: the joints need
/// only the direction, and a beam's angle costs an arc tangent).
#[derive(Clone, Debug)]
pub struct MarkerAngle {
    /// Angle φ of the direction [rad]; on a beam φ_ref + ∠(d_ref, r′).
    pub angle: f64,
    /// ∂φ/∂q.
    pub gradient: MarkerGradient,
}

/// The weights of a beam marker's coordinates among the four of the element's shape functions
/// w: all four inside the element, the node's two at a node.
fn active_weights(w: &[f64; 4], xi: f64) -> &[f64] {
    match xi {
        0.0 => &w[..2],
        1.0 => &w[2..],
        _ => w,
    }
}

/// ∂(Σ wᵢ eᵢ)/∂q over a beam marker's coordinates.
fn beam_jacobian(w: &[f64; 4], xi: f64) -> MarkerJacobian {
    let mut j = MarkerJacobian::zeros();
    for (i, &wi) in active_weights(w, xi).iter().enumerate() {
        j[(0, 2 * i)] = wi;
        j[(1, 2 * i + 1)] = wi;
    }
    j
}

impl Marker {
    /// The fixed point `position` with direction angle `angle` α [rad].
    pub fn ground(position: Vec2, angle: f64) -> Self {
        Marker::Ground {
            position,
            angle,
            direction: Vec2::new(angle.cos(), angle.sin()),
        }
    }

    /// Global coordinate indices the marker depends on.
    pub fn dofs(&self) -> &[usize] {
        match self {
            Marker::Ground { .. } => &[],
            Marker::Rigid { dofs, .. } => dofs,
            Marker::Beam { dofs, xi, .. } => match xi {
                0.0 => &dofs[..4],
                1.0 => &dofs[4..],
                _ => dofs,
            },
        }
    }

    fn beam_coordinates(dofs: &[usize; 8], q: &[f64]) -> Vec8 {
        Vec8::from_fn(|i, _| q[dofs[i]])
    }

    /// Position and direction with their derivatives for the coordinates q.
    pub fn kinematics(&self, q: &[f64]) -> MarkerKinematics {
        match self {
            Marker::Ground {
                position, direction, ..
            } => MarkerKinematics {
                position: *position,
                position_jacobian: MarkerJacobian::zeros(),
                direction: *direction,
                direction_jacobian: MarkerJacobian::zeros(),
            },
            Marker::Rigid { dofs, local, angle } => {
                let theta = q[dofs[2]];
                let arm = rotate(theta, *local);
                let direction = rotate(theta + angle, Vec2::x());
                let mut jp = MarkerJacobian::zeros();
                jp[(0, 0)] = 1.0;
                jp[(1, 1)] = 1.0;
                jp.set_column(2, &perp(arm));
                let mut jd = MarkerJacobian::zeros();
                jd.set_column(2, &perp(direction));
                MarkerKinematics {
                    position: Vec2::new(q[dofs[0]], q[dofs[1]]) + arm,
                    position_jacobian: jp,
                    direction,
                    direction_jacobian: jd,
                }
            }
            Marker::Beam { dofs, xi, shape, .. } => {
                let e = Self::beam_coordinates(dofs, q);
                MarkerKinematics {
                    position: shape.position(&e),
                    position_jacobian: beam_jacobian(&shape.s, *xi),
                    direction: shape.slope(&e),
                    direction_jacobian: beam_jacobian(&shape.sx, *xi),
                }
            }
        }
    }

    /// The local coordinates the direction depends on (a rigid body's θ; on a beam those with a
    /// nonzero weight of S_x at ξ: at a node only its slope).
    pub fn direction_dofs(&self) -> Vec<usize> {
        match self {
            Marker::Ground { .. } => Vec::new(),
            Marker::Rigid { .. } => vec![2],
            Marker::Beam { xi, shape, .. } => active_weights(&shape.sx, *xi)
                .iter()
                .enumerate()
                .filter(|(_, w)| **w != 0.0)
                .flat_map(|(i, _)| [2 * i, 2 * i + 1])
                .collect(),
        }
    }

    /// The local coordinate with a second derivative of the position or the direction (a rigid
    /// body's θ; none on a beam, where both are linear in the coordinates).
    pub fn curved_dof(&self) -> Option<usize> {
        matches!(self, Marker::Rigid { .. }).then_some(2)
    }

    /// Angle of the direction with its gradient for the coordinates q.
    pub fn angle(&self, q: &[f64]) -> MarkerAngle {
        let mut gradient = MarkerGradient::zeros();
        match self {
            Marker::Ground { angle, .. } => MarkerAngle {
                angle: *angle,
                gradient,
            },
            Marker::Rigid { dofs, angle, .. } => {
                gradient[2] = 1.0;
                MarkerAngle {
                    angle: q[dofs[2]] + angle,
                    gradient,
                }
            }
            Marker::Beam {
                dofs,
                xi,
                shape,
                reference_direction,
                reference_angle,
            } => {
                let d = shape.slope(&Self::beam_coordinates(dofs, q));
                MarkerAngle {
                    angle: reference_angle + cross(*reference_direction, d).atan2(reference_direction.dot(&d)),
                    gradient: beam_jacobian(&shape.sx, *xi).transpose() * (perp(d) / d.norm_squared()),
                }
            }
        }
    }

    /// ∂²(μ·p)/∂q² (non-zero only for the rotation of a rigid body's lever arm).
    pub fn position_hessian(&self, q: &[f64], mu: Vec2) -> MarkerHessian {
        let mut h = MarkerHessian::zeros();
        if let Marker::Rigid { dofs, local, .. } = self {
            h[(2, 2)] = -mu.dot(&rotate(q[dofs[2]], *local));
        }
        h
    }

    /// ∂²(ν·d)/∂q² of the direction vector.
    pub fn direction_hessian(&self, q: &[f64], nu: Vec2) -> MarkerHessian {
        let mut h = MarkerHessian::zeros();
        if let Marker::Rigid { dofs, angle, .. } = self {
            h[(2, 2)] = -nu.dot(&rotate(q[dofs[2]] + angle, Vec2::x()));
        }
        h
    }

    /// c · ∂²φ/∂q² of the marker angle.
    pub fn angle_hessian(&self, q: &[f64], c: f64) -> MarkerHessian {
        match self {
            Marker::Beam { dofs, xi, shape, .. } => {
                // ∂(d⊥/|d|²)/∂d = P/|d|² − 2 d⊥ dᵀ/|d|⁴, P = [[0, −1], [1, 0]]
                let d = shape.slope(&Self::beam_coordinates(dofs, q));
                let s = d.norm_squared();
                let p = Matrix2::new(0.0, -1.0, 1.0, 0.0);
                let g = p / s - perp(d) * d.transpose() * (2.0 / (s * s));
                let jd = beam_jacobian(&shape.sx, *xi);
                jd.transpose() * (g * c) * jd
            }
            _ => MarkerHessian::zeros(),
        }
    }

    /// Velocity of the marker point, J_p q̇.
    pub fn velocity(&self, q: &[f64], v: &[f64]) -> Vec2 {
        let k = self.kinematics(q);
        let local_v = MarkerGradient::from_fn(|i, _| self.dofs().get(i).map_or(0.0, |&d| v[d]));
        k.position_jacobian * local_v
    }

    /// Acceleration of the marker point, J_p q̈ + J̇_p q̇.
    pub fn acceleration(&self, q: &[f64], v: &[f64], a: &[f64]) -> Vec2 {
        let k = self.kinematics(q);
        let local_a = MarkerGradient::from_fn(|i, _| self.dofs().get(i).map_or(0.0, |&d| a[d]));
        let mut acc = k.position_jacobian * local_a;
        if let Marker::Rigid { dofs, local, .. } = self {
            let omega = v[dofs[2]];
            acc -= rotate(q[dofs[2]], *local) * (omega * omega);
        }
        acc
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn markers() -> Vec<Marker> {
        vec![
            Marker::Rigid {
                dofs: [0, 1, 2],
                local: Vec2::new(0.3, -0.1),
                angle: 0.4,
            },
            Marker::Beam {
                dofs: [3, 4, 5, 6, 7, 8, 9, 10],
                xi: 0.37,
                shape: HermiteShape::at(0.37, 0.2),
                reference_direction: Vec2::new(0.6, 0.8),
                reference_angle: 0.8f64.atan2(0.6),
            },
        ]
    }

    fn state() -> Vec<f64> {
        vec![0.1, -0.2, 0.7, 0.0, 0.0, 0.9, 0.3, 0.2, 0.05, 0.8, 0.5]
    }

    #[test]
    fn jacobians_and_hessians_match_central_differences() {
        let h = 1e-6;
        let mu = Vec2::new(0.7, -1.3);
        for m in markers() {
            let q = state();
            let (k, a) = (m.kinematics(&q), m.angle(&q));
            for (j, &dof) in m.dofs().iter().enumerate() {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[dof] += h;
                qm[dof] -= h;
                let (kp, km) = (m.kinematics(&qp), m.kinematics(&qm));
                let (ap, am) = (m.angle(&qp), m.angle(&qm));
                let dp = (kp.position - km.position) / (2.0 * h);
                let dd = (kp.direction - km.direction) / (2.0 * h);
                let da = (ap.angle - am.angle) / (2.0 * h);
                assert!((dp - k.position_jacobian.column(j)).amax() < 1e-8);
                assert!((dd - k.direction_jacobian.column(j)).amax() < 1e-8);
                assert!((da - a.gradient[j]).abs() < 1e-8);
                // Hessian columns from differences of the gradients
                let hp = (kp.position_jacobian.transpose() * mu - km.position_jacobian.transpose() * mu) / (2.0 * h);
                let hd = (kp.direction_jacobian.transpose() * mu - km.direction_jacobian.transpose() * mu) / (2.0 * h);
                let ha = (ap.gradient - am.gradient) * (2.5 / (2.0 * h));
                assert!((hp - m.position_hessian(&q, mu).column(j)).amax() < 1e-7);
                assert!((hd - m.direction_hessian(&q, mu).column(j)).amax() < 1e-7);
                assert!((ha - m.angle_hessian(&q, 2.5).column(j)).amax() < 1e-6);
            }
        }
    }

    #[test]
    fn rigid_marker_acceleration_includes_centripetal_term() {
        let m = &markers()[0];
        let q = state();
        let mut v = vec![0.0; q.len()];
        v[2] = 3.0;
        let a = m.acceleration(&q, &v, &vec![0.0; q.len()]);
        let arm = rotate(q[2], Vec2::new(0.3, -0.1));
        assert!((a + arm * 9.0).norm() < 1e-14);
    }
}
