//! The elastic and Kelvin–Voigt damping forces of [`LANES`] elements of a beam at once, one SIMD
//! lane per element, with the Gauss-point data of the elements stored lane by lane.
//!
//! The mechanics are those of [`AncfBeam2d::evaluate`]. At an axial Gauss point, with r′ = S′ e,
//! ε = |r′| − 1 and ∂ε/∂r′ = r′/|r′| (engineering) or ε = ½(r′·r′ − 1) and ∂ε/∂r′ = r′ (Green),
//! the axial force N = w EA (ε − ε₀ + β ∂ε/∂r′·ṙ′) adds S′ᵢ N ∂ε/∂r′ to node vector i of Q.
//! At a bending Gauss point, with r″ = S″ e, s = r′·r′, h = s^(−n/2) (n = 2 material, n = 3
//! geometric curvature), c = e_z·(r′ × r″) and κ = c h, the gradients are
//! ∂κ/∂r′ = h (r″_y, −r″_x) − n h c r′/s and ∂κ/∂r″ = h (−r′_y, r′_x); the moment
//! M = w EI (κ − κ₀ + β (∂κ/∂r′·ṙ′ + ∂κ/∂r″·ṙ″)) adds S′ᵢ M ∂κ/∂r′ + S″ᵢ M ∂κ/∂r″.
//! Fused multiply–adds round differently from the element's own products and sums, so the two
//! agree to round-off, not bit for bit.

use super::{AncfBeam2d, AxialStrain};

/// Elements evaluated together, one per lane of a 256-bit vector of f64.
pub const LANES: usize = 4;

/// One value per lane.
type Block = [f64; LANES];

