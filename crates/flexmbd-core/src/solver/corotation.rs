//! A kept iteration matrix turned with the parts it was formed for. Modified Newton solves with a
//! matrix A_s formed some steps before; a beam's elements have turned since, and A_s still holds
//! their axial stiffness EA/le along the old directions. Where that stiffness outweighs the
//! element's inertia term, β(ch/le)² (c = √(E/ρ)), an old direction couples an axial correction
//! into the transverse one and the iteration stalls. Turning each part's coordinate pairs by its
//! turn since A_s was formed, the correction T A_s⁻¹ Tᵀ r is that of the matrix turned with them,
//! T A_s Tᵀ, which is the present one for a rigid turn of the whole model (the mass matrix of a
//! planar ANCF beam and a body's translational mass are turn-invariant). A beam node turns with its
//! elements' chords r_{i+1} − r_i (which the ringing of a fine mesh turns less than a single node's
//! slope), a body with its angle; a mean of turns e^{iφ} is the direction of their sum. Parts joined
//! by a revolute joint or a weld take their mean turn together, with the joint's position
//! reactions: a joint's rows hold the parts' relative position exactly, and turning its two sides
//! apart would spoil them; a group held at an angle to the ground (a clamp, a motor on the ground)
//! does not turn, as its angle row would be spoiled by any turn. Planar models of beams and bodies joined by revolute joints and welds only: prismatic
//! and sliding joints, drivers, springs and contacts hold directions fixed in space, and a contact's
//! tangents are formed afresh at an iterate, where turning would turn them wrongly (turned, the
//! contact benchmark gained nothing: 2.117 against 2.119 iterations per step).

use crate::system::constraint::ConstraintKind;
use crate::system::marker::Marker;
use crate::system::System;

/// A pair of coordinates (or of multiplier rows) (i, j) that turns as one vector with part `part`.
#[derive(Clone, Copy, Debug)]
struct Pair {
    i: usize,
    j: usize,
    part: usize,
}

/// The pairs a planar system turns, its parts and the groups of parts that turn together.
#[derive(Clone, Debug, Default)]
pub(super) struct Corotation {
    /// Each beam node's first coordinate: its (x, y) and (x′, y′) turn with it, node k being part k.
    nodes: Vec<usize>,
    /// The other pairs: bodies' positions and joints' reactions.
    pairs: Vec<Pair>,
    /// Each element's chord r₂ − r₁ as its two nodes (parts), which take its turn.
    chords: Vec<[usize; 2]>,
    /// The bodies' angle coordinates and their parts.
    bodies: Vec<(usize, usize)>,
    /// Per part, its group: the parts joined by revolute joints and welds; per group, whether an
    /// angle row to the ground (a clamp, a motor on the ground) holds it unturned.
    group: Vec<usize>,
    held: Vec<bool>,
    /// Per part, the sum of its turns (cos φ, sin φ), then its group's mean turn; per group the sum.
    turns: Vec<(f64, f64)>,
    sums: Vec<(f64, f64)>,
    /// The coordinates the kept matrix was formed at.
    formed_at: Vec<f64>,
}

/// The root of `k` in a union-find forest.
fn root(parent: &mut [usize], mut k: usize) -> usize {
    while parent[k] != k {
        parent[k] = parent[parent[k]];
        k = parent[k];
    }
    k
}

