//! The elastic and Kelvin–Voigt damping forces of [`LANES`] elements of a beam at once, and their
//! tangents, one SIMD lane per element, with the Gauss-point data of the elements stored lane by lane.
//!
//! The mechanics are those of [`AncfBeam2d::evaluate`]. At an axial Gauss point, with r′ = S′ e,
//! ε = |r′| − 1 and ∂ε/∂r′ = r′/|r′| (engineering) or ε = ½(r′·r′ − 1) and ∂ε/∂r′ = r′ (Green),
//! the axial force N = w EA (ε − ε₀ + β ∂ε/∂r′·ṙ′) adds S′ᵢ N ∂ε/∂r′ to node vector i of Q.
//! At a bending Gauss point, with r″ = S″ e, s = r′·r′, h = s^(−n/2) (n = 2 material, n = 3
//! geometric curvature), c = e_z·(r′ × r″) and κ = c h, the gradients are
//! ∂κ/∂r′ = h (r″_y, −r″_x) − n h c r′/s and ∂κ/∂r″ = h (−r′_y, r′_x); the moment
//! M = w EI (κ − κ₀ + β (∂κ/∂r′·ṙ′ + ∂κ/∂r″·ṙ″)) adds S′ᵢ M ∂κ/∂r′ + S″ᵢ M ∂κ/∂r″.
//! The tangent c_K K + c_D C adds, per axial point, S′ᵢ S′ⱼ w EA (m g gᵀ + c_K (ε − ε₀) ∂²ε/∂r′²)
//! to the block of node vectors (i, j), g = ∂ε/∂r′, and per bending point
//! Bᵀ w EI (m g gᵀ + c_K (κ − κ₀) ∂²κ/∂z²) B, g = ∂κ/∂z, z = (r′, r″) = B e, with
//! m = c_K + c_D β: K without the damping force's dependence on e, and C = β × its material part.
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
/// filled up with copies of the last element, whose forces and tangents are left out.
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
        let (na, nb) = (first.points.axial.len(), first.points.bending.len());
        let uniform = elements.iter().all(|el| {
            el.strain == first.strain
                && el.curvature == first.curvature
                && el.points.axial.len() == na
                && el.points.bending.len() == nb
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
                    stiffness: block(g, &|el| el.points.axial[k].weight * el.properties.axial_stiffness),
                    reference: block(g, &|el| el.points.axial[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|el| el.points.axial[k].sx[i])),
                });
            }
            for k in 0..nb {
                bending.push(BendingLanes {
                    stiffness: block(g, &|el| el.points.bending[k].weight * el.properties.bending_stiffness),
                    reference: block(g, &|el| el.points.bending[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|el| el.points.bending[k].sx[i])),
                    sxx: core::array::from_fn(|i| block(g, &|el| el.points.bending[k].sxx[i])),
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
        for group in self.groups(dofs) {
            let e = group.gather(s, q);
            let damping = self
                .beta
                .as_ref()
                .map(|beta| (s.load(&beta[group.index]), group.gather(s, v)));
            let f = self.group_forces(s, group.axial, group.bending, &e, damping.as_ref());
            let f: [Block; 8] = f.map(|x| s.store(x));
            for (j, d) in group.dofs.iter().enumerate().take(group.used) {
                for i in 0..8 {
                    out[d[i]] += f[i][j];
                }
            }
        }
    }

    /// Adds c_K K + c_D C of every element to the matrix `values` at its value indices `maps`
    /// (row-major over its coordinates `dofs`), for the system's coordinates q: the tangent
    /// stiffness K = ∂Q/∂e without the damping force's dependence on e, and the damping matrix
    /// C = ∂Q/∂ė, as [`AncfBeam2d::evaluate`] forms them.
    pub fn add_tangents(
        &self,
        dofs: &[[usize; 8]],
        maps: &[[usize; 64]],
        q: &[f64],
        c_stiffness: f64,
        c_damping: f64,
        values: &mut [f64],
    ) {
        let c = (c_stiffness, c_damping);
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = pulp::x86::V3::try_new() {
            return simd.vectorize(Tangents {
                lanes: self,
                simd,
                dofs,
                maps,
                q,
                c,
                values,
            });
        }
        self.add_tangents_with(Portable, dofs, maps, q, c_stiffness, c_damping, values);
    }

    /// [`Self::add_tangents`] with the operations of `s`.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    pub(super) fn add_tangents_with<S: Lanes>(
        &self,
        s: S,
        dofs: &[[usize; 8]],
        maps: &[[usize; 64]],
        q: &[f64],
        c_stiffness: f64,
        c_damping: f64,
        values: &mut [f64],
    ) {
        assert_eq!(maps.len(), self.elements, "one map per element");
        for group in self.groups(dofs) {
            let e = group.gather(s, q);
            let beta = self.beta.as_ref().map(|beta| s.load(&beta[group.index]));
            let k = self.group_tangent(s, group.axial, group.bending, &e, c_stiffness, c_damping, beta);
            let k: [Block; 64] = k.map(|x| s.store(x));
            for (j, map) in maps[group.index * LANES..].iter().enumerate().take(group.used) {
                for (kk, &idx) in map.iter().enumerate() {
                    values[idx] += k[kk][j];
                }
            }
        }
    }

    /// The groups of elements with their Gauss points and coordinates `dofs` (one per element).
    fn groups<'a>(&'a self, dofs: &'a [[usize; 8]]) -> impl Iterator<Item = Group<'a>> {
        assert_eq!(dofs.len(), self.elements, "one set of coordinates per element");
        self.axial
            .chunks_exact(self.axial_points)
            .zip(self.bending.chunks_exact(self.bending_points))
            .enumerate()
            .map(move |(index, (axial, bending))| {
                let first = index * LANES;
                Group {
                    index,
                    dofs: core::array::from_fn(|j| &dofs[(first + j).min(dofs.len() - 1)]),
                    used: (dofs.len() - first).min(LANES),
                    axial,
                    bending,
                }
            })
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
        // f_{2i} += wᵢ gx, f_{2i+1} += wᵢ gy
        let scatter = |f: &mut [S::V; 8], w: &[Block; 4], gx: S::V, gy: S::V| {
            for i in 0..4 {
                let w = s.load(&w[i]);
                f[2 * i] = s.mul_add(w, gx, f[2 * i]);
                f[2 * i + 1] = s.mul_add(w, gy, f[2 * i + 1]);
            }
        };
        let mut f = [s.splat(0.0); 8];
        for p in axial {
            let (rx, ry) = combine(s, &p.sx, e);
            let (eps, [gx, gy], _) = axial_strain(s, self.strain, rx, ry);
            let stiffness = s.load(&p.stiffness);
            let mut stress = s.mul(stiffness, s.sub(eps, s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let (vx, vy) = combine(s, &p.sx, e_dot);
                let rate = s.mul_add(gx, vx, s.mul(gy, vy));
                stress = s.mul_add(s.mul(*beta, stiffness), rate, stress);
            }
            scatter(&mut f, &p.sx, s.mul(stress, gx), s.mul(stress, gy));
        }
        for p in bending {
            let b = bending_terms(s, self.exponent, p, e);
            let g = b.g;
            let stiffness = s.load(&p.stiffness);
            let mut moment = s.mul(stiffness, s.sub(s.mul(b.c, b.h), s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let (vx, vy) = combine(s, &p.sx, e_dot);
                let (wx, wy) = combine(s, &p.sxx, e_dot);
                let rate = s.mul_add(g[0], vx, s.mul_add(g[1], vy, s.mul_add(g[2], wx, s.mul(g[3], wy))));
                moment = s.mul_add(s.mul(*beta, stiffness), rate, moment);
            }
            scatter(&mut f, &p.sx, s.mul(moment, g[0]), s.mul(moment, g[1]));
            scatter(&mut f, &p.sxx, s.mul(moment, g[2]), s.mul(moment, g[3]));
        }
        f
    }

    /// c_K K + c_D C of one group of elements with coordinates e and, if damped, β, row-major.
    /// With the material factor m = c_K + c_D β, an axial point adds S′ᵢ S′ⱼ A to the block of
    /// node vectors (i, j), A = w EA (m g gᵀ + c_K (ε − ε₀) H_ε), g = ∂ε/∂r′, H_ε = ∂²ε/∂r′²;
    /// a bending point adds Bᵀ A B, A = w EI (m g gᵀ + c_K (κ − κ₀) H_κ), g = ∂κ/∂z,
    /// H_κ = ∂²κ/∂z², z = (r′, r″) = B e. The products are formed in full: the element's own
    /// Bᵀ H B is not symmetric to the last bit.
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn group_tangent<S: Lanes>(
        &self,
        s: S,
        axial: &[AxialLanes],
        bending: &[BendingLanes],
        e: &[S::V; 8],
        c_stiffness: f64,
        c_damping: f64,
        beta: Option<S::V>,
    ) -> [S::V; 64] {
        let zero = s.splat(0.0);
        let one = s.splat(1.0);
        let ck = s.splat(c_stiffness);
        let m = beta.map_or(ck, |beta| s.mul_add(s.splat(c_damping), beta, ck));
        let mut k = [zero; 64];
        for p in axial {
            let (rx, ry) = combine(s, &p.sx, e);
            let (eps, g, inv) = axial_strain(s, self.strain, rx, ry);
            let stiffness = s.load(&p.stiffness);
            let material = s.mul(m, stiffness);
            let geometric = s.mul(ck, s.mul(stiffness, s.sub(eps, s.load(&p.reference))));
            let gg = [s.mul(g[0], g[0]), s.mul(g[0], g[1]), s.mul(g[1], g[1])];
            // H_ε = (I − g gᵀ)/|r′| (engineering) or I (Green), entries 00, 01, 11
            let hessian = match inv {
                Some(inv) => [
                    s.mul(s.sub(one, gg[0]), inv),
                    s.mul(s.sub(zero, gg[1]), inv),
                    s.mul(s.sub(one, gg[2]), inv),
                ],
                None => [one, zero, one],
            };
            let mut a = [zero; 3];
            for i in 0..3 {
                a[i] = s.mul_add(material, gg[i], s.mul(geometric, hessian[i]));
            }
            let a = [[a[0], a[1]], [a[1], a[2]]];
            // A S′ⱼ, then S′ᵢ (A S′ⱼ)
            let mut t = [[zero; 8]; 2];
            for (r, t) in t.iter_mut().enumerate() {
                for c in 0..8 {
                    t[c] = s.mul(a[r][c % 2], s.load(&p.sx[c / 2]));
                }
            }
            for row in 0..8 {
                let w = s.load(&p.sx[row / 2]);
                for c in 0..8 {
                    k[8 * row + c] = s.mul_add(w, t[row % 2][c], k[8 * row + c]);
                }
            }
        }
        let n = f64::from(self.exponent);
        for p in bending {
            let b = bending_terms(s, self.exponent, p, e);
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
            let mut a = [[zero; 4]; 4];
            for r in 0..4 {
                for c in 0..4 {
                    a[r][c] = s.mul_add(material, s.mul(b.g[r], b.g[c]), s.mul(geometric, hessian[r][c]));
                }
            }
            // A B, then Bᵀ (A B); B maps e to z with z_k = Σⱼ S′ⱼ e_{2j+k}, z_{2+k} = Σⱼ S″ⱼ e_{2j+k}
            let mut t = [[zero; 8]; 4];
            for (r, t) in t.iter_mut().enumerate() {
                for c in 0..8 {
                    let (j, l) = (c / 2, c % 2);
                    t[c] = s.mul_add(a[r][l], s.load(&p.sx[j]), s.mul(a[r][2 + l], s.load(&p.sxx[j])));
                }
            }
            for row in 0..8 {
                let (i, r) = (row / 2, row % 2);
                let (w1, w2) = (s.load(&p.sx[i]), s.load(&p.sxx[i]));
                for c in 0..8 {
                    k[8 * row + c] = s.mul_add(w1, t[r][c], s.mul_add(w2, t[2 + r][c], k[8 * row + c]));
                }
            }
        }
        k
    }
}

/// A call of [`ElementLanes::add_tangents_with`] with c = (c_K, c_D), made whole within the
/// processor's vector instructions (a closure's body of this size is not).
struct Tangents<'a, S> {
    lanes: &'a ElementLanes,
    simd: S,
    dofs: &'a [[usize; 8]],
    maps: &'a [[usize; 64]],
    q: &'a [f64],
    c: (f64, f64),
    values: &'a mut [f64],
}

impl<S: Lanes> pulp::NullaryFnOnce for Tangents<'_, S> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        let (c_stiffness, c_damping) = self.c;
        self.lanes.add_tangents_with(
            self.simd,
            self.dofs,
            self.maps,
            self.q,
            c_stiffness,
            c_damping,
            self.values,
        );
    }
}

