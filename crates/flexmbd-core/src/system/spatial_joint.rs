//! A joint of a spatial model between markers a and b (either may be the ground): points that
//! coincide, r_a − r_b = 0 (three rows), and directions kept perpendicular, d_a·d_b = 0 (one row
//! each). A spherical joint is the points; a revolute joint adds z_a·x_b = z_a·y_b = 0 (b's
//! vectors equal a's axes at the start), a weld x_a·y_b = y_a·z_b = z_a·x_b = 0; a beam's point
//! has no frame, so at a beam its slope r′ stands for the direction: r′·e₁ = r′·e₂ = 0 (e ⊥ the
//! start tangent) holds its tangent in a weld or clamp (the cable has no twist to hold), r′·z = 0
//! keeps it normal to a hinge's axis. A driven revolute joint adds cos f (y_a·x_b) − sin f (x_a·x_b)
//! = 0: b turned from a by f(t) about z_a. Each vector is a [`Term`] of its marker's coordinates.

use super::constraint::{ConstraintHessian, ConstraintJacobian};
use super::spatial_beam::BeamPoint;
use super::spatial_marker::Term;
use crate::math::Vec3;
use crate::time_function::TimeFunction;

/// A revolute joint's drive: b turned from a by f(t) about a's z axis since the start,
/// Φ = cos f (y_a·x_b) − sin f (x_a·x_b) = 0, x_b the vector of b that was x_a at the start (so
/// that y_a·x_b = sin f and x_a·x_b = cos f).
#[derive(Clone, Debug)]
pub struct Drive {
    /// The angle f(t) [rad], f(0) = 0.
    pub function: TimeFunction,
    /// (x_a, x_b).
    pub x: [Term; 2],
    /// (y_a, x_b).
    pub y: [Term; 2],
}

/// A row Σ w_k d_a,k·d_b,k of up to two weighted pairs of terms.
type DotRow<'a> = [(f64, &'a [Term; 2]); 2];

/// Unit vectors e₁, e₂ normal to the direction `d` (any length > 0) and to each other.
pub fn normals(d: &Vec3) -> [Vec3; 2] {
    let d = d.normalize();
    // the axis least aligned with d gives a well-conditioned first normal
    let k = d.iamin();
    let e1 = d.cross(&Vec3::ith(k, 1.0)).normalize();
    [e1, d.cross(&e1)]
}

/// The rows of a spatial joint over the local columns of marker a, then b.
#[derive(Clone, Debug)]
pub struct SpatialJoint {
    /// r_a and r_b of the coinciding points, if the joint holds them.
    pub points: Option<[Term; 2]>,
    /// (d_a, d_b) of each row d_a·d_b = 0.
    pub directions: Vec<[Term; 2]>,
    /// The drive of a driven revolute joint (its last row).
    pub drive: Option<Drive>,
    /// Numbers of marker a's and b's local columns.
    pub columns: [usize; 2],
}

impl SpatialJoint {
    /// Number of rows.
    pub fn rows(&self) -> usize {
        3 * usize::from(self.points.is_some()) + self.directions.len() + usize::from(self.drive.is_some())
    }

