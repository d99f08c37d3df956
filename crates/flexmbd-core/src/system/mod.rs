//! The assembled system: coordinates, elements, constraint rows and forces built from a
//! [`ModelSpec`], with the residual and the iteration matrix that the solvers use.
//!
//! Equations of motion (index-3 DAE): M q̈ + f(q, q̇) − Q_e(q, t) + Φ_qᵀ λ = 0, Φ(q, t) = 0,
//! where f collects the elastic, damping and spring forces.

mod beam;
pub mod constraint;
pub mod force;
pub mod marker;
pub mod stress;
mod validate;

use crate::element::ancf_beam_2d::{ElementForces, StressCurvature};
use crate::math::{Mat8, Vec2, Vec8};
use crate::model::ModelSpec;
use crate::solver::linear::SparsityPattern;
pub use beam::Beam;
use constraint::{Constraint, ConstraintJacobian};
use force::{Load, Spring};
use marker::Marker;

/// A rigid body of the assembled system with coordinates [x, y, θ] at `first_dof`.
#[derive(Clone, Debug)]
pub struct RigidBody {
    /// Name of the body.
    pub name: String,
    /// Index of its x coordinate; y and θ follow.
    pub first_dof: usize,
    /// Mass m [kg].
    pub mass: f64,
    /// Moment of inertia about the centre of mass J [kg·m²].
    pub inertia: f64,
}

/// What a sensor of the assembled system evaluates.
#[derive(Clone, Debug)]
pub enum SensorKind {
    /// Position of a marker point [m].
    Position(Marker),
    /// Velocity of a marker point [m/s].
    Velocity(Marker),
    /// Acceleration of a marker point [m/s²].
    Acceleration(Marker),
    /// Section state of a beam: ε − ε₀, κ − κ₀, axial force and bending moment.
    BeamStrain {
        /// Index of the beam in [`System::beams`].
        beam: usize,
        /// Element of the beam.
        element: usize,
        /// Local coordinate ξ ∈ [0, 1] in the element.
        xi: f64,
    },
    /// Reaction (F_x, F_y, M_z) of a joint on its first marker's body.
    Reaction {
        /// Index of the joint in [`System::constraints`].
        constraint: usize,
    },
    /// Fibre stress σ = E(ε − ε₀ − y(κ − κ₀)) [Pa] of a beam.
    BeamStress {
        /// Index of the beam in [`System::beams`].
        beam: usize,
        /// Element and local coordinate ξ ∈ [0, 1] of the point.
        point: (usize, f64),
        /// Fibre distance y from the centre line along the left normal [m].
        fibre: f64,
        /// Curvature used in the stress recovery.
        curvature: StressCurvature,
    },
}

/// A sensor of the assembled system and the columns it writes.
#[derive(Clone, Debug)]
pub struct Sensor {
    /// Name of the sensor.
    pub name: String,
    /// Column names: `<name>_<suffix>`, or the sensor name alone for a one-column quantity.
    pub columns: Vec<String>,
    /// SI unit of each column.
    pub units: Vec<&'static str>,
    /// The quantity's type (see [`crate::model::SensorQuantity::kind`]).
    pub quantity: &'static str,
    /// What it evaluates.
    pub kind: SensorKind,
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

/// Energies at one instant [J]; work and dissipation accumulated since t = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    /// Kinetic energy T = ½ q̇ᵀ M q̇.
    pub kinetic: f64,
    /// Strain energy U of the beams.
    pub strain: f64,
    /// Gravitational potential energy V_g (zero at q = 0).
    pub gravity: f64,
    /// Potential energy V_s of the springs.
    pub spring: f64,
    /// Work W_ext done by loads and drivers since t = 0.
    pub external_work: f64,
    /// Energy D dissipated by damping since t = 0.
    pub dissipated: f64,
}

impl Energies {
    /// T + U + V_g + V_s − W_ext + D: constant for an exact solution.
    pub fn balance(&self) -> f64 {
        self.kinetic + self.strain + self.gravity + self.spring - self.external_work + self.dissipated
    }
}

