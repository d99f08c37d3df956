//! A joint of a spatial model between markers a and b (either may be the ground): points that
//! coincide, r_a − r_b = 0 (three rows), or a point that slides along an axis fixed in a,
//! e_i·(r_b − r_a) = c_i for the two normals e_i of the axis (a prismatic joint), and directions
//! kept perpendicular, d_a·d_b = 0 (one row each). A spherical joint is the points; a revolute
//! joint adds z_a·x_b = z_a·y_b = 0 (b's vectors equal a's axes at the start), a weld and a
//! prismatic joint x_a·y_b = y_a·z_b = z_a·x_b = 0; a beam's point has no frame, so at a beam its
//! slope r′ stands for the direction: r′·e₁ = r′·e₂ = 0 (e ⊥ the start tangent) holds its tangent
//! in a weld or clamp (the cable has no twist to hold), r′·z = 0 keeps it normal to a hinge's
//! axis. A driven revolute joint adds cos f (y_a·x_b) − sin f (x_a·x_b) = 0: b turned from a by
//! f(t) about z_a. Each vector is a [`Term`] of its marker's coordinates; every row after the
//! points is a weighted sum of products u·v of two terms, of either side.

use super::constraint::{ConstraintHessian, ConstraintJacobian};
use super::spatial_beam::BeamPoint;
use super::spatial_marker::{Product, Term};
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

/// A row Σ_k w_k u_k·v_k − c of up to two weighted products and a constant c.
type DotRow<'a> = ([(f64, Product<'a>); 2], f64);

