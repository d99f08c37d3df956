//! Contact of a beam's surface with a beam's surface: another beam's, or another part of its own.
//!
//! Each point r(ξ) of the contact's beam (surface at h) is paired with the nearest point r_o of the
//! obstacle beam's centre line (surface at h_o) on the elements the broad phase gives it:
//! δ = h + h_o − |r − r_o| along n = (r − r_o)/|r − r_o|, the obstacle's normal there. As r_o is
//! the nearest point, ∂|r − r_o|/∂ξ_o = 0: the normal force is the gradient of the penalty energy
//! ∫½kδ² ds with ξ_o held, and the obstacle's section takes the opposite force at its surface point,
//! mapped to its element's coordinates by J = ∂(r_o, φ_o)/∂e_o. The penetrated intervals are found
//! as for a rigid obstacle, and each Gauss point acts on the obstacle element nearest to it.
//!
//! The law at a point is that of the obstacle's tangent line there, r_o + h_o n, carried by the
//! obstacle's section (at ṙ_o, turning at φ̇_o), so the iteration matrix turns n with the section,
//! not about r_o: as the nearest point slides along the obstacle, n keeps to its normal (a circle
//! about r_o would turn it by p/|r − r_o| per metre, a term that sliding cancels). What the matrix
//! leaves out, the terms of ∂ξ_o/∂q, is of the order δ/l and δκ_o of the normal stiffness k.

use super::penetration::{penetrated_intervals, BoundingBox, SAMPLES};
use super::point::shape_matrix;
use super::{Body, Contact, ObstacleState, Shape, GAUSS_POINTS};
use crate::element::hermite::HermiteShape;
use crate::math::{cross, gauss_legendre_unit, perp, Vec2, Vec8};
use crate::system::beam::nearest_on_element;
use nalgebra::SMatrix;

/// A block over the two elements' 16 coordinates: the contact beam's, then the obstacle beam's.
pub type Block16 = SMatrix<f64, 16, 16>;

/// An element at one state: its index in its beam, coordinates, velocities, length [m], the arc
/// length of its first node [m] and the box of its centre line.
#[derive(Clone, Debug)]
pub struct ElementState {
    /// Index in its beam.
    pub index: usize,
    /// Coordinates e.
    pub e: Vec8,
    /// Velocities ė.
    pub edot: Vec8,
    /// Length l [m].
    pub length: f64,
    /// Arc length of ξ = 0 [m].
    pub start: f64,
    bounds: BoundingBox,
}

impl ElementState {
    /// The element `index` with coordinates e, velocities ė, length l [m], starting at arc length
    /// `start` [m].
    pub fn new(index: usize, e: Vec8, edot: Vec8, length: f64, start: f64) -> Self {
        ElementState {
            index,
            bounds: BoundingBox::of_element(&e, length),
            e,
            edot,
            length,
            start,
        }
    }

    /// Arc length of the point ξ [m].
    pub fn arc_length(&self, xi: f64) -> f64 {
        self.start + xi * self.length
    }
}

/// What a contact applies between an element of its beam and an element of the obstacle beam.
#[derive(Clone, Debug)]
pub struct PairContact {
    /// Index of the contact beam's element.
    pub element: usize,
    /// Index of the obstacle beam's element.
    pub other: usize,
    /// Generalized forces on the two elements [N, N·m].
    pub force: Vec8,
    /// See `force`.
    pub other_force: Vec8,
    /// −∂Q/∂q and −∂Q/∂q̇ over both elements' coordinates.
    pub stiffness: Block16,
    /// See `stiffness`.
    pub damping: Block16,
    /// (ξ, Q at that Gauss point) on each element, for the section forces.
    pub points: Vec<(f64, Vec8)>,
    /// See `points`.
    pub other_points: Vec<(f64, Vec8)>,
    /// ∫p ds, ∫τ ds [N] on the contact beam, ∫ s p ds [N·m] in the element's own ξ·l.
    pub normal: f64,
    /// See `normal`.
    pub friction: f64,
    /// See `normal`.
    pub moment_along: f64,
    /// ∫½kδ² ds [J] and the dissipated power [W].
    pub energy: f64,
    /// See `energy`.
    pub dissipation: f64,
}

/// The obstacle beam's nearest point: which of the elements, its ξ, its centre-line point [m],
/// the distance to it [m] and, once known, the unit normal n from it to the point.
#[derive(Clone, Copy, Debug)]
struct Nearest {
    element: usize,
    xi: f64,
    point: Vec2,
    distance: f64,
    normal: Vec2,
}

