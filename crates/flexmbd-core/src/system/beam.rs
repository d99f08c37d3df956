//! A beam of the assembled system: its reference geometry, its elements and where their
//! coordinates are.

use crate::element::ancf_beam_2d::AncfBeam2d;
use crate::element::ancf_cable_3d::AncfCable3d;
use crate::element::hermite::HermiteShape;
use crate::element::lanes::{ElementLanes, LaneKernel};
use crate::geometry::BeamGeometry;
use crate::math::{Mat8, Vec2, Vec8};
use crate::model::SectionSpec;
use nalgebra::SVector;

/// A beam of the assembled system. Node j of the beam (see [`BeamGeometry`]) has the coordinates
/// first_dof + 4j … first_dof + 4j + 3: x, y [m], ∂x/∂s, ∂y/∂s [–].
#[derive(Clone, Debug)]
pub struct Beam {
    /// Name of the beam.
    pub name: String,
    /// Segments, corners and the map from arc length to element.
    pub geometry: BeamGeometry,
    /// Elements in order along the beam.
    pub elements: BeamElements,
    /// The eight coordinates of each element: its first node's, then its second's.
    pub element_dofs: Vec<[usize; 8]>,
    /// Index of the first coordinate of node 0.
    pub first_dof: usize,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// The cross-section (area A [m²], second moment I [m⁴], outer fibres [m]).
    pub section: SectionSpec,
    /// Masses lumped on the centre line.
    pub point_masses: Vec<LumpedMass>,
}

/// A beam's elements (planar beams by default, spatial cables with N = 12) with their Gauss-point
/// data laid out lane by lane for the batched kernel ([`ElementLanes`]); read-only, so the two
/// cannot disagree.
#[derive(Clone, Debug)]
pub struct BeamElements<E = AncfBeam2d, const N: usize = 8> {
    elements: Vec<E>,
    lanes: Option<ElementLanes<E, N>>,
}

impl<E: LaneKernel<N>, const N: usize> BeamElements<E, N> {
    /// The elements, evaluated by the batched kernel where they share their strain measures and
    /// integration orders (and the kernel covers them).
    pub fn new(elements: Vec<E>) -> Self {
        let lanes = ElementLanes::new(&elements);
        BeamElements { elements, lanes }
    }

    /// The elements, each evaluated by its own `evaluate` (the reference of the batched kernel).
    pub fn scalar(elements: Vec<E>) -> Self {
        BeamElements { elements, lanes: None }
    }

    /// The batched kernel's data, None where the elements are evaluated one by one.
    pub fn lanes(&self) -> Option<&ElementLanes<E, N>> {
        self.lanes.as_ref()
    }

    /// The elements `formed` makes of these, evaluated as these are.
    fn with(&self, elements: Vec<E>) -> Self {
        match self.lanes {
            Some(_) => Self::new(elements),
            None => Self::scalar(elements),
        }
    }
}

impl BeamElements {
    /// The elements whose stress-free state lies the share `s` of the way from their start shape
    /// to their reference shape ([`AncfBeam2d::formed`]), evaluated as these are.
    pub fn formed(&self, s: f64) -> Self {
        self.with(self.elements.iter().map(|e| e.formed(s)).collect())
    }
}

impl BeamElements<AncfCable3d, 12> {
    /// The elements whose stress-free state lies the share `s` of the way from their start shape
    /// to their reference shape ([`AncfCable3d::formed`]), evaluated as these are.
    pub fn formed(&self, s: f64) -> Self {
        self.with(self.elements.iter().map(|e| e.formed(s)).collect())
    }
}

impl<E: LaneKernel<N>, const N: usize> FromIterator<E> for BeamElements<E, N> {
    fn from_iter<I: IntoIterator<Item = E>>(elements: I) -> Self {
        Self::new(elements.into_iter().collect())
    }
}

impl<E, const N: usize> std::ops::Deref for BeamElements<E, N> {
    type Target = [E];
    fn deref(&self) -> &[E] {
        &self.elements
    }
}

/// A mass m [kg] lumped at ξ of an element (at a node: of the element that starts there, the
/// beam's last node apart).
#[derive(Clone, Debug)]
pub struct LumpedMass {
    /// The element.
    pub element: usize,
    /// Local coordinate ξ ∈ [0, 1].
    pub xi: f64,
    /// Shape functions at ξ.
    pub shape: HermiteShape,
    /// Mass m [kg].
    pub mass: f64,
}

impl LumpedMass {
    /// m SᵀS, its part of the element's mass matrix (S the 2×8 matrix of the shape functions).
    pub fn mass_matrix(&self) -> Mat8 {
        let s = &self.shape.s;
        Mat8::from_fn(|i, j| {
            if i % 2 == j % 2 {
                self.mass * s[i / 2] * s[j / 2]
            } else {
                0.0
            }
        })
    }

