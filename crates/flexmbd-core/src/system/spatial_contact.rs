//! Contact of a spatial cable's surface with a rigid obstacle, a solid cylinder (finite or
//! unbounded, any axis) or a plane, on the ground or on a rigid body, as the planar contact's
//! penalty line load in three components (see [`super::contact`]).
//!
//! At the centre-line point r, the surface at the offset h from it penetrates
//! - the cylinder about the axis through c along the unit a, of radius R and length L, by
//!   δ = min(R + h − |ρ|, L/2 + h − |u|), u = a·(r − c), ρ = r − c − u a (the depth below the
//!   nearer of its mantle and its end face), along the normal n = ρ/|ρ| or sign(u) a;
//! - the plane through p₀ with unit normal n (the beam kept on n's side) by δ = h − n·(r − p₀).
//!
//! Where δ > 0 the obstacle presses with p = max(0, kδ + cδ̇) per unit length [N/m], δ̇ = −n·u, and
//! Coulomb friction −μ p w/√(|w|² + v_ε²) acts against the slip w = u − (n·u) n of the centre line,
//! u = ṙ − v_o(r) its velocity relative to the obstacle's material point there. A body carrying the
//! obstacle takes the opposite force at r: −f and the moment (r − x) × (−f) about its centre x.
//! Both act at the centre line: the cable carries no torque, so the couple of a force at its surface
//! would have nothing to hold it in rolling. Each element's penetrated intervals are found exactly,
//! as in the plane, and integrated with five Gauss points, so the force is continuous as the contact
//! moves along and across elements. The iteration matrix takes the exact derivatives of the normal
//! force and those of the friction force in the velocities and of its magnitude in the positions, in
//! the beam's coordinates (a carrying body's motion is held by its joints; its coupling to the beam
//! is left out of the matrix, not of the residual).

use super::contact::penetration::{bracketed_root, penetrated_intervals};
use super::contact::ContactResultant;
use super::section_forces::State;
use super::System;
use crate::element::hermite::HermiteShape;
use crate::math::{gauss_legendre_unit, Mat12, Vec12, Vec3};
use crate::model::Friction;
use crate::system::spatial_body::{parameters_at, rotation, EulerParameters, SpatialInertia};
use nalgebra::Matrix3;

/// Gauss points per penetrated interval.
const GAUSS_POINTS: usize = 5;

/// A rigid obstacle fixed in space.
#[derive(Clone, Debug)]
pub enum SpatialObstacle {
    /// The solid cylinder about the axis through `centre` along the unit `axis`.
    Cylinder {
        /// A point of the axis, the middle of the cylinder's length [m].
        centre: Vec3,
        /// Unit direction of the axis.
        axis: Vec3,
        /// Radius R [m].
        radius: f64,
        /// L/2 [m] (infinite: unbounded).
        half_length: f64,
    },
    /// The plane through `point` with the unit `normal`, pointing to the beam's side.
    Plane {
        /// A point of the plane [m].
        point: Vec3,
        /// Unit normal.
        normal: Vec3,
    },
}

/// Samples per penetrated interval where a finite cylinder's mantle and end face may take over
/// from each other.
const FACE_SAMPLES: usize = 8;

/// The penetration at a centre-line point: depth δ [m], unit normal n (from the obstacle to the
/// beam) and ∂n/∂r [1/m].
struct Penetration {
    depth: f64,
    normal: Vec3,
    curvature: Matrix3<f64>,
}

impl SpatialObstacle {
    /// This obstacle, given in the frame of a body at x turned by A, in the global frame.
    fn placed(&self, x: &Vec3, a: &Matrix3<f64>) -> Self {
        match self {
            SpatialObstacle::Cylinder {
                centre,
                axis,
                radius,
                half_length,
            } => SpatialObstacle::Cylinder {
                centre: x + a * centre,
                axis: a * axis,
                radius: *radius,
                half_length: *half_length,
            },
            SpatialObstacle::Plane { point, normal } => SpatialObstacle::Plane {
                point: x + a * point,
                normal: a * normal,
            },
        }
    }

