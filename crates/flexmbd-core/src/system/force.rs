//! Applied loads and spring–dampers as generalized forces with their derivatives.

use super::constraint::MAX_LOCAL;
use super::marker::{Marker, MarkerHessian, MarkerKinematics};
use crate::element::hermite::HermiteShape;
use crate::geometry::BeamGeometry;
use crate::math::{perp, rotate, Vec2, Vec3, Vec8};
use crate::system::constraint::ConstraintJacobian;
use crate::system::spatial_body::{parameters_at, quadratic_forms};
use crate::system::spatial_marker::{Product, Term};
use crate::time_function::TimeFunction;
use nalgebra::{Matrix3x4, Matrix4, SMatrix, SVector, Vector4};
use std::f64::consts::PI;
use std::ops::AddAssign;

/// A vector over the local coordinates of a load or spring (at most [`MAX_LOCAL`]).
pub type LocalVector = SVector<f64, MAX_LOCAL>;
/// A matrix over the local coordinates of a load or spring.
pub type LocalMatrix = SMatrix<f64, MAX_LOCAL, MAX_LOCAL>;

/// The generalized force of an external load.
#[derive(Clone, Debug)]
pub enum LoadKind {
    /// Q = J_pᵀ F, F = f(t) F₀ (global) or f(t) A(φ) F₀ (follower, marker frame).
    Force(PointForce),
    /// Q = f(t) M₀ ∂φ/∂q.
    Moment {
        /// Point of application.
        marker: Marker,
        /// Moment M₀ about e_z [N·m].
        moment: f64,
        /// Time scale factor f(t).
        function: TimeFunction,
    },
    /// Q = S(ξ(t))ᵀ f(t) F₀ on the element holding the moving point s(t).
    Moving(MovingForce),
    /// A force F₀ at a point of a spatial rigid body and a torque n₀ on it, both scaled by f(t).
    /// Fixed in space: Q_x = F, Q_p = (∂(A(p)ū)/∂p)ᵀ F + 2G(p)ᵀn = 2Σ_k F_k Q_k p + 2N(n) p, with
    /// the point's quadratic forms Q_k (`spatial_body::quadratic_forms`) and G(p)ᵀn = N(n)p,
    /// N(n) = [[0, −nᵀ], [n, [n]×]]; its tangent is 2Σ_k F_k Q_k + 2N(n) on p. Following the
    /// body (F̄, n̄ in its frame): Q_x = A(p)F̄ = (pᵀQ_k(F̄)p)_k and Q_p = 2Ḡ(p)ᵀ(ū × F̄ + n̄) =
    /// 2N̄ p, N̄(n) = [[0, −nᵀ], [n, −[n]×]]; its tangent 2Q_k(F̄)p on (x, p), 2N̄ on p.
    SpatialBody {
        /// The body's first coordinate (x, then p).
        first_dof: usize,
        /// The quadratic forms of the point ū in the body frame.
        forms: Box<[Matrix4<f64>; 3]>,
        /// Force F₀ [N], global frame, or F̄ in the body frame if it follows.
        force: Vec3,
        /// Torque n₀ [N·m], global frame, or ū × F̄ + n̄ in the body frame if it follows.
        torque: Vec3,
        /// Whether the force and torque turn with the body.
        follower: bool,
        /// Time scale factor f(t).
        function: TimeFunction,
    },
    /// A constant generalized force pattern scaled by f(t) (distributed beam loads; in a spatial
    /// model also point forces, fixed in space).
    Pattern {
        /// Generalized force at f = 1 as (coordinate index, value) pairs (N on positions, N·m on slopes).
        entries: Vec<(usize, f64)>,
        /// Where on a beam it acts, for the section forces from equilibrium.
        place: LoadPlace,
        /// Time scale factor f(t).
        function: TimeFunction,
    },
}

/// Where on a beam a pattern load acts; beams are the model's planar or its spatial ones.
#[derive(Clone, Copy, Debug)]
pub enum LoadPlace {
    /// Spread along beam `beam` at `load` per unit reference length at f = 1, global frame [N/m]
    /// (z = 0 in a plane).
    Along {
        /// Index of the beam.
        beam: usize,
        /// Load per unit reference length [N/m].
        load: Vec3,
    },
    /// At the point (element, ξ) of beam `beam` (its pattern the point's generalized force).
    At {
        /// Index of the beam.
        beam: usize,
        /// Element and local coordinate ξ.
        point: (usize, f64),
    },
}

