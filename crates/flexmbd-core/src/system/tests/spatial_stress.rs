//! Section forces of spatial beams from equilibrium: a planar model in space has the planar ones,
//! and an L-shaped frame bent out of its plane carries its loads as the statics of the part beyond
//! each section says.

use super::*;
use crate::math::Vec3;
use crate::model::{BodyVelocity, Inertia, RigidBodySpec, Rotation};
use crate::solver::{simulate, DynamicOptions};
use crate::system::section_forces::{Motion, SectionForces, State};
use nalgebra::Rotation3;

fn at(s: f64) -> MarkerSpec {
    MarkerSpec::Beam {
        beam: "beam".into(),
        arc_length: s,
    }
}

/// A steel wire (2 mm round, 1 m) along x pinned at s = 0, falling under gravity from rest for
/// 0.1 s, in a model of `dimension`: the system and its run.
fn pendulum(dimension: Dimension) -> (System, crate::solver::Results) {
    let mut spec = cantilever(8, 1.0, 2.1e11, 3.1e-6, 7.9e-13, 7850.0);
    spec.dimension = dimension;
    spec.gravity = [0.0, -9.81].into();
    spec.joints = vec![JointSpec::PinToGround {
        name: "pivot".into(),
        at: at(0.0),
    }];
    let system = System::new(&spec).unwrap();
    // full Newton: the planar run's kept matrix is turned with the parts and the spatial one's is
    // not, so modified Newton's iterates would differ within its tolerance
    let mut options = DynamicOptions::new(0.1, 1e-3);
    options.newton.modified = false;
    let (res, status) = simulate(&system, &options, &mut |_, _| true);
    status.unwrap();
    (system, res)
}

fn forces(system: &System, points: &[(usize, f64)], motion: &Motion, k: usize) -> Vec<SectionForces> {
    let s = motion.state(k, system.ndof, system.ncon);
    system.section_forces(0, points, &s)
}

#[test]
fn a_planar_model_in_space_has_the_planar_section_forces() {
    let (planar, rp) = pendulum(2);
    let (spatial, rs) = pendulum(3);
    let motion = |r: &'static crate::solver::Results| Motion {
        q: &r.coordinates,
        v: &r.velocities,
        a: &r.accelerations,
        lambda: &r.multipliers,
        t: &r.times,
    };
    let (rp, rs): (&'static _, &'static _) = (Box::leak(Box::new(rp)), Box::leak(Box::new(rs)));
    let points: Vec<_> = (0..8).flat_map(|e| [(e, 0.0), (e, 0.37), (e, 1.0)]).collect();
    let (mut worst, mut size): (f64, f64) = (0.0, 0.0);
    for k in (0..rp.times.len()).step_by(10) {
        for (a, b) in forces(&planar, &points, &motion(rp), k)
            .iter()
            .zip(forces(&spatial, &points, &motion(rs), k))
        {
            size = size.max(a.axial.abs()).max(a.shear.abs());
            worst = worst
                .max((a.axial - b.axial).abs())
                .max((a.shear - b.shear).abs())
                .max((a.moment - b.moment).abs())
                .max(b.shear_z.abs())
                .max(b.moment_y.abs())
                .max(b.torque.abs());
        }
    }
    assert!(size > 0.1, "the pendulum's wire is loaded: {size} N");
    // the same balance of the same motion (round-off of 1e-11 m apart): round-off of the forces
    // the same balance of the same motion, 1e-11 m apart (round-off), which the wire's axial
    // stiffness EA/l = 5e6 N/m would make at most 5e-5 N: measured 1.7e-9 N
    assert!(
        worst < 1e-8,
        "planar and spatial section forces differ by {worst:e} of {size} N"
    );
}

/// An L-shaped steel frame (5 mm round) in a turned plane: a leg "a" of 0.6 m along x clamped at
/// its start and a leg "b" of 0.5 m along y pinned 3.17 cm before its end (an unloaded overhang),
/// both welded to a small rigid body at the corner, with a point force P inside an element of leg
/// a, out of the frame's plane. A cable carries no torque, so the pin is what holds the frame
/// against turning about leg a.
fn l_frame(turn: &Rotation3<f64>, force: Vec3) -> ModelSpec {
    let place = |p: [f64; 3]| Vector::Spatial((turn * Vec3::from(p)).into());
    let mut spec = cantilever(12, 0.6, 2.1e11, 1.96e-5, 3.07e-11, 7850.0);
    spec.dimension = 3;
    let leg = |name: &str, elements: usize, from: [f64; 3], to: [f64; 3]| {
        let mut b = spec.beams[0].clone();
        b.name = name.into();
        b.elements = elements.into();
        b.points = vec![PathPoint::Point(place(from)), PathPoint::Point(place(to))];
        b
    };
    spec.beams = vec![
        leg("a", 12, [0.0; 3], [0.6, 0.0, 0.0]),
        leg("b", 10, [0.6, 0.0, 0.0], [0.6, 0.5, 0.0]),
    ];
    spec.rigid_bodies = vec![RigidBodySpec {
        name: "corner".into(),
        mass: 0.01,
        inertia: Inertia::Principal([1e-6; 3]),
        position: place([0.6, 0.0, 0.0]),
        angle: Rotation::Spatial(turn.scaled_axis().into()),
        velocity: BodyVelocity::default(),
    }];
    let on = |beam: &str, s: f64| MarkerSpec::Beam {
        beam: beam.into(),
        arc_length: s,
    };
    let corner = MarkerSpec::Body {
        body: "corner".into(),
        local: Vector::origin(),
        angle: Rotation::default(),
    };
    spec.joints = vec![
        JointSpec::Clamp {
            name: "root".into(),
            at: on("a", 0.0),
        },
        JointSpec::Weld {
            name: "corner a".into(),
            a: on("a", 0.6),
            b: corner.clone(),
        },
        JointSpec::Weld {
            name: "corner b".into(),
            a: on("b", 0.0),
            b: corner,
        },
        JointSpec::PinToGround {
            name: "pin".into(),
            at: on("b", PIN_AT),
        },
    ];
    spec.loads = vec![LoadSpec::Force {
        name: "P".into(),
        at: on("a", LOAD_AT),
        force: Vector::Spatial((turn * force).into()),
        follower: false,
        function: Default::default(),
    }];
    spec
}