    /// Sᵀ f: the generalized force of a force f [N] at the mass's point.
    pub fn generalized(&self, f: Vec2) -> Vec8 {
        Vec8::from_fn(|i, _| self.shape.s[i / 2] * f[i % 2])
    }

    /// S e: the point's acceleration [m/s²] for the element's accelerations e.
    pub fn acceleration(&self, a: &Vec8) -> Vec2 {
        self.shape.position(a)
    }
}

impl Beam {
    /// Reference length [m].
    pub fn length(&self) -> f64 {
        self.geometry.length()
    }

    /// Element and local coordinate ξ ∈ [0, 1] of the point at reference arc length s [m].
    pub fn locate(&self, s: f64) -> Option<(usize, f64)> {
        self.geometry.locate(s)
    }

    /// The element's eight coordinates out of the system's coordinates q.
    pub fn element_coordinates(&self, element: usize, q: &[f64]) -> Vec8 {
        let dofs = &self.element_dofs[element];
        Vec8::from_fn(|i, _| q[dofs[i]])
    }

    /// The centre-line point (element, ξ) nearest to `p` [m] for the coordinates q
    /// ([`nearest_point`]).
    pub fn nearest_point(&self, p: Vec2, q: &[f64]) -> (usize, f64) {
        let element = |k: usize| (self.element_coordinates(k, q), self.geometry.element_length(k));
        nearest_point(p, self.geometry.elements(), |k, xi| {
            let (e, l) = element(k);
            let shape = HermiteShape::at(xi, l);
            ([shape.position(&e), shape.slope(&e), shape.second_derivative(&e)], l)
        })
    }

    /// Centre-line position r(ξ) = S1 r_A + S2 r′_A + S3 r_B + S4 r′_B [m] at the point
    /// (element, ξ) for the coordinates q of the whole system.
    pub fn position(&self, (element, xi): (usize, f64), q: &[f64]) -> Vec2 {
        HermiteShape::at(xi, self.geometry.element_length(element)).position(&self.element_coordinates(element, q))
    }
}

/// The curve of an element in D dimensions: (r, r′, r″) at ξ and the element's length l [m].
type ElementCurve<const D: usize> = ([SVector<f64, D>; 3], f64);

/// The point (element, ξ) of a beam of `elements` elements nearest to p [m]: the nearest of five
/// points per element, refined by Newton's method on d/dξ |r(ξ) − p|² = 0 within its element;
/// `curve(element, ξ)` gives its [`ElementCurve`] there.
pub fn nearest_point<const D: usize>(
    p: SVector<f64, D>,
    elements: usize,
    curve: impl Fn(usize, f64) -> ElementCurve<D>,
) -> (usize, f64) {
    let distance = |(element, xi): (usize, f64)| (curve(element, xi).0[0] - p).norm();
    let mut best = (0, 0.0);
    for element in 0..elements {
        for k in 0..5 {
            let point = (element, f64::from(k) / 4.0);
            if distance(point) < distance(best) {
                best = point;
            }
        }
    }
    let (element, xi) = best;
    (element, refine_nearest(p, |xi| curve(element, xi), xi))
}

/// ξ ∈ [0, 1] of the point of an element (coordinates e, length l) nearest to p [m]: the nearest of
/// five points, refined by Newton's method on |r(ξ) − p|².
pub fn nearest_on_element(p: Vec2, e: &Vec8, l: f64) -> f64 {
    let distance = |xi: f64| (HermiteShape::at(xi, l).position(e) - p).norm_squared();
    let start = (0..5)
        .map(|k| f64::from(k) / 4.0)
        .min_by(|a, b| distance(*a).total_cmp(&distance(*b)))
        .expect("five samples");
    let curve = |xi: f64| {
        let shape = HermiteShape::at(xi, l);
        ([shape.position(e), shape.slope(e), shape.second_derivative(e)], l)
    };
    refine_nearest(p, curve, start)
}

/// Newton's method on d/dξ |r(ξ) − p|² = 0 from ξ, within [0, 1], on the element's `curve`.
fn refine_nearest<const D: usize>(p: SVector<f64, D>, curve: impl Fn(f64) -> ElementCurve<D>, mut xi: f64) -> f64 {
    for _ in 0..20 {
        let ([r, rx, rxx], l) = curve(xi);
        let d = r - p;
        let curvature = rx.norm_squared() + d.dot(&rxx);
        let step = d.dot(&rx) / curvature.max(0.5 * rx.norm_squared()) / l;
        let next = (xi - step).clamp(0.0, 1.0);
        // converged, or held at an end of the element
        let moved = (next - xi).abs();
        xi = next;
        if moved < 1e-14 {
            break;
        }
    }
    xi
}
