//! Where a beam element meets an obstacle: the penetration δ(ξ) of its surface, the boxes of the
//! broad phase, the intervals of ξ where δ > 0 found exactly, and the smallest gap.

use super::{Contact, ObstacleState, Shape};
use crate::element::hermite::HermiteShape;
use crate::math::{Vec2, Vec8};

/// Samples of the penetration per element.
pub(super) const SAMPLES: usize = 8;

/// An axis-aligned box [min, max] [m].
#[derive(Clone, Copy, Debug)]
pub struct BoundingBox {
    /// Lower corner.
    pub min: Vec2,
    /// Upper corner.
    pub max: Vec2,
}

impl BoundingBox {
    /// The box of an element's Bézier control points r_A, r_A + (l/3) r′_A, r_B − (l/3) r′_B, r_B,
    /// which holds its cubic centre line (coordinates e, length l).
    pub fn of_element(e: &Vec8, l: f64) -> Self {
        let (ra, rb) = (Vec2::new(e[0], e[1]), Vec2::new(e[4], e[5]));
        let control = [
            ra + Vec2::new(e[2], e[3]) * (l / 3.0),
            rb - Vec2::new(e[6], e[7]) * (l / 3.0),
            rb,
        ];
        control
            .iter()
            .fold(BoundingBox { min: ra, max: ra }, |b, p| BoundingBox {
                min: b.min.inf(p),
                max: b.max.sup(p),
            })
    }

    /// The distance between this box and `other` (0 where they overlap) [m].
    pub fn distance(&self, other: &Self) -> f64 {
        let gap = (other.min - self.max).sup(&(self.min - other.max)).sup(&Vec2::zeros());
        gap.norm()
    }

    /// The distance from the point p to this box (0 inside) [m].
    pub fn distance_to(&self, p: Vec2) -> f64 {
        (p - p.sup(&self.min).inf(&self.max)).norm()
    }

    /// The box around this and `other`.
    pub fn union(&self, other: &Self) -> Self {
        BoundingBox {
            min: self.min.inf(&other.min),
            max: self.max.sup(&other.max),
        }
    }

    fn corners(&self) -> [Vec2; 4] {
        let (a, b) = (self.min, self.max);
        [a, Vec2::new(b.x, a.y), b, Vec2::new(a.x, b.y)]
    }
}

/// The root of g in [a, b] where g(a) = ga and g(b) = gb differ in sign, to round-off in ξ, by the
/// Illinois variant of regula falsi (superlinear, never leaving the bracket).
pub(in crate::system) fn bracketed_root(
    g: impl Fn(f64) -> f64,
    (mut a, mut ga): (f64, f64),
    (mut b, mut gb): (f64, f64),
) -> f64 {
    let mut side = 0;
    for _ in 0..100 {
        if (b - a).abs() <= 1e-15 {
            break;
        }
        let x = (a * gb - b * ga) / (gb - ga);
        let gx = g(x);
        if gx == 0.0 {
            return x;
        }
        if (gx > 0.0) == (gb > 0.0) {
            (b, gb) = (x, gx);
            if side == -1 {
                ga *= 0.5;
            }
            side = -1;
        } else {
            (a, ga) = (x, gx);
            if side == 1 {
                gb *= 0.5;
            }
            side = 1;
        }
    }
    0.5 * (a + b)
}

/// (ξ, δ) at the samples and at the maxima of δ between them, in order, of δ(ξ) given with dδ/dξ
/// by `at`, the maxima only between samples that both lie clear: between breaks δ changes sign at
/// most once.
fn breaks(at: &impl Fn(f64) -> (f64, f64)) -> Vec<(f64, f64)> {
    let mut breaks: Vec<(f64, f64)> = Vec::with_capacity(2 * SAMPLES + 1);
    let mut previous = (0.0, at(0.0));
    breaks.push((0.0, previous.1 .0));
    for k in 1..=SAMPLES {
        let xi = k as f64 / SAMPLES as f64;
        let here = (xi, at(xi));
        if previous.1 .1 > 0.0 && here.1 .1 < 0.0 && previous.1 .0 <= 0.0 && here.1 .0 <= 0.0 {
            // a maximum of δ between samples that both lie clear, where dδ/dξ changes sign: a
            // penetration between them (where either penetrates, the sign change brackets the
            // one root without it)
            let m = bracketed_root(|x| at(x).1, (previous.0, previous.1 .1), (xi, here.1 .1));
            breaks.push((m, at(m).0));
        }
        breaks.push((xi, here.1 .0));
        previous = here;
    }
    breaks
}

/// The intervals of ξ ∈ [0, 1] where δ(ξ) > 0, δ and dδ/dξ given by `at` (continuous in ξ).
pub(in crate::system) fn penetrated_intervals(at: impl Fn(f64) -> (f64, f64)) -> Vec<(f64, f64)> {
    let breaks = breaks(&at);
    // δ changes sign at most once between breaks: one root where it does
    let root = |a: (f64, f64), b: (f64, f64)| bracketed_root(|x| at(x).0, a, b);
    let mut out = Vec::new();
    let mut start = (breaks[0].1 > 0.0).then_some(0.0);
    for w in breaks.windows(2) {
        let (inside_a, inside_b) = (w[0].1 > 0.0, w[1].1 > 0.0);
        if inside_a != inside_b {
            let x = root(w[0], w[1]);
            match start.take() {
                Some(s) => out.push((s, x)),
                None => start = Some(x),
            }
        }
    }
    if let Some(s) = start {
        out.push((s, 1.0));
    }
    out
}