/// A point force F₀ [N] at a marker, scaled by f(t); a follower force turns with the marker.
#[derive(Clone, Debug)]
pub struct PointForce {
    /// Point of application.
    pub marker: Marker,
    /// Force F₀ [N], global or in the marker's frame for a follower.
    pub force: Vec2,
    /// Whether the force turns with the marker.
    pub follower: bool,
    /// Time scale factor f(t).
    pub function: TimeFunction,
}

/// A force F₀ [N] (global frame) applied at reference arc length s(t) of a beam, scaled by f(t).
#[derive(Clone, Debug)]
pub struct MovingForce {
    /// Index of the beam.
    pub beam: usize,
    /// The beam's geometry, to find the element and ξ of s(t).
    pub geometry: BeamGeometry,
    /// The eight coordinates of each element of the beam.
    pub element_dofs: Vec<[usize; 8]>,
    /// Force F₀ [N].
    pub force: Vec2,
    /// Arc length s(t) [m].
    pub position: TimeFunction,
    /// Time scale factor f(t).
    pub function: TimeFunction,
}

impl MovingForce {
    /// The element and ξ of the point s(t) and the element's generalized force s·S(ξ)ᵀ f(t) F₀;
    /// None while the point is off the beam.
    pub fn element_force(&self, t: f64, s: f64) -> Option<(usize, f64, Vec8)> {
        let (element, xi) = self.geometry.locate(self.position.value(t))?;
        let shape = HermiteShape::at(xi, self.geometry.element_length(element));
        let f = self.force * (s * self.function.value(t));
        Some((element, xi, Vec8::from_fn(|i, _| shape.s[i / 2] * f[i % 2])))
    }
}

impl PointForce {
    /// Marker kinematics and the force vector s·f(t)·F₀ (rotated by the marker angle for a follower).
    fn evaluate(&self, q: &[f64], t: f64, s: f64) -> (MarkerKinematics, Vec2) {
        let k = self.marker.kinematics(q);
        let f = if self.follower {
            rotate(self.marker.angle(q).angle, self.force)
        } else {
            self.force
        };
        (k, f * (s * self.function.value(t)))
    }
}

/// An external load of the assembled system.
#[derive(Clone, Debug)]
pub struct Load {
    /// Name of the load.
    pub name: String,
    /// Its generalized force.
    pub kind: LoadKind,
    /// Local → global coordinate indices of the state-dependent part.
    pub dofs: Vec<usize>,
}

impl LoadKind {
    /// Adds the generalized force s·Q(q, t) to `out` (global vector).
    pub fn add_force(&self, q: &[f64], t: f64, s: f64, out: &mut [f64]) {
        match self {
            LoadKind::Force(p) => {
                let (k, f) = p.evaluate(q, t, s);
                let g = k.position_jacobian.transpose() * f;
                for (i, &d) in p.marker.dofs().iter().enumerate() {
                    out[d] += g[i];
                }
            }
            LoadKind::Moment {
                marker,
                moment,
                function,
            } => {
                let gradient = marker.angle(q).gradient;
                let m = moment * s * function.value(t);
                for (i, &d) in marker.dofs().iter().enumerate() {
                    out[d] += m * gradient[i];
                }
            }
            LoadKind::Moving(m) => {
                if let Some((element, _, force)) = m.element_force(t, s) {
                    for (&d, v) in m.element_dofs[element].iter().zip(force.iter()) {
                        out[d] += v;
                    }
                }
            }
            LoadKind::Pattern { entries, function, .. } => {
                let f = s * function.value(t);
                for &(d, v) in entries {
                    out[d] += f * v;
                }
            }
            LoadKind::SpatialBody { first_dof, .. } => {
                let p = parameters_at(q, *first_dof);
                let (f, on_p, _) = self.body_wrench(&p, t, s);
                let g = on_p * p;
                for k in 0..3 {
                    out[first_dof + k] += f[k];
                }
                for k in 0..4 {
                    out[first_dof + 3 + k] += g[k];
                }
            }
        }
    }

