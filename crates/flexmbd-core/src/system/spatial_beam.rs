//! A spatial beam of the assembled system ([`AncfCable3d`] elements) and the points of it that
//! joints, loads and sensors attach to.

use crate::element::ancf_cable_3d::AncfCable3d;
use crate::element::hermite::HermiteShape;
use crate::element::strain_measure::StressCurvature;
use crate::error::{Error, Result};
use crate::geometry::{spline_through, BeamGeometry, Spline};
use crate::math::{Vec12, Vec3};
use crate::model::{BeamSpec, PathPoint, SectionSpec};
use crate::system::checks::spatial_vector;
use crate::system::BeamElements;

/// A spatial beam. Node j has the coordinates first_dof + 6j … first_dof + 6j + 5: x, y, z [m],
/// ∂x/∂s, ∂y/∂s, ∂z/∂s [1].
#[derive(Clone, Debug)]
pub struct SpatialBeam {
    /// Name of the beam.
    pub name: String,
    /// The map from arc length to element (of the beam's straight line laid along x).
    pub geometry: BeamGeometry,
    /// Elements in order along the beam.
    pub elements: BeamElements<AncfCable3d, 12>,
    /// The twelve coordinates of each element: its first node's, then its second's.
    pub element_dofs: Vec<[usize; 12]>,
    /// Index of the first coordinate of node 0.
    pub first_dof: usize,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// The cross-section (area A [m²], second moment I [m⁴], outer fibres [m]).
    pub section: SectionSpec,
}

/// The path a spatial beam starts along, with the map from arc length to element of a line of
/// the same length laid along x.
#[derive(Clone, Debug)]
pub struct BeamPath {
    curve: PathCurve,
    /// Length, mesh and the map from arc length to (element, ξ).
    pub geometry: BeamGeometry,
}

/// The curve of a spatial beam's path.
#[derive(Clone, Debug)]
enum PathCurve {
    /// From `start` [m] along the unit `direction`.
    Line { start: Vec3, direction: Vec3 },
    /// The not-a-knot cubic spline through points.
    Spline(Spline<3>),
}

impl BeamPath {
    /// The path of beam `b`: the straight line through its points (in order, each on the line from
    /// the first to the last within 1e-9 of its length), or one smooth curve through points
    /// (`{smooth = [...]}`, consecutive points distinct), meshed as `b.elements` says.
    pub fn new(b: &BeamSpec) -> Result<Self> {
        let item = b.name.as_str();
        let (curve, length) = match &b.points[..] {
            [PathPoint::Smooth(smooth)] => {
                let spline = spline_through(item, "points[0]", smooth, spatial_vector)?;
                let length = spline.length();
                (PathCurve::Spline(spline), length)
            }
            points => line(item, points)?,
        };
        let laid = [
            PathPoint::Point([0.0, 0.0].into()),
            PathPoint::Point([length, 0.0].into()),
        ];
        Ok(BeamPath {
            curve,
            geometry: BeamGeometry::new(item, &laid, &b.elements)?,
        })
    }

    /// Start position [m] and unit tangent of the point at arc length s [m].
    pub fn at(&self, s: f64) -> (Vec3, Vec3) {
        match &self.curve {
            PathCurve::Line { start, direction } => (start + direction * s, *direction),
            PathCurve::Spline(spline) => spline.at(s),
        }
    }
}

/// The points of `item`'s path, each [x, y, z] (or [x, y]); arcs are planar, and a curve is the
/// path's only item.
fn points(item: &str, points: &[PathPoint]) -> Result<Vec<Vec3>> {
    points
        .iter()
        .enumerate()
        .map(|(i, p)| match p {
            PathPoint::Point(v) => spatial_vector(item, &format!("points[{i}]"), v),
            _ => Err(Error::model(
                item,
                format!("points[{i}]"),
                "a spatial beam runs along a straight line through points [x, y, z] or along one smooth curve {smooth = [[x, y, z], …]}; arcs are planar",
            )),
        })
        .collect()
}