/// A prismatic joint's slide: b's point r_b moves along an axis fixed in a at r_a,
/// e_i·(r_b − r_a) = c_i for the axis' two normals e_i (terms of a) and their start values c_i.
#[derive(Clone, Debug)]
pub struct Slide {
    /// r_a and r_b.
    pub points: [Term; 2],
    /// (e_i, c_i [m]) of the two rows.
    pub normals: [(Term, f64); 2],
}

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
    /// The slide of a prismatic joint (in place of the points).
    pub slide: Option<Slide>,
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
        3 * usize::from(self.points.is_some())
            + 2 * usize::from(self.slide.is_some())
            + self.directions.len()
            + usize::from(self.drive.is_some())
    }

    /// u·v with u of side `sides[0]` (0 for a, 1 for b) and v of side `sides[1]`.
    fn product<'a>(&self, u: &'a Term, v: &'a Term, sides: [usize; 2]) -> Product<'a> {
        let at = sides.map(|k| if k == 0 { 0 } else { self.columns[0] });
        Product {
            u,
            v,
            at,
            columns: sides.map(|k| self.columns[k]),
        }
    }

    /// The rows after the points at time t: the slide's e_i·r_b − e_i·r_a − c_i, each d_a·d_b,
    /// and the drive's weighted pair.
    fn dot_rows<'a>(&'a self, t: f64) -> impl Iterator<Item = DotRow<'a>> {
        let across = |[a, b]: &'a [Term; 2]| self.product(a, b, [0, 1]);
        let slides = self.slide.iter().flat_map(move |s| {
            s.normals.iter().map(move |(e, c)| {
                (
                    [
                        (1.0, self.product(e, &s.points[1], [0, 1])),
                        (-1.0, self.product(e, &s.points[0], [0, 0])),
                    ],
                    *c,
                )
            })
        });
        let plain = self
            .directions
            .iter()
            .map(move |pair| ([(1.0, across(pair)), (0.0, across(pair))], 0.0));
        let drive = self.drive.iter().map(move |d| {
            let (s, c) = d.function.value(t).sin_cos();
            ([(c, across(&d.y)), (-s, across(&d.x))], 0.0)
        });
        slides.chain(plain).chain(drive)
    }

    /// The beam point among the joint's terms, if one of its markers is one (at most one is).
    pub fn beam_point(&self) -> Option<&BeamPoint> {
        let pairs = self.points.iter().chain(&self.directions);
        pairs.flatten().find_map(|t| match t {
            Term::Beam { point, .. } => Some(point),
            _ => None,
        })
    }

    /// The rows before the dot rows: the points' three.
    fn point_rows(&self) -> usize {
        3 * usize::from(self.points.is_some())
    }

    /// Φ and Φ_q (local columns) at (q, t).
    pub fn evaluate(&self, q: &[f64], t: f64, phi: &mut [f64], jac: &mut ConstraintJacobian) {
        if let Some([a, b]) = &self.points {
            let gap = a.value(q) - b.value(q);
            phi[..3].copy_from_slice(gap.as_slice());
            a.add_jacobian(q, jac, 0, 0, 1.0);
            b.add_jacobian(q, jac, 0, self.columns[0], -1.0);
        }
        let first = self.point_rows();
        for (i, (products, constant)) in self.dot_rows(t).enumerate() {
            let row = first + i;
            phi[row] = -constant;
            for (w, p) in products.iter().filter(|(w, _)| *w != 0.0) {
                phi[row] += w * p.value(q);
                p.add_gradient(q, *w, jac, row);
            }
        }
    }

    /// Σ_i λ_i ∂²Φ_i/∂q² over the local columns at (q, t).
    pub fn hessian(&self, q: &[f64], t: f64, lambda: &[f64]) -> ConstraintHessian {
        let mut h = ConstraintHessian::zeros();
        if let Some([a, b]) = &self.points {
            let mu = Vec3::new(lambda[0], lambda[1], lambda[2]);
            a.add_hessian(&mu, &mut h, 0, 1.0);
            b.add_hessian(&mu, &mut h, self.columns[0], -1.0);
        }
        let first = self.point_rows();
        for (i, (products, _)) in self.dot_rows(t).enumerate() {
            for (w, p) in products.iter().filter(|(w, _)| *w != 0.0) {
                p.add_hessian(q, w * lambda[first + i], &mut h);
            }
        }
        h
    }

    /// The local pairs its Hessian can fill: a body's p with itself, and a product's two moving
    /// terms with each other.
    pub fn hessian_entries(&self) -> Vec<(usize, usize)> {
        let mut out = Vec::new();
        if let Some([a, b]) = &self.points {
            // r_a − r_b: each side's own curvature, no products
            for (term, at) in [(a, 0), (b, self.columns[0])] {
                let r = term.curved_columns(at);
                out.extend(r.clone().flat_map(|i| r.clone().map(move |j| (i, j))));
            }
        }
        // any time: the drive's weights only scale its products
        for (products, _) in self.dot_rows(0.0) {
            for (_, p) in &products {
                p.hessian_entries(&mut out);
            }
        }
        out.sort_unstable();
        out.dedup();
        out
    }

    /// The force F [N] marker b's side applies to marker a's at its point, −λ₀…₂ of the points or
    /// Σ λ_i e_i of a slide, and the moment M = −Σ λ_i w u × v [N·m] of the rows after the points
    /// (a virtual rotation δπ of a's side about its point turns its vectors, changing u·v by
    /// δπ·(u × v)): [F, M] at time t.
    pub fn reaction(&self, q: &[f64], t: f64, lambda: &[f64]) -> [f64; 6] {
        let mut force = Vec3::zeros();
        if self.points.is_some() {
            force = -Vec3::new(lambda[0], lambda[1], lambda[2]);
        }
        let first = self.point_rows();
        if let Some(s) = &self.slide {
            for (i, (e, _)) in s.normals.iter().enumerate() {
                force += e.value(q) * lambda[first + i];
            }
        }
        let mut moment = Vec3::zeros();
        for (i, (products, _)) in self.dot_rows(t).enumerate() {
            for (w, p) in &products {
                moment -= p.u.value(q).cross(&p.v.value(q)) * (w * lambda[first + i]);
            }
        }
        let mut out = [0.0; 6];
        out[..3].copy_from_slice(force.as_slice());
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
