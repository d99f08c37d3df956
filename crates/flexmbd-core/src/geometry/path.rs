//! A beam's path as smooth pieces: the items of [`PathPoint`] joined by straight lines, collinear
//! lines merged, and at each joint whether the tangent runs on (smooth) or turns (a corner).

use super::curve::{distance, Curve, Spline};
use crate::error::{Error, Result};
use crate::math::{cross, Vec2};
use crate::model::{Arc, PathPoint, Smooth};
use nalgebra::SVector;

/// Tangents closer than this [rad] at a joint run on smoothly; farther apart they make a corner.
pub const SMOOTH_JOINT: f64 = 1e-6;

/// The smooth pieces of a path, in order.
#[derive(Clone, Debug, PartialEq)]
pub struct Path {
    /// The pieces.
    pub pieces: Vec<Curve>,
    /// Whether piece k + 1 continues piece k's tangent (one entry per joint).
    pub smooth: Vec<bool>,
}

/// Checks `v` of `item`'s `parameter` is finite.
fn finite_point(item: &str, parameter: &str, p: &[f64; 2]) -> Result<Vec2> {
    if p.iter().all(|x| x.is_finite()) {
        Ok(Vec2::new(p[0], p[1]))
    } else {
        Err(Error::model(item, parameter, format!("{p:?} must be finite")))
    }
}

/// The arc's curve, its numbers checked.
fn arc(item: &str, at: &str, a: &Arc) -> Result<Curve> {
    let centre = finite_point(item, &format!("{at}.centre"), &a.centre)?;
    if !(a.radius.is_finite() && a.radius > 0.0) {
        return Err(Error::model(
            item,
            format!("{at}.radius"),
            format!("{} m is not allowed; the radius must be a finite length > 0", a.radius),
        ));
    }
    for (field, angle) in [("start_angle", a.start_angle), ("end_angle", a.end_angle)] {
        if !angle.is_finite() {
            return Err(Error::model(
                item,
                format!("{at}.{field}"),
                format!("{angle} must be finite"),
            ));
        }
    }
    let sweep = a.end_angle - a.start_angle;
    if sweep == 0.0 || sweep.abs() > std::f64::consts::TAU * (1.0 + 1e-12) {
        return Err(Error::model(
            item,
            format!("{at}.end_angle"),
            format!(
                "the arc turns by {sweep} rad from start_angle to end_angle; it must turn by more than 0 and at most one full turn (2π rad)"
            ),
        ));
    }
    Ok(Curve::Arc {
        centre,
        radius: a.radius,
        start_angle: a.start_angle,
        sweep: sweep.clamp(-std::f64::consts::TAU, std::f64::consts::TAU),
    })
}

/// The smooth curve `s` at `at` of `item`'s path, its numbers checked.
fn smooth(item: &str, at: &str, s: &Smooth) -> Result<Curve> {
    spline_through(item, at, s, crate::system::checks::planar_vector).map(Curve::Spline)
}

/// The spline through the points of the smooth curve `s` at `at` of `item`'s path (at least two,
/// consecutive ones distinct), each read by `vector` (two or three components).
pub(crate) fn spline_through<const D: usize>(
    item: &str,
    at: &str,
    s: &Smooth,
    vector: fn(&str, &str, &crate::model::Vector) -> Result<SVector<f64, D>>,
) -> Result<Spline<D>> {
    if s.smooth.len() < 2 {
        return Err(Error::model(
            item,
            format!("{at}.smooth"),
            format!("a smooth curve needs at least two points, got {}", s.smooth.len()),
        ));
    }
    let points = (s.smooth.iter().enumerate())
        .map(|(j, p)| vector(item, &format!("{at}.smooth[{j}]"), p))
        .collect::<Result<Vec<_>>>()?;
    for (j, w) in points.windows(2).enumerate() {
        if (w[1] - w[0]).norm() == 0.0 {
            return Err(Error::model(
                item,
                format!("{at}.smooth[{}]", j + 1),
                format!(
                    "smooth[{j}] and smooth[{}] coincide; a curve's points must be distinct",
                    j + 1
                ),
            ));
        }
    }
    Ok(Spline::through(&points))
}

