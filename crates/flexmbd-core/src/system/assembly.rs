//! Assembly of the equations of motion M q̈ + f(q, q̇) − s Q_e(q, t) + Φ_qᵀ λ = 0, Φ(q, t) = 0:
//! the sparsity pattern of the iteration matrix with the maps from element, constraint, load
//! and spring blocks to its value array, the constant mass matrix, the residual, the iteration
//! matrix [c_M M + c_C C + c_K K, Φ_qᵀ; Φ_q, 0] and the constraint rows' values, Jacobian
//! products, time derivatives and reactions.

use super::constraint::{Constraint, ConstraintJacobian, ConstraintKind, MAX_ROWS};
use super::{BeamElements, System};
use crate::element::ancf_beam_2d::ElementForces;
use crate::element::ancf_cable_3d::AncfCable3d;
use crate::element::lanes::LaneKernel;
use crate::element::BeamElement;
use crate::linalg::{BandLayout, SparsityPattern};
use crate::math::Mat8;
use nalgebra::{Matrix4, SMatrix, SVector};

/// The element's N values out of a system vector x.
#[inline]
fn gather<const N: usize>(x: &[f64], dofs: &[usize; N]) -> SVector<f64, N> {
    let mut e = SVector::zeros();
    for i in 0..N {
        e[i] = x[dofs[i]];
    }
    e
}

/// y[dofs] += f.
#[inline]
fn scatter<const N: usize>(f: &SVector<f64, N>, dofs: &[usize; N], y: &mut [f64]) {
    for i in 0..N {
        y[dofs[i]] += f[i];
    }
}

/// An element's mass matrix M₄ ⊗ I_D over its N = 4D coordinates (D = 2 in the plane, 3 in
/// space): the directions do not couple and share one 4×4 block over (r_A, r′_A, r_B, r′_B), as in
/// the consistent mass and in a lumped mass's m SᵀS. Its product takes 1/D of the dense one's
/// operations, each entry summed over the block's columns in the dense product's order (the
/// skipped terms are zeros).
#[derive(Clone, Copy, Debug)]
pub(super) struct ElementMass(Matrix4<f64>);

impl ElementMass {
    /// The block of `m`, a matrix of this form.
    fn new<const N: usize>(m: &SMatrix<f64, N, N>) -> Self {
        let d = N / 4;
        let block = Matrix4::from_fn(|i, j| m[(d * i, d * j)]);
        debug_assert!((0..N * N).all(|k| {
            let (r, c) = (k / N, k % N);
            m[(r, c)] == if r % d == c % d { block[(r / d, c / d)] } else { 0.0 }
        }));
        ElementMass(block)
    }

    /// M x.
    #[inline]
    pub(super) fn mul<const N: usize>(&self, x: &SVector<f64, N>) -> SVector<f64, N> {
        let d = N / 4;
        let mut y = SVector::zeros();
        for r in 0..N {
            let (i, k) = (r / d, r % d);
            let mut sum = self.0[(i, 0)] * x[k];
            for j in 1..4 {
                sum += self.0[(i, j)] * x[d * j + k];
            }
            y[r] = sum;
        }
        y
    }
}

/// Coefficients of the iteration matrix c_M M + c_C ∂f/∂q̇ + c_K ∂(f − Q_e + Φ_qᵀλ)/∂q.
#[derive(Clone, Copy, Debug)]
pub struct MatrixCoefficients {
    /// Coefficient c_M of the mass matrix.
    pub mass: f64,
    /// Coefficient c_C of the damping matrix ∂f/∂q̇.
    pub damping: f64,
    /// Coefficient c_K of the tangent stiffness.
    pub stiffness: f64,
}

/// Value indices of the dense block dofs × dofs, row-major.
fn block_map(pattern: &SparsityPattern, dofs: &[usize]) -> Vec<usize> {
    let mut map = Vec::with_capacity(dofs.len() * dofs.len());
    for &r in dofs {
        for &c in dofs {
            map.push(pattern.index(r, c));
        }
    }
    map
}

/// The (row, column) pairs of the dense block dofs × dofs.
fn block_entries(dofs: &[usize]) -> impl Iterator<Item = (usize, usize)> + '_ {
    dofs.iter().flat_map(move |&r| dofs.iter().map(move |&c| (r, c)))
}

