//! Geometry of a beam: its path, the smooth pieces (segments) it is meshed in, the corners
//! between them, its stress-free shape, and the map from arc length s [m] to (element, ξ).
//!
//! Segment k (a straight line, an arc or a smooth curve of the [`Path`]) gets
//! max(1, round(n·L_k/L)) of the beam's n elements (the longest segment takes the remainder), all
//! of arc length L_k/n_k, with the nodes on the curve and their slopes along its unit tangent.
//! Where the path runs on smoothly two segments share a node; at a corner each has its own and
//! the last node of one and the first of the next are welded (see [`crate::system`]). Elements
//! are numbered from 0 along the whole beam, nodes too, a corner's node being the last node of the
//! segment before it.

mod curve;
mod path;
#[cfg(test)]
mod tests;

pub use curve::{Curve, Spline};
pub(crate) use path::spline_through;
pub use path::{Path, SMOOTH_JOINT};

use crate::element::hermite::HermiteShape;
use crate::error::{Error, Result};
use crate::math::{Vec2, Vec8};
use crate::model::{Elements, NamedShape, PathPoint, ReferenceShape};

/// A smooth piece of a beam, meshed with elements of equal arc length.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Arc length at the segment's start [m].
    pub start_arc_length: f64,
    /// Length [m].
    pub length: f64,
    /// The piece of the path.
    pub curve: Curve,
    /// Whether it continues the segment before it smoothly, sharing that segment's last node.
    pub smooth_start: bool,
    /// Number of elements.
    pub elements: usize,
    /// Number of the segment's first element along the beam.
    pub first_element: usize,
    /// Number of the segment's first node among all the beam's nodes (corner nodes twice).
    pub first_node: usize,
    /// Arc length of each of its nodes from the segment's start [m] (elements + 1 values).
    node_arc_length: Vec<f64>,
}

impl Segment {
    /// Length of each of the segment's elements [m].
    pub fn element_length(&self) -> f64 {
        self.length / self.elements as f64
    }
}

/// The geometry of a beam (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct BeamGeometry {
    /// Name of the beam, for error messages.
    pub name: String,
    /// The smooth segments, in order along the beam.
    pub segments: Vec<Segment>,
}

fn error(item: &str, parameter: impl Into<String>, message: impl Into<String>) -> Error {
    Error::model(item, parameter, message)
}

impl BeamGeometry {
    /// Meshes the path `points` with `elements` (in all, or per segment); errors name beam `name`.
    pub fn new(name: &str, points: &[PathPoint], elements: &Elements) -> Result<Self> {
        let path = Path::new(name, "points", points, matches!(elements, Elements::Total(_)))?;
        let pieces = path.pieces.len();
        let lengths: Vec<f64> = path.pieces.iter().map(Curve::length).collect();
        let counts = match elements {
            Elements::Total(n) => shared_by_length(name, *n, &lengths)?,
            Elements::PerSegment(counts) => {
                if counts.len() != pieces {
                    return Err(error(
                        name,
                        "elements",
                        format!(
                            "{} counts given; the path has {pieces} segments (its straight lines, arcs and smooth curves, in order), one count each",
                            counts.len()
                        ),
                    ));
                }
                if let Some(k) = counts.iter().position(|&n| n < 1) {
                    return Err(error(
                        name,
                        format!("elements[{k}]"),
                        "0 is not allowed; every segment needs at least one element",
                    ));
                }
                counts.clone()
            }
        };
        let mut segments: Vec<Segment> = Vec::with_capacity(pieces);
        let (mut s0, mut first_element, mut next_node) = (0.0, 0, 0);
        for (k, (curve, &n)) in path.pieces.into_iter().zip(&counts).enumerate() {
            let length = lengths[k];
            let smooth_start = k > 0 && path.smooth[k - 1];
            let first_node = if smooth_start { next_node - 1 } else { next_node };
            let node_arc_length = (0..=n).map(|i| length * i as f64 / n as f64).collect();
            segments.push(Segment {
                start_arc_length: s0,
                length,
                curve,
                smooth_start,
                elements: n,
                first_element,
                first_node,
                node_arc_length,
            });
            s0 += length;
            first_element += n;
            next_node = first_node + n + 1;
        }
        Ok(BeamGeometry {
            name: name.to_string(),
            segments,
        })
    }

    /// Reference length [m].
    pub fn length(&self) -> f64 {
        self.segments.iter().map(|s| s.length).sum()
    }

    /// Number of elements.
    pub fn elements(&self) -> usize {
        self.segments.iter().map(|s| s.elements).sum()
    }

    /// Number of nodes, a corner's node counted once for each segment it ends or starts.
    pub fn nodes(&self) -> usize {
        let last = self.segments.last().expect("a beam has a segment");
        last.first_node + last.elements + 1
    }

    /// The segment holding element `element` and the element's index within it.
    pub fn segment_of(&self, element: usize) -> (&Segment, usize) {
        let seg = self
            .segments
            .iter()
            .rfind(|s| s.first_element <= element)
            .expect("element numbers start at 0");
        (seg, element - seg.first_element)
    }

