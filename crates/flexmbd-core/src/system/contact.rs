//! Unilateral contact between a beam's surface and a rigid obstacle (a circle or a straight line on
//! the ground or on a rigid body), as a penalty line load on the cubic centre line.
//!
//! The beam's surface lies at the offset h from its centre line r(s). The penetration is
//! δ(s) = R + h − |r − c| for a circle of centre c and radius R, δ(s) = h − n·(r − p₀) for a line
//! through p₀ with unit normal n (the beam is kept on n's side). Where δ > 0 the obstacle presses
//! with p = max(0, kδ + cδ̇) per unit length [N/m] along the contact normal n_c (from the
//! obstacle to the beam), and Coulomb friction −μ p ρ(w) along the tangent t_c = e_z × n_c with
//! w the slip speed t_c·(ṙ − v_o) against the obstacle's surface point, ρ(w) = w/√(w² + v_ε²).
//!
//! Each element's penetrated intervals are found exactly: δ is sampled at nine points, its maxima
//! between them located, and each sign change between these monotone pieces bracketed and solved.
//! Each interval is integrated with five Gauss points. The load is zero at the ends of an interval,
//! so the contact force is continuous as the contact moves along an element and from one element to
//! the next, and its derivative needs no term for the moving ends. The force acts at the surface
//! point x_s = r − h n_c: on the centre line as F and the couple −hτ of the friction; the slip is
//! that of the surface point, w = t_c·(ṙ − v_o) − hφ̇ with φ̇ the section's rate of turn. The
//! iteration matrix takes the exact derivatives of the normal force in the beam's and the obstacle
//! body's coordinates; those of the friction force in the velocities and of its magnitude in the
//! positions, not those of the friction direction, the couple or the section's turn (Newton's
//! method then converges linearly where friction acts).

pub mod beam_surface;
pub(super) mod penetration;
mod point;

pub use penetration::BoundingBox;

use super::marker::Marker;
use crate::math::{gauss_legendre_unit, perp, rotate, Vec2, Vec8};
use crate::model::Friction;
use nalgebra::SMatrix;

/// Gauss points per penetrated interval.
const GAUSS_POINTS: usize = 5;

/// The shape of an obstacle.
#[derive(Clone, Debug)]
pub enum Obstacle {
    /// The surface of a beam (see [`beam_surface`]).
    Beam {
        /// Index of the beam.
        beam: usize,
        /// Distance h_o of its surface from its centre line [m].
        offset: f64,
    },
    /// A circle of radius R [m] about the marker's point.
    Circle {
        /// Centre.
        marker: Marker,
        /// Radius R [m].
        radius: f64,
    },
    /// The line through the marker's point at `angle` [rad] from the marker's direction; the beam is
    /// kept on its left.
    Line {
        /// A point of the line and the reference direction.
        marker: Marker,
        /// Direction of the line relative to the marker's [rad].
        angle: f64,
    },
}

/// A beam–obstacle contact of the assembled system.
#[derive(Clone, Debug)]
pub struct Contact {
    /// Name of the contact.
    pub name: String,
    /// Index of the beam.
    pub beam: usize,
    /// The obstacle.
    pub obstacle: Obstacle,
    /// Penalty stiffness k per unit length [N/m²].
    pub stiffness: f64,
    /// Penalty damping c per unit length [N·s/m²].
    pub damping: f64,
    /// Coulomb friction, if any.
    pub friction: Option<Friction>,
    /// Distance h of the contacting surface from the centre line [m].
    pub offset: f64,
}

/// The obstacle's place and motion at one state.
#[derive(Clone, Copy, Debug)]
pub struct ObstacleState {
    /// Circle centre or line point [m].
    point: Vec2,
    /// Circle radius, or None for a line with this unit normal.
    shape: Shape,
    /// The rigid body carrying it: coordinates, position [m], velocity [m/s], angular velocity [rad/s].
    body: Option<Body>,
}

#[derive(Clone, Copy, Debug)]
enum Shape {
    Circle(f64),
    Line(Vec2),
}

#[derive(Clone, Copy, Debug)]
struct Body {
    position: Vec2,
    velocity: Vec2,
    omega: f64,
}

impl ObstacleState {
    /// Velocity of the obstacle's material point at x [m/s].
    fn velocity_at(&self, x: Vec2) -> Vec2 {
        self.body
            .map_or(Vec2::zeros(), |b| b.velocity + perp(x - b.position) * b.omega)
    }
}

