//! The sliding joint: a point of the ground or of a rigid body held on a beam's centre line at a
//! free reference arc length s, which is a coordinate of its own (without mass), in a plane or in
//! space (D = 2 or 3 rows of the point; the vectors below are 3-vectors, z = 0 in a plane):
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
//! equation this is f_s = μ |r_s × λ| ρ(w), ρ(w) = w/√(w² + v_ε²) (|r_s × λ| = |N| |r_s|), with
//! ∂|a|/∂r_s = λ × â and ∂|a|/∂λ = â × r_s for a = r_s × λ, â = a/|a| (in a plane (0, 0, ±1)).

use super::constraint::{ConstraintHessian, ConstraintJacobian, LocalDofs};
use super::marker::Marker;
use super::spatial_marker::Term;
use crate::element::hermite::HermiteShape;
use crate::geometry::BeamGeometry;
use crate::math::{Vec2, Vec3};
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

/// The point a sliding joint holds: of the ground or of a rigid body, in a plane or in space.
#[derive(Clone, Debug)]
pub enum HeldPoint {
    /// A planar marker.
    Planar(Marker),
    /// A spatial marker's point, a term of its coordinates `dofs`.
    Spatial {
        /// x + A(p)ū or a fixed point.
        point: Box<Term>,
        /// Its marker's coordinates.
        dofs: Vec<usize>,
    },
}

impl HeldPoint {
    /// Global indices of its coordinates.
    pub fn dofs(&self) -> &[usize] {
        match self {
            HeldPoint::Planar(m) => m.dofs(),
            HeldPoint::Spatial { dofs, .. } => dofs,
        }
    }

    /// Its position [m] (z = 0 in a plane).
    pub fn position(&self, q: &[f64]) -> Vec3 {
        match self {
            HeldPoint::Planar(m) => lift(m.kinematics(q).position),
            HeldPoint::Spatial { point, .. } => point.value(q),
        }
    }

    /// Its Jacobian into the first D rows of `jac`, from column 0.
    fn add_jacobian(&self, q: &[f64], jac: &mut ConstraintJacobian) {
        match self {
            HeldPoint::Planar(m) => {
                let k = m.kinematics(q);
                for c in 0..m.dofs().len() {
                    jac[(0, c)] += k.position_jacobian[(0, c)];
                    jac[(1, c)] += k.position_jacobian[(1, c)];
                }
            }
            HeldPoint::Spatial { point, .. } => point.add_jacobian(q, jac, 0, 0, 1.0),
        }
    }

    /// ∇²(μ·p) into `h`, from column 0.
    fn add_hessian(&self, q: &[f64], mu: &Vec3, h: &mut ConstraintHessian) {
        match self {
            HeldPoint::Planar(m) => {
                let mh = m.position_hessian(q, mu.xy());
                let n = m.dofs().len();
                for r in 0..n {
                    for c in 0..n {
                        h[(r, c)] += mh[(r, c)];
                    }
                }
            }
            HeldPoint::Spatial { point, .. } => point.add_hessian(mu, h, 0, 1.0),
        }
    }
}

/// A planar vector in space (z = 0).
fn lift(v: Vec2) -> Vec3 {
    Vec3::new(v.x, v.y, 0.0)
}

/// A sliding joint of the assembled system.
#[derive(Clone, Debug)]
pub struct SlidingJoint {
    /// The point held on the beam (ground or rigid body).
    pub held: HeldPoint,
    /// Index of the beam (among the planar or the spatial beams).
    pub beam: usize,
    /// The beam's geometry, to find the element and ξ of s.
    pub geometry: BeamGeometry,
    /// The 4D coordinates of each element of the beam.
    pub element_dofs: Vec<Vec<usize>>,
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
    /// The element's four nodal vectors (z = 0 in a plane).
    pub e: [Vec3; 4],
}

impl SlidingPoint {
    /// Σ_i w_i e_i.
    fn combine(&self, w: &[f64; 4]) -> Vec3 {
        self.e[0] * w[0] + self.e[1] * w[1] + self.e[2] * w[2] + self.e[3] * w[3]
    }
    /// r(s) [m].
    pub fn position(&self) -> Vec3 {
        self.combine(&self.shape.s)
    }
    /// r_s = ∂r/∂s (the slope, dimensionless).
    pub fn slope(&self) -> Vec3 {
        self.combine(&self.shape.sx)
    }
    /// r_ss [1/m].
    pub fn second_derivative(&self) -> Vec3 {
        self.combine(&self.shape.sxx)
    }
}

impl SlidingJoint {
    /// Rows of the point held: D = 2 or 3.
    pub fn dimension(&self) -> usize {
        self.element_dofs[0].len() / 4
    }

    /// Rows: the point (D) and the prescribed s (1).
    pub fn rows(&self) -> usize {
        self.dimension() + usize::from(self.position.is_some())
    }

