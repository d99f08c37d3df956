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

pub use super::hermite::HermiteShape;
use crate::math::{cross, gauss_legendre_unit, perp, Mat8, Vec2, Vec8};
use nalgebra::{Matrix2, SMatrix, SVector};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Definition of the axial strain of the centre line.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum AxialStrain {
    /// ε = |r′| − 1 (engineering strain of the centre line).
    #[default]
    Engineering,
    /// ε = ½(r′·r′ − 1) (Green–Lagrange strain).
    Green,
}

impl AxialStrain {
    /// The strain of a centre line stretched by λ = |r′| (λ − 1, or ½(λ² − 1)).
    pub fn of_stretch(self, stretch: f64) -> f64 {
        axial_strain(self, Vec2::new(stretch, 0.0)).0
    }
}

/// Definition of the curvature used in the bending energy and in stress recovery.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum CurvatureMeasure {
    /// κ = (r′ × r″)/|r′|², work-conjugate to the bending moment per unit reference length.
    #[default]
    Material,
    /// κ = (r′ × r″)/|r′|³, curvature of the deformed centre line (paper Eq. 16).
    Geometric,
}

impl CurvatureMeasure {
    fn exponent(self) -> i32 {
        match self {
            CurvatureMeasure::Material => 2,
            CurvatureMeasure::Geometric => 3,
        }
    }
}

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

/// Centre-line strain measures at one point of the element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CentreLineStrain {
    /// Axial strain ε (definition per [`AxialStrain`]).
    pub axial: f64,
    /// Curvature κ [1/m] (definition per [`CurvatureMeasure`]).
    pub curvature: f64,
}

/// Axial strain and its gradient w.r.t. r′.
#[inline]
fn axial_strain(kind: AxialStrain, rx: Vec2) -> (f64, Vec2) {
    match kind {
        AxialStrain::Engineering => {
            let g = rx.norm();
            (g - 1.0, rx / g)
        }
        AxialStrain::Green => (0.5 * (rx.norm_squared() - 1.0), rx),
    }
}

/// Hessian of the axial strain w.r.t. r′.
#[inline]
fn axial_strain_hessian(kind: AxialStrain, rx: Vec2) -> Matrix2<f64> {
    match kind {
        AxialStrain::Engineering => {
            let g = rx.norm();
            let t = rx / g;
            (Matrix2::identity() - t * t.transpose()) / g
        }
        AxialStrain::Green => Matrix2::identity(),
    }
}

/// |r′|⁻ⁿ for n = 2 or 3.
#[inline]
fn inverse_power(s: f64, n: i32) -> f64 {
    if n == 2 {
        1.0 / s
    } else {
        1.0 / (s * s.sqrt())
    }
}

/// κ = (r′ × r″)/|r′|ⁿ and its gradient w.r.t. z = (r′, r″).
#[inline]
fn curvature(n: i32, rx: Vec2, rxx: Vec2) -> (f64, SVector<f64, 4>) {
    let s = rx.norm_squared();
    let h = inverse_power(s, n);
    let c = cross(rx, rxx);
    let grad_h = rx * (-(n as f64) * h / s);
    let a = Vec2::new(rxx.y, -rxx.x); // ∂c/∂r′
    let b = perp(rx); // ∂c/∂r″
    let g1 = a * h + grad_h * c;
    let g2 = b * h;
    (c * h, SVector::<f64, 4>::new(g1.x, g1.y, g2.x, g2.y))
}

/// Hessian blocks of κ: (∂²κ/∂r′², ∂²κ/∂r′∂r″); ∂²κ/∂r″² = 0.
fn curvature_hessian(n: i32, rx: Vec2, rxx: Vec2) -> (Matrix2<f64>, Matrix2<f64>) {
    let s = rx.norm_squared();
    let h = inverse_power(s, n);
    let c = cross(rx, rxx);
    let nf = n as f64;
    let grad_h = rx * (-nf * h / s);
    let a = Vec2::new(rxx.y, -rxx.x);
    let b = perp(rx);
    let hess_h = (rx * rx.transpose() * ((nf + 2.0) / (s * s)) - Matrix2::identity() / s) * (nf * h);
    let h11 = a * grad_h.transpose() + grad_h * a.transpose() + hess_h * c;
    // ∂²c/∂r′∂r″ = [[0, 1], [−1, 0]]
    let c12 = Matrix2::new(0.0, 1.0, -1.0, 0.0);
    (h11, c12 * h + grad_h * b.transpose())
}

#[derive(Clone, Debug)]
struct AxialPoint {
    weight: f64,
    sx: [f64; 4],
    reference: f64,
}