    /// How much nearer the mantle is than the end face at r (finite cylinders; None otherwise):
    /// where it changes sign the normal turns from radial to axial.
    fn mantle_lead(&self, r: &Vec3) -> Option<f64> {
        match self {
            SpatialObstacle::Cylinder {
                centre,
                axis,
                radius,
                half_length,
            } if half_length.is_finite() => {
                let d = r - centre;
                let u = axis.dot(&d);
                Some((half_length - u.abs()) - (radius - (d - axis * u).norm()))
            }
            _ => None,
        }
    }

    /// The penetration of the surface at the offset h [m] from the centre-line point r.
    fn penetration(&self, r: &Vec3, h: f64) -> Penetration {
        match self {
            SpatialObstacle::Plane { point, normal } => Penetration {
                depth: h - normal.dot(&(r - point)),
                normal: *normal,
                curvature: Matrix3::zeros(),
            },
            SpatialObstacle::Cylinder {
                centre,
                axis,
                radius,
                half_length,
            } => {
                let d = r - centre;
                let u = axis.dot(&d);
                let rho = d - axis * u;
                let (mantle, face) = (radius + h - rho.norm(), half_length + h - u.abs());
                if mantle <= face {
                    let n = rho / rho.norm();
                    Penetration {
                        depth: mantle,
                        normal: n,
                        curvature: (Matrix3::identity() - axis * axis.transpose() - n * n.transpose()) / rho.norm(),
                    }
                } else {
                    Penetration {
                        depth: face,
                        normal: axis * u.signum(),
                        curvature: Matrix3::zeros(),
                    }
                }
            }
        }
    }
}

/// A spatial beam–obstacle contact of the assembled system.
#[derive(Clone, Debug)]
pub struct SpatialContact {
    /// Name of the contact.
    pub name: String,
    /// Index of the beam in [`System::spatial_beams`].
    pub beam: usize,
    /// The obstacle: in the global frame, or in the frame of the body `carrier` about its centre.
    pub obstacle: SpatialObstacle,
    /// The first coordinate of the rigid body carrying the obstacle, if one does.
    pub carrier: Option<usize>,
    /// Penalty stiffness k per unit length [N/m²].
    pub stiffness: f64,
    /// Penalty damping c per unit length [N·s/m²].
    pub damping: f64,
    /// Coulomb friction, if any.
    pub friction: Option<Friction>,
    /// Distance h of the contacting surface from the centre line [m].
    pub offset: f64,
}

/// An obstacle where it is at one state, with the motion of the body carrying it.
#[derive(Clone, Debug)]
pub struct Placement {
    /// The obstacle in the global frame.
    pub obstacle: SpatialObstacle,
    carrier: Option<Carrier>,
}

/// The place and motion of the body carrying an obstacle at one state.
#[derive(Clone, Debug)]
struct Carrier {
    centre: Vec3,
    velocity: Vec3,
    /// Angular velocity ω in the global frame [rad/s].
    omega: Vec3,
    parameters: EulerParameters,
}

impl Placement {
    /// Velocity of the obstacle's material point at x [m/s].
    fn velocity_at(&self, x: &Vec3) -> Vec3 {
        self.carrier
            .as_ref()
            .map_or(Vec3::zeros(), |b| b.velocity + b.omega.cross(&(x - b.centre)))
    }
}

