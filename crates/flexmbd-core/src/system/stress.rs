//! Strain and stress anywhere in a beam (paper Eq. 15–18). Sign convention: t = r′/|r′|, the fibre
//! (y, z) is measured in the section's frame (t, y, z): in a plane y is the left normal e_z × t and
//! z = e_z, κ > 0 when the centre line turns left; on a spatial beam (y, z) is the frame at the
//! start turned with the section's tangent (`System::section_frame`). Fibre stress
//! σ = N/A − M_z y/I + M_y z/I, relative to the reference shape, so a drooping horizontal
//! cantilever (M_z < 0) is in tension on its upper surface y = +c. N and M come from equilibrium
//! ([`StressMethod::Equilibrium`], the default) or from the element's deformation, N = EAε and
//! M = EIκ with κ the curvature vector's components (κ_y, κ_z), so σ = E(ε − κ_z y + κ_y z) (the
//! paper's way, [`StressMethod::Curvature`]).

use super::checks;
use super::section_forces::{ElementBalance, Motion, State};
use super::{Beam, System};
use crate::element::ancf_beam_2d::{CentreLineStrain, StressCurvature};
use crate::error::Result;
pub use crate::model::StressMethod;
use crate::model::{Fibre, SectionSpec};

/// Section quantities at a set of points and fibres over a set of states, row-major
/// [state][point] (and [state][point][fibre] for stresses). SI units.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct StressTable {
    /// Number of states (rows of coordinates evaluated).
    pub states: usize,
    /// Number of points (element, ξ).
    pub points: usize,
    /// Number of fibres per point.
    pub fibres: usize,
    /// Centre-line axial strain ε − ε₀ of the element [–].
    pub strain: Vec<f64>,
    /// Curvature κ_z − κ₀ of the element about the section's z axis [1/m] (in a plane κ − κ₀).
    pub curvature: Vec<f64>,
    /// Curvature κ_y about the section's y axis [1/m] (spatial beams; empty for planar ones).
    pub curvature_y: Vec<f64>,
    /// Axial force N [N] by the method.
    pub axial_force: Vec<f64>,
    /// Bending moment M_z [N·m] by the method (in a plane M).
    pub bending_moment: Vec<f64>,
    /// Bending moment M_y [N·m] (spatial beams; empty for planar ones).
    pub bending_moment_y: Vec<f64>,
    /// Fibre stress σ = N/A − M_z y/I + M_y z/I [Pa].
    pub stress: Vec<f64>,
    /// Bending part −M_z y/I + M_y z/I [Pa] (the paper's Eq. 18 up to the sign).
    pub bending_stress: Vec<f64>,
}

/// A point (element, ξ) of a beam and how its section quantities are evaluated.
#[derive(Clone, Copy, Debug)]
pub struct BeamSection {
    /// Index of the beam in [`System::beams`] (planar) or [`System::spatial_beams`] (spatial).
    pub beam: usize,
    /// Element and local coordinate ξ ∈ [0, 1].
    pub point: (usize, f64),
    /// Where N and M come from.
    pub method: StressMethod,
    /// Curvature of the element's deformation κ (and of M = EIκ under the curvature method).
    pub curvature: StressCurvature,
}

/// A section's deformation and moments in its frame (SI units); a planar beam's have
/// κ_y = M_y = 0.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SectionValues {
    /// Axial strain ε − ε₀ (+ ε_p) [1].
    pub strain: f64,
    /// Curvature (κ_y, κ_z) [1/m] of the element.
    pub curvature: [f64; 2],
    /// Axial force N [N] by the method.
    pub axial_force: f64,
    /// Bending moments (M_y, M_z) [N·m] by the method.
    pub bending_moment: [f64; 2],
}

/// The element balances of one state, each computed once for all the sections in its element,
/// and the values of the last section asked for (a sensor per fibre asks twice).
#[derive(Default)]
pub(super) struct BalanceCache {
    balances: Vec<((usize, usize), ElementBalance)>,
    last: Option<(SectionKey, SectionValues)>,
}

/// (beam, element, ξ, method) of a section.
type SectionKey = (usize, usize, f64, StressMethod);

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
}

/// Fibre stress σ = N/A − M_z y/I + M_y z/I [Pa] at the fibre (y, z) [m] of `section` carrying the
/// axial force N [N] and the bending moments (M_y, M_z) [N·m]; at `None` the largest stress on the
/// section's surface: the larger of the top and bottom fibres' on a planar beam, N/A + |M| c/I
/// around a spatial beam's round surface of radius c.
pub fn fibre_stress(section: &SectionSpec, spatial: bool, n: f64, [my, mz]: [f64; 2], fibre: Option<[f64; 2]>) -> f64 {
    let (a, i) = (section.area, section.second_moment);
    match fibre {
        Some([y, z]) => n / a - mz * y / i + my * z / i,
        None if spatial => n / a + my.hypot(mz) * section.surface() / i,
        None => (n / a - mz * section.fibre_top / i).max(n / a - mz * section.fibre_bottom / i),
    }
}

