//! The contacts' share of the system: their generalized forces in the residual, their tangents in
//! the iteration matrix, their energy and dissipation, the resultants the sensors record and the
//! loads inside elements that the section forces take.
//!
//! Broad phase: each beam with contacts is boxed once per evaluation, element by element (the box of
//! its Bézier control points holds its centre line) and in blocks of [`BLOCK`] elements; a contact
//! looks only into the blocks and then the elements whose boxes it may reach, so an obstacle far
//! from most of a long beam costs a few box tests per block.

use super::contact::{BoundingBox, Contact, ContactResultant, ElementContact, ObstacleState};
use super::System;
use crate::math::Vec8;

/// Elements per block of the broad phase.
const BLOCK: usize = 16;

/// The boxes of one beam at one state: of every element and of every block of elements.
struct BeamBoxes {
    elements: Vec<BoundingBox>,
    blocks: Vec<BoundingBox>,
}

/// A contact's elements that its obstacle may reach at one state.
struct Candidates {
    contact: usize,
    obstacle: ObstacleState,
    elements: Vec<usize>,
}

impl System {
    fn beam_boxes(&self, beam: usize, q: &[f64]) -> BeamBoxes {
        let b = &self.beams[beam];
        let elements: Vec<BoundingBox> = (0..b.elements.len())
            .map(|e| BoundingBox::of_element(&b.element_coordinates(e, q), b.elements[e].length))
            .collect();
        let blocks = elements
            .chunks(BLOCK)
            .map(|c| c[1..].iter().fold(c[0], |acc, b| acc.union(b)))
            .collect();
        BeamBoxes { elements, blocks }
    }

    /// The broad phase at (q, q̇) for every contact (or only `only`).
    fn candidates(&self, q: &[f64], v: &[f64], only: Option<usize>) -> Vec<Candidates> {
        let mut boxes: Vec<Option<BeamBoxes>> = (0..self.beams.len()).map(|_| None).collect();
        let mut out = Vec::new();
        for (k, c) in self.contacts.iter().enumerate() {
            if only.is_some_and(|i| i != k) {
                continue;
            }
            let o = c.obstacle_state(q, v);
            let beam = boxes[c.beam].get_or_insert_with(|| self.beam_boxes(c.beam, q));
            let mut elements = Vec::new();
            for (block, bb) in beam.blocks.iter().enumerate() {
                if c.clearance(&o, bb) >= 0.0 {
                    continue;
                }
                let first = block * BLOCK;
                let last = (first + BLOCK).min(beam.elements.len());
                elements.extend((first..last).filter(|&e| c.clearance(&o, &beam.elements[e]) < 0.0));
            }
            out.push(Candidates {
                contact: k,
                obstacle: o,
                elements,
            });
        }
        out
    }

