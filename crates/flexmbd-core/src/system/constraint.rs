//! Constraint rows Φ(q, t) = 0 built from joint declarations, with the Jacobian Φ_q, the
//! Hessian term ∂(Φ_qᵀλ)/∂q needed by Newton's method, and the reaction on the first marker.

use super::marker::{Marker, MarkerJacobian, MarkerKinematics};
use super::sliding::SlidingJoint;
use super::spatial_joint::SpatialJoint;
use crate::math::{cross, perp, rotate, Vec2};
use crate::time_function::TimeFunction;
use nalgebra::{Matrix2, SMatrix, SVector};

/// Most coordinates one constraint couples at a time (two planar beam markers, or a spatial
/// beam's point and a body).
pub const MAX_LOCAL: usize = 20;

/// The global indices of a constraint's local coordinates at one state (at most [`MAX_LOCAL`]).
#[derive(Clone, Copy, Debug)]
pub struct LocalDofs {
    ids: [usize; MAX_LOCAL],
    len: usize,
}

impl LocalDofs {
    /// The coordinates `dofs`, in order.
    pub fn from_slice(dofs: &[usize]) -> Self {
        let mut d = LocalDofs {
            ids: [0; MAX_LOCAL],
            len: 0,
        };
        for &k in dofs {
            d.push(k);
        }
        d
    }

    /// Appends coordinate `dof`.
    pub fn push(&mut self, dof: usize) {
        self.ids[self.len] = dof;
        self.len += 1;
    }
}

impl std::ops::Deref for LocalDofs {
    type Target = [usize];
    fn deref(&self) -> &[usize] {
        &self.ids[..self.len]
    }
}
/// Most rows of one constraint (a spatial clamp's five, a spatial weld's six).
pub const MAX_ROWS: usize = 6;
/// Jacobian rows of one constraint over its local coordinates.
pub type ConstraintJacobian = SMatrix<f64, MAX_ROWS, MAX_LOCAL>;
/// Σ λ_i ∇²Φ_i over the local coordinates.
pub type ConstraintHessian = SMatrix<f64, MAX_LOCAL, MAX_LOCAL>;
type Jac16 = SMatrix<f64, 2, MAX_LOCAL>;
type Row16 = SVector<f64, MAX_LOCAL>;

/// ∂²(a × b)/∂a∂b.
const CROSS_HESSIAN: Matrix2<f64> = Matrix2::new(0.0, 1.0, -1.0, 0.0);

/// The equations of one joint or driver; d is a marker's direction, p its point, R a rotation.
#[derive(Clone, Debug)]
pub enum ConstraintKind {
    /// p_a − p_b = 0 (and φ_b − φ_a − Δ₀ − f(t) = 0 if driven).
    Revolute {
        /// First marker; the reaction is reported on its body.
        a: Marker,
        /// Second marker.
        b: Marker,
        /// The drive: b's angle from a's turned by f(t) from its start value Δ₀ [rad].
        drive: Option<AngleDrive>,
    },
    /// p_a − p_b = 0 and d_a × R(β) d_b = 0.
    Fixed {
        /// First marker; the reaction is reported on its body.
        a: Marker,
        /// Second marker.
        b: Marker,
        /// R(β) of the initial angle β from d_b to d_a, so that R(β) d_b ∥ d_a.
        relative_rotation: Matrix2<f64>,
    },
    /// R(α) d_a × (p_b − p_a) − c₀ = 0 and d_a × R(β) d_b = 0.
    Prismatic {
        /// Marker whose axis b slides along.
        a: Marker,
        /// Marker that slides.
        b: Marker,
        /// Angle α of the axis from a's direction [rad].
        axis_angle: f64,
        /// R(β) of the initial angle β from d_b to d_a, so that R(β) d_b ∥ d_a.
        relative_rotation: Matrix2<f64>,
        /// Initial value c₀ = R(α) d_a × (p_b − p_a) [m].
        offset: f64,
    },
    /// p_m − r(s) = 0 with s a coordinate of its own (and s − f(t) = 0 if prescribed).
    Sliding(SlidingJoint),
    /// A joint of a spatial model (see [`SpatialJoint`]).
    Spatial(Box<SpatialJoint>),
    /// ½(pᵀp − 1) = 0 of a spatial body's Euler parameters p at `first`…`first + 3`.
    UnitParameters {
        /// Index of p₀.
        first: usize,
    },
    /// q_i − f(t) = 0.
    Prescribed {
        /// Index i of the prescribed coordinate.
        dof: usize,
        /// Its value f(t) (m or rad, or – for slopes).
        function: TimeFunction,
    },
}