impl System {
    /// Beam `beam`'s cross-section, and whether the model (and so the beam) is spatial.
    pub(super) fn beam_section(&self, beam: usize) -> (&SectionSpec, bool) {
        if self.dimension == 3 {
            (&self.spatial_beams[beam].section, true)
        } else {
            (&self.beams[beam].section, false)
        }
    }

    /// The point (y, z) [m] of `fibre` in the section of beam `beam`, checked to lie within it
    /// (None: the largest stress around it); the error names the beam and `parameter`.
    pub fn fibre_point(&self, beam: usize, parameter: &str, fibre: Fibre) -> Result<Option<[f64; 2]>> {
        let (section, spatial) = self.beam_section(beam);
        let name = match spatial {
            true => &self.spatial_beams[beam].name,
            false => &self.beams[beam].name,
        };
        checks::fibre((name, parameter), (name, section), spatial, fibre)
    }

    /// The deformation and moments of `section` in state `s` by its method; `cache` holds what
    /// was already computed for this state.
    pub(super) fn section_values(&self, section: &BeamSection, s: &State, cache: &mut BalanceCache) -> SectionValues {
        let (beam, (element, xi)) = (section.beam, section.point);
        let key = (beam, element, xi, section.method);
        if let Some((_, values)) = cache.last.filter(|(k, _)| *k == key) {
            return values;
        }
        let spatial = self.dimension == 3;
        let (strain, curvature) = if spatial {
            let b = &self.spatial_beams[beam];
            let (strain, bending, tangent) = b.section_deformation(section.point, s.q, section.curvature);
            let [_, y, z] = self.section_frame(beam, section.point, tangent);
            (strain, [bending.dot(&y), bending.dot(&z)])
        } else {
            let d = self.beams[beam].section_deformation(section.point, s.q, section.curvature);
            (d.axial, [0.0, d.curvature])
        };
        let (axial_force, bending_moment) = match section.method {
            StressMethod::Curvature => {
                let (e, area, i) = if spatial {
                    let b = &self.spatial_beams[beam];
                    (b.youngs_modulus, b.section.area, b.section.second_moment)
                } else {
                    let b = &self.beams[beam];
                    (b.youngs_modulus, b.section.area, b.section.second_moment)
                };
                (e * area * strain, curvature.map(|k| e * i * k))
            }
            StressMethod::Equilibrium => {
                let k = match cache.balances.iter().rposition(|(k, _)| *k == (beam, element)) {
                    Some(k) => k,
                    None => {
                        cache
                            .balances
                            .push(((beam, element), self.element_balance(beam, element, s)));
                        cache.balances.len() - 1
                    }
                };
                let f = self.section_at(&cache.balances[k].1, beam, section.point);
                (f.axial, [f.moment_y, f.moment])
            }
        };
        let values = SectionValues {
            strain,
            curvature,
            axial_force,
            bending_moment,
        };
        cache.last = Some((key, values));
        values
    }

    /// Evaluates beam `beam` (planar or spatial as the model) at `points` (element, ξ) and at the
    /// fibres (y, z) [m] (None: the largest stress around the section, see [`fibre_stress`]) for
    /// every state of `motion` (which must fit the system, see [`Motion::fits`]).
    pub fn beam_stress(
        &self,
        beam: usize,
        points: &[(usize, f64)],
        fibres: &[Option<[f64; 2]>],
        motion: &Motion,
        method: StressMethod,
        curvature: StressCurvature,
    ) -> StressTable {
        let (section_spec, spatial) = self.beam_section(beam);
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
                let v = self.section_values(&section, &s, &mut cache);
                table.strain.push(v.strain);
                table.curvature.push(v.curvature[1]);
                table.axial_force.push(v.axial_force);
                table.bending_moment.push(v.bending_moment[1]);
                if spatial {
                    table.curvature_y.push(v.curvature[0]);
                    table.bending_moment_y.push(v.bending_moment[0]);
                }
                for &fibre in fibres {
                    let stress = |n| fibre_stress(section_spec, spatial, n, v.bending_moment, fibre);
                    table.stress.push(stress(v.axial_force));
                    table.bending_stress.push(stress(0.0));
                }
            }
        }
        table
    }
}
