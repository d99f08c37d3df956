//! Spatial models: a planar model lifted into space or turned in it moves as the planar one, and
//! a cantilever bent out of its plane is the planar one turned, with its clamp's reaction from
//! statics by hand.

use super::*;
use crate::math::Vec3;
use crate::model::{NamedShape, ReferenceShape, Smooth};
use crate::solver::{simulate, DynamicOptions};
use nalgebra::Rotation3;

/// A steel wire (2 mm round section, 1 m) from `start` to `end` meshed with `n` elements, in a
/// model of `dimension`, not yet held.
fn cable(dimension: Dimension, n: usize, start: [f64; 3], end: [f64; 3]) -> ModelSpec {
    let point = |p: [f64; 3]| PathPoint::Point(if dimension == 3 { p.into() } else { [p[0], p[1]].into() });
    let mut spec = cantilever(n, 1.0, 2.1e11, 3.1e-6, 7.9e-13, 7850.0);
    spec.dimension = dimension;
    spec.beams[0].points = vec![point(start), point(end)];
    spec.joints.clear();
    spec
}

fn at(s: f64) -> MarkerSpec {
    MarkerSpec::Beam {
        beam: "beam".into(),
        arc_length: s,
    }
}

/// The coordinates of every output of a pendulum pinned at s = 0 falling from rest for 0.1 s.
fn pendulum_run(spec: &ModelSpec) -> (System, Vec<f64>) {
    let system = System::new(spec).unwrap();
    // full Newton: the planar run's kept matrix is turned with the parts and the spatial one's is
    // not, so modified Newton's iterates would differ within its tolerance
    let mut options = DynamicOptions::new(0.1, 1e-3);
    options.newton.modified = false;
    let (res, status) = simulate(&system, &options, &mut |_, _| true);
    status.unwrap();
    (system, res.coordinates)
}

fn pinned(mut spec: ModelSpec, gravity: Vector) -> ModelSpec {
    spec.gravity = gravity;
    spec.joints.push(JointSpec::PinToGround {
        name: "pivot".into(),
        at: at(0.0),
    });
    spec
}

/// Node j's position and slope in every state of the run: planar [x, y, x′, y′] or spatial.
fn node_rows(system: &System, q: &[f64]) -> Vec<[f64; 6]> {
    let n = system.ndof;
    let planar = system.dimension == 2;
    q.chunks(n)
        .flat_map(|state| {
            let per = if planar { 4 } else { 6 };
            state.chunks(per).map(move |c| {
                if planar {
                    [c[0], c[1], 0.0, c[2], c[3], 0.0]
                } else {
                    [c[0], c[1], c[2], c[3], c[4], c[5]]
                }
            })
        })
        .collect()
}

#[test]
fn a_planar_model_in_space_moves_as_the_planar_model() {
    let g: Vector = [0.0, -9.81].into();
    let (planar, qp) = pendulum_run(&pinned(cable(2, 8, [0.0; 3], [1.0, 0.0, 0.0]), g));
    let (spatial, qs) = pendulum_run(&pinned(cable(3, 8, [0.0; 3], [1.0, 0.0, 0.0]), g));
    let (rp, rs) = (node_rows(&planar, &qp), node_rows(&spatial, &qs));
    assert_eq!(rp.len(), rs.len());
    let tip_drop = rp.last().unwrap()[1];
    assert!(tip_drop < -0.04, "the pendulum swung: its tip fell {tip_drop} m");
    let worst = rp
        .iter()
        .zip(&rs)
        .flat_map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max);
    // the same equations summed in another order: round-off of the motion's size (1 m)
    assert!(worst < 1e-11, "planar and spatial runs differ by {worst:e}");
    assert!(
        rs.iter().all(|r| r[2] == 0.0 && r[5] == 0.0),
        "the motion stays in z = 0"
    );
}

