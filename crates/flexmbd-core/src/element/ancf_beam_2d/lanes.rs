//! The planar beam's batched kernel ([`crate::element::lanes`]): its bending terms. With r″ = S″ e,
//! s = r′·r′, h = s^(−n/2) (n = 2 material, n = 3 geometric curvature), c = e_z·(r′ × r″) and
//! κ = c h, the gradients are ∂κ/∂r′ = h (r″_y, −r″_x) − n h c r′/s and ∂κ/∂r″ = h (−r′_y, r′_x);
//! the moment M = w EI (κ − κ₀ + β (∂κ/∂r′·ṙ′ + ∂κ/∂r″·ṙ″)) adds S′ᵢ M ∂κ/∂r′ + S″ᵢ M ∂κ/∂r″,
//! and the tangent Bᵀ w EI (m g gᵀ + c_K (κ − κ₀) ∂²κ/∂z²) B, g = ∂κ/∂z, z = (r′, r″) = B e.

use super::AncfBeam2d;
use crate::element::ancf_beam_2d::BeamProperties;
use crate::element::gauss_points::GaussPoints;
use crate::element::lanes::{self, add_bt_a_b, combine, scatter, BendingLanes, Group, LaneKernel, Lanes};
pub use crate::element::lanes::{Portable, LANES};
use crate::element::strain_measure::{AxialStrain, CurvatureMeasure};

/// The Gauss-point data of a planar beam's elements, lane by lane.
pub type ElementLanes = lanes::ElementLanes<AncfBeam2d, 8>;

impl LaneKernel<8> for AncfBeam2d {
    fn lane_data(&self) -> (&GaussPoints, &BeamProperties, AxialStrain, CurvatureMeasure) {
        (&self.points, &self.properties, self.strain, self.curvature)
    }