impl Contact {
    /// Penetration δ of the surface at centre-line point r: h − n·(r − p₀) for a line,
    /// R + h − |r − c| for a circle.
    fn penetration_at(&self, o: &ObstacleState, r: Vec2) -> f64 {
        match o.shape {
            Shape::Line(n) => self.offset - n.dot(&(r - o.point)),
            Shape::Circle(radius) => radius + self.offset - (r - o.point).norm(),
        }
    }

    /// Penetration δ and dδ/dξ at ξ of an element of length l with coordinates e.
    pub(super) fn penetration(&self, o: &ObstacleState, e: &Vec8, l: f64, xi: f64) -> (f64, f64) {
        let shape = HermiteShape::at(xi, l);
        let (r, r_xi) = (shape.position(e), shape.slope(e) * l);
        let rate = match o.shape {
            Shape::Line(n) => -n.dot(&r_xi),
            Shape::Circle(_) => {
                let d = r - o.point;
                -d.dot(&r_xi) / d.norm()
            }
        };
        (self.penetration_at(o, r), rate)
    }

    /// A lower bound of the gap between the obstacle and the surface of any centre line inside the box
    /// (negative where they may touch).
    pub fn clearance(&self, o: &ObstacleState, b: &BoundingBox) -> f64 {
        match o.shape {
            Shape::Line(n) => {
                b.corners()
                    .iter()
                    .map(|p| n.dot(&(p - o.point)))
                    .fold(f64::INFINITY, f64::min)
                    - self.offset
            }
            Shape::Circle(radius) => {
                let nearest = o.point.sup(&b.min).inf(&b.max);
                (o.point - nearest).norm() - radius - self.offset
            }
        }
    }

    /// Whether the element (its Bézier control points bound the cubic) may reach the obstacle.
    pub(super) fn may_touch(&self, o: &ObstacleState, e: &Vec8, l: f64) -> bool {
        self.clearance(o, &BoundingBox::of_element(e, l)) < 0.0
    }

    /// The intervals of ξ ∈ [0, 1] where δ > 0.
    pub(super) fn penetrated(&self, o: &ObstacleState, e: &Vec8, l: f64) -> Vec<(f64, f64)> {
        penetrated_intervals(|xi| self.penetration(o, e, l, xi))
    }

    /// The largest α ∈ [0, 1] for which an element moving from `e[0]` towards `e[1]` (its obstacle from
    /// `o[0]` towards `o[1]`, both linearly) takes none of its samples deeper into the obstacle than
    /// `depth` [m] beyond where it was, max(δ₀, 0), or where the obstacle alone takes it, the sample
    /// at `e[0]` against `o[1]` (a driven obstacle pressed in): a longer step could carry the
    /// surface into or through it.
    pub fn step_length(&self, o: [&ObstacleState; 2], e: [&Vec8; 2], l: f64, depth: f64) -> f64 {
        let mut alpha: f64 = 1.0;
        for k in 0..=SAMPLES {
            let shape = HermiteShape::at(k as f64 / SAMPLES as f64, l);
            let (r0, r1) = (shape.position(e[0]), shape.position(e[1]));
            let was = self
                .penetration_at(o[0], r0)
                .max(self.penetration_at(o[1], r0))
                .max(0.0);
            match o[0].shape {
                Shape::Line(_) => {
                    let (d0, d1) = (self.penetration_at(o[0], r0), self.penetration_at(o[1], r1));
                    if d1 > was + depth {
                        alpha = alpha.min((was + depth - d0) / (d1 - d0));
                    }
                }
                Shape::Circle(radius) => {
                    // |d₀ + α Δ| = ρ, the distance from the centre at the allowed depth
                    let d0 = r0 - o[0].point;
                    let step = (r1 - o[1].point) - d0;
                    let rho = radius + self.offset - (was + depth);
                    let (a, b, c) = (step.norm_squared(), 2.0 * d0.dot(&step), d0.norm_squared() - rho * rho);
                    let discriminant = b * b - 4.0 * a * c;
                    if rho > 0.0 && b < 0.0 && discriminant >= 0.0 {
                        let root = (-b - discriminant.sqrt()) / (2.0 * a);
                        if root < 1.0 {
                            alpha = alpha.min(root.max(0.0));
                        }
                    }
                }
            }
        }
        alpha
    }

    /// The smallest gap over the element and the ξ where it is (samples and maxima of δ).
    pub fn element_gap(&self, o: &ObstacleState, e: &Vec8, l: f64) -> (f64, f64) {
        let mut best = (f64::INFINITY, 0.0);
        for k in 0..=4 * SAMPLES {
            let xi = k as f64 / (4 * SAMPLES) as f64;
            let gap = -self.penetration(o, e, l, xi).0;
            if gap < best.0 {
                best = (gap, xi);
            }
        }
        // refine on dδ/dξ = 0 near the best sample
        let (a, b) = (
            (best.1 - 0.25 / SAMPLES as f64).max(0.0),
            (best.1 + 0.25 / SAMPLES as f64).min(1.0),
        );
        let slope = |x: f64| self.penetration(o, e, l, x).1;
        let (sa, sb) = (slope(a), slope(b));
        if sa > 0.0 && sb < 0.0 {
            let m = bracketed_root(slope, (a, sa), (b, sb));
            let gap = -self.penetration(o, e, l, m).0;
            if gap < best.0 {
                best = (gap, m);
            }
        }
        best
    }
}