/// The vector operations the kernel uses, on [`LANES`] values at once.
pub(super) trait Lanes: Copy {
    type V: Copy;
    fn splat(self, x: f64) -> Self::V;
    fn load(self, x: &Block) -> Self::V;
    fn store(self, x: Self::V) -> Block;
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    fn sqrt(self, a: Self::V) -> Self::V;
    /// a b + c.
    fn mul_add(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V;
}

/// AVX2 with FMA, four lanes in one register.
#[cfg(target_arch = "x86_64")]
impl Lanes for pulp::x86::V3 {
    type V = pulp::f64x4;
    #[inline(always)]
    fn splat(self, x: f64) -> Self::V {
        pulp::Simd::splat_f64s(self, x)
    }
    #[inline(always)]
    fn load(self, x: &Block) -> Self::V {
        pulp::cast(*x)
    }
    #[inline(always)]
    fn store(self, x: Self::V) -> Block {
        pulp::cast(x)
    }
    #[inline(always)]
    fn add(self, a: Self::V, b: Self::V) -> Self::V {
        pulp::Simd::add_f64s(self, a, b)
    }
    #[inline(always)]
    fn sub(self, a: Self::V, b: Self::V) -> Self::V {
        pulp::Simd::sub_f64s(self, a, b)
    }
    #[inline(always)]
    fn mul(self, a: Self::V, b: Self::V) -> Self::V {
        pulp::Simd::mul_f64s(self, a, b)
    }
    #[inline(always)]
    fn div(self, a: Self::V, b: Self::V) -> Self::V {
        pulp::Simd::div_f64s(self, a, b)
    }
    #[inline(always)]
    fn sqrt(self, a: Self::V) -> Self::V {
        pulp::Simd::sqrt_f64s(self, a)
    }
    #[inline(always)]
    fn mul_add(self, a: Self::V, b: Self::V, c: Self::V) -> Self::V {
        pulp::Simd::mul_add_f64s(self, a, b, c)
    }
}

/// Lane by lane in plain arithmetic, for processors without AVX2 and FMA.
#[derive(Clone, Copy, Debug)]
pub(super) struct Portable;

impl Lanes for Portable {
    type V = Block;
    #[inline(always)]
    fn splat(self, x: f64) -> Block {
        [x; LANES]
    }
    #[inline(always)]
    fn load(self, x: &Block) -> Block {
        *x
    }
    #[inline(always)]
    fn store(self, x: Block) -> Block {
        x
    }
    #[inline(always)]
    fn add(self, a: Block, b: Block) -> Block {
        core::array::from_fn(|i| a[i] + b[i])
    }
    #[inline(always)]
    fn sub(self, a: Block, b: Block) -> Block {
        core::array::from_fn(|i| a[i] - b[i])
    }
    #[inline(always)]
    fn mul(self, a: Block, b: Block) -> Block {
        core::array::from_fn(|i| a[i] * b[i])
    }
    #[inline(always)]
    fn div(self, a: Block, b: Block) -> Block {
        core::array::from_fn(|i| a[i] / b[i])
    }
    #[inline(always)]
    fn sqrt(self, a: Block) -> Block {
        core::array::from_fn(|i| a[i].sqrt())
    }
    #[inline(always)]
    fn mul_add(self, a: Block, b: Block, c: Block) -> Block {
        core::array::from_fn(|i| a[i] * b[i] + c[i])
    }
}

/// An axial Gauss point of [`LANES`] elements: w EA, ε₀ − ε_p and S′.
#[derive(Clone, Debug)]
struct AxialLanes {
    stiffness: Block,
    reference: Block,
    sx: [Block; 4],
}

/// A bending Gauss point of [`LANES`] elements: w EI, κ₀, S′ and S″.
#[derive(Clone, Debug)]
struct BendingLanes {
    stiffness: Block,
    reference: Block,
    sx: [Block; 4],
    sxx: [Block; 4],
}

/// The Gauss-point data of a beam's elements, [`LANES`] elements per group; the last group is
/// filled up with copies of the last element, whose forces are left out.
#[derive(Clone, Debug)]
pub struct ElementLanes {
    strain: AxialStrain,
    exponent: i32,
    elements: usize,
    axial_points: usize,
    bending_points: usize,
    axial: Vec<AxialLanes>,
    bending: Vec<BendingLanes>,
    /// β of each group's elements, None for a beam without damping.
    beta: Option<Vec<Block>>,
}

impl ElementLanes {
    /// The data of `elements`, or None if they do not share the strain measures and the
    /// integration orders (or there are none).
    pub fn new(elements: &[AncfBeam2d]) -> Option<Self> {
        let first = elements.first()?;
        let (na, nb) = (first.axial.len(), first.bending.len());
        let uniform = elements.iter().all(|el| {
            el.strain == first.strain
                && el.curvature == first.curvature
                && el.axial.len() == na
                && el.bending.len() == nb
        });
        if !uniform || na == 0 || nb == 0 {
            return None;
        }
        let groups = elements.len().div_ceil(LANES);
        let lane = |g: usize, j: usize| &elements[(g * LANES + j).min(elements.len() - 1)];
        let block = |g: usize, f: &dyn Fn(&AncfBeam2d) -> f64| -> Block { core::array::from_fn(|j| f(lane(g, j))) };
        let mut axial = Vec::with_capacity(groups * na);
        let mut bending = Vec::with_capacity(groups * nb);
        for g in 0..groups {
            for k in 0..na {
                axial.push(AxialLanes {
                    stiffness: block(g, &|el| el.axial[k].weight * el.properties.axial_stiffness),
                    reference: block(g, &|el| el.axial[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|el| el.axial[k].sx[i])),
                });
            }
            for k in 0..nb {
                bending.push(BendingLanes {
                    stiffness: block(g, &|el| el.bending[k].weight * el.properties.bending_stiffness),
                    reference: block(g, &|el| el.bending[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|el| el.bending[k].sx[i])),
                    sxx: core::array::from_fn(|i| block(g, &|el| el.bending[k].sxx[i])),
                });
            }
        }
        let damped = elements.iter().any(|el| el.properties.damping_beta != 0.0);
        let beta = damped.then(|| {
            (0..groups)
                .map(|g| block(g, &|el| el.properties.damping_beta))
                .collect()
        });
        Some(ElementLanes {
            strain: first.strain,
            exponent: first.curvature.exponent(),
            elements: elements.len(),
            axial_points: na,
            bending_points: nb,
            axial,
            bending,
            beta,
        })
    }

    /// Adds the elastic plus damping force of every element to `out` at its coordinates `dofs`
    /// (one per element), for the system's coordinates q and velocities v.
    pub fn add_forces(&self, dofs: &[[usize; 8]], q: &[f64], v: &[f64], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = pulp::x86::V3::try_new() {
            return simd.vectorize(|| self.add_forces_with(simd, dofs, q, v, out));
        }
        self.add_forces_with(Portable, dofs, q, v, out);
    }

    /// [`Self::add_forces`] with the operations of `s`.
    #[inline(always)]
    pub(super) fn add_forces_with<S: Lanes>(&self, s: S, dofs: &[[usize; 8]], q: &[f64], v: &[f64], out: &mut [f64]) {
        assert_eq!(dofs.len(), self.elements, "one set of coordinates per element");
        let groups = self
            .axial
            .chunks_exact(self.axial_points)
            .zip(self.bending.chunks_exact(self.bending_points));
        for (g, (axial, bending)) in groups.enumerate() {
            let first = g * LANES;
            let lanes: [&[usize; 8]; LANES] = core::array::from_fn(|j| &dofs[(first + j).min(dofs.len() - 1)]);
            let gather = |x: &[f64]| -> [S::V; 8] { core::array::from_fn(|i| s.load(&lanes.map(|d| x[d[i]]))) };
            let e = gather(q);
            let damping = self.beta.as_ref().map(|beta| (s.load(&beta[g]), gather(v)));
            let f = self.group_forces(s, axial, bending, &e, damping.as_ref());
            let f: [Block; 8] = f.map(|x| s.store(x));
            for (j, d) in lanes.iter().enumerate().take(self.elements - first) {
                for i in 0..8 {
                    out[d[i]] += f[i][j];
                }
            }
        }
    }