    #[inline(always)]
    fn group_forces<S: Lanes>(
        lanes: &ElementLanes,
        s: S,
        group: &Group<'_, 8>,
        e: &[S::V; 8],
        damping: Option<&(S::V, [S::V; 8])>,
    ) -> [S::V; 8] {
        let mut f = [s.splat(0.0); 8];
        lanes.add_axial_forces::<S, 2>(s, group.axial, e, damping, &mut f);
        for p in group.bending {
            let b = bending_terms(s, lanes.exponent, p, e);
            let g = b.g;
            let stiffness = s.load(&p.stiffness);
            let mut moment = s.mul(stiffness, s.sub(s.mul(b.c, b.h), s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let [vx, vy] = combine::<S, 2, 8>(s, &p.sx, e_dot);
                let [wx, wy] = combine::<S, 2, 8>(s, &p.sxx, e_dot);
                let rate = s.mul_add(g[0], vx, s.mul_add(g[1], vy, s.mul_add(g[2], wx, s.mul(g[3], wy))));
                moment = s.mul_add(s.mul(*beta, stiffness), rate, moment);
            }
            scatter(s, &mut f, &p.sx, &[s.mul(moment, g[0]), s.mul(moment, g[1])]);
            scatter(s, &mut f, &p.sxx, &[s.mul(moment, g[2]), s.mul(moment, g[3])]);
        }
        f
    }

    /// A bending point adds Bᵀ A B, A = w EI (m g gᵀ + c_K (κ − κ₀) H_κ), g = ∂κ/∂z,
    /// H_κ = ∂²κ/∂z².
    #[inline(always)]
    fn group_tangent<S: Lanes>(
        lanes: &ElementLanes,
        s: S,
        group: &Group<'_, 8>,
        e: &[S::V; 8],
        m: S::V,
        ck: S::V,
    ) -> [[S::V; 8]; 8] {
        let zero = s.splat(0.0);
        let one = s.splat(1.0);
        let mut k = [[zero; 8]; 8];
        lanes.add_axial_tangent::<S, 2>(s, group.axial, e, m, ck, &mut k);
        let n = f64::from(lanes.exponent);
        for p in group.bending {
            let b = bending_terms(s, lanes.exponent, p, e);
            let stiffness = s.load(&p.stiffness);
            let material = s.mul(m, stiffness);
            let geometric = s.mul(ck, s.mul(stiffness, s.sub(s.mul(b.c, b.h), s.load(&p.reference))));
            // ∂h/∂r′ = dh r′, ∂²h/∂r′² = dh (I − (n + 2) r′ r′ᵀ/s), ∂c/∂r′ = (r″_y, −r″_x) and
            // ∂c/∂r″ = (−r′_y, r′_x), ∂²c/∂r′∂r″ = [[0, 1], [−1, 0]]; then
            // ∂²κ/∂r′² = ∂c/∂r′ ∂h/∂r′ᵀ + ∂h/∂r′ ∂c/∂r′ᵀ + c ∂²h/∂r′²,
            // ∂²κ/∂r′∂r″ = h ∂²c/∂r′∂r″ + ∂h/∂r′ ∂c/∂r″ᵀ, ∂²κ/∂r″² = 0
            let [rx, ry] = b.r;
            let dc = [b.q[1], s.sub(zero, b.q[0])];
            let db = [s.sub(zero, ry), rx];
            let dh = [s.mul(rx, b.dh), s.mul(ry, b.dh)];
            let n2 = s.mul(s.splat(n + 2.0), b.inv);
            let cdh = s.mul(b.c, b.dh);
            let mut hessian = [[zero; 4]; 4];
            for r in 0..2 {
                for c in 0..2 {
                    let identity = if r == c { one } else { zero };
                    let hh = s.sub(identity, s.mul(n2, s.mul(b.r[r], b.r[c])));
                    hessian[r][c] = s.mul_add(cdh, hh, s.mul_add(dc[r], dh[c], s.mul(dh[r], dc[c])));
                }
            }
            let minus_h = s.sub(zero, b.h);
            let h12 = [
                [s.mul(dh[0], db[0]), s.mul_add(dh[0], db[1], b.h)],
                [s.mul_add(dh[1], db[0], minus_h), s.mul(dh[1], db[1])],
            ];
            for r in 0..2 {
                for c in 0..2 {
                    hessian[r][2 + c] = h12[r][c];
                    hessian[2 + c][r] = h12[r][c];
                }
            }
            let a: [[S::V; 4]; 4] = core::array::from_fn(|r| {
                core::array::from_fn(|c| s.mul_add(material, s.mul(b.g[r], b.g[c]), s.mul(geometric, hessian[r][c])))
            });
            add_bt_a_b::<S, 2, 4, 8>(s, p, &a, &mut k);
        }
        k
    }
}

/// The curvature κ = c h at a bending point: r′, r″, c = e_z·(r′ × r″), h = s^(−n/2) with
/// s = r′·r′, 1/s, dh = −n h/s (so ∂h/∂r′ = dh r′) and g = ∂κ/∂(r′, r″).
struct BendingTerms<V> {
    r: [V; 2],
    q: [V; 2],
    c: V,
    h: V,
    inv: V,
    dh: V,
    g: [V; 4],
}

/// [`BendingTerms`] of the point `p` for coordinates e and the curvature exponent n.
#[inline(always)]
fn bending_terms<S: Lanes>(s: S, exponent: i32, p: &BendingLanes, e: &[S::V; 8]) -> BendingTerms<S::V> {
    let [rx, ry] = combine::<S, 2, 8>(s, &p.sx, e);
    let [qx, qy] = combine::<S, 2, 8>(s, &p.sxx, e);
    let stretch2 = s.mul_add(rx, rx, s.mul(ry, ry));
    let inv = s.div(s.splat(1.0), stretch2);
    let h = if exponent == 2 { inv } else { s.mul(inv, s.sqrt(inv)) };
    let c = s.sub(s.mul(rx, qy), s.mul(ry, qx));
    let dh = s.mul(s.splat(-f64::from(exponent)), s.mul(h, inv));
    // dh c, the factor of r′ in ∂κ/∂r′
    let dc = s.mul(dh, c);
    let g = [
        s.mul_add(qy, h, s.mul(rx, dc)),
        s.sub(s.mul(ry, dc), s.mul(qx, h)),
        s.mul(s.sub(s.splat(0.0), ry), h),
        s.mul(rx, h),
    ];
    BendingTerms {
        r: [rx, ry],
        q: [qx, qy],
        c,
        h,
        inv,
        dh,
        g,
    }
}
