use super::*;
use crate::model::{Arc, Smooth, Vector};

/// The polyline through `points`.
fn polyline(points: &[[f64; 2]]) -> Vec<PathPoint> {
    points.iter().map(|&p| PathPoint::Point(p.into())).collect()
}

#[test]
fn an_l_shaped_beam_splits_at_its_corner_and_merges_collinear_points() {
    let g = BeamGeometry::new(
        "L",
        &polyline(&[[0.0, 0.0], [0.5, 0.0], [1.0, 0.0], [1.0, 0.5]]),
        &crate::model::Elements::Total(6),
    )
    .unwrap();
    assert_eq!(g.segments.len(), 2);
    assert_eq!((g.segments[0].elements, g.segments[1].elements), (4, 2));
    assert_eq!(g.nodes(), 8);
    assert_eq!(
        g.corners()
            .map(|(a, b)| (a.first_node + a.elements, b.first_node))
            .collect::<Vec<_>>(),
        vec![(4, 5)]
    );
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
    let g = BeamGeometry::new(
        "b",
        &polyline(&[[0.0, 0.0], [1.5, 0.0], [1.5, 1.0]]),
        &crate::model::Elements::Total(5),
    )
    .unwrap();
    assert_eq!((g.segments[0].elements, g.segments[1].elements), (3, 2));
    // 5 equal segments share 5 elements one each; 4 elements are too few
    let zigzag: Vec<PathPoint> = (0..6)
        .map(|i| PathPoint::Point([i as f64, (i % 2) as f64].into()))
        .collect();
    assert!(BeamGeometry::new("z", &zigzag, &crate::model::Elements::Total(5)).is_ok());
    assert!(BeamGeometry::new("z", &zigzag, &crate::model::Elements::Total(4)).is_err());
}

#[test]
fn bad_polylines_are_refused_with_the_parameter() {
    let e = BeamGeometry::new(
        "b",
        &polyline(&[[0.0, 0.0], [0.0, 0.0]]),
        &crate::model::Elements::Total(2),
    )
    .unwrap_err();
    assert!(e.to_string().contains("points[1]"), "{e}");
    assert!(BeamGeometry::new("b", &polyline(&[[0.0, 0.0]]), &crate::model::Elements::Total(2)).is_err());
    assert!(BeamGeometry::new(
        "b",
        &polyline(&[[0.0, 0.0], [f64::NAN, 0.0]]),
        &crate::model::Elements::Total(2)
    )
    .is_err());
}

/// The U of a flat cable: a lower run along +x, a half circle of radius r, an upper run back.
fn u_loop(run: f64, r: f64) -> Vec<PathPoint> {
    vec![
        PathPoint::Point([-run, 0.0].into()),
        PathPoint::Arc(Arc {
            centre: [0.0, r],
            radius: r,
            start_angle: -std::f64::consts::FRAC_PI_2,
            end_angle: std::f64::consts::FRAC_PI_2,
        }),
        PathPoint::Point([-run, 2.0 * r].into()),
    ]
}