/// A revolute joint's drive: the angle of marker b from marker a is Δ₀ + f(t), f(0) = 0.
#[derive(Clone, Debug)]
pub struct AngleDrive {
    /// The angle f(t) turned since the start [rad].
    pub function: TimeFunction,
    /// The angle Δ₀ of b from a at the start [rad].
    pub offset: f64,
}

/// A joint or driver of the assembled system with its rows and coordinates.
#[derive(Clone, Debug)]
pub struct Constraint {
    /// Name of the joint (`beam:cornerK` for the weld at a beam's K-th corner).
    pub name: String,
    /// Its equations.
    pub kind: ConstraintKind,
    /// First row of this constraint among all constraint rows.
    pub row: usize,
    /// Local → global coordinate indices (marker a's, then marker b's); for a sliding joint every
    /// coordinate it can couple (the marker's, s, the whole beam's), see [`Constraint::local_dofs`].
    pub dofs: Vec<usize>,
}

impl Constraint {
    /// The global indices of the local columns of [`ConstraintKind::evaluate`] at q.
    pub fn local_dofs(&self, q: &[f64]) -> LocalDofs {
        match &self.kind {
            ConstraintKind::Sliding(j) => j.local_dofs(q),
            _ => LocalDofs::from_slice(&self.dofs),
        }
    }
}

fn place(j: &MarkerJacobian, n: usize, offset: usize) -> Jac16 {
    let mut out = Jac16::zeros();
    for c in 0..n {
        out.set_column(offset + c, &j.column(c));
    }
    out
}

fn add_block(h: &mut ConstraintHessian, block: &SMatrix<f64, 8, 8>, n: usize, offset: usize, scale: f64) {
    for r in 0..n {
        for c in 0..n {
            h[(offset + r, offset + c)] += scale * block[(r, c)];
        }
    }
}

/// Value and gradient row of a × b, given the Jacobians of a and b.
fn cross_row(a: Vec2, ja: &Jac16, b: Vec2, jb: &Jac16) -> (f64, Row16) {
    let row = ja.transpose() * Vec2::new(b.y, -b.x) + jb.transpose() * perp(a);
    (cross(a, b), row)
}

/// Part of ∇²(a × b) from the bilinearity: J_aᵀ C J_b + J_bᵀ Cᵀ J_a.
fn cross_bilinear_hessian(ja: &Jac16, jb: &Jac16) -> ConstraintHessian {
    let m = ja.transpose() * CROSS_HESSIAN * jb;
    m + m.transpose()
}

struct Pair {
    ka: MarkerKinematics,
    kb: MarkerKinematics,
    na: usize,
    nb: usize,
}

impl Pair {
    fn new(a: &Marker, b: &Marker, q: &[f64]) -> Self {
        Pair {
            ka: a.kinematics(q),
            kb: b.kinematics(q),
            na: a.dofs().len(),
            nb: b.dofs().len(),
        }
    }
    fn jpa(&self) -> Jac16 {
        place(&self.ka.position_jacobian, self.na, 0)
    }
    fn jpb(&self) -> Jac16 {
        place(&self.kb.position_jacobian, self.nb, self.na)
    }
    fn jda(&self) -> Jac16 {
        place(&self.ka.direction_jacobian, self.na, 0)
    }
    fn jdb(&self) -> Jac16 {
        place(&self.kb.direction_jacobian, self.nb, self.na)
    }
}

/// R(β) = [[cos β, −sin β], [sin β, cos β]].
pub fn rotation(beta: f64) -> Matrix2<f64> {
    let (s, c) = beta.sin_cos();
    Matrix2::new(c, -s, s, c)
}

impl ConstraintKind {
    /// Number of constraint rows (1 to 3).
    pub fn rows(&self) -> usize {
        match self {
            ConstraintKind::Revolute { drive, .. } => 2 + usize::from(drive.is_some()),
            ConstraintKind::Fixed { .. } => 3,
            ConstraintKind::Prismatic { .. } => 2,
            ConstraintKind::Sliding(j) => j.rows(),
            ConstraintKind::Spatial(j) => j.rows(),
            ConstraintKind::Prescribed { .. } | ConstraintKind::UnitParameters { .. } => 1,
        }
    }

