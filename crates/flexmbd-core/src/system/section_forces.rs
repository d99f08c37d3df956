//! Section forces from equilibrium: the axial force N, shear force Q and bending moment M that the
//! part of a beam beyond a section exerts on the part before it, from the balance of the forces on
//! the element up to the section (docs/stress.md, "Section forces from equilibrium").
//!
//! For element e the generalized balance M_e q̈_e + f_e(q_e, q̇_e) − Q_e = P_e gives the forces P_e
//! that act on the element at its nodes from outside it (neighbouring elements, joints, loads and
//! springs at the nodes); Q_e holds gravity and distributed loads and the point forces of markers
//! inside the element. A nodal generalized force (F, g) is the force F [N] and the moment
//! M = r′ × g [N·m]. The section force at ξ follows from the balance of the element's part [0, ξ]:
//!
//!   F(ξ) = ∫₀^ξ (ρA r̈ − f) ds − F_A − Σ_{ξ_m < ξ} F_m,
//!   M(ξ) = ∫₀^ξ (r − r_ξ) × (ρA r̈ − f) ds − M_A − (r_A − r_ξ) × F_A − Σ_{ξ_m < ξ} (M_m + (r_m − r_ξ) × F_m),
//!
//! with f = ρA g + the distributed loads [N/m], (F_m, M_m) the wrench of a marker inside the element
//! at ξ_m. The balance is written in three components for planar and spatial beams alike (a planar
//! beam's vectors have z = 0); its components in the section's frame (t, y, z) are the section
//! forces: N = F·t, Q_y = F·y, Q_z = F·z, the torque M·t and M_y = M·y, M_z = M·z (t the unit
//! tangent; in a plane y = e_z × t, the left normal, and z = e_z). At a node both neighbouring
//! elements give the same values (the nodal balance), unless a joint or load acts there; a marker at
//! the section itself belongs to the part beyond it, so a loaded free end reports the load.

use super::marker::Marker;
use super::System;
use crate::element::ancf_beam_2d::ElementForces;
use crate::element::hermite::HermiteShape;
use crate::math::{gauss_legendre_unit, Vec3, Vec8};
use crate::system::constraint::{ConstraintJacobian, ConstraintKind, MAX_ROWS};
use crate::system::force::{LoadKind, LoadPlace, SpringKind};

/// The state the section forces are evaluated for (SI units); `lambda` are the multipliers.
#[derive(Clone, Copy, Debug)]
pub struct State<'a> {
    /// Coordinates q.
    pub q: &'a [f64],
    /// Velocities q̇.
    pub v: &'a [f64],
    /// Accelerations q̈.
    pub a: &'a [f64],
    /// Lagrange multipliers λ.
    pub lambda: &'a [f64],
    /// Time t [s].
    pub t: f64,
}

/// States one after another (SI units): rows of ndof coordinates q, velocities q̇ and
/// accelerations q̈, rows of ncon multipliers λ, and the times t [s], one per state.
#[derive(Clone, Copy, Debug)]
pub struct Motion<'a> {
    /// Coordinates, (states × ndof) row-major.
    pub q: &'a [f64],
    /// Velocities, (states × ndof).
    pub v: &'a [f64],
    /// Accelerations, (states × ndof).
    pub a: &'a [f64],
    /// Multipliers, (states × ncon).
    pub lambda: &'a [f64],
    /// Times [s].
    pub t: &'a [f64],
}

impl<'a> Motion<'a> {
    /// Whether the arrays hold `t.len()` rows for a system of `ndof` coordinates and `ncon`
    /// multipliers.
    pub fn fits(&self, ndof: usize, ncon: usize) -> bool {
        let n = self.t.len();
        self.q.len() == n * ndof
            && self.v.len() == n * ndof
            && self.a.len() == n * ndof
            && self.lambda.len() == n * ncon
    }

    /// State `i` (the arrays must fit, see [`Motion::fits`]).
    pub fn state(&self, i: usize, ndof: usize, ncon: usize) -> State<'a> {
        let rows = |x: &'a [f64], w: usize| &x[i * w..(i + 1) * w];
        State {
            q: rows(self.q, ndof),
            v: rows(self.v, ndof),
            a: rows(self.a, ndof),
            lambda: rows(self.lambda, ncon),
            t: self.t[i],
        }
    }
}

