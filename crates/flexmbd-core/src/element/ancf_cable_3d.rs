//! Spatial gradient-deficient ANCF cable element (Euler–Bernoulli, as Exudyn's `ObjectANCFCable`).
//!
//! Nodal coordinates in the global frame, e = [r_A, r′_A, r_B, r′_B] ∈ R¹² (four 3-vectors),
//! position r(x) = Σ_i S_i(x) e_i with the cubic Hermite functions of [`HermiteShape`] (ξ = x/l)
//! S1 = 1 − 3ξ² + 2ξ³, S2 = l(ξ − 2ξ² + ξ³), S3 = 3ξ² − 2ξ³, S4 = l(−ξ² + ξ³).
//!
//! Elastic line energy (Gerstmayr & Irschik 2008, J. Sound Vib. 318), SI units throughout:
//! U = ½ ∫ EA (ε − ε₀)² dx + ½ ∫ EI (k − k₀)² dx, with ε = |r′| − 1 (or Green ½(r′·r′ − 1)),
//! the curvature vector b = (r′ × r″)/|r′|ⁿ, n = 2 (material) or 3 (geometric curvature),
//! k = |b|, and ε₀ (less the prestrain) and k₀ the values of the reference shape at each Gauss
//! point. The axial and bending terms are integrated with separate Gauss rules.
//!
//! With k₀ = 0 the bending energy is ½ EI |b|², smooth everywhere. With k₀ > 0 it is
//! ½ EI (|b| − k₀)², the energy of a section that turns freely about the tangent so that its
//! reference curvature lies along the current one; it has a cone point at b = 0, where the
//! element is treated as straight (|b| < 1e-12 k₀: the k₀ term's gradient is taken as 0).
//!
//! The element has no torsional stiffness: a torque about the tangent cannot be carried (a
//! harness twisted by a wrist joint needs an element with torsional coordinates).

use super::ancf_beam_2d::{BeamIntegration, BeamProperties, ElementForces};
use super::gauss_points::GaussPoints;
use super::hermite::HermiteShape;
use super::strain_measure::{
    axial_strain, axial_strain_hessian, inverse_power, AxialStrain, CurvatureMeasure, StressCurvature,
};
use nalgebra::{Matrix3, SMatrix, SVector};
use std::ops::AddAssign;

pub use crate::math::{Mat12, Vec12, Vec3};

type Vec6 = SVector<f64, 6>;
type Mat6 = SMatrix<f64, 6, 6>;
/// J_b = ∂b/∂(r′, r″).
type Jacobian = SMatrix<f64, 3, 6>;

/// Result of one evaluation of a spatial cable element.
pub type CableForces = ElementForces<12>;

/// One spatial ANCF cable element with its reference state.
#[derive(Clone, Debug)]
pub struct AncfCable3d {
    /// Undeformed length l [m].
    pub length: f64,
    /// Section stiffness, mass and damping.
    pub properties: BeamProperties,
    /// Axial strain measure.
    pub strain: AxialStrain,
    /// Curvature measure of the bending energy.
    pub curvature: CurvatureMeasure,
    /// Reference (stress-free) nodal coordinates.
    pub reference: Vec12,
    points: GaussPoints,
}

/// Σ_i w_i e_i for scalar weights w and the four nodal 3-vectors of e.
#[inline]
fn combine(w: &[f64; 4], e: &Vec12) -> Vec3 {
    (0..4).fold(Vec3::zeros(), |acc, i| acc + e.fixed_rows::<3>(3 * i) * w[i])
}

/// (r′, r″) = B e with B = [S′ ⊗ I₃; S″ ⊗ I₃] at one point, as a 6-vector.
fn slopes(sx: &[f64; 4], sxx: &[f64; 4], e: &Vec12) -> Vec6 {
    let mut z = Vec6::zeros();
    z.fixed_rows_mut::<3>(0).copy_from(&combine(sx, e));
    z.fixed_rows_mut::<3>(3).copy_from(&combine(sxx, e));
    z
}

/// f += Bᵀ g for a 6-vector g over (r′, r″): f_i += S′_i g₁ + S″_i g₂ on each nodal vector i.
fn add_bt_g(f: &mut Vec12, sx: &[f64; 4], sxx: &[f64; 4], g: &Vec6) {
    let (g1, g2) = (g.fixed_rows::<3>(0), g.fixed_rows::<3>(3));
    for i in 0..4 {
        let mut rows = f.fixed_rows_mut::<3>(3 * i);
        rows += g1 * sx[i] + g2 * sxx[i];
    }
}

