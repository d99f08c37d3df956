//! The sliding joint: a point of the ground or of a rigid body held on a beam's centre line at a
//! free reference arc length s, which is a coordinate of its own (without mass):
//!
//!   Φ = p_m − r(s) = 0,   r(s) = S(ξ(s)) e on the element that holds s,
//!
//! so the reaction λ acts on the marker as −λ and on the beam at s as +λ, and the equation of s,
//! −r_sᵀλ + f_s = 0, makes it normal to the beam (f_s = 0) or carry the friction force. s crosses
//! element boundaries and corners continuously: r(s) is continuous there, and beyond the beam's
//! ends the end elements' cubics are continued. A prescribed s(t) adds the row s − f(t) = 0.
//!
//! Coulomb friction, regularized: the force on the marker along the unit tangent t is
//! F_t = −μ |N| w/√(w² + v_ε²), with N the normal force and w = ṡ |r_s| the sliding speed, so the
//! friction is fully developed once |w| ≫ v_ε and viscous (μ|N|/v_ε per m/s) below it. In the s
//! equation this is f_s = μ |r_s × λ| ρ(w), ρ(w) = w/√(w² + v_ε²) (|r_s × λ| = |N| |r_s|).

use super::constraint::{ConstraintHessian, ConstraintJacobian, LocalDofs};
use super::marker::Marker;
use crate::element::hermite::HermiteShape;
use crate::geometry::BeamGeometry;
use crate::math::{cross, perp, Vec2, Vec8};
use crate::model::Friction;
use crate::time_function::TimeFunction;

impl Friction {
    /// ρ(w) = w/√(w² + v_ε²) and dρ/dw for a sliding speed w [m/s].
    pub fn regularized(&self, w: f64) -> (f64, f64) {
        let v2 = self.regularization_velocity * self.regularization_velocity;
        let root = (w * w + v2).sqrt();
        (w / root, v2 / (root * root * root))
    }
}

/// A sliding joint of the assembled system.
#[derive(Clone, Debug)]
pub struct SlidingJoint {
    /// The point held on the beam (ground or rigid body).
    pub marker: Marker,
    /// Index of the beam.
    pub beam: usize,
    /// The beam's geometry, to find the element and ξ of s.
    pub geometry: BeamGeometry,
    /// The eight coordinates of each element of the beam.
    pub element_dofs: Vec<[usize; 8]>,
    /// Index of the coordinate s [m].
    pub coordinate: usize,
    /// Prescribed s(t) [m], if any.
    pub position: Option<TimeFunction>,
    /// Coulomb friction along the beam, if any.
    pub friction: Option<Friction>,
}

/// Where s lies on the beam: the element, ξ (outside [0, 1] beyond the beam's ends), its shape
/// functions and coordinates.
pub struct SlidingPoint {
    /// Element index.
    pub element: usize,
    /// Local coordinate ξ.
    pub xi: f64,
    /// Shape functions at ξ.
    pub shape: HermiteShape,
    /// The element's coordinates.
    pub e: Vec8,
}

impl SlidingPoint {
    /// r(s) [m].
    pub fn position(&self) -> Vec2 {
        self.shape.position(&self.e)
    }
    /// r_s = ∂r/∂s (the slope, dimensionless).
    pub fn slope(&self) -> Vec2 {
        self.shape.slope(&self.e)
    }
}

impl SlidingJoint {
    /// Rows: the point (2) and the prescribed s (1).
    pub fn rows(&self) -> usize {
        2 + usize::from(self.position.is_some())
    }

    /// The point of the beam at the current s.
    pub fn point(&self, q: &[f64]) -> SlidingPoint {
        let (element, xi) = self.geometry.locate_extended(q[self.coordinate]);
        let dofs = &self.element_dofs[element];
        SlidingPoint {
            element,
            xi,
            shape: HermiteShape::at(xi, self.geometry.element_length(element)),
            e: Vec8::from_fn(|i, _| q[dofs[i]]),
        }
    }

    /// Local coordinates at q: the marker's, s, then the current element's eight.
    pub fn local_dofs(&self, q: &[f64]) -> LocalDofs {
        let (element, _) = self.geometry.locate_extended(q[self.coordinate]);
        let mut d = LocalDofs::from_slice(self.marker.dofs());
        d.push(self.coordinate);
        for &k in &self.element_dofs[element] {
            d.push(k);
        }
        d
    }

    /// Φ and Φ_q over [`Self::local_dofs`].
    pub fn evaluate(&self, q: &[f64], t: f64, phi: &mut [f64], jac: &mut ConstraintJacobian) {
        let k = self.marker.kinematics(q);
        let p = self.point(q);
        let nm = self.marker.dofs().len();
        let gap = k.position - p.position();
        phi[0] = gap.x;
        phi[1] = gap.y;
        let rs = p.slope();
        for c in 0..nm {
            jac[(0, c)] = k.position_jacobian[(0, c)];
            jac[(1, c)] = k.position_jacobian[(1, c)];
        }
        jac[(0, nm)] = -rs.x;
        jac[(1, nm)] = -rs.y;
        for c in 0..8 {
            jac[(c % 2, nm + 1 + c)] = -p.shape.s[c / 2];
        }
        if let Some(f) = &self.position {
            phi[2] = q[self.coordinate] - f.value(t);
            jac[(2, nm)] = 1.0;
        }
    }

