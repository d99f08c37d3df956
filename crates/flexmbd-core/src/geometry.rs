//! Reference geometry of a beam: its polyline, the straight segments it is meshed in, the corners
//! between them, and the map from reference arc length s [m] to (element, ξ).
//!
//! Collinear points are merged, so only real corners split a beam. Segment k gets
//! max(1, round(n·L_k/L)) of the beam's n elements (the longest segment takes the remainder), all
//! of length L_k/n_k. Every segment has its own nodes; at a corner the last node of one segment and
//! the first of the next are welded (see [`crate::system`]). Elements are numbered from 0 along
//! the whole beam, nodes too, a corner's node being the last node of the segment before it.

use crate::error::{Error, Result};
use crate::math::Vec2;

/// A straight run of a beam, meshed with equal elements.
#[derive(Clone, Debug, PartialEq)]
pub struct Segment {
    /// Reference arc length at the segment's start [m].
    pub start_arc_length: f64,
    /// Length [m].
    pub length: f64,
    /// Start point [m].
    pub start: Vec2,
    /// Unit direction.
    pub direction: Vec2,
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

/// The reference geometry of a beam (SI units).
#[derive(Clone, Debug, PartialEq)]
pub struct BeamGeometry {
    /// Name of the beam, for error messages.
    pub name: String,
    /// The straight segments, in order along the beam.
    pub segments: Vec<Segment>,
}

fn error(item: &str, parameter: impl Into<String>, message: impl Into<String>) -> Error {
    Error::model(item, parameter, message)
}

impl BeamGeometry {
    /// Meshes the polyline `points` [m] with `elements` elements in all; errors name beam `name`.
    pub fn new(name: &str, points: &[[f64; 2]], elements: usize) -> Result<Self> {
        if points.len() < 2 {
            return Err(error(
                name,
                "points",
                format!("at least two points are needed, got {}", points.len()),
            ));
        }
        for (i, p) in points.iter().enumerate() {
            if !(p[0].is_finite() && p[1].is_finite()) {
                return Err(error(name, format!("points[{i}]"), format!("{p:?} must be finite")));
            }
        }
        if elements < points.len() - 1 {
            return Err(error(
                name,
                "elements",
                format!(
                    "{elements} is not allowed; it must be an integer ≥ {} (at least one element per segment)",
                    points.len() - 1
                ),
            ));
        }
        let pts: Vec<Vec2> = points.iter().map(|p| Vec2::new(p[0], p[1])).collect();
        let distance = |a: Vec2, b: Vec2| (b.x - a.x).hypot(b.y - a.y);
        let lengths: Vec<f64> = pts.windows(2).map(|w| distance(w[0], w[1])).collect();
        if let Some(i) = lengths.iter().position(|l| !l.is_finite()) {
            return Err(error(
                name,
                format!("points[{}]", i + 1),
                format!(
                    "points[{i}] and points[{}] give a length beyond the floating-point range (±1.8e308)",
                    i + 1
                ),
            ));
        }
        if let Some(i) = lengths.iter().position(|&l| l <= 0.0) {
            return Err(error(
                name,
                format!("points[{}]", i + 1),
                format!("points[{i}] and points[{}] coincide; segments need a length > 0", i + 1),
            ));
        }
        // straight runs [first point, last point]: only real corners split the beam
        let mut runs: Vec<(usize, usize)> = vec![(0, 1)];
        for i in 1..pts.len() - 1 {
            let d0 = (pts[i] - pts[i - 1]) / lengths[i - 1];
            let d1 = (pts[i + 1] - pts[i]) / lengths[i];
            let run = runs.last_mut().expect("one run at least");
            if (d0.x * d1.y - d0.y * d1.x).abs() < 1e-12 && d0.dot(&d1) > 0.0 {
                run.1 = i + 1;
            } else {
                runs.push((i, i + 1));
            }
        }
        let run_lengths: Vec<f64> = runs.iter().map(|&(a, b)| distance(pts[a], pts[b])).collect();
        let total: f64 = run_lengths.iter().sum();
        let shares: Vec<f64> = run_lengths.iter().map(|l| elements as f64 * l / total).collect();
        if !(total.is_finite() && shares.iter().all(|x| x.is_finite())) {
            return Err(error(
                name,
                "elements",
                "the length times the element count overflows the floating-point range (±1.8e308)",
            ));
        }
        let mut counts: Vec<i64> = shares.iter().map(|x| (x.round_ties_even() as i64).max(1)).collect();
        let longest = (0..runs.len()).fold(0, |best, k| if run_lengths[k] > run_lengths[best] { k } else { best });
        counts[longest] += elements as i64 - counts.iter().sum::<i64>();
        if counts.iter().any(|&n| n < 1) {
            return Err(error(
                name,
                "elements",
                format!("{elements} is too few for {} segments", runs.len()),
            ));
        }
        let mut segments = Vec::with_capacity(runs.len());
        let (mut s0, mut first_element, mut first_node) = (0.0, 0, 0);
        for ((&(a, b), &length), &n) in runs.iter().zip(&run_lengths).zip(&counts) {
            let n = n as usize;
            let le = length / n as f64;
            let mut node_arc_length = vec![0.0];
            for i in 0..n {
                node_arc_length.push(node_arc_length[i] + le);
            }
            segments.push(Segment {
                start_arc_length: s0,
                length,
                start: pts[a],
                direction: (pts[b] - pts[a]) / length,
                elements: n,
                first_element,
                first_node,
                node_arc_length,
            });
            s0 += length;
            first_element += n;
            first_node += n + 1;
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
        self.segments.iter().map(|s| s.elements + 1).sum()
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

    /// Reference nodal coordinates [x, y, ∂x/∂s, ∂y/∂s] of every node.
    pub fn reference_nodes(&self) -> Vec<[f64; 4]> {
        let mut out = Vec::with_capacity(self.nodes());
        for seg in &self.segments {
            let le = seg.element_length();
            let (p, d) = (seg.start, seg.direction);
            out.extend((0..=seg.elements).map(|i| [p.x + i as f64 * le * d.x, p.y + i as f64 * le * d.y, d.x, d.y]));
        }
        out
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

    /// The (last node before, first node after) of every corner.
    pub fn corners(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.segments
            .windows(2)
            .map(|w| (w[0].first_node + w[0].elements, w[1].first_node))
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

    /// Reference position [m] and direction angle [rad] of the point ξ of element `element`.
    pub fn pose(&self, element: usize, xi: f64) -> (Vec2, f64) {
        let (seg, i) = self.segment_of(element);
        let along = seg.node_arc_length[i] + xi * seg.element_length();
        (
            seg.start + seg.direction * along,
            seg.direction.y.atan2(seg.direction.x),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_l_shaped_beam_splits_at_its_corner_and_merges_collinear_points() {
        let g = BeamGeometry::new("L", &[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [1.0, 0.5]], 6).unwrap();
        assert_eq!(g.segments.len(), 2);
        assert_eq!((g.segments[0].elements, g.segments[1].elements), (4, 2));
        assert_eq!(g.nodes(), 8);
        assert_eq!(g.corners().collect::<Vec<_>>(), vec![(4, 5)]);
        assert_eq!(g.distinct_nodes(), vec![0, 1, 2, 3, 4, 6, 7]);
        // the corner belongs to the segment before it; just past it, the segment after
        assert_eq!(g.locate(1.0), Some((3, 1.0)));
        let (e, xi) = g.locate(1.0 + 0.125).unwrap();
        assert_eq!(e, 4);
        assert!((xi - 0.5).abs() < 1e-12);
        assert!((g.arc_length(e, xi) - 1.125).abs() < 1e-15);
        let (p, angle) = g.pose(e, xi);
        assert!((p - Vec2::new(1.0, 0.125)).norm() < 1e-15);
        assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-15);
        assert_eq!(g.locate(1.5 + 1e-9), None);
    }

    #[test]
    fn elements_are_shared_by_length_with_ties_to_even() {
        // 5 elements over 1.5 m and 1 m: 3 and 2 (5 · 1/2.5 = 2.0)
        let g = BeamGeometry::new("b", &[[0.0, 0.0], [1.5, 0.0], [1.5, 1.0]], 5).unwrap();
        assert_eq!((g.segments[0].elements, g.segments[1].elements), (3, 2));
        // 5 equal segments share 5 elements one each; 4 elements are too few
        let zigzag: Vec<[f64; 2]> = (0..6).map(|i| [i as f64, (i % 2) as f64]).collect();
        assert!(BeamGeometry::new("z", &zigzag, 5).is_ok());
        assert!(BeamGeometry::new("z", &zigzag, 4).is_err());
    }

    #[test]
    fn bad_polylines_are_refused_with_the_parameter() {
        let e = BeamGeometry::new("b", &[[0.0, 0.0], [0.0, 0.0]], 2).unwrap_err();
        assert!(e.to_string().contains("points[1]"), "{e}");
        assert!(BeamGeometry::new("b", &[[0.0, 0.0]], 2).is_err());
        assert!(BeamGeometry::new("b", &[[0.0, 0.0], [f64::NAN, 0.0]], 2).is_err());
    }
}