    /// The forces of one group of elements with coordinates e and, if damped, β and ė.
    #[inline(always)]
    fn group_forces<S: Lanes>(
        &self,
        s: S,
        axial: &[AxialLanes],
        bending: &[BendingLanes],
        e: &[S::V; 8],
        damping: Option<&(S::V, [S::V; 8])>,
    ) -> [S::V; 8] {
        // Σᵢ wᵢ (e_{2i}, e_{2i+1}): r′ or r″ from the nodal vectors, rounded as
        // `HermiteShape::combine` rounds it; the sum cancels (r″ of a short element far from the
        // origin: terms ~ |r|/l² for a result ~ κ), so a fused sum would differ by far more
        // than the rest of the kernel
        let combine = |w: &[Block; 4], e: &[S::V; 8]| {
            let w: [S::V; 4] = w.each_ref().map(|w| s.load(w));
            let mut x = s.mul(w[0], e[0]);
            let mut y = s.mul(w[0], e[1]);
            for i in 1..4 {
                x = s.add(x, s.mul(w[i], e[2 * i]));
                y = s.add(y, s.mul(w[i], e[2 * i + 1]));
            }
            (x, y)
        };
        // f_{2i} += wᵢ gx, f_{2i+1} += wᵢ gy
        let scatter = |f: &mut [S::V; 8], w: &[Block; 4], gx: S::V, gy: S::V| {
            for i in 0..4 {
                let w = s.load(&w[i]);
                f[2 * i] = s.mul_add(w, gx, f[2 * i]);
                f[2 * i + 1] = s.mul_add(w, gy, f[2 * i + 1]);
            }
        };
        let one = s.splat(1.0);
        let half = s.splat(0.5);
        let mut f = [s.splat(0.0); 8];
        for p in axial {
            let (rx, ry) = combine(&p.sx, e);
            let stretch2 = s.mul_add(rx, rx, s.mul(ry, ry));
            let (eps, gx, gy) = match self.strain {
                AxialStrain::Engineering => {
                    let stretch = s.sqrt(stretch2);
                    let inv = s.div(one, stretch);
                    (s.sub(stretch, one), s.mul(rx, inv), s.mul(ry, inv))
                }
                AxialStrain::Green => (s.mul(half, s.sub(stretch2, one)), rx, ry),
            };
            let stiffness = s.load(&p.stiffness);
            let mut stress = s.mul(stiffness, s.sub(eps, s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let (vx, vy) = combine(&p.sx, e_dot);
                let rate = s.mul_add(gx, vx, s.mul(gy, vy));
                stress = s.mul_add(s.mul(*beta, stiffness), rate, stress);
            }
            scatter(&mut f, &p.sx, s.mul(stress, gx), s.mul(stress, gy));
        }
        let n = s.splat(-f64::from(self.exponent));
        for p in bending {
            let (rx, ry) = combine(&p.sx, e);
            let (qx, qy) = combine(&p.sxx, e);
            let stretch2 = s.mul_add(rx, rx, s.mul(ry, ry));
            let inv = s.div(one, stretch2);
            let h = if self.exponent == 2 {
                inv
            } else {
                s.mul(inv, s.sqrt(inv))
            };
            let c = s.sub(s.mul(rx, qy), s.mul(ry, qx));
            // −n h c / s, the factor of r′ in ∂κ/∂r′
            let dc = s.mul(s.mul(n, s.mul(h, inv)), c);
            let g = [
                s.mul_add(qy, h, s.mul(rx, dc)),
                s.sub(s.mul(ry, dc), s.mul(qx, h)),
                s.mul(s.sub(s.splat(0.0), ry), h),
                s.mul(rx, h),
            ];
            let stiffness = s.load(&p.stiffness);
            let mut moment = s.mul(stiffness, s.sub(s.mul(c, h), s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let (vx, vy) = combine(&p.sx, e_dot);
                let (wx, wy) = combine(&p.sxx, e_dot);
                let rate = s.mul_add(g[0], vx, s.mul_add(g[1], vy, s.mul_add(g[2], wx, s.mul(g[3], wy))));
                moment = s.mul_add(s.mul(*beta, stiffness), rate, moment);
            }
            scatter(&mut f, &p.sx, s.mul(moment, g[0]), s.mul(moment, g[1]));
            scatter(&mut f, &p.sxx, s.mul(moment, g[2]), s.mul(moment, g[3]));
        }
        f
    }
}
