//! The Gauss points of a beam or cable element's axial and bending terms, each with its
//! strain measure in the stress-free shape and in the start shape (a straight strip installed
//! bent starts away from its stress-free shape): built once, re-evaluated for a start shape, and
//! blended between the two for the forming path of a static solve.

use super::ancf_beam_2d::BeamIntegration;
use super::hermite::HermiteShape;
use crate::math::gauss_legendre_unit;

/// A Gauss point of the axial term: ε₀ − ε_p of the stress-free shape there, and of the start
/// shape.
#[derive(Clone, Debug)]
pub struct AxialPoint {
    /// Gauss weight times the element length [m].
    pub weight: f64,
    /// dS/dx there.
    pub sx: [f64; 4],
    /// ε₀ − ε_p of the stress-free shape.
    pub reference: f64,
    /// ε − ε_p of the start shape.
    pub start: f64,
}

/// A Gauss point of the bending term: the curvature measure of the stress-free shape there, and
/// of the start shape.
#[derive(Clone, Debug)]
pub struct BendingPoint {
    /// Gauss weight times the element length [m].
    pub weight: f64,
    /// dS/dx and d²S/dx² there.
    pub sx: [f64; 4],
    pub sxx: [f64; 4],
    /// The curvature measure of the stress-free shape [1/m].
    pub reference: f64,
    /// The curvature measure of the start shape [1/m].
    pub start: f64,
}

/// The axial and bending Gauss points of one element.
#[derive(Clone, Debug)]
pub struct GaussPoints {
    pub axial: Vec<AxialPoint>,
    pub bending: Vec<BendingPoint>,
}

impl GaussPoints {
    /// The points of `integration`'s rules on an element of length `length` [m], with the
    /// stress-free measures `axial(S′)` and `bending(S′, S″)` of the reference shape, which is
    /// also the start shape.
    pub fn new(
        length: f64,
        integration: BeamIntegration,
        axial: impl Fn(&[f64; 4]) -> f64,
        bending: impl Fn(&[f64; 4], &[f64; 4]) -> f64,
    ) -> Self {
        let points = |n| {
            let (p, w) = gauss_legendre_unit(n);
            p.iter()
                .zip(w)
                .map(move |(&xi, &w)| (w * length, HermiteShape::at(xi, length)))
        };
        GaussPoints {
            axial: points(integration.axial_points)
                .map(|(weight, sh)| {
                    let reference = axial(&sh.sx);
                    AxialPoint {
                        weight,
                        sx: sh.sx,
                        reference,
                        start: reference,
                    }
                })
                .collect(),
            bending: points(integration.bending_points)
                .map(|(weight, sh)| {
                    let reference = bending(&sh.sx, &sh.sxx);
                    BendingPoint {
                        weight,
                        sx: sh.sx,
                        sxx: sh.sxx,
                        reference,
                        start: reference,
                    }
                })
                .collect(),
        }
    }

    /// The start shape's measures `axial(S′)` and `bending(S′, S″)` at each point.
    pub fn start_at(&mut self, axial: impl Fn(&[f64; 4]) -> f64, bending: impl Fn(&[f64; 4], &[f64; 4]) -> f64) {
        for p in &mut self.axial {
            p.start = axial(&p.sx);
        }
        for p in &mut self.bending {
            p.start = bending(&p.sx, &p.sxx);
        }
    }

    /// Whether the start shape differs from the stress-free shape at a point.
    pub fn is_formed(&self) -> bool {
        self.axial.iter().any(|p| p.start != p.reference) || self.bending.iter().any(|p| p.start != p.reference)
    }

    /// The points whose stress-free measures lie the share `s` ∈ [0, 1] of the way from the start
    /// shape's to the reference shape's.
    pub fn formed(&self, s: f64) -> Self {
        let mut out = self.clone();
        for p in &mut out.axial {
            p.reference = p.start + s * (p.reference - p.start);
        }
        for p in &mut out.bending {
            p.reference = p.start + s * (p.reference - p.start);
        }
        out
    }
}
