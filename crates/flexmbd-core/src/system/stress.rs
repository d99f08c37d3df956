//! Strain and stress anywhere in a beam (paper Eq. 15–18). Sign convention: t = r′/|r′|, the fibre
//! coordinate y is measured along the left normal n = e_z × t, κ > 0 when the centre line turns
//! left; fibre strain ε − yκ and stress σ = E(ε − yκ), both relative to the reference shape, so a
//! drooping horizontal cantilever (κ < 0) is in tension on its upper surface y = +c.

use super::{Beam, System};
use crate::element::ancf_beam_2d::{CentreLineStrain, StressCurvature};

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
    /// Centre-line axial strain ε − ε₀ [–].
    pub strain: Vec<f64>,
    /// Curvature κ − κ₀ [1/m].
    pub curvature: Vec<f64>,
    /// Axial force N = EA(ε − ε₀) [N].
    pub axial_force: Vec<f64>,
    /// Bending moment M = EI(κ − κ₀) [N·m].
    pub bending_moment: Vec<f64>,
    /// Fibre stress σ = E(ε − ε₀ − y(κ − κ₀)) [Pa].
    pub stress: Vec<f64>,
    /// Bending part −E y (κ − κ₀) [Pa] (the paper's Eq. 18 up to the sign).
    pub bending_stress: Vec<f64>,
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

    /// Fibre stress σ = E(ε − ε₀ − y(κ − κ₀)) [Pa] at the point (element, ξ) and fibre y [m].
    pub fn fibre_stress(&self, point: (usize, f64), fibre: f64, q: &[f64], kind: StressCurvature) -> f64 {
        let d = self.section_deformation(point, q, kind);
        self.youngs_modulus * (d.axial - fibre * d.curvature)
    }
}

impl System {
    /// Evaluates beam `beam` at `points` (element, ξ) and fibres y [m] for every state in `states`
    /// (consecutive rows of ndof coordinates).
    pub fn beam_stress(
        &self,
        beam: usize,
        points: &[(usize, f64)],
        fibres: &[f64],
        states: &[f64],
        kind: StressCurvature,
    ) -> StressTable {
        let b = &self.beams[beam];
        let n_states = states.len() / self.ndof.max(1);
        let mut table = StressTable {
            states: n_states,
            points: points.len(),
            fibres: fibres.len(),
            ..StressTable::default()
        };
        let (ea, ei) = (b.youngs_modulus * b.area, b.youngs_modulus * b.second_moment);
        for q in states.chunks_exact(self.ndof) {
            for &point in points {
                let d = b.section_deformation(point, q, kind);
                table.strain.push(d.axial);
                table.curvature.push(d.curvature);
                table.axial_force.push(ea * d.axial);
                table.bending_moment.push(ei * d.curvature);
                for &y in fibres {
                    table.stress.push(b.youngs_modulus * (d.axial - y * d.curvature));
                    table.bending_stress.push(-b.youngs_modulus * y * d.curvature);
                }
            }
        }
        table
    }
}