    /// The point of the beam at the current s.
    pub fn point(&self, q: &[f64]) -> SlidingPoint {
        let (element, xi) = self.geometry.locate_extended(q[self.coordinate]);
        let (dofs, d) = (&self.element_dofs[element], self.dimension());
        SlidingPoint {
            element,
            xi,
            shape: HermiteShape::at(xi, self.geometry.element_length(element)),
            e: core::array::from_fn(|k| Vec3::from_fn(|i, _| if i < d { q[dofs[d * k + i]] } else { 0.0 })),
        }
    }

    /// Local coordinates at q: the marker's, s, then the current element's 4D.
    pub fn local_dofs(&self, q: &[f64]) -> LocalDofs {
        let (element, _) = self.geometry.locate_extended(q[self.coordinate]);
        let mut d = LocalDofs::from_slice(self.held.dofs());
        d.push(self.coordinate);
        for &k in &self.element_dofs[element] {
            d.push(k);
        }
        d
    }

    /// Φ and Φ_q over [`Self::local_dofs`].
    pub fn evaluate(&self, q: &[f64], t: f64, phi: &mut [f64], jac: &mut ConstraintJacobian) {
        let p = self.point(q);
        let (nm, d) = (self.held.dofs().len(), self.dimension());
        let gap = self.held.position(q) - p.position();
        phi[..d].copy_from_slice(&gap.as_slice()[..d]);
        self.held.add_jacobian(q, jac);
        let rs = p.slope();
        for k in 0..d {
            jac[(k, nm)] = -rs[k];
        }
        for c in 0..4 * d {
            jac[(c % d, nm + 1 + c)] = -p.shape.s[c / d];
        }
        if let Some(f) = &self.position {
            phi[d] = q[self.coordinate] - f.value(t);
            jac[(d, nm)] = 1.0;
        }
    }

    /// The multipliers of the point's rows as a vector (z = 0 in a plane).
    fn point_multipliers(&self, lambda: &[f64]) -> Vec3 {
        Vec3::from_fn(|i, _| if i < self.dimension() { lambda[i] } else { 0.0 })
    }

    /// Σ λ_i ∇²Φ_i over [`Self::local_dofs`].
    pub fn hessian(&self, q: &[f64], lambda: &[f64]) -> ConstraintHessian {
        let mut h = ConstraintHessian::zeros();
        let mu = self.point_multipliers(lambda);
        let (nm, d) = (self.held.dofs().len(), self.dimension());
        self.held.add_hessian(q, &mu, &mut h);
        let p = self.point(q);
        h[(nm, nm)] = -mu.dot(&p.second_derivative());
        for c in 0..4 * d {
            let v = -mu[c % d] * p.shape.sx[c / d];
            h[(nm, nm + 1 + c)] = v;
            h[(nm + 1 + c, nm)] = v;
        }
        h
    }

    /// The force −λ [N] the beam applies to the marker, its normal part N (in a plane along the
    /// beam's left normal, signed; in space its size) and its tangential part F_t (along the
    /// tangent): the friction force, or the force that drives a prescribed s.
    pub fn forces_on_marker(&self, q: &[f64], lambda: &[f64]) -> (f64, f64) {
        let t = self.point(q).slope().normalize();
        let f = -self.point_multipliers(lambda);
        let tangential = f.dot(&t);
        let normal = if self.dimension() == 2 {
            f.dot(&Vec3::z().cross(&t))
        } else {
            (f - t * tangential).norm()
        };
        (normal, tangential)
    }

    /// The friction term f_s of the s equation with its derivatives: ∂f_s/∂(local coordinates)
    /// (over [`Self::local_dofs`]), ∂f_s/∂ṡ and ∂f_s/∂λ; None without friction or when s is
    /// prescribed (the drive takes the force along the beam).
    pub fn friction_force(&self, q: &[f64], v: &[f64], lambda: &[f64]) -> Option<FrictionForce> {
        let friction = self.friction.as_ref().filter(|_| self.position.is_none())?;
        let mu = friction.coefficient;
        let p = self.point(q);
        let (rs, rss) = (p.slope(), p.second_derivative());
        let l = self.point_multipliers(lambda);
        let a = rs.cross(&l);
        let size = a.norm();
        // â: in a plane (0, 0, ±1), the sign of the planar cross product
        let unit = if self.dimension() == 2 {
            Vec3::new(0.0, 0.0, a.z.signum())
        } else if size > 0.0 {
            a / size
        } else {
            Vec3::zeros()
        };
        let norm = rs.norm();
        let sdot = v[self.coordinate];
        let (rho, drho) = friction.regularized(sdot * norm);
        let value = mu * size * rho;
        // ∂f_s/∂r_s, then through r_s = S_x e (∂/∂e) and ∂r_s/∂s = r_ss
        let d_rs = (l.cross(&unit) * rho + rs * (size * drho * sdot / norm)) * mu;
        let (nm, d) = (self.held.dofs().len(), self.dimension());
        let mut coordinates = [0.0; MAX_COLUMNS];
        coordinates[nm] = d_rs.dot(&rss);
        for c in 0..4 * d {
            coordinates[nm + 1 + c] = d_rs[c % d] * p.shape.sx[c / d];
        }
        Some(FrictionForce {
            value,
            coordinates,
            velocity: mu * size * drho * norm,
            multipliers: unit.cross(&rs) * (mu * rho),
        })
    }
}

