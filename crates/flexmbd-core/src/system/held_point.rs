//! A point of a spatial beam held by the ground: at a fixed point p₀ (a spherical joint, three
//! rows) and, in a cable clamp, with its tangent along the fixed direction d₀ (two rows more; its
//! stretch stays free, and the cable has no twist to hold):
//! Φ = [r − p₀; e₁·r′; e₂·r′] = 0 with e₁, e₂ ⊥ d₀, linear in the coordinates.

use super::constraint::ConstraintJacobian;
use super::spatial_beam::BeamPoint;
use crate::math::Vec3;

/// A beam point held at a ground point, and its tangent along a ground direction in a clamp.
#[derive(Clone, Debug)]
pub struct HeldPoint {
    /// The held point.
    pub point: BeamPoint,
    /// Where it is held, p₀ [m].
    pub position: Vec3,
    /// Unit vectors e₁, e₂ normal to the held direction d₀ and to each other (None: a pin).
    pub normals: Option<[Vec3; 2]>,
}

impl HeldPoint {
    /// The point held at `position`, its tangent also along `direction` if given (any length > 0).
    pub fn new(point: BeamPoint, position: Vec3, direction: Option<Vec3>) -> Self {
        let normals = direction.map(|d| {
            let d = d.normalize();
            // the axis least aligned with d gives a well-conditioned first normal
            let k = d.iamin();
            let e1 = d.cross(&Vec3::ith(k, 1.0)).normalize();
            [e1, d.cross(&e1)]
        });
        HeldPoint {
            point,
            position,
            normals,
        }
    }

    /// Number of rows: 3 for a pin, 5 for a clamp.
    pub fn rows(&self) -> usize {
        if self.normals.is_some() {
            5
        } else {
            3
        }
    }

    /// Φ and its (constant) Jacobian over the point's coordinates [`BeamPoint::dofs`].
    pub fn evaluate(&self, q: &[f64], phi: &mut [f64], jac: &mut ConstraintJacobian) {
        let gap = self.point.position(q) - self.position;
        phi[..3].copy_from_slice(gap.as_slice());
        for (i, w) in self.point.position_weights().iter().enumerate() {
            for k in 0..3 {
                jac[(k, 3 * i + k)] = *w;
            }
        }
        if let Some(normals) = &self.normals {
            let slope = self.point.slope(q);
            for (m, e) in normals.iter().enumerate() {
                phi[3 + m] = e.dot(&slope);
                for (i, w) in self.point.slope_weights().iter().enumerate() {
                    for k in 0..3 {
                        jac[(3 + m, 3 * i + k)] = w * e[k];
                    }
                }
            }
        }
    }

    /// The force F = −λ₀…₂ [N] and the moment M = r′ × g [N·m], g = −(λ₃e₁ + λ₄e₂), the ground
    /// applies to the beam at the point: [F, M].
    pub fn reaction(&self, q: &[f64], lambda: &[f64]) -> [f64; 6] {
        let mut out = [-lambda[0], -lambda[1], -lambda[2], 0.0, 0.0, 0.0];
        if let Some([e1, e2]) = &self.normals {
            let g = -(e1 * lambda[3] + e2 * lambda[4]);
            out[3..].copy_from_slice(self.point.slope(q).cross(&g).as_slice());
        }
        out
    }
}
