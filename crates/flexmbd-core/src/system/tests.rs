use super::*;
use crate::element::ancf_beam_2d::{BeamIntegration, StressCurvature};
use crate::math::Vec2;
use crate::model::*;
use crate::solver::{solve_static, StaticOptions};
use section_forces::Motion;
use stress::StressTable;

/// The rectangular section of area A and second moment I: height h = √(12 I/A), fibres at ±h/2.
fn rectangle(area: f64, second_moment: f64) -> SectionSpec {
    let half_height = (12.0 * second_moment / area).sqrt() / 2.0;
    SectionSpec {
        area,
        second_moment,
        fibre_top: half_height,
        fibre_bottom: -half_height,
    }
}

/// Straight beam along +x from the origin, clamped at x = 0.
pub(crate) fn cantilever(n: usize, length: f64, e: f64, area: f64, second_moment: f64, density: f64) -> ModelSpec {
    ModelSpec {
        gravity: [0.0, 0.0].into(),
        beams: vec![BeamSpec {
            name: "beam".into(),
            points: vec![
                PathPoint::Point([0.0, 0.0].into()),
                PathPoint::Point([length, 0.0].into()),
            ],
            elements: n.into(),
            material: None,
            youngs_modulus: e,
            density,
            section: rectangle(area, second_moment),
            damping_beta: 0.0,
            axial_strain: Default::default(),
            curvature: Default::default(),
            integration: Default::default(),
            velocity: None,
            prestrain: 0.0,
            natural_length: None,
            reference_shape: Default::default(),
            node_coordinates: None,
            point_masses: Vec::new(),
        }],
        joints: vec![JointSpec::Weld {
            name: "clamp".into(),
            a: MarkerSpec::Beam {
                beam: "beam".into(),
                arc_length: 0.0,
            },
            b: MarkerSpec::Ground {
                position: [0.0, 0.0].into(),
                angle: 0.0.into(),
            },
        }],
        ..ModelSpec::default()
    }
}

/// The cantilever with a fixed force `force` [N] at its free end.
fn tip_loaded(n: usize, length: f64, e: f64, area: f64, second_moment: f64, force: [f64; 2]) -> ModelSpec {
    let mut spec = cantilever(n, length, e, area, second_moment, 7850.0);
    spec.loads.push(LoadSpec::Force {
        name: "P".into(),
        at: tip(length),
        force: force.into(),
        follower: false,
        function: Default::default(),
    });
    spec
}

/// The assembled system and its static equilibrium with `load_steps` initial load increments.
fn solve(spec: &ModelSpec, load_steps: usize) -> (System, crate::solver::StaticSolution) {
    let system = System::new(spec).unwrap();
    let sol = solve_static(
        &system,
        &StaticOptions {
            load_steps,
            ..Default::default()
        },
    )
    .unwrap();
    (system, sol)
}

fn tip(length: f64) -> MarkerSpec {
    MarkerSpec::Beam {
        beam: "beam".into(),
        arc_length: length,
    }
}

fn tip_position(system: &System, q: &[f64]) -> Vec2 {
    let b = &system.beams[0];
    let d = b.first_dof + 4 * b.elements.len();
    Vec2::new(q[d], q[d + 1])
}

#[test]
fn elastica_tip_load_slender_beam() {
    // Bisshopp & Drucker: v/L and u/L for α = PL²/EI (SPEC §6)
    let (length, d, e) = (0.4, 1e-3, 2.07e11);
    let area = std::f64::consts::PI * d * d / 4.0;
    let inertia = std::f64::consts::PI * d.powi(4) / 64.0;
    for (alpha, v_ref, u_ref) in [
        (1.0, 0.3017207738, 0.0564332363),
        (3.0, 0.6032534411, 0.2544201846),
        (10.0, 0.8106090, 0.5549956),
    ] {
        let spec = tip_loaded(
            16,
            length,
            e,
            area,
            inertia,
            [0.0, -alpha * e * inertia / (length * length)],
        );
        let (system, sol) = solve(&spec, 4);
        let p = tip_position(&system, &sol.coordinates);
        let (v, u) = (-p.y / length, 1.0 - p.x / length);
        println!(
            "alpha={alpha}: v/L={v:.7} ({v_ref}) u/L={u:.7} ({u_ref}) increments={}",
            sol.load_increments
        );
        assert!((v - v_ref).abs() < 1e-3 && (u - u_ref).abs() < 1e-3);
    }
}

