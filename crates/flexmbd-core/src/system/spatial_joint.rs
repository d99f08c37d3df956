//! A joint of a spatial model between markers a and b (either may be the ground): points that
//! coincide, r_a − r_b = 0 (three rows), and directions kept perpendicular, d_a·d_b = 0 (one row
//! each). A spherical joint is the points; a revolute joint adds z_a·x_b = z_a·y_b = 0 (b's
//! vectors equal a's axes at the start), a weld x_a·y_b = y_a·z_b = z_a·x_b = 0; a beam's point
//! has no frame, so at a beam its slope r′ stands for the direction: r′·e₁ = r′·e₂ = 0 (e ⊥ the
//! start tangent) holds its tangent in a weld or clamp (the cable has no twist to hold), r′·z = 0
//! keeps it normal to a hinge's axis. Each vector is a [`Term`] of its marker's coordinates.

use super::constraint::{ConstraintHessian, ConstraintJacobian};
use super::spatial_marker::Term;
use crate::math::Vec3;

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
    /// Numbers of marker a's and b's local columns.
    pub columns: [usize; 2],
}

impl SpatialJoint {
    /// Number of rows.
    pub fn rows(&self) -> usize {
        3 * usize::from(self.points.is_some()) + self.directions.len()
    }

    fn offsets(&self) -> [usize; 2] {
        [0, self.columns[0]]
    }

    /// Φ and Φ_q (local columns) at q.
    pub fn evaluate(&self, q: &[f64], phi: &mut [f64], jac: &mut ConstraintJacobian) {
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
        for (i, [a, b]) in self.directions.iter().enumerate() {
            let (da, db) = (a.value(q), b.value(q));
            phi[row + i] = da.dot(&db);
            // ∂(d_a·d_b)/∂q = d_bᵀJ_a + d_aᵀJ_b, from the terms' rows 0–2
            pair.fill(0.0);
            a.add_jacobian(q, &mut pair, 0, oa, 1.0);
            b.add_jacobian(q, &mut pair, 3, ob, 1.0);
            for c in 0..jac.ncols() {
                jac[(row + i, c)] = (0..3).map(|k| db[k] * pair[(k, c)] + da[k] * pair[(3 + k, c)]).sum();
            }
        }
    }

    /// Σ_i λ_i ∂²Φ_i/∂q² over the local columns.
    pub fn hessian(&self, q: &[f64], lambda: &[f64]) -> ConstraintHessian {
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
        for (i, [a, b]) in self.directions.iter().enumerate() {
            let l = lambda[row + i];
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
        h
    }

    /// The local pairs its Hessian can fill: a body's p with itself, and a direction row's two
    /// moving terms with each other.
    pub fn hessian_entries(&self) -> Vec<(usize, usize)> {
        let [oa, ob] = self.offsets();
        let mut out = Vec::new();
        let square = |r: std::ops::Range<usize>| r.clone().flat_map(move |i| r.clone().map(move |j| (i, j)));
        let rows = self.points.iter().chain(&self.directions);
        for [a, b] in rows {
            out.extend(square(a.curved_columns(oa)));
            out.extend(square(b.curved_columns(ob)));
        }
        for [a, b] in &self.directions {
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
    /// M = −Σ λ_i d_a × d_b [N·m] of the direction rows (a virtual rotation δπ of a's side changes
    /// d_a·d_b by δπ·(d_a × d_b)): [F, M].
    pub fn reaction(&self, q: &[f64], lambda: &[f64]) -> [f64; 6] {
        let mut out = [0.0; 6];
        let mut row = 0;
        if self.points.is_some() {
            out[..3].copy_from_slice(&[-lambda[0], -lambda[1], -lambda[2]]);
            row = 3;
        }
        let moment = (self.directions.iter().enumerate()).fold(Vec3::zeros(), |m, (i, [a, b])| {
            m - a.value(q).cross(&b.value(q)) * lambda[row + i]
        });
        out[3..].copy_from_slice(moment.as_slice());
        out
    }
}

#[cfg(test)]
mod tests;