impl Corotation {
    /// The pairs of `system`: every beam node's (x, y) and (x′, y′), every body's (x, y), and the
    /// reactions of the position rows of revolute joints and welds, which turn with the group of
    /// the parts they join (a beam point inside an element joins both its nodes). Empty for a
    /// spatial model and for one with other joints, drivers, springs or contacts, whose rows and
    /// tangents hold directions fixed in space or are formed afresh at an iterate (contacts).
    pub(super) fn new(system: &System) -> Self {
        let mut c = Corotation::default();
        let jointed = system
            .constraints
            .iter()
            .all(|k| matches!(k.kind, ConstraintKind::Revolute { .. } | ConstraintKind::Fixed { .. }));
        let planar = system.spatial_beams.is_empty() && system.spatial_bodies.is_empty();
        if !planar
            || !jointed
            || system.has_contacts()
            || !system.point_contacts.is_empty()
            || !system.springs.is_empty()
        {
            return c;
        }
        let mut node_of = std::collections::HashMap::new();
        let mut parts = 0;
        for beam in &system.beams {
            for d in &beam.element_dofs {
                let nodes = [d[0], d[4]].map(|x| {
                    *node_of.entry(x).or_insert_with(|| {
                        c.nodes.push(x);
                        parts += 1;
                        parts - 1
                    })
                });
                c.chords.push(nodes);
            }
        }
        let mut body_of = std::collections::HashMap::new();
        for body in &system.rigid_bodies {
            let x = body.first_dof;
            body_of.insert(x + 2, parts);
            c.bodies.push((x + 2, parts));
            c.pairs.push(Pair {
                i: x,
                j: x + 1,
                part: parts,
            });
            parts += 1;
        }
        let parts_of = |marker: &Marker| -> Vec<usize> {
            match marker {
                Marker::Ground { .. } => Vec::new(),
                Marker::Rigid { dofs, .. } => body_of.get(&dofs[2]).copied().into_iter().collect(),
                Marker::Beam { dofs, xi, .. } => {
                    let ends = [(*xi < 1.0, dofs[0]), (*xi > 0.0, dofs[4])];
                    ends.iter()
                        .filter(|e| e.0)
                        .filter_map(|e| node_of.get(&e.1).copied())
                        .collect()
                }
            }
        };
        let mut parent: Vec<usize> = (0..parts).collect();
        let mut reactions = Vec::new();
        let mut held = Vec::new();
        for constraint in &system.constraints {
            let (a, b, angle) = match &constraint.kind {
                ConstraintKind::Revolute { a, b, drive } => (a, b, drive.is_some()),
                ConstraintKind::Fixed { a, b, .. } => (a, b, true),
                _ => continue,
            };
            let joined: Vec<usize> = parts_of(a).into_iter().chain(parts_of(b)).collect();
            if let Some(&first) = joined.first() {
                for &k in &joined[1..] {
                    let (ra, rb) = (root(&mut parent, first), root(&mut parent, k));
                    parent[rb] = ra;
                }
                reactions.push((system.ndof + constraint.row, first));
                let grounded = matches!(a, Marker::Ground { .. }) || matches!(b, Marker::Ground { .. });
                if angle && grounded {
                    held.push(first);
                }
            }
        }
        for (i, part) in reactions {
            c.pairs.push(Pair { i, j: i + 1, part });
        }
        c.group = (0..parts).map(|k| root(&mut parent, k)).collect();
        c.held = vec![false; parts];
        for k in held {
            c.held[c.group[k]] = true;
        }
        c
    }

    /// Whether the kept matrix is turned (a planar model of the kinds [`Corotation::new`] takes).
    pub(super) fn turns(&self) -> bool {
        !self.nodes.is_empty() || !self.pairs.is_empty()
    }

    /// Records the coordinates q a new matrix is formed at.
    pub(super) fn formed(&mut self, q: &[f64]) {
        if self.turns() {
            self.formed_at.clear();
            self.formed_at.extend_from_slice(q);
        }
    }

    /// Solves with the kept matrix turned to the coordinates q: r ← T (solve(Tᵀ r)).
    pub(super) fn solve<E>(
        &mut self,
        q: &[f64],
        r: &mut [f64],
        solve: impl FnOnce(&mut [f64]) -> Result<(), E>,
    ) -> Result<(), E> {
        if !self.turns() || self.formed_at.len() != q.len() {
            return solve(r);
        }
        // turns as unit complex numbers e^{iφ}; a mean turn is the direction of their sum, and a
        // chord's turn ā·b is weighted by its lengths (equal within an element's stretch)
        let unit = |(c, s): (f64, f64)| {
            let norm = (c * c + s * s).sqrt();
            if norm > 0.0 {
                (c / norm, s / norm)
            } else {
                (1.0, 0.0)
            }
        };
        let before = &self.formed_at;
        self.turns.clear();
        self.turns.resize(self.group.len(), (0.0, 0.0));
        for &nodes in &self.chords {
            let [x1, x2] = nodes.map(|k| self.nodes[k]);
            let (a, b) = (
                (before[x2] - before[x1], before[x2 + 1] - before[x1 + 1]),
                (q[x2] - q[x1], q[x2 + 1] - q[x1 + 1]),
            );
            for k in nodes {
                self.turns[k].0 += a.0 * b.0 + a.1 * b.1;
                self.turns[k].1 += a.0 * b.1 - a.1 * b.0;
            }
        }
        for &(angle, k) in &self.bodies {
            let phi = q[angle] - before[angle];
            self.turns[k] = (phi.cos(), phi.sin());
        }
        self.sums.clear();
        self.sums.resize(self.group.len(), (0.0, 0.0));
        for (turn, &group) in self.turns.iter().zip(&self.group) {
            let (c, s) = unit(*turn);
            self.sums[group].0 += c;
            self.sums[group].1 += s;
        }
        for (turn, &group) in self.turns.iter_mut().zip(&self.group) {
            *turn = if self.held[group] {
                (1.0, 0.0)
            } else {
                unit(self.sums[group])
            };
        }
        self.rotate(r, -1.0);
        solve(r)?;
        self.rotate(r, 1.0);
        Ok(())
    }