#[test]
fn a_graded_mesh_of_unequal_elements_is_exact_for_a_tip_loaded_cantilever() {
    // a cubic element is exact for the linear moment of a tip load, whatever its length: three short
    // elements over the first 5 % of the beam and one over the rest give δ = PL³/(3EI) to the
    // linear theory's (δ/L)² = 1e-8 (measured 4.9e-8)
    let (length, d, e) = (0.4, 1e-3, 2.07e11);
    let (area, inertia) = (
        std::f64::consts::PI * d * d / 4.0,
        std::f64::consts::PI * d.powi(4) / 64.0,
    );
    let force = 1e-4 * e * inertia / (length * length);
    let mut spec = tip_loaded(4, length, e, area, inertia, [0.0, -force]);
    spec.beams[0].points = [0.0, 0.05 * length, length]
        .map(|x| PathPoint::Point([x, 0.0].into()))
        .to_vec();
    spec.beams[0].elements = Elements::PerSegment(vec![3, 1]);
    let (system, sol) = solve(&spec, 1);
    assert_eq!(system.beams[0].elements.len(), 4);
    let deflection = -tip_position(&system, &sol.coordinates).y;
    let exact = force * length.powi(3) / (3.0 * e * inertia);
    println!("graded tip deflection {deflection:.9e} m, exact {exact:.9e} m");
    assert!((deflection / exact - 1.0).abs() < 1e-6);
}

/// A graded, damped, pre-tensioned wire of 3 + 10 elements (not a multiple of the lanes) with
/// the strain measure and curvature given, evaluated by the batched kernel and element by element,
/// with coordinates bent from the start ones and velocities.
fn graded_wire(
    strain: crate::element::ancf_beam_2d::AxialStrain,
    curvature: crate::element::ancf_beam_2d::CurvatureMeasure,
) -> (System, System, Vec<f64>, Vec<f64>) {
    let (length, d) = (0.4, 1e-3);
    let (area, inertia) = (
        std::f64::consts::PI * d * d / 4.0,
        std::f64::consts::PI * d.powi(4) / 64.0,
    );
    let mut spec = cantilever(4, length, 2.1e11, area, inertia, 7850.0);
    let beam = &mut spec.beams[0];
    beam.points = [0.0, 0.1 * length, length]
        .map(|x| PathPoint::Point([x, 0.0].into()))
        .to_vec();
    beam.elements = Elements::PerSegment(vec![3, 10]);
    beam.damping_beta = 1e-3;
    beam.prestrain = 1e-4;
    beam.axial_strain = strain;
    beam.curvature = curvature;
    beam.integration = BeamIntegration {
        axial_points: 5,
        bending_points: 3,
    };
    let batched = System::new(&spec).unwrap();
    assert!(batched.beams[0].elements.lanes().is_some());
    let mut scalar = batched.clone();
    scalar.beams[0].elements = BeamElements::scalar(batched.beams[0].elements.to_vec());
    let n = batched.q0.len();
    let q: Vec<f64> = (0..n)
        .map(|i| {
            batched.q0[i]
                + if i % 4 == 1 {
                    0.01 * (i as f64 / n as f64).powi(2)
                } else {
                    0.0
                }
        })
        .collect();
    let v: Vec<f64> = (0..n).map(|i| 0.1 * (i as f64).sin()).collect();
    (batched, scalar, q, v)
}

/// The largest difference of x and y relative to the largest entry of y.
fn relative_difference(x: &[f64], y: &[f64]) -> f64 {
    let scale = y.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
    x.iter().zip(y).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs())) / scale
}