/// M += Bᵀ H B for a 6×6 H over (r′, r″): the 3×3 block (i, j) gains
/// S′_i S′_j H₁₁ + S′_i S″_j H₁₂ + S″_i S′_j H₂₁ + S″_i S″_j H₂₂.
fn add_bt_h_b(m: &mut Mat12, sx: &[f64; 4], sxx: &[f64; 4], h: &Mat6) {
    let (h11, h12) = (h.fixed_view::<3, 3>(0, 0), h.fixed_view::<3, 3>(0, 3));
    let (h21, h22) = (h.fixed_view::<3, 3>(3, 0), h.fixed_view::<3, 3>(3, 3));
    for i in 0..4 {
        for j in 0..4 {
            let block =
                h11 * (sx[i] * sx[j]) + h12 * (sx[i] * sxx[j]) + h21 * (sxx[i] * sx[j]) + h22 * (sxx[i] * sxx[j]);
            m.fixed_view_mut::<3, 3>(3 * i, 3 * j).add_assign(&block);
        }
    }
}

/// b = c h with c = r′ × r″, h = |r′|⁻ⁿ, and J_b = [h ∂c/∂r′ + c ∇hᵀ, h ∂c/∂r″], where
/// ∂c/∂r′ = −[r″]×, ∂c/∂r″ = [r′]×, ∇h = −n h r′/s, s = r′·r′.
fn curvature_vector(n: i32, rx: Vec3, rxx: Vec3) -> (Vec3, Jacobian) {
    let s = rx.norm_squared();
    let h = inverse_power(s, n);
    let c = rx.cross(&rxx);
    let grad_h = rx * (-(n as f64) * h / s);
    let mut jac = Jacobian::zeros();
    jac.fixed_view_mut::<3, 3>(0, 0)
        .copy_from(&(rxx.cross_matrix() * (-h) + c * grad_h.transpose()));
    jac.fixed_view_mut::<3, 3>(0, 3).copy_from(&(rx.cross_matrix() * h));
    (c * h, jac)
}

/// Hessian ∇²(w·b) w.r.t. (r′, r″) for a fixed weight vector w:
/// h ∇²(w·c) + ∇(w·c) ∇hᵀ + ∇h ∇(w·c)ᵀ + (w·c) ∇²h, with ∇_{r′}(w·c) = r″ × w,
/// ∇_{r″}(w·c) = w × r′, ∂²(w·c)/∂r′∂r″ = −[w]×, ∇²h = n h ((n + 2) r′r′ᵀ/s² − I/s).
fn curvature_hessian(n: i32, rx: Vec3, rxx: Vec3, w: Vec3) -> Mat6 {
    let s = rx.norm_squared();
    let h = inverse_power(s, n);
    let nf = n as f64;
    let wc = w.dot(&rx.cross(&rxx));
    let mut grad_wc = Vec6::zeros();
    grad_wc.fixed_rows_mut::<3>(0).copy_from(&rxx.cross(&w));
    grad_wc.fixed_rows_mut::<3>(3).copy_from(&w.cross(&rx));
    let mut grad_h = Vec6::zeros();
    grad_h.fixed_rows_mut::<3>(0).copy_from(&(rx * (-nf * h / s)));
    let hess_h = (rx * rx.transpose() * ((nf + 2.0) / (s * s)) - Matrix3::identity() / s) * (nf * h);
    let mixed = w.cross_matrix() * (-h);
    let mut out = grad_wc * grad_h.transpose() + grad_h * grad_wc.transpose();
    out.fixed_view_mut::<3, 3>(0, 0).add_assign(&(hess_h * wc));
    out.fixed_view_mut::<3, 3>(0, 3).add_assign(&mixed);
    out.fixed_view_mut::<3, 3>(3, 0).add_assign(&mixed.transpose());
    out
}

impl AncfCable3d {
    /// Element of length `length` [m] whose reference (stress-free) coordinates are `reference`:
    /// ε₀ = ε(reference) − ε_p at each axial Gauss point, k₀ = |b(reference)| at each bending one.
    pub fn new(
        length: f64,
        properties: BeamProperties,
        strain: AxialStrain,
        curvature: CurvatureMeasure,
        integration: BeamIntegration,
        reference: &Vec12,
    ) -> Self {
        let n = curvature.exponent();
        let points = GaussPoints::new(
            length,
            integration,
            |sx| axial_strain(strain, combine(sx, reference)).0 - properties.prestrain,
            |sx, sxx| {
                curvature_vector(n, combine(sx, reference), combine(sxx, reference))
                    .0
                    .norm()
            },
        );
        AncfCable3d {
            length,
            properties,
            strain,
            curvature,
            reference: *reference,
            points,
        }
    }