    /// Σ λ_i ∇²Φ_i over [`Self::local_dofs`].
    pub fn hessian(&self, q: &[f64], lambda: &[f64]) -> ConstraintHessian {
        let mut h = ConstraintHessian::zeros();
        let mu = Vec2::new(lambda[0], lambda[1]);
        let nm = self.marker.dofs().len();
        let mh = self.marker.position_hessian(q, mu);
        for r in 0..nm {
            for c in 0..nm {
                h[(r, c)] = mh[(r, c)];
            }
        }
        let p = self.point(q);
        h[(nm, nm)] = -mu.dot(&p.shape.second_derivative(&p.e));
        for c in 0..8 {
            let v = -mu[c % 2] * p.shape.sx[c / 2];
            h[(nm, nm + 1 + c)] = v;
            h[(nm + 1 + c, nm)] = v;
        }
        h
    }

    /// Normal force N (along the beam's left normal) and tangential force F_t (along its tangent)
    /// on the marker [N]: the friction force, or the force that drives a prescribed s.
    pub fn forces_on_marker(&self, q: &[f64], lambda: &[f64]) -> (f64, f64) {
        let t = self.point(q).slope().normalize();
        let f = -Vec2::new(lambda[0], lambda[1]);
        (f.dot(&perp(t)), f.dot(&t))
    }

    /// The friction term f_s of the s equation with its derivatives: ∂f_s/∂(local coordinates)
    /// (over [`Self::local_dofs`]), ∂f_s/∂ṡ and ∂f_s/∂λ; None without friction or when s is
    /// prescribed (the drive takes the force along the beam).
    pub fn friction_force(&self, q: &[f64], v: &[f64], lambda: &[f64]) -> Option<FrictionForce> {
        let friction = self.friction.as_ref().filter(|_| self.position.is_none())?;
        let mu = friction.coefficient;
        let p = self.point(q);
        let (rs, rss) = (p.slope(), p.shape.second_derivative(&p.e));
        let l = Vec2::new(lambda[0], lambda[1]);
        let a = cross(rs, l);
        let norm = rs.norm();
        let sdot = v[self.coordinate];
        let (rho, drho) = friction.regularized(sdot * norm);
        let value = mu * a.abs() * rho;
        // ∂f_s/∂r_s, then through r_s = S_x e (∂/∂e) and ∂r_s/∂s = r_ss
        let d_rs = (Vec2::new(l.y, -l.x) * (a.signum() * rho) + rs * (a.abs() * drho * sdot / norm)) * mu;
        let nm = self.marker.dofs().len();
        let mut coordinates = [0.0; 16];
        coordinates[nm] = d_rs.dot(&rss);
        for c in 0..8 {
            coordinates[nm + 1 + c] = d_rs[c % 2] * p.shape.sx[c / 2];
        }
        Some(FrictionForce {
            value,
            coordinates,
            velocity: mu * a.abs() * drho * norm,
            multipliers: perp(rs) * (mu * a.signum() * rho),
        })
    }
}

/// The friction term f_s of a sliding joint's s equation and its derivatives.
pub struct FrictionForce {
    /// f_s [N].
    pub value: f64,
    /// ∂f_s/∂q over the joint's local coordinates.
    pub coordinates: [f64; 16],
    /// ∂f_s/∂ṡ [N·s/m].
    pub velocity: f64,
    /// ∂f_s/∂(λ₀, λ₁).
    pub multipliers: Vec2,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::constraint::MAX_ROWS;

    fn joint(position: Option<TimeFunction>) -> SlidingJoint {
        let geometry = BeamGeometry::new(
            "b",
            &[[0.0, 0.0], [1.0, 0.0], [1.0, 0.6]].map(|p| crate::model::PathPoint::Point(p.into())),
            &crate::model::Elements::Total(4),
        )
        .unwrap();
        let nodes = geometry.start_nodes().len();
        let element_dofs = (0..geometry.elements())
            .map(|el| {
                let [a, b] = geometry.element_nodes(el);
                core::array::from_fn(|k| 4 * if k < 4 { a } else { b } + k % 4)
            })
            .collect();
        SlidingJoint {
            marker: Marker::Rigid {
                dofs: [4 * nodes, 4 * nodes + 1, 4 * nodes + 2],
                local: Vec2::new(0.05, -0.02),
                angle: 0.0,
            },
            beam: 0,
            geometry,
            element_dofs,
            coordinate: 4 * nodes + 3,
            position,
            friction: Some(Friction {
                coefficient: 0.3,
                regularization_velocity: 0.05,
            }),
        }
    }