/// The most local coordinates of a sliding joint: a spatial body's 7, s and an element's 12.
const MAX_COLUMNS: usize = 20;

/// The friction term f_s of a sliding joint's s equation and its derivatives.
pub struct FrictionForce {
    /// f_s [N].
    pub value: f64,
    /// ∂f_s/∂q over the joint's local coordinates.
    pub coordinates: [f64; MAX_COLUMNS],
    /// ∂f_s/∂ṡ [N·s/m].
    pub velocity: f64,
    /// ∂f_s/∂λ of the point's rows (z = 0 in a plane).
    pub multipliers: Vec3,
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::system::constraint::MAX_ROWS;

    /// A sliding joint on a beam of four elements: in a plane an L-shaped one holding a body's
    /// point, in space a straight one (deformed by [`state`]) holding a turned body's point.
    fn joint(position: Option<TimeFunction>, spatial: bool) -> SlidingJoint {
        let corner = if spatial { [1.6, 0.0] } else { [1.0, 0.0] };
        let points = if spatial {
            vec![[0.0, 0.0], corner]
        } else {
            vec![[0.0, 0.0], corner, [1.0, 0.6]]
        };
        let geometry = BeamGeometry::new(
            "b",
            &points
                .iter()
                .map(|&p| crate::model::PathPoint::Point(p.into()))
                .collect::<Vec<_>>(),
            &crate::model::Elements::Total(4),
        )
        .unwrap();
        let (nodes, per_node) = (geometry.nodes(), if spatial { 6 } else { 4 });
        let element_dofs = (0..geometry.elements())
            .map(|el| {
                let [a, b] = geometry.element_nodes(el);
                (0..2 * per_node)
                    .map(|k| per_node * if k < per_node { a } else { b } + k % per_node)
                    .collect()
            })
            .collect();
        let first = per_node * nodes;
        let held = if spatial {
            let body = crate::system::spatial_marker::SpatialMarker::Body {
                first_dof: first,
                local: Vec3::new(0.05, -0.02, 0.1),
                frame: nalgebra::Matrix3::identity(),
            };
            HeldPoint::Spatial {
                point: Box::new(body.point()),
                dofs: body.dofs(),
            }
        } else {
            HeldPoint::Planar(Marker::Rigid {
                dofs: [first, first + 1, first + 2],
                local: Vec2::new(0.05, -0.02),
                angle: 0.0,
            })
        };
        SlidingJoint {
            coordinate: first + held.dofs().len(),
            held,
            beam: 0,
            geometry,
            element_dofs,
            position,
            friction: Some(Friction {
                coefficient: 0.3,
                regularization_velocity: 0.05,
            }),
        }
    }

    /// The beam's coordinates deformed from its start, a body's (a spatial body's turned) and s.
    fn state(j: &SlidingJoint, s: f64) -> Vec<f64> {
        let per_node = 2 * j.dimension();
        let mut q: Vec<f64> = j
            .geometry
            .start_nodes()
            .iter()
            .flat_map(|n| {
                if per_node == 4 {
                    n.to_vec()
                } else {
                    vec![n[0], n[1], 0.0, n[2], n[3], 0.0]
                }
            })
            .collect();
        for (i, x) in q.iter_mut().enumerate() {
            *x += 0.03 * (1.7 * i as f64).sin();
        }
        if per_node == 4 {
            q.extend_from_slice(&[0.4, 0.1, 0.3]);
        } else {
            let p = nalgebra::Vector4::new(0.8, 0.3, -0.4, 0.2).normalize();
            q.extend_from_slice(&[0.4, 0.1, -0.2, p[0], p[1], p[2], p[3]]);
        }
        q.push(s);
        q
    }

    #[test]
    fn jacobian_hessian_and_friction_derivatives_match_central_differences() {
        let lambda = [0.8, -1.3, 0.4, 0.6];
        for (position, s, spatial) in [
            (None, 0.37, false),
            (Some(TimeFunction::Constant { value: 0.1 }), 1.2, false),
            (None, -0.05, false),
            (None, 0.53, true),
            (Some(TimeFunction::Constant { value: 0.1 }), 1.1, true),
            (None, 1.65, true),
        ] {
            let j = joint(position, spatial);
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
                        "row {i} col {c} spatial {spatial} s {s}: {} vs {}",
                        (fp[i] - fm[i]) / (2.0 * h),
                        jac[(i, c)]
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
                for i in 0..j.dimension() {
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
        let j = joint(None, false);
        let q = state(&j, 0.37);
        let rs = j.point(&q).slope().xy();
        let n = crate::math::perp(rs.normalize());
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
