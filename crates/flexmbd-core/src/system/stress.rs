//! Strain and stress anywhere in a beam (paper Eq. 15–18). Sign convention: t = r′/|r′|, the fibre
//! coordinate y is measured along the left normal n = e_z × t, κ > 0 when the centre line turns
//! left; fibre stress σ = N/A − yM/I, relative to the reference shape, so a drooping horizontal
//! cantilever (M < 0) is in tension on its upper surface y = +c. N and M come from equilibrium
//! ([`StressMethod::Equilibrium`], the default) or from the element's deformation, N = EAε and
//! M = EIκ, so σ = E(ε − yκ) (the paper's way, [`StressMethod::Curvature`]).

use super::section_forces::{ElementBalance, Motion, State};
use super::{Beam, System};
use crate::element::ancf_beam_2d::{CentreLineStrain, StressCurvature};
pub use crate::model::StressMethod;

/// Section quantities at a set of points and fibres over a set of states, row-major
/// [state][point] (and [state][point][fibre] for stresses). SI units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StressTable {
    /// Number of states (rows of coordinates evaluated).
    pub states: usize,
    /// Number of points (element, ξ).
    pub points: usize,
    /// Number of fibres y per point.
    pub fibres: usize,
    /// Centre-line axial strain ε − ε₀ of the element [–].
    pub strain: Vec<f64>,
    /// Curvature κ − κ₀ of the element [1/m].
    pub curvature: Vec<f64>,
    /// Axial force N [N] by the method.
    pub axial_force: Vec<f64>,
    /// Bending moment M [N·m] by the method.
    pub bending_moment: Vec<f64>,
    /// Fibre stress σ = N/A − yM/I [Pa].
    pub stress: Vec<f64>,
    /// Bending part −yM/I [Pa] (the paper's Eq. 18 up to the sign).
    pub bending_stress: Vec<f64>,
}

/// A point (element, ξ) of a beam and how its section quantities are evaluated.
#[derive(Clone, Copy, Debug)]
pub struct BeamSection {
    /// Index of the beam in [`System::beams`].
    pub beam: usize,
    /// Element and local coordinate ξ ∈ [0, 1].
    pub point: (usize, f64),
    /// Where N and M come from.
    pub method: StressMethod,
    /// Curvature of the element's deformation κ (and of M = EIκ under the curvature method).
    pub curvature: StressCurvature,
}

/// The element balances of one state, each computed once for all the sections in its element,
/// and the section forces of the last section asked for (a sensor per fibre asks twice).
#[derive(Default)]
pub(super) struct BalanceCache {
    balances: Vec<((usize, usize), ElementBalance)>,
    last: Option<(SectionKey, (f64, f64))>,
}

/// (beam, element, ξ) of a section.
type SectionKey = (usize, usize, f64);

impl BalanceCache {
    /// Forgets the balances (for a new state).
    pub(super) fn clear(&mut self) {
        self.balances.clear();
        self.last = None;
    }
}

impl Beam {
    /// (ε − ε₀, κ − κ₀) at the point (element, ξ) for the coordinates q of the whole system.
    pub fn section_deformation(
        &self,
        (element, xi): (usize, f64),
        q: &[f64],
        kind: StressCurvature,
    ) -> CentreLineStrain {
        self.elements[element].section_deformation(&self.element_coordinates(element, q), xi, kind)
    }

    /// Fibre stress σ = N/A − yM/I [Pa] at fibre y [m] of a section carrying the axial force N [N]
    /// and bending moment M [N·m].
    pub fn fibre_stress(&self, axial_force: f64, bending_moment: f64, fibre: f64) -> f64 {
        axial_force / self.section.area - fibre * bending_moment / self.section.second_moment
    }
}

impl System {
    /// The axial force N [N] and bending moment M [N·m] of `section` in state `s` by its method;
    /// `cache` holds what was already computed for this state.
    pub(super) fn section_moments(&self, section: &BeamSection, s: &State, cache: &mut BalanceCache) -> (f64, f64) {
        let b = &self.beams[section.beam];
        let (element, xi) = section.point;
        match section.method {
            StressMethod::Curvature => {
                let d = b.section_deformation(section.point, s.q, section.curvature);
                (
                    b.youngs_modulus * b.section.area * d.axial,
                    b.youngs_modulus * b.section.second_moment * d.curvature,
                )
            }
            StressMethod::Equilibrium => {
                let key = (section.beam, element, xi);
                if let Some((_, forces)) = cache.last.filter(|(k, _)| *k == key) {
                    return forces;
                }
                let k = match cache.balances.iter().rposition(|(k, _)| *k == (key.0, key.1)) {
                    Some(k) => k,
                    None => {
                        cache
                            .balances
                            .push(((key.0, key.1), self.element_balance(key.0, key.1, s)));
                        cache.balances.len() - 1
                    }
                };
                let f = cache.balances[k].1.section(xi);
                cache.last = Some((key, (f.axial, f.moment)));
                (f.axial, f.moment)
            }
        }
    }

    /// Evaluates beam `beam` at `points` (element, ξ) and fibres y [m] for every state of `motion`
    /// (which must fit the system, see [`Motion::fits`]).
    pub fn beam_stress(
        &self,
        beam: usize,
        points: &[(usize, f64)],
        fibres: &[f64],
        motion: &Motion,
        method: StressMethod,
        curvature: StressCurvature,
    ) -> StressTable {
        let b = &self.beams[beam];
        let mut table = StressTable {
            states: motion.t.len(),
            points: points.len(),
            fibres: fibres.len(),
            ..StressTable::default()
        };
        let mut cache = BalanceCache::default();
        for i in 0..motion.t.len() {
            let s = motion.state(i, self.ndof, self.ncon);
            cache.clear();
            for &point in points {
                let section = BeamSection {
                    beam,
                    point,
                    method,
                    curvature,
                };
                let d = b.section_deformation(point, s.q, curvature);
                let (n, m) = self.section_moments(&section, &s, &mut cache);
                table.strain.push(d.axial);
                table.curvature.push(d.curvature);
                table.axial_force.push(n);
                table.bending_moment.push(m);
                for &y in fibres {
                    table.stress.push(b.fibre_stress(n, m, y));
                    table.bending_stress.push(b.fibre_stress(0.0, m, y));
                }
            }
        }
        table
    }
}