/// The straight line through `item`'s points, and its length [m].
fn line(item: &str, path: &[PathPoint]) -> Result<(PathCurve, f64)> {
    let points = points(item, path)?;
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return Err(Error::model(item, "points", "a beam needs at least two points"));
    };
    let length = (last - first).norm();
    if points.len() < 2 || length == 0.0 {
        return Err(Error::model(
            item,
            "points",
            "a beam needs two distinct points, its first and its last",
        ));
    }
    let d = (last - first) / length;
    let mut along = 0.0;
    for (i, p) in points.iter().enumerate() {
        let s = (p - first).dot(&d);
        if (p - first - d * s).norm() > 1e-9 * length || s < along - 1e-9 * length {
            return Err(Error::model(
                item,
                format!("points[{i}]"),
                "a spatial beam runs straight from its first point to its last, through its other points in order (or along one smooth curve)",
            ));
        }
        along = s;
    }
    Ok((
        PathCurve::Line {
            start: *first,
            direction: d,
        },
        length,
    ))
}

impl SpatialBeam {
    /// (ε − ε₀ + ε_p, the bending vector (1 − k₀/|b|) b [1/m], the unit tangent t) at the point
    /// (element, ξ) for the coordinates q (see [`AncfCable3d::section_deformation`]).
    pub fn section_deformation(&self, point: (usize, f64), q: &[f64], kind: StressCurvature) -> (f64, Vec3, Vec3) {
        let e = self.element_coordinates(point.0, q);
        let (strain, bending) = self.elements[point.0].section_deformation(&e, point.1, kind);
        (strain, bending, self.point(point).slope(q).normalize())
    }

    /// The element's twelve coordinates out of the system's coordinates q.
    pub fn element_coordinates(&self, element: usize, q: &[f64]) -> Vec12 {
        let dofs = &self.element_dofs[element];
        Vec12::from_fn(|i, _| q[dofs[i]])
    }

    /// The point at the element and ξ `(element, xi)`, a ξ within 1e-12 of a node taken as the node.
    pub fn point(&self, (element, xi): (usize, f64)) -> BeamPoint {
        let xi = match xi {
            x if x < 1e-12 => 0.0,
            x if x > 1.0 - 1e-12 => 1.0,
            x => x,
        };
        BeamPoint {
            dofs: self.element_dofs[element],
            xi,
            shape: HermiteShape::at(xi, self.geometry.element_length(element)),
        }
    }
}

/// A point of a spatial beam: r = Σᵢ Sᵢ(ξ) eᵢ and r′ = Σᵢ Sᵢ′(ξ) eᵢ over the element's four nodal
/// 3-vectors eᵢ. At a node (ξ = 0 or 1) it depends on that node's six coordinates only.
#[derive(Clone, Debug)]
pub struct BeamPoint {
    /// Global indices of the element's twelve coordinates.
    pub dofs: [usize; 12],
    /// Local coordinate ξ ∈ [0, 1].
    pub xi: f64,
    /// Shape functions at ξ.
    pub shape: HermiteShape,
}

impl BeamPoint {
    /// The shape functions that act on the point's coordinates ([`Self::dofs`]): all four inside
    /// the element, the node's two at a node.
    fn active<'a>(&self, w: &'a [f64; 4]) -> &'a [f64] {
        match self.xi {
            0.0 => &w[..2],
            1.0 => &w[2..],
            _ => w,
        }
    }

    /// Global indices of the coordinates the point depends on, three per nodal vector.
    pub fn dofs(&self) -> &[usize] {
        match self.xi {
            0.0 => &self.dofs[..6],
            1.0 => &self.dofs[6..],
            _ => &self.dofs,
        }
    }

    /// Weights of the nodal vectors in r (one per three of [`Self::dofs`]).
    pub fn position_weights(&self) -> &[f64] {
        self.active(&self.shape.s)
    }

    /// Weights of the nodal vectors in r′.
    pub fn slope_weights(&self) -> &[f64] {
        self.active(&self.shape.sx)
    }

    /// Σᵢ wᵢ xᵢ over the point's nodal vectors xᵢ of the system vector x.
    fn combine(&self, w: &[f64], x: &[f64]) -> Vec3 {
        let dofs = self.dofs();
        w.iter().enumerate().fold(Vec3::zeros(), |acc, (i, wi)| {
            acc + Vec3::new(x[dofs[3 * i]], x[dofs[3 * i + 1]], x[dofs[3 * i + 2]]) * *wi
        })
    }

    /// Position r [m] for the coordinates q (or its velocity, acceleration for q̇, q̈).
    pub fn position(&self, q: &[f64]) -> Vec3 {
        self.combine(self.position_weights(), q)
    }

    /// Slope r′ [1] for the coordinates q.
    pub fn slope(&self, q: &[f64]) -> Vec3 {
        self.combine(self.slope_weights(), q)
    }
}
