//! The centre line's strain measures and their derivatives: axial strain ε (engineering or
//! Green) and curvature κ = e_z·(r′ × r″)/|r′|ⁿ (n = 2 material, n = 3 geometric), with their
//! gradients and Hessians with respect to r′ and r″ (Gerstmayr & Irschik 2008), and the curvature
//! of stress recovery (paper Eq. 16 and 17).

use crate::math::{cross, perp, Vec2};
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
    pub(super) fn exponent(self) -> i32 {
        match self {
            CurvatureMeasure::Material => 2,
            CurvatureMeasure::Geometric => 3,
        }
    }
}

/// Centre-line strain measures at one point of the element.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CentreLineStrain {
    /// Axial strain ε (definition per [`AxialStrain`]).
    pub axial: f64,
    /// Curvature κ [1/m] (definition per [`CurvatureMeasure`]).
    pub curvature: f64,
}

/// Axial strain and its gradient w.r.t. r′ (in the plane or in space).
#[inline]
pub(super) fn axial_strain<const D: usize>(kind: AxialStrain, rx: SVector<f64, D>) -> (f64, SVector<f64, D>) {
    match kind {
        AxialStrain::Engineering => {
            let g = rx.norm();
            (g - 1.0, rx / g)
        }
        AxialStrain::Green => (0.5 * (rx.norm_squared() - 1.0), rx),
    }
}

/// Hessian of the axial strain w.r.t. r′: (I − t tᵀ)/|r′| or I.
#[inline]
pub(super) fn axial_strain_hessian<const D: usize>(kind: AxialStrain, rx: SVector<f64, D>) -> SMatrix<f64, D, D> {
    match kind {
        AxialStrain::Engineering => {
            let g = rx.norm();
            let t = rx / g;
            (SMatrix::<f64, D, D>::identity() - t * t.transpose()) / g
        }
        AxialStrain::Green => SMatrix::<f64, D, D>::identity(),
    }
}

/// |r′|⁻ⁿ for n = 2 or 3.
#[inline]
pub(super) fn inverse_power(s: f64, n: i32) -> f64 {
    if n == 2 {
        1.0 / s
    } else {
        1.0 / (s * s.sqrt())
    }
}

/// κ = (r′ × r″)/|r′|ⁿ and its gradient w.r.t. z = (r′, r″).
#[inline]
pub(super) fn curvature(n: i32, rx: Vec2, rxx: Vec2) -> (f64, SVector<f64, 4>) {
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
pub(super) fn curvature_hessian(n: i32, rx: Vec2, rxx: Vec2) -> (Matrix2<f64>, Matrix2<f64>) {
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

/// Axial strain ε and curvature κ of a centre line with slope r′ and second derivative r″.
pub fn strain_measures(strain: AxialStrain, curv: CurvatureMeasure, rx: Vec2, rxx: Vec2) -> CentreLineStrain {
    CentreLineStrain {
        axial: axial_strain(strain, rx).0,
        curvature: curvature(curv.exponent(), rx, rxx).0,
    }
}