    /// The local (row, column) pairs where the Hessian Σ λ_i ∂²Φ_i/∂q² can be nonzero, None where
    /// it may fill the whole block: for a revolute or fixed joint the second derivatives of its
    /// bodies' lever arms and directions, and the fixed joint's d_a × R(β)d_b, bilinear in the two
    /// directions. Kept out of the pattern, the rest keeps a corner weld's two nodes (whose positions
    /// and directions are linear) in a narrow band.
    pub fn hessian_entries(&self) -> Option<Vec<(usize, usize)>> {
        let (a, b, fixed) = match self {
            ConstraintKind::Revolute { drive: Some(_), .. } => return None,
            ConstraintKind::Revolute { a, b, .. } => (a, b, false),
            ConstraintKind::Fixed { a, b, .. } => (a, b, true),
            ConstraintKind::Spatial(j) => return Some(j.hessian_entries()),
            ConstraintKind::UnitParameters { .. } => return Some((0..4).map(|i| (i, i)).collect()),
            _ => return None,
        };
        let na = a.dofs().len();
        let mut out: Vec<(usize, usize)> = [a.curved_dof(), b.curved_dof().map(|d| na + d)]
            .into_iter()
            .flatten()
            .map(|d| (d, d))
            .collect();
        if fixed {
            for i in a.direction_dofs() {
                for j in b.direction_dofs().into_iter().map(|j| na + j) {
                    out.extend([(i, j), (j, i)]);
                }
            }
        }
        Some(out)
    }

    /// Whether a row depends on time explicitly (a driver, a driven joint, a prescribed sliding).
    pub fn is_driven(&self) -> bool {
        match self {
            ConstraintKind::Prescribed { .. } => true,
            ConstraintKind::Revolute { drive, .. } => drive.is_some(),
            ConstraintKind::Sliding(j) => j.position.is_some(),
            ConstraintKind::Spatial(j) => j.drive.is_some(),
            _ => false,
        }
    }

    /// Whether the constraint dissipates energy (a sliding joint with friction).
    pub fn dissipates(&self) -> bool {
        matches!(self, ConstraintKind::Sliding(j) if j.friction.is_some())
    }

    /// Whether the local coordinates change with the state (a point moving along a beam).
    pub fn moves(&self) -> bool {
        matches!(self, ConstraintKind::Sliding(_))
    }

    /// Orientation row d_a × R(β) d_b, its gradient (R(β) d_b)⊥ᵀ J_da, d_a⊥ᵀ R(β) J_db written
    /// into row `row` of `jac`.
    fn orientation(p: &Pair, r: &Matrix2<f64>, jac: &mut ConstraintJacobian, row: usize) -> f64 {
        let w = r * p.kb.direction;
        let ga = p.ka.direction_jacobian.transpose() * Vec2::new(w.y, -w.x);
        let gb = (r * p.kb.direction_jacobian).transpose() * perp(p.ka.direction);
        for c in 0..p.na {
            jac[(row, c)] = ga[c];
        }
        for c in 0..p.nb {
            jac[(row, p.na + c)] = gb[c];
        }
        cross(p.ka.direction, w)
    }

    fn orientation_hessian(
        p: &Pair,
        a: &Marker,
        b: &Marker,
        q: &[f64],
        r: &Matrix2<f64>,
        lambda: f64,
    ) -> ConstraintHessian {
        let w = r * p.kb.direction;
        let mut h = cross_bilinear_hessian(&p.jda(), &(r * p.jdb())) * lambda;
        add_block(&mut h, &a.direction_hessian(q, Vec2::new(w.y, -w.x)), p.na, 0, lambda);
        add_block(
            &mut h,
            &b.direction_hessian(q, r.transpose() * perp(p.ka.direction)),
            p.nb,
            p.na,
            lambda,
        );
        h
    }