/// What a contact applies to one element: its generalized force, the derivatives for the
/// iteration matrix (−∂Q/∂q, −∂Q/∂q̇), the generalized force of each Gauss point (for the section
/// forces) and the resultants and energies.
#[derive(Clone, Debug)]
pub struct CableContact {
    /// Index of the element in its beam.
    pub element: usize,
    /// Generalized force Q_e [N, N·m].
    pub force: Vec12,
    /// Generalized force on the carrying body's coordinates (x, p) [N, N·m].
    pub body_force: [f64; 7],
    /// −∂Q/∂q.
    pub stiffness: Mat12,
    /// −∂Q/∂q̇.
    pub damping: Mat12,
    /// (ξ, Q at that Gauss point) of each Gauss point in contact.
    pub points: Vec<(f64, Vec12)>,
    /// Resultant normal force ∫p ds [N] on the beam.
    pub normal: f64,
    /// Resultant friction force ∫τ ds [N] on the beam.
    pub friction: Vec3,
    /// ∫ s p ds over the element [N·m], in the element's own ξ·l.
    pub moment_along: f64,
    /// Elastic energy ∫ ½kδ² ds [J].
    pub energy: f64,
    /// Dissipated power ∫ (p − kδ)δ̇ − τ·w ds [W].
    pub dissipation: f64,
}

impl SpatialContact {
    /// Whether the contact dissipates energy (it has damping or friction).
    pub fn dissipates(&self) -> bool {
        self.damping != 0.0 || self.friction.is_some()
    }

    /// The obstacle where it is at (q, q̇).
    pub fn placement(&self, q: &[f64], v: &[f64]) -> Placement {
        let Some(first) = self.carrier else {
            return Placement {
                obstacle: self.obstacle.clone(),
                carrier: None,
            };
        };
        let (p, p_dot) = (parameters_at(q, first), parameters_at(v, first));
        let centre = Vec3::new(q[first], q[first + 1], q[first + 2]);
        Placement {
            obstacle: self.obstacle.placed(&centre, &rotation(&p)),
            carrier: Some(Carrier {
                centre,
                velocity: Vec3::new(v[first], v[first + 1], v[first + 2]),
                omega: SpatialInertia::angular_velocity(&p, &p_dot),
                parameters: p,
            }),
        }
    }

    /// Whether the element (coordinates e, length l) may touch the obstacle: the sphere about its
    /// Bézier control points, which holds its centre line, reaches the offset solid (the depth
    /// below a supporting face bounds the distance to it).
    fn may_touch(&self, o: &SpatialObstacle, e: &Vec12, l: f64) -> bool {
        let node = |k: usize| Vec3::new(e[3 * k], e[3 * k + 1], e[3 * k + 2]);
        let control = [
            node(0),
            node(0) + node(1) * (l / 3.0),
            node(2) - node(3) * (l / 3.0),
            node(2),
        ];
        let centre = control.iter().sum::<Vec3>() / 4.0;
        let reach = control.iter().map(|p| (p - centre).norm()).fold(0.0, f64::max);
        o.penetration(&centre, self.offset).depth > -reach
    }

    /// Penetration δ and dδ/dξ at ξ of an element of length l with coordinates e.
    fn depth(&self, o: &SpatialObstacle, e: &Vec12, l: f64, xi: f64) -> (f64, f64) {
        let shape = HermiteShape::at(xi, l);
        let (r, r_xi) = (combine(&shape.s, e), combine(&shape.sx, e) * l);
        let p = o.penetration(&r, self.offset);
        (p.depth, -p.normal.dot(&r_xi))
    }

    /// The penetrated intervals split where a finite cylinder's mantle and end face take over from
    /// each other (the load is smooth on each piece; its normal turns at the cylinder's edge).
    fn smooth_pieces(&self, o: &SpatialObstacle, intervals: Vec<(f64, f64)>, e: &Vec12, l: f64) -> Vec<(f64, f64)> {
        let lead = |xi: f64| o.mantle_lead(&combine(&HermiteShape::at(xi, l).s, e));
        if lead(0.0).is_none() {
            return intervals;
        }
        let lead = |xi: f64| lead(xi).unwrap_or(0.0);
        let mut out = Vec::with_capacity(intervals.len());
        for (a, b) in intervals {
            let mut start = a;
            let mut previous = (a, lead(a));
            for k in 1..=FACE_SAMPLES {
                let x = a + (b - a) * k as f64 / FACE_SAMPLES as f64;
                let here = (x, lead(x));
                if (previous.1 > 0.0) != (here.1 > 0.0) {
                    let edge = bracketed_root(lead, previous, here);
                    out.push((start, edge));
                    start = edge;
                }
                previous = here;
            }
            out.push((start, b));
        }
        out
    }

