//! The contacts' share of the system: their generalized forces in the residual, their tangents in
//! the iteration matrix, their energy and dissipation, the resultants the sensors record and the
//! loads inside elements that the section forces take.
//!
//! Broad phase: each beam with contacts is boxed once per evaluation, element by element (the box of
//! its Bézier control points holds its centre line) and in blocks of [`BLOCK`] elements; a contact
//! looks only into the blocks and then the elements whose boxes it may reach, so an obstacle far
//! from most of a long beam costs a few box tests per block.

mod surfaces;

use super::contact::beam_surface::PairContact;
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

impl BeamBoxes {
    /// The boxes around this and `other` (of the same beam).
    fn union(&self, other: &Self) -> Self {
        let both = |a: &[BoundingBox], b: &[BoundingBox]| a.iter().zip(b).map(|(a, b)| a.union(b)).collect();
        BeamBoxes {
            elements: both(&self.elements, &other.elements),
            blocks: both(&self.blocks, &other.blocks),
        }
    }
}

/// What a contact applies at one state: to an element and its obstacle's body, or to a pair of
/// elements of beams pressed together.
enum Action<'a> {
    Element(&'a ElementContact),
    Pair(&'a PairContact),
}

impl Action<'_> {
    /// The element of the contact's beam.
    fn element(&self) -> usize {
        match self {
            Action::Element(ec) => ec.element,
            Action::Pair(pc) => pc.element,
        }
    }

    /// ∫p ds, ∫τ ds [N] and ∫ s p ds [N·m] over the element, in its own ξ·l.
    fn resultants(&self) -> (f64, f64, f64) {
        match self {
            Action::Element(ec) => (ec.normal, ec.friction, ec.moment_along),
            Action::Pair(pc) => (pc.normal, pc.friction, pc.moment_along),
        }
    }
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

    /// The boxes at q of every beam with contacts (None for the others).
    fn contact_boxes(&self, q: &[f64]) -> Vec<Option<BeamBoxes>> {
        (0..self.beams.len())
            .map(|beam| {
                self.contacts
                    .iter()
                    .any(|c| c.beam == beam || c.surface().is_some_and(|(b, _)| b == beam))
                    .then(|| self.beam_boxes(beam, q))
            })
            .collect()
    }

    /// The broad phase at (q, q̇) for every contact, with the beams' `boxes` at q.
    fn candidates(&self, boxes: &[Option<BeamBoxes>], q: &[f64], v: &[f64]) -> Vec<Candidates> {
        let mut out = Vec::with_capacity(self.contacts.len());
        for (k, c) in self.contacts.iter().enumerate().filter(|(_, c)| c.surface().is_none()) {
            let o = c.obstacle_state(q, v);
            let beam = boxes[c.beam].as_ref().expect("the boxes of a beam with contacts");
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

    /// Calls `f(contact, action)` with every element a contact touches at (q, q̇) (the beams' `boxes`
    /// at q), the action's derivatives with it if `tangent`.
    fn for_each_contact_element(
        &self,
        boxes: &[Option<BeamBoxes>],
        q: &[f64],
        v: &[f64],
        tangent: bool,
        mut f: impl FnMut(usize, &ElementContact),
    ) {
        for cand in self.candidates(boxes, q, v) {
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

    /// Calls `f(contact, action)` with every action of a contact at (q, q̇) (the beams' `boxes` at
    /// q), with derivatives if `tangent`: on an element and its obstacle's body, then on pairs of
    /// elements pressed together.
    fn for_each_action(
        &self,
        boxes: &[Option<BeamBoxes>],
        q: &[f64],
        v: &[f64],
        tangent: bool,
        mut f: impl FnMut(usize, Action),
    ) {
        self.for_each_contact_element(boxes, q, v, tangent, |k, ec| f(k, Action::Element(ec)));
        self.for_each_pair_contact(boxes, q, v, tangent, |k, pc| f(k, Action::Pair(pc)));
    }

    /// Calls `f(contact, action)` as [`Self::for_each_action`] does without derivatives, and returns
    /// which elements the contacts touch, as a fingerprint (None without contacts).
    fn for_each_touching(&self, q: &[f64], v: &[f64], mut f: impl FnMut(usize, Action)) -> Option<u64> {
        if self.contacts.is_empty() {
            return None;
        }
        let mut hash = std::hash::DefaultHasher::new();
        self.for_each_action(&self.contact_boxes(q), q, v, false, |k, action| {
            let elements = match action {
                Action::Element(ec) => (ec.element, usize::MAX),
                Action::Pair(pc) => (pc.element, pc.other),
            };
            std::hash::Hash::hash(&(k, elements), &mut hash);
            f(k, action);
        });
        Some(std::hash::Hasher::finish(&hash))
    }

    /// Whether the model has contacts with obstacles or beams (planar or spatial).
    pub fn has_contacts(&self) -> bool {
        !self.contacts.is_empty() || !self.spatial_contacts.is_empty()
    }

    /// Which elements the contacts touch at (q, q̇), as a fingerprint (None without contacts), the
    /// same as the residual's: Newton's method forms a new iteration matrix when it changes.
    pub fn touching_contacts(&self, q: &[f64], v: &[f64]) -> Option<u64> {
        if self.dimension == 3 {
            return self.add_cable_contact_forces(q, v, 0.0, &mut vec![0.0; self.ndof]);
        }
        self.for_each_touching(q, v, |_, _| {})
    }

    /// The coordinates of a contact's action: on an element, the element's eight, then the
    /// obstacle body's three; on a pair, the contact beam's element's eight, then the obstacle
    /// beam's.
    fn action_dofs(&self, c: &Contact, action: &Action) -> Vec<usize> {
        let own = self.beams[c.beam].element_dofs[action.element()].iter().copied();
        match (action, c.surface()) {
            (Action::Pair(pc), Some((other, _))) => own.chain(self.beams[other].element_dofs[pc.other]).collect(),
            _ => own.chain(c.body_dofs().into_iter().flatten()).collect(),
        }
    }

    /// Adds s·Q of every contact to `out` (global vector); returns [`Self::touching_contacts`].
    pub(super) fn add_contact_forces(&self, q: &[f64], v: &[f64], s: f64, out: &mut [f64]) -> Option<u64> {
        if self.dimension == 3 {
            return self.add_cable_contact_forces(q, v, s, out);
        }
        self.for_each_touching(q, v, |k, action| {
            let dofs = self.action_dofs(&self.contacts[k], &action);
            for (i, &d) in dofs.iter().enumerate() {
                out[d] += s * match (&action, i) {
                    (Action::Element(ec), 0..8) => ec.force[i],
                    (Action::Element(ec), _) => ec.body_force[i - 8],
                    (Action::Pair(pc), 0..8) => pc.force[i],
                    (Action::Pair(pc), _) => pc.other_force[i - 8],
                };
            }
        })
    }

    /// Adds c_K (−∂Q/∂q) + c_C (−∂Q/∂q̇) of every contact to the iteration matrix `values`; the
    /// entries outside its pattern (pairs of elements of beams in contact) go to `coupling`.
    pub fn add_contact_tangents(
        &self,
        q: &[f64],
        v: &[f64],
        stiffness: f64,
        damping: f64,
        values: &mut [f64],
        coupling: &mut Vec<(usize, usize, f64)>,
    ) {
        coupling.clear();
        if self.dimension == 3 {
            return self.add_cable_contact_tangents(q, v, stiffness, damping, values);
        }
        if self.contacts.is_empty() || (stiffness == 0.0 && damping == 0.0) {
            return;
        }
        self.for_each_action(&self.contact_boxes(q), q, v, true, |k, action| {
            let dofs = self.action_dofs(&self.contacts[k], &action);
            let value = |r: usize, i: usize| match &action {
                Action::Element(ec) => stiffness * ec.stiffness[(r, i)] + damping * ec.damping[(r, i)],
                Action::Pair(pc) => stiffness * pc.stiffness[(r, i)] + damping * pc.damping[(r, i)],
            };
            for (r, &dr) in dofs.iter().enumerate() {
                for (i, &di) in dofs.iter().enumerate() {
                    match self.pattern.find(dr, di) {
                        Some(index) => values[index] += value(r, i),
                        None => coupling.push((dr, di, value(r, i))),
                    }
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
        if self.dimension == 3 {
            return self.cable_contact_energy(q, v);
        }
        let (mut energy, mut power) = (0.0, 0.0);
        if !self.contacts.is_empty() {
            self.for_each_action(&self.contact_boxes(q), q, v, false, |_, action| {
                let (e, p) = match action {
                    Action::Element(ec) => (ec.energy, ec.dissipation),
                    Action::Pair(pc) => (pc.energy, pc.dissipation),
                };
                energy += e;
                power += p;
            });
        }
        (energy, power)
    }

    /// Every contact's resultant at (q, q̇), for the sensors; each gap by branch and bound over the
    /// blocks and their elements, nearest box first.
    pub fn contact_resultants(&self, q: &[f64], v: &[f64]) -> Vec<ContactResultant> {
        if self.dimension == 3 {
            return self.cable_contact_resultants(q, v);
        }
        let boxes = self.contact_boxes(q);
        let mut out = vec![ContactResultant::default(); self.contacts.len()];
        let mut moments = vec![0.0; self.contacts.len()];
        self.for_each_action(&boxes, q, v, false, |k, action| {
            let (normal, friction, moment_along) = action.resultants();
            out[k].normal += normal;
            out[k].friction += friction;
            let along = self.beams[self.contacts[k].beam]
                .geometry
                .arc_length(action.element(), 0.0);
            moments[k] += moment_along + along * normal;
        });
        for ((c, r), moment) in self.contacts.iter().zip(&mut out).zip(moments) {
            if c.surface().is_some() {
                let (gap, nearest) = self.surface_gap(c, &boxes, q);
                r.gap = gap;
                r.arc_length = if r.normal > 0.0 { moment / r.normal } else { nearest };
                continue;
            }
            let (beam, o) = (&self.beams[c.beam], c.obstacle_state(q, v));
            let bb = boxes[c.beam].as_ref().expect("the boxes of a beam with contacts");
            let nearest_first = |boxes: &[BoundingBox]| {
                let mut order: Vec<(f64, usize)> =
                    boxes.iter().enumerate().map(|(i, b)| (c.clearance(&o, b), i)).collect();
                order.sort_by(|a, b| a.0.total_cmp(&b.0));
                order
            };
            let (mut gap, mut nearest) = (f64::INFINITY, 0.0);
            for (bound, block) in nearest_first(&bb.blocks) {
                if bound >= gap {
                    break;
                }
                let first = block * BLOCK;
                let last = (first + BLOCK).min(bb.elements.len());
                for (bound, i) in nearest_first(&bb.elements[first..last]) {
                    if bound >= gap {
                        break;
                    }
                    let element = first + i;
                    let e = beam.element_coordinates(element, q);
                    let (g, xi) = c.element_gap(&o, &e, beam.elements[element].length);
                    if g < gap {
                        (gap, nearest) = (g, beam.geometry.arc_length(element, xi));
                    }
                }
            }
            r.gap = gap;
            r.arc_length = if r.normal > 0.0 { moment / r.normal } else { nearest };
        }
        out
    }

    /// The largest α ∈ [0, 1] for which the step from q₀ towards q₁ takes no contact's beam deeper
    /// into its obstacle than the section's half depth beyond where it was (see
    /// [`Contact::step_length`]); the broad phase boxes both states together.
    pub fn contact_step_length(&self, q0: &[f64], q1: &[f64]) -> (f64, Option<usize>) {
        let zeros = vec![0.0; q0.len()];
        let (boxes0, boxes1) = (self.contact_boxes(q0), self.contact_boxes(q1));
        let mut out = (1.0, None);
        for (k, c) in self.contacts.iter().enumerate() {
            let beam = &self.beams[c.beam];
            let depth = beam.section.surface();
            if c.surface().is_some() {
                let alpha = self.surface_step_length(c, [&boxes0, &boxes1], [q0, q1], depth);
                if alpha < out.0 {
                    out = (alpha, Some(k));
                }
                continue;
            }
            let o = [&c.obstacle_state(q0, &zeros), &c.obstacle_state(q1, &zeros)];
            let (b0, b1) = (
                boxes0[c.beam].as_ref().expect("the boxes of a beam with contacts"),
                boxes1[c.beam].as_ref().expect("the boxes of a beam with contacts"),
            );
            for element in 0..beam.elements.len() {
                let swept = b0.elements[element].union(&b1.elements[element]);
                if c.clearance(o[0], &swept) >= 0.0 && c.clearance(o[1], &swept) >= 0.0 {
                    continue;
                }
                let e = [
                    &beam.element_coordinates(element, q0),
                    &beam.element_coordinates(element, q1),
                ];
                let alpha = c.step_length(o, e, beam.elements[element].length, depth);
                if alpha < out.0 {
                    out = (alpha, Some(k));
                }
            }
        }
        out
    }

    /// The contacts' loads inside element `element` of beam `beam`: the generalized force of each
    /// Gauss point, at its ξ.
    pub(super) fn contact_points(&self, beam: usize, element: usize, q: &[f64], v: &[f64]) -> Vec<(f64, Vec8)> {
        let mut out = Vec::new();
        let b = &self.beams[beam];
        let touches = |c: &Contact| c.surface().is_some_and(|(other, _)| other == beam || c.beam == beam);
        if self.contacts.iter().any(touches) {
            self.for_each_pair_contact(&self.contact_boxes(q), q, v, false, |k, pc| {
                let c = &self.contacts[k];
                if c.beam == beam && pc.element == element {
                    out.extend_from_slice(&pc.points);
                }
                if c.surface().is_some_and(|(other, _)| other == beam) && pc.other == element {
                    out.extend_from_slice(&pc.other_points);
                }
            });
        }
        for c in self.contacts.iter().filter(|c| c.beam == beam && c.surface().is_none()) {
            let o = c.obstacle_state(q, v);
            let (e, edot) = (b.element_coordinates(element, q), b.element_coordinates(element, v));
            if let Some(ec) = c.element_contact(&o, element, b.elements[element].length, &e, &edot, false) {
                out.extend(ec.points);
            }
        }
        out
    }
}