    /// The rows after the points at time t, each d_a·d_b or the drive's weighted pair.
    fn dot_rows(&self, t: f64) -> impl Iterator<Item = DotRow<'_>> {
        let plain = self.directions.iter().map(|pair| [(1.0, pair), (0.0, pair)]);
        plain.chain(self.drive.iter().map(move |d| {
            let (s, c) = d.function.value(t).sin_cos();
            [(c, &d.y), (-s, &d.x)]
        }))
    }

    /// The beam point among the joint's terms, if one of its markers is one (at most one is).
    pub fn beam_point(&self) -> Option<&BeamPoint> {
        let pairs = self.points.iter().chain(&self.directions);
        pairs.flatten().find_map(|t| match t {
            Term::Beam { point, .. } => Some(point),
            _ => None,
        })
    }

    fn offsets(&self) -> [usize; 2] {
        [0, self.columns[0]]
    }

    /// Φ and Φ_q (local columns) at (q, t).
    pub fn evaluate(&self, q: &[f64], t: f64, phi: &mut [f64], jac: &mut ConstraintJacobian) {
        let [oa, ob] = self.offsets();
        let mut row = 0;
        if let Some([a, b]) = &self.points {
            let gap = a.value(q) - b.value(q);
            phi[..3].copy_from_slice(gap.as_slice());
            a.add_jacobian(q, jac, 0, oa, 1.0);
            b.add_jacobian(q, jac, 0, ob, -1.0);
            row = 3;
        }
        let mut pair = ConstraintJacobian::zeros();
        for (i, terms) in self.dot_rows(t).enumerate() {
            phi[row + i] = 0.0;
            for &(w, [a, b]) in terms.iter().filter(|(w, _)| *w != 0.0) {
                let (da, db) = (a.value(q), b.value(q));
                phi[row + i] += w * da.dot(&db);
                // ∂(d_a·d_b)/∂q = d_bᵀJ_a + d_aᵀJ_b, from the terms' rows 0–2
                pair.fill(0.0);
                a.add_jacobian(q, &mut pair, 0, oa, 1.0);
                b.add_jacobian(q, &mut pair, 3, ob, 1.0);
                for c in 0..jac.ncols() {
                    jac[(row + i, c)] += w
                        * (0..3)
                            .map(|k| db[k] * pair[(k, c)] + da[k] * pair[(3 + k, c)])
                            .sum::<f64>();
                }
            }
        }
    }

    /// Σ_i λ_i ∂²Φ_i/∂q² over the local columns at (q, t).
    pub fn hessian(&self, q: &[f64], t: f64, lambda: &[f64]) -> ConstraintHessian {
        let [oa, ob] = self.offsets();
        let mut h = ConstraintHessian::zeros();
        let mut row = 0;
        if let Some([a, b]) = &self.points {
            let mu = Vec3::new(lambda[0], lambda[1], lambda[2]);
            a.add_hessian(&mu, &mut h, oa, 1.0);
            b.add_hessian(&mu, &mut h, ob, -1.0);
            row = 3;
        }
        let mut pair = ConstraintJacobian::zeros();
        for (i, terms) in self.dot_rows(t).enumerate() {
            for &(w, [a, b]) in terms.iter().filter(|(w, _)| *w != 0.0) {
                let l = w * lambda[row + i];
                let (da, db) = (a.value(q), b.value(q));
                a.add_hessian(&db, &mut h, oa, l);
                b.add_hessian(&da, &mut h, ob, l);
                if a.moves() && b.moves() {
                    // J_aᵀJ_b + J_bᵀJ_a
                    pair.fill(0.0);
                    a.add_jacobian(q, &mut pair, 0, oa, 1.0);
                    b.add_jacobian(q, &mut pair, 3, ob, 1.0);
                    let (ja, jb) = (pair.fixed_rows::<3>(0), pair.fixed_rows::<3>(3));
                    let m = ja.transpose() * jb * l;
                    h += m + m.transpose();
                }
            }
        }
        h
    }

    /// The local pairs its Hessian can fill: a body's p with itself, and a direction row's two
    /// moving terms with each other.
    pub fn hessian_entries(&self) -> Vec<(usize, usize)> {
        let [oa, ob] = self.offsets();
        let mut out = Vec::new();
        let square = |r: std::ops::Range<usize>| r.clone().flat_map(move |i| r.clone().map(move |j| (i, j)));
        let drive = self.drive.iter().flat_map(|d| [&d.x, &d.y]);
        let rows: Vec<&[Term; 2]> = self.points.iter().chain(&self.directions).chain(drive).collect();
        for [a, b] in &rows {
            out.extend(square(a.curved_columns(oa)));
            out.extend(square(b.curved_columns(ob)));
        }
        for [a, b] in &rows[usize::from(self.points.is_some())..] {
            if a.moves() && b.moves() {
                for i in oa..oa + self.columns[0] {
                    for j in ob..ob + self.columns[1] {
                        out.extend([(i, j), (j, i)]);
                    }
                }
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The force F = −λ₀…₂ [N] marker b's side applies to marker a's at its point, and the moment
    /// M = −Σ λ_i w d_a × d_b [N·m] of the direction rows and the drive (a virtual rotation δπ of
    /// a's side changes d_a·d_b by δπ·(d_a × d_b)): [F, M] at time t.
    pub fn reaction(&self, q: &[f64], t: f64, lambda: &[f64]) -> [f64; 6] {
        let mut out = [0.0; 6];
        let mut row = 0;
        if self.points.is_some() {
            out[..3].copy_from_slice(&[-lambda[0], -lambda[1], -lambda[2]]);
            row = 3;
        }
        let mut moment = Vec3::zeros();
        for (i, terms) in self.dot_rows(t).enumerate() {
            for (w, [a, b]) in terms {
                moment -= a.value(q).cross(&b.value(q)) * (w * lambda[row + i]);
            }
        }
        out[3..].copy_from_slice(moment.as_slice());
        out
    }

    /// The drive's row, if any: (its index, Φ_t, Φ_tt + 2Φ_tq q̇) at (q, q̇, t), with X = x_a·x_b,
    /// Y = y_a·x_b: Φ_t = −ḟ(sin f Y + cos f X), Φ_tt = −f̈(sin f Y + cos f X) − ḟ²(cos f Y − sin f X),
    /// Φ_tq q̇ = −ḟ(sin f Ẏ + cos f Ẋ).
    pub fn time_derivatives(&self, q: &[f64], v: &[f64], t: f64) -> Option<(usize, f64, f64)> {
        let d = self.drive.as_ref()?;
        let (f, f1, f2) = d.function.evaluate(t);
        let (s, c) = f.sin_cos();
        let dot = |[a, b]: &[Term; 2]| a.value(q).dot(&b.value(q));
        let rate = |[a, b]: &[Term; 2]| a.rate(q, v).dot(&b.value(q)) + a.value(q).dot(&b.rate(q, v));
        let (x, y, dx, dy) = (dot(&d.x), dot(&d.y), rate(&d.x), rate(&d.y));
        let phi_t = -f1 * (s * y + c * x);
        let phi_tt = -f2 * (s * y + c * x) - f1 * f1 * (c * y - s * x) - 2.0 * f1 * (s * dy + c * dx);
        Some((self.rows() - 1, phi_t, phi_tt))
    }
}

#[cfg(test)]
mod tests;