impl Contact {
    /// In self-contact, the arc length π(h + h_o)/2 [m] beyond a point where the part of the beam
    /// it is tested against begins (the arc of a fold whose runs just touch); None between beams.
    pub fn exclusion(&self) -> Option<f64> {
        let (beam, offset) = self.surface().expect("a contact with a beam's surface");
        (beam == self.beam).then_some(0.5 * std::f64::consts::PI * (self.offset + offset))
    }

    /// The obstacle surface's offset h_o [m] and the [`Self::exclusion`].
    fn surface_geometry(&self) -> (f64, Option<f64>) {
        (
            self.surface().expect("a contact with a beam's surface").1,
            self.exclusion(),
        )
    }

    /// The point of `others` nearest to the centre-line point r at arc length s; in self-contact
    /// (`exclusion`), of the part of the beam beyond s + exclusion: each pair of points once.
    fn nearest(&self, r: Vec2, s: f64, others: &[ElementState], exclusion: Option<f64>) -> Option<Nearest> {
        let mut best: Option<Nearest> = None;
        // nearest box first: an element whose box lies farther than the best point cannot hold a nearer one
        let mut order: Vec<(f64, usize)> = others.iter().map(|o| o.bounds.distance_to(r)).zip(0..).collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (bound, k) in order {
            if best.is_some_and(|b| bound >= b.distance) {
                break;
            }
            let o = &others[k];
            let xi = nearest_on_element(r, &o.e, o.length);
            if exclusion.is_some_and(|x| o.arc_length(xi) - s < x) {
                continue;
            }
            let point = HermiteShape::at(xi, o.length).position(&o.e);
            let distance = (r - point).norm();
            if best.is_none_or(|b| distance < b.distance) {
                best = Some(Nearest {
                    element: k,
                    xi,
                    point,
                    distance,
                    normal: Vec2::zeros(),
                });
            }
        }
        best
    }

    /// Penetration δ and dδ/dξ at ξ of `element` against `others` (δ = −(h + h_o) where none
    /// counts), with the nearest point.
    fn surface_penetration(
        &self,
        element: &ElementState,
        xi: f64,
        others: &[ElementState],
    ) -> ((f64, f64), Option<Nearest>) {
        let (offset, exclusion) = self.surface_geometry();
        let reach = self.offset + offset;
        let shape = HermiteShape::at(xi, element.length);
        let r = shape.position(&element.e);
        match self.nearest(r, element.arc_length(xi), others, exclusion) {
            Some(n) if n.distance > 0.0 => {
                let normal = (r - n.point) / n.distance;
                let rate = -normal.dot(&shape.slope(&element.e)) * element.length;
                ((reach - n.distance, rate), Some(Nearest { normal, ..n }))
            }
            _ => ((-reach, 0.0), None),
        }
    }