/// Value indices of a constraint's blocks whose coordinates do not change: Φ_q (rows), Φ_qᵀ
/// (columns), row-major over (row, local coordinate), and the Hessian's entries that can be
/// nonzero, as (local row-major index, value index).
#[derive(Clone, Debug)]
pub(super) struct ConstraintMaps {
    rows: Vec<usize>,
    cols: Vec<usize>,
    hessian: Vec<(usize, usize)>,
}

impl ConstraintMaps {
    fn new(pattern: &SparsityPattern, ndof: usize, c: &Constraint) -> Self {
        let pairs = || (0..c.kind.rows()).flat_map(|i| c.dofs.iter().map(move |&d| (ndof + c.row + i, d)));
        let n = c.dofs.len();
        ConstraintMaps {
            rows: pairs().map(|(r, d)| pattern.index(r, d)).collect(),
            cols: pairs().map(|(r, d)| pattern.index(d, r)).collect(),
            hessian: hessian_pairs(c)
                .into_iter()
                .map(|(r, k)| (r * n + k, pattern.index(c.dofs[r], c.dofs[k])))
                .collect(),
        }
    }
}

/// The local pairs of a constraint's Hessian in the pattern: those that can be nonzero, or its
/// whole block.
fn hessian_pairs(c: &Constraint) -> Vec<(usize, usize)> {
    let n = c.dofs.len();
    c.kind
        .hessian_entries()
        .unwrap_or_else(|| (0..n).flat_map(|r| (0..n).map(move |k| (r, k))).collect())
}