    /// The element placed in the start shape `start` (nodal coordinates), which may differ from
    /// its stress-free reference shape: a straight cable installed bent.
    pub fn starting_from(mut self, start: &Vec12) -> Self {
        let (n, strain, prestrain) = (self.curvature.exponent(), self.strain, self.properties.prestrain);
        self.points.start_at(
            |sx| axial_strain(strain, combine(sx, start)).0 - prestrain,
            |sx, sxx| curvature_vector(n, combine(sx, start), combine(sxx, start)).0.norm(),
        );
        self
    }

    /// Whether the start shape differs from the stress-free shape (ε₀ or k₀ at a Gauss point).
    pub fn is_formed(&self) -> bool {
        self.points.is_formed()
    }

    /// The element whose stress-free state lies the share `s` ∈ [0, 1] of the way from its start
    /// shape to its reference shape, ε₀ and k₀ blended at each Gauss point (see
    /// [`crate::element::ancf_beam_2d::AncfBeam2d::formed`]).
    pub fn formed(&self, s: f64) -> Self {
        AncfCable3d {
            points: self.points.formed(s),
            ..self.clone()
        }
    }

    /// Consistent mass matrix M = ∫ ρA Sᵀ S dx (exact): ρA l/420 × the 4×4 Hermite matrix ⊗ I₃.
    pub fn mass_matrix(&self) -> Mat12 {
        let m4 = HermiteShape::mass_block(self.length, self.properties.mass_per_length);
        let mut m = Mat12::zeros();
        for i in 0..4 {
            for j in 0..4 {
                for k in 0..3 {
                    m[(3 * i + k, 3 * j + k)] = m4[(i, j)];
                }
            }
        }
        m
    }

    /// The generalized force ∫ Sᵀ w dx of a uniform load w [N/m] on an element of length `l` [m]:
    /// [l/2, l²/12, l/2, −l²/12] ⊗ w.
    pub fn uniform_load(l: f64, w: Vec3) -> Vec12 {
        let c = HermiteShape::load_weights(l);
        let mut q = Vec12::zeros();
        for i in 0..4 {
            q.fixed_rows_mut::<3>(3 * i).copy_from(&(w * c[i]));
        }
        q
    }

    /// Strain energy U = ½ ∫ EA (ε − ε₀)² dx + ½ ∫ EI (|b| − k₀)² dx [J].
    pub fn strain_energy(&self, e: &Vec12) -> f64 {
        let p = &self.properties;
        let n = self.curvature.exponent();
        let mut u = 0.0;
        for ap in &self.points.axial {
            let de = axial_strain(self.strain, combine(&ap.sx, e)).0 - ap.reference;
            u += 0.5 * ap.weight * p.axial_stiffness * de * de;
        }
        for bp in &self.points.bending {
            let b = curvature_vector(n, combine(&bp.sx, e), combine(&bp.sxx, e)).0;
            let dk = if bp.reference == 0.0 {
                b.norm_squared()
            } else {
                (b.norm() - bp.reference).powi(2)
            };
            u += 0.5 * bp.weight * p.bending_stiffness * dk;
        }
        u
    }