/// The section forces [N] and moments [N·m] at a section, in its frame (t, y, z); a planar beam's
/// have Q_z = M_t = M_y = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionForces {
    /// N = F·t.
    pub axial: f64,
    /// Q_y = F·y (in a plane y = e_z × t, the left normal).
    pub shear: f64,
    /// Q_z = F·z.
    pub shear_z: f64,
    /// Torque M_t = M·t (a cable carries none: it is the balance's error).
    pub torque: f64,
    /// M_y = M·y.
    pub moment_y: f64,
    /// M_z = M·z (in a plane about e_z).
    pub moment: f64,
}

impl SectionForces {
    /// The components of the force F and moment M in the frame (t, y, z).
    pub fn in_frame(force: Vec3, moment: Vec3, [t, y, z]: [Vec3; 3]) -> Self {
        SectionForces {
            axial: force.dot(&t),
            shear: force.dot(&y),
            shear_z: force.dot(&z),
            torque: moment.dot(&t),
            moment_y: moment.dot(&y),
            moment: moment.dot(&z),
        }
    }
}

/// Generalized forces (or coordinates) of an element as its four nodal vectors r_A, r′_A, r_B,
/// r′_B, each with three components (z = 0 in a plane).
pub(super) type Nodal = [Vec3; 4];

/// The nodal vectors of an element's 8 (planar) or 12 (spatial) generalized values.
pub(super) fn nodal(x: &[f64]) -> Nodal {
    let d = x.len() / 4;
    core::array::from_fn(|i| Vec3::from_fn(|k, _| if k < d { x[d * i + k] } else { 0.0 }))
}

/// The generalized force of a marker inside an element, on the element's coordinates.
pub(super) struct InteriorForce {
    pub(super) xi: f64,
    pub(super) force: Nodal,
}

/// ξ of `marker` if it lies inside element `dofs` (not at its nodes).
fn inside(marker: &Marker, dofs: &[usize; 8]) -> Option<f64> {
    match marker {
        Marker::Beam { dofs: d, xi, .. } if d == dofs && *xi > 0.0 && *xi < 1.0 => Some(*xi),
        _ => None,
    }
}

/// The generalized force `marker` receives from `local` (the attachment's forces over its
/// coordinates, the marker's own starting at `offset`), if the marker lies inside element `dofs`.
fn interior(marker: &Marker, dofs: &[usize; 8], local: impl Fn(usize) -> f64, offset: usize) -> Option<InteriorForce> {
    inside(marker, dofs).map(|xi| InteriorForce {
        xi,
        force: nodal(Vec8::from_fn(|i, _| local(offset + i)).as_slice()),
    })
}