#[test]
fn batched_residual_matches_the_element_by_element_one() {
    // the wire bent, moving and accelerating, with each strain measure and curvature; the two
    // residuals differ by the round-off of the element forces (see the element's test),
    // neighbours' forces nearly cancelling at the shared nodes
    use crate::element::ancf_beam_2d::{AxialStrain, CurvatureMeasure};
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curvature in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            let (batched, scalar, q, v) = graded_wire(strain, curvature);
            let n = q.len();
            let a: Vec<f64> = (0..n).map(|i| (i as f64).cos()).collect();
            let lambda = vec![0.0; batched.dim() - n];
            let (mut r_batched, mut r_scalar) = (vec![0.0; batched.dim()], vec![0.0; batched.dim()]);
            batched.residual(&q, &v, Some(&a), &lambda, 0.0, 1.0, &mut r_batched);
            scalar.residual(&q, &v, Some(&a), &lambda, 0.0, 1.0, &mut r_scalar);
            let err = relative_difference(&r_batched, &r_scalar);
            assert!(err <= 1e-12, "{strain:?} {curvature:?}: {err:e}");
            // a formed stage is evaluated by the batched kernel too
            let (stage_batched, stage_scalar) = (batched.formed(0.5), scalar.formed(0.5));
            assert!(stage_batched.beams[0].elements.lanes().is_some());
            stage_batched.residual(&q, &v, Some(&a), &lambda, 0.0, 1.0, &mut r_batched);
            stage_scalar.residual(&q, &v, Some(&a), &lambda, 0.0, 1.0, &mut r_scalar);
            let err = relative_difference(&r_batched, &r_scalar);
            assert!(err <= 1e-12, "formed, {strain:?} {curvature:?}: {err:e}");
        }
    }
}

#[test]
fn batched_iteration_matrix_matches_the_element_by_element_one() {
    // the wire bent, with each strain measure and curvature, for a static step (K alone), the
    // damping matrix alone and a dynamic step's c_M M + c_C C + c_K K (h = 1e-4 s, Newmark
    // β = 1/4, γ = 1/2); the element matrices differ by their round-off (about 1e-15 of the
    // largest entry, see the element's test), summed over the two elements at a node
    use crate::element::ancf_beam_2d::{AxialStrain, CurvatureMeasure};
    let h: f64 = 1e-4;
    let coefficients = [(0.0, 0.0, 1.0), (0.0, 1.0, 0.0), (4.0 / (h * h), 2.0 / h, 1.0)];
    let mut worst: f64 = 0.0;
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curvature in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            let (batched, scalar, q, v) = graded_wire(strain, curvature);
            let lambda = vec![0.0; batched.dim() - q.len()];
            for (mass, damping, stiffness) in coefficients {
                let c = MatrixCoefficients {
                    mass,
                    damping,
                    stiffness,
                };
                let nnz = batched.pattern.nnz();
                let (mut m_batched, mut m_scalar) = (vec![0.0; nnz], vec![0.0; nnz]);
                batched.iteration_matrix_without_contacts(&q, &v, &lambda, 0.0, 1.0, c, &mut m_batched);
                scalar.iteration_matrix_without_contacts(&q, &v, &lambda, 0.0, 1.0, c, &mut m_scalar);
                let err = relative_difference(&m_batched, &m_scalar);
                worst = worst.max(err);
                assert!(err <= 1e-12, "{strain:?} {curvature:?} {c:?}: {err:e}");
            }
        }
    }
    println!("largest relative difference {worst:e}");
}

