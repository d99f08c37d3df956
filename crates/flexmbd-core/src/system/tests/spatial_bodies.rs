//! Rigid bodies in space: a heavy symmetric top in steady precession against its analytic motion,
//! and a flexible pendulum with a rigid body (a revolute joint to the ground, a cable welded to the
//! body) lifted into space or turned in it against the planar one.

use super::*;
use crate::math::Vec3;
use crate::model::{BodyVelocity, Inertia, RigidBodySpec, Rotation};
use crate::solver::{simulate, DynamicOptions};
use nalgebra::Rotation3;

/// The top: inertia (A, A, C) about its fixed point at the origin, its centre of mass l up its
/// axis, tilted θ from the vertical, precessing at Ω with spin ω₃ along its axis, where
/// mgl = Ω(Cω₃ − AΩ cos θ) (Goldstein §5.7, the slow precession).
struct Top {
    a: f64,
    c: f64,
    mass: f64,
    l: f64,
    theta: f64,
    w3: f64,
    g: f64,
}

const TOP: Top = Top {
    a: 2.5e-3,
    c: 4e-3,
    mass: 0.5,
    l: 0.05,
    theta: 0.6,
    w3: 80.0,
    g: 9.81,
};

impl Top {
    /// Ω of the slow steady precession.
    fn precession(&self) -> f64 {
        let (ac, cw) = (self.a * self.theta.cos(), self.c * self.w3);
        (cw - (cw * cw - 4.0 * ac * self.mass * self.g * self.l).sqrt()) / (2.0 * ac)
    }

    /// The axis at time t: turned about z by Ωt from (0, −sin θ, cos θ).
    fn axis(&self, t: f64) -> Vec3 {
        let (s, c) = (self.precession() * t).sin_cos();
        let e = Vec3::new(0.0, -self.theta.sin(), self.theta.cos());
        Vec3::new(c * e.x - s * e.y, s * e.x + c * e.y, e.z)
    }

    /// The model: the top's body pinned at its tip to the ground, starting in steady precession.
    fn model(&self) -> ModelSpec {
        let omega = self.precession();
        let axis = self.axis(0.0);
        // ω = Ω ẑ + ψ̇ e₃ with ω·e₃ = ω₃
        let w = Vec3::z() * omega + axis * (self.w3 - omega * self.theta.cos());
        let centre = axis * self.l;
        let v = w.cross(&centre);
        let transverse = self.a - self.mass * self.l * self.l;
        ModelSpec {
            dimension: 3,
            gravity: [0.0, 0.0, -self.g].into(),
            rigid_bodies: vec![RigidBodySpec {
                name: "top".into(),
                mass: self.mass,
                inertia: Inertia::Principal([transverse, transverse, self.c]),
                position: Vector::Spatial(centre.into()),
                angle: Rotation::Spatial([self.theta, 0.0, 0.0]),
                velocity: BodyVelocity::Spatial([v.x, v.y, v.z, w.x, w.y, w.z]),
            }],
            joints: vec![JointSpec::PinToGround {
                name: "tip".into(),
                at: MarkerSpec::Body {
                    body: "top".into(),
                    local: [0.0, 0.0, -self.l].into(),
                    angle: Rotation::default(),
                },
            }],
            ..ModelSpec::default()
        }
    }
}

/// The largest distance [m] of the top's centre of mass from the analytic one over 0.2 s at step h.
fn top_error(h: f64) -> f64 {
    let system = System::new(&TOP.model()).unwrap();
    let (res, status) = simulate(&system, &DynamicOptions::new(0.2, h), &mut |_, _| true);
    status.unwrap();
    let n = system.ndof;
    res.times
        .iter()
        .zip(res.coordinates.chunks(n))
        .map(|(&t, q)| (Vec3::new(q[0], q[1], q[2]) - TOP.axis(t) * TOP.l).norm())
        .fold(0.0, f64::max)
}

#[test]
fn a_heavy_top_precesses_steadily_as_the_analytic_solution_at_second_order() {
    // Ω = 0.77 rad/s precession, ω₃ = 80 rad/s: in 0.2 s the centre of mass goes 0.15 rad round
    // (4.3 mm) while the top spins 2.5 turns; halving the step quarters the error (generalized-α
    // is second-order accurate): 1.7e-6, 4.1e-7, 1.0e-7 m
    let errors: Vec<f64> = [1e-3, 5e-4, 2.5e-4].iter().map(|&h| top_error(h)).collect();
    let drift = TOP.l * TOP.theta.sin() * TOP.precession() * 0.2;
    assert!(drift > 1e-3, "the top precessed {drift} m");
    for pair in errors.windows(2) {
        let order = (pair[0] / pair[1]).log2();
        assert!((1.8..2.3).contains(&order), "errors {errors:?}: order {order}");
    }
    assert!(errors[2] < 1e-4 * drift, "errors {errors:?} of a drift of {drift:e} m");
}