    /// A spatial body's load at its parameters p: (s·Q_x, the matrix ∂(s·Q_p)/∂p with
    /// Q_p = it·p, ∂(s·Q_x)/∂p).
    fn body_wrench(&self, p: &Vector4<f64>, t: f64, s: f64) -> (Vec3, Matrix4<f64>, Matrix3x4<f64>) {
        let LoadKind::SpatialBody {
            forms,
            force,
            torque,
            follower,
            function,
            ..
        } = self
        else {
            unreachable!("a spatial body's load")
        };
        let scale = s * function.value(t);
        let (f, n) = (force * scale, torque * scale);
        let mut m = Matrix4::zeros();
        m.fixed_view_mut::<1, 3>(0, 1).add_assign(&(-n.transpose() * 2.0));
        m.fixed_view_mut::<3, 1>(1, 0).add_assign(&(n * 2.0));
        if *follower {
            // A(p)F̄ = (pᵀQ_k(F̄)p)_k; 2N̄(n̄)
            let turned = quadratic_forms(&f);
            m.fixed_view_mut::<3, 3>(1, 1).add_assign(&(-n.cross_matrix() * 2.0));
            let rows = Matrix3x4::from_fn(|k, j| 2.0 * (turned[k] * p)[j]);
            (Vec3::from_fn(|k, _| p.dot(&(turned[k] * p))), m, rows)
        } else {
            // 2Σ_k F_k Q_k + 2N(n): G(p)ᵀn = N(n)p
            m += (forms[0] * f.x + forms[1] * f.y + forms[2] * f.z) * 2.0;
            m.fixed_view_mut::<3, 3>(1, 1).add_assign(&(n.cross_matrix() * 2.0));
            (f, m, Matrix3x4::zeros())
        }
    }

    /// ∂(s·Q)/∂q over the local coordinates (zero for patterns).
    pub fn stiffness(&self, q: &[f64], t: f64, s: f64) -> MarkerHessian {
        match self {
            LoadKind::Force(p) => {
                let (k, f) = p.evaluate(q, t, s);
                let mut h = p.marker.position_hessian(q, f);
                if p.follower {
                    h += k.position_jacobian.transpose() * perp(f) * p.marker.angle(q).gradient.transpose();
                }
                h
            }
            LoadKind::Moment {
                marker,
                moment,
                function,
            } => marker.angle_hessian(q, moment * s * function.value(t)),
            LoadKind::Moving(_) | LoadKind::Pattern { .. } => MarkerHessian::zeros(),
            LoadKind::SpatialBody { first_dof, .. } => {
                let (_, on_p, on_x) = self.body_wrench(&parameters_at(q, *first_dof), t, s);
                let mut h = MarkerHessian::zeros();
                h.fixed_view_mut::<4, 4>(3, 3).copy_from(&on_p);
                h.fixed_view_mut::<3, 4>(0, 3).copy_from(&on_x);
                h
            }
        }
    }

    /// Whether Q depends on q (and so contributes to the iteration matrix).
    pub fn depends_on_state(&self) -> bool {
        match self {
            LoadKind::Force(p) => p.follower || matches!(p.marker, Marker::Rigid { .. }),
            LoadKind::Moment { marker, .. } => matches!(marker, Marker::Beam { .. }),
            LoadKind::Moving(_) | LoadKind::Pattern { .. } => false,
            LoadKind::SpatialBody { .. } => true,
        }
    }
}

