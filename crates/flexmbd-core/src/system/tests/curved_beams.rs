//! Curved beams and stress-free shapes against exact solutions: a quarter-circle cantilever
//! (the unit-load integral of the arc), a straight strip closed into a circle (M = EI/R), and a
//! strip bent into a U between parallel clamps (the elastica).

use super::*;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const E: f64 = 2.1e11;

/// A clamp of beam `beam` at arc length `s` to the ground at `at`, the ground's direction `angle`.
fn clamp(name: &str, s: f64, at: [f64; 2], angle: f64) -> JointSpec {
    JointSpec::Weld {
        name: name.into(),
        a: MarkerSpec::Beam {
            beam: "beam".into(),
            arc_length: s,
        },
        b: MarkerSpec::Ground {
            position: at.into(),
            angle: angle.into(),
        },
    }
}

/// The beam of `cantilever` along `points` with stress-free `shape` and only the joints given.
fn curved(
    points: Vec<PathPoint>,
    n: usize,
    area: f64,
    inertia: f64,
    shape: ReferenceShape,
    joints: Vec<JointSpec>,
) -> ModelSpec {
    let mut spec = cantilever(n, 1.0, E, area, inertia, 7850.0);
    spec.beams[0].points = points;
    spec.beams[0].reference_shape = shape;
    spec.joints = joints;
    spec
}

fn arc(centre: [f64; 2], radius: f64, start_angle: f64, end_angle: f64) -> PathPoint {
    PathPoint::Arc(Arc {
        centre,
        radius,
        start_angle,
        end_angle,
    })
}

/// Tip displacement of the quarter-circle cantilever x = R cos φ, y = R sin φ (clamped at φ = 0)
/// under the tip force f, by the unit-load method: δᵢ = ∫ (M Mᵢ/EI + N Nᵢ/EA) ds, M = (r_tip − r) × F,
/// N = F·t, integrated by Simpson's rule on 2000 intervals.
fn arc_tip_displacement(r: f64, ea: f64, ei: f64, f: Vec2) -> Vec2 {
    let tip = Vec2::new(0.0, r);
    let n = 2000;
    let mut out = Vec2::zeros();
    for k in 0..=n {
        let phi = FRAC_PI_2 * k as f64 / n as f64;
        let w = if k == 0 || k == n {
            1.0
        } else if k % 2 == 1 {
            4.0
        } else {
            2.0
        } * FRAC_PI_2
            * r
            / (3.0 * n as f64);
        let (point, tangent) = (Vec2::new(phi.cos(), phi.sin()) * r, Vec2::new(-phi.sin(), phi.cos()));
        let moment = |force: Vec2| crate::math::cross(tip - point, force);
        for (i, unit) in [Vec2::x(), Vec2::y()].iter().enumerate() {
            out[i] += w * (moment(f) * moment(*unit) / ei + f.dot(&tangent) * unit.dot(&tangent) / ea);
        }
    }
    out
}

#[test]
fn a_smooth_arc_cantilever_deflects_as_the_arc_not_as_its_polygon() {
    let (r, area, inertia) = (1.0f64, 1e-4, 1e-4 * 1e-4 / 12.0);
    let (ea, ei) = (E * area, E * inertia);
    // δ/R ≈ 1e-5: the linear theory holds to that relative order
    let force = Vec2::new(0.3, 1.0) * (1e-5 * 4.0 * ei / (PI * r.powi(3)));
    let exact = arc_tip_displacement(r, ea, ei, force);
    let tip_load = |mut spec: ModelSpec| {
        let tip = crate::geometry::BeamGeometry::new("beam", &spec.beams[0].points, &spec.beams[0].elements)
            .unwrap()
            .length();
        spec.loads.push(LoadSpec::Force {
            name: "P".into(),
            at: MarkerSpec::Beam {
                beam: "beam".into(),
                arc_length: tip,
            },
            force: [force.x, force.y].into(),
            follower: false,
            function: Default::default(),
        });
        spec
    };
    let displacement = |spec: ModelSpec| {
        let (system, sol) = solve(&spec, 1);
        let l = system.beams[0].length();
        let point = system.beams[0].locate(l).unwrap();
        system.beams[0].position(point, &sol.coordinates) - system.beams[0].position(point, &system.q0)
    };
    let clamped = vec![clamp("clamp", 0.0, [r, 0.0], FRAC_PI_2)];
    let n = 16;
    let smooth = displacement(tip_load(curved(
        vec![arc([0.0, 0.0], r, 0.0, FRAC_PI_2)],
        n,
        area,
        inertia,
        Default::default(),
        clamped.clone(),
    )));
    let chords: Vec<PathPoint> = (0..=n)
        .map(|k| FRAC_PI_2 * k as f64 / n as f64)
        .map(|phi| PathPoint::Point([r * phi.cos(), r * phi.sin()].into()))
        .collect();
    let polygon = displacement(tip_load(curved(chords, n, area, inertia, Default::default(), clamped)));
    let (e_smooth, e_polygon) = (
        (smooth - exact).norm() / exact.norm(),
        (polygon - exact).norm() / exact.norm(),
    );
    println!("tip displacement {smooth:?} (arc of {n} elements), {polygon:?} (polygon), exact {exact:?}: errors {e_smooth:.2e}, {e_polygon:.2e}");
    assert!(e_smooth < 1e-4, "{e_smooth:e}");
    assert!(
        e_polygon > 10.0 * e_smooth,
        "the polygon of chords is a stiffer, different structure"
    );
}