/// A flexible pendulum in a model of `dimension`: a rigid arm (0.5 m, 1 kg) on a revolute joint to
/// the ground at the origin, and a steel wire (1 m, 8 elements) welded to its end, falling from
/// the horizontal under gravity; every point and vector turned by `turn`.
fn flexible_pendulum(dimension: Dimension, turn: Rotation3<f64>) -> ModelSpec {
    let lift = |p: [f64; 3]| -> Vector {
        let v: [f64; 3] = (turn * Vec3::from(p)).into();
        if dimension == 3 {
            v.into()
        } else {
            [v[0], v[1]].into()
        }
    };
    let mut spec = crate::system::tests::cantilever(8, 1.0, 2.1e11, 3.1e-6, 7.9e-13, 7850.0);
    spec.dimension = dimension;
    spec.gravity = lift([0.0, -9.81, 0.0]);
    spec.beams[0].points = vec![
        PathPoint::Point(lift([0.5, 0.0, 0.0])),
        PathPoint::Point(lift([1.5, 0.0, 0.0])),
    ];
    let (inertia, angle) = if dimension == 3 {
        (
            Inertia::Principal([2e-3, 0.03, 0.02]),
            Rotation::Spatial(turn.scaled_axis().into()),
        )
    } else {
        (Inertia::AboutZ(0.02), Rotation::AboutZ(0.0))
    };
    spec.rigid_bodies = vec![RigidBodySpec {
        name: "arm".into(),
        mass: 1.0,
        inertia,
        position: lift([0.25, 0.0, 0.0]),
        angle,
        velocity: BodyVelocity::default(),
    }];
    let arm = |x: f64| MarkerSpec::Body {
        body: "arm".into(),
        local: [x, 0.0].into(),
        angle: Rotation::default(),
    };
    spec.joints = vec![
        JointSpec::Revolute {
            name: "pivot".into(),
            a: arm(-0.25),
            b: MarkerSpec::Ground {
                position: lift([0.0; 3]),
                angle,
            },
            angle: None,
        },
        JointSpec::Weld {
            name: "root".into(),
            a: MarkerSpec::Beam {
                beam: "beam".into(),
                arc_length: 0.0,
            },
            b: arm(0.25),
        },
    ];
    spec
}

/// The wire's nodes [x, y, z, x′, y′, z′], the arm's centre and the joints' reactions (F, M) at
/// each output of 0.2 s of the pendulum's fall.
struct Swing {
    nodes: Vec<[Vec3; 2]>,
    centres: Vec<Vec3>,
    reactions: Vec<[Vec3; 2]>,
}

fn swing(spec: &ModelSpec, h: f64, tolerance: f64) -> Swing {
    let system = System::new(spec).unwrap();
    let mut options = DynamicOptions::new(0.2, h);
    options.output_interval = Some(1e-2);
    options.newton.relative_tolerance = tolerance;
    options.newton.absolute_tolerance = tolerance;
    let (res, status) = simulate(&system, &options, &mut |_, _| true);
    status.unwrap();
    let (n, spatial) = (system.ndof, system.dimension == 3);
    let per = if spatial { 6 } else { 4 };
    let vec3 = |c: &[f64]| {
        if spatial {
            Vec3::new(c[0], c[1], c[2])
        } else {
            Vec3::new(c[0], c[1], 0.0)
        }
    };
    let beam_end = 9 * per;
    let nodes = (res.coordinates.chunks(n))
        .flat_map(|q| {
            q[..beam_end]
                .chunks(per)
                .map(|c| [vec3(c), vec3(&c[per / 2..])])
                .collect::<Vec<_>>()
        })
        .collect();
    let centres = res.coordinates.chunks(n).map(|q| vec3(&q[beam_end..])).collect();
    let width = system.reaction_width();
    let joints = system.constraints.iter().filter(|c| !c.name.contains(':')).count();
    let all = res.reactions.chunks(width);
    let reactions = all
        .collect::<Vec<_>>()
        .chunks(system.constraints.len())
        .flat_map(|state| {
            state[state.len() - joints..]
                .iter()
                .map(|r| {
                    if spatial {
                        [Vec3::new(r[0], r[1], r[2]), Vec3::new(r[3], r[4], r[5])]
                    } else {
                        [Vec3::new(r[0], r[1], 0.0), Vec3::new(0.0, 0.0, r[2])]
                    }
                })
                .collect::<Vec<_>>()
        })
        .collect();
    Swing {
        nodes,
        centres,
        reactions,
    }
}

