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

mod penetration;

pub use penetration::BoundingBox;

use super::marker::Marker;
use crate::element::hermite::HermiteShape;
use crate::math::{cross, gauss_legendre_unit, perp, rotate, Vec2, Vec8};
use crate::model::Friction;
use nalgebra::{Matrix2, SMatrix};

/// 2×8 shape-function matrix S with r = S e.
type ShapeMatrix = SMatrix<f64, 2, 8>;
/// An 8×8 element block.
type Block8 = SMatrix<f64, 8, 8>;
/// 2×3 derivative of a force by a rigid body's coordinates.
type Body2 = SMatrix<f64, 2, 3>;

/// Gauss points per penetrated interval.
const GAUSS_POINTS: usize = 5;

/// The shape of an obstacle.
#[derive(Clone, Debug)]
pub enum Obstacle {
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

fn shape_matrix(w: &[f64; 4]) -> ShapeMatrix {
    let mut m = ShapeMatrix::zeros();
    for i in 0..4 {
        m[(0, 2 * i)] = w[i];
        m[(1, 2 * i + 1)] = w[i];
    }
    m
}

/// The load per unit length at one centre-line point and its derivatives.
struct PointLoad {
    force: Vec2,
    /// ∂F/∂r, ∂F/∂ṙ.
    dr: Matrix2<f64>,
    dv: Matrix2<f64>,
    /// ∂F/∂q_b, ∂F/∂q̇_b of the obstacle's body.
    dq_body: Body2,
    dv_body: Body2,
    /// Surface point of the obstacle where the force acts, and its derivatives by r and q_b.
    surface: Vec2,
    surface_dr: Matrix2<f64>,
    surface_db: Body2,
    pressure: f64,
    friction: f64,
    /// The tangent t_c and ∂τ/∂w of the friction τ = −μpρ(w).
    tangent: Vec2,
    friction_rate: f64,
    energy: f64,
    dissipation: f64,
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
        }
    }

    /// The obstacle's place and motion at (q, q̇).
    pub fn obstacle_state(&self, q: &[f64], v: &[f64]) -> ObstacleState {
        let (marker, shape) = match &self.obstacle {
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

    /// The load per unit length at centre-line point r with velocity ṙ, the section turning at φ̇ [rad/s]
    /// (its surface point then slips by −h φ̇ more along t).
    fn point_load(&self, o: &ObstacleState, r: Vec2, rdot: Vec2, turn_rate: f64) -> Option<PointLoad> {
        let (n, delta, dn) = match o.shape {
            Shape::Line(n) => (n, self.offset - n.dot(&(r - o.point)), Matrix2::zeros()),
            Shape::Circle(radius) => {
                let d = r - o.point;
                let dist = d.norm();
                let n = d / dist;
                (
                    n,
                    radius + self.offset - dist,
                    (Matrix2::identity() - n * n.transpose()) / dist,
                )
            }
        };
        if delta <= 0.0 {
            return None;
        }
        let surface = r - n * self.offset;
        let relative = rdot - o.velocity_at(surface);
        let delta_rate = -n.dot(&relative);
        let pressure = self.stiffness * delta + self.damping * delta_rate;
        // x_s = r − h n: n turns with r about a circle's centre, with the body's angle for a line
        let surface_dr = Matrix2::identity() - dn * self.offset;
        let mut surface_db = Body2::zeros();
        if let Some(b) = &o.body {
            let mut centre = Body2::zeros();
            centre[(0, 0)] = 1.0;
            centre[(1, 1)] = 1.0;
            centre.set_column(2, &perp(o.point - b.position));
            surface_db = match o.shape {
                Shape::Circle(_) => dn * centre * self.offset,
                Shape::Line(_) => {
                    let mut m = Body2::zeros();
                    m.set_column(2, &(-perp(n) * self.offset));
                    m
                }
            };
        }
        if pressure <= 0.0 {
            return Some(PointLoad {
                force: Vec2::zeros(),
                dr: Matrix2::zeros(),
                dv: Matrix2::zeros(),
                dq_body: Body2::zeros(),
                dv_body: Body2::zeros(),
                surface,
                surface_dr,
                surface_db,
                pressure: 0.0,
                friction: 0.0,
                tangent: perp(n),
                friction_rate: 0.0,
                energy: 0.5 * self.stiffness * delta * delta,
                dissipation: -self.stiffness * delta * delta_rate,
            });
        }
        // ∂p/∂r and ∂p/∂ṙ (δ̇ = −n·(ṙ − v_o), n turning with r about a circle's centre)
        let dp_dr = -n * self.stiffness - dn.transpose() * relative * self.damping;
        let dp_dv = -n * self.damping;
        let mut dr = n * dp_dr.transpose() + dn * pressure;
        let mut dv = n * dp_dv.transpose();
        let mut force = n * pressure;
        let (mut friction, mut friction_rate, mut slip_power) = (0.0, 0.0, 0.0);
        let t = perp(n);
        if let Some(f) = &self.friction {
            let w = t.dot(&relative) - self.offset * turn_rate;
            let (rho, drho) = f.regularized(w);
            friction = -f.coefficient * pressure * rho;
            friction_rate = -f.coefficient * pressure * drho;
            force += t * friction;
            dr -= t * dp_dr.transpose() * (f.coefficient * rho);
            dv -= t * (dp_dv * rho + t * (pressure * drho)).transpose() * f.coefficient;
            slip_power = -friction * w;
        }
        // the body moves the obstacle rigidly, as if r moved back by the body's motion at the point
        // that sets the force: a circle's centre, a line's point under r (whose normal turns too);
        // the velocities act through v_o at the surface point
        let (mut dq_body, mut dv_body) = (Body2::zeros(), Body2::zeros());
        if let Some(b) = &o.body {
            let rigid = |x: Vec2| {
                let mut m = Body2::zeros();
                m[(0, 0)] = 1.0;
                m[(1, 1)] = 1.0;
                m.set_column(2, &perp(x - b.position));
                m
            };
            dv_body = -dv * rigid(surface);
            match o.shape {
                Shape::Circle(_) => dq_body = -dr * rigid(o.point),
                Shape::Line(_) => {
                    dq_body = -dr * rigid(r);
                    let turn = perp(n) * pressure + perp(t) * friction;
                    dq_body.set_column(2, &(dq_body.column(2) + turn));
                }
            }
        }
        Some(PointLoad {
            force,
            dr,
            dv,
            dq_body,
            dv_body,
            surface,
            surface_dr,
            surface_db,
            pressure,
            friction,
            tangent: t,
            friction_rate,
            energy: 0.5 * self.stiffness * delta * delta,
            dissipation: (pressure - self.stiffness * delta) * delta_rate + slip_power,
        })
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
                let ds = (b - a) * l * wg;
                let shape = HermiteShape::at(xi, l);
                let s = shape_matrix(&shape.s);
                let (slope, slope_rate) = (shape.slope(e), shape.slope(edot));
                let turn_rate = cross(slope, slope_rate) / slope.norm_squared();
                let Some(p) = self.point_load(o, s * e, s * edot, turn_rate) else {
                    continue;
                };
                // F acts at the surface point x_s = r − h n: on the centre line F and the couple
                // (x_s − r) × F = −hτ of the friction, work-conjugate to the tangent angle φ
                let couple = -self.offset * p.friction;
                let sx = shape_matrix(&shape.sx);
                let turn = sx.transpose() * (perp(slope) / slope.norm_squared()); // ∂φ/∂e = ∂φ̇/∂ė
                let q_point = s.transpose() * p.force * ds + turn * (couple * ds);
                // the friction's and the couple's rates through the slip's −hφ̇: with T = Sᵀt, G = ∂φ/∂e,
                // ∂w/∂ė = T − hG, −∂(Tτ − hGτ)/∂ė ⊃ h τ_w (T Gᵀ + G Tᵀ − h G Gᵀ)
                // and the couple's rate through p's damping part: −∂(−hGτ)/∂ė ⊃ −h(τc/p) G (Sᵀn)ᵀ
                if tangent && p.friction != 0.0 {
                    let (t_map, n_map) = (s.transpose() * p.tangent, s.transpose() * -perp(p.tangent));
                    let h = self.offset;
                    let block: Block8 = (t_map * turn.transpose() + turn * t_map.transpose()
                        - turn * turn.transpose() * h)
                        * (h * p.friction_rate * ds)
                        - turn * n_map.transpose() * (h * p.friction * self.damping / p.pressure * ds);
                    let mut view = out.damping.fixed_view_mut::<8, 8>(0, 0);
                    view += block;
                }
                out.force += q_point;
                out.points.push((xi, q_point));
                out.normal += p.pressure * ds;
                out.friction += p.friction * ds;
                out.moment_along += xi * l * p.pressure * ds;
                out.energy += p.energy * ds;
                out.dissipation += p.dissipation * ds;
                // −∂Q/∂q: the beam block, the beam–body blocks and the body block, where the body
                // takes −F at the surface point: Q_b = −G F, G = [I; (x_s − x_b)⊥ᵀ]
                let mut g = SMatrix::<f64, 3, 2>::zeros();
                let arm = o.body.map_or(Vec2::zeros(), |b| p.surface - b.position);
                g[(0, 0)] = 1.0;
                g[(1, 1)] = 1.0;
                g.set_row(2, &perp(arm).transpose());
                let fb = -(g * p.force) * ds;
                for (k, v) in fb.iter().enumerate() {
                    out.body_force[k] += v;
                }
                if !tangent {
                    continue;
                }
                let blocks = [
                    (&mut out.stiffness, p.dr, p.dq_body),
                    (&mut out.damping, p.dv, p.dv_body),
                ];
                for (m, d_beam, d_body) in blocks {
                    let beam: Block8 = -(s.transpose() * d_beam * s) * ds;
                    let mut view = m.fixed_view_mut::<8, 8>(0, 0);
                    view += beam;
                    if o.body.is_some() {
                        let mut view = m.fixed_view_mut::<8, 3>(0, 8);
                        view += -(s.transpose() * d_body) * ds;
                        let mut view = m.fixed_view_mut::<3, 8>(8, 0);
                        view += (g * d_beam * s) * ds;
                        let mut view = m.fixed_view_mut::<3, 3>(8, 8);
                        view += (g * d_body) * ds;
                    }
                }
                if o.body.is_some() {
                    // the moment's arm x_s − x_b moves too: −∂(−arm × F)/∂q = −F⊥ᵀ ∂arm/∂q
                    let f = perp(p.force).transpose() * ds;
                    let mut row = out.stiffness.fixed_view_mut::<1, 8>(10, 0);
                    row -= f * p.surface_dr * s;
                    let mut arm_db = p.surface_db;
                    arm_db[(0, 0)] -= 1.0;
                    arm_db[(1, 1)] -= 1.0;
                    let mut row = out.stiffness.fixed_view_mut::<1, 3>(10, 8);
                    row -= f * arm_db;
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
