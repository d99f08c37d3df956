//! The elastic and Kelvin–Voigt damping forces of [`LANES`] elements of a beam at once, and their
//! tangents, one SIMD lane per element, with the Gauss-point data of the elements stored lane by
//! lane: what the planar beam's and the spatial cable's batched kernels share (their bending terms
//! are their own, see `ancf_beam_2d::lanes` and `ancf_cable_3d::lanes`).
//!
//! Nodal coordinates e = [r_A, r′_A, r_B, r′_B] of D components each (N = 4D), r′ = Σᵢ S′ᵢ eᵢ and
//! r″ = Σᵢ S″ᵢ eᵢ over the four nodal vectors eᵢ. At an axial Gauss point, with ε = |r′| − 1 and
//! ∂ε/∂r′ = r′/|r′| (engineering) or ε = ½(r′·r′ − 1) and ∂ε/∂r′ = r′ (Green), the axial force
//! N = w EA (ε − ε₀ + β ∂ε/∂r′·ṙ′) adds S′ᵢ N ∂ε/∂r′ to node vector i of Q, and the tangent
//! c_K K + c_D C adds S′ᵢ S′ⱼ w EA (m g gᵀ + c_K (ε − ε₀) ∂²ε/∂r′²) to the block of node vectors
//! (i, j), g = ∂ε/∂r′, m = c_K + c_D β: K without the damping force's dependence on e, and
//! C = β × its material part. A bending point adds Bᵀ A B for its own 2D × 2D matrix A, with
//! z = (r′, r″) = B e. Fused multiply–adds round differently from the elements' own products and
//! sums, so the kernels and the elements agree to round-off, not bit for bit.

use super::ancf_beam_2d::BeamProperties;
use super::gauss_points::GaussPoints;
use super::strain_measure::{AxialStrain, CurvatureMeasure};
use core::marker::PhantomData;

/// Elements evaluated together, one per lane of a 256-bit vector of f64.
pub const LANES: usize = 4;

/// One value per lane.
type Block = [f64; LANES];

/// The vector operations the kernel uses, on [`LANES`] values at once.
pub trait Lanes: Copy {
    /// A vector of [`LANES`] values.
    type V: Copy;
    /// x in every lane.
    fn splat(self, x: f64) -> Self::V;
    /// The lanes' values x.
    fn load(self, x: &Block) -> Self::V;
    /// The lanes' values.
    fn store(self, x: Self::V) -> Block;
    /// a + b.
    fn add(self, a: Self::V, b: Self::V) -> Self::V;
    /// a − b.
    fn sub(self, a: Self::V, b: Self::V) -> Self::V;
    /// a b.
    fn mul(self, a: Self::V, b: Self::V) -> Self::V;
    /// a / b.
    fn div(self, a: Self::V, b: Self::V) -> Self::V;
    /// √a.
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
pub struct Portable;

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
pub struct AxialLanes {
    stiffness: Block,
    reference: Block,
    sx: [Block; 4],
}

/// A bending Gauss point of [`LANES`] elements: w EI, the curvature measure of the stress-free
/// shape, S′ and S″.
#[derive(Clone, Debug)]
pub struct BendingLanes {
    pub(super) stiffness: Block,
    pub(super) reference: Block,
    pub(super) sx: [Block; 4],
    pub(super) sxx: [Block; 4],
}

/// An element type with a batched kernel of N coordinates: its Gauss points and section, and the
/// forces and tangents of one group of [`LANES`] elements.
pub trait LaneKernel<const N: usize>: Sized {
    /// The element's Gauss points, section, strain and curvature measures.
    fn lane_data(&self) -> (&GaussPoints, &BeamProperties, AxialStrain, CurvatureMeasure);

    /// Whether the kernel covers this element (else the beam is evaluated element by element).
    fn batched(&self) -> bool {
        true
    }