/// A group of elements: its index, its elements' coordinates (the last repeated to fill the
/// group), how many of its lanes hold elements, and its Gauss points.
struct Group<'a> {
    index: usize,
    dofs: [&'a [usize; 8]; LANES],
    used: usize,
    axial: &'a [AxialLanes],
    bending: &'a [BendingLanes],
}

impl Group<'_> {
    /// The eight values of each element out of a system vector x.
    #[inline(always)]
    fn gather<S: Lanes>(&self, s: S, x: &[f64]) -> [S::V; 8] {
        core::array::from_fn(|i| s.load(&self.dofs.map(|d| x[d[i]])))
    }
}

/// Σᵢ wᵢ (e_{2i}, e_{2i+1}): r′ or r″ from the nodal vectors, rounded as
/// `HermiteShape::combine` rounds it; the sum cancels (r″ of a short element far from the
/// origin: terms ~ |r|/l² for a result ~ κ), so a fused sum would differ by far more than the
/// rest of the kernel.
#[inline(always)]
fn combine<S: Lanes>(s: S, w: &[Block; 4], e: &[S::V; 8]) -> (S::V, S::V) {
    let w: [S::V; 4] = w.each_ref().map(|w| s.load(w));
    let mut x = s.mul(w[0], e[0]);
    let mut y = s.mul(w[0], e[1]);
    for i in 1..4 {
        x = s.add(x, s.mul(w[i], e[2 * i]));
        y = s.add(y, s.mul(w[i], e[2 * i + 1]));
    }
    (x, y)
}

/// ε, ∂ε/∂r′ and, for the engineering strain, 1/|r′| at r′ = (rx, ry).
#[inline(always)]
fn axial_strain<S: Lanes>(s: S, strain: AxialStrain, rx: S::V, ry: S::V) -> (S::V, [S::V; 2], Option<S::V>) {
    let one = s.splat(1.0);
    let stretch2 = s.mul_add(rx, rx, s.mul(ry, ry));
    match strain {
        AxialStrain::Engineering => {
            let stretch = s.sqrt(stretch2);
            let inv = s.div(one, stretch);
            (s.sub(stretch, one), [s.mul(rx, inv), s.mul(ry, inv)], Some(inv))
        }
        AxialStrain::Green => (s.mul(s.splat(0.5), s.sub(stretch2, one)), [rx, ry], None),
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
    let (rx, ry) = combine(s, &p.sx, e);
    let (qx, qy) = combine(s, &p.sxx, e);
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
