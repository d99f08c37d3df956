//! Planar gradient-deficient ANCF beam element (Euler–Bernoulli, "ANCF cable").
//!
//! Nodal coordinates in the global frame, e = [r_A, r'_A, r_B, r'_B] ∈ R⁸, position
//! r(x) = S(x) e with the cubic Hermite functions of [`HermiteShape`] (ξ = x/l)
//! S1 = 1 − 3ξ² + 2ξ³, S2 = l(ξ − 2ξ² + ξ³), S3 = 3ξ² − 2ξ³, S4 = l(−ξ² + ξ³).
//!
//! Elastic line energy (Gerstmayr & Irschik 2008):
//! U = ½ ∫ EA (ε − ε₀)² + EI (κ − κ₀)² dx, with ε = |r′| − 1 (or Green ½(r′·r′ − 1)) and
//! κ = e_z·(r′ × r″)/|r′|ⁿ, n = 2 (material curvature) or 3 (geometric curvature).
//! ε₀ and κ₀ are the values in the reference shape, so a pre-curved element is stress-free there.
//! The axial and bending terms are integrated with separate Gauss rules.

use super::gauss_points::GaussPoints;
pub use super::hermite::HermiteShape;
use super::strain_measure::{axial_strain, axial_strain_hessian, curvature, curvature_hessian};
pub use super::strain_measure::{strain_measures, AxialStrain, CentreLineStrain, CurvatureMeasure, StressCurvature};
use crate::math::{cross, Mat8, Vec2, Vec8};
use nalgebra::{SMatrix, SVector};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Stiffness and inertia of a beam section with its material (SI units).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BeamProperties {
    /// Axial stiffness E·A [N].
    pub axial_stiffness: f64,
    /// Bending stiffness E·I [N·m²].
    pub bending_stiffness: f64,
    /// Mass per unit length ρ·A [kg/m].
    pub mass_per_length: f64,
    /// Stiffness-proportional (Kelvin–Voigt) damping coefficient β [s]: σ_d = β E ε̇.
    pub damping_beta: f64,
    /// Axial strain ε_p [–] the reference shape already carries (pre-tension: a wire of natural
    /// length L₀ meshed along L has ε_p = L/L₀ − 1 in engineering strain); the elastic strain is
    /// ε − ε₀ + ε_p.
    pub prestrain: f64,
}

/// Integration orders of the element's elastic forces.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(default, deny_unknown_fields)]
pub struct BeamIntegration {
    /// Gauss points for the axial term (1 to 5).
    #[schemars(range(min = 1, max = 5))]
    pub axial_points: usize,
    /// Gauss points for the bending term (1 to 5).
    #[schemars(range(min = 1, max = 5))]
    pub bending_points: usize,
}

impl Default for BeamIntegration {
    fn default() -> Self {
        BeamIntegration {
            axial_points: 3,
            bending_points: 3,
        }
    }
}

/// Result of one evaluation of an element with N coordinates (8 planar, 12 spatial): generalized
/// elastic (+ damping) force and, on request, its derivatives ∂Q/∂e (tangent stiffness) and ∂Q/∂ė
/// (damping matrix).
#[derive(Clone, Debug)]
pub struct ElementForces<const N: usize = 8> {
    /// Generalized force Q = ∂U/∂e plus damping (N on positions, N·m on slopes).
    pub force: SVector<f64, N>,
    /// Tangent stiffness ∂Q/∂e [N/m on positions]; filled only when the tangent is requested.
    pub stiffness: SMatrix<f64, N, N>,
    /// Damping matrix ∂Q/∂ė [N·s/m on positions]; filled only when the tangent is requested.
    pub damping: SMatrix<f64, N, N>,
}

impl<const N: usize> Default for ElementForces<N> {
    fn default() -> Self {
        ElementForces {
            force: SVector::zeros(),
            stiffness: SMatrix::zeros(),
            damping: SMatrix::zeros(),
        }
    }
}

/// One planar ANCF beam element with its reference state.
#[derive(Clone, Debug)]
pub struct AncfBeam2d {
    /// Undeformed length l [m].
    pub length: f64,
    /// Section stiffness, mass and damping.
    pub properties: BeamProperties,
    /// Axial strain measure.
    pub strain: AxialStrain,
    /// Curvature measure of the bending energy.
    pub curvature: CurvatureMeasure,
    /// Reference (stress-free) nodal coordinates.
    pub reference: Vec8,
    points: GaussPoints,
}

type Bmat = SMatrix<f64, 4, 8>;

fn b_matrix(sx: &[f64; 4], sxx: &[f64; 4]) -> Bmat {
    let mut b = Bmat::zeros();
    for i in 0..4 {
        b[(0, 2 * i)] = sx[i];
        b[(1, 2 * i + 1)] = sx[i];
        b[(2, 2 * i)] = sxx[i];
        b[(3, 2 * i + 1)] = sxx[i];
    }
    b
}