    /// The forces of one group of elements with coordinates e and, if damped, β and ė.
    fn group_forces<S: Lanes>(
        lanes: &ElementLanes<Self, N>,
        s: S,
        group: &Group<'_, N>,
        e: &[S::V; N],
        damping: Option<&(S::V, [S::V; N])>,
    ) -> [S::V; N];

    /// c_K K + c_D C of one group of elements with coordinates e, by rows, for the material factor
    /// m = c_K + c_D β and c_K.
    fn group_tangent<S: Lanes>(
        lanes: &ElementLanes<Self, N>,
        s: S,
        group: &Group<'_, N>,
        e: &[S::V; N],
        material: S::V,
        c_stiffness: S::V,
    ) -> [[S::V; N]; N];
}

/// The Gauss-point data of a beam's elements, [`LANES`] elements per group; the last group is
/// filled up with copies of the last element, whose forces and tangents are left out.
#[derive(Clone, Debug)]
pub struct ElementLanes<E, const N: usize> {
    pub(super) strain: AxialStrain,
    pub(super) exponent: i32,
    elements: usize,
    axial_points: usize,
    bending_points: usize,
    axial: Vec<AxialLanes>,
    bending: Vec<BendingLanes>,
    /// β of each group's elements, None for a beam without damping.
    beta: Option<Vec<Block>>,
    kernel: PhantomData<E>,
}

impl<E: LaneKernel<N>, const N: usize> ElementLanes<E, N> {
    /// The data of `elements`, or None if they do not share the strain measures and the
    /// integration orders, the kernel does not cover one of them, or there are none.
    pub fn new(elements: &[E]) -> Option<Self> {
        let (first, _, strain, curvature) = elements.first()?.lane_data();
        let (na, nb) = (first.axial.len(), first.bending.len());
        let uniform = elements.iter().all(|el| {
            let (points, _, s, c) = el.lane_data();
            el.batched() && s == strain && c == curvature && points.axial.len() == na && points.bending.len() == nb
        });
        if !uniform || na == 0 || nb == 0 {
            return None;
        }
        let groups = elements.len().div_ceil(LANES);
        let lane = |g: usize, j: usize| elements[(g * LANES + j).min(elements.len() - 1)].lane_data();
        type Data<'a> = (&'a GaussPoints, &'a BeamProperties, AxialStrain, CurvatureMeasure);
        let block = |g: usize, f: &dyn Fn(Data<'_>) -> f64| -> Block { core::array::from_fn(|j| f(lane(g, j))) };
        let mut axial = Vec::with_capacity(groups * na);
        let mut bending = Vec::with_capacity(groups * nb);
        for g in 0..groups {
            for k in 0..na {
                axial.push(AxialLanes {
                    stiffness: block(g, &|(pt, p, ..)| pt.axial[k].weight * p.axial_stiffness),
                    reference: block(g, &|(pt, ..)| pt.axial[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|(pt, ..)| pt.axial[k].sx[i])),
                });
            }
            for k in 0..nb {
                bending.push(BendingLanes {
                    stiffness: block(g, &|(pt, p, ..)| pt.bending[k].weight * p.bending_stiffness),
                    reference: block(g, &|(pt, ..)| pt.bending[k].reference),
                    sx: core::array::from_fn(|i| block(g, &|(pt, ..)| pt.bending[k].sx[i])),
                    sxx: core::array::from_fn(|i| block(g, &|(pt, ..)| pt.bending[k].sxx[i])),
                });
            }
        }
        let damped = elements.iter().any(|el| el.lane_data().1.damping_beta != 0.0);
        let beta = damped.then(|| (0..groups).map(|g| block(g, &|(_, p, ..)| p.damping_beta)).collect());
        Some(ElementLanes {
            strain,
            exponent: curvature.exponent(),
            elements: elements.len(),
            axial_points: na,
            bending_points: nb,
            axial,
            bending,
            beta,
            kernel: PhantomData,
        })
    }

    /// Adds the elastic plus damping force of every element to `out` at its coordinates `dofs`
    /// (one per element), for the system's coordinates q and velocities v.
    pub fn add_forces(&self, dofs: &[[usize; N]], q: &[f64], v: &[f64], out: &mut [f64]) {
        #[cfg(target_arch = "x86_64")]
        if let Some(simd) = pulp::x86::V3::try_new() {
            return simd.vectorize(Forces {
                lanes: self,
                simd,
                dofs,
                q,
                v,
                out,
            });
        }
        self.add_forces_with(Portable, dofs, q, v, out);
    }

    /// [`Self::add_forces`] with the operations of `s`.
    #[inline(always)]
    pub fn add_forces_with<S: Lanes>(&self, s: S, dofs: &[[usize; N]], q: &[f64], v: &[f64], out: &mut [f64]) {
        for group in self.groups(dofs) {
            let e = group.gather(s, q);
            let damping = self
                .beta
                .as_ref()
                .map(|beta| (s.load(&beta[group.index]), group.gather(s, v)));
            let f = E::group_forces(self, s, &group, &e, damping.as_ref());
            let f: [Block; N] = f.map(|x| s.store(x));
            for (j, d) in group.dofs.iter().enumerate().take(group.used) {
                for i in 0..N {
                    out[d[i]] += f[i][j];
                }
            }
        }
    }

    /// Adds c_K K + c_D C of every element to the matrix `values` at its value indices `maps`
    /// (row-major over its coordinates `dofs`, NN = N²), for the system's coordinates q: the
    /// tangent stiffness K = ∂Q/∂e without the damping force's dependence on e, and the damping
    /// matrix C = ∂Q/∂ė, as the element's own evaluation forms them.
    pub fn add_tangents<const NN: usize>(
        &self,
        dofs: &[[usize; N]],
        maps: &[[usize; NN]],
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
    pub fn add_tangents_with<S: Lanes, const NN: usize>(
        &self,
        s: S,
        dofs: &[[usize; N]],
        maps: &[[usize; NN]],
        q: &[f64],
        c_stiffness: f64,
        c_damping: f64,
        values: &mut [f64],
    ) {
        assert_eq!(NN, N * N, "maps of the N × N blocks");
        assert_eq!(maps.len(), self.elements, "one map per element");
        let ck = s.splat(c_stiffness);
        for group in self.groups(dofs) {
            let e = group.gather(s, q);
            let beta = self.beta.as_ref().map(|beta| s.load(&beta[group.index]));
            let m = beta.map_or(ck, |beta| s.mul_add(s.splat(c_damping), beta, ck));
            let k = E::group_tangent(self, s, &group, &e, m, ck);
            let k: [[Block; N]; N] = k.map(|row| row.map(|x| s.store(x)));
            for (j, map) in maps[group.index * LANES..].iter().enumerate().take(group.used) {
                for (kk, &idx) in map.iter().enumerate() {
                    values[idx] += k[kk / N][kk % N][j];
                }
            }
        }
    }

    /// The groups of elements with their Gauss points and coordinates `dofs` (one per element).
    fn groups<'a>(&'a self, dofs: &'a [[usize; N]]) -> impl Iterator<Item = Group<'a, N>> {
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
}

/// A call of [`ElementLanes::add_forces_with`], made whole within the processor's vector
/// instructions (a closure's body of this size is not).
struct Forces<'a, S, E, const N: usize> {
    lanes: &'a ElementLanes<E, N>,
    simd: S,
    dofs: &'a [[usize; N]],
    q: &'a [f64],
    v: &'a [f64],
    out: &'a mut [f64],
}

impl<S: Lanes, E: LaneKernel<N>, const N: usize> pulp::NullaryFnOnce for Forces<'_, S, E, N> {
    type Output = ();
    #[inline(always)]
    fn call(self) {
        self.lanes
            .add_forces_with(self.simd, self.dofs, self.q, self.v, self.out);
    }
}

/// A call of [`ElementLanes::add_tangents_with`] with c = (c_K, c_D), made whole within the
/// processor's vector instructions (a closure's body of this size is not).
struct Tangents<'a, S, E, const N: usize, const NN: usize> {
    lanes: &'a ElementLanes<E, N>,
    simd: S,
    dofs: &'a [[usize; N]],
    maps: &'a [[usize; NN]],
    q: &'a [f64],
    c: (f64, f64),
    values: &'a mut [f64],
}

impl<S: Lanes, E: LaneKernel<N>, const N: usize, const NN: usize> pulp::NullaryFnOnce for Tangents<'_, S, E, N, NN> {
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
pub struct Group<'a, const N: usize> {
    index: usize,
    dofs: [&'a [usize; N]; LANES],
    used: usize,
    /// The group's axial Gauss points.
    pub axial: &'a [AxialLanes],
    /// The group's bending Gauss points.
    pub bending: &'a [BendingLanes],
}

impl<const N: usize> Group<'_, N> {
    /// The N values of each element out of a system vector x.
    #[inline(always)]
    fn gather<S: Lanes>(&self, s: S, x: &[f64]) -> [S::V; N] {
        core::array::from_fn(|i| s.load(&self.dofs.map(|d| x[d[i]])))
    }
}