/// The law of a spring–damper.
#[derive(Clone, Debug)]
pub enum SpringKind {
    /// Axial: force k (L − L₀) + c L̇ along the line from a's point to b's; with `tension_only`
    /// max(0, k (L − L₀) + c L̇) while L > L₀ and none while slack.
    Translational {
        /// First end.
        a: Marker,
        /// Second end.
        b: Marker,
        /// Stiffness k [N/m].
        stiffness: f64,
        /// Damping c [N·s/m].
        damping: f64,
        /// Rest length L₀ [m].
        rest_length: f64,
        /// Whether it only pulls.
        tension_only: bool,
    },
    /// Axial between two points of a spatial model (ground, body or beam points): the same law
    /// along the line from a's point to b's in space.
    Spatial {
        /// a's point and b's, as terms of their markers' coordinates (a's local columns first).
        ends: Box<[Term; 2]>,
        /// Number of a's local columns.
        split: usize,
        /// Stiffness k [N/m].
        stiffness: f64,
        /// Damping c [N·s/m].
        damping: f64,
        /// Rest length L₀ [m].
        rest_length: f64,
        /// Whether it only pulls.
        tension_only: bool,
    },
    /// Torsional between two frames of a spatial model (bodies or the ground): moment
    /// k Δ + c φ̇ about a's z axis, φ = atan2(y_a·x_b, x_a·x_b) the angle b has turned from a
    /// about it (x_b the vector of b that was x_a at the start) and Δ = φ − φ₀ within ±π.
    SpatialTorsion {
        /// (x_a, x_b) and (y_a, x_b), as terms of their markers' coordinates (a's local columns
        /// first).
        pairs: Box<[[Term; 2]; 2]>,
        /// Number of a's local columns.
        split: usize,
        /// Stiffness k [N·m/rad].
        stiffness: f64,
        /// Damping c [N·m·s/rad].
        damping: f64,
        /// Rest angle φ₀ [rad].
        rest_angle: f64,
    },
    /// Torsional: moment k (φ_b − φ_a − φ₀) + c (φ̇_b − φ̇_a).
    Rotational {
        /// First end.
        a: Marker,
        /// Second end.
        b: Marker,
        /// Stiffness k [N·m/rad].
        stiffness: f64,
        /// Damping c [N·m·s/rad].
        damping: f64,
        /// Rest angle φ₀ [rad].
        rest_angle: f64,
    },
}

/// A spring–damper of the assembled system.
#[derive(Clone, Debug)]
pub struct Spring {
    /// Name of the spring.
    pub name: String,
    /// Its law.
    pub kind: SpringKind,
    /// Local → global coordinate indices (marker a's, then marker b's).
    pub dofs: Vec<usize>,
}

/// Internal force of a spring–damper over its local coordinates, with its energy terms.
pub struct SpringForce {
    /// Internal force f (N on positions, N·m on slopes and angles).
    pub force: LocalVector,
    /// Potential energy V = ½ k Δ² [J], Δ the stretch L − L₀ or twist φ_b − φ_a − φ₀.
    pub potential: f64,
    /// Power dissipated by the damper c Δ̇² [W].
    pub dissipation_power: f64,
}

/// Derivatives of a spring–damper's internal force over its local coordinates.
pub struct SpringTangents {
    /// Stiffness ∂f/∂q, without the damping force's dependence on q.
    pub stiffness: LocalMatrix,
    /// Damping matrix ∂f/∂q̇.
    pub damping: LocalMatrix,
}

fn local_velocity(dofs: &[usize], v: &[f64]) -> LocalVector {
    LocalVector::from_fn(|i, _| dofs.get(i).map_or(0.0, |&d| v[d]))
}

fn add_marker_block(m: &mut LocalMatrix, block: &MarkerHessian, n: usize, offset: usize, scale: f64) {
    for r in 0..n {
        for c in 0..n {
            m[(offset + r, offset + c)] += scale * block[(r, c)];
        }
    }
}

impl SpringKind {
    /// (k, c, L₀, tension only) of an axial spring (planar or spatial); zeros for a torsion spring.
    fn axial_law(&self) -> (f64, f64, f64, bool) {
        match self {
            SpringKind::Translational {
                stiffness,
                damping,
                rest_length,
                tension_only,
                ..
            }
            | SpringKind::Spatial {
                stiffness,
                damping,
                rest_length,
                tension_only,
                ..
            } => (*stiffness, *damping, *rest_length, *tension_only),
            SpringKind::Rotational { .. } | SpringKind::SpatialTorsion { .. } => (0.0, 0.0, 0.0, false),
        }
    }
}