#[test]
fn a_straight_strip_closed_into_a_circle_stays_a_circle_with_m_ei_over_r() {
    // a strip of length 2πR laid as a circle from the origin, both ends clamped there along +x
    let (r, t, width) = (0.2, 1e-3f64, 0.01);
    let (area, inertia) = (width * t, width * t.powi(3) / 12.0);
    let length = TAU * r;
    let spec = curved(
        vec![arc([0.0, r], r, -FRAC_PI_2, 1.5 * PI)],
        32,
        area,
        inertia,
        ReferenceShape::Named(NamedShape::Straight),
        vec![
            clamp("start", 0.0, [0.0, 0.0], 0.0),
            clamp("end", length, [0.0, 0.0], 0.0),
        ],
    );
    let (system, sol) = solve(&spec, 1);
    let beam = &system.beams[0];
    let radius_error = (0..=320)
        .map(|k| beam.locate(length * k as f64 / 320.0).unwrap())
        .map(|p| ((beam.position(p, &sol.coordinates) - Vec2::new(0.0, r)).norm() / r - 1.0).abs())
        .fold(0.0, f64::max);
    let points: Vec<(usize, f64)> = (0..32)
        .flat_map(|el| [0.0, 0.25, 0.5, 0.75, 1.0].map(|x| (el, x)))
        .collect();
    let (c, moment) = (t / 2.0, E * inertia / r);
    let sigma = E * t / (2.0 * r);
    for method in [StressMethod::Equilibrium, StressMethod::Curvature] {
        let table = static_stress(&system, &sol, &points, &[c, -c], method);
        let stress_error = table
            .stress
            .chunks_exact(2)
            .map(|pair| (pair[0] + sigma).abs().max((pair[1] - sigma).abs()) / sigma)
            .fold(0.0, f64::max);
        let moment_error = table
            .bending_moment
            .iter()
            .map(|m| (m / moment - 1.0).abs())
            .fold(0.0, f64::max);
        println!("{method:?}: largest stress error {stress_error:.2e}, moment error {moment_error:.2e}; radius error {radius_error:.2e}");
        if method == StressMethod::Equilibrium {
            assert!(stress_error <= 1e-3 && moment_error <= 1e-3);
        }
    }
    assert!(radius_error < 1e-4, "{radius_error:e}");
}

/// ∫₀^π √(sin ψ) dψ and ∫₀^π dψ/√(sin ψ), from Γ(1/4) = 3.625609908221908 and
/// Γ(3/4) = 1.225416702465178: √π Γ(3/4)/Γ(5/4) and √π Γ(1/4)/Γ(3/4).
fn loop_integrals() -> (f64, f64) {
    let (g14, g34) = (3.625_609_908_221_908, 1.225_416_702_465_178);
    (PI.sqrt() * g34 / (g14 / 4.0), PI.sqrt() * g14 / g34)
}

#[test]
fn a_straight_strip_bent_into_a_u_between_parallel_clamps_is_the_flattened_loop_elastica() {
    // Clamps at (0, 0) along +x and (0, D) along −x; a strip of length ℓ = I₂ D/I₁ takes the
    // elastica EI κ²/2 = F sin ψ (ψ the tangent's angle, F the clamps' pull across the gap): zero
    // curvature at the clamps, κ = I₁/D at the apex, which lies 2D/I₁ beyond the clamps.
    let (d, t, width) = (0.02, 1e-4f64, 0.01);
    let (area, inertia) = (width * t, width * t.powi(3) / 12.0);
    let (i1, i2) = loop_integrals();
    let length = i2 * d / i1;
    // installed as a half circle of diameter D between two straight runs of the same length
    let run = (length - PI * d / 2.0) / 2.0;
    let points = vec![
        PathPoint::Point([0.0, 0.0].into()),
        arc([run, d / 2.0], d / 2.0, -FRAC_PI_2, FRAC_PI_2),
        PathPoint::Point([0.0, d].into()),
    ];
    let spec = curved(
        points,
        48,
        area,
        inertia,
        ReferenceShape::Named(NamedShape::Straight),
        vec![
            clamp("lower", 0.0, [0.0, 0.0], 0.0),
            clamp("upper", length, [0.0, d], PI),
        ],
    );
    let (system, sol) = solve(&spec, 1);
    let beam = &system.beams[0];
    let apex = beam.locate(length / 2.0).unwrap();
    let apex_x = beam.position(apex, &sol.coordinates).x;
    let points: Vec<(usize, f64)> = (0..48).flat_map(|el| [0.0, 0.5, 1.0].map(|x| (el, x))).collect();
    let table = static_stress(&system, &sol, &points, &[t / 2.0, -t / 2.0], StressMethod::Equilibrium);
    let peak = table.stress.iter().fold(0.0f64, |m, s| m.max(s.abs()));
    let expected = E * t / 2.0 * i1 / d;
    println!(
        "apex at x = {apex_x:.6} m (elastica {:.6} m); peak stress {:.4} MPa (elastica {:.4} MPa)",
        2.0 * d / i1,
        peak / 1e6,
        expected / 1e6
    );
    assert!((apex_x / (2.0 * d / i1) - 1.0).abs() < 1e-3);
    assert!((peak / expected - 1.0).abs() < 2e-3);
}