/// Where on leg a the load acts and on leg b the pin holds [m] (inside elements).
const LOAD_AT: f64 = 0.33;
const PIN_AT: f64 = 0.5 - 0.0317;

#[test]
fn an_l_frame_bent_out_of_its_plane_carries_its_loads_as_the_statics_of_the_part_beyond() {
    let turn = Rotation3::from_scaled_axis(Vec3::new(0.5, -0.3, 0.8));
    let load = turn * Vec3::new(4.0, -6.0, 25.0);
    let (system, sol) = solve(&l_frame(&turn, Vec3::new(4.0, -6.0, 25.0)), 4);
    let r = |beam: usize, s: f64| {
        let b = &system.spatial_beams[beam];
        b.point(b.geometry.locate(s).unwrap())
    };
    let (r_load, r_pin) = (
        r(0, LOAD_AT).position(&sol.coordinates),
        r(1, PIN_AT).position(&sol.coordinates),
    );
    // the pin's force on the frame (its reaction), from the solution's multipliers
    let mut reactions = Vec::new();
    system.reactions(&sol.coordinates, 0.0, &sol.multipliers, &mut reactions);
    let k = system.constraints.iter().position(|c| c.name == "pin").unwrap();
    let pin = Vec3::new(reactions[6 * k], reactions[6 * k + 1], reactions[6 * k + 2]);
    let zeros = vec![0.0; system.ndof];
    let state = State {
        q: &sol.coordinates,
        v: &zeros,
        a: &zeros,
        lambda: &sol.multipliers,
        t: 0.0,
    };
    let (mut worst_force, mut worst_moment, mut largest, mut torque) = (0.0f64, 0.0f64, 0.0f64, 0.0f64);
    let mut both_axes = 0.0f64;
    for (beam, b) in system.spatial_beams.iter().enumerate() {
        let points: Vec<_> = (0..b.elements.len())
            .flat_map(|e| [(e, 0.0), (e, 0.29), (e, 0.71), (e, 1.0)])
            .collect();
        let found = system.section_forces(beam, &points, &state);
        for (&(e, xi), f) in points.iter().zip(&found) {
            let s = b.geometry.arc_length(e, xi);
            let here = b.point((e, xi));
            let (r, t) = (
                here.position(&sol.coordinates),
                here.slope(&sol.coordinates).normalize(),
            );
            // the part beyond the section: the pin's force and the load where they lie beyond it
            let (mut force, mut moment) = (Vec3::zeros(), Vec3::zeros());
            let beyond = [
                (beam == 0 || s < PIN_AT, r_pin, pin),
                (beam == 0 && s < LOAD_AT, r_load, load),
            ];
            for (_, at, value) in beyond.iter().filter(|(is, ..)| *is) {
                force += value;
                moment += (at - r).cross(value);
            }
            let expected = SectionForces::in_frame(force, moment, system.section_frame(beam, (e, xi), t));
            worst_force = worst_force
                .max((f.axial - expected.axial).abs())
                .max((f.shear - expected.shear).abs())
                .max((f.shear_z - expected.shear_z).abs());
            worst_moment = worst_moment
                .max((f.moment_y - expected.moment_y).abs())
                .max((f.moment - expected.moment).abs());
            largest = largest.max(moment.norm());
            torque = torque.max(f.torque.abs());
            both_axes = both_axes.max(f.moment_y.abs().min(f.moment.abs()));
        }
    }
    assert!(
        both_axes > 0.1 * largest,
        "the frame bends about both axes of its sections"
    );
    assert!(
        worst_force < 1e-6 * load.norm(),
        "section forces against statics: {worst_force:e} N"
    );
    assert!(
        worst_moment < 1e-6 * largest,
        "section moments against statics: {worst_moment:e} N·m"
    );
    // the continuous cable carries no torque; the discrete one's balance leaves one of its
    // discretization's error: 9.5e-5, 7.1e-6, 5.9e-6 N·m with 12, 24, 48 elements on leg a (the
    // last at Newton's tolerance)
    assert!(torque < 2e-5 * largest, "a cable carries no torque: {torque:e} N·m");
}