/// A translational spring at (q, q̇) in D dimensions: the Jacobian J = ∂(p_b − p_a)/∂q, the unit
/// vector u along p_b − p_a, its length L, the rate J q̇ and the law's parts, f = k (L − L₀) + c L̇.
struct Axial<const D: usize> {
    j: SMatrix<f64, D, MAX_LOCAL>,
    u: SVector<f64, D>,
    length: f64,
    gap_rate: SVector<f64, D>,
    stretch: f64,
    rate: f64,
    force: f64,
    /// A tension-only spring that is slack, or pushed by its damping while it shortens: no force,
    /// and the elastic energy it still holds (L > L₀) is released as the damping's work.
    slack: bool,
}

impl<const D: usize> Axial<D> {
    /// The spring with `law` (k, c, L₀, tension only) of the gap p_b − p_a with Jacobian j at the
    /// local velocities; None for coincident points (no defined direction, no force).
    fn new(
        gap: SVector<f64, D>,
        j: SMatrix<f64, D, MAX_LOCAL>,
        velocity: &LocalVector,
        (stiffness, damping, rest_length, tension_only): (f64, f64, f64, bool),
    ) -> Option<Self> {
        let length = gap.norm();
        if length <= f64::EPSILON * (1.0 + rest_length) {
            return None;
        }
        let u = gap / length;
        let gap_rate = j * velocity;
        let stretch = length - rest_length;
        let rate = u.dot(&gap_rate);
        let force = stiffness * stretch + damping * rate;
        Some(Axial {
            j,
            u,
            length,
            gap_rate,
            stretch,
            rate,
            force,
            slack: tension_only && (stretch <= 0.0 || force <= 0.0),
        })
    }

    /// Its internal force Jᵀu f, potential ½k(L − L₀)² and the damper's power (k, c), for
    /// [`Spring::force`].
    fn apply(&self, stiffness: f64, damping: f64, out: &mut SpringForce) {
        if !self.slack {
            out.force = self.j.transpose() * (self.u * self.force);
            out.potential = 0.5 * stiffness * self.stretch * self.stretch;
            out.dissipation_power = damping * self.rate * self.rate;
        } else if self.stretch > 0.0 {
            // slack while stretched: the energy it holds, released as the damping's work
            out.potential = 0.5 * stiffness * self.stretch * self.stretch;
            out.dissipation_power = -stiffness * self.stretch * self.rate;
        }
    }

    /// Jᵀ(u ∂f/∂gap + (I − uuᵀ) f/L)J, the ends' curvature apart, and Jᵀ c uuᵀ J (k, c).
    fn tangents(&self, stiffness: f64, damping: f64) -> SpringTangents {
        let (u, f) = (self.u, self.force);
        let proj = (SMatrix::<f64, D, D>::identity() - u * u.transpose()) / self.length;
        let df_dgap = u * stiffness + proj * self.gap_rate * damping;
        let dg = u * df_dgap.transpose() + proj * f;
        SpringTangents {
            stiffness: self.j.transpose() * dg * self.j,
            damping: self.j.transpose() * (u * u.transpose() * damping) * self.j,
        }
    }
}

/// A rotational spring at (q, q̇): the gradient g = ∂(φ_b − φ_a)/∂q, the twist, its rate and the
/// moment.
struct Torsion {
    g: LocalVector,
    twist: f64,
    rate: f64,
    moment: f64,
}

impl Torsion {
    /// Its force g M, potential ½kΔ² and the damper's power c φ̇² (k, c).
    fn apply(&self, stiffness: f64, damping: f64, out: &mut SpringForce) {
        out.force = self.g * self.moment;
        out.potential = 0.5 * stiffness * self.twist * self.twist;
        out.dissipation_power = damping * self.rate * self.rate;
    }
}