#[derive(Clone, Debug)]
struct BendingPoint {
    weight: f64,
    sx: [f64; 4],
    sxx: [f64; 4],
    reference: f64,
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

/// Result of one element evaluation: generalized elastic (+ damping) force and, on request,
/// its derivatives ∂Q/∂e (tangent stiffness) and ∂Q/∂ė (damping matrix).
#[derive(Clone, Debug, Default)]
pub struct ElementForces {
    /// Generalized force Q = ∂U/∂e plus damping (N on positions, N·m on slopes).
    pub force: Vec8,
    /// Tangent stiffness ∂Q/∂e; filled only when the tangent is requested.
    pub stiffness: Mat8,
    /// Damping matrix ∂Q/∂ė; filled only when the tangent is requested.
    pub damping: Mat8,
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
    axial: Vec<AxialPoint>,
    bending: Vec<BendingPoint>,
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
    /// Element of length `length` whose reference (stress-free) coordinates are `reference`.
    pub fn new(
        length: f64,
        properties: BeamProperties,
        strain: AxialStrain,
        curvature: CurvatureMeasure,
        integration: BeamIntegration,
        reference: &Vec8,
    ) -> Self {
        let mut el = AncfBeam2d {
            length,
            properties,
            strain,
            curvature,
            reference: *reference,
            axial: Vec::new(),
            bending: Vec::new(),
        };
        let (p, w) = gauss_legendre_unit(integration.axial_points);
        el.axial = p
            .iter()
            .zip(w)
            .map(|(&xi, &w)| {
                let sh = HermiteShape::at(xi, length);
                AxialPoint {
                    weight: w * length,
                    sx: sh.sx,
                    reference: axial_strain(strain, sh.slope(reference)).0 - properties.prestrain,
                }
            })
            .collect();
        let (p, w) = gauss_legendre_unit(integration.bending_points);
        let n = curvature.exponent();
        el.bending = p
            .iter()
            .zip(w)
            .map(|(&xi, &w)| {
                let sh = HermiteShape::at(xi, length);
                BendingPoint {
                    weight: w * length,
                    sx: sh.sx,
                    sxx: sh.sxx,
                    reference: self::curvature(n, sh.slope(reference), sh.second_derivative(reference)).0,
                }
            })
            .collect();
        el
    }

    /// Consistent mass matrix M = ∫ ρA Sᵀ S dx (exact).
    pub fn mass_matrix(&self) -> Mat8 {
        let l = self.length;
        let m4 = nalgebra::Matrix4::new(
            156.0,
            22.0 * l,
            54.0,
            -13.0 * l,
            22.0 * l,
            4.0 * l * l,
            13.0 * l,
            -3.0 * l * l,
            54.0,
            13.0 * l,
            156.0,
            -22.0 * l,
            -13.0 * l,
            -3.0 * l * l,
            -22.0 * l,
            4.0 * l * l,
        ) * (self.properties.mass_per_length * l / 420.0);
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
        let l = self.length;
        let c = [0.5 * l, l * l / 12.0, 0.5 * l, -l * l / 12.0];
        let mut q = Vec8::zeros();
        scatter_gradient(&mut q, &c, w, 1.0);
        q
    }

    /// Strain energy U = ½ ∫ EA (ε − ε₀)² + EI (κ − κ₀)² dx [J].
    pub fn strain_energy(&self, e: &Vec8) -> f64 {
        let p = &self.properties;
        let n = self.curvature.exponent();
        let mut u = 0.0;
        for ap in &self.axial {
            let rx = HermiteShape::combine(&ap.sx, e);
            let de = axial_strain(self.strain, rx).0 - ap.reference;
            u += 0.5 * ap.weight * p.axial_stiffness * de * de;
        }
        for bp in &self.bending {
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
        for ap in &self.axial {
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
        for bp in &self.bending {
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

/// Curvature used for stress recovery (paper Eq. 16 and 17).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema, Default)]
#[serde(rename_all = "snake_case")]
pub enum StressCurvature {
    /// κ = (r′ × r″)/|r′|³, the curvature of the deformed centre line, exact for any stretch
    /// (the beam's `geometric` curvature measure).
    #[default]
    #[serde(alias = "exact")]
    Geometric,
    /// κ ≈ ±|r″| with the sign of r′ × r″, valid for small axial strain only (Eq. 17).
    SmallStrain,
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

/// Axial strain ε and curvature κ of a centre line with slope r′ and second derivative r″.
pub fn strain_measures(strain: AxialStrain, curv: CurvatureMeasure, rx: Vec2, rxx: Vec2) -> CentreLineStrain {
    CentreLineStrain {
        axial: axial_strain(strain, rx).0,
        curvature: curvature(curv.exponent(), rx, rxx).0,
    }
}

#[cfg(test)]
mod tests;