/// The largest difference of two swings, the second's vectors turned back by `turn`.
fn difference(a: &Swing, b: &Swing, turn: Rotation3<f64>) -> [f64; 3] {
    let back = turn.inverse();
    let worst = |x: &mut dyn Iterator<Item = f64>| x.fold(0.0, f64::max);
    [
        worst(
            &mut a
                .nodes
                .iter()
                .zip(&b.nodes)
                .map(|(p, q)| (p[0] - back * q[0]).norm().max((p[1] - back * q[1]).norm())),
        ),
        worst(&mut a.centres.iter().zip(&b.centres).map(|(p, q)| (p - back * q).norm())),
        worst(
            &mut a
                .reactions
                .iter()
                .zip(&b.reactions)
                .map(|(p, q)| (p[0] - back * q[0]).norm().max((p[1] - back * q[1]).norm())),
        ),
    ]
}

#[test]
fn a_flexible_pendulum_with_a_body_in_space_converges_to_the_planar_one() {
    // the planar body turns by θ, the spatial one by Euler parameters: the two discretizations
    // differ by generalized-α's O(h²) error, so at a tight Newton tolerance halving the step
    // quarters their difference (2.1e-7, 5.3e-8, 1.3e-8 m; reactions 1.3e-5 to 1.1e-6 N)
    let differences: Vec<[f64; 3]> = [1e-3, 5e-4, 2.5e-4]
        .iter()
        .map(|&h| {
            let planar = swing(&flexible_pendulum(2, Rotation3::identity()), h, 1e-12);
            let fall = planar.nodes.last().unwrap()[0].y;
            assert!(fall < -0.1, "the wire's tip fell {fall} m");
            let spatial = swing(&flexible_pendulum(3, Rotation3::identity()), h, 1e-12);
            difference(&planar, &spatial, Rotation3::identity())
        })
        .collect();
    for pair in differences.windows(2) {
        for k in 0..3 {
            let order = (pair[0][k] / pair[1][k]).log2();
            assert!(
                (1.5..2.5).contains(&order),
                "differences {differences:?}: order {order}"
            );
        }
    }
    let [nodes, centre, reaction] = differences[2];
    assert!(nodes < 3e-8 && centre < 1e-8 && reaction < 3e-6, "{:?}", differences[2]);
}

#[test]
fn a_flexible_pendulum_with_a_body_turned_in_space_moves_turned() {
    let turn = Rotation3::from_scaled_axis(Vec3::new(0.3, -0.7, 1.1));
    let flat = swing(&flexible_pendulum(3, Rotation3::identity()), 1e-3, 1e-12);
    let turned = swing(&flexible_pendulum(3, turn), 1e-3, 1e-12);
    let [nodes, centre, reaction] = difference(&flat, &turned, turn);
    // objectivity of the body, the revolute joint and the weld, to what Newton's tolerance leaves:
    // the difference follows the tolerance (4e-7 m at 1e-8, 1.6e-10 m at 1e-12)
    assert!(nodes < 1e-9 && centre < 1e-11, "nodes {nodes:e} m, centre {centre:e} m");
    assert!(reaction < 1e-6, "reactions differ by {reaction:e}");
}

/// (ω₀ [rad/s], α [rad/s²]) of the rotor's drive.
const SPIN: (f64, f64) = (4.0, 3.0);