    /// Φ (rows) and Φ_q (local columns) at (q, t).
    pub fn evaluate(&self, q: &[f64], t: f64, phi: &mut [f64], jac: &mut ConstraintJacobian) {
        // only the rows it has: a planar joint's three of the six
        jac.view_mut((0, 0), (self.rows(), MAX_LOCAL)).fill(0.0);
        match self {
            ConstraintKind::Revolute { a, b, .. } | ConstraintKind::Fixed { a, b, .. } => {
                let p = Pair::new(a, b, q);
                let d = p.ka.position - p.kb.position;
                phi[0] = d.x;
                phi[1] = d.y;
                for c in 0..p.na {
                    jac.fixed_view_mut::<2, 1>(0, c)
                        .copy_from(&p.ka.position_jacobian.column(c));
                }
                for c in 0..p.nb {
                    jac.fixed_view_mut::<2, 1>(0, p.na + c)
                        .copy_from(&-p.kb.position_jacobian.column(c));
                }
                if let ConstraintKind::Revolute { drive: Some(drive), .. } = self {
                    let (ka, kb) = (a.angle(q), b.angle(q));
                    phi[2] = kb.angle - ka.angle - drive.offset - drive.function.value(t);
                    for i in 0..p.na {
                        jac[(2, i)] = -ka.gradient[i];
                    }
                    for i in 0..p.nb {
                        jac[(2, p.na + i)] = kb.gradient[i];
                    }
                }
                if let ConstraintKind::Fixed { relative_rotation, .. } = self {
                    phi[2] = Self::orientation(&p, relative_rotation, jac, 2);
                }
            }
            ConstraintKind::Prismatic {
                a,
                b,
                axis_angle,
                relative_rotation,
                offset,
            } => {
                let p = Pair::new(a, b, q);
                let ra = rotation(*axis_angle);
                let axis = ra * p.ka.direction;
                let gap = p.kb.position - p.ka.position;
                let (v, row) = cross_row(axis, &(ra * p.jda()), gap, &(p.jpb() - p.jpa()));
                phi[0] = v - offset;
                jac.set_row(0, &row.transpose());
                phi[1] = Self::orientation(&p, relative_rotation, jac, 1);
            }
            ConstraintKind::Sliding(j) => j.evaluate(q, t, phi, jac),
            ConstraintKind::Spatial(j) => j.evaluate(q, t, phi, jac),
            ConstraintKind::UnitParameters { first } => {
                let p = &q[*first..first + 4];
                phi[0] = 0.5 * (p.iter().map(|x| x * x).sum::<f64>() - 1.0);
                for (i, x) in p.iter().enumerate() {
                    jac[(0, i)] = *x;
                }
            }
            ConstraintKind::Prescribed { dof, function } => {
                phi[0] = q[*dof] - function.value(t);
                jac[(0, 0)] = 1.0;
            }
        }
    }

    /// Σ_i λ_i ∂²Φ_i/∂q² over the local coordinates at (q, t).
    pub fn hessian(&self, q: &[f64], t: f64, lambda: &[f64]) -> ConstraintHessian {
        let mut h = ConstraintHessian::zeros();
        match self {
            ConstraintKind::Revolute { a, b, .. } | ConstraintKind::Fixed { a, b, .. } => {
                let (na, nb) = (a.dofs().len(), b.dofs().len());
                let mu = Vec2::new(lambda[0], lambda[1]);
                add_block(&mut h, &a.position_hessian(q, mu), na, 0, 1.0);
                add_block(&mut h, &b.position_hessian(q, mu), nb, na, -1.0);
                if let ConstraintKind::Revolute { drive: Some(_), .. } = self {
                    add_block(&mut h, &a.angle_hessian(q, lambda[2]), na, 0, -1.0);
                    add_block(&mut h, &b.angle_hessian(q, lambda[2]), nb, na, 1.0);
                }
                if let ConstraintKind::Fixed { relative_rotation, .. } = self {
                    let p = Pair::new(a, b, q);
                    h += Self::orientation_hessian(&p, a, b, q, relative_rotation, lambda[2]);
                }
            }
            ConstraintKind::Prismatic {
                a,
                b,
                axis_angle,
                relative_rotation,
                ..
            } => {
                let p = Pair::new(a, b, q);
                let ra = rotation(*axis_angle);
                let axis = ra * p.ka.direction;
                let gap = p.kb.position - p.ka.position;
                let (ja, jb) = (ra * p.jda(), p.jpb() - p.jpa());
                h += cross_bilinear_hessian(&ja, &jb) * lambda[0];
                add_block(
                    &mut h,
                    &a.direction_hessian(q, ra.transpose() * Vec2::new(gap.y, -gap.x)),
                    p.na,
                    0,
                    lambda[0],
                );
                let n = perp(axis);
                add_block(&mut h, &a.position_hessian(q, n), p.na, 0, -lambda[0]);
                add_block(&mut h, &b.position_hessian(q, n), p.nb, p.na, lambda[0]);
                h += Self::orientation_hessian(&p, a, b, q, relative_rotation, lambda[1]);
            }
            ConstraintKind::Sliding(j) => h = j.hessian(q, lambda),
            ConstraintKind::Spatial(j) => h = j.hessian(q, t, lambda),
            ConstraintKind::UnitParameters { .. } => {
                for i in 0..4 {
                    h[(i, i)] = lambda[0];
                }
            }
            ConstraintKind::Prescribed { .. } => {}
        }
        h
    }