    /// Turns every pair of `x` by its part's turn, backwards for `sign` −1.
    fn rotate(&self, x: &mut [f64], sign: f64) {
        for (&d, &(c, s)) in self.nodes.iter().zip(&self.turns) {
            let s = sign * s;
            let [a, b, a1, b1] = [x[d], x[d + 1], x[d + 2], x[d + 3]];
            x[d] = c * a - s * b;
            x[d + 1] = s * a + c * b;
            x[d + 2] = c * a1 - s * b1;
            x[d + 3] = s * a1 + c * b1;
        }
        for p in &self.pairs {
            let (c, s) = self.turns[p.part];
            let s = sign * s;
            let (a, b) = (x[p.i], x[p.j]);
            x[p.i] = c * a - s * b;
            x[p.j] = s * a + c * b;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{JointSpec, MarkerSpec, PathPoint};
    use crate::system::tests::{cantilever, with_tip_body};
    use crate::system::MatrixCoefficients;
    use nalgebra::{DMatrix, DVector};

    /// A bent beam welded to a body, free in the plane (no joint to the ground).
    fn free_system() -> System {
        let mut spec = cantilever(6, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0);
        spec.joints.clear();
        System::new(&with_tip_body(spec)).unwrap()
    }

    fn matrix(system: &System, q: &[f64], lambda: &[f64]) -> DMatrix<f64> {
        let c = MatrixCoefficients {
            mass: 1.0,
            damping: 0.0,
            stiffness: 1e-8,
        };
        let mut values = vec![0.0; system.pattern.nnz()];
        system.iteration_matrix(
            q,
            &vec![0.0; q.len()],
            lambda,
            0.0,
            1.0,
            c,
            &mut values,
            &mut Vec::new(),
        );
        let p = &system.pattern;
        let mut a = DMatrix::zeros(p.dim(), p.dim());
        for col in 0..p.dim() {
            for k in p.col_ptr()[col]..p.col_ptr()[col + 1] {
                a[(p.row_idx()[k], col)] = values[k];
            }
        }
        a
    }

    /// The correction of the matrix `kept`, formed at q0, turned to q1.
    fn turned_solve(system: &System, kept: &DMatrix<f64>, q0: &[f64], q1: &[f64], r: &DVector<f64>) -> DVector<f64> {
        let lu = kept.clone().lu();
        let mut corotation = Corotation::new(system);
        corotation.formed(q0);
        let mut x = r.as_slice().to_vec();
        corotation
            .solve(q1, &mut x, |x: &mut [f64]| {
                let y = lu.solve(&DVector::from_column_slice(x)).ok_or(())?;
                x.copy_from_slice(y.as_slice());
                Ok::<(), ()>(())
            })
            .unwrap();
        DVector::from_vec(x)
    }

    #[test]
    fn a_kept_matrix_turned_with_a_rigid_turn_solves_as_the_matrix_of_the_turned_state() {
        let system = free_system();
        let n = system.ndof;
        // a bent, stretched state with reactions, then the whole model turned by φ about the origin
        let mut q0 = system.q0.clone();
        for (i, x) in q0.iter_mut().enumerate().take(n - 3) {
            *x += 0.02 * (0.7 * i as f64).sin();
        }
        let lambda0: Vec<f64> = (0..system.ncon).map(|i| 50.0 * (1.3 * i as f64 + 0.2).cos()).collect();
        let phi = 0.4f64;
        let (c, s) = (phi.cos(), phi.sin());
        let turn = |x: &mut [f64], i: usize| {
            let (a, b) = (x[i], x[i + 1]);
            x[i] = c * a - s * b;
            x[i + 1] = s * a + c * b;
        };
        let mut q1 = q0.clone();
        for i in (0..n - 3).step_by(2) {
            turn(&mut q1, i);
        }
        turn(&mut q1, n - 3);
        q1[n - 1] += phi;
        let mut lambda1 = lambda0.clone();
        turn(&mut lambda1, 0); // the weld's position rows come first
        let r = DVector::from_fn(n + system.ncon, |i, _| (0.37 * i as f64).sin());
        let fresh = matrix(&system, &q1, &lambda1).lu().solve(&r).unwrap();
        let kept = matrix(&system, &q0, &lambda0);
        let turned = turned_solve(&system, &kept, &q0, &q1, &r);
        let error = (&turned - &fresh).amax() / fresh.amax();
        assert!(error < 1e-9, "error {error}");
        // without the turn the kept matrix is off by far more
        let plain = kept.lu().solve(&r).unwrap();
        assert!((plain - &fresh).amax() / fresh.amax() > 1e-3);
    }

    /// The seed cantilever with a second beam pinned to its tip, from (1, 0) to (2, 0).
    fn pinned_chain() -> System {
        let mut spec = cantilever(4, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0);
        let mut lower = spec.beams[0].clone();
        lower.name = "lower".into();
        lower.points = vec![PathPoint::Point([1.0, 0.0].into()), PathPoint::Point([2.0, 0.0].into())];
        spec.beams.push(lower);
        spec.joints.push(JointSpec::Revolute {
            name: "elbow".into(),
            a: MarkerSpec::Beam {
                beam: "beam".into(),
                arc_length: 1.0,
            },
            b: MarkerSpec::Beam {
                beam: "lower".into(),
                arc_length: 0.0,
            },
            angle: None,
        });
        System::new(&spec).unwrap()
    }

    #[test]
    fn a_kept_matrix_turned_with_parts_turned_apart_keeps_the_joints_between_them_and_the_clamp_exact() {
        let system = pinned_chain();
        let n = system.ndof;
        let half = n / 2; // the lower beam's coordinates
        let mut q0 = system.q0.clone();
        for (i, x) in q0.iter_mut().enumerate() {
            *x += 0.01 * (0.9 * i as f64).sin();
        }
        // the upper beam bent further beyond its clamped node, the lower turned about the elbow by 0.3
        let mut q1 = q0.clone();
        for x in &mut q1[4..half] {
            *x += 0.01;
        }
        let (c, s) = (0.3f64.cos(), 0.3f64.sin());
        let pivot = [q0[half], q0[half + 1]];
        for node in (half..n).step_by(4) {
            for (k, origin) in [(node, pivot), (node + 2, [0.0, 0.0])] {
                let (a, b) = (q0[k] - origin[0], q0[k + 1] - origin[1]);
                q1[k] = origin[0] + c * a - s * b;
                q1[k + 1] = origin[1] + s * a + c * b;
            }
        }
        let lambda: Vec<f64> = (0..system.ncon).map(|i| 30.0 * (0.7 * i as f64 + 0.1).cos()).collect();
        let r = DVector::from_fn(n + system.ncon, |i, _| (0.37 * i as f64).sin());
        let x = turned_solve(&system, &matrix(&system, &q0, &lambda), &q0, &q1, &r);
        // the rows of the clamp (its node unmoved) and of the pin (constant) are those of the present
        // matrix: its correction meets them exactly
        let present = matrix(&system, &q1, &lambda) * x;
        let rows = (n..n + system.ncon)
            .map(|i| (present[i] - r[i]).abs())
            .fold(0.0, f64::max);
        assert!(rows < 1e-12 * r.amax(), "constraint rows off by {rows}");
    }
}