impl System {
    /// The system from its validated parts: the sparsity pattern of the iteration matrix, the
    /// value indices of every block, the mass matrix values and the gravity force.
    pub(super) fn assemble(p: super::build::SystemParts) -> Self {
        let ndof = p.q0.len();
        let ncon: usize = p.constraints.iter().map(|c| c.kind.rows()).sum();
        let mut entries: Vec<(usize, usize)> = Vec::new();
        for beam in &p.beams {
            for dofs in &beam.element_dofs {
                entries.extend(block_entries(dofs));
            }
        }
        for beam in &p.spatial_beams {
            for dofs in &beam.element_dofs {
                entries.extend(block_entries(dofs));
            }
        }
        for body in &p.rigid_bodies {
            let dofs: Vec<usize> = (body.first_dof..body.first_dof + 3).collect();
            entries.extend(block_entries(&dofs));
        }
        for body in &p.spatial_bodies {
            let dofs: Vec<usize> = (body.first_dof..body.first_dof + 7).collect();
            entries.extend(block_entries(&dofs));
        }
        for c in &p.constraints {
            for i in 0..c.kind.rows() {
                for &d in &c.dofs {
                    entries.push((ndof + c.row + i, d));
                    entries.push((d, ndof + c.row + i));
                }
            }
            match &c.kind {
                // the marker and s with each element in turn
                ConstraintKind::Sliding(j) => {
                    for element in &j.element_dofs {
                        let mut dofs = j.held.dofs().to_vec();
                        dofs.push(j.coordinate);
                        dofs.extend_from_slice(element);
                        entries.extend(block_entries(&dofs));
                    }
                }
                _ => entries.extend(hessian_pairs(c).into_iter().map(|(r, k)| (c.dofs[r], c.dofs[k]))),
            }
        }
        for l in &p.loads {
            entries.extend(block_entries(&l.dofs));
        }
        for s in &p.springs {
            entries.extend(block_entries(&s.dofs));
        }
        entries.extend(System::contact_pattern_entries(&p.contacts, &p.beams));
        // the pressing point with each element of its beam in turn
        for c in &p.point_contacts {
            for element in &c.element_dofs {
                let mut dofs = c.marker.dofs().to_vec();
                dofs.extend_from_slice(element);
                entries.extend(block_entries(&dofs));
            }
        }
        let pattern = SparsityPattern::new(ndof + ncon, entries);
        let band_layout = BandLayout::new(&pattern);

        let element_map: Vec<Vec<[usize; 64]>> = p
            .beams
            .iter()
            .map(|b| {
                b.element_dofs
                    .iter()
                    .map(|d| block_map(&pattern, d).try_into().expect("8×8 block"))
                    .collect()
            })
            .collect();
        let element_mass: Vec<Vec<Mat8>> = p
            .beams
            .iter()
            .map(|b| {
                let mut masses: Vec<Mat8> = b.elements.iter().map(|e| e.mass_matrix()).collect();
                for p in &b.point_masses {
                    masses[p.element] += p.mass_matrix();
                }
                masses
            })
            .collect();
        let mut mass_values = vec![0.0; pattern.nnz()];
        for (bi, beam) in p.beams.iter().enumerate() {
            for ei in 0..beam.elements.len() {
                for (k, &idx) in element_map[bi][ei].iter().enumerate() {
                    mass_values[idx] += element_mass[bi][ei][(k / 8, k % 8)];
                }
            }
        }
        let element_mass = element_mass
            .iter()
            .map(|masses| masses.iter().map(ElementMass::new).collect())
            .collect();
        let spatial_element_map: Vec<Vec<[usize; 144]>> = p
            .spatial_beams
            .iter()
            .map(|b| {
                b.element_dofs
                    .iter()
                    .map(|d| block_map(&pattern, d).try_into().expect("12×12 block"))
                    .collect()
            })
            .collect();
        let mut spatial_element_mass = Vec::with_capacity(p.spatial_beams.len());
        for (beam, maps) in p.spatial_beams.iter().zip(&spatial_element_map) {
            let masses: Vec<_> = beam.elements.iter().map(AncfCable3d::mass_matrix).collect();
            for (m, map) in masses.iter().zip(maps) {
                for (k, &idx) in map.iter().enumerate() {
                    mass_values[idx] += m[(k / 12, k % 12)];
                }
            }
            spatial_element_mass.push(masses.iter().map(ElementMass::new).collect());
        }
        for body in &p.rigid_bodies {
            let d = body.first_dof;
            mass_values[pattern.index(d, d)] += body.mass;
            mass_values[pattern.index(d + 1, d + 1)] += body.mass;
            mass_values[pattern.index(d + 2, d + 2)] += body.inertia;
        }
        for body in &p.spatial_bodies {
            for k in 0..3 {
                let d = body.first_dof + k;
                mass_values[pattern.index(d, d)] += body.mass;
            }
        }
        let constraint_maps = p
            .constraints
            .iter()
            .map(|c| (!c.kind.moves()).then(|| ConstraintMaps::new(&pattern, ndof, c)))
            .collect();
        let load_map = p.loads.iter().map(|l| block_map(&pattern, &l.dofs)).collect();
        let spring_map = p.springs.iter().map(|s| block_map(&pattern, &s.dofs)).collect();

        let mut gravity_force = vec![0.0; ndof];
        for beam in &p.beams {
            for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
                let q = el.distributed_load(p.gravity.xy() * el.properties.mass_per_length);
                for i in 0..8 {
                    gravity_force[dofs[i]] += q[i];
                }
            }
        }
        for beam in &p.beams {
            for m in &beam.point_masses {
                let q = m.generalized(p.gravity.xy() * m.mass);
                for (&d, f) in beam.element_dofs[m.element].iter().zip(q.iter()) {
                    gravity_force[d] += f;
                }
            }
        }
        for beam in &p.spatial_beams {
            for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
                let q = AncfCable3d::uniform_load(el.length, p.gravity * el.properties.mass_per_length);
                scatter(&q, dofs, &mut gravity_force);
            }
        }
        for body in &p.rigid_bodies {
            gravity_force[body.first_dof] += body.mass * p.gravity.x;
            gravity_force[body.first_dof + 1] += body.mass * p.gravity.y;
        }
        for body in &p.spatial_bodies {
            for k in 0..3 {
                gravity_force[body.first_dof + k] += body.mass * p.gravity[k];
            }
        }
        System {
            ndof,
            ncon,
            dimension: p.dimension,
            beams: p.beams,
            spatial_beams: p.spatial_beams,
            rigid_bodies: p.rigid_bodies,
            spatial_bodies: p.spatial_bodies,
            constraints: p.constraints,
            loads: p.loads,
            springs: p.springs,
            contacts: p.contacts,
            spatial_contacts: p.spatial_contacts,
            point_contacts: p.point_contacts,
            sensors: p.sensors,
            gravity: p.gravity,
            q0: p.q0,
            v0: p.v0,
            catenaries: Vec::new(),
            gravity_force,
            element_mass,
            pattern,
            band_layout,
            mass_values,
            element_map,
            spatial_element_mass,
            spatial_element_map,
            constraint_maps,
            load_map,
            spring_map,
        }
    }

    /// y += M x for the constant mass matrix: every part but the rotation of spatial bodies,
    /// whose M(p) depends on the orientation (see [`Self::add_body_inertia_forces`]).
    pub fn mass_mul_add(&self, x: &[f64], y: &mut [f64]) {
        for (beam, mass) in self.beams.iter().zip(&self.element_mass) {
            for (dofs, m) in beam.element_dofs.iter().zip(mass) {
                scatter(&m.mul(&gather(x, dofs)), dofs, y);
            }
        }
        for (beam, mass) in self.spatial_beams.iter().zip(&self.spatial_element_mass) {
            for (dofs, m) in beam.element_dofs.iter().zip(mass) {
                scatter(&m.mul(&gather(x, dofs)), dofs, y);
            }
        }
        self.rigid_mass_mul_add(x, y);
    }

    /// y += M x for the rigid bodies' coordinates (a spatial body's translation).
    fn rigid_mass_mul_add(&self, x: &[f64], y: &mut [f64]) {
        for body in &self.rigid_bodies {
            let d = body.first_dof;
            y[d] += body.mass * x[d];
            y[d + 1] += body.mass * x[d + 1];
            y[d + 2] += body.inertia * x[d + 2];
        }
        for body in &self.spatial_bodies {
            for d in body.first_dof..body.first_dof + 3 {
                y[d] += body.mass * x[d];
            }
        }
    }

    /// Adds the inertia force of the spatial bodies' rotation, M(p)p̈ + 8Ḡ(ṗ)ᵀJḠ(p)ṗ (p̈ = 0
    /// without `acc`: the velocity term alone, as the consistent initial accelerations need), to
    /// `rq` ([`super::spatial_body::SpatialInertia::inertia_force`]).
    fn add_body_inertia_forces(&self, q: &[f64], v: &[f64], acc: Option<&[f64]>, rq: &mut [f64]) {
        for body in &self.spatial_bodies {
            let (p, dp) = (body.parameters(q), body.parameters(v));
            let ddp = acc.map_or_else(nalgebra::Vector4::zeros, |a| body.parameters(a));
            let f = body.inertia.inertia_force(&p, &dp, &ddp);
            for (k, fk) in f.iter().enumerate() {
                rq[body.first_dof + 3 + k] += fk;
            }
        }
    }

    /// Adds c_M M(p) + c_C ∂f/∂ṗ + c_K ∂f/∂p of the spatial bodies' rotational inertia force f to
    /// the iteration matrix, f's dependence on p through p̈ left out (the matrix does not know q̈;
    /// beside c_M M(p) it is a term of order h²|p̈|, so Newton converges as fast).
    fn add_body_inertia_tangents(&self, q: &[f64], v: &[f64], c: MatrixCoefficients, values: &mut [f64]) {
        for body in &self.spatial_bodies {
            let (p, dp) = (body.parameters(q), body.parameters(v));
            let m = body.inertia.mass_matrix(&p);
            let (by_p, by_dp) = body.inertia.inertia_tangent(&p, &dp, &nalgebra::Vector4::zeros());
            let d = body.first_dof + 3;
            for r in 0..4 {
                for k in 0..4 {
                    values[self.pattern.index(d + r, d + k)] +=
                        c.mass * m[(r, k)] + c.damping * by_dp[(r, k)] + c.stiffness * by_p[(r, k)];
                }
            }
        }
    }

    /// Adds s·Q_e(q, t) (gravity and loads) to `out`.
    pub fn add_external_forces(&self, q: &[f64], t: f64, s: f64, out: &mut [f64]) {
        for (o, g) in out.iter_mut().zip(&self.gravity_force) {
            *o += s * g;
        }
        for load in &self.loads {
            load.kind.add_force(q, t, s, out);
        }
    }

    /// Residual r = [M q̈ + f(q, q̇) − s Q_e + Φ_qᵀ λ ; Φ(q, t)], `acc` = None for statics; returns
    /// the contacts touching at q ([`System::touching_contacts`]).
    #[allow(clippy::too_many_arguments)]
    pub fn residual(
        &self,
        q: &[f64],
        v: &[f64],
        acc: Option<&[f64]>,
        lambda: &[f64],
        t: f64,
        load_factor: f64,
        r: &mut [f64],
    ) -> Option<u64> {
        r.fill(0.0);
        let (rq, rc) = r.split_at_mut(self.ndof);
        // beams and rigid bodies have coordinates of their own, so adding beam by beam, inertia
        // before elastic force, sums every coordinate in the order of M q̈ first, then f
        for (beam, mass) in self.beams.iter().zip(&self.element_mass) {
            beam_forces(&beam.elements, &beam.element_dofs, mass, q, v, acc, rq);
        }
        for (beam, mass) in self.spatial_beams.iter().zip(&self.spatial_element_mass) {
            beam_forces(&beam.elements, &beam.element_dofs, mass, q, v, acc, rq);
        }
        if let Some(a) = acc {
            self.rigid_mass_mul_add(a, rq);
        }
        self.add_body_inertia_forces(q, v, acc, rq);
        for s in &self.springs {
            let sf = s.force(q, v);
            for (i, &d) in s.dofs.iter().enumerate() {
                rq[d] += sf.force[i];
            }
        }
        for (o, g) in rq.iter_mut().zip(&self.gravity_force) {
            *o -= load_factor * g;
        }
        for load in &self.loads {
            load.kind.add_force(q, t, -load_factor, rq);
        }
        let touching = self.add_contact_forces(q, v, -1.0, rq);
        self.add_point_contact_forces(q, v, t, rq);
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let m = c.kind.rows();
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            rc[c.row..c.row + m].copy_from_slice(&phi[..m]);
            for (j, &d) in c.local_dofs(q).iter().enumerate() {
                for i in 0..m {
                    rq[d] += jac[(i, j)] * lambda[c.row + i];
                }
            }
            if let ConstraintKind::Sliding(joint) = &c.kind {
                if let Some(f) = joint.friction_force(q, v, &lambda[c.row..c.row + m]) {
                    rq[joint.coordinate] += f.value;
                }
            }
        }
        touching
    }

    /// Writes the iteration matrix into `values` (pattern order) and `coupling` (its entries outside
    /// the pattern, see [`Self::add_contact_tangents`]):
    /// [c_M M + c_C C + c_K K, Φ_qᵀ; Φ_q, 0] with C = ∂f/∂q̇ and K = ∂(f − s Q_e + Φ_qᵀλ)/∂q.
    #[allow(clippy::too_many_arguments)]
    pub fn iteration_matrix(
        &self,
        q: &[f64],
        v: &[f64],
        lambda: &[f64],
        t: f64,
        load_factor: f64,
        c: MatrixCoefficients,
        values: &mut [f64],
        coupling: &mut Vec<(usize, usize, f64)>,
    ) {
        self.iteration_matrix_without_contacts(q, v, lambda, t, load_factor, c, values);
        self.add_contact_tangents(q, v, c.stiffness, c.damping, values, coupling);
    }

    /// [`Self::iteration_matrix`] without the contacts' tangents (see
    /// [`Self::add_contact_tangents`]).
    #[allow(clippy::too_many_arguments)]
    pub fn iteration_matrix_without_contacts(
        &self,
        q: &[f64],
        v: &[f64],
        lambda: &[f64],
        t: f64,
        load_factor: f64,
        c: MatrixCoefficients,
        values: &mut [f64],
    ) {
        if c.mass != 0.0 {
            for (o, m) in values.iter_mut().zip(&self.mass_values) {
                *o = c.mass * m;
            }
        } else {
            values.fill(0.0);
        }
        self.add_body_inertia_tangents(q, v, c, values);
        let tangent = c.stiffness != 0.0 || c.damping != 0.0;
        if tangent {
            for (beam, maps) in self.beams.iter().zip(&self.element_map) {
                beam_tangents(&beam.elements, &beam.element_dofs, maps, q, v, c, values);
            }
            for (beam, maps) in self.spatial_beams.iter().zip(&self.spatial_element_map) {
                beam_tangents(&beam.elements, &beam.element_dofs, maps, q, v, c, values);
            }
            for (s, map) in self.springs.iter().zip(&self.spring_map) {
                let sf = s.tangents(q, v);
                let n = s.dofs.len();
                for (k, &idx) in map.iter().enumerate() {
                    let (r, col) = (k / n, k % n);
                    values[idx] += c.stiffness * sf.stiffness[(r, col)] + c.damping * sf.damping[(r, col)];
                }
            }
            if c.stiffness != 0.0 {
                for (l, map) in self.loads.iter().zip(&self.load_map) {
                    if !l.kind.depends_on_state() {
                        continue;
                    }
                    let k = l.kind.stiffness(q, t, load_factor);
                    let n = l.dofs.len();
                    for (kk, &idx) in map.iter().enumerate() {
                        values[idx] -= c.stiffness * k[(kk / n, kk % n)];
                    }
                }
            }
            self.add_point_contact_tangents(q, v, t, c, values);
        }
        let mut phi = [0.0; MAX_ROWS];
        let mut jac = ConstraintJacobian::zeros();
        for (con, maps) in self.constraints.iter().zip(&self.constraint_maps) {
            let m = con.kind.rows();
            let dofs = con.local_dofs(q);
            let n = dofs.len();
            let l = &lambda[con.row..con.row + m];
            con.kind.evaluate(q, t, &mut phi, &mut jac);
            let hessian = (c.stiffness != 0.0).then(|| con.kind.hessian(q, t, l));
            let row = |i: usize| self.ndof + con.row + i;
            if let Some(maps) = maps {
                for i in 0..m {
                    for j in 0..n {
                        values[maps.rows[i * n + j]] += jac[(i, j)];
                        values[maps.cols[i * n + j]] += jac[(i, j)];
                    }
                }
                if let Some(h) = hessian {
                    for &(k, idx) in &maps.hessian {
                        values[idx] += c.stiffness * h[(k / n, k % n)];
                    }
                }
                continue;
            }
            let at = |r: usize, col: usize| self.pattern.index(r, col);
            for i in 0..m {
                for (j, &d) in dofs.iter().enumerate() {
                    values[at(row(i), d)] += jac[(i, j)];
                    values[at(d, row(i))] += jac[(i, j)];
                }
            }
            if let Some(h) = hessian {
                for (r, &dr) in dofs.iter().enumerate() {
                    for (k, &dk) in dofs.iter().enumerate() {
                        values[at(dr, dk)] += c.stiffness * h[(r, k)];
                    }
                }
            }
            if let ConstraintKind::Sliding(joint) = &con.kind {
                if let Some(f) = joint.friction_force(q, v, l) {
                    let s = joint.coordinate;
                    for (k, &dk) in dofs.iter().enumerate() {
                        values[at(s, dk)] += c.stiffness * f.coordinates[k];
                    }
                    values[at(s, s)] += c.damping * f.velocity;
                    for i in 0..joint.dimension() {
                        values[at(s, row(i))] += f.multipliers[i];
                    }
                }
            }
        }
    }
}

