//! A point pressing a beam where it runs along it ([`crate::model::PointContactSpec`]).
//!
//! With e the coordinates of the element holding s(t), S its shape functions at ξ(s) and p the
//! pressing point (marker a, Jacobian J): r = S e, ṙ = S ė + S′e ṡ, δ = h − (r − p)·d,
//! δ̇ = −(ṙ − ṗ)·d, and while δ > 0, F = max(0, kδ + cδ̇). The generalized forces are −F Sᵀd on
//! the element and +F Jᵀd on the point's coordinates (the potential ½kδ² and the damper's
//! force), so the iteration matrix takes k (Sᵀd − Jᵀd)(dᵀS − dᵀJ) in stiffness, the same with c in
//! damping, and the moving point's −c ṡ S′ term; the rotation of a body's lever arm adds
//! F ∂²(p·d)/∂q².

use super::marker::Marker;
use crate::element::hermite::HermiteShape;
use crate::geometry::BeamGeometry;
use crate::math::{Vec2, Vec8};
use crate::time_function::TimeFunction;

/// A point contact of the assembled system.
#[derive(Clone, Debug)]
pub struct PointContact {
    /// Name of the contact.
    pub name: String,
    /// The pressing point.
    pub marker: Marker,
    /// Index of the beam pressed.
    pub beam: usize,
    /// The beam's geometry, to find the element and ξ of s(t).
    pub geometry: BeamGeometry,
    /// The eight coordinates of each element of the beam.
    pub element_dofs: Vec<[usize; 8]>,
    /// Reference arc length s(t) [m].
    pub position: TimeFunction,
    /// Stiffness k [N/m].
    pub stiffness: f64,
    /// Damping c [N·s/m].
    pub damping: f64,
    /// Distance h of the surface pressed from the centre line [m].
    pub offset: f64,
    /// Unit direction d the point pushes the beam in.
    pub direction: Vec2,
}

/// Where a point contact presses at (q, q̇, t).
#[derive(Clone, Debug)]
pub struct Touch {
    /// The element under the point.
    pub element: usize,
    /// Local coordinate ξ of s(t).
    pub xi: f64,
    /// Arc length s(t) [m].
    pub arc_length: f64,
    /// Shape functions at ξ.
    pub shape: HermiteShape,
    /// Gap −δ [m] (negative: the penetration).
    pub gap: f64,
    /// Force F ≥ 0 on the beam along d [N].
    pub force: f64,
    /// Rate ṡ [m/s].
    pub speed: f64,
}

impl PointContact {
    /// The contact at (q, q̇, t); None while s(t) is off the beam.
    pub fn touch(&self, q: &[f64], v: &[f64], t: f64) -> Option<Touch> {
        let (s, ds, _) = self.position.evaluate(t);
        let (element, xi) = self.geometry.locate(s)?;
        let shape = HermiteShape::at(xi, self.geometry.element_length(element));
        let dofs = &self.element_dofs[element];
        let e = Vec8::from_fn(|i, _| q[dofs[i]]);
        let ed = Vec8::from_fn(|i, _| v[dofs[i]]);
        let k = self.marker.kinematics(q);
        let p_dot: Vec2 = self
            .marker
            .dofs()
            .iter()
            .enumerate()
            .map(|(j, &d)| k.position_jacobian.column(j) * v[d])
            .sum();
        let d = self.direction;
        let delta = self.offset - (shape.position(&e) - k.position).dot(&d);
        let delta_dot = -(shape.position(&ed) + shape.slope(&e) * ds - p_dot).dot(&d);
        let force = if delta > 0.0 {
            (self.stiffness * delta + self.damping * delta_dot).max(0.0)
        } else {
            0.0
        };
        Some(Touch {
            element,
            xi,
            arc_length: s,
            shape,
            gap: -delta,
            force,
            speed: ds,
        })
    }

    /// The coordinates the contact couples at `touch`: the marker's, then the element's.
    pub fn dofs(&self, touch: &Touch) -> Vec<usize> {
        let mut dofs = self.marker.dofs().to_vec();
        dofs.extend_from_slice(&self.element_dofs[touch.element]);
        dofs
    }

    /// ∂δ/∂q over [`Self::dofs`]: Jᵀd for the point, −Sᵀd for the element.
    fn gradient(&self, q: &[f64], touch: &Touch) -> Vec<f64> {
        let k = self.marker.kinematics(q);
        let d = self.direction;
        let mut g: Vec<f64> = (0..self.marker.dofs().len())
            .map(|j| k.position_jacobian.column(j).dot(&d))
            .collect();
        g.extend((0..8).map(|i| -touch.shape.s[i / 2] * d[i % 2]));
        g
    }

    /// The generalized force on [`Self::dofs`] that the residual takes (its internal force): +F Jᵀd
    /// on the point, −F Sᵀd on the element.
    pub fn forces(&self, q: &[f64], touch: &Touch) -> Vec<f64> {
        self.gradient(q, touch).iter().map(|g| touch.force * g).collect()
    }

    /// (∂f/∂q, ∂f/∂q̇) of [`Self::forces`] over [`Self::dofs`], row-major (zero while apart or
    /// the damper holds the force at 0).
    pub fn tangents(&self, q: &[f64], touch: &Touch) -> (Vec<f64>, Vec<f64>) {
        let g = self.gradient(q, touch);
        let n = g.len();
        let (mut stiffness, mut damping) = (vec![0.0; n * n], vec![0.0; n * n]);
        if touch.force <= 0.0 {
            return (stiffness, damping);
        }
        // ∂δ̇/∂e of the moving point: −ṡ S′ᵀd on the element's columns
        let m = self.marker.dofs().len();
        let d = self.direction;
        let mut moving = vec![0.0; n];
        for i in 0..8 {
            moving[m + i] = -touch.speed * touch.shape.sx[i / 2] * d[i % 2];
        }
        for r in 0..n {
            for c in 0..n {
                stiffness[r * n + c] = g[r] * (self.stiffness * g[c] + self.damping * moving[c]);
                damping[r * n + c] = self.damping * g[r] * g[c];
            }
        }
        let h = self.marker.position_hessian(q, d * touch.force);
        for r in 0..m {
            for c in 0..m {
                stiffness[r * n + c] += h[(r, c)];
            }
        }
        (stiffness, damping)
    }
}

#[cfg(test)]
mod tests;
