//! The contacts with beams' surfaces in the system (see [`super::super::contact::beam_surface`]):
//! the broad phase over pairs of elements, by the boxes of blocks of elements and then of the
//! elements, and the pairs' gaps and static step limits.

use super::super::contact::beam_surface::{ElementState, PairContact};
use super::super::contact::Contact;
use super::{BeamBoxes, BoundingBox, BLOCK};
use crate::system::System;

impl System {
    /// Element `element` of beam `beam` at (q, q̇).
    fn element_state(&self, beam: usize, element: usize, q: &[f64], v: &[f64]) -> ElementState {
        let b = &self.beams[beam];
        ElementState::new(
            element,
            b.element_coordinates(element, q),
            b.element_coordinates(element, v),
            b.elements[element].length,
            b.geometry.arc_length(element, 0.0),
        )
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
        let mut near: Vec<Vec<usize>> = vec![Vec::new(); own.elements.len()];
        for (ba, bb) in block_pairs(&own.blocks, &theirs.blocks, reach) {
            for (i, list) in near
                .iter_mut()
                .enumerate()
                .take(((ba + 1) * BLOCK).min(own.elements.len()))
                .skip(ba * BLOCK)
            {
                list.extend(
                    (bb * BLOCK..((bb + 1) * BLOCK).min(theirs.elements.len())).filter(|&j| {
                        own.elements[i].distance(&theirs.elements[j]) < reach && !self.excluded(c, (i, j))
                    }),
                );
            }
        }
        near.into_iter()
            .enumerate()
            .filter(|(_, list)| !list.is_empty())
            .collect()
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

/// The pairs (own block, their block) whose boxes come within `reach` [m] of each other: their
/// blocks sorted along the axis (x or y) over which their centres spread most, each of ours
/// compared only with those whose extent along it can reach it (sweep and prune), so that two
/// beams along each other cost a few box tests per block.
fn block_pairs(own: &[BoundingBox], theirs: &[BoundingBox], reach: f64) -> Vec<(usize, usize)> {
    let spread = |axis: usize| {
        let centres = theirs.iter().map(|b| 0.5 * (b.min[axis] + b.max[axis]));
        centres.clone().fold(f64::NEG_INFINITY, f64::max) - centres.fold(f64::INFINITY, f64::min)
    };
    let axis = if spread(1) > spread(0) { 1 } else { 0 };
    let mut sorted: Vec<usize> = (0..theirs.len()).collect();
    sorted.sort_by(|&a, &b| theirs[a].min[axis].total_cmp(&theirs[b].min[axis]));
    let widest = theirs.iter().map(|b| b.max[axis] - b.min[axis]).fold(0.0, f64::max);
    let mut out = Vec::new();
    for (ba, box_a) in own.iter().enumerate() {
        let from = sorted.partition_point(|&k| theirs[k].min[axis] < box_a.min[axis] - reach - widest);
        for &bb in &sorted[from..] {
            if theirs[bb].min[axis] > box_a.max[axis] + reach {
                break;
            }
            if box_a.distance(&theirs[bb]) < reach {
                out.push((ba, bb));
            }
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::math::Vec2;

    /// Boxes along a spiral (its turns pass near each other) and along a line across it.
    fn boxes(turns: f64, n: usize, size: f64) -> Vec<BoundingBox> {
        (0..n)
            .map(|k| {
                let t = turns * std::f64::consts::TAU * k as f64 / n as f64;
                let c = Vec2::new(t.cos(), t.sin()) * (1.0 + 0.1 * t);
                BoundingBox {
                    min: c - Vec2::repeat(size),
                    max: c + Vec2::repeat(size),
                }
            })
            .collect()
    }

    #[test]
    fn sweep_and_prune_finds_the_pairs_that_all_pairs_find() {
        let spiral = boxes(3.0, 200, 0.04);
        let line: Vec<BoundingBox> = (0..50)
            .map(|k| {
                let c = Vec2::new(-2.0 + 0.08 * k as f64, 0.3);
                BoundingBox {
                    min: c - Vec2::new(0.05, 0.01),
                    max: c + Vec2::new(0.05, 0.01),
                }
            })
            .collect();
        for (own, theirs) in [(&spiral, &spiral), (&line, &spiral), (&spiral, &line)] {
            for reach in [0.0, 0.02, 0.3] {
                let mut all: Vec<(usize, usize)> = (0..own.len())
                    .flat_map(|a| (0..theirs.len()).map(move |b| (a, b)))
                    .filter(|&(a, b)| own[a].distance(&theirs[b]) < reach)
                    .collect();
                let mut pruned = block_pairs(own, theirs, reach);
                all.sort_unstable();
                pruned.sort_unstable();
                assert!(!all.is_empty() || reach == 0.0);
                assert_eq!(pruned, all, "reach {reach}");
            }
        }
    }
}
