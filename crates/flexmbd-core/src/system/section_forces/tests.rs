//! Section forces from equilibrium against exact statics.

use super::State;
use crate::math::{cross, Vec2};
use crate::model::*;
use crate::solver::{solve_static, NewtonOptions, StaticOptions};
use crate::system::tests::cantilever;
use crate::system::System;

const LENGTH: f64 = 0.4;
const E: f64 = 2.07e11;
const D: f64 = 1e-3;

fn section() -> (f64, f64) {
    let area = std::f64::consts::PI * D * D / 4.0;
    (area, std::f64::consts::PI * D.powi(4) / 64.0)
}

/// A statically solved cantilever: the system, q, λ and the points (element, ξ) of a fine grid.
struct Solved {
    system: System,
    q: Vec<f64>,
    lambda: Vec<f64>,
    points: Vec<(usize, f64)>,
}

/// The statically solved cantilever of `n` elements with `loads`.
fn solved(n: usize, loads: Vec<LoadSpec>) -> Solved {
    let (area, inertia) = section();
    let mut spec = cantilever(n, LENGTH, E, area, inertia, 7850.0);
    spec.loads = loads;
    let system = System::new(&spec).unwrap();
    let options = StaticOptions {
        load_steps: 4,
        newton: NewtonOptions {
            relative_tolerance: 1e-12,
            absolute_tolerance: 1e-14,
            max_iterations: 25,
            ..NewtonOptions::default()
        },
        ..StaticOptions::default()
    };
    let sol = solve_static(&system, &options).unwrap();
    let points = system.beams[0].geometry.grid(7);
    Solved {
        system,
        q: sol.coordinates,
        lambda: sol.multipliers,
        points,
    }
}

fn at_rest<'a>(q: &'a [f64], zeros: &'a [f64], lambda: &'a [f64]) -> State<'a> {
    State {
        q,
        v: zeros,
        a: zeros,
        lambda,
        t: 0.0,
    }
}

fn tip() -> MarkerSpec {
    MarkerSpec::Beam {
        beam: "beam".into(),
        arc_length: LENGTH,
    }
}

#[test]
fn a_large_tip_load_gives_the_load_times_its_deformed_lever_arm() {
    let (_, inertia) = section();
    let p = Vec2::new(0.3, -10.0) * (E * inertia / (LENGTH * LENGTH)); // α = PL²/EI = 10: the tip turns 70°
    for n in [2, 5, 16] {
        let load = LoadSpec::Force {
            name: "P".into(),
            at: tip(),
            force: [p.x, p.y].into(),
            follower: false,
            function: Default::default(),
        };
        let Solved {
            system,
            q,
            lambda,
            points,
        } = solved(n, vec![load]);
        let zeros = vec![0.0; q.len()];
        let forces = system.section_forces(0, &points, &at_rest(&q, &zeros, &lambda));
        let b = &system.beams[0];
        let r_tip = b.position((n - 1, 1.0), &q);
        let scale = p.norm() * LENGTH;
        for (&point, f) in points.iter().zip(&forces) {
            let r = b.position(point, &q);
            let exact = cross(r_tip - r, p);
            assert!(
                (f.moment - exact).abs() <= 1e-9 * scale,
                "n={n} {point:?}: {} vs {exact}",
                f.moment
            );
            let t = crate::element::hermite::HermiteShape::at(point.1, b.elements[point.0].length)
                .slope(&b.element_coordinates(point.0, &q))
                .normalize();
            // N and Q carry the static residual: Newton stops at rtol = 1e-8 of the coordinates
            assert!(
                (f.axial - p.dot(&t)).abs() <= 1e-8 * p.norm(),
                "n={n} {point:?}: N = {} vs {}",
                f.axial,
                p.dot(&t)
            );
            assert!((f.shear - p.dot(&crate::math::perp(t))).abs() <= 1e-8 * p.norm());
        }
    }
}

#[test]
fn a_tip_moment_gives_a_constant_moment() {
    let (_, inertia) = section();
    let m = 0.5 * std::f64::consts::PI * E * inertia / LENGTH; // a quarter circle
    let load = LoadSpec::Moment {
        name: "M".into(),
        at: tip(),
        moment: crate::model::AxialVector::AboutZ(m),
        follower: false,
        function: Default::default(),
    };
    let Solved {
        system,
        q,
        lambda,
        points,
    } = solved(4, vec![load]);
    let zeros = vec![0.0; q.len()];
    for f in system.section_forces(0, &points, &at_rest(&q, &zeros, &lambda)) {
        assert!(
            (f.moment - m).abs() <= 1e-9 * m && f.axial.abs() <= 1e-9 * m / LENGTH,
            "{f:?}"
        );
    }
}

#[test]
fn a_small_uniform_load_gives_the_parabola_with_two_elements() {
    // linear range: M(s) = −w (L − s)² / 2 for a load w per unit length downwards
    let w = 1e-3;
    let load = LoadSpec::Distributed {
        name: "w".into(),
        beam: "beam".into(),
        load: [0.0, -w].into(),
        function: Default::default(),
    };
    let Solved {
        system,
        q,
        lambda,
        points,
    } = solved(2, vec![load]);
    let zeros = vec![0.0; q.len()];
    let forces = system.section_forces(0, &points, &at_rest(&q, &zeros, &lambda));
    let root = w * LENGTH * LENGTH / 2.0;
    for (&(e, xi), f) in points.iter().zip(&forces) {
        let s = system.beams[0].geometry.arc_length(e, xi);
        let exact = -w * (LENGTH - s).powi(2) / 2.0;
        assert!(
            (f.moment - exact).abs() <= 1e-6 * root,
            "s={s}: {} vs {exact}",
            f.moment
        );
    }
}

#[test]
fn the_moment_at_the_clamp_is_the_clamps_reaction() {
    let (_, inertia) = section();
    let load = LoadSpec::Force {
        name: "P".into(),
        at: tip(),
        force: [0.0, -3.0 * E * inertia / (LENGTH * LENGTH)].into(),
        follower: false,
        function: Default::default(),
    };
    let Solved { system, q, lambda, .. } = solved(3, vec![load]);
    let zeros = vec![0.0; q.len()];
    let at_clamp = system.section_forces(0, &[(0, 0.0)], &at_rest(&q, &zeros, &lambda))[0];
    let mut reactions = Vec::new();
    system.reactions(&q, 0.0, &lambda, &mut reactions);
    // the clamp acts on the beam with (Fx, Fy, Mz); the part beyond the root section balances it
    let (fy, mz) = (reactions[1], reactions[2]);
    assert!(
        (at_clamp.moment + mz).abs() <= 1e-10 * mz.abs(),
        "{} vs {}",
        at_clamp.moment,
        -mz
    );
    assert!((at_clamp.shear + fy).abs() <= 1e-10 * fy.abs());
}
