//! Energy balance of the assembled system: kinetic energy T = ½ q̇ᵀ M q̇, strain energy U of the
//! beams, gravitational and spring potentials V_g and V_s, and the powers of loads and drivers
//! and of damping whose time integrals are the work W_ext and the dissipation D, so that
//! T + U + V_g + V_s − W_ext + D is constant for an exact solution.

use super::constraint::ConstraintKind;
use super::contact::Contact;
use super::force::SpringKind;
use super::System;
use crate::element::ancf_beam_2d::ElementForces;
use crate::math::Vec8;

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
        let kinetic = 0.5 * v.iter().zip(mv.iter()).map(|(a, b)| a * b).sum::<f64>();
        let strain = self
            .beams
            .iter()
            .flat_map(|b| b.elements.iter().zip(&b.element_dofs))
            .map(|(el, dofs)| el.strain_energy(&Vec8::from_fn(|i, _| q[dofs[i]])))
            .sum();
        let gravity = -self.gravity_force.iter().zip(q).map(|(g, x)| g * x).sum::<f64>();
        let spring = self.springs.iter().map(|s| s.evaluate(q, v).potential).sum::<f64>() + self.contact_energy(q, v).0;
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
                SpringKind::Translational { damping, .. } | SpringKind::Rotational { damping, .. } => *damping != 0.0,
            })
            || self
                .beams
                .iter()
                .any(|b| b.elements.iter().any(|e| e.properties.damping_beta != 0.0))
            || self
                .constraints
                .iter()
                .any(|c| c.kind.time_derivatives(0.0).is_some() || c.kind.dissipates())
            || self.contacts.iter().any(Contact::dissipates)
    }

    /// (P_ext, P_diss): power of loads and drivers, and dissipated power [W].
    pub fn powers(&self, q: &[f64], v: &[f64], lambda: &[f64], t: f64) -> (f64, f64) {
        self.powers_with(q, v, lambda, t, &mut vec![0.0; self.ndof])
    }

    /// [`Self::powers`] with `qe` (ndof values, overwritten) as the workspace for the loads' Q_e.
    pub(crate) fn powers_with(&self, q: &[f64], v: &[f64], lambda: &[f64], t: f64, qe: &mut [f64]) -> (f64, f64) {
        qe.fill(0.0);
        for load in &self.loads {
            load.kind.add_force(q, t, 1.0, qe);
        }
        let mut p_ext: f64 = qe.iter().zip(v).map(|(f, v)| f * v).sum();
        let mut p_diss: f64 = self.springs.iter().map(|s| s.evaluate(q, v).dissipation_power).sum();
        // contacts without damping or friction dissipate nothing: no narrow phase for them here
        if self.contacts.iter().any(Contact::dissipates) {
            p_diss += self.contact_energy(q, v).1;
        }
        for c in &self.constraints {
            let l = &lambda[c.row..c.row + c.kind.rows()];
            if let Some((row, phi_t, _)) = c.kind.time_derivatives(t) {
                p_ext += l[row] * phi_t;
            }
            if let ConstraintKind::Sliding(j) = &c.kind {
                // the friction force f_s on the marker's motion along the beam, ṡ
                p_diss += j.friction_force(q, v, l).map_or(0.0, |f| f.value * v[j.coordinate]);
            }
        }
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
}
