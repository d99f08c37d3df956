//! The contacts' share of the system: their generalized forces in the residual, their tangents in
//! the iteration matrix, their energy and dissipation, the resultants the sensors record and the
//! loads inside elements that the section forces take.

use super::contact::{Contact, ContactResultant, ElementContact};
use super::System;
use crate::math::Vec8;

impl System {
    /// Calls `f` with every element of contact `c`'s beam that the obstacle touches at (q, q̇).
    pub(super) fn for_each_contact_element(
        &self,
        c: &Contact,
        q: &[f64],
        v: &[f64],
        mut f: impl FnMut(&ElementContact),
    ) {
        let beam = &self.beams[c.beam];
        let o = c.obstacle_state(q, v);
        for (element, el) in beam.elements.iter().enumerate() {
            let e = beam.element_coordinates(element, q);
            let edot = beam.element_coordinates(element, v);
            if let Some(ec) = c.element_contact(&o, element, el.length, &e, &edot) {
                f(&ec);
            }
        }
    }

    /// Which elements the contacts touch at q, as a fingerprint (None without contacts): Newton's
    /// method forms a new iteration matrix when it changes.
    pub fn touching_contacts(&self, q: &[f64]) -> Option<u64> {
        if self.contacts.is_empty() {
            return None;
        }
        let mut hash = std::hash::DefaultHasher::new();
        for (k, c) in self.contacts.iter().enumerate() {
            let beam = &self.beams[c.beam];
            let o = c.obstacle_state(q, q);
            for (element, el) in beam.elements.iter().enumerate() {
                if c.touches(&o, &beam.element_coordinates(element, q), el.length) {
                    std::hash::Hash::hash(&(k, element), &mut hash);
                }
            }
        }
        Some(std::hash::Hasher::finish(&hash))
    }

    /// The contacts' coordinates of element `element`: the element's eight, then the obstacle body's three.
    fn contact_dofs(&self, c: &Contact, element: usize, q: &[f64]) -> Vec<usize> {
        let body = c.obstacle_state(q, q).body_dofs();
        self.beams[c.beam].element_dofs[element]
            .iter()
            .copied()
            .chain(body.into_iter().flatten())
            .collect()
    }

    /// Adds s·Q of every contact to `out` (global vector).
    pub(super) fn add_contact_forces(&self, q: &[f64], v: &[f64], s: f64, out: &mut [f64]) {
        for c in &self.contacts {
            self.for_each_contact_element(c, q, v, |ec| {
                let dofs = self.contact_dofs(c, ec.element, q);
                for (k, &d) in dofs.iter().enumerate() {
                    out[d] += s * if k < 8 { ec.force[k] } else { ec.body_force[k - 8] };
                }
            });
        }
    }

    /// Adds c_K (−∂Q/∂q) + c_C (−∂Q/∂q̇) of every contact to the iteration matrix `values`.
    pub(super) fn add_contact_tangents(&self, q: &[f64], v: &[f64], stiffness: f64, damping: f64, values: &mut [f64]) {
        for c in &self.contacts {
            self.for_each_contact_element(c, q, v, |ec| {
                let dofs = self.contact_dofs(c, ec.element, q);
                for (r, &dr) in dofs.iter().enumerate() {
                    for (k, &dk) in dofs.iter().enumerate() {
                        values[self.pattern.index(dr, dk)] +=
                            stiffness * ec.stiffness[(r, k)] + damping * ec.damping[(r, k)];
                    }
                }
            });
        }
    }

    /// The (row, column) pairs the contacts may write: each element of the beam with the obstacle body.
    pub(super) fn contact_pattern_entries(
        contacts: &[Contact],
        beams: &[super::Beam],
        q: &[f64],
    ) -> Vec<(usize, usize)> {
        let mut entries = Vec::new();
        for c in contacts {
            if let Some(body) = c.obstacle_state(q, q).body_dofs() {
                for element in &beams[c.beam].element_dofs {
                    let dofs: Vec<usize> = element.iter().copied().chain(body).collect();
                    entries.extend(dofs.iter().flat_map(|&r| dofs.iter().map(move |&k| (r, k))));
                }
            }
        }
        entries
    }

    /// The contacts' elastic energy ∫½kδ² ds and dissipated power [J, W].
    pub(super) fn contact_energy(&self, q: &[f64], v: &[f64]) -> (f64, f64) {
        let (mut energy, mut power) = (0.0, 0.0);
        for c in &self.contacts {
            self.for_each_contact_element(c, q, v, |ec| {
                energy += ec.energy;
                power += ec.dissipation;
            });
        }
        (energy, power)
    }

    /// The resultant of contact `index` at (q, q̇), for its sensor.
    pub fn contact_resultant(&self, index: usize, q: &[f64], v: &[f64]) -> ContactResultant {
        let c = &self.contacts[index];
        let beam = &self.beams[c.beam];
        let mut r = ContactResultant::default();
        let mut moment = 0.0;
        self.for_each_contact_element(c, q, v, |ec| {
            r.normal += ec.normal;
            r.friction += ec.friction;
            moment += ec.moment_along + beam.geometry.arc_length(ec.element, 0.0) * ec.normal;
        });
        let o = c.obstacle_state(q, v);
        let (mut gap, mut nearest) = (f64::INFINITY, 0.0);
        for (element, el) in beam.elements.iter().enumerate() {
            let (g, xi) = c.element_gap(&o, &beam.element_coordinates(element, q), el.length);
            if g < gap {
                (gap, nearest) = (g, beam.geometry.arc_length(element, xi));
            }
        }
        r.gap = gap;
        r.arc_length = if r.normal > 0.0 { moment / r.normal } else { nearest };
        r
    }

    /// The contacts' loads inside element `element` of beam `beam`: the generalized force of each
    /// Gauss point, at its ξ.
    pub(super) fn contact_points(&self, beam: usize, element: usize, q: &[f64], v: &[f64]) -> Vec<(f64, Vec8)> {
        let mut out = Vec::new();
        for c in self.contacts.iter().filter(|c| c.beam == beam) {
            let b = &self.beams[beam];
            let o = c.obstacle_state(q, v);
            let (e, edot) = (b.element_coordinates(element, q), b.element_coordinates(element, v));
            if let Some(ec) = c.element_contact(&o, element, b.elements[element].length, &e, &edot) {
                out.extend(ec.points);
            }
        }
        out
    }
}