    /// Elastic plus Kelvin–Voigt damping force
    /// Q = ∂U/∂e + β ∫ EA ε̇ ∂ε/∂e dx + β ∫ EI J_bᵀ ḃ dx, ḃ = J_b ż (ż the rates of r′, r″).
    /// With `tangent`, also ∂Q/∂e (the damping's dependence on e is not linearized) and
    /// ∂Q/∂ė = β ∫ (EA ∇ε ∇εᵀ + EI J_bᵀ J_b) dx.
    pub fn evaluate(&self, e: &Vec12, e_dot: &Vec12, tangent: bool, out: &mut CableForces) {
        let p = &self.properties;
        let beta = p.damping_beta;
        let damped = beta != 0.0;
        out.force.fill(0.0);
        if tangent {
            out.stiffness.fill(0.0);
            out.damping.fill(0.0);
        }
        for ap in &self.points.axial {
            let rx = combine(&ap.sx, e);
            let (eps, g) = axial_strain(self.strain, rx);
            let wea = ap.weight * p.axial_stiffness;
            let mut stress = wea * (eps - ap.reference);
            if damped {
                stress += beta * wea * g.dot(&combine(&ap.sx, e_dot));
            }
            for i in 0..4 {
                let mut rows = out.force.fixed_rows_mut::<3>(3 * i);
                rows += g * (stress * ap.sx[i]);
            }
            if tangent {
                let ggt = g * g.transpose() * wea;
                let hk = ggt + axial_strain_hessian(self.strain, rx) * (wea * (eps - ap.reference));
                for i in 0..4 {
                    for j in 0..4 {
                        let f = ap.sx[i] * ap.sx[j];
                        out.stiffness.fixed_view_mut::<3, 3>(3 * i, 3 * j).add_assign(&(hk * f));
                        if damped {
                            out.damping
                                .fixed_view_mut::<3, 3>(3 * i, 3 * j)
                                .add_assign(&(ggt * (f * beta)));
                        }
                    }
                }
            }
        }
        let n = self.curvature.exponent();
        for bp in &self.points.bending {
            let (rx, rxx) = (combine(&bp.sx, e), combine(&bp.sxx, e));
            let (b, jac) = curvature_vector(n, rx, rxx);
            let wei = bp.weight * p.bending_stiffness;
            let k = b.norm();
            let k0 = bp.reference;
            // factor 1 − k₀/|b| of J_bᵀ b; at the cone point b ≈ 0 of a curved reference: straight
            let cone = k0 > 0.0 && k < 1e-12 * k0;
            let factor = if k0 == 0.0 || cone { 1.0 } else { 1.0 - k0 / k };
            let mut moment = b * (wei * factor);
            if damped {
                moment += jac * slopes(&bp.sx, &bp.sxx, e_dot) * (beta * wei);
            }
            add_bt_g(&mut out.force, &bp.sx, &bp.sxx, &(jac.transpose() * moment));
            if tangent {
                let jtj = jac.transpose() * jac;
                let mut h = jtj * (wei * factor) + curvature_hessian(n, rx, rxx, b * (wei * factor));
                if k0 > 0.0 && !cone {
                    let jb = jac.transpose() * b;
                    h += jb * jb.transpose() * (wei * k0 / (k * k * k));
                }
                add_bt_h_b(&mut out.stiffness, &bp.sx, &bp.sxx, &h);
                if damped {
                    add_bt_h_b(&mut out.damping, &bp.sx, &bp.sxx, &(jtj * (beta * wei)));
                }
            }
        }
    }

    /// Axial strain ε and curvature vector b = (r′ × r″)/|r′|ⁿ [1/m] at ξ ∈ [0, 1] for coordinates e.
    pub fn centre_line_strain(&self, e: &Vec12, xi: f64) -> (f64, Vec3) {
        let sh = HermiteShape::at(xi, self.length);
        let rx = combine(&sh.sx, e);
        let b = curvature_vector(self.curvature.exponent(), rx, combine(&sh.sxx, e)).0;
        (axial_strain(self.strain, rx).0, b)
    }

    /// Deformation of the section at ξ relative to its stress-free state: ε − ε₀ + ε_p with the
    /// element's axial strain measure, and the bending vector (1 − k₀/|b|)·b, of length |b| − k₀
    /// along b, with the stress-recovery curvature `kind` (b = (r′ × r″)/|r′|³, or |r″| along
    /// r′ × r″). A fibre at ρ in the section (ρ ⟂ t = r′/|r′|) carries
    /// σ = E(ε − ε₀ + ε_p) − E ((1 − k₀/|b|) b × t)·ρ [Pa], ρ [m], the bending vector in 1/m; in
    /// the plane this is the planar beam's σ = Eε − E(κ − κ₀)y where κ has the sign of κ₀ (the
    /// cable cannot tell a bend from its mirror image: its section turns freely). At b = 0 the
    /// bending vector is 0 (the cone point of a curved reference).
    pub fn section_deformation(&self, e: &Vec12, xi: f64, kind: StressCurvature) -> (f64, Vec3) {
        let sh = HermiteShape::at(xi, self.length);
        let measure = |e: &Vec12| {
            let (rx, rxx) = (combine(&sh.sx, e), combine(&sh.sxx, e));
            let b = match kind {
                StressCurvature::Geometric => curvature_vector(3, rx, rxx).0,
                StressCurvature::SmallStrain => rx.cross(&rxx).try_normalize(0.0).unwrap_or_default() * rxx.norm(),
            };
            (axial_strain(self.strain, rx).0, b)
        };
        let ((eps, b), (eps0, b0)) = (measure(e), measure(&self.reference));
        let (k, k0) = (b.norm(), b0.norm());
        let bending = if k0 == 0.0 || k == 0.0 { b } else { b * (1.0 - k0 / k) };
        (eps - eps0 + self.properties.prestrain, bending)
    }
}

pub mod lanes;

#[cfg(test)]
mod tests;