/// The assembled planar multibody system.
#[derive(Clone, Debug)]
pub struct System {
    /// Number of generalized coordinates.
    pub ndof: usize,
    /// Number of constraint rows (and Lagrange multipliers).
    pub ncon: usize,
    /// Beams.
    pub beams: Vec<Beam>,
    /// Rigid bodies.
    pub rigid_bodies: Vec<RigidBody>,
    /// Joints and drivers, each with its constraint rows.
    pub constraints: Vec<Constraint>,
    /// External loads.
    pub loads: Vec<Load>,
    /// Spring–dampers.
    pub springs: Vec<Spring>,
    /// Sensors, in the order of their columns.
    pub sensors: Vec<Sensor>,
    /// Gravitational acceleration g [m/s²].
    pub gravity: Vec2,
    /// Initial coordinates q₀.
    pub q0: Vec<f64>,
    /// Initial velocities q̇₀.
    pub v0: Vec<f64>,
    gravity_force: Vec<f64>,
    element_mass: Vec<Vec<Mat8>>,
    /// Sparsity pattern of the iteration matrix (ndof + ncon rows).
    pub pattern: SparsityPattern,
    mass_values: Vec<f64>,
    element_map: Vec<Vec<[usize; 64]>>,
    constraint_rows_map: Vec<Vec<usize>>,
    constraint_cols_map: Vec<Vec<usize>>,
    constraint_hessian_map: Vec<Vec<usize>>,
    load_map: Vec<Vec<usize>>,
    spring_map: Vec<Vec<usize>>,
}

fn block_map(pattern: &SparsityPattern, dofs: &[usize]) -> Vec<usize> {
    let mut map = Vec::with_capacity(dofs.len() * dofs.len());
    for &r in dofs {
        for &c in dofs {
            map.push(pattern.index(r, c));
        }
    }
    map
}

fn block_entries(dofs: &[usize]) -> impl Iterator<Item = (usize, usize)> + '_ {
    dofs.iter().flat_map(move |&r| dofs.iter().map(move |&c| (r, c)))
}

impl System {
    /// Validates the model and assembles the system; errors name the item and parameter.
    pub fn new(spec: &ModelSpec) -> crate::Result<Self> {
        let parts = validate::build(spec)?;
        Ok(Self::assemble(parts))
    }