    /// The one row that depends on time explicitly, if any, at (q, q̇, t): (its index within the
    /// constraint, Φ_t, Φ_tt + 2Φ_tq q̇), the terms of Φ̇ and Φ̈ besides Φ_q q̇ and Φ_q q̈ + (Φ_q q̇)_q q̇.
    pub fn time_derivatives(&self, q: &[f64], v: &[f64], t: f64) -> Option<(usize, f64, f64)> {
        let (row, function) = match self {
            ConstraintKind::Prescribed { function, .. } => (0, function),
            ConstraintKind::Revolute { drive: Some(d), .. } => (2, &d.function),
            ConstraintKind::Sliding(
                j @ SlidingJoint {
                    position: Some(function),
                    ..
                },
            ) => (j.dimension(), function),
            ConstraintKind::Spatial(j) => return j.time_derivatives(q, v, t),
            _ => return None,
        };
        let (_, d1, d2) = function.evaluate(t);
        Some((row, -d1, -d2))
    }

    /// Reaction of the joint on marker a's body in the global frame: in a planar model
    /// (F_x, F_y, M_z) with the moment about marker a's point, in a spatial one
    /// (F_x, F_y, F_z, M_x, M_y, M_z); for a driver, the generalized force it applies (N or N·m)
    /// first. Components past the model's ([`super::System::reaction_width`]) are zero.
    pub fn reaction(&self, q: &[f64], t: f64, lambda: &[f64]) -> [f64; 6] {
        let planar = |[x, y, z]: [f64; 3]| [x, y, z, 0.0, 0.0, 0.0];
        match self {
            ConstraintKind::Spatial(j) => j.reaction(q, t, lambda),
            // the force −λ on the marker at its point
            ConstraintKind::Sliding(j) if j.dimension() == 3 => [-lambda[0], -lambda[1], -lambda[2], 0.0, 0.0, 0.0],
            ConstraintKind::UnitParameters { .. } => [0.0; 6],
            _ => planar(self.planar_reaction(q, lambda)),
        }
    }

    fn planar_reaction(&self, q: &[f64], lambda: &[f64]) -> [f64; 3] {
        match self {
            ConstraintKind::Revolute { drive, .. } => {
                [-lambda[0], -lambda[1], drive.as_ref().map_or(0.0, |_| lambda[2])]
            }
            ConstraintKind::Sliding(_) => [-lambda[0], -lambda[1], 0.0],
            ConstraintKind::Fixed {
                a,
                b,
                relative_rotation,
            } => {
                let p = Pair::new(a, b, q);
                let w = relative_rotation * p.kb.direction;
                [-lambda[0], -lambda[1], lambda[2] * p.ka.direction.dot(&w)]
            }
            ConstraintKind::Prismatic {
                a,
                b,
                axis_angle,
                relative_rotation,
                ..
            } => {
                let p = Pair::new(a, b, q);
                let axis = rotate(*axis_angle, p.ka.direction);
                let gap = p.kb.position - p.ka.position;
                let w = relative_rotation * p.kb.direction;
                let f = perp(axis) * lambda[0];
                [
                    f.x,
                    f.y,
                    lambda[0] * axis.dot(&gap) + lambda[1] * p.ka.direction.dot(&w),
                ]
            }
            ConstraintKind::Prescribed { .. } => [-lambda[0], 0.0, 0.0],
            ConstraintKind::Spatial(_) | ConstraintKind::UnitParameters { .. } => {
                unreachable!("a spatial constraint's reaction is spatial")
            }
        }
    }
}

#[cfg(test)]
mod tests;