impl System {
    /// The generalized forces of the joints, loads and springs whose markers lie inside element
    /// `element` of beam `beam` (not at its nodes).
    fn interior_forces(&self, beam: usize, element: usize, s: &State) -> Vec<InteriorForce> {
        let dofs = &self.beams[beam].element_dofs[element];
        let mut out = Vec::new();
        for load in &self.loads {
            let marker = match &load.kind {
                LoadKind::Force(p) => &p.marker,
                LoadKind::Moment { marker, .. } => marker,
                LoadKind::Moving(m) => {
                    // inside this element now (at a node, the nodal balance takes it)
                    if let Some((on, xi, force)) = m.element_force(s.t, 1.0) {
                        if m.beam == beam && on == element && xi > 0.0 && xi < 1.0 {
                            out.push(InteriorForce {
                                xi,
                                force: nodal(force.as_slice()),
                            });
                        }
                    }
                    continue;
                }
                LoadKind::Pattern { .. } | LoadKind::SpatialBody { .. } => continue,
            };
            if let Some(xi) = inside(marker, dofs) {
                let mut global = vec![0.0; self.ndof];
                load.kind.add_force(s.q, s.t, 1.0, &mut global);
                out.push(InteriorForce {
                    xi,
                    force: nodal(&dofs.map(|d| global[d])),
                });
            }
        }
        for spring in &self.springs {
            let (a, b) = match &spring.kind {
                SpringKind::Translational { a, b, .. } | SpringKind::Rotational { a, b, .. } => (a, b),
                SpringKind::Spatial { .. } | SpringKind::SpatialTorsion { .. } => continue,
            };
            if inside(a, dofs).is_none() && inside(b, dofs).is_none() {
                continue;
            }
            let f = spring.force(s.q, s.v).force;
            out.extend(interior(a, dofs, |i| -f[i], 0));
            out.extend(interior(b, dofs, |i| -f[i], a.dofs().len()));
        }
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let (a, b) = match &c.kind {
                ConstraintKind::Revolute { a, b, .. }
                | ConstraintKind::Fixed { a, b, .. }
                | ConstraintKind::Prismatic { a, b, .. } => (a, b),
                ConstraintKind::Sliding(j) => {
                    // +λ at r(s) while s is inside this element (at a node, the nodal balance takes it)
                    let p = j.point(s.q);
                    if j.beam == beam && p.element == element && p.xi > 0.0 && p.xi < 1.0 {
                        let l = &s.lambda[c.row..];
                        out.push(InteriorForce {
                            xi: p.xi,
                            force: core::array::from_fn(|i| Vec3::new(p.shape.s[i] * l[0], p.shape.s[i] * l[1], 0.0)),
                        });
                    }
                    continue;
                }
                ConstraintKind::Prescribed { .. }
                | ConstraintKind::Spatial(_)
                | ConstraintKind::UnitParameters { .. } => continue,
            };
            if inside(a, dofs).is_none() && inside(b, dofs).is_none() {
                continue;
            }
            c.kind.evaluate(s.q, s.t, &mut phi, &mut jac);
            let lambda = &s.lambda[c.row..c.row + c.kind.rows()];
            let reaction = |i: usize| -(0..lambda.len()).map(|r| jac[(r, i)] * lambda[r]).sum::<f64>();
            out.extend(interior(a, dofs, reaction, 0));
            out.extend(interior(b, dofs, reaction, a.dofs().len()));
        }
        for c in self.point_contacts.iter().filter(|c| c.beam == beam) {
            if let Some(touch) = c.touch(s.q, s.v, s.t) {
                if touch.element == element && touch.xi > 0.0 && touch.xi < 1.0 && touch.force > 0.0 {
                    let f = c.direction * touch.force;
                    out.push(InteriorForce {
                        xi: touch.xi,
                        force: core::array::from_fn(|i| {
                            Vec3::new(touch.shape.s[i] * f[0], touch.shape.s[i] * f[1], 0.0)
                        }),
                    });
                }
            }
        }
        out.extend(
            self.contact_points(beam, element, s.q, s.v)
                .into_iter()
                .map(|(xi, force)| InteriorForce {
                    xi,
                    force: nodal(force.as_slice()),
                }),
        );
        out
    }

    /// The distributed loads on beam `beam` (planar or spatial as the model) at time t, per unit
    /// reference length [N/m] (gravity apart).
    pub(super) fn distributed_load(&self, beam: usize, t: f64) -> Vec3 {
        let mut sum = Vec3::zeros();
        for load in &self.loads {
            if let LoadKind::Pattern {
                place: LoadPlace::Along { beam: on, load: w },
                function,
                ..
            } = &load.kind
            {
                if *on == beam {
                    sum += w * function.value(t);
                }
            }
        }
        sum
    }

    /// The balance of element `element` of beam `beam` (planar or spatial as the model): its state
    /// and the forces on it.
    pub(super) fn element_balance(&self, beam: usize, element: usize, s: &State) -> ElementBalance {
        match self.dimension {
            3 => self.spatial_element_balance(beam, element, s),
            _ => self.planar_element_balance(beam, element, s),
        }
    }

    /// The section forces at the point (element, ξ) of beam `beam` from the balance of its element.
    pub(super) fn section_at(&self, balance: &ElementBalance, beam: usize, point: (usize, f64)) -> SectionForces {
        match self.dimension {
            3 => self.spatial_section(balance, beam, point),
            _ => balance.planar_section(point.1),
        }
    }

    /// The balance of element `element` of planar beam `beam`.
    fn planar_element_balance(&self, beam: usize, element: usize, s: &State) -> ElementBalance {
        let b = &self.beams[beam];
        let el = &b.elements[element];
        let at = |x: &[f64]| b.element_coordinates(element, x);
        let (q, v, a) = (at(s.q), at(s.v), at(s.a));
        let mut forces = ElementForces::default();
        el.evaluate(&q, &v, false, &mut forces);
        let rho_a = el.properties.mass_per_length;
        let f = self.gravity.xy() * rho_a + self.distributed_load(beam, s.t).xy();
        let mut nodal_forces = self.element_mass[beam][element].mul(&a) + forces.force - el.distributed_load(f);
        let mut inside = self.interior_forces(beam, element, s);
        // a point mass belongs to the part of the element beyond it: its weight and inertia act
        // there as a force m (g − r̈), and its part of the element's mass matrix is taken out
        for m in b.point_masses.iter().filter(|m| m.element == element) {
            nodal_forces -= m.mass_matrix() * a;
            inside.push(InteriorForce {
                xi: m.xi,
                force: nodal(
                    m.generalized((self.gravity.xy() - m.acceleration(&a)) * m.mass)
                        .as_slice(),
                ),
            });
        }
        ElementBalance::new(
            el.length,
            [nodal(q.as_slice()), nodal(a.as_slice()), nodal(nodal_forces.as_slice())],
            inside,
            (rho_a, Vec3::new(f.x, f.y, 0.0)),
        )
    }

    /// Section forces at the points (element, ξ) of beam `beam` (planar or spatial as the model)
    /// for one state.
    pub fn section_forces(&self, beam: usize, points: &[(usize, f64)], s: &State) -> Vec<SectionForces> {
        let mut cache: Option<(usize, ElementBalance)> = None;
        points
            .iter()
            .map(|&(element, xi)| {
                if cache.as_ref().is_none_or(|(e, _)| *e != element) {
                    cache = Some((element, self.element_balance(beam, element, s)));
                }
                let (_, balance) = cache.as_ref().expect("filled above");
                self.section_at(balance, beam, (element, xi))
            })
            .collect()
    }
}

