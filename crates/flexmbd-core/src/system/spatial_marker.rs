//! Markers of a spatial model — a point of the ground, of a rigid body or of a beam, the first two
//! with a frame — and the vectors of them that joints hold, as functions of the coordinates: a
//! fixed vector, a body's point x + A(p)ū or body-fixed direction A(p)ū (quadratic in p, see
//! [`quadratic_forms`]), a beam's point r or slope r′ (linear). Products of two such vectors
//! ([`Product`]) make the rows of joints and the angle of torsion springs.

use super::constraint::{ConstraintHessian, ConstraintJacobian, MAX_LOCAL};
use super::spatial_beam::BeamPoint;
use super::spatial_body::{parameters_at, quadratic_forms, rotation};
use crate::math::Vec3;
use nalgebra::{Matrix3, Matrix4};

/// A marker of a spatial model.
#[derive(Clone, Debug)]
pub enum SpatialMarker {
    /// A fixed point with its frame.
    Ground {
        /// The point [m].
        position: Vec3,
        /// The frame's axes (columns).
        frame: Matrix3<f64>,
    },
    /// A point of a rigid body with its frame.
    Body {
        /// Index of the body's first coordinate.
        first_dof: usize,
        /// The point ū in the body frame, from the centre of mass [m].
        local: Vec3,
        /// The frame's axes in the body frame (columns).
        frame: Matrix3<f64>,
    },
    /// A point of a beam.
    Beam(BeamPoint),
}

impl SpatialMarker {
    /// Global indices of the coordinates the marker depends on: none, the body's seven, or the
    /// beam point's.
    pub fn dofs(&self) -> Vec<usize> {
        match self {
            SpatialMarker::Ground { .. } => Vec::new(),
            SpatialMarker::Body { first_dof, .. } => (*first_dof..first_dof + 7).collect(),
            SpatialMarker::Beam(b) => b.dofs().to_vec(),
        }
    }

    /// Its point as a function of the coordinates.
    pub fn point(&self) -> Term {
        match self {
            SpatialMarker::Ground { position, .. } => Term::Fixed(*position),
            SpatialMarker::Body { first_dof, local, .. } => Term::body(*first_dof, *local, true),
            SpatialMarker::Beam(b) => Term::Beam {
                point: b.clone(),
                slope: false,
            },
        }
    }

    /// Axis k of its frame as a function of the coordinates (None for a beam's point, whose
    /// direction is its slope, [`Self::slope`]).
    pub fn axis(&self, k: usize) -> Option<Term> {
        match self {
            SpatialMarker::Ground { frame, .. } => Some(Term::Fixed(frame.column(k).into())),
            SpatialMarker::Body { first_dof, frame, .. } => Some(Term::body(*first_dof, frame.column(k).into(), false)),
            SpatialMarker::Beam(_) => None,
        }
    }

    /// A beam point's slope r′ as a function of the coordinates.
    pub fn slope(&self) -> Option<Term> {
        match self {
            SpatialMarker::Beam(b) => Some(Term::Beam {
                point: b.clone(),
                slope: true,
            }),
            _ => None,
        }
    }

    /// The body-fixed vector whose direction at q is the global `direction` (the vector itself on
    /// the ground, None on a beam).
    pub fn fixed_direction(&self, q: &[f64], direction: &Vec3) -> Option<Term> {
        match self {
            SpatialMarker::Ground { .. } => Some(Term::Fixed(*direction)),
            SpatialMarker::Body { first_dof, .. } => {
                let a = rotation(&parameters_at(q, *first_dof));
                Some(Term::body(*first_dof, a.transpose() * direction, false))
            }
            SpatialMarker::Beam(_) => None,
        }
    }

    /// Position [m] for the coordinates q.
    pub fn position(&self, q: &[f64]) -> Vec3 {
        self.point().value(q)
    }

    /// Velocity [m/s] for the coordinates q and their rates q̇.
    pub fn velocity(&self, q: &[f64], v: &[f64]) -> Vec3 {
        self.point().rate(q, v)
    }

