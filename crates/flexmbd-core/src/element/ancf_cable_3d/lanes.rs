//! The spatial cable's batched kernel ([`crate::element::lanes`]): its bending terms, for cables
//! whose stress-free shape is straight (k₀ = 0: the energy ½ EI |b|², smooth everywhere; a curved
//! one is evaluated element by element). With r″ = S″ e, s = r′·r′, h = s^(−n/2), c = r′ × r″,
//! b = c h and ∇h = dh r′, dh = −n h/s, the Jacobian J_b = ∂b/∂(r′, r″) acts as
//! J_b (ṙ′, ṙ″) = h (ṙ′ × r″ + r′ × ṙ″) + c dh (r′·ṙ′) and J_bᵀ w = (h (r″ × w) + dh (c·w) r′,
//! h (w × r′)). The moment w = w EI (b + β ḃ) adds S′ᵢ (J_bᵀ w)₁ + S″ᵢ (J_bᵀ w)₂, and the tangent
//! Bᵀ A B with A = m w EI J_bᵀ J_b + c_K ∇²(u·b), u = w EI b, where ∇²(u·b) has the blocks
//! ∂²/∂r′² = (r″ × u) ∇hᵀ + ∇h (r″ × u)ᵀ + (u·c) dh (I − (n + 2) r′r′ᵀ/s),
//! ∂²/∂r′∂r″ = −h [u]× + ∇h (u × r′)ᵀ and ∂²/∂r″² = 0 (see `curvature_hessian`).

use super::AncfCable3d;
use crate::element::ancf_beam_2d::BeamProperties;
use crate::element::gauss_points::GaussPoints;
use crate::element::lanes::{self, add_bt_a_b, combine, dot, scatter, BendingLanes, Group, LaneKernel, Lanes};
use crate::element::strain_measure::{AxialStrain, CurvatureMeasure};

/// The Gauss-point data of a spatial beam's elements, lane by lane.
pub type CableLanes = lanes::ElementLanes<AncfCable3d, 12>;

/// a × b.
#[inline(always)]
fn cross<S: Lanes>(s: S, a: &[S::V; 3], b: &[S::V; 3]) -> [S::V; 3] {
    core::array::from_fn(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        s.sub(s.mul(a[j], b[k]), s.mul(a[k], b[j]))
    })
}

/// The curvature vector b = c h at a bending point: r′, r″, c = r′ × r″, h = s^(−n/2) with
/// s = r′·r′, 1/s and dh = −n h/s.
struct BendingTerms<V> {
    r: [V; 3],
    q: [V; 3],
    c: [V; 3],
    h: V,
    inv: V,
    dh: V,
}

impl<V: Copy> BendingTerms<V> {
    /// The terms of the point `p` for coordinates e and the curvature exponent n.
    #[inline(always)]
    fn new<S: Lanes<V = V>>(s: S, exponent: i32, p: &BendingLanes, e: &[V; 12]) -> Self {
        let r = combine::<S, 3, 12>(s, &p.sx, e);
        let q = combine::<S, 3, 12>(s, &p.sxx, e);
        let inv = s.div(s.splat(1.0), dot(s, &r, &r));
        let h = if exponent == 2 { inv } else { s.mul(inv, s.sqrt(inv)) };
        let dh = s.mul(s.splat(-f64::from(exponent)), s.mul(h, inv));
        BendingTerms {
            c: cross(s, &r, &q),
            r,
            q,
            h,
            inv,
            dh,
        }
    }

    /// b = c h.
    #[inline(always)]
    fn curvature<S: Lanes<V = V>>(&self, s: S) -> [V; 3] {
        self.c.map(|c| s.mul(c, self.h))
    }

    /// J_bᵀ w as its parts on r′ and r″.
    #[inline(always)]
    fn transposed_product<S: Lanes<V = V>>(&self, s: S, w: &[V; 3]) -> ([V; 3], [V; 3]) {
        let cw = s.mul(self.dh, dot(s, &self.c, w));
        let qw = cross(s, &self.q, w);
        let wr = cross(s, w, &self.r);
        (
            core::array::from_fn(|i| s.mul_add(self.h, qw[i], s.mul(cw, self.r[i]))),
            wr.map(|x| s.mul(self.h, x)),
        )
    }

    /// J_b as its 3 × 6 entries: h ∂c/∂r′ + c ∇hᵀ with ∂c/∂r′ = −[r″]×, and h [r′]×.
    #[inline(always)]
    fn jacobian<S: Lanes<V = V>>(&self, s: S) -> [[V; 6]; 3] {
        let zero = s.splat(0.0);
        let skew = |a: &[V; 3], f: V| -> [[V; 3]; 3] {
            let [x, y, z] = a.map(|a| s.mul(f, a));
            let neg = |v: V| s.sub(zero, v);
            [[zero, neg(z), y], [z, zero, neg(x)], [neg(y), x, zero]]
        };
        let (q, r) = (skew(&self.q, s.sub(zero, self.h)), skew(&self.r, self.h));
        let ch = self.c.map(|c| s.mul(c, self.dh));
        core::array::from_fn(|i| {
            core::array::from_fn(|j| {
                if j < 3 {
                    s.mul_add(ch[i], self.r[j], q[i][j])
                } else {
                    r[i][j - 3]
                }
            })
        })
    }
}