#[test]
fn gerstmayr_irschik_extensible_benchmark() {
    // L = 2 m, b = h = 0.1 m, E = 2.07e11 Pa, P = 3EI/L² in −y (SPEC §6)
    let (length, e, b) = (2.0, 2.07e11, 0.1f64);
    let (area, inertia) = (b * b, b.powi(4) / 12.0);
    for (n, reference, tol) in [
        (8, (-0.50850924, -1.20719776), 2e-8),
        (32, (-0.508537304326, -1.207239854550), 1e-6),
    ] {
        let mut spec = tip_loaded(
            n,
            length,
            e,
            area,
            inertia,
            [0.0, -3.0 * e * inertia / (length * length)],
        );
        // the published 8-element value was computed with 5 axial Gauss points
        spec.beams[0].integration = BeamIntegration {
            axial_points: 5,
            bending_points: 3,
        };
        let (system, sol) = solve(&spec, 2);
        let p = tip_position(&system, &sol.coordinates);
        let (ux, uy) = (p.x - length, p.y);
        println!(
            "n={n}: ({ux:.12}, {uy:.12}) vs {reference:?}: rel {:.2e} {:.2e}",
            (ux / reference.0 - 1.0).abs(),
            (uy / reference.1 - 1.0).abs()
        );
        assert!((ux / reference.0 - 1.0).abs() <= tol && (uy / reference.1 - 1.0).abs() <= tol);
    }
}

#[test]
fn tip_moment_gives_surface_stress_e_c_over_r_with_the_sign_convention() {
    // pure moment M: arc of radius R = EI/M, fibre stress −E y/R (compression on the side the beam
    // bends towards, y > 0 for M > 0); exact everywhere for the inextensible arc
    let (length, e, d) = (0.4, 2.07e11, 1e-3f64);
    let (area, inertia) = (
        std::f64::consts::PI * d * d / 4.0,
        std::f64::consts::PI * d.powi(4) / 64.0,
    );
    let moment = 0.5 * std::f64::consts::PI * e * inertia / length; // φ = π/2
    let mut spec = cantilever(8, length, e, area, inertia, 7850.0);
    spec.loads.push(LoadSpec::Moment {
        name: "M".into(),
        at: tip(length),
        moment: crate::model::AxialVector::AboutZ(moment),
        follower: false,
        function: Default::default(),
    });
    let (system, sol) = solve(&spec, 2);
    let radius = e * inertia / moment;
    let c = d / 2.0;
    // nodes, Barlow points (ξ = ½ ∓ 1/(2√3)) and the middle of every element
    let barlow = 0.5 / 3f64.sqrt();
    let xs = [0.0, 0.5 - barlow, 0.5, 0.5 + barlow, 1.0];
    let points: Vec<(usize, f64)> = (0..8).flat_map(|el| xs.map(|x| (el, x))).collect();
    let table = static_stress(&system, &sol, &points, &[c, -c], StressMethod::Curvature);
    let expected = e * c / radius;
    // from equilibrium the moment is the applied one everywhere, to round-off
    let recovered = static_stress(&system, &sol, &points, &[c, -c], StressMethod::Equilibrium);
    for (k, pair) in recovered.stress.chunks_exact(2).enumerate() {
        let exact = moment * c / inertia;
        assert!(
            (pair[0] + exact).abs() <= 1e-9 * exact && (pair[1] - exact).abs() <= 1e-9 * exact,
            "point {k}"
        );
    }
    for (k, pair) in table.stress.chunks_exact(2).enumerate() {
        // measured with 8 elements (l/R = 0.2): ≈ 5e-4 at the Barlow points, ≈ 1e-3 at the middle and
        // ≈ 5e-3 at the nodes, where the cubic interpolant's curvature is least accurate
        let tol = if k % 5 == 1 || k % 5 == 3 { 1e-3 } else { 1e-2 };
        assert!(
            (pair[0] + expected).abs() <= tol * expected,
            "point {k}: top {} vs {}",
            pair[0],
            -expected
        );
        assert!(
            (pair[1] - expected).abs() <= tol * expected,
            "point {k}: bottom {} vs {expected}",
            pair[1]
        );
        assert!((table.bending_moment[k] - moment).abs() <= tol * moment);
    }
}