    /// Acceleration [m/s²] for q, q̇ and q̈.
    pub fn acceleration(&self, q: &[f64], v: &[f64], a: &[f64]) -> Vec3 {
        let point = self.point();
        point.rate(q, a) + point.convective(v)
    }
}

/// A vector of a marker as a function of the coordinates of its side of a joint (its marker's
/// [`SpatialMarker::dofs`], local columns from an offset).
#[derive(Clone, Debug)]
pub enum Term {
    /// A fixed vector.
    Fixed(Vec3),
    /// A body-fixed vector A(p)ū, plus the body's x for a point: columns 0–2 x, 3–6 p.
    Body {
        /// Index of the body's x.
        first_dof: usize,
        /// The quadratic forms of ū ([`quadratic_forms`]).
        forms: [Matrix4<f64>; 3],
        /// Whether it is a point (x + A(p)ū) rather than a direction.
        point: bool,
    },
    /// A beam point's position r or slope r′, linear in its coordinates.
    Beam {
        /// The point.
        point: BeamPoint,
        /// Whether it is r′ rather than r.
        slope: bool,
    },
}

impl Term {
    fn body(first_dof: usize, local: Vec3, point: bool) -> Self {
        Term::Body {
            first_dof,
            forms: quadratic_forms(&local),
            point,
        }
    }

    /// Whether it depends on the coordinates.
    pub fn moves(&self) -> bool {
        !matches!(self, Term::Fixed(_))
    }

    /// Its value at q.
    pub fn value(&self, q: &[f64]) -> Vec3 {
        match self {
            Term::Fixed(v) => *v,
            Term::Body {
                first_dof,
                forms,
                point,
            } => {
                let p = parameters_at(q, *first_dof);
                let turned = Vec3::from_fn(|k, _| p.dot(&(forms[k] * p)));
                if *point {
                    turned + Vec3::from_column_slice(&q[*first_dof..first_dof + 3])
                } else {
                    turned
                }
            }
            Term::Beam { point, slope: false } => point.position(q),
            Term::Beam { point, slope: true } => point.slope(q),
        }
    }

    /// Writes its Jacobian into rows `row`…`row + 2` of `jac` (scaled by `scale`) from column
    /// `offset`, adding to what they hold.
    pub fn add_jacobian(&self, q: &[f64], jac: &mut ConstraintJacobian, row: usize, offset: usize, scale: f64) {
        match self {
            Term::Fixed(_) => {}
            Term::Body {
                first_dof,
                forms,
                point,
            } => {
                let p = parameters_at(q, *first_dof);
                for (k, form) in forms.iter().enumerate() {
                    if *point {
                        jac[(row + k, offset + k)] += scale;
                    }
                    let g = form * p * 2.0;
                    for j in 0..4 {
                        jac[(row + k, offset + 3 + j)] += scale * g[j];
                    }
                }
            }
            Term::Beam { point, slope } => {
                let w = if *slope {
                    point.slope_weights()
                } else {
                    point.position_weights()
                };
                for (i, wi) in w.iter().enumerate() {
                    for k in 0..3 {
                        jac[(row + k, offset + 3 * i + k)] += scale * wi;
                    }
                }
            }
        }
    }

    /// Adds `scale`·∂²(w·t)/∂q² to `h` from column `offset`: 2Σ_k w_k Q_k on a body's p, zero
    /// for the linear ones.
    pub fn add_hessian(&self, w: &Vec3, h: &mut ConstraintHessian, offset: usize, scale: f64) {
        if let Term::Body { forms, .. } = self {
            let m = (forms[0] * w.x + forms[1] * w.y + forms[2] * w.z) * (2.0 * scale);
            for r in 0..4 {
                for c in 0..4 {
                    h[(offset + 3 + r, offset + 3 + c)] += m[(r, c)];
                }
            }
        }
    }

    /// The local columns its Hessian can fill, from `offset` (a body's p).
    pub fn curved_columns(&self, offset: usize) -> std::ops::Range<usize> {
        match self {
            Term::Body { .. } => offset + 3..offset + 7,
            _ => offset..offset,
        }
    }

