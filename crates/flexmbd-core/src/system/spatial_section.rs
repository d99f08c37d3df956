//! Section forces and the section frame of spatial beams: the balance of an element up to the
//! section ([`ElementBalance`], shared with planar beams) with the forces on a spatial cable, in
//! the frame (t, y, z) that the section had at the start turned with its tangent.
//!
//! The cable has no material frame, so the section's y and z axes are defined from the start: the
//! start frame (t₀, y₀, z₀) with y₀ = e_z × t₀/|e_z × t₀| (the left normal of a beam in the x–y
//! plane, so that a spatial model lying in a plane has the planar fibres; y₀ = e_y where
//! t₀ = ±e_z) and z₀ = t₀ × y₀, turned by the smallest rotation that takes t₀ to the tangent t
//! now: R = I + [c]ₓ + [c]ₓ²/(1 + t₀·t), c = t₀ × t (no twist about the tangent, which the cable
//! does not have). It is undefined where the tangent has turned right round (t₀·t = −1).

use super::constraint::{ConstraintJacobian, ConstraintKind, MAX_ROWS};
use super::force::{LoadKind, LoadPlace, SpringKind};
use super::section_forces::{nodal, ElementBalance, InteriorForce, SectionForces, State};
use super::spatial_marker::Term;
use super::System;
use crate::element::ancf_cable_3d::{AncfCable3d, CableForces};
use crate::math::Vec3;

/// The start frame's y₀ at the unit start tangent t₀: e_z × t₀ normalized, e_y where t₀ = ±e_z.
fn start_normal(t0: &Vec3) -> Vec3 {
    let y = Vec3::z().cross(t0);
    if y.norm() > 1e-9 {
        y.normalize()
    } else {
        Vec3::y()
    }
}

/// The frame (t, y, z) of the start frame at t₀ turned by the smallest rotation onto t (unit
/// vectors); NaN where t = −t₀.
pub fn turned_frame(t0: &Vec3, t: &Vec3) -> [Vec3; 3] {
    let y0 = start_normal(t0);
    let c = t0.cross(t);
    let cy = c.cross(&y0);
    let y = y0 + cy + c.cross(&cy) / (1.0 + t0.dot(t));
    [*t, y, t.cross(&y)]
}

impl System {
    /// The section frame (t, y, z) at the point (element, ξ) of spatial beam `beam` whose unit
    /// tangent is `tangent` now (see the module's doc).
    pub fn section_frame(&self, beam: usize, point: (usize, f64), tangent: Vec3) -> [Vec3; 3] {
        let t0 = self.spatial_beams[beam].point(point).slope(&self.q0).normalize();
        turned_frame(&t0, &tangent)
    }

    /// The section forces at the point (element, ξ) of spatial beam `beam` from the balance of
    /// its element.
    pub(super) fn spatial_section(&self, balance: &ElementBalance, beam: usize, point: (usize, f64)) -> SectionForces {
        let (force, moment, t) = balance.resultant(point.1);
        SectionForces::in_frame(force, moment, self.section_frame(beam, point, t))
    }

    /// The balance of element `element` of spatial beam `beam`: its state and the forces on it.
    pub(super) fn spatial_element_balance(&self, beam: usize, element: usize, s: &State) -> ElementBalance {
        let b = &self.spatial_beams[beam];
        let el = &b.elements[element];
        let at = |x: &[f64]| b.element_coordinates(element, x);
        let (q, v, a) = (at(s.q), at(s.v), at(s.a));
        let mut forces = CableForces::default();
        el.evaluate(&q, &v, false, &mut forces);
        let rho_a = el.properties.mass_per_length;
        let f = self.gravity * rho_a + self.distributed_load(beam, s.t);
        let p =
            self.spatial_element_mass[beam][element].mul(&a) + forces.force - AncfCable3d::uniform_load(el.length, f);
        ElementBalance::new(
            el.length,
            [nodal(q.as_slice()), nodal(a.as_slice()), nodal(p.as_slice())],
            self.spatial_interior_forces(beam, element, s),
            (rho_a, f),
        )
    }

    /// The generalized forces of the loads, joints, springs and contacts acting inside element `element`
    /// of spatial beam `beam` (not at its nodes).
    fn spatial_interior_forces(&self, beam: usize, element: usize, s: &State) -> Vec<InteriorForce> {
        let dofs = &self.spatial_beams[beam].element_dofs[element];
        let local = |d: usize| dofs.iter().position(|&e| e == d);
        let inside = |xi: f64| xi > 0.0 && xi < 1.0;
        let mut out = Vec::new();
        for load in &self.loads {
            if let LoadKind::Pattern {
                entries,
                place:
                    LoadPlace::At {
                        beam: on,
                        point: (e, xi),
                    },
                function,
            } = &load.kind
            {
                if *on == beam && *e == element && inside(*xi) {
                    let mut g = [0.0; 12];
                    let scale = function.value(s.t);
                    for &(d, v) in entries {
                        if let Some(i) = local(d) {
                            g[i] += v * scale;
                        }
                    }
                    out.push(InteriorForce {
                        xi: *xi,
                        force: nodal(&g),
                    });
                }
            }
        }
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let ConstraintKind::Spatial(j) = &c.kind else {
                continue;
            };
            let Some(xi) = j.beam_point().filter(|p| p.dofs == *dofs && inside(p.xi)).map(|p| p.xi) else {
                continue;
            };
            c.kind.evaluate(s.q, s.t, &mut phi, &mut jac);
            let lambda = &s.lambda[c.row..c.row + c.kind.rows()];
            let mut g = [0.0; 12];
            for (col, &d) in c.dofs.iter().enumerate() {
                if let Some(i) = local(d) {
                    g[i] -= (0..lambda.len()).map(|r| jac[(r, col)] * lambda[r]).sum::<f64>();
                }
            }
            out.push(InteriorForce { xi, force: nodal(&g) });
        }
        for c in &self.constraints {
            // +λ at r(s) while s is inside this element (at a node, the nodal balance takes it)
            let ConstraintKind::Sliding(j) = &c.kind else {
                continue;
            };
            let p = j.point(s.q);
            if j.beam == beam && p.element == element && inside(p.xi) {
                let l = Vec3::from_column_slice(&s.lambda[c.row..c.row + 3]);
                out.push(InteriorForce {
                    xi: p.xi,
                    force: core::array::from_fn(|i| l * p.shape.s[i]),
                });
            }
        }
        for spring in &self.springs {
            let SpringKind::Spatial { ends, .. } = &spring.kind else {
                continue;
            };
            let at = ends.iter().find_map(|t| match t {
                Term::Beam { point, .. } if point.dofs == *dofs && inside(point.xi) => Some(point.xi),
                _ => None,
            });
            if let Some(xi) = at {
                let f = spring.force(s.q, s.v).force;
                let mut g = [0.0; 12];
                for (col, &d) in spring.dofs.iter().enumerate() {
                    if let Some(i) = local(d) {
                        g[i] -= f[col];
                    }
                }
                out.push(InteriorForce { xi, force: nodal(&g) });
            }
        }
        out.extend(
            self.cable_contact_points(beam, element, s)
                .into_iter()
                .map(|(xi, force)| InteriorForce {
                    xi,
                    force: nodal(force.as_slice()),
                }),
        );
        out
    }
}

#[cfg(test)]
mod tests;
