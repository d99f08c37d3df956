//! The smooth pieces of a beam's path, each parametrized by its arc length s ∈ [0, length]:
//! straight lines, circular arcs and not-a-knot cubic splines through points.

use crate::math::{gauss_legendre_unit, Vec2};
use crate::spline::{self, Ends};
use nalgebra::SVector;

/// |b − a| [m] without overflow in the squares.
pub fn distance(a: Vec2, b: Vec2) -> f64 {
    (b.x - a.x).hypot(b.y - a.y)
}

/// A smooth piece of a path.
#[derive(Clone, Debug, PartialEq)]
pub enum Curve {
    /// The line from `start` along the unit `direction`, `length` long [m].
    Line {
        /// First point [m].
        start: Vec2,
        /// Unit direction.
        direction: Vec2,
        /// Length [m].
        length: f64,
    },
    /// The arc c + R (cos θ, sin θ), θ = θ₀ + s/R·sign(sweep).
    Arc {
        /// Centre c [m].
        centre: Vec2,
        /// Radius R [m].
        radius: f64,
        /// θ₀ [rad].
        start_angle: f64,
        /// θ₁ − θ₀ [rad]: counter-clockwise where positive.
        sweep: f64,
    },
    /// A cubic spline through points.
    Spline(Spline<2>),
}

impl Curve {
    /// The line from `a` to `b` [m] (distinct points).
    pub fn line(a: Vec2, b: Vec2) -> Curve {
        let length = distance(a, b);
        Curve::Line {
            start: a,
            direction: (b - a) / length,
            length,
        }
    }

    /// Length [m].
    pub fn length(&self) -> f64 {
        match self {
            Curve::Line { length, .. } => *length,
            Curve::Arc { radius, sweep, .. } => radius * sweep.abs(),
            Curve::Spline(s) => s.length(),
        }
    }

    /// Point [m] and unit tangent at arc length s [m] from the curve's start (clamped to the curve).
    pub fn at(&self, s: f64) -> (Vec2, Vec2) {
        let s = s.clamp(0.0, self.length());
        match self {
            Curve::Line { start, direction, .. } => (start + direction * s, *direction),
            Curve::Arc {
                centre,
                radius,
                start_angle,
                sweep,
            } => {
                let sign = sweep.signum();
                let theta = start_angle + sign * s / radius;
                let (sin, cos) = theta.sin_cos();
                (centre + Vec2::new(cos, sin) * *radius, Vec2::new(-sin, cos) * sign)
            }
            Curve::Spline(spline) => spline.at(s),
        }
    }
}

/// The not-a-knot cubic spline r(u) through points pᵢ of D dimensions (x(u), y(u) in the plane,
/// and z(u) in space) at the chord-length parameters uᵢ = Σ |pₖ₊₁ − pₖ|, with the arc length at
/// each point by Gauss–Legendre quadrature.
#[derive(Clone, Debug, PartialEq)]
pub struct Spline<const D: usize> {
    knots: Vec<f64>,
    coordinates: [Vec<f64>; D],
    moments: [Vec<f64>; D],
    /// Arc length at each knot [m].
    arc: Vec<f64>,
}

/// Sub-intervals of each quadrature over a knot interval (five Gauss points each): the speed
/// |r′(u)| of a spline piece is smooth, so the arc length is exact to round-off for pieces that
/// turn by less than a right angle.
const QUADRATURE_PARTS: usize = 4;

impl<const D: usize> Spline<D> {
    /// The spline through `points` (at least two, consecutive ones distinct) [m].
    pub fn through(points: &[SVector<f64, D>]) -> Spline<D> {
        let mut knots = vec![0.0];
        for w in points.windows(2) {
            knots.push(knots.last().copied().unwrap_or(0.0) + (w[1] - w[0]).norm());
        }
        let coordinates: [Vec<f64>; D] = std::array::from_fn(|k| points.iter().map(|p| p[k]).collect());
        let moments = std::array::from_fn(|k| spline::moments(&knots, &coordinates[k], Ends::NotAKnot));
        let mut spline = Spline {
            knots,
            coordinates,
            moments,
            arc: vec![0.0],
        };
        for i in 0..spline.knots.len() - 1 {
            let next = spline.arc[i] + spline.arc_from_knot(i, spline.knots[i + 1]);
            spline.arc.push(next);
        }
        spline
    }

    /// Length [m].
    pub fn length(&self) -> f64 {
        self.arc.last().copied().unwrap_or(0.0)
    }

    /// r′(u).
    fn derivative(&self, u: f64) -> SVector<f64, D> {
        SVector::from_fn(|k, _| spline::evaluate(&self.knots, &self.coordinates[k], &self.moments[k], u).first)
    }

    /// ∫ |r′| du from knot i to u.
    fn arc_from_knot(&self, i: usize, u: f64) -> f64 {
        let (points, weights) = gauss_legendre_unit(5);
        let h = (u - self.knots[i]) / QUADRATURE_PARTS as f64;
        (0..QUADRATURE_PARTS)
            .map(|part| {
                let a = self.knots[i] + part as f64 * h;
                points
                    .iter()
                    .zip(weights)
                    .map(|(x, w)| w * self.derivative(a + x * h).norm())
                    .sum::<f64>()
                    * h
            })
            .sum()
    }

    /// Point and unit tangent at arc length s [m] (clamped to the curve): u(s) by Newton's method
    /// on the arc length within the knot interval that holds s, kept inside it.
    pub fn at(&self, s: f64) -> (SVector<f64, D>, SVector<f64, D>) {
        let s = s.clamp(0.0, self.length());
        let i = (self.arc.partition_point(|&a| a <= s).max(1) - 1).min(self.knots.len() - 2);
        let (u0, u1) = (self.knots[i], self.knots[i + 1]);
        let fraction = (s - self.arc[i]) / (self.arc[i + 1] - self.arc[i]);
        let mut u = u0 + fraction * (u1 - u0);
        for _ in 0..50 {
            let step = (self.arc[i] + self.arc_from_knot(i, u) - s) / self.derivative(u).norm();
            u = (u - step).clamp(u0, u1);
            if step.abs() <= 1e-14 * (u1 - u0) {
                break;
            }
        }
        let r = SVector::from_fn(|k, _| spline::evaluate(&self.knots, &self.coordinates[k], &self.moments[k], u).value);
        (r, self.derivative(u).normalize())
    }
}