    /// A deformed L-shaped beam, a body and s in the element `s`.
    fn state(j: &SlidingJoint, s: f64) -> Vec<f64> {
        let mut q: Vec<f64> = j.geometry.start_nodes().iter().flatten().copied().collect();
        for (i, x) in q.iter_mut().enumerate() {
            *x += 0.03 * (1.7 * i as f64).sin();
        }
        q.extend_from_slice(&[0.4, 0.1, 0.3, s]);
        q
    }

    #[test]
    fn jacobian_hessian_and_friction_derivatives_match_central_differences() {
        let lambda = [0.8, -1.3, 0.4];
        for (position, s) in [
            (None, 0.37),
            (Some(TimeFunction::Constant { value: 0.1 }), 1.2),
            (None, -0.05),
        ] {
            let j = joint(position);
            let q = state(&j, s);
            let v: Vec<f64> = (0..q.len()).map(|i| 0.2 * (i as f64).cos()).collect();
            let dofs = j.local_dofs(&q);
            let m = j.rows();
            let (mut phi, mut jac) = ([0.0; MAX_ROWS], ConstraintJacobian::zeros());
            j.evaluate(&q, 0.0, &mut phi, &mut jac);
            let hess = j.hessian(&q, &lambda[..m]);
            let friction = j.friction_force(&q, &v, &lambda);
            let h = 1e-6;
            for (c, &dof) in dofs.iter().enumerate() {
                let (mut qp, mut qm) = (q.clone(), q.clone());
                qp[dof] += h;
                qm[dof] -= h;
                let (mut fp, mut fm) = ([0.0; MAX_ROWS], [0.0; MAX_ROWS]);
                let (mut jp, mut jm) = (ConstraintJacobian::zeros(), ConstraintJacobian::zeros());
                j.evaluate(&qp, 0.0, &mut fp, &mut jp);
                j.evaluate(&qm, 0.0, &mut fm, &mut jm);
                for i in 0..m {
                    assert!(
                        ((fp[i] - fm[i]) / (2.0 * h) - jac[(i, c)]).abs() < 1e-8,
                        "row {i} col {c}"
                    );
                }
                for k in 0..dofs.len() {
                    let fd: f64 = (0..m).map(|i| lambda[i] * (jp[(i, k)] - jm[(i, k)]) / (2.0 * h)).sum();
                    assert!(
                        (fd - hess[(k, c)]).abs() < 1e-7,
                        "hessian ({k},{c}): {fd} vs {}",
                        hess[(k, c)]
                    );
                }
                if let Some(f) = &friction {
                    let d = (j.friction_force(&qp, &v, &lambda).unwrap().value
                        - j.friction_force(&qm, &v, &lambda).unwrap().value)
                        / (2.0 * h);
                    assert!(
                        (d - f.coordinates[c]).abs() < 1e-7,
                        "friction col {c}: {d} vs {}",
                        f.coordinates[c]
                    );
                }
            }
            if let Some(f) = &friction {
                let (mut vp, mut vm) = (v.clone(), v.clone());
                vp[j.coordinate] += h;
                vm[j.coordinate] -= h;
                let d = (j.friction_force(&q, &vp, &lambda).unwrap().value
                    - j.friction_force(&q, &vm, &lambda).unwrap().value)
                    / (2.0 * h);
                assert!((d - f.velocity).abs() < 1e-6);
                for i in 0..2 {
                    let (mut lp, mut lm) = (lambda, lambda);
                    lp[i] += h;
                    lm[i] -= h;
                    let d = (j.friction_force(&q, &v, &lp).unwrap().value
                        - j.friction_force(&q, &v, &lm).unwrap().value)
                        / (2.0 * h);
                    assert!((d - f.multipliers[i]).abs() < 1e-7);
                }
            }
        }
    }

    #[test]
    fn friction_opposes_sliding_and_is_coulomb_when_fully_developed() {
        // the s equation −r_s·λ + f_s = 0 leaves the tangential force F_t = −f_s/|r_s| on the marker
        let j = joint(None);
        let q = state(&j, 0.37);
        let rs = j.point(&q).slope();
        let n = perp(rs.normalize());
        let mut v = vec![0.0; q.len()];
        v[j.coordinate] = 100.0; // ≫ v_ε
                                 // a normal force of 50 N on the marker and the tangential force the s equation allows
        let f_s = |lambda: [f64; 2]| j.friction_force(&q, &v, &lambda).unwrap().value;
        let normal = -n * 50.0;
        let tangential = rs.normalize() * (f_s([normal.x, normal.y]) / rs.norm());
        let lambda = normal + tangential;
        let (normal_force, friction) = j.forces_on_marker(&q, &[lambda.x, lambda.y]);
        assert!((normal_force - 50.0).abs() < 1e-9);
        assert!((friction + 0.3 * 50.0).abs() < 1e-3, "{friction}");
    }
}