/// A rotor (principal moments 0.02, 0.03, 0.05 kg·m², its centre on the axis) on a revolute joint
/// from the ground, driven at f(t) = ω₀t + ½αt² about the joint's axis, its body z axis: in the
/// plane about z, in space about the axis of the rotation vector `turn` applied to z. The output
/// times, orientations (θ, or the body's rotation matrix) and the joint's moment about the axis.
fn driven_rotor(dimension: Dimension, turn: Vec3) -> (Vec<f64>, Vec<Vec<f64>>, Vec<f64>) {
    let (w0, alpha) = SPIN;
    let spatial = dimension == 3;
    let axis = Rotation3::new(turn) * Vec3::z();
    let w = axis * w0;
    let angle = if spatial {
        Rotation::Spatial(turn.into())
    } else {
        Rotation::AboutZ(0.0)
    };
    let spec = ModelSpec {
        dimension,
        gravity: if spatial { [0.0; 3].into() } else { [0.0; 2].into() },
        rigid_bodies: vec![RigidBodySpec {
            name: "rotor".into(),
            mass: 2.0,
            inertia: if spatial {
                Inertia::Principal([0.02, 0.03, 0.05])
            } else {
                Inertia::AboutZ(0.05)
            },
            position: if spatial { [0.0; 3].into() } else { [0.0; 2].into() },
            angle,
            velocity: if spatial {
                BodyVelocity::Spatial([0.0, 0.0, 0.0, w.x, w.y, w.z])
            } else {
                BodyVelocity::Planar([0.0, 0.0, w0])
            },
        }],
        joints: vec![JointSpec::Revolute {
            name: "motor".into(),
            a: MarkerSpec::Ground {
                position: if spatial { [0.0; 3].into() } else { [0.0; 2].into() },
                angle,
            },
            b: MarkerSpec::Body {
                body: "rotor".into(),
                local: Vector::origin(),
                angle: Rotation::default(),
            },
            angle: Some(crate::time_function::TimeFunction::Integral {
                rate: Box::new(crate::time_function::TimeFunction::Linear {
                    slope: alpha,
                    offset: w0,
                }),
                initial: 0.0,
            }),
        }],
        ..ModelSpec::default()
    };
    let system = System::new(&spec).unwrap();
    let mut options = DynamicOptions::new(0.5, 1e-3);
    options.output_interval = Some(0.05);
    options.newton.relative_tolerance = 1e-12;
    options.newton.absolute_tolerance = 1e-12;
    let (res, status) = simulate(&system, &options, &mut |_, _| true);
    status.unwrap();
    let n = system.ndof;
    let orientations = (res.coordinates.chunks(n))
        .map(|q| {
            if spatial {
                let p = crate::system::spatial_body::parameters_at(q, 0);
                crate::system::spatial_body::rotation(&p).as_slice().to_vec()
            } else {
                vec![q[2]]
            }
        })
        .collect();
    let width = system.reaction_width();
    let joint = system.constraints.len() - 1;
    let moments = (res.reactions.chunks(width * system.constraints.len()))
        .map(|r| {
            let r = &r[joint * width..(joint + 1) * width];
            if spatial {
                Vec3::new(r[3], r[4], r[5]).dot(&axis)
            } else {
                r[2]
            }
        })
        .collect();
    (res.times, orientations, moments)
}

#[test]
fn a_driven_revolute_joint_turns_its_body_by_its_angle_with_the_torque_j_alpha() {
    let (w0, alpha) = SPIN;
    let turn = Vec3::new(0.4, -0.3, 0.2);
    let f = |t: f64| w0 * t + 0.5 * alpha * t * t;
    let (times, planar, planar_moment) = driven_rotor(2, Vec3::zeros());
    let (_, spatial, spatial_moment) = driven_rotor(3, turn);
    let start = Rotation3::new(turn);
    let axis = start * Vec3::z();
    for (k, &t) in times.iter().enumerate() {
        // the drive's row holds the angle to Newton's tolerance
        assert!((planar[k][0] - f(t)).abs() < 1e-10, "t = {t}: θ = {}", planar[k][0]);
        let expected = Rotation3::from_axis_angle(&nalgebra::Unit::new_normalize(axis), f(t)) * start;
        let got = nalgebra::Matrix3::from_column_slice(&spatial[k]);
        assert!((got - expected.matrix()).amax() < 1e-9, "t = {t}");
        // the rotor turns about a principal axis through its centre: the ground takes −Jα about the
        // axis, after the multipliers' start-up oscillation (3.8e-4 N·m at 0.05 s in space)
        if t >= 0.15 {
            assert!(
                (planar_moment[k] + 0.05 * alpha).abs() < 1e-7,
                "t = {t}: {}",
                planar_moment[k]
            );
            // generalized-α's O(h²) error of the Euler parameters: 1.7e-6 N·m at 0.5 s, 4.5e-7 at
            // half the step
            assert!(
                (spatial_moment[k] + 0.05 * alpha).abs() < 2.5e-6,
                "t = {t}: {}",
                spatial_moment[k]
            );
        }
    }
}
