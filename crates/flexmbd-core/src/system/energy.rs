//! Energy balance of the assembled system: kinetic energy T = ½ q̇ᵀ M q̇, strain energy U of the
//! beams, gravitational and spring potentials V_g and V_s, and the powers of loads and drivers
//! and of damping whose time integrals are the work W_ext and the dissipation D, so that
//! T + U + V_g + V_s − W_ext + D is constant for an exact solution.

use super::constraint::ConstraintKind;
use super::contact::Contact;
use super::force::SpringKind;
use super::spatial_contact::SpatialContact;
use super::System;
use crate::element::ancf_beam_2d::ElementForces;
use crate::element::BeamElement;
use nalgebra::SVector;

/// Energies at one instant [J]; work and dissipation accumulated since t = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Energies {
    /// Kinetic energy T = ½ q̇ᵀ M q̇.
    pub kinetic: f64,
    /// Strain energy U of the beams.
    pub strain: f64,
    /// Gravitational potential energy V_g (zero at q = 0).
    pub gravity: f64,
    /// Potential energy V_s of the springs and the contacts' penalty.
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

impl System {
    /// Kinetic, strain, gravity and spring energy at (q, q̇); work terms are left at zero.
    pub fn energies(&self, q: &[f64], v: &[f64]) -> Energies {
        self.energies_with(q, v, &mut vec![0.0; self.ndof])
    }

    /// [`Self::energies`] with `mv` (ndof values, overwritten) as the workspace for M q̇.
    pub(crate) fn energies_with(&self, q: &[f64], v: &[f64], mv: &mut [f64]) -> Energies {
        mv.fill(0.0);
        self.mass_mul_add(v, mv);
        let rotation: f64 = (self.spatial_bodies.iter())
            .map(|b| b.inertia.kinetic_energy(&b.parameters(q), &b.parameters(v)))
            .sum();
        let kinetic = 0.5 * v.iter().zip(mv.iter()).map(|(a, b)| a * b).sum::<f64>() + rotation;
        let strain = self
            .beams
            .iter()
            .map(|b| strain_energy(&b.elements, &b.element_dofs, q))
            .chain(
                self.spatial_beams
                    .iter()
                    .map(|b| strain_energy(&b.elements, &b.element_dofs, q)),
            )
            .sum();
        let gravity = -self.gravity_force.iter().zip(q).map(|(g, x)| g * x).sum::<f64>();
        let spring = self.springs.iter().map(|s| s.force(q, v).potential).sum::<f64>() + self.contact_energy(q, v).0;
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
                SpringKind::Translational { damping, .. }
                | SpringKind::Rotational { damping, .. }
                | SpringKind::Spatial { damping, .. }
                | SpringKind::SpatialTorsion { damping, .. } => *damping != 0.0,
            })
            || self.has_beam_damping()
            || self
                .constraints
                .iter()
                .any(|c| c.kind.is_driven() || c.kind.dissipates())
            || self.contacts.iter().any(Contact::dissipates)
            || self.spatial_contacts.iter().any(SpatialContact::dissipates)
            || !self.point_contacts.is_empty()
    }

    /// (P_ext, P_diss): power of the drivers and the point contacts, and power dissipated by the
    /// springs, contacts and friction [W] (the loads' work and the beams' damping are the [`WorkMeter`]'s own).
    fn powers(&self, q: &[f64], v: &[f64], lambda: &[f64], t: f64) -> (f64, f64) {
        let mut p_ext = 0.0;
        let mut p_diss: f64 = self.springs.iter().map(|s| s.force(q, v).dissipation_power).sum();
        // contacts without damping or friction dissipate nothing: no narrow phase for them here
        if self.contacts.iter().any(Contact::dissipates) || self.spatial_contacts.iter().any(SpatialContact::dissipates)
        {
            p_diss += self.contact_energy(q, v).1;
        }
        // a point contact's force pair on the coordinates (its point moves along the beam by s(t))
        for c in &self.point_contacts {
            if let Some(touch) = c.touch(q, v, t).filter(|touch| touch.force > 0.0) {
                p_ext -= c
                    .dofs(&touch)
                    .iter()
                    .zip(c.forces(q, &touch))
                    .map(|(&d, f)| f * v[d])
                    .sum::<f64>();
            }
        }
        for c in &self.constraints {
            let l = &lambda[c.row..c.row + c.kind.rows()];
            if let Some((row, phi_t, _)) = c.kind.time_derivatives(q, v, t) {
                p_ext += l[row] * phi_t;
            }
            if let ConstraintKind::Sliding(j) = &c.kind {
                // the friction force f_s on the marker's motion along the beam, ṡ
                p_diss += j.friction_force(q, v, l).map_or(0.0, |f| f.value * v[j.coordinate]);
            }
        }
        (p_ext, p_diss)
    }

    /// The loads' generalized forces Q_e(q, t) into `out` (ndof).
    fn load_forces(&self, q: &[f64], t: f64, out: &mut [f64]) {
        out.fill(0.0);
        for load in &self.loads {
            load.kind.add_force(q, t, 1.0, out);
        }
    }

    /// Whether a beam has Kelvin–Voigt damping.
    fn has_beam_damping(&self) -> bool {
        self.beams.iter().any(|b| b.elements.iter().any(BeamElement::damped))
            || (self.spatial_beams.iter()).any(|b| b.elements.iter().any(BeamElement::damped))
    }

    /// The beams' Kelvin–Voigt damping forces f_d(q, q̇) = f(q, q̇) − f(q, 0) into `out` (ndof).
    fn beam_damping_forces(&self, q: &[f64], v: &[f64], out: &mut [f64]) {
        out.fill(0.0);
        for beam in &self.beams {
            add_damping_forces(&beam.elements, &beam.element_dofs, q, v, out);
        }
        for beam in &self.spatial_beams {
            add_damping_forces(&beam.elements, &beam.element_dofs, q, v, out);
        }
    }
}