/// Σᵢ wᵢ e_i over the four nodal D-vectors of e: r′ or r″, rounded as `HermiteShape::combine`
/// rounds it; the sum cancels (r″ of a short element far from the origin: terms ~ |r|/l² for a
/// result ~ κ), so a fused sum would differ by far more than the rest of the kernel.
#[inline(always)]
pub(super) fn combine<S: Lanes, const D: usize, const N: usize>(s: S, w: &[Block; 4], e: &[S::V; N]) -> [S::V; D] {
    let w: [S::V; 4] = w.each_ref().map(|w| s.load(w));
    let mut r: [S::V; D] = core::array::from_fn(|d| s.mul(w[0], e[d]));
    for i in 1..4 {
        for d in 0..D {
            r[d] = s.add(r[d], s.mul(w[i], e[D * i + d]));
        }
    }
    r
}

/// a·b, fused from the last component down.
#[inline(always)]
pub(super) fn dot<S: Lanes, const D: usize>(s: S, a: &[S::V; D], b: &[S::V; D]) -> S::V {
    (0..D - 1)
        .rev()
        .fold(s.mul(a[D - 1], b[D - 1]), |acc, d| s.mul_add(a[d], b[d], acc))
}

/// f_{Di+d} += Sᵢ g_d over the four nodal D-vectors: Sᵀ g for the weights S of one Gauss point.
#[inline(always)]
pub(super) fn scatter<S: Lanes, const D: usize, const N: usize>(
    s: S,
    f: &mut [S::V; N],
    w: &[Block; 4],
    g: &[S::V; D],
) {
    for i in 0..4 {
        let w = s.load(&w[i]);
        for d in 0..D {
            f[D * i + d] = s.mul_add(w, g[d], f[D * i + d]);
        }
    }
}