    /// Its rate for the coordinates q and the rates `rate`: J(q)·rate.
    pub fn rate(&self, q: &[f64], rate: &[f64]) -> Vec3 {
        match self {
            Term::Fixed(_) => Vec3::zeros(),
            Term::Body {
                first_dof,
                forms,
                point,
            } => {
                let (p, dp) = (parameters_at(q, *first_dof), parameters_at(rate, *first_dof));
                let turned = Vec3::from_fn(|k, _| 2.0 * dp.dot(&(forms[k] * p)));
                if *point {
                    turned + Vec3::from_column_slice(&rate[*first_dof..first_dof + 3])
                } else {
                    turned
                }
            }
            Term::Beam { .. } => self.value(rate),
        }
    }

    /// The velocity-squared part of its second time derivative, J̇q̇: 2ṗᵀQ_kṗ on a body.
    pub fn convective(&self, v: &[f64]) -> Vec3 {
        match self {
            Term::Body { first_dof, forms, .. } => {
                let dp = parameters_at(v, *first_dof);
                Vec3::from_fn(|k, _| 2.0 * dp.dot(&(forms[k] * dp)))
            }
            _ => Vec3::zeros(),
        }
    }
}

/// The product u·v of two terms, each on its side's local columns (from `at`, `columns` many):
/// the rows of a joint after its points, and a torsion spring's angle.
#[derive(Clone, Copy)]
pub struct Product<'a> {
    /// u.
    pub u: &'a Term,
    /// v.
    pub v: &'a Term,
    /// The first local column of u's side and of v's.
    pub at: [usize; 2],
    /// The numbers of columns of u's side and of v's.
    pub columns: [usize; 2],
}

impl Product<'_> {
    /// u·v at q.
    pub fn value(&self, q: &[f64]) -> f64 {
        self.u.value(q).dot(&self.v.value(q))
    }

    /// Adds w ∂(u·v)/∂q = w (vᵀJ_u + uᵀJ_v) to row `row` of `jac`.
    pub fn add_gradient(&self, q: &[f64], w: f64, jac: &mut ConstraintJacobian, row: usize) {
        let mut pair = ConstraintJacobian::zeros();
        self.u.add_jacobian(q, &mut pair, 0, self.at[0], 1.0);
        self.v.add_jacobian(q, &mut pair, 3, self.at[1], 1.0);
        let (u, v) = (self.u.value(q), self.v.value(q));
        for c in 0..MAX_LOCAL {
            jac[(row, c)] += w
                * (0..3)
                    .map(|k| v[k] * pair[(k, c)] + u[k] * pair[(3 + k, c)])
                    .sum::<f64>();
        }
    }

    /// Adds w ∂²(u·v)/∂q² = w (Σ v_k ∇²u_k + Σ u_k ∇²v_k + J_uᵀJ_v + J_vᵀJ_u) to `h`.
    pub fn add_hessian(&self, q: &[f64], w: f64, h: &mut ConstraintHessian) {
        let (u, v) = (self.u.value(q), self.v.value(q));
        self.u.add_hessian(&v, h, self.at[0], w);
        self.v.add_hessian(&u, h, self.at[1], w);
        if self.u.moves() && self.v.moves() {
            let mut pair = ConstraintJacobian::zeros();
            self.u.add_jacobian(q, &mut pair, 0, self.at[0], 1.0);
            self.v.add_jacobian(q, &mut pair, 3, self.at[1], 1.0);
            let m = pair.fixed_rows::<3>(0).transpose() * pair.fixed_rows::<3>(3) * w;
            *h += m + m.transpose();
        }
    }

    /// The local pairs its Hessian can fill.
    pub fn hessian_entries(&self, out: &mut Vec<(usize, usize)>) {
        let square = |r: std::ops::Range<usize>| r.clone().flat_map(move |i| r.clone().map(move |j| (i, j)));
        out.extend(square(self.u.curved_columns(self.at[0])));
        out.extend(square(self.v.curved_columns(self.at[1])));
        if self.u.moves() && self.v.moves() {
            for i in self.at[0]..self.at[0] + self.columns[0] {
                for j in self.at[1]..self.at[1] + self.columns[1] {
                    out.extend([(i, j), (j, i)]);
                }
            }
        }
    }
}