    /// Length of element `element` [m].
    pub fn element_length(&self, element: usize) -> f64 {
        self.segment_of(element).0.element_length()
    }

    /// The two nodes of element `element`.
    pub fn element_nodes(&self, element: usize) -> [usize; 2] {
        let (seg, i) = self.segment_of(element);
        [seg.first_node + i, seg.first_node + i + 1]
    }

    /// Nodal coordinates [x, y, ∂x/∂s, ∂y/∂s] of every node in the start shape: on the path, with
    /// its unit tangent.
    pub fn start_nodes(&self) -> Vec<[f64; 4]> {
        let mut out = Vec::with_capacity(self.nodes());
        for seg in &self.segments {
            let first = usize::from(seg.smooth_start);
            out.extend(seg.node_arc_length[first..].iter().map(|&s| {
                let (p, t) = seg.curve.at(s);
                [p.x, p.y, t.x, t.y]
            }));
        }
        out
    }

    /// The eight start coordinates [r_A, r′_A, r_B, r′_B] of element `element`.
    /// A node shared by two segments is the first one's end, as in [`BeamGeometry::start_nodes`].
    pub fn start_coordinates(&self, element: usize) -> Vec8 {
        let (seg, i) = self.segment_of(element);
        let (pa, ta) = if i == 0 && seg.smooth_start {
            let before = self.segment_of(element - 1).0;
            before.curve.at(before.length)
        } else {
            seg.curve.at(seg.node_arc_length[i])
        };
        let (pb, tb) = seg.curve.at(seg.node_arc_length[i + 1]);
        Vec8::from_column_slice(&[pa.x, pa.y, ta.x, ta.y, pb.x, pb.y, tb.x, tb.y])
    }

    /// The stress-free coordinates of every element in the reference shape `shape`; an error names
    /// `reference_shape` when the shape cannot be laid on this beam.
    pub fn stress_free_coordinates(&self, shape: &ReferenceShape) -> Result<Vec<Vec8>> {
        let elements = 0..self.elements();
        match shape {
            ReferenceShape::Named(NamedShape::Start) => Ok(elements.map(|e| self.start_coordinates(e)).collect()),
            ReferenceShape::Named(NamedShape::Straight) => {
                if let Some((a, b)) = self.corners().next() {
                    let (s, turn) = (b.start_arc_length, corner_turn(a, b));
                    return Err(error(
                        &self.name,
                        "reference_shape",
                        format!(
                            "a straight reference shape needs a start path without corners; it turns by {:.4}° at s = {s} m (draw an arc there)",
                            turn.to_degrees()
                        ),
                    ));
                }
                Ok(elements
                    .map(|e| {
                        let l = self.element_length(e);
                        Vec8::from_column_slice(&[0.0, 0.0, 1.0, 0.0, l, 0.0, 1.0, 0.0])
                    })
                    .collect())
            }
            ReferenceShape::Path(points) => {
                let path = Path::new(&self.name, "reference_shape", points, true)?;
                let (length, own) = (self.length(), path.length());
                if (own - length).abs() > 1e-6 * length {
                    return Err(error(
                        &self.name,
                        "reference_shape",
                        format!(
                            "the reference shape is {own} m long and the start path {length} m; they must agree within 1e-6 (a stretch is `prestrain` or `natural_length`)"
                        ),
                    ));
                }
                let starts: Vec<(f64, f64)> = self
                    .corners()
                    .map(|(a, b)| (b.start_arc_length, corner_turn(a, b)))
                    .collect();
                let corners = path.corners();
                let matches = |(s, t): &(f64, f64), (u, v): &(f64, f64)| {
                    (s - u).abs() <= 1e-9 * length && (t - v).abs() < SMOOTH_JOINT
                };
                if corners.len() != starts.len() || !corners.iter().zip(&starts).all(|(a, b)| matches(a, b)) {
                    return Err(error(
                        &self.name,
                        "reference_shape",
                        format!(
                            "its corners (arc length [m], turn [rad]) {corners:?} must be the start path's {starts:?}: a corner is a rigid weld"
                        ),
                    ));
                }
                Ok(elements
                    .map(|e| {
                        let (seg, i) = self.segment_of(e);
                        let [sa, sb] = [i, i + 1].map(|j| seg.start_arc_length + seg.node_arc_length[j]);
                        let nudge = 1e-6 * (sb - sa);
                        let ((pa, ta), (pb, tb)) = (path.at(sa, sa + nudge), path.at(sb, sb - nudge));
                        Vec8::from_column_slice(&[pa.x, pa.y, ta.x, ta.y, pb.x, pb.y, tb.x, tb.y])
                    })
                    .collect())
            }
        }
    }

    /// The node of each node number along the beam (0 … elements): every segment's nodes but
    /// the first node of a segment after a corner.
    pub fn distinct_nodes(&self) -> Vec<usize> {
        let mut out = vec![0];
        for seg in &self.segments {
            out.extend(seg.first_node + 1..=seg.first_node + seg.elements);
        }
        out
    }