impl LaneKernel<12> for AncfCable3d {
    fn lane_data(&self) -> (&GaussPoints, &BeamProperties, AxialStrain, CurvatureMeasure) {
        (&self.points, &self.properties, self.strain, self.curvature)
    }

    /// A straight stress-free shape at every bending point.
    fn batched(&self) -> bool {
        self.points.bending.iter().all(|p| p.reference == 0.0)
    }

    #[inline(always)]
    fn group_forces<S: Lanes>(
        lanes: &CableLanes,
        s: S,
        group: &Group<'_, 12>,
        e: &[S::V; 12],
        damping: Option<&(S::V, [S::V; 12])>,
    ) -> [S::V; 12] {
        let mut f = [s.splat(0.0); 12];
        lanes.add_axial_forces::<S, 3>(s, group.axial, e, damping, &mut f);
        for p in group.bending {
            let b = BendingTerms::new(s, lanes.exponent, p, e);
            let stiffness = s.load(&p.stiffness);
            let mut moment = b.curvature(s).map(|x| s.mul(stiffness, x));
            if let Some((beta, e_dot)) = damping {
                let rx_dot = combine::<S, 3, 12>(s, &p.sx, e_dot);
                let rxx_dot = combine::<S, 3, 12>(s, &p.sxx, e_dot);
                let (a, c) = (cross(s, &rx_dot, &b.q), cross(s, &b.r, &rxx_dot));
                let stretch = s.mul(b.dh, dot(s, &b.r, &rx_dot));
                let damping = s.mul(*beta, stiffness);
                for i in 0..3 {
                    let rate = s.mul_add(b.h, s.add(a[i], c[i]), s.mul(b.c[i], stretch));
                    moment[i] = s.mul_add(damping, rate, moment[i]);
                }
            }
            let (g1, g2) = b.transposed_product(s, &moment);
            scatter(s, &mut f, &p.sx, &g1);
            scatter(s, &mut f, &p.sxx, &g2);
        }
        f
    }

    #[inline(always)]
    fn group_tangent<S: Lanes>(
        lanes: &CableLanes,
        s: S,
        group: &Group<'_, 12>,
        e: &[S::V; 12],
        m: S::V,
        ck: S::V,
    ) -> [[S::V; 12]; 12] {
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        let mut k = [[zero; 12]; 12];
        lanes.add_axial_tangent::<S, 3>(s, group.axial, e, m, ck, &mut k);
        let n2 = f64::from(lanes.exponent + 2);
        for p in group.bending {
            let b = BendingTerms::new(s, lanes.exponent, p, e);
            let stiffness = s.load(&p.stiffness);
            let material = s.mul(m, stiffness);
            let u = b.curvature(s).map(|x| s.mul(s.mul(ck, stiffness), x));
            let jac = b.jacobian(s);
            // ∇²(u·b): ∇h = dh r′, ∇_{r′}(u·c) = r″ × u, ∇_{r″}(u·c) = u × r′
            let grad_h = b.r.map(|x| s.mul(b.dh, x));
            let (g1, g2) = (cross(s, &b.q, &u), cross(s, &u, &b.r));
            let uc = s.mul(b.dh, dot(s, &u, &b.c));
            let rr = s.mul(s.splat(n2), b.inv);
            let [ux, uy, uz] = u.map(|x| s.mul(b.h, x));
            // −h [u]×
            let mixed = [
                [zero, uz, s.sub(zero, uy)],
                [s.sub(zero, uz), zero, ux],
                [uy, s.sub(zero, ux), zero],
            ];
            let hessian = |i: usize, j: usize| -> S::V {
                match (i < 3, j < 3) {
                    (true, true) => {
                        let identity = if i == j { one } else { zero };
                        let hh = s.sub(identity, s.mul(rr, s.mul(b.r[i], b.r[j])));
                        s.mul_add(uc, hh, s.mul_add(g1[i], grad_h[j], s.mul(grad_h[i], g1[j])))
                    }
                    (true, false) => s.mul_add(grad_h[i], g2[j - 3], mixed[i][j - 3]),
                    (false, true) => s.mul_add(grad_h[j], g2[i - 3], mixed[j][i - 3]),
                    (false, false) => zero,
                }
            };
            let a: [[S::V; 6]; 6] = core::array::from_fn(|i| {
                core::array::from_fn(|j| {
                    let jtj = s.mul_add(
                        jac[0][i],
                        jac[0][j],
                        s.mul_add(jac[1][i], jac[1][j], s.mul(jac[2][i], jac[2][j])),
                    );
                    s.mul_add(material, jtj, hessian(i, j))
                })
            });
            add_bt_a_b::<S, 3, 6, 12>(s, p, &a, &mut k);
        }
        k
    }
}