#[test]
fn a_model_turned_in_space_moves_turned() {
    let turn = Rotation3::from_scaled_axis(Vec3::new(0.3, -0.7, 1.1));
    let lift = |p: Vec3| -> [f64; 3] { (turn * p).into() };
    let g = Vec3::new(0.0, -9.81, 0.0);
    let flat = pinned(cable(3, 8, [0.0; 3], [1.0, 0.0, 0.0]), Vector::Spatial(g.into()));
    let turned = pinned(
        cable(3, 8, lift(Vec3::zeros()), lift(Vec3::x())),
        Vector::Spatial(lift(g)),
    );
    let (system, q_flat) = pendulum_run(&flat);
    let (_, q_turned) = pendulum_run(&turned);
    let worst = node_rows(&system, &q_flat)
        .iter()
        .zip(node_rows(&system, &q_turned))
        .map(|(a, b)| {
            let (r, d) = (Vec3::new(a[0], a[1], a[2]), Vec3::new(a[3], a[4], a[5]));
            let (rt, dt) = (Vec3::new(b[0], b[1], b[2]), Vec3::new(b[3], b[4], b[5]));
            (turn * r - rt).norm().max((turn * d - dt).norm())
        })
        .fold(0.0, f64::max);
    // objectivity of the element and the joints: the motion turns with the model, to within what
    // Newton's tolerance (1e-8 of the coordinates) leaves (3e-9 m)
    assert!(
        worst < 2e-8,
        "the turned run differs from the turned motion by {worst:e}"
    );
}

/// The wire (16 elements) clamped at s = 0 and bent by the force `f` [N] at its free end, in a
/// model of `dimension`, without gravity: the system and its static equilibrium.
fn bent_cantilever(dimension: Dimension, f: Vector) -> (System, crate::solver::StaticSolution) {
    let mut spec = cable(dimension, 16, [0.0; 3], [1.0, 0.0, 0.0]);
    spec.gravity = [0.0, 0.0].into();
    spec.joints.push(JointSpec::Clamp {
        name: "root".into(),
        at: at(0.0),
    });
    spec.loads.push(LoadSpec::Force {
        name: "P".into(),
        at: at(1.0),
        force: f,
        follower: false,
        function: Default::default(),
    });
    solve(&spec, 20)
}

#[test]
fn a_cantilever_bent_out_of_its_plane_is_the_planar_one_turned() {
    let force = 2.0;
    let (planar, sp) = bent_cantilever(2, [0.0, -force].into());
    let tip = node_rows(&planar, &sp.coordinates)[16];
    assert!(tip[1] < -0.3, "a large deflection: {} m", tip[1]);
    // the load turned about the beam's axis, step by step round half a turn: the plane of bending
    // turns with it
    for angle in [0.0, 0.9, std::f64::consts::FRAC_PI_2, 2.5, std::f64::consts::PI] {
        let (c, s) = (angle.cos(), angle.sin());
        let (spatial, ss) = bent_cantilever(3, [0.0, -force * c, -force * s].into());
        let turned = node_rows(&spatial, &ss.coordinates)[16];
        let expected = [tip[0], tip[1] * c, tip[1] * s];
        let worst = (0..3).map(|k| (turned[k] - expected[k]).abs()).fold(0.0, f64::max);
        assert!(
            worst < 1e-12,
            "at {angle} rad: tip {turned:?}, turned planar tip {expected:?}: {worst:e} m"
        );
        // the clamp's reaction on the cable balances the tip force and its moment about the root
        let mut r = Vec::new();
        spatial.reactions(&ss.coordinates, 0.0, &ss.multipliers, &mut r);
        let f = Vec3::new(0.0, -force * c, -force * s);
        let arm = Vec3::new(turned[0], turned[1], turned[2]);
        let (reaction, moment) = (Vec3::new(r[0], r[1], r[2]), Vec3::new(r[3], r[4], r[5]));
        assert!((reaction + f).norm() < 1e-12 * force, "reaction force {reaction}");
        let m = arm.cross(&f);
        assert!(
            (moment + m).norm() < 1e-12 * m.norm(),
            "at {angle} rad: reaction moment {moment}, tip force's {m}"
        );
    }
}