#[test]
fn a_straight_strip_installed_as_a_u_with_free_runs_is_formed_into_an_elastica() {
    // A flat cable 0.5 m long clamped at (−0.35, 0) along +x and at (−0.1, D) along −x, installed as a U
    // (a half circle of diameter D between the runs): nothing supports the runs, so the whole cable takes
    // the elastica of its two clamps. Along an elastica without distributed load the internal force n is
    // constant, and so is the first integral H = M²/(2EI) + n·t = M²/(2EI) + N (Kirchhoff's analogy).
    // A full Newton step from the half circle fails; the forming path of the static solve gets there.
    let (d, t, width) = (0.02, 0.2e-3f64, 0.02);
    let (area, inertia) = (width * t, width * t.powi(3) / 12.0);
    let (lower, upper, length) = (-0.35, -0.1, 0.5);
    let turn = (length - PI * d / 2.0 + lower + upper) / 2.0;
    let elements = 250;
    let spec = curved(
        vec![
            PathPoint::Point([lower, 0.0].into()),
            arc([turn, d / 2.0], d / 2.0, -FRAC_PI_2, FRAC_PI_2),
            PathPoint::Point([upper, d].into()),
        ],
        elements,
        area,
        inertia,
        ReferenceShape::Named(NamedShape::Straight),
        vec![
            clamp("frame", 0.0, [lower, 0.0], 0.0),
            clamp("carriage", length, [upper, d], PI),
        ],
    );
    let (system, sol) = solve(&spec, 1);
    let points: Vec<(usize, f64)> = (0..elements).flat_map(|el| [0.0, 0.5].map(|x| (el, x))).collect();
    let table = static_stress(&system, &sol, &points, &[0.0], StressMethod::Equilibrium);
    let ei = E * inertia;
    let h: Vec<f64> = table
        .bending_moment
        .iter()
        .zip(&table.axial_force)
        .map(|(m, n)| m * m / (2.0 * ei) + n)
        .collect();
    let peak = table
        .bending_moment
        .iter()
        .fold(0.0f64, |a, m| a.max(m * m / (2.0 * ei)));
    let spread = h.iter().fold(f64::NEG_INFINITY, |a, &x| a.max(x)) - h.iter().fold(f64::INFINITY, |a, &x| a.min(x));
    println!(
        "H spread {:.2e} of the peak M²/2EI {peak:.3e} N, after {} increments and {} iterations",
        spread / peak,
        sol.load_increments,
        sol.newton_iterations
    );
    assert!(sol.load_increments > 1, "formed in increments");
    assert!(spread <= 1e-3 * peak);
}

#[test]
fn a_straight_strip_installed_as_three_quarters_of_a_circle_springs_back_straight_in_statics() {
    // clamped at its first point along +x and free: the equilibrium is the straight strip, stress-free,
    // its tip a length L out along +x, however coiled the start.
    let (r, t, width) = (0.1, 1e-3f64, 0.01);
    let (area, inertia) = (width * t, width * t.powi(3) / 12.0);
    let length = 1.5 * PI * r;
    let spec = curved(
        vec![arc([0.0, r], r, -FRAC_PI_2, PI)],
        24,
        area,
        inertia,
        ReferenceShape::Named(NamedShape::Straight),
        vec![clamp("clamp", 0.0, [0.0, 0.0], 0.0)],
    );
    let system = System::new(&spec).unwrap();
    assert!(system.is_formed());
    let sol = solve_static(&system, &StaticOptions::default()).unwrap();
    let beam = &system.beams[0];
    let tip = beam.position(beam.locate(length).unwrap(), &sol.coordinates);
    println!(
        "tip {tip:?} after {} increments, {} iterations",
        sol.load_increments, sol.newton_iterations
    );
    assert!((tip - Vec2::new(length, 0.0)).norm() < 1e-9 * length, "{tip:?}");
}
