//! Contact between beams' surfaces: two cantilevers whose tips overlap, the upper pressed onto the
//! lower by a tip load, against the small-deflection result; the same two as parts of one strip
//! folded onto itself (self-contact).

use super::*;
use crate::model::{Elements, LoadSpec};
use crate::time_function::TimeFunction;

/// Steel strips 10 × 1 mm: EI = 0.175 N·m²; the upper, clamped at x = 0, reaches x = 1 m lying on
/// the lower, clamped at x = 1.6 m and reaching back to x = 0.6 m, surfaces 0.1 mm apart.
const E: f64 = 2.1e11;
const WIDTH: f64 = 0.01;
const HALF_DEPTH: f64 = 0.0005;
const LOAD: f64 = 0.005;
const STIFFNESS: f64 = 1e8;
const GAP: f64 = 1e-4;

fn strip(name: &str, points: &[[f64; 2]], elements: Elements) -> BeamSpec {
    let t = 2.0 * HALF_DEPTH;
    let mut beam = cantilever(1, 1.0, E, WIDTH * t, WIDTH * t.powi(3) / 12.0, 7850.0)
        .beams
        .remove(0);
    beam.name = name.into();
    beam.points = points.iter().map(|&p| PathPoint::Point(p.into())).collect();
    beam.elements = elements;
    beam.section.fibre_top = HALF_DEPTH;
    beam.section.fibre_bottom = -HALF_DEPTH;
    beam
}

fn clamp(name: &str, beam: &str, s: f64, at: [f64; 2]) -> JointSpec {
    JointSpec::Weld {
        name: name.into(),
        a: MarkerSpec::Beam {
            beam: beam.into(),
            arc_length: s,
        },
        b: MarkerSpec::Ground {
            position: at.into(),
            angle: 0.0.into(),
        },
    }
}

fn contact(beam: &str, other: &str) -> ContactSpec {
    ContactSpec {
        name: "touch".into(),
        beam: beam.into(),
        obstacle: ObstacleSpec::Beam {
            beam: other.into(),
            offset: None,
        },
        stiffness: STIFFNESS,
        damping: 0.0,
        friction: None,
        offset: None,
    }
}

fn tip_load(beam: &str, s: f64) -> LoadSpec {
    LoadSpec::Force {
        name: "press".into(),
        at: MarkerSpec::Beam {
            beam: beam.into(),
            arc_length: s,
        },
        force: [0.0, -LOAD].into(),
        follower: false,
        function: TimeFunction::Constant { value: 1.0 },
    }
}

/// Two beams, or one strip (the lower's tip → its clamp → a loop far away → the upper's clamp →
/// its tip); the upper tip's arc length and the contact point's (the upper tip, or in self-contact
/// the point of the strip that comes first, the lower's under the tip).
fn overlapping(one_strip: bool) -> (ModelSpec, f64, f64) {
    let top = 2.0 * HALF_DEPTH + GAP;
    let mut spec = cantilever(1, 1.0, E, 1.0, 1.0, 1.0);
    if one_strip {
        let path = [
            [0.6, 0.0],
            [1.6, 0.0],
            [1.6, -1.0],
            [-0.5, -1.0],
            [-0.5, top],
            [0.0, top],
            [1.0, top],
        ];
        let lengths = [1.0, 1.0, 2.1, 1.0 + top, 0.5, 1.0];
        spec.beams = vec![strip("strip", &path, Elements::PerSegment(vec![10, 4, 8, 4, 2, 10]))];
        let upper = lengths[..5].iter().sum::<f64>();
        spec.joints = vec![
            clamp("lower", "strip", 1.0, [1.6, 0.0]),
            clamp("upper", "strip", upper, [0.0, top]),
        ];
        spec.loads = vec![tip_load("strip", upper + 1.0)];
        spec.contacts = vec![contact("strip", "strip")];
        (spec, upper + 1.0, 0.4)
    } else {
        spec.beams = vec![
            strip("upper", &[[0.0, top], [1.0, top]], 10.into()),
            strip("lower", &[[1.6, 0.0], [0.6, 0.0]], 10.into()),
        ];
        spec.joints = vec![
            clamp("upper", "upper", 0.0, [0.0, top]),
            clamp("lower", "lower", 0.0, [1.6, 0.0]),
        ];
        spec.loads = vec![tip_load("upper", 1.0)];
        spec.contacts = vec![contact("upper", "lower")];
        (spec, 1.0, 1.0)
    }
}