#[test]
fn drooping_cantilever_is_in_tension_on_top() {
    let (length, e, d) = (0.4, 2.07e11, 1e-3f64);
    let (area, inertia) = (
        std::f64::consts::PI * d * d / 4.0,
        std::f64::consts::PI * d.powi(4) / 64.0,
    );
    let mut spec = cantilever(8, length, e, area, inertia, 7850.0);
    spec.gravity = [0.0, -9.81].into();
    let system = System::new(&spec).unwrap();
    let sol = solve_static(&system, &StaticOptions::default()).unwrap();
    for method in [StressMethod::Curvature, StressMethod::Equilibrium] {
        let table = static_stress(&system, &sol, &[(0, 0.0)], &[d / 2.0, -d / 2.0], method);
        assert!(table.curvature[0] < 0.0 && table.stress[0] > 0.0 && table.stress[1] < 0.0);
        // root moment of the beam's weight ρA g L²/2: the deflection shortens the lever arm by
        // ≈ 1e-3 relative; the curvature of 8 cubic elements at the clamp is ≈ 1 % off
        let root = 7850.0 * area * 9.81 * length * length / 2.0;
        let tol = if method == StressMethod::Equilibrium {
            2e-3
        } else {
            2e-2
        };
        assert!(
            (table.bending_moment[0].abs() / root - 1.0).abs() < tol,
            "{method:?}: {} vs {root}",
            table.bending_moment[0]
        );
    }
}

/// The section table of a static solution (at rest, t = 0) at planar fibres y [m].
fn static_stress(
    system: &System,
    sol: &crate::solver::StaticSolution,
    points: &[(usize, f64)],
    fibres: &[f64],
    method: StressMethod,
) -> StressTable {
    let fibres: Vec<_> = fibres.iter().map(|&y| Some([y, 0.0])).collect();
    static_table(system, sol, points, &fibres, method)
}

/// The section table of a static solution of beam 0 at the fibres (y, z) [m] (None: the largest).
fn static_table(
    system: &System,
    sol: &crate::solver::StaticSolution,
    points: &[(usize, f64)],
    fibres: &[Option<[f64; 2]>],
    method: StressMethod,
) -> StressTable {
    let zeros = vec![0.0; system.ndof];
    let motion = Motion {
        q: &sol.coordinates,
        v: &zeros,
        a: &zeros,
        lambda: &sol.multipliers,
        t: &[0.0],
    };
    system.beam_stress(0, points, fibres, &motion, method, StressCurvature::Geometric)
}

/// A flexible pendulum: the cantilever pinned instead of clamped, a 0.1 kg body welded at its tip,
/// under gravity; its chain of nodes and the joints beside them form a band with no border.
fn flexible_pendulum() -> ModelSpec {
    let mut spec = cantilever(32, 1.0, 2.1e11, 1e-4, 1e-9, 7850.0);
    spec.gravity = [0.0, -9.81].into();
    let JointSpec::Weld { a, b, .. } = spec.joints[0].clone() else {
        unreachable!("the cantilever's clamp")
    };
    spec.joints[0] = JointSpec::Revolute {
        name: "pivot".into(),
        a,
        b,
        angle: None,
    };
    with_tip_body(spec)
}

/// `spec` (the 1 m cantilever's beam) with a 0.1 kg body (J = 1e-5 kg·m²) welded at its tip.
pub(crate) fn with_tip_body(mut spec: ModelSpec) -> ModelSpec {
    spec.rigid_bodies.push(RigidBodySpec {
        name: "tip".into(),
        mass: 0.1,
        inertia: 1e-5.into(),
        position: [1.0, 0.0].into(),
        angle: 0.0.into(),
        velocity: [0.0; 3].into(),
    });
    spec.joints.push(JointSpec::Weld {
        name: "weld".into(),
        a: tip(1.0),
        b: MarkerSpec::Body {
            body: "tip".into(),
            local: [0.0, 0.0].into(),
            angle: 0.0.into(),
        },
    });
    spec
}