/// The angle φ = atan2(Y, X), X = x_a·x_b, Y = y_a·x_b, of a spatial torsion spring's `pairs`
/// at q, with its gradient g = (X∇Y − Y∇X)/r² and, if `hessian`, ∇²φ = (X∇²Y − Y∇²X +
/// ∇Y∇Xᵀ − ∇X∇Yᵀ)/r² − 2g(X∇X + Y∇Y)ᵀ/r² (r² = X² + Y²).
fn turned_angle(
    pairs: &[[Term; 2]; 2],
    split: usize,
    columns: usize,
    q: &[f64],
    hessian: bool,
) -> (f64, LocalVector, LocalMatrix) {
    let sides = [split, columns - split];
    let products = pairs.each_ref().map(|[a, b]| Product {
        u: a,
        v: b,
        at: [0, split],
        columns: sides,
    });
    let mut grad = ConstraintJacobian::zeros();
    let mut h = [LocalMatrix::zeros(), LocalMatrix::zeros()];
    for (k, p) in products.iter().enumerate() {
        p.add_gradient(q, 1.0, &mut grad, k);
        if hessian {
            p.add_hessian(q, 1.0, &mut h[k]);
        }
    }
    let (x, y) = (products[0].value(q), products[1].value(q));
    let (dx, dy) = (grad.row(0).transpose(), grad.row(1).transpose());
    let r2 = x * x + y * y;
    let g = (dy * x - dx * y) / r2;
    let mut hess = LocalMatrix::zeros();
    if hessian {
        hess = (h[1] * x - h[0] * y + dy * dx.transpose() - dx * dy.transpose()) / r2
            - g * (dx * x + dy * y).transpose() * (2.0 / r2);
    }
    (y.atan2(x), g, hess)
}

impl Spring {
    /// The translational spring between planar markers with `law` (k, c, L₀, tension only) at
    /// (q, q̇).
    fn axial(&self, a: &Marker, b: &Marker, law: (f64, f64, f64, bool), q: &[f64], v: &[f64]) -> Option<Axial<2>> {
        let (ka, kb) = (a.kinematics(q), b.kinematics(q));
        let na = a.dofs().len();
        let mut j = SMatrix::<f64, 2, MAX_LOCAL>::zeros();
        for c in 0..na {
            j.set_column(c, &(-ka.position_jacobian.column(c)));
        }
        for c in 0..b.dofs().len() {
            j.set_column(na + c, &kb.position_jacobian.column(c));
        }
        Axial::new(kb.position - ka.position, j, &local_velocity(&self.dofs, v), law)
    }

    /// The translational spring between the spatial points `ends` (a's `split` local columns
    /// first) with `law` at (q, q̇).
    fn spatial_axial(
        &self,
        ends: &[Term; 2],
        split: usize,
        law: (f64, f64, f64, bool),
        q: &[f64],
        v: &[f64],
    ) -> Option<Axial<3>> {
        let mut jac = ConstraintJacobian::zeros();
        ends[0].add_jacobian(q, &mut jac, 0, 0, -1.0);
        ends[1].add_jacobian(q, &mut jac, 0, split, 1.0);
        let j = jac.fixed_rows::<3>(0).into_owned();
        Axial::new(
            ends[1].value(q) - ends[0].value(q),
            j,
            &local_velocity(&self.dofs, v),
            law,
        )
    }

    /// The rotational spring with `law` (k, c, φ₀) at (q, q̇).
    fn torsion(&self, a: &Marker, b: &Marker, law: (f64, f64, f64), q: &[f64], v: &[f64]) -> Torsion {
        let (stiffness, damping, rest_angle) = law;
        let (ka, kb) = (a.angle(q), b.angle(q));
        let na = a.dofs().len();
        let mut g = LocalVector::zeros();
        for c in 0..na {
            g[c] = -ka.gradient[c];
        }
        for c in 0..b.dofs().len() {
            g[na + c] = kb.gradient[c];
        }
        let twist = kb.angle - ka.angle - rest_angle;
        let rate = g.dot(&local_velocity(&self.dofs, v));
        Torsion {
            g,
            twist,
            rate,
            moment: stiffness * twist + damping * rate,
        }
    }

    /// The spatial torsion spring at (q, q̇), and ∇²φ if `hessian`.
    fn spatial_torsion(&self, q: &[f64], v: &[f64], hessian: bool) -> (Torsion, LocalMatrix) {
        let SpringKind::SpatialTorsion {
            pairs,
            split,
            stiffness,
            damping,
            rest_angle,
        } = &self.kind
        else {
            unreachable!("a spatial torsion spring")
        };
        let (angle, g, hess) = turned_angle(pairs, *split, self.dofs.len(), q, hessian);
        let twist = (angle - rest_angle + PI).rem_euclid(2.0 * PI) - PI;
        let rate = g.dot(&local_velocity(&self.dofs, v));
        let torsion = Torsion {
            g,
            twist,
            rate,
            moment: stiffness * twist + damping * rate,
        };
        (torsion, hess)
    }