/// ε, ∂ε/∂r′ and, for the engineering strain, 1/|r′| at r′.
#[inline(always)]
fn axial_strain<S: Lanes, const D: usize>(s: S, strain: AxialStrain, r: &[S::V; D]) -> (S::V, [S::V; D], Option<S::V>) {
    let one = s.splat(1.0);
    let stretch2 = dot(s, r, r);
    match strain {
        AxialStrain::Engineering => {
            let stretch = s.sqrt(stretch2);
            let inv = s.div(one, stretch);
            (s.sub(stretch, one), r.map(|x| s.mul(x, inv)), Some(inv))
        }
        AxialStrain::Green => (s.mul(s.splat(0.5), s.sub(stretch2, one)), *r, None),
    }
}

impl<E, const N: usize> ElementLanes<E, N> {
    /// Adds the axial points' forces of a group with coordinates e (and, if damped, β and ė) to f,
    /// for nodal vectors of D components.
    #[inline(always)]
    pub(super) fn add_axial_forces<S: Lanes, const D: usize>(
        &self,
        s: S,
        axial: &[AxialLanes],
        e: &[S::V; N],
        damping: Option<&(S::V, [S::V; N])>,
        f: &mut [S::V; N],
    ) {
        for p in axial {
            let r = combine::<S, D, N>(s, &p.sx, e);
            let (eps, g, _) = axial_strain(s, self.strain, &r);
            let stiffness = s.load(&p.stiffness);
            let mut stress = s.mul(stiffness, s.sub(eps, s.load(&p.reference)));
            if let Some((beta, e_dot)) = damping {
                let rate = dot(s, &g, &combine::<S, D, N>(s, &p.sx, e_dot));
                stress = s.mul_add(s.mul(*beta, stiffness), rate, stress);
            }
            scatter(s, f, &p.sx, &g.map(|g| s.mul(stress, g)));
        }
    }