    /// The smallest gap of an element (its largest penetration, negated) and its ξ: the best of 33
    /// samples, refined to the maximum of δ between its neighbours.
    pub fn element_gap(&self, o: &SpatialObstacle, e: &Vec12, l: f64) -> (f64, f64) {
        const N: usize = 32;
        let at = |k: usize| k as f64 / N as f64;
        let best = (0..=N)
            .map(|k| (-self.depth(o, e, l, at(k)).0, k))
            .fold((f64::INFINITY, 0), |best, g| if g.0 < best.0 { g } else { best });
        let (a, b) = (at(best.1.saturating_sub(1)), at((best.1 + 1).min(N)));
        let rate = |xi: f64| self.depth(o, e, l, xi).1;
        let (ra, rb) = (rate(a), rate(b));
        if ra > 0.0 && rb < 0.0 {
            let xi = bracketed_root(rate, (a, ra), (b, rb));
            return (-self.depth(o, e, l, xi).0, xi);
        }
        (best.0, at(best.1))
    }

    /// The contact's action on element `element` (length l, coordinates e, velocities ė) with the
    /// obstacle placed at `place`, None where it does not touch; with `tangent`, its derivatives too.
    pub fn element_contact(
        &self,
        place: &Placement,
        element: usize,
        l: f64,
        e: &Vec12,
        edot: &Vec12,
        tangent: bool,
    ) -> Option<CableContact> {
        let o = &place.obstacle;
        if !self.may_touch(o, e, l) {
            return None;
        }
        let intervals = self.smooth_pieces(o, penetrated_intervals(|xi| self.depth(o, e, l, xi)), e, l);
        if intervals.is_empty() {
            return None;
        }
        let mut out = CableContact {
            element,
            force: Vec12::zeros(),
            body_force: [0.0; 7],
            stiffness: Mat12::zeros(),
            damping: Mat12::zeros(),
            points: Vec::new(),
            normal: 0.0,
            friction: Vec3::zeros(),
            moment_along: 0.0,
            energy: 0.0,
            dissipation: 0.0,
        };
        let (gauss, weights) = gauss_legendre_unit(GAUSS_POINTS);
        let (k, c) = (self.stiffness, self.damping);
        let (mut on_body, mut moment) = (Vec3::zeros(), Vec3::zeros());
        for (a, b) in intervals {
            for (&g, &w) in gauss.iter().zip(weights) {
                let xi = a + (b - a) * g;
                let ds = w * (b - a) * l;
                let shape = HermiteShape::at(xi, l);
                let r = combine(&shape.s, e);
                // the centre line's velocity relative to the obstacle's material point there
                let rdot = combine(&shape.s, edot) - place.velocity_at(&r);
                let pen = o.penetration(&r, self.offset);
                let n = pen.normal;
                let depth_rate = -n.dot(&rdot);
                let p = k * pen.depth + c * depth_rate;
                out.energy += 0.5 * k * pen.depth * pen.depth * ds;
                if p <= 0.0 {
                    out.dissipation -= k * pen.depth * depth_rate * ds;
                    continue;
                }
                let slip = rdot - n * n.dot(&rdot);
                let (friction, slip_part) = match &self.friction {
                    Some(f) => {
                        let root = (slip.norm_squared() + f.regularization_velocity.powi(2)).sqrt();
                        (-slip * (f.coefficient * p / root), (f.coefficient, root))
                    }
                    None => (Vec3::zeros(), (0.0, 1.0)),
                };
                let f = n * p + friction;
                let gauss_force = spread(&shape.s, &f) * ds;
                out.force += gauss_force;
                out.points.push((xi, gauss_force));
                if let Some(b) = &place.carrier {
                    on_body -= f * ds;
                    moment -= (r - b.centre).cross(&f) * ds;
                }
                out.normal += p * ds;
                out.friction += friction * ds;
                out.moment_along += xi * l * p * ds;
                out.dissipation += (c * depth_rate * depth_rate - friction.dot(&slip)) * ds;
                if tangent {
                    // ∂p/∂r = −k n − c (∂n/∂r) ṙ, ∂p/∂ṙ = −c n
                    let (dp_dr, dp_dv) = (-n * k - pen.curvature * rdot * c, -n * c);
                    let (mu, root) = slip_part;
                    let direction = friction / p;
                    let df_dr = n * dp_dr.transpose() + pen.curvature * p + direction * dp_dr.transpose();
                    let projector = Matrix3::identity() - n * n.transpose();
                    let dg_dw = (Matrix3::identity() - slip * slip.transpose() / (root * root)) / root;
                    let df_dv = n * dp_dv.transpose() + direction * dp_dv.transpose() - dg_dw * projector * (mu * p);
                    add_blocks(&mut out.stiffness, &shape.s, &(-df_dr * ds));
                    add_blocks(&mut out.damping, &shape.s, &(-df_dv * ds));
                }
            }
        }
        if let Some(b) = &place.carrier {
            let on_parameters = SpatialInertia::torque_force(&b.parameters, &moment);
            out.body_force = core::array::from_fn(|i| if i < 3 { on_body[i] } else { on_parameters[i - 3] });
        }
        Some(out)
    }
}