/// What a contact applies to one element: its generalized force on the element's coordinates and
/// on the obstacle's body, their derivatives for the iteration matrix (−∂Q/∂q, −∂Q/∂q̇), and the
/// generalized force of each Gauss point (for the section forces).
#[derive(Clone, Debug)]
pub struct ElementContact {
    /// Index of the element in its beam.
    pub element: usize,
    /// Generalized force Q_e [N, N·m].
    pub force: Vec8,
    /// Generalized force on the obstacle's body [F_x, F_y, M_z].
    pub body_force: [f64; 3],
    /// −∂Q/∂q over [element's 8, body's 3] coordinates.
    pub stiffness: SMatrix<f64, 11, 11>,
    /// −∂Q/∂q̇ over the same coordinates.
    pub damping: SMatrix<f64, 11, 11>,
    /// (ξ, Q at that Gauss point) of each Gauss point in contact.
    pub points: Vec<(f64, Vec8)>,
    /// Resultant normal force ∫p ds [N] and friction force ∫τ ds [N] on the beam.
    pub normal: f64,
    /// See `normal`.
    pub friction: f64,
    /// ∫ s p ds over the element [N·m], in the element's own ξ·L (for the contact point).
    pub moment_along: f64,
    /// Elastic energy ∫ ½kδ² ds [J] and dissipated power ∫ (p − kδ)δ̇ + μpρw ds [W].
    pub energy: f64,
    /// See `energy`.
    pub dissipation: f64,
}

impl Contact {
    /// Whether the contact dissipates energy (it has damping or friction).
    pub fn dissipates(&self) -> bool {
        self.damping != 0.0 || self.friction.is_some()
    }

    /// The coordinates of the rigid body carrying the obstacle, if it moves.
    pub fn body_dofs(&self) -> Option<[usize; 3]> {
        match &self.obstacle {
            Obstacle::Circle { marker, .. } | Obstacle::Line { marker, .. } => match marker {
                Marker::Rigid { dofs, .. } => Some(*dofs),
                _ => None,
            },
            Obstacle::Beam { .. } => None,
        }
    }

    /// The beam whose surface is the obstacle and that surface's offset [m], if it is one.
    pub fn surface(&self) -> Option<(usize, f64)> {
        match self.obstacle {
            Obstacle::Beam { beam, offset } => Some((beam, offset)),
            _ => None,
        }
    }

    /// The rigid obstacle's place and motion at (q, q̇) (a beam's surface has one per point of
    /// the contact's beam, see [`beam_surface`]).
    pub fn obstacle_state(&self, q: &[f64], v: &[f64]) -> ObstacleState {
        let (marker, shape) = match &self.obstacle {
            Obstacle::Beam { .. } => unreachable!("a beam's surface has a state per point"),
            Obstacle::Circle { marker, radius } => (marker, Shape::Circle(*radius)),
            Obstacle::Line { marker, angle } => {
                let k = marker.kinematics(q);
                (marker, Shape::Line(perp(rotate(*angle, k.direction.normalize()))))
            }
        };
        let body = match marker {
            Marker::Rigid { dofs, .. } => Some(Body {
                position: Vec2::new(q[dofs[0]], q[dofs[1]]),
                velocity: Vec2::new(v[dofs[0]], v[dofs[1]]),
                omega: v[dofs[2]],
            }),
            _ => None,
        };
        ObstacleState {
            point: marker.kinematics(q).position,
            shape,
            body,
        }
    }

    /// The contact's action on element `element` (length l, coordinates e, velocities ė), None
    /// where it does not touch; its derivatives only if `tangent` (else left at zero).
    pub fn element_contact(
        &self,
        o: &ObstacleState,
        element: usize,
        l: f64,
        e: &Vec8,
        edot: &Vec8,
        tangent: bool,
    ) -> Option<ElementContact> {
        if !self.may_touch(o, e, l) {
            return None;
        }
        let intervals = self.penetrated(o, e, l);
        if intervals.is_empty() {
            return None;
        }
        let mut out = ElementContact {
            element,
            force: Vec8::zeros(),
            body_force: [0.0; 3],
            stiffness: SMatrix::zeros(),
            damping: SMatrix::zeros(),
            points: Vec::with_capacity(GAUSS_POINTS * intervals.len()),
            normal: 0.0,
            friction: 0.0,
            moment_along: 0.0,
            energy: 0.0,
            dissipation: 0.0,
        };
        let (gauss, weights) = gauss_legendre_unit(GAUSS_POINTS);
        for (a, b) in intervals {
            for (&x, &wg) in gauss.iter().zip(weights) {
                let xi = a + (b - a) * x;
                let Some(p) = self.point_action(o, xi, l, e, edot, (b - a) * l * wg, tangent) else {
                    continue;
                };
                out.force += p.force;
                out.points.push((xi, p.force));
                out.normal += p.normal;
                out.friction += p.friction;
                out.moment_along += xi * l * p.normal;
                out.energy += p.energy;
                out.dissipation += p.dissipation;
                for k in 0..3 {
                    out.body_force[k] += p.body_force[k];
                }
                if let Some(t) = &p.tangents {
                    out.stiffness += t.stiffness;
                    out.damping += t.damping;
                }
            }
        }
        Some(out)
    }
}

/// The contact force's resultant at a state, for sensors: the smallest gap [m] (negative: the
/// largest penetration), the normal and friction forces [N] and the arc length [m] of the normal
/// force's centre (of the nearest point while apart).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ContactResultant {
    /// min (−δ) over the beam [m].
    pub gap: f64,
    /// ∫ p ds [N].
    pub normal: f64,
    /// ∫ τ ds [N], along e_z × n_c.
    pub friction: f64,
    /// Arc length of the contact point [m].
    pub arc_length: f64,
}

#[cfg(test)]
mod tests;
