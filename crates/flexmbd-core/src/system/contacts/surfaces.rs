//! The contacts with beams' surfaces in the system (see [`super::super::contact::beam_surface`]):
//! the broad phase over pairs of elements, by the boxes of blocks of elements and then of the
//! elements, and the pairs' gaps and static step limits.

use super::super::contact::beam_surface::{ElementState, PairContact};
use super::super::contact::Contact;
use super::{BeamBoxes, BLOCK};
use crate::system::System;

impl System {
    /// Element `element` of beam `beam` at (q, q̇).
    fn element_state(&self, beam: usize, element: usize, q: &[f64], v: &[f64]) -> ElementState {
        let b = &self.beams[beam];
        ElementState {
            index: element,
            e: b.element_coordinates(element, q),
            edot: b.element_coordinates(element, v),
            length: b.elements[element].length,
            start: b.geometry.arc_length(element, 0.0),
        }
    }

    /// Whether, in self-contact, the second element of `pair` lies wholly before the part of the
    /// beam that the first one's points are tested against (see [`Contact::pair_contacts`]).
    fn excluded(&self, c: &Contact, pair: (usize, usize)) -> bool {
        let g = &self.beams[c.beam].geometry;
        c.exclusion()
            .is_some_and(|x| g.arc_length(pair.1, 1.0) - g.arc_length(pair.0, 0.0) < x)
    }

    /// For each element of the contact's beam, the obstacle beam's elements whose boxes come
    /// within `reach` [m] of its box (both beams boxed in `boxes`).
    fn surface_candidates(&self, c: &Contact, boxes: &[Option<BeamBoxes>], reach: f64) -> Vec<(usize, Vec<usize>)> {
        let (other, _) = c.surface().expect("a contact with a beam's surface");
        let (own, theirs) = (
            boxes[c.beam].as_ref().expect("the boxes of a beam with contacts"),
            boxes[other].as_ref().expect("the boxes of a beam with contacts"),
        );
        let mut out: Vec<(usize, Vec<usize>)> = Vec::new();
        for (ba, box_a) in own.blocks.iter().enumerate() {
            for (bb, box_b) in theirs.blocks.iter().enumerate() {
                if box_a.distance(box_b) >= reach {
                    continue;
                }
                for i in ba * BLOCK..((ba + 1) * BLOCK).min(own.elements.len()) {
                    let near = (bb * BLOCK..((bb + 1) * BLOCK).min(theirs.elements.len())).filter(|&j| {
                        own.elements[i].distance(&theirs.elements[j]) < reach && !self.excluded(c, (i, j))
                    });
                    let near: Vec<usize> = near.collect();
                    if near.is_empty() {
                        continue;
                    }
                    match out.iter_mut().find(|(e, _)| *e == i) {
                        Some((_, list)) => list.extend(near),
                        None => out.push((i, near)),
                    }
                }
            }
        }
        out
    }

    /// The reach h + h_o [m] of a contact with a beam's surface.
    fn reach(c: &Contact) -> f64 {
        c.offset + c.surface().expect("a contact with a beam's surface").1
    }

    /// Calls `f(contact, action)` with every pair of elements a contact with a beam's surface
    /// presses together at (q, q̇) (the beams' `boxes` at q), with derivatives if `tangent`.
    pub(super) fn for_each_pair_contact(
        &self,
        boxes: &[Option<BeamBoxes>],
        q: &[f64],
        v: &[f64],
        tangent: bool,
        mut f: impl FnMut(usize, &PairContact),
    ) {
        for (k, c) in self.contacts.iter().enumerate() {
            let Some((other, _)) = c.surface() else {
                continue;
            };
            for (element, near) in self.surface_candidates(c, boxes, Self::reach(c)) {
                let own = self.element_state(c.beam, element, q, v);
                let others: Vec<ElementState> = near.iter().map(|&j| self.element_state(other, j, q, v)).collect();
                for pair in c.pair_contacts(&own, &others, tangent) {
                    f(k, &pair);
                }
            }
        }
    }

    /// The smallest gap [m] between a contact's beam and the obstacle beam at q, and the arc length
    /// of the contact beam's point where it is: branch and bound over pairs of blocks, then of
    /// elements, nearest boxes first.
    pub(super) fn surface_gap(&self, c: &Contact, boxes: &[Option<BeamBoxes>], q: &[f64]) -> (f64, f64) {
        let (other, _) = c.surface().expect("a contact with a beam's surface");
        let (own, theirs) = (
            boxes[c.beam].as_ref().expect("the boxes of a beam with contacts"),
            boxes[other].as_ref().expect("the boxes of a beam with contacts"),
        );
        let reach = Self::reach(c);
        let mut blocks: Vec<(f64, usize, usize)> = Vec::new();
        for (ba, box_a) in own.blocks.iter().enumerate() {
            for (bb, box_b) in theirs.blocks.iter().enumerate() {
                blocks.push((box_a.distance(box_b) - reach, ba, bb));
            }
        }
        blocks.sort_by(|a, b| a.0.total_cmp(&b.0));
        let (mut gap, mut at) = (f64::INFINITY, 0.0);
        for (bound, ba, bb) in blocks {
            if bound >= gap {
                break;
            }
            let mut pairs: Vec<(f64, usize, usize)> = Vec::new();
            for i in ba * BLOCK..((ba + 1) * BLOCK).min(own.elements.len()) {
                for j in bb * BLOCK..((bb + 1) * BLOCK).min(theirs.elements.len()) {
                    if !self.excluded(c, (i, j)) {
                        pairs.push((own.elements[i].distance(&theirs.elements[j]) - reach, i, j));
                    }
                }
            }
            pairs.sort_by(|a, b| a.0.total_cmp(&b.0));
            for (bound, i, j) in pairs {
                if bound >= gap {
                    break;
                }
                let own_state = self.element_state(c.beam, i, q, q);
                let (g, xi) = c.pair_gap(&own_state, &[self.element_state(other, j, q, q)]);
                if g < gap {
                    (gap, at) = (g, own_state.arc_length(xi));
                }
            }
        }
        (gap, at)
    }

    /// The largest α ∈ [0, 1] for which the step from q₀ towards q₁ takes contact `c`'s beam no
    /// deeper into the obstacle beam's surface than `depth` [m] beyond where it was (see
    /// [`Contact::pair_step_length`]), both states boxed (`boxes`) and swept together.
    pub(super) fn surface_step_length(
        &self,
        c: &Contact,
        boxes: [&[Option<BeamBoxes>]; 2],
        q: [&[f64]; 2],
        depth: f64,
    ) -> f64 {
        let (other, _) = c.surface().expect("a contact with a beam's surface");
        let swept: Vec<Option<BeamBoxes>> = boxes[0]
            .iter()
            .zip(boxes[1])
            .map(|(a, b)| Some(a.as_ref()?.union(b.as_ref()?)))
            .collect();
        let mut alpha: f64 = 1.0;
        for (element, near) in self.surface_candidates(c, &swept, Self::reach(c) + depth) {
            let own = q.map(|q| self.element_state(c.beam, element, q, q));
            let others = q.map(|q| {
                near.iter()
                    .map(|&j| self.element_state(other, j, q, q))
                    .collect::<Vec<_>>()
            });
            alpha = alpha.min(c.pair_step_length([&own[0], &own[1]], [&others[0], &others[1]], depth));
        }
        alpha
    }
}