/// Adds w·a_iᵀ g to the 8-vector, where a acts on the four nodal 2-vectors.
#[inline]
fn scatter_gradient(out: &mut Vec8, a: &[f64; 4], g: Vec2, w: f64) {
    for i in 0..4 {
        out[2 * i] += w * a[i] * g.x;
        out[2 * i + 1] += w * a[i] * g.y;
    }
}

impl AncfBeam2d {
    /// Element of length `length` [m] whose reference (stress-free) coordinates are `reference`.
    pub fn new(
        length: f64,
        properties: BeamProperties,
        strain: AxialStrain,
        curvature: CurvatureMeasure,
        integration: BeamIntegration,
        reference: &Vec8,
    ) -> Self {
        let n = curvature.exponent();
        let points = GaussPoints::new(
            length,
            integration,
            |sx| axial_strain(strain, HermiteShape::combine(sx, reference)).0 - properties.prestrain,
            |sx, sxx| {
                self::curvature(
                    n,
                    HermiteShape::combine(sx, reference),
                    HermiteShape::combine(sxx, reference),
                )
                .0
            },
        );
        AncfBeam2d {
            length,
            properties,
            strain,
            curvature,
            reference: *reference,
            points,
        }
    }

    /// The element placed in the start shape `start` (nodal coordinates), which may differ from
    /// its stress-free reference shape: a straight strip installed bent.
    pub fn starting_from(mut self, start: &Vec8) -> Self {
        let (n, strain, prestrain) = (self.curvature.exponent(), self.strain, self.properties.prestrain);
        self.points.start_at(
            |sx| axial_strain(strain, HermiteShape::combine(sx, start)).0 - prestrain,
            |sx, sxx| curvature(n, HermiteShape::combine(sx, start), HermiteShape::combine(sxx, start)).0,
        );
        self
    }

    /// Whether the start shape differs from the stress-free shape (ε₀ or κ₀ at a Gauss point).
    pub fn is_formed(&self) -> bool {
        self.points.is_formed()
    }

    /// The element whose stress-free state lies the share `s` ∈ [0, 1] of the way from its start
    /// shape to its reference shape, ε₀ and κ₀ blended at each Gauss point: the forming path that
    /// takes a static solve from the start shape, stress-free at s = 0, to the installed part.
    pub fn formed(&self, s: f64) -> Self {
        AncfBeam2d {
            points: self.points.formed(s),
            ..self.clone()
        }
    }

    /// Consistent mass matrix M = ∫ ρA Sᵀ S dx (exact).
    pub fn mass_matrix(&self) -> Mat8 {
        let m4 = HermiteShape::mass_block(self.length, self.properties.mass_per_length);
        let mut m = Mat8::zeros();
        for i in 0..4 {
            for j in 0..4 {
                m[(2 * i, 2 * j)] = m4[(i, j)];
                m[(2 * i + 1, 2 * j + 1)] = m4[(i, j)];
            }
        }
        m
    }

    /// Generalized force of a uniform load w [N/m] per unit reference length: ∫ Sᵀ w dx.
    pub fn distributed_load(&self, w: Vec2) -> Vec8 {
        Self::uniform_load(self.length, w)
    }

    /// The generalized force ∫ Sᵀ w dx of a uniform load w [N/m] on an element of length `l` [m].
    pub fn uniform_load(l: f64, w: Vec2) -> Vec8 {
        let c = HermiteShape::load_weights(l);
        let mut q = Vec8::zeros();
        scatter_gradient(&mut q, &c, w, 1.0);
        q
    }

    /// Strain energy U = ½ ∫ EA (ε − ε₀)² + EI (κ − κ₀)² dx [J].
    pub fn strain_energy(&self, e: &Vec8) -> f64 {
        let p = &self.properties;
        let n = self.curvature.exponent();
        let mut u = 0.0;
        for ap in &self.points.axial {
            let rx = HermiteShape::combine(&ap.sx, e);
            let de = axial_strain(self.strain, rx).0 - ap.reference;
            u += 0.5 * ap.weight * p.axial_stiffness * de * de;
        }
        for bp in &self.points.bending {
            let rx = HermiteShape::combine(&bp.sx, e);
            let rxx = HermiteShape::combine(&bp.sxx, e);
            let dk = curvature(n, rx, rxx).0 - bp.reference;
            u += 0.5 * bp.weight * p.bending_stiffness * dk * dk;
        }
        u
    }