#[test]
fn a_u_of_lines_tangent_to_an_arc_is_one_smooth_beam_with_its_nodes_on_the_curve() {
    let (run, r) = (0.3, 0.05);
    let g = BeamGeometry::new("cable", &u_loop(run, r), &crate::model::Elements::Total(40)).unwrap();
    let half = std::f64::consts::PI * r;
    assert_eq!(g.segments.len(), 3);
    assert!((g.length() - (2.0 * run + half)).abs() < 1e-15);
    assert_eq!(g.corners().count(), 0);
    // one node at each joint: 41 nodes for 40 elements, numbered in order
    assert_eq!(g.nodes(), 41);
    assert_eq!(g.distinct_nodes(), (0..=40).collect::<Vec<_>>());
    let counts: Vec<usize> = g.segments.iter().map(|s| s.elements).collect();
    assert_eq!(counts.iter().sum::<usize>(), 40);
    // every node of the arc on the circle with its slope along the tangent, of unit length
    let arc = &g.segments[1];
    for n in &g.start_nodes()[arc.first_node..=arc.first_node + arc.elements] {
        let (p, t) = (Vec2::new(n[0], n[1] - r), Vec2::new(n[2], n[3]));
        assert!((p.norm() - r).abs() < 1e-15 && p.dot(&t).abs() < 1e-15 && (t.norm() - 1.0).abs() < 1e-15);
        assert!(crate::math::cross(p, t) > 0.0, "counter-clockwise");
    }
    // an element's start coordinates are its nodes', a shared node's those of the segment before it
    let nodes = g.start_nodes();
    for e in 0..g.elements() {
        let [a, b] = g.element_nodes(e);
        let expected: Vec<f64> = nodes[a].iter().chain(&nodes[b]).copied().collect();
        assert_eq!(g.start_coordinates(e).as_slice(), expected.as_slice(), "element {e}");
    }
    // the apex at s = run + πr/2, its direction straight up
    let (e, xi) = g.locate(run + half / 2.0).unwrap();
    let (p, angle) = g.pose(e, xi);
    assert!((p - Vec2::new(r, r)).norm() < 1e-6 * r, "{p:?}");
    assert!((angle - std::f64::consts::FRAC_PI_2).abs() < 1e-6);
}

#[test]
fn a_straight_reference_shape_lays_the_arc_length_straight_and_refuses_corners() {
    let g = BeamGeometry::new("cable", &u_loop(0.3, 0.05), &crate::model::Elements::Total(20)).unwrap();
    let straight = g
        .stress_free_coordinates(&ReferenceShape::Named(NamedShape::Straight))
        .unwrap();
    for (e, c) in straight.iter().enumerate() {
        let l = g.element_length(e);
        assert_eq!(c.as_slice(), &[0.0, 0.0, 1.0, 0.0, l, 0.0, 1.0, 0.0]);
    }
    let l_shape = BeamGeometry::new(
        "L",
        &polyline(&[[0.0, 0.0], [1.0, 0.0], [1.0, 1.0]]),
        &crate::model::Elements::Total(4),
    )
    .unwrap();
    let e = l_shape
        .stress_free_coordinates(&ReferenceShape::Named(NamedShape::Straight))
        .unwrap_err();
    assert!(
        e.to_string().contains("reference_shape") && e.to_string().contains("90.0000°"),
        "{e}"
    );
}

#[test]
fn a_reference_path_is_laid_at_the_start_shapes_arc_lengths_and_must_be_as_long() {
    // a straight start and a quarter circle of the same length as the stress-free shape
    let r = 2.0 / std::f64::consts::PI;
    let g = BeamGeometry::new(
        "b",
        &polyline(&[[0.0, 0.0], [1.0, 0.0]]),
        &crate::model::Elements::Total(8),
    )
    .unwrap();
    let quarter = vec![PathPoint::Arc(Arc {
        centre: [0.0, r],
        radius: r,
        start_angle: -std::f64::consts::FRAC_PI_2,
        end_angle: 0.0,
    })];
    let coordinates = g
        .stress_free_coordinates(&ReferenceShape::Path(quarter.clone()))
        .unwrap();
    for (e, c) in coordinates.iter().enumerate() {
        for node in [0, 4] {
            let theta = -std::f64::consts::FRAC_PI_2 + (e + node / 4) as f64 / 8.0 * std::f64::consts::FRAC_PI_2;
            assert!((Vec2::new(c[node], c[node + 1] - r) - Vec2::new(theta.cos(), theta.sin()) * r).norm() < 1e-14);
        }
    }
    let long = BeamGeometry::new(
        "b",
        &polyline(&[[0.0, 0.0], [1.1, 0.0]]),
        &crate::model::Elements::Total(8),
    )
    .unwrap();
    let e = long
        .stress_free_coordinates(&ReferenceShape::Path(quarter))
        .unwrap_err();
    assert!(e.to_string().contains("must agree"), "{e}");
}