    /// The (segment before, segment after) of every corner.
    pub fn corners(&self) -> impl Iterator<Item = (&Segment, &Segment)> + '_ {
        self.segments
            .windows(2)
            .filter(|w| !w[1].smooth_start)
            .map(|w| (&w[0], &w[1]))
    }

    /// Element and ξ ∈ [0, 1] of the point at reference arc length s [m]: within a segment an
    /// interior node belongs to the element that starts there, a corner to the segment before
    /// it. None when s lies outside [0, length] (with a relative tolerance of 1e-12).
    pub fn locate(&self, s: f64) -> Option<(usize, f64)> {
        let total = self.length();
        if !(s >= -1e-12 * total && s <= total * (1.0 + 1e-12)) {
            return None;
        }
        let last = self.segments.len() - 1;
        let seg = self
            .segments
            .iter()
            .position(|g| s <= g.start_arc_length + g.length * (1.0 + 1e-12))
            .map_or(&self.segments[last], |k| &self.segments[k]);
        let local = (s - seg.start_arc_length).clamp(0.0, seg.length);
        let arcs = &seg.node_arc_length;
        let i = (arcs.partition_point(|&x| x <= local).max(1) - 1).min(seg.elements - 1);
        let xi = (local - arcs[i]) / seg.element_length();
        Some((seg.first_element + i, xi.clamp(0.0, 1.0)))
    }

    /// As [`BeamGeometry::locate`], but beyond the beam's ends the end element with ξ outside
    /// [0, 1] (its cubic continued), for a point that may slide off the beam.
    pub fn locate_extended(&self, s: f64) -> (usize, f64) {
        if let Some(point) = self.locate(s) {
            return point;
        }
        let last = self.elements() - 1;
        if s < 0.0 {
            (0, s / self.element_length(0))
        } else {
            (last, 1.0 + (s - self.length()) / self.element_length(last))
        }
    }

    /// As [`BeamGeometry::locate`], with an error naming `item` and `parameter` when s is outside.
    pub fn locate_for(&self, item: &str, parameter: &str, s: f64) -> Result<(usize, f64)> {
        if !s.is_finite() {
            return Err(error(
                item,
                parameter,
                format!("{s} is not allowed; it must be a finite number"),
            ));
        }
        self.locate(s).ok_or_else(|| {
            error(
                item,
                parameter,
                format!(
                    "{s} m is outside beam '{}', whose arc length runs from 0 to {} m",
                    self.name,
                    self.length()
                ),
            )
        })
    }

    /// Reference arc length [m] of the point ξ of element `element`.
    pub fn arc_length(&self, element: usize, xi: f64) -> f64 {
        let (seg, i) = self.segment_of(element);
        seg.start_arc_length + seg.node_arc_length[i] + xi * seg.element_length()
    }

    /// `per_element` equally spaced points ξ of every element, both ends included (element ends
    /// appear twice, once for each element, so jumps between elements show).
    pub fn grid(&self, per_element: usize) -> Vec<(usize, f64)> {
        let step = 1.0 / (per_element.max(2) - 1) as f64;
        (0..self.elements())
            .flat_map(|e| (0..per_element.max(2)).map(move |k| (e, (k as f64 * step).min(1.0))))
            .collect()
    }

    /// Position [m] and direction angle [rad] in the start shape of the point ξ of element
    /// `element`, as the element interpolates it.
    pub fn pose(&self, element: usize, xi: f64) -> (Vec2, f64) {
        let (e, shape) = (
            self.start_coordinates(element),
            HermiteShape::at(xi, self.element_length(element)),
        );
        let slope = shape.slope(&e);
        (shape.position(&e), slope.y.atan2(slope.x))
    }
}

/// `elements` shared over segments of `lengths` [m]: max(1, round(n·L_k/L)) each (ties to even),
/// the longest taking the remainder.
fn shared_by_length(name: &str, elements: usize, lengths: &[f64]) -> Result<Vec<usize>> {
    let pieces = lengths.len();
    if elements < pieces {
        return Err(error(
            name,
            "elements",
            format!("{elements} is not allowed; it must be an integer ≥ {pieces} (at least one element per segment)"),
        ));
    }
    let total: f64 = lengths.iter().sum();
    let shares: Vec<f64> = lengths.iter().map(|l| elements as f64 * l / total).collect();
    if !(total.is_finite() && shares.iter().all(|x| x.is_finite())) {
        return Err(error(
            name,
            "elements",
            "the length times the element count overflows the floating-point range (±1.8e308)",
        ));
    }
    let mut counts: Vec<i64> = shares.iter().map(|x| (x.round_ties_even() as i64).max(1)).collect();
    let longest = (0..pieces).fold(0, |best, k| if lengths[k] > lengths[best] { k } else { best });
    counts[longest] += elements as i64 - counts.iter().sum::<i64>();
    if counts.iter().any(|&n| n < 1) {
        return Err(error(
            name,
            "elements",
            format!("{elements} is too few for {pieces} segments"),
        ));
    }
    Ok(counts.into_iter().map(|n| n as usize).collect())
}

/// The angle [rad] the path turns through at the corner between segments `a` and `b`.
fn corner_turn(a: &Segment, b: &Segment) -> f64 {
    path::turn(&a.curve, &b.curve)
}