    /// Internal (restoring) force f = ∂V/∂q + damping over the local coordinates, with V and the
    /// damper's power (no derivatives: the residual and the energy balance need none).
    pub fn force(&self, q: &[f64], v: &[f64]) -> SpringForce {
        let mut out = SpringForce {
            force: LocalVector::zeros(),
            potential: 0.0,
            dissipation_power: 0.0,
        };
        match &self.kind {
            SpringKind::Translational { a, b, .. } => {
                let law = self.kind.axial_law();
                if let Some(s) = self.axial(a, b, law, q, v) {
                    s.apply(law.0, law.1, &mut out);
                }
            }
            SpringKind::Spatial { ends, split, .. } => {
                let law = self.kind.axial_law();
                if let Some(s) = self.spatial_axial(ends, *split, law, q, v) {
                    s.apply(law.0, law.1, &mut out);
                }
            }
            SpringKind::Rotational {
                a,
                b,
                stiffness,
                damping,
                rest_angle,
            } => {
                let s = self.torsion(a, b, (*stiffness, *damping, *rest_angle), q, v);
                s.apply(*stiffness, *damping, &mut out);
            }
            SpringKind::SpatialTorsion { stiffness, damping, .. } => {
                let (s, _) = self.spatial_torsion(q, v, false);
                s.apply(*stiffness, *damping, &mut out);
            }
        }
        out
    }

    /// ∂f/∂q (without the damping force's dependence on q) and ∂f/∂q̇ of [`Self::force`].
    pub fn tangents(&self, q: &[f64], v: &[f64]) -> SpringTangents {
        let mut out = SpringTangents {
            stiffness: LocalMatrix::zeros(),
            damping: LocalMatrix::zeros(),
        };
        match &self.kind {
            SpringKind::Translational { a, b, .. } => {
                let law = self.kind.axial_law();
                let Some(s) = self.axial(a, b, law, q, v).filter(|s| !s.slack) else {
                    return out;
                };
                let (na, nb) = (a.dofs().len(), b.dofs().len());
                out = s.tangents(law.0, law.1);
                let w = s.u * s.force;
                add_marker_block(&mut out.stiffness, &a.position_hessian(q, w), na, 0, -1.0);
                add_marker_block(&mut out.stiffness, &b.position_hessian(q, w), nb, na, 1.0);
            }
            SpringKind::Spatial { ends, split, .. } => {
                let law = self.kind.axial_law();
                let Some(s) = self.spatial_axial(ends, *split, law, q, v).filter(|s| !s.slack) else {
                    return out;
                };
                out = s.tangents(law.0, law.1);
                let w = s.u * s.force;
                ends[0].add_hessian(&w, &mut out.stiffness, 0, -1.0);
                ends[1].add_hessian(&w, &mut out.stiffness, *split, 1.0);
            }
            SpringKind::Rotational {
                a,
                b,
                stiffness,
                damping,
                rest_angle,
            } => {
                let s = self.torsion(a, b, (*stiffness, *damping, *rest_angle), q, v);
                let (na, nb) = (a.dofs().len(), b.dofs().len());
                out.stiffness = s.g * s.g.transpose() * *stiffness;
                add_marker_block(&mut out.stiffness, &a.angle_hessian(q, s.moment), na, 0, -1.0);
                add_marker_block(&mut out.stiffness, &b.angle_hessian(q, s.moment), nb, na, 1.0);
                out.damping = s.g * s.g.transpose() * *damping;
            }
            SpringKind::SpatialTorsion { stiffness, damping, .. } => {
                let (s, hess) = self.spatial_torsion(q, v, true);
                out.stiffness = s.g * s.g.transpose() * *stiffness + hess * s.moment;
                out.damping = s.g * s.g.transpose() * *damping;
            }
        }
        out
    }
}

#[cfg(test)]
mod tests;