#[test]
fn a_smooth_curve_through_points_of_a_parabola_converges_to_it_at_fourth_order() {
    // y = x²/2 on [0, 1]: arc length s(x) = (x√(1+x²) + asinh x)/2; the spline is cubic in the
    // chord length, so it meets the parabola at its points and approaches it between them as h⁴
    let arc = |x: f64| (x * (1.0 + x * x).sqrt() + x.asinh()) / 2.0;
    let errors: Vec<(f64, f64)> = [4, 8]
        .iter()
        .map(|&n| {
            let points: Vec<[f64; 2]> = (0..=n).map(|i| i as f64 / n as f64).map(|x| [x, x * x / 2.0]).collect();
            let g = BeamGeometry::new(
                "p",
                &[PathPoint::Smooth(Smooth {
                    smooth: points.into_iter().map(Vector::from).collect(),
                })],
                &crate::model::Elements::Total(2 * n),
            )
            .unwrap();
            let deviation = (0..=200)
                .map(|k| g.segments[0].curve.at(g.length() * k as f64 / 200.0).0)
                .map(|p| (p.y - p.x * p.x / 2.0).abs())
                .fold(0.0, f64::max);
            let nodes = g.start_nodes();
            assert!(
                nodes[0][..2] == [0.0, 0.0]
                    && (nodes[2 * n][0] - 1.0).abs() < 1e-15
                    && (nodes[2 * n][1] - 0.5).abs() < 1e-15
            );
            ((g.length() - arc(1.0)).abs(), deviation)
        })
        .collect();
    println!("arc-length error and deviation with 4 and 8 pieces: {errors:?}");
    assert!(errors[1].1 < 1e-4 && errors[1].0 < 1e-5);
    let order = (errors[0].1 / errors[1].1).log2();
    assert!(order > 3.3, "order {order} (3.5 measured)");
}

#[test]
fn bad_arcs_and_curves_are_refused_with_the_field() {
    let arc = |radius: f64, end_angle: f64| {
        vec![PathPoint::Arc(Arc {
            centre: [0.0, 0.0],
            radius,
            start_angle: 0.0,
            end_angle,
        })]
    };
    for (points, field) in [
        (arc(0.0, 1.0), "points[0].radius"),
        (arc(1.0, 0.0), "points[0].end_angle"),
        (arc(1.0, 7.0), "points[0].end_angle"),
        (
            vec![PathPoint::Smooth(Smooth {
                smooth: vec![[0.0, 0.0].into()],
            })],
            "points[0].smooth",
        ),
        (
            vec![PathPoint::Smooth(Smooth {
                smooth: vec![[0.0, 0.0].into(), [1.0, 0.0].into(), [1.0, 0.0].into()],
            })],
            "points[0].smooth[2]",
        ),
    ] {
        let e = BeamGeometry::new("b", &points, &crate::model::Elements::Total(4)).unwrap_err();
        assert!(e.to_string().contains(field), "{e}");
    }
    // a full turn is one closed circle
    let circle = BeamGeometry::new(
        "ring",
        &arc(1.0, std::f64::consts::TAU),
        &crate::model::Elements::Total(32),
    )
    .unwrap();
    assert!((circle.length() - std::f64::consts::TAU).abs() < 1e-15);
}

#[test]
fn one_count_per_segment_grades_the_mesh_without_merging_collinear_lines() {
    let points = polyline(&[[0.0, 0.0], [0.1, 0.0], [0.4, 0.0]]);
    let g = BeamGeometry::new("b", &points, &Elements::PerSegment(vec![12, 4])).unwrap();
    assert_eq!(g.segments.len(), 2);
    assert_eq!((g.elements(), g.nodes(), g.corners().count()), (16, 17, 0));
    assert!((g.element_length(0) - 0.1 / 12.0).abs() < 1e-15 && (g.element_length(15) - 0.075).abs() < 1e-15);
    for (counts, says) in [
        (vec![12], "1 counts given; the path has 2 segments"),
        (vec![12, 0], "elements[1]"),
    ] {
        let e = BeamGeometry::new("b", &points, &Elements::PerSegment(counts)).unwrap_err();
        assert!(e.to_string().contains(says), "{e}");
    }
    // one count for the whole beam merges the collinear lines as before
    assert_eq!(
        BeamGeometry::new("b", &points, &Elements::Total(16))
            .unwrap()
            .segments
            .len(),
        1
    );
}