impl Path {
    /// The path through `points` of `item`'s `parameter` (`points` or `reference_shape`), its
    /// consecutive collinear lines merged into one where `merge`.
    pub fn new(item: &str, parameter: &str, points: &[PathPoint], merge: bool) -> Result<Path> {
        let curves = points
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let at = format!("{parameter}[{i}]");
                match p {
                    PathPoint::Point(p) => crate::system::checks::planar_vector(item, &at, p).map(|p| (p, None)),
                    PathPoint::Arc(a) => arc(item, &at, a).map(|c| (c.at(0.0).0, Some(c))),
                    PathPoint::Smooth(s) => smooth(item, &at, s).map(|c| (c.at(0.0).0, Some(c))),
                }
            })
            .collect::<Result<Vec<_>>>()?;
        // points closer than this are the same point: a nanometre on a metre
        let extent = curves
            .iter()
            .flat_map(|(p, c)| {
                [
                    p.amax(),
                    c.as_ref().map_or(0.0, |c| c.at(c.length()).0.amax() + c.length()),
                ]
            })
            .fold(0.0, f64::max);
        let tolerance = 1e-9 * extent.max(f64::MIN_POSITIVE);
        let mut pieces: Vec<Curve> = Vec::new();
        let mut end: Option<Vec2> = None;
        for (i, (start, curve)) in curves.into_iter().enumerate() {
            if let Some(previous) = end {
                let gap = distance(previous, start);
                if !gap.is_finite() {
                    return Err(Error::model(
                        item,
                        format!("{parameter}[{i}]"),
                        format!(
                            "{parameter}[{}] and {parameter}[{i}] give a length beyond the floating-point range (±1.8e308)",
                            i - 1
                        ),
                    ));
                }
                if gap > tolerance {
                    pieces.push(Curve::line(previous, start));
                } else if curve.is_none() {
                    return Err(Error::model(
                        item,
                        format!("{parameter}[{i}]"),
                        format!(
                            "{parameter}[{}] and {parameter}[{i}] coincide; segments need a length > 0",
                            i - 1
                        ),
                    ));
                }
            }
            end = Some(match curve {
                Some(c) => {
                    let last = c.at(c.length()).0;
                    pieces.push(c);
                    last
                }
                None => start,
            });
        }
        if pieces.is_empty() {
            return Err(Error::model(
                item,
                parameter,
                format!(
                    "at least two points (or an arc or a smooth curve) are needed, got {}",
                    points.len()
                ),
            ));
        }
        let merged = if merge { merge_collinear_lines(pieces) } else { pieces };
        let smooth = merged
            .windows(2)
            .map(|w| turn(&w[0], &w[1]).abs() < SMOOTH_JOINT)
            .collect();
        Ok(Path { pieces: merged, smooth })
    }

    /// Length [m].
    pub fn length(&self) -> f64 {
        self.pieces.iter().map(Curve::length).sum()
    }

    /// Arc length [m] and turning angle [rad] (counter-clockwise positive) of each corner.
    pub fn corners(&self) -> Vec<(f64, f64)> {
        let mut s = 0.0;
        let mut out = Vec::new();
        for (k, w) in self.pieces.windows(2).enumerate() {
            s += w[0].length();
            if !self.smooth[k] {
                out.push((s, turn(&w[0], &w[1])));
            }
        }
        out
    }

    /// Point and unit tangent at arc length s [m] of the piece that holds `inside`, an arc
    /// length on the same side of any joint as s (so that a corner's side is told).
    pub fn at(&self, s: f64, inside: f64) -> (Vec2, Vec2) {
        let mut start = 0.0;
        let last = self.pieces.len() - 1;
        for (k, piece) in self.pieces.iter().enumerate() {
            if inside <= start + piece.length() || k == last {
                return piece.at(s - start);
            }
            start += piece.length();
        }
        unreachable!("a path has a piece")
    }
}

/// The angle [rad] the tangent turns through from the end of `a` to the start of `b`.
pub(super) fn turn(a: &Curve, b: &Curve) -> f64 {
    let (t0, t1) = (a.at(a.length()).1, b.at(0.0).1);
    cross(t0, t1).atan2(t0.dot(&t1))
}

/// Consecutive lines in the same direction as one line.
fn merge_collinear_lines(pieces: Vec<Curve>) -> Vec<Curve> {
    let mut out: Vec<Curve> = Vec::with_capacity(pieces.len());
    for piece in pieces {
        if let (Some(Curve::Line { start, direction, .. }), Curve::Line { direction: d, .. }) = (out.last(), &piece) {
            if cross(*direction, *d).abs() < 1e-12 && direction.dot(d) > 0.0 {
                let (start, end) = (*start, piece.at(piece.length()).0);
                *out.last_mut().expect("a line before") = Curve::line(start, end);
                continue;
            }
        }
        out.push(piece);
    }
    out
}