/// Adds M_e q̈_e (if `acc`) and then the elastic force f_e of every element of a beam to `rq`,
/// by the batched kernel where the beam has its data, else element by element, in one thread.
fn beam_forces<E: BeamElement<N> + LaneKernel<N>, const N: usize>(
    elements: &BeamElements<E, N>,
    dofs: &[[usize; N]],
    mass: &[ElementMass],
    q: &[f64],
    v: &[f64],
    acc: Option<&[f64]>,
    rq: &mut [f64],
) {
    if let Some(a) = acc {
        for (dofs, m) in dofs.iter().zip(mass) {
            scatter(&m.mul(&gather(a, dofs)), dofs, rq);
        }
    }
    match elements.lanes() {
        Some(lanes) => lanes.add_forces(dofs, q, v, rq),
        None => element_forces(elements, dofs, q, v, rq),
    }
}

/// Adds the elastic force f_e of every element to `rq`, element by element.
fn element_forces<E: BeamElement<N>, const N: usize>(
    elements: &[E],
    dofs: &[[usize; N]],
    q: &[f64],
    v: &[f64],
    rq: &mut [f64],
) {
    let mut ef = ElementForces::<N>::default();
    for (el, dofs) in elements.iter().zip(dofs) {
        el.evaluate(&gather(q, dofs), &gather(v, dofs), false, &mut ef);
        scatter(&ef.force, dofs, rq);
    }
}