#[test]
fn banded_sparse_and_dense_factorizations_give_the_same_motion() {
    use crate::linalg::LinearSolver;
    use crate::solver::{simulate, DynamicOptions};
    let system = System::new(&flexible_pendulum()).unwrap();
    let layout = system.band_layout.as_ref().expect("a chain of nodes is a band");
    assert_eq!(layout.sizes().1, 0, "no border");
    let run = |linear_solver: LinearSolver| {
        let mut opts = DynamicOptions::new(0.05, 1e-4);
        opts.linear_solver = linear_solver;
        opts.newton.modified = false;
        let (res, status) = simulate(&system, &opts, &mut |_, _| true);
        status.unwrap();
        res.coordinates[res.coordinates.len() - system.ndof..].to_vec()
    };
    let sparse = run(LinearSolver::Sparse);
    let swing = sparse
        .iter()
        .zip(&system.q0)
        .fold(0.0f64, |m, (q, q0)| m.max((q - q0).abs()));
    assert!(swing > 1e-3, "the pendulum moved {swing} m");
    for choice in [LinearSolver::Banded, LinearSolver::Dense] {
        let q = run(choice);
        let difference = q.iter().zip(&sparse).fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(difference < 1e-9 * swing, "{choice:?}: {difference:e} m");
    }
}

#[test]
fn a_newton_system_with_a_body_coupled_with_every_element_is_solved_as_by_the_sparse_lu() {
    use crate::linalg::{BorderedLu, LinearSolver, Lu};
    // the pendulum's tip body also a roller under the beam, which its contact may touch anywhere:
    // the body goes to the border, its weld's multipliers stay in the band, and the Schur
    // complement fails its probe (see BorderedLu), so that the sparse LU takes over
    let mut spec = flexible_pendulum();
    spec.contacts.push(ContactSpec {
        name: "roller".into(),
        beam: "beam".into(),
        obstacle: ObstacleSpec::Circle {
            at: MarkerSpec::Body {
                body: "tip".into(),
                local: [0.0, -0.1].into(),
                angle: 0.0.into(),
            },
            radius: 0.05,
            length: None,
        },
        stiffness: 1e7,
        damping: 0.0,
        friction: None,
        offset: Some(0.0),
    });
    let system = System::new(&spec).unwrap();
    let layout = system.band_layout.as_ref().expect("a band and a border");
    assert_eq!(layout.sizes().1, 3, "the body in the border");
    let h = 1e-4;
    let c = MatrixCoefficients {
        mass: 1.0,
        damping: 0.5 / (0.25 * h),
        stiffness: 1.0 / (0.25 * h * h),
    };
    let lambda = vec![0.0; system.ncon];
    let mut values = vec![0.0; system.pattern.nnz()];
    system.iteration_matrix(
        &system.q0,
        &system.v0,
        &lambda,
        0.0,
        1.0,
        c,
        &mut values,
        &mut Vec::new(),
    );
    let x: Vec<f64> = (0..system.dim()).map(|i| (0.37 * i as f64).sin()).collect();
    let mut b = vec![0.0; system.dim()];
    system.pattern.mul_add(&values, &x, &mut b);
    let solve = |choice: LinearSolver| {
        let mut lu = Lu::new(&system.pattern, Some(layout), choice, false);
        lu.factorize(&values).unwrap();
        let mut solution = b.clone();
        lu.solve_in_place(&mut solution).unwrap();
        solution
    };
    assert!(BorderedLu::new(&system.pattern, layout.clone())
        .factorize(&values)
        .is_err());
    let (banded, sparse) = (solve(LinearSolver::Banded), solve(LinearSolver::Sparse));
    let difference = banded
        .iter()
        .zip(&sparse)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    let scale = sparse.iter().fold(0.0f64, |m, a| m.max(a.abs()));
    assert!(difference < 1e-8 * scale, "{difference:e} of {scale:e}");
}

mod beam_contact;
mod curved_beams;
mod spatial;
mod spatial_bodies;
mod spatial_stress;
mod static_contact;