#[test]
fn the_stress_of_a_cable_bent_out_of_its_plane_is_the_planar_stress() {
    use crate::system::stress::StressMethod;
    let force = 2.0;
    let angle: f64 = 0.9;
    let (planar, sp) = bent_cantilever(2, [0.0, -force].into());
    let (spatial, ss) = bent_cantilever(3, [0.0, -force * angle.cos(), -force * angle.sin()].into());
    let c = planar.beams[0].section.fibre_top;
    let points: Vec<_> = [0.0, 0.3, 0.5, 0.95]
        .iter()
        .map(|&s| planar.beams[0].locate(s).unwrap())
        .collect();
    // the planar top fibre, in tension over the drooping cantilever, is the fibre at the angle of
    // the load's plane from the section's y axis (e_y at the start), and the largest around it
    let around = [Some([c * angle.cos(), c * angle.sin()]), None];
    for method in [StressMethod::Curvature, StressMethod::Equilibrium] {
        let top = super::static_table(&planar, &sp, &points, &[Some([c, 0.0])], method);
        let turned = super::static_table(&spatial, &ss, &points, &around, method);
        let mut worst: f64 = 0.0;
        for (k, &expected) in top.stress.iter().enumerate() {
            assert!(expected > 0.0);
            for sigma in &turned.stress[2 * k..2 * k + 2] {
                worst = worst.max((sigma - expected).abs() / expected);
            }
            let (my, mz) = (turned.bending_moment_y[k], turned.bending_moment[k]);
            assert!((my.hypot(mz) - top.bending_moment[k].abs()).abs() < 1e-9 * top.bending_moment[k].abs());
        }
        assert!(
            worst < 1e-9,
            "{method:?}: stress at the load plane's fibre and the largest against the planar top fibre: {worst:e}"
        );
    }
}

#[test]
fn a_straight_cable_bent_into_a_u_in_a_turned_plane_is_the_planar_u_turned() {
    // a straight wire (1 m) installed along a U of smooth points and clamped at both ends: the
    // static solve forms it from its start shape to its equilibrium
    let turn = Rotation3::from_scaled_axis(Vec3::new(0.4, 1.2, -0.5));
    let u: Vec<Vec3> = (0..=8)
        .map(|k| {
            let a = std::f64::consts::PI * f64::from(k) / 8.0;
            Vec3::new(0.1 + 0.12 * a.sin(), 0.16 * (1.0 - a.cos()), 0.0)
        })
        .collect();
    let u_shape = |dimension: Dimension, place: &dyn Fn(Vec3) -> Vec3| {
        let mut spec = cable(dimension, 24, [0.0; 3], [1.0, 0.0, 0.0]);
        spec.gravity = [0.0, 0.0].into();
        let smooth = u
            .iter()
            .map(|&p| {
                let p = place(p);
                if dimension == 3 {
                    Vector::Spatial(p.into())
                } else {
                    Vector::Planar([p.x, p.y])
                }
            })
            .collect();
        spec.beams[0].points = vec![PathPoint::Smooth(Smooth { smooth })];
        spec.beams[0].reference_shape = ReferenceShape::Named(NamedShape::Straight);
        let free = System::new(&spec).unwrap();
        let length = match dimension {
            3 => free.spatial_beams[0].geometry.length(),
            _ => free.beams[0].length(),
        };
        for (name, s) in [("a", 0.0), ("b", length)] {
            spec.joints.push(JointSpec::Clamp {
                name: name.into(),
                at: at(s),
            });
        }
        solve(&spec, 1)
    };
    let (planar, sp) = u_shape(2, &|p| p);
    let (spatial, ss) = u_shape(3, &|p| turn * p);
    assert!(spatial.is_formed());
    let rows = (
        node_rows(&planar, &sp.coordinates),
        node_rows(&spatial, &ss.coordinates),
    );
    let start = node_rows(&spatial, &spatial.q0);
    let mut worst: f64 = 0.0;
    let mut moved: f64 = 0.0;
    for ((a, b), s0) in rows.0.iter().zip(&rows.1).zip(&start) {
        let (r, d) = (Vec3::new(a[0], a[1], a[2]), Vec3::new(a[3], a[4], a[5]));
        let (rt, dt) = (Vec3::new(b[0], b[1], b[2]), Vec3::new(b[3], b[4], b[5]));
        worst = worst.max((turn * r - rt).norm()).max((turn * d - dt).norm());
        moved = moved.max((rt - Vec3::new(s0[0], s0[1], s0[2])).norm());
    }
    assert!(
        moved > 5e-5,
        "the equilibrium differs from the start shape by {moved:e} m"
    );
    assert!(
        worst < 1e-12,
        "the spatial U differs from the planar U turned by {worst:e}"
    );
}