/// Σ U_e(q) over the elements with the coordinates `dofs`.
fn strain_energy<E: BeamElement<N>, const N: usize>(elements: &[E], dofs: &[[usize; N]], q: &[f64]) -> f64 {
    (elements.iter().zip(dofs))
        .map(|(el, dofs)| el.strain_energy(&SVector::from_fn(|i, _| q[dofs[i]])))
        .sum()
}

/// Adds the damping forces f(q, q̇) − f(q, 0) of the damped elements to `out`.
fn add_damping_forces<E: BeamElement<N>, const N: usize>(
    elements: &[E],
    dofs: &[[usize; N]],
    q: &[f64],
    v: &[f64],
    out: &mut [f64],
) {
    let (mut with, mut without) = (ElementForces::<N>::default(), ElementForces::<N>::default());
    for (el, dofs) in elements.iter().zip(dofs) {
        if !el.damped() {
            continue;
        }
        let e = SVector::from_fn(|i, _| q[dofs[i]]);
        let ed = SVector::from_fn(|i, _| v[dofs[i]]);
        el.evaluate(&e, &ed, false, &mut with);
        el.evaluate(&e, &SVector::zeros(), false, &mut without);
        for (i, &d) in dofs.iter().enumerate() {
            out[d] += with.force[i] - without.force[i];
        }
    }
}

/// The work W_ext of loads and drivers and the dissipation D since the start, step by step. The
/// loads' work and the beams' damping are the work of their forces along the step,
/// ½(f_n + f_n+1)·(q_n+1 − q_n): for the trapezoidal rule (ρ∞ = 1) on a linear model that is the
/// integrator's own energy identity, so the balance holds to round-off, and with ρ∞ < 1 what is
/// left is the numerical damping the check is for. The trapezoidal rule on the powers instead,
/// ½h(P_n + P_n+1), counts h/4 (q̇_n+1 − q̇_n)ᵀC(q̇_n+1 − q̇_n) more dissipation: in a damped mode that
/// decays within one step (c h/m ≫ 1, the axial modes of a fine mesh after a sudden load) about
/// ½ c v² h, many times the ½ m v² the mode had, and the balance seemed to grow. The drivers'
/// power and the springs', contacts' and friction's dissipation keep the trapezoidal rule.
pub struct WorkMeter {
    work: (f64, f64),
    power: (f64, f64),
    /// The loads' Q_e and the beams' damping forces f_d at the last state and the workspaces for
    /// the next (each empty where it does no work).
    loads: [Vec<f64>; 2],
    damping: [Vec<f64>; 2],
    active: bool,
}

impl WorkMeter {
    /// The meter at the start state (q, q̇, λ, t).
    pub fn new(system: &System, q: &[f64], v: &[f64], lambda: &[f64], t: f64) -> Self {
        let active = system.has_work_terms();
        let power = if active {
            system.powers(q, v, lambda, t)
        } else {
            (0.0, 0.0)
        };
        let sized = |on: bool| if on { system.ndof } else { 0 };
        let n = sized(!system.loads.is_empty());
        let mut loads = [vec![0.0; n], vec![0.0; n]];
        if n > 0 {
            system.load_forces(q, t, &mut loads[0]);
        }
        let n = sized(system.has_beam_damping());
        let mut damping = [vec![0.0; n], vec![0.0; n]];
        if n > 0 {
            system.beam_damping_forces(q, v, &mut damping[0]);
        }
        WorkMeter {
            work: (0.0, 0.0),
            power,
            loads,
            damping,
            active,
        }
    }

    /// Adds the step of size h from coordinates `q` to the state (q_next, q̇, λ, t).
    pub fn step(&mut self, system: &System, h: f64, q: &[f64], next: (&[f64], &[f64], &[f64], f64)) {
        if !self.active {
            return;
        }
        let (q_next, v, lambda, t) = next;
        let p = system.powers(q_next, v, lambda, t);
        self.work.0 += 0.5 * h * (self.power.0 + p.0);
        self.work.1 += 0.5 * h * (self.power.1 + p.1);
        self.power = p;
        // ½(f_n + f_n+1)·Δq
        let along = |[old, new]: &[Vec<f64>; 2]| {
            0.5 * (0..old.len())
                .map(|i| (old[i] + new[i]) * (q_next[i] - q[i]))
                .sum::<f64>()
        };
        if !self.loads[0].is_empty() {
            system.load_forces(q_next, t, &mut self.loads[1]);
            self.work.0 += along(&self.loads);
            self.loads.swap(0, 1);
        }
        if !self.damping[0].is_empty() {
            system.beam_damping_forces(q_next, v, &mut self.damping[1]);
            self.work.1 += along(&self.damping);
            self.damping.swap(0, 1);
        }
    }

    /// (W_ext, D) since the start [J].
    pub fn work(&self) -> (f64, f64) {
        self.work
    }
}