/// Adds c_K K_e + c_D C_e of every element of a beam to the iteration matrix `values` at the
/// value indices `maps`, by the batched kernel where the beam has its data, else element by
/// element, in one thread.
fn beam_tangents<E: BeamElement<N> + LaneKernel<N>, const N: usize, const NN: usize>(
    elements: &BeamElements<E, N>,
    dofs: &[[usize; N]],
    maps: &[[usize; NN]],
    q: &[f64],
    v: &[f64],
    c: MatrixCoefficients,
    values: &mut [f64],
) {
    match elements.lanes() {
        Some(lanes) => lanes.add_tangents(dofs, maps, q, c.stiffness, c.damping, values),
        None => element_tangents(elements, dofs, maps, q, v, c, values),
    }
}

/// Adds c_K K_e (+ c_D C_e for a damped element) of every element to the iteration matrix
/// `values` at the value indices `maps` (its N × N block, row-major), element by element.
fn element_tangents<E: BeamElement<N>, const N: usize, const NN: usize>(
    elements: &[E],
    dofs: &[[usize; N]],
    maps: &[[usize; NN]],
    q: &[f64],
    v: &[f64],
    c: MatrixCoefficients,
    values: &mut [f64],
) {
    let mut ef = ElementForces::<N>::default();
    for ((el, dofs), map) in elements.iter().zip(dofs).zip(maps) {
        el.evaluate(&gather(q, dofs), &gather(v, dofs), true, &mut ef);
        let damped = el.damped();
        for (k, &idx) in map.iter().enumerate() {
            let (r, col) = (k / N, k % N);
            values[idx] += c.stiffness * ef.stiffness[(r, col)];
            if damped {
                values[idx] += c.damping * ef.damping[(r, col)];
            }
        }
    }
}