    fn assemble(p: validate::Parts) -> Self {
        let ndof = p.q0.len();
        let ncon: usize = p.constraints.iter().map(|c| c.kind.rows()).sum();
        let mut entries: Vec<(usize, usize)> = Vec::new();
        for beam in &p.beams {
            for dofs in &beam.element_dofs {
                entries.extend(block_entries(dofs));
            }
        }
        for body in &p.rigid_bodies {
            let dofs: Vec<usize> = (body.first_dof..body.first_dof + 3).collect();
            entries.extend(block_entries(&dofs));
        }
        for c in &p.constraints {
            for i in 0..c.kind.rows() {
                for &d in &c.dofs {
                    entries.push((ndof + c.row + i, d));
                    entries.push((d, ndof + c.row + i));
                }
            }
            entries.extend(block_entries(&c.dofs));
        }
        for l in &p.loads {
            entries.extend(block_entries(&l.dofs));
        }
        for s in &p.springs {
            entries.extend(block_entries(&s.dofs));
        }
        let pattern = SparsityPattern::new(ndof + ncon, entries);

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
            .map(|b| b.elements.iter().map(|e| e.mass_matrix()).collect())
            .collect();
        let mut mass_values = vec![0.0; pattern.nnz()];
        for (bi, beam) in p.beams.iter().enumerate() {
            for ei in 0..beam.elements.len() {
                for (k, &idx) in element_map[bi][ei].iter().enumerate() {
                    mass_values[idx] += element_mass[bi][ei][(k / 8, k % 8)];
                }
            }
        }
        for body in &p.rigid_bodies {
            let d = body.first_dof;
            mass_values[pattern.index(d, d)] += body.mass;
            mass_values[pattern.index(d + 1, d + 1)] += body.mass;
            mass_values[pattern.index(d + 2, d + 2)] += body.inertia;
        }
        let constraint_rows_map = p
            .constraints
            .iter()
            .map(|c| {
                (0..c.kind.rows())
                    .flat_map(|i| c.dofs.iter().map(move |&d| (ndof + c.row + i, d)))
                    .map(|(r, d)| pattern.index(r, d))
                    .collect()
            })
            .collect();
        let constraint_cols_map = p
            .constraints
            .iter()
            .map(|c| {
                (0..c.kind.rows())
                    .flat_map(|i| c.dofs.iter().map(move |&d| (d, ndof + c.row + i)))
                    .map(|(d, r)| pattern.index(d, r))
                    .collect()
            })
            .collect();
        let constraint_hessian_map = p.constraints.iter().map(|c| block_map(&pattern, &c.dofs)).collect();
        let load_map = p.loads.iter().map(|l| block_map(&pattern, &l.dofs)).collect();
        let spring_map = p.springs.iter().map(|s| block_map(&pattern, &s.dofs)).collect();

        let mut gravity_force = vec![0.0; ndof];
        for beam in &p.beams {
            for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
                let q = el.distributed_load(p.gravity * el.properties.mass_per_length);
                for i in 0..8 {
                    gravity_force[dofs[i]] += q[i];
                }
            }
        }
        for body in &p.rigid_bodies {
            gravity_force[body.first_dof] += body.mass * p.gravity.x;
            gravity_force[body.first_dof + 1] += body.mass * p.gravity.y;
        }
        System {
            ndof,
            ncon,
            beams: p.beams,
            rigid_bodies: p.rigid_bodies,
            constraints: p.constraints,
            loads: p.loads,
            springs: p.springs,
            sensors: p.sensors,
            gravity: p.gravity,
            q0: p.q0,
            v0: p.v0,
            gravity_force,
            element_mass,
            pattern,
            mass_values,
            element_map,
            constraint_rows_map,
            constraint_cols_map,
            constraint_hessian_map,
            load_map,
            spring_map,
        }
    }

    /// Dimension of the Newton system (coordinates + multipliers).
    pub fn dim(&self) -> usize {
        self.ndof + self.ncon
    }

    /// y += M x.
    pub fn mass_mul_add(&self, x: &[f64], y: &mut [f64]) {
        for (bi, beam) in self.beams.iter().enumerate() {
            for (ei, dofs) in beam.element_dofs.iter().enumerate() {
                let xe = Vec8::from_fn(|i, _| x[dofs[i]]);
                let f = self.element_mass[bi][ei] * xe;
                for i in 0..8 {
                    y[dofs[i]] += f[i];
                }
            }
        }
        for body in &self.rigid_bodies {
            let d = body.first_dof;
            y[d] += body.mass * x[d];
            y[d + 1] += body.mass * x[d + 1];
            y[d + 2] += body.inertia * x[d + 2];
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

    /// Residual r = [M q̈ + f(q, q̇) − s Q_e + Φ_qᵀ λ ; Φ(q, t)], `acc` = None for statics.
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
    ) {
        r.fill(0.0);
        let (rq, rc) = r.split_at_mut(self.ndof);
        if let Some(a) = acc {
            self.mass_mul_add(a, rq);
        }
        let mut ef = ElementForces::default();
        for beam in &self.beams {
            for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
                let e = Vec8::from_fn(|i, _| q[dofs[i]]);
                let ed = Vec8::from_fn(|i, _| v[dofs[i]]);
                el.evaluate(&e, &ed, false, &mut ef);
                for i in 0..8 {
                    rq[dofs[i]] += ef.force[i];
                }
            }
        }
        for s in &self.springs {
            let sf = s.evaluate(q, v);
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
        let mut phi = [0.0; 3];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let m = c.kind.rows();
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            rc[c.row..c.row + m].copy_from_slice(&phi[..m]);
            for (j, &d) in c.dofs.iter().enumerate() {
                for i in 0..m {
                    rq[d] += jac[(i, j)] * lambda[c.row + i];
                }
            }
        }
    }

    /// Writes the iteration matrix into `values` (pattern order):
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
    ) {
        if c.mass != 0.0 {
            for (o, m) in values.iter_mut().zip(&self.mass_values) {
                *o = c.mass * m;
            }
        } else {
            values.fill(0.0);
        }
        let tangent = c.stiffness != 0.0 || c.damping != 0.0;
        if tangent {
            let mut ef = ElementForces::default();
            for (bi, beam) in self.beams.iter().enumerate() {
                for (ei, (el, dofs)) in beam.elements.iter().zip(&beam.element_dofs).enumerate() {
                    let e = Vec8::from_fn(|i, _| q[dofs[i]]);
                    let ed = Vec8::from_fn(|i, _| v[dofs[i]]);
                    el.evaluate(&e, &ed, true, &mut ef);
                    let damped = el.properties.damping_beta != 0.0;
                    for (k, &idx) in self.element_map[bi][ei].iter().enumerate() {
                        let (r, col) = (k / 8, k % 8);
                        values[idx] += c.stiffness * ef.stiffness[(r, col)];
                        if damped {
                            values[idx] += c.damping * ef.damping[(r, col)];
                        }
                    }
                }
            }
            for (s, map) in self.springs.iter().zip(&self.spring_map) {
                let sf = s.evaluate(q, v);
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
        }
        let mut phi = [0.0; 3];
        let mut jac = ConstraintJacobian::zeros();
        for (ci, con) in self.constraints.iter().enumerate() {
            let m = con.kind.rows();
            let n = con.dofs.len();
            con.kind.evaluate(q, t, &mut phi, &mut jac);
            for i in 0..m {
                for j in 0..n {
                    values[self.constraint_rows_map[ci][i * n + j]] += jac[(i, j)];
                    values[self.constraint_cols_map[ci][i * n + j]] += jac[(i, j)];
                }
            }
            if c.stiffness != 0.0 {
                let h = con.kind.hessian(q, &lambda[con.row..con.row + m]);
                for (k, &idx) in self.constraint_hessian_map[ci].iter().enumerate() {
                    values[idx] += c.stiffness * h[(k / n, k % n)];
                }
            }
        }
    }

    /// Φ_t and Φ_tt of every constraint row.
    pub fn constraint_time_derivatives(&self, t: f64, phi_t: &mut [f64], phi_tt: &mut [f64]) {
        phi_t.fill(0.0);
        phi_tt.fill(0.0);
        for c in &self.constraints {
            let (d1, d2) = c.kind.time_derivatives(t);
            phi_t[c.row] = d1;
            phi_tt[c.row] = d2;
        }
    }

    /// (Φ_q q̇)_q q̇ for every constraint row (the velocity-squared term of Φ̈).
    pub fn constraint_convective_term(&self, q: &[f64], v: &[f64], out: &mut [f64]) {
        for c in &self.constraints {
            let m = c.kind.rows();
            let vl: Vec<f64> = c.dofs.iter().map(|&d| v[d]).collect();
            for i in 0..m {
                let mut unit = [0.0; 3];
                unit[i] = 1.0;
                let h = c.kind.hessian(q, &unit[..m]);
                let n = vl.len();
                let mut s = 0.0;
                for r in 0..n {
                    for k in 0..n {
                        s += vl[r] * h[(r, k)] * vl[k];
                    }
                }
                out[c.row + i] = s;
            }
        }
    }

    /// Φ_q x for every constraint row.
    pub fn constraint_jacobian_mul(&self, q: &[f64], t: f64, x: &[f64], out: &mut [f64]) {
        let mut phi = [0.0; 3];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            for i in 0..c.kind.rows() {
                out[c.row + i] = c.dofs.iter().enumerate().map(|(j, &d)| jac[(i, j)] * x[d]).sum();
            }
        }
    }

    /// Φ(q, t) for every constraint row.
    pub fn constraint_values(&self, q: &[f64], t: f64, out: &mut [f64]) {
        let mut phi = [0.0; 3];
        let mut jac = ConstraintJacobian::zeros();
        for c in &self.constraints {
            let m = c.kind.rows();
            c.kind.evaluate(q, t, &mut phi, &mut jac);
            out[c.row..c.row + m].copy_from_slice(&phi[..m]);
        }
    }

    /// Kinetic, strain, gravity and spring energy at (q, q̇); work terms are left at zero.
    pub fn energies(&self, q: &[f64], v: &[f64]) -> Energies {
        let mut mv = vec![0.0; self.ndof];
        self.mass_mul_add(v, &mut mv);
        let kinetic = 0.5 * v.iter().zip(&mv).map(|(a, b)| a * b).sum::<f64>();
        let strain = self
            .beams
            .iter()
            .flat_map(|b| b.elements.iter().zip(&b.element_dofs))
            .map(|(el, dofs)| el.strain_energy(&Vec8::from_fn(|i, _| q[dofs[i]])))
            .sum();
        let gravity = -self.gravity_force.iter().zip(q).map(|(g, x)| g * x).sum::<f64>();
        let spring = self.springs.iter().map(|s| s.evaluate(q, v).potential).sum();
        Energies {
            kinetic,
            strain,
            gravity,
            spring,
            external_work: 0.0,
            dissipated: 0.0,
        }
    }

    /// Whether loads other than gravity, drivers or damping make work terms non-zero.
    pub fn has_work_terms(&self) -> bool {
        !self.loads.is_empty()
            || self.springs.iter().any(|s| match &s.kind {
                force::SpringKind::Translational { damping, .. } | force::SpringKind::Rotational { damping, .. } => {
                    *damping != 0.0
                }
            })
            || self
                .beams
                .iter()
                .any(|b| b.elements.iter().any(|e| e.properties.damping_beta != 0.0))
            || self
                .constraints
                .iter()
                .any(|c| matches!(c.kind, constraint::ConstraintKind::Prescribed { .. }))
    }

    /// (P_ext, P_diss): power of loads and drivers, and dissipated power [W].
    pub fn powers(&self, q: &[f64], v: &[f64], lambda: &[f64], t: f64) -> (f64, f64) {
        let mut qe = vec![0.0; self.ndof];
        for load in &self.loads {
            load.kind.add_force(q, t, 1.0, &mut qe);
        }
        let mut p_ext: f64 = qe.iter().zip(v).map(|(f, v)| f * v).sum();
        for c in &self.constraints {
            p_ext += lambda[c.row] * c.kind.time_derivatives(t).0;
        }
        let mut p_diss: f64 = self.springs.iter().map(|s| s.evaluate(q, v).dissipation_power).sum();
        let (mut with, mut without) = (ElementForces::default(), ElementForces::default());
        for beam in &self.beams {
            for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
                if el.properties.damping_beta == 0.0 {
                    continue;
                }
                let e = Vec8::from_fn(|i, _| q[dofs[i]]);
                let ed = Vec8::from_fn(|i, _| v[dofs[i]]);
                el.evaluate(&e, &ed, false, &mut with);
                el.evaluate(&e, &Vec8::zeros(), false, &mut without);
                p_diss += ed.dot(&(with.force - without.force));
            }
        }
        (p_ext, p_diss)
    }

    /// Reaction (F_x, F_y, M_z) of every constraint on its first marker's body.
    pub fn reactions(&self, q: &[f64], lambda: &[f64], out: &mut Vec<f64>) {
        for c in &self.constraints {
            out.extend_from_slice(&c.kind.reaction(q, &lambda[c.row..c.row + c.kind.rows()]));
        }
    }

    /// Number of sensor columns.
    pub fn sensor_width(&self) -> usize {
        self.sensors.iter().map(|s| s.columns.len()).sum()
    }

    /// Appends every sensor's values at the given state.
    pub fn record_sensors(&self, q: &[f64], v: &[f64], a: &[f64], lambda: &[f64], out: &mut Vec<f64>) {
        for s in &self.sensors {
            match &s.kind {
                SensorKind::Position(m) => {
                    let p = m.kinematics(q).position;
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::Velocity(m) => {
                    let p = m.velocity(q, v);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::Acceleration(m) => {
                    let p = m.acceleration(q, v, a);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::BeamStrain { beam, element, xi } => {
                    let b = &self.beams[*beam];
                    let d = b.section_deformation((*element, *xi), q, StressCurvature::Exact);
                    let e = b.youngs_modulus;
                    out.extend_from_slice(&[
                        d.axial,
                        d.curvature,
                        e * b.area * d.axial,
                        e * b.second_moment * d.curvature,
                    ]);
                }
                SensorKind::BeamStress {
                    beam,
                    point,
                    fibre,
                    curvature,
                } => {
                    out.push(self.beams[*beam].fibre_stress(*point, *fibre, q, *curvature));
                }
                SensorKind::Reaction { constraint } => {
                    let c = &self.constraints[*constraint];
                    out.extend_from_slice(&c.kind.reaction(q, &lambda[c.row..c.row + c.kind.rows()]));
                }
            }
        }
    }
}

#[cfg(test)]
mod tests;