    /// Calls `f(contact, action)` with every element a contact touches at (q, q̇) (of contact `only`),
    /// the action's derivatives with it if `tangent`.
    fn for_each_contact_element(
        &self,
        q: &[f64],
        v: &[f64],
        only: Option<usize>,
        tangent: bool,
        mut f: impl FnMut(usize, &ElementContact),
    ) {
        for cand in self.candidates(q, v, only) {
            let c = &self.contacts[cand.contact];
            let beam = &self.beams[c.beam];
            for &element in &cand.elements {
                let (e, edot) = (
                    beam.element_coordinates(element, q),
                    beam.element_coordinates(element, v),
                );
                let length = beam.elements[element].length;
                if let Some(ec) = c.element_contact(&cand.obstacle, element, length, &e, &edot, tangent) {
                    f(cand.contact, &ec);
                }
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
        for cand in self.candidates(q, q, None) {
            let c = &self.contacts[cand.contact];
            let beam = &self.beams[c.beam];
            for &element in &cand.elements {
                let e = beam.element_coordinates(element, q);
                if c.touches(&cand.obstacle, &e, beam.elements[element].length) {
                    std::hash::Hash::hash(&(cand.contact, element), &mut hash);
                }
            }
        }
        Some(std::hash::Hasher::finish(&hash))
    }

    /// The coordinates of a contact's action on element `element`: the element's eight, then the
    /// obstacle body's three.
    fn contact_dofs(&self, c: &Contact, element: usize) -> Vec<usize> {
        let body = c.body_dofs();
        self.beams[c.beam].element_dofs[element]
            .iter()
            .copied()
            .chain(body.into_iter().flatten())
            .collect()
    }

    /// Adds s·Q of every contact to `out` (global vector).
    pub(super) fn add_contact_forces(&self, q: &[f64], v: &[f64], s: f64, out: &mut [f64]) {
        if self.contacts.is_empty() {
            return;
        }
        self.for_each_contact_element(q, v, None, false, |k, ec| {
            let dofs = self.contact_dofs(&self.contacts[k], ec.element);
            for (i, &d) in dofs.iter().enumerate() {
                out[d] += s * if i < 8 { ec.force[i] } else { ec.body_force[i - 8] };
            }
        });
    }

    /// Adds c_K (−∂Q/∂q) + c_C (−∂Q/∂q̇) of every contact to the iteration matrix `values`.
    pub(super) fn add_contact_tangents(&self, q: &[f64], v: &[f64], stiffness: f64, damping: f64, values: &mut [f64]) {
        if self.contacts.is_empty() {
            return;
        }
        self.for_each_contact_element(q, v, None, true, |k, ec| {
            let dofs = self.contact_dofs(&self.contacts[k], ec.element);
            for (r, &dr) in dofs.iter().enumerate() {
                for (i, &di) in dofs.iter().enumerate() {
                    values[self.pattern.index(dr, di)] +=
                        stiffness * ec.stiffness[(r, i)] + damping * ec.damping[(r, i)];
                }
            }
        });
    }

    /// The (row, column) pairs the contacts may write: each element of the beam with the obstacle body.
    pub(super) fn contact_pattern_entries(contacts: &[Contact], beams: &[super::Beam]) -> Vec<(usize, usize)> {
        let mut entries = Vec::new();
        for c in contacts {
            if let Some(body) = c.body_dofs() {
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
        if !self.contacts.is_empty() {
            self.for_each_contact_element(q, v, None, false, |_, ec| {
                energy += ec.energy;
                power += ec.dissipation;
            });
        }
        (energy, power)
    }

    /// The resultant of contact `index` at (q, q̇), for its sensor; the gap by branch and bound over
    /// the blocks and elements, nearest box first.
    pub fn contact_resultant(&self, index: usize, q: &[f64], v: &[f64]) -> ContactResultant {
        let c = &self.contacts[index];
        let beam = &self.beams[c.beam];
        let mut r = ContactResultant::default();
        let mut moment = 0.0;
        self.for_each_contact_element(q, v, Some(index), false, |_, ec| {
            r.normal += ec.normal;
            r.friction += ec.friction;
            moment += ec.moment_along + beam.geometry.arc_length(ec.element, 0.0) * ec.normal;
        });
        let o = c.obstacle_state(q, v);
        let boxes = self.beam_boxes(c.beam, q);
        let mut order: Vec<(f64, usize)> = boxes
            .elements
            .iter()
            .enumerate()
            .map(|(e, b)| (c.clearance(&o, b), e))
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut gap, mut nearest) = (f64::INFINITY, 0.0);
        for (bound, element) in order {
            if bound >= gap {
                break;
            }
            let (g, xi) = c.element_gap(&o, &beam.element_coordinates(element, q), beam.elements[element].length);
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
        let b = &self.beams[beam];
        for c in self.contacts.iter().filter(|c| c.beam == beam) {
            let o = c.obstacle_state(q, v);
            let (e, edot) = (b.element_coordinates(element, q), b.element_coordinates(element, v));
            if let Some(ec) = c.element_contact(&o, element, b.elements[element].length, &e, &edot, false) {
                out.extend(ec.points);
            }
        }
        out
    }
}