/// The upper tip's deflection w_A = (P − F) c_A and the lower's at the contact w_B = F c_B differ by
/// the gap g less the penetration δ: F = (P c_A − g + δ)/(c_A + c_B), c = a³/3EI with a = 1 m and
/// 0.6 m.
fn check(one_strip: bool) {
    let (spec, tip, touching) = overlapping(one_strip);
    let (system, sol) = solve(&spec, 1);
    let ei = E * WIDTH * (2.0 * HALF_DEPTH).powi(3) / 12.0;
    let (ca, cb) = (1.0 / (3.0 * ei), 0.6f64.powi(3) / (3.0 * ei));
    let r = system.contact_resultants(&sol.coordinates, &vec![0.0; system.ndof])[0];
    let penetration = -r.gap;
    let expected = (LOAD * ca - GAP + penetration) / (ca + cb);
    // the geometric nonlinearity at w/L = 2e-3 is of order (w/L)²; the contact force's resultant
    // lies ε ≈ 1e-4 m inside the tip, which changes the tip's deflection by 1.5ε/L (below)
    assert!(
        (r.normal / expected - 1.0).abs() < 2e-4,
        "{one_strip}: F = {} N, expected {expected} N",
        r.normal
    );
    assert!(penetration > 0.0 && penetration < 0.01 * HALF_DEPTH, "{penetration}");
    assert!(
        (r.arc_length - touching).abs() < 2e-4,
        "{one_strip}: contact at {} m, expected at {touching} m",
        r.arc_length
    );
    let b = &system.beams[0];
    let (element, xi) = b.locate(tip).unwrap();
    let w = b.position((element, xi), &sol.coordinates).y - 2.0 * HALF_DEPTH - GAP;
    let expected_w = -(LOAD - expected) * ca;
    assert!(
        (w / expected_w - 1.0).abs() < 1e-3,
        "{one_strip}: tip at {w} m, expected {expected_w} m"
    );
    // the first Newton step from the unloaded state would take the upper 9.5 mm down, through the
    // lower: the statics cut it, and 1 and 10 load steps meet at the same equilibrium
    let (_, stepped) = solve(&spec, 10);
    let apart = sol
        .coordinates
        .iter()
        .zip(&stepped.coordinates)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    assert!(apart < 1e-10, "{one_strip}: 1 and 10 load steps {apart} m apart");
}

#[test]
fn overlapping_cantilevers_press_as_springs_in_series() {
    check(false);
}

#[test]
fn a_strip_folded_onto_itself_presses_as_two_cantilevers() {
    check(true);
}

/// A free strip, tilted by 0.05 rad, falls at 1 m/s onto a free strip beneath it, strikes it with its
/// lower end, bounces and turns: the total energy at ρ∞ = 1 (no numerical damping), frictionless and
/// undamped, with its error from the time step (the scheme's second order).
fn collision_energy_drift(dt: f64) -> (f64, f64) {
    use crate::model::BeamVelocity;
    use crate::solver::{simulate, DynamicOptions};
    let mut spec = cantilever(1, 1.0, E, 1.0, 1.0, 1.0);
    let low = 2.0 * HALF_DEPTH + 0.001;
    let mut falling = strip("upper", &[[0.1, low], [0.4, low + 0.3 * 0.05f64.tan()]], 8.into());
    falling.velocity = Some(BeamVelocity::RigidBody {
        translation: [0.0, -1.0].into(),
        angular: AxialVector::AboutZ(0.0),
        about: None,
    });
    spec.beams = vec![falling, strip("lower", &[[0.0, 0.0], [0.5, 0.0]], 10.into())];
    spec.joints.clear();
    spec.contacts = vec![ContactSpec {
        stiffness: 1e9,
        ..contact("upper", "lower")
    }];
    let system = System::new(&spec).unwrap();
    let mut opts = DynamicOptions::new(0.01, dt);
    opts.rho_inf = 1.0;
    let (res, status) = simulate(&system, &opts, &mut |_, _| true);
    status.unwrap();
    let e0 = res.energies[0].balance();
    let drift = res.energies.iter().fold(0.0f64, |m, e| m.max((e.balance() - e0).abs())) / e0;
    let strained = res.energies.iter().fold(0.0f64, |m, e| m.max(e.strain + e.spring)) / e0;
    (drift, strained)
}

#[test]
fn two_strips_striking_each_other_without_friction_keep_their_energy() {
    let (coarse, strained) = collision_energy_drift(2e-5);
    let (fine, _) = collision_energy_drift(1e-5);
    eprintln!("drift {coarse:e} / {fine:e}, strained {strained}");
    assert!(
        strained > 0.05,
        "the strips took {strained} of the energy in strain and contact"
    );
    assert!(
        coarse < 1e-2 && fine < 0.4 * coarse,
        "energy drift {coarse:e} at dt, {fine:e} at dt/2"
    );
}