    /// Adds the axial points' S′ᵢ S′ⱼ A, A = w EA (m g gᵀ + c_K (ε − ε₀) H_ε), to the tangent k of
    /// a group with coordinates e, for nodal vectors of D components: H_ε = (I − g gᵀ)/|r′|
    /// (engineering) or I (Green).
    #[inline(always)]
    pub(super) fn add_axial_tangent<S: Lanes, const D: usize>(
        &self,
        s: S,
        axial: &[AxialLanes],
        e: &[S::V; N],
        m: S::V,
        ck: S::V,
        k: &mut [[S::V; N]; N],
    ) {
        let (zero, one) = (s.splat(0.0), s.splat(1.0));
        for p in axial {
            let r = combine::<S, D, N>(s, &p.sx, e);
            let (eps, g, inv) = axial_strain(s, self.strain, &r);
            let stiffness = s.load(&p.stiffness);
            let material = s.mul(m, stiffness);
            let geometric = s.mul(ck, s.mul(stiffness, s.sub(eps, s.load(&p.reference))));
            let a: [[S::V; D]; D] = core::array::from_fn(|r| {
                core::array::from_fn(|c| {
                    let gg = s.mul(g[r], g[c]);
                    let identity = if r == c { one } else { zero };
                    let hessian = inv.map_or(identity, |inv| s.mul(s.sub(identity, gg), inv));
                    s.mul_add(material, gg, s.mul(geometric, hessian))
                })
            });
            // A S′ⱼ, then S′ᵢ (A S′ⱼ)
            let t: [[S::V; N]; D] =
                core::array::from_fn(|r| core::array::from_fn(|c| s.mul(a[r][c % D], s.load(&p.sx[c / D]))));
            for row in 0..N {
                let w = s.load(&p.sx[row / D]);
                for c in 0..N {
                    k[row][c] = s.mul_add(w, t[row % D][c], k[row][c]);
                }
            }
        }
    }
}

/// k += Bᵀ A B for the 2D × 2D matrix A of a bending point over z = (r′, r″) = B e (Z = 2D), with
/// z_d = Σⱼ S′ⱼ e_{Dj+d} and z_{D+d} = Σⱼ S″ⱼ e_{Dj+d}: A B first, then Bᵀ (A B), in full (the
/// elements' own Bᵀ H B is not symmetric to the last bit).
#[inline(always)]
pub(super) fn add_bt_a_b<S: Lanes, const D: usize, const Z: usize, const N: usize>(
    s: S,
    p: &BendingLanes,
    a: &[[S::V; Z]; Z],
    k: &mut [[S::V; N]; N],
) {
    let t: [[S::V; N]; Z] = core::array::from_fn(|r| {
        core::array::from_fn(|c| {
            let (j, l) = (c / D, c % D);
            s.mul_add(a[r][l], s.load(&p.sx[j]), s.mul(a[r][D + l], s.load(&p.sxx[j])))
        })
    });
    for row in 0..N {
        let (i, r) = (row / D, row % D);
        let (w1, w2) = (s.load(&p.sx[i]), s.load(&p.sxx[i]));
        for c in 0..N {
            k[row][c] = s.mul_add(w1, t[r][c], s.mul_add(w2, t[D + r][c], k[row][c]));
        }
    }
}