/// Σ_i w_i e_i over the four nodal 3-vectors of e.
fn combine(w: &[f64; 4], e: &Vec12) -> Vec3 {
    (0..4).fold(Vec3::zeros(), |acc, i| acc + e.fixed_rows::<3>(3 * i) * w[i])
}

/// Sᵀ f: the generalized force of the force f at the point of shape functions w.
fn spread(w: &[f64; 4], f: &Vec3) -> Vec12 {
    Vec12::from_fn(|i, _| w[i / 3] * f[i % 3])
}

/// M += Sᵀ K S for the 3×3 K at the point of shape functions w.
fn add_blocks(m: &mut Mat12, w: &[f64; 4], k: &Matrix3<f64>) {
    for i in 0..4 {
        for j in 0..4 {
            let mut block = m.fixed_view_mut::<3, 3>(3 * i, 3 * j);
            block += k * (w[i] * w[j]);
        }
    }
}

impl System {
    /// Calls `f(contact, action)` with every element a spatial contact touches at (q, q̇), with
    /// the derivatives if `tangent`.
    pub(super) fn for_each_cable_contact(
        &self,
        q: &[f64],
        v: &[f64],
        tangent: bool,
        mut f: impl FnMut(usize, &CableContact),
    ) {
        for (k, c) in self.spatial_contacts.iter().enumerate() {
            let (beam, place) = (&self.spatial_beams[c.beam], c.placement(q, v));
            for (element, el) in beam.elements.iter().enumerate() {
                let (e, edot) = (
                    beam.element_coordinates(element, q),
                    beam.element_coordinates(element, v),
                );
                if let Some(action) = c.element_contact(&place, element, el.length, &e, &edot, tangent) {
                    f(k, &action);
                }
            }
        }
    }

    /// Adds s·Q of every spatial contact to `out`; returns which elements they touch, as a
    /// fingerprint (None without contacts).
    pub(super) fn add_cable_contact_forces(&self, q: &[f64], v: &[f64], s: f64, out: &mut [f64]) -> Option<u64> {
        if self.spatial_contacts.is_empty() {
            return None;
        }
        let mut hash = std::hash::DefaultHasher::new();
        self.for_each_cable_contact(q, v, false, |k, action| {
            std::hash::Hash::hash(&(k, action.element), &mut hash);
            let c = &self.spatial_contacts[k];
            let dofs = &self.spatial_beams[c.beam].element_dofs[action.element];
            for (&d, value) in dofs.iter().zip(action.force.iter()) {
                out[d] += s * value;
            }
            for (d, value) in c
                .carrier
                .iter()
                .flat_map(|&first| first..first + 7)
                .zip(action.body_force)
            {
                out[d] += s * value;
            }
        });
        Some(std::hash::Hasher::finish(&hash))
    }