/// One element's state and the forces on it, for the sections inside it.
pub(super) struct ElementBalance {
    length: f64,
    q: Nodal,
    a: Nodal,
    /// Forces at the nodes from outside the element: P = M q̈ + f − Q, less the forces inside.
    nodal: Nodal,
    inside: Vec<InteriorForce>,
    rho_a: f64,
    /// Distributed force per unit reference length ρA g + loads [N/m].
    f: Vec3,
}

/// The force [N] and moment about `about` [N·m] of a generalized force g on an element's
/// coordinates q: F = g_A + g_B, M = Σ (r − p) × g_r + r′ × g_r′ over both nodes.
fn wrench(g: &Nodal, q: &Nodal, about: Vec3) -> (Vec3, Vec3) {
    let moment = (q[0] - about).cross(&g[0]) + q[1].cross(&g[1]) + (q[2] - about).cross(&g[2]) + q[3].cross(&g[3]);
    (g[0] + g[2], moment)
}

/// Σ_i w_i x_i over the nodal vectors x.
fn combine(w: &[f64; 4], x: &Nodal) -> Vec3 {
    x.iter().zip(w).fold(Vec3::zeros(), |acc, (x, w)| acc + x * *w)
}

impl ElementBalance {
    /// The balance of an element of length l [m] from its coordinates, accelerations and the
    /// generalized forces on it from outside P = M q̈ + f − Q ([q, q̈, P]), the forces of the markers
    /// inside it (taken out of P here), its mass per length ρA [kg/m] and distributed force f [N/m].
    pub(super) fn new(length: f64, [q, a, p]: [Nodal; 3], inside: Vec<InteriorForce>, (rho_a, f): (f64, Vec3)) -> Self {
        let mut nodal = p;
        for m in &inside {
            for (n, g) in nodal.iter_mut().zip(&m.force) {
                *n -= g;
            }
        }
        ElementBalance {
            length,
            q,
            a,
            nodal,
            inside,
            rho_a,
            f,
        }
    }

    /// The force F [N] and moment M [N·m] the part beyond ξ exerts on the part before it, and the
    /// unit tangent t there.
    pub(super) fn resultant(&self, xi: f64) -> (Vec3, Vec3, Vec3) {
        let (here, length) = (HermiteShape::at(xi, self.length), self.length);
        let r = combine(&here.s, &self.q);
        let tangent = combine(&here.sx, &self.q).normalize();
        // the forces at node A only: the nodal vector with node B's part removed
        let at_a = [self.nodal[0], self.nodal[1], Vec3::zeros(), Vec3::zeros()];
        let (mut force, mut moment) = wrench(&at_a, &self.q, r);
        force = -force;
        moment = -moment;
        let (points, weights) = gauss_legendre_unit(5);
        for (&p, &w) in points.iter().zip(weights) {
            let shape = HermiteShape::at(p * xi, length);
            let load = combine(&shape.s, &self.a) * self.rho_a - self.f;
            let ds = w * xi * length;
            force += load * ds;
            moment += (combine(&shape.s, &self.q) - r).cross(&load) * ds;
        }
        // a marker at the section (within round-off of the arc length) belongs to the part beyond
        for m in self.inside.iter().filter(|m| m.xi < xi - 1e-9) {
            let (f, mz) = wrench(&m.force, &self.q, r);
            force -= f;
            moment -= mz;
        }
        (force, moment, tangent)
    }

    /// The section forces at ξ of a planar beam, in the frame (t, e_z × t, e_z).
    pub(super) fn planar_section(&self, xi: f64) -> SectionForces {
        let (force, moment, t) = self.resultant(xi);
        let z = Vec3::z();
        SectionForces::in_frame(force, moment, [t, z.cross(&t), z])
    }
}

#[cfg(test)]
mod tests;