    /// The contact's action between `element` of its beam and each of `others` of the obstacle
    /// beam that it touches (derivatives only if `tangent`).
    pub fn pair_contacts(&self, element: &ElementState, others: &[ElementState], tangent: bool) -> Vec<PairContact> {
        let (offset, _) = self.surface_geometry();
        let intervals = penetrated_intervals(|xi| self.surface_penetration(element, xi, others).0);
        let mut out: Vec<PairContact> = Vec::new();
        let (gauss, weights) = gauss_legendre_unit(GAUSS_POINTS);
        let l = element.length;
        for (a, b) in intervals {
            for (&x, &wg) in gauss.iter().zip(weights) {
                let xi = a + (b - a) * x;
                let (_, Some(n)) = self.surface_penetration(element, xi, others) else {
                    continue;
                };
                let other = &others[n.element];
                let shape = HermiteShape::at(n.xi, other.length);
                let (slope, slope_rate) = (shape.slope(&other.e), shape.slope(&other.edot));
                let o = ObstacleState {
                    point: n.point + n.normal * offset,
                    shape: Shape::Line(n.normal),
                    body: Some(Body {
                        position: n.point,
                        velocity: shape.position(&other.edot),
                        omega: cross(slope, slope_rate) / slope.norm_squared(),
                    }),
                };
                let ds = (b - a) * l * wg;
                let Some(p) = self.point_action(&o, xi, l, &element.e, &element.edot, ds, tangent) else {
                    continue;
                };
                // J = ∂(x_o, y_o, φ_o)/∂e_o
                let mut j = SMatrix::<f64, 3, 8>::zeros();
                j.fixed_view_mut::<2, 8>(0, 0).copy_from(&shape_matrix(&shape.s));
                let turn = shape_matrix(&shape.sx).transpose() * (perp(slope) / slope.norm_squared());
                j.set_row(2, &turn.transpose());
                let other_force = j.transpose() * nalgebra::Vector3::from(p.body_force);
                let index = match out.iter().position(|c| c.other == other.index) {
                    Some(k) => k,
                    None => {
                        out.push(PairContact {
                            element: element.index,
                            other: other.index,
                            force: Vec8::zeros(),
                            other_force: Vec8::zeros(),
                            stiffness: Block16::zeros(),
                            damping: Block16::zeros(),
                            points: Vec::new(),
                            other_points: Vec::new(),
                            normal: 0.0,
                            friction: 0.0,
                            moment_along: 0.0,
                            energy: 0.0,
                            dissipation: 0.0,
                        });
                        out.len() - 1
                    }
                };
                let c = &mut out[index];
                c.force += p.force;
                c.other_force += other_force;
                c.points.push((xi, p.force));
                c.other_points.push((n.xi, other_force));
                c.normal += p.normal;
                c.friction += p.friction;
                c.moment_along += xi * l * p.normal;
                c.energy += p.energy;
                c.dissipation += p.dissipation;
                if let Some(t) = &p.tangents {
                    for (m, k) in [(&mut c.stiffness, &t.stiffness), (&mut c.damping, &t.damping)] {
                        let (ee, eb) = (k.fixed_view::<8, 8>(0, 0), k.fixed_view::<8, 3>(0, 8));
                        let (be, bb) = (k.fixed_view::<3, 8>(8, 0), k.fixed_view::<3, 3>(8, 8));
                        let mut view = m.fixed_view_mut::<8, 8>(0, 0);
                        view += ee;
                        let mut view = m.fixed_view_mut::<8, 8>(0, 8);
                        view += eb * j;
                        let mut view = m.fixed_view_mut::<8, 8>(8, 0);
                        view += j.transpose() * be;
                        let mut view = m.fixed_view_mut::<8, 8>(8, 8);
                        view += j.transpose() * bb * j;
                    }
                }
            }
        }
        out
    }

    /// The smallest gap [m] between `element`'s surface and the obstacle surface on `others`, and
    /// the ξ where it is (over 4·SAMPLES + 1 points).
    pub fn pair_gap(&self, element: &ElementState, others: &[ElementState]) -> (f64, f64) {
        let mut best = (f64::INFINITY, 0.0);
        for k in 0..=4 * SAMPLES {
            let xi = k as f64 / (4 * SAMPLES) as f64;
            if let ((delta, _), Some(_)) = self.surface_penetration(element, xi, others) {
                if -delta < best.0 {
                    best = (-delta, xi);
                }
            }
        }
        best
    }

    /// The largest α ∈ [0, 1] for which `element` moving from `element[0]` towards `element[1]`, the
    /// obstacle's elements from `others[0]` towards `others[1]` (all linearly), takes none of its
    /// samples deeper into the obstacle's surface than `depth` [m] beyond where it was: the
    /// distance to the nearest point at the start, measured along its normal as both move.
    pub fn pair_step_length(&self, element: [&ElementState; 2], others: [&[ElementState]; 2], depth: f64) -> f64 {
        let (offset, exclusion) = self.surface_geometry();
        let reach = self.offset + offset;
        let mut alpha: f64 = 1.0;
        for k in 0..=SAMPLES {
            let xi = k as f64 / SAMPLES as f64;
            let shape = HermiteShape::at(xi, element[0].length);
            let r0 = shape.position(&element[0].e);
            let Some(n) = self.nearest(r0, element[0].arc_length(xi), others[0], exclusion) else {
                continue;
            };
            if n.distance <= 0.0 {
                continue;
            }
            let normal = (r0 - n.point) / n.distance;
            let other = &others[1][n.element];
            let point1 = HermiteShape::at(n.xi, other.length).position(&other.e);
            let d1 = normal.dot(&(shape.position(&element[1].e) - point1));
            let allowed = reach - (reach - n.distance).max(0.0) - depth;
            if d1 < allowed {
                alpha = alpha.min(((n.distance - allowed) / (n.distance - d1)).clamp(0.0, 1.0));
            }
        }
        alpha
    }
}