    /// Adds c_K (−∂Q/∂q) + c_C (−∂Q/∂q̇) of every spatial contact to the iteration matrix
    /// `values` (an element's block is in the pattern).
    pub(super) fn add_cable_contact_tangents(
        &self,
        q: &[f64],
        v: &[f64],
        stiffness: f64,
        damping: f64,
        values: &mut [f64],
    ) {
        self.for_each_cable_contact(q, v, true, |k, action| {
            let dofs = &self.spatial_beams[self.spatial_contacts[k].beam].element_dofs[action.element];
            for (r, &dr) in dofs.iter().enumerate() {
                for (i, &di) in dofs.iter().enumerate() {
                    let index = self.pattern.find(dr, di).expect("an element's block is in the pattern");
                    values[index] += stiffness * action.stiffness[(r, i)] + damping * action.damping[(r, i)];
                }
            }
        });
    }

    /// The spatial contacts' elastic energy and dissipated power [J, W].
    pub(super) fn cable_contact_energy(&self, q: &[f64], v: &[f64]) -> (f64, f64) {
        let (mut energy, mut power) = (0.0, 0.0);
        self.for_each_cable_contact(q, v, false, |_, action| {
            energy += action.energy;
            power += action.dissipation;
        });
        (energy, power)
    }

    /// Every spatial contact's resultant at (q, q̇), for the sensors (its friction force the size
    /// |∫τ ds|).
    pub(super) fn cable_contact_resultants(&self, q: &[f64], v: &[f64]) -> Vec<ContactResultant> {
        let mut out = vec![ContactResultant::default(); self.spatial_contacts.len()];
        let mut sums = vec![(Vec3::zeros(), 0.0); self.spatial_contacts.len()];
        self.for_each_cable_contact(q, v, false, |k, action| {
            let beam = &self.spatial_beams[self.spatial_contacts[k].beam];
            out[k].normal += action.normal;
            sums[k].0 += action.friction;
            sums[k].1 += action.moment_along + beam.geometry.arc_length(action.element, 0.0) * action.normal;
        });
        for ((c, r), (friction, moment)) in self.spatial_contacts.iter().zip(&mut out).zip(sums) {
            let (beam, place) = (&self.spatial_beams[c.beam], c.placement(q, v));
            let (mut gap, mut nearest) = (f64::INFINITY, 0.0);
            for (element, el) in beam.elements.iter().enumerate() {
                let (g, xi) = c.element_gap(&place.obstacle, &beam.element_coordinates(element, q), el.length);
                if g < gap {
                    (gap, nearest) = (g, beam.geometry.arc_length(element, xi));
                }
            }
            r.gap = gap;
            r.friction = friction.norm();
            r.arc_length = if r.normal > 0.0 { moment / r.normal } else { nearest };
        }
        out
    }

    /// The spatial contacts' loads inside element `element` of beam `beam`: the generalized force
    /// of each Gauss point, at its ξ.
    pub(super) fn cable_contact_points(&self, beam: usize, element: usize, s: &State) -> Vec<(f64, Vec12)> {
        let b = &self.spatial_beams[beam];
        let (e, edot) = (b.element_coordinates(element, s.q), b.element_coordinates(element, s.v));
        self.spatial_contacts
            .iter()
            .filter(|c| c.beam == beam)
            .filter_map(|c| {
                c.element_contact(
                    &c.placement(s.q, s.v),
                    element,
                    b.elements[element].length,
                    &e,
                    &edot,
                    false,
                )
            })
            .flat_map(|action| action.points)
            .collect()
    }
}

#[cfg(test)]
mod tests;