impl System {
    /// Adds the point contacts' generalized forces (their internal forces, see
    /// [`super::point_contact`]) at (q, q̇, t) to the residual `rq`.
    fn add_point_contact_forces(&self, q: &[f64], v: &[f64], t: f64, rq: &mut [f64]) {
        for c in &self.point_contacts {
            if let Some(touch) = c.touch(q, v, t).filter(|touch| touch.force > 0.0) {
                for (d, f) in c.dofs(&touch).into_iter().zip(c.forces(q, &touch)) {
                    rq[d] += f;
                }
            }
        }
    }

    /// Adds c_K ∂f/∂q + c_C ∂f/∂q̇ of the point contacts to the iteration matrix `values`. (Kept
    /// with the rest of the matrix in modified Newton: beside a head's M/(βh²) its contact
    /// stiffness is small, so a matrix formed before the contact closed or moved on converges.)
    fn add_point_contact_tangents(&self, q: &[f64], v: &[f64], t: f64, c: MatrixCoefficients, values: &mut [f64]) {
        for pc in &self.point_contacts {
            let Some(touch) = pc.touch(q, v, t).filter(|touch| touch.force > 0.0) else {
                continue;
            };
            let dofs = pc.dofs(&touch);
            let n = dofs.len();
            let (stiffness, damping) = pc.tangents(q, &touch);
            for (r, &dr) in dofs.iter().enumerate() {
                for (k, &dk) in dofs.iter().enumerate() {
                    values[self.pattern.index(dr, dk)] +=
                        c.stiffness * stiffness[r * n + k] + c.damping * damping[r * n + k];
                }
            }
        }
    }
}