    /// Elastic plus Kelvin–Voigt damping force Q = ∂U/∂e + β ∫ (EA ε̇ ∂ε/∂e + EI κ̇ ∂κ/∂e) dx.
    /// With `tangent`, also ∂Q/∂e (the damping's dependence on e is not linearized) and
    /// ∂Q/∂ė = β × material stiffness.
    pub fn evaluate(&self, e: &Vec8, e_dot: &Vec8, tangent: bool, out: &mut ElementForces) {
        let p = &self.properties;
        let beta = p.damping_beta;
        let damped = beta != 0.0;
        out.force.fill(0.0);
        if tangent {
            out.stiffness.fill(0.0);
            out.damping.fill(0.0);
        }
        for ap in &self.points.axial {
            let rx = HermiteShape::combine(&ap.sx, e);
            let (eps, g) = axial_strain(self.strain, rx);
            let wea = ap.weight * p.axial_stiffness;
            let mut stress = wea * (eps - ap.reference);
            if damped {
                stress += beta * wea * g.dot(&HermiteShape::combine(&ap.sx, e_dot));
            }
            scatter_gradient(&mut out.force, &ap.sx, g, stress);
            if tangent {
                let h = axial_strain_hessian(self.strain, rx);
                let hk = g * g.transpose() * wea + h * (wea * (eps - ap.reference));
                for i in 0..4 {
                    for j in 0..4 {
                        let f = ap.sx[i] * ap.sx[j];
                        for k in 0..2 {
                            for l in 0..2 {
                                out.stiffness[(2 * i + k, 2 * j + l)] += f * hk[(k, l)];
                                if damped {
                                    out.damping[(2 * i + k, 2 * j + l)] += f * beta * wea * g[k] * g[l];
                                }
                            }
                        }
                    }
                }
            }
        }
        let n = self.curvature.exponent();
        for bp in &self.points.bending {
            let rx = HermiteShape::combine(&bp.sx, e);
            let rxx = HermiteShape::combine(&bp.sxx, e);
            let (kappa, g) = curvature(n, rx, rxx);
            let wei = bp.weight * p.bending_stiffness;
            let mut moment = wei * (kappa - bp.reference);
            if damped {
                let rx_dot = HermiteShape::combine(&bp.sx, e_dot);
                let rxx_dot = HermiteShape::combine(&bp.sxx, e_dot);
                let z_dot = SVector::<f64, 4>::new(rx_dot.x, rx_dot.y, rxx_dot.x, rxx_dot.y);
                moment += beta * wei * g.dot(&z_dot);
            }
            scatter_gradient(&mut out.force, &bp.sx, Vec2::new(g[0], g[1]), moment);
            scatter_gradient(&mut out.force, &bp.sxx, Vec2::new(g[2], g[3]), moment);
            if tangent {
                let (h11, h12) = curvature_hessian(n, rx, rxx);
                let b = b_matrix(&bp.sx, &bp.sxx);
                let mut h = SMatrix::<f64, 4, 4>::zeros();
                let dk = wei * (kappa - bp.reference);
                h.fixed_view_mut::<2, 2>(0, 0).copy_from(&(h11 * dk));
                h.fixed_view_mut::<2, 2>(0, 2).copy_from(&(h12 * dk));
                h.fixed_view_mut::<2, 2>(2, 0).copy_from(&(h12.transpose() * dk));
                let ggt = g * g.transpose() * wei;
                h += ggt;
                out.stiffness += b.transpose() * h * b;
                if damped {
                    out.damping += b.transpose() * (ggt * beta) * b;
                }
            }
        }
    }

    /// Axial strain and curvature at ξ ∈ [0, 1] for coordinates e.
    pub fn centre_line_strain(&self, e: &Vec8, xi: f64) -> CentreLineStrain {
        let sh = HermiteShape::at(xi, self.length);
        strain_measures(self.strain, self.curvature, sh.slope(e), sh.second_derivative(e))
    }
}

impl AncfBeam2d {
    /// Deformation of the section at ξ relative to its stress-free state: (ε − ε₀ + ε_p, κ − κ₀),
    /// with the element's axial strain measure and the stress-recovery curvature `kind`.
    pub fn section_deformation(&self, e: &Vec8, xi: f64, kind: StressCurvature) -> CentreLineStrain {
        let sh = HermiteShape::at(xi, self.length);
        let measure = |e: &Vec8| {
            let (rx, rxx) = (sh.slope(e), sh.second_derivative(e));
            let kappa = match kind {
                StressCurvature::Geometric => curvature(3, rx, rxx).0,
                StressCurvature::SmallStrain => cross(rx, rxx).signum() * rxx.norm(),
            };
            (axial_strain(self.strain, rx).0, kappa)
        };
        let ((eps, kappa), (eps0, kappa0)) = (measure(e), measure(&self.reference));
        CentreLineStrain {
            axial: eps - eps0 + self.properties.prestrain,
            curvature: kappa - kappa0,
        }
    }
}

pub mod lanes;

#[cfg(test)]
mod tests;
