use super::*;
use crate::element::test_support::{arc, graded_properties, graded_velocities, props, Splitmix, GRADED_POINTS};
use crate::math::{gauss_legendre_unit, rotate};

const EPS: f64 = f64::EPSILON;

/// Straight element from (0, 0) along +x.
fn straight(l: f64) -> Vec8 {
    Vec8::from_column_slice(&[0.0, 0.0, 1.0, 0.0, l, 0.0, 1.0, 0.0])
}

fn rigid_motion(e: &Vec8, theta: f64, shift: Vec2) -> Vec8 {
    let mut out = Vec8::zeros();
    for node in 0..2 {
        let r = rotate(theta, Vec2::new(e[4 * node], e[4 * node + 1])) + shift;
        let s = rotate(theta, Vec2::new(e[4 * node + 2], e[4 * node + 3]));
        out.fixed_rows_mut::<2>(4 * node).copy_from(&r);
        out.fixed_rows_mut::<2>(4 * node + 2).copy_from(&s);
    }
    out
}

fn element(l: f64, reference: &Vec8, strain: AxialStrain, curv: CurvatureMeasure) -> AncfBeam2d {
    AncfBeam2d::new(l, props(), strain, curv, BeamIntegration::default(), reference)
}

#[test]
fn mass_matrix_gives_total_mass_and_rigid_translation_energy() {
    let l = 0.05;
    let el = element(l, &straight(l), AxialStrain::Engineering, CurvatureMeasure::Material);
    let m = el.mass_matrix();
    let mass = props().mass_per_length * l;
    // rigid translation with velocity v: node velocities v, slope velocities 0
    let v = Vec2::new(0.3, -1.7);
    let e_dot = Vec8::from_column_slice(&[v.x, v.y, 0.0, 0.0, v.x, v.y, 0.0, 0.0]);
    let kinetic = 0.5 * e_dot.dot(&(m * e_dot));
    assert!((kinetic - 0.5 * mass * v.norm_squared()).abs() <= 8.0 * EPS * kinetic);
    assert!((m - m.transpose()).norm() == 0.0);
}

#[test]
fn mass_matrix_gives_exact_rigid_rotation_energy() {
    // element on [a, a + l] along x rotating about the origin: T = ½ ρA ω² ∫ x² dx
    let (a, l, omega) = (0.1, 0.05, 2.5);
    let el = element(l, &straight(l), AxialStrain::Engineering, CurvatureMeasure::Material);
    let e_dot = Vec8::from_column_slice(&[0.0, omega * a, 0.0, omega, 0.0, omega * (a + l), 0.0, omega]);
    let kinetic = 0.5 * e_dot.dot(&(el.mass_matrix() * e_dot));
    let exact = 0.5 * props().mass_per_length * omega * omega * ((a + l).powi(3) - a.powi(3)) / 3.0;
    assert!((kinetic - exact).abs() <= 16.0 * EPS * exact, "{kinetic} vs {exact}");
}

#[test]
fn mass_matrix_reconstructs_integrated_kinetic_energy() {
    let l = 0.07;
    let el = element(l, &straight(l), AxialStrain::Engineering, CurvatureMeasure::Material);
    let mut rng = Splitmix(7);
    let e_dot = Vec8::from_fn(|_, _| rng.next());
    // ∫ ρA |S ė|² dx with 5-point Gauss (exact for the degree-6 integrand)
    let (p, w) = gauss_legendre_unit(5);
    let integral: f64 = p
        .iter()
        .zip(w)
        .map(|(&xi, &w)| w * l * HermiteShape::at(xi, l).position(&e_dot).norm_squared())
        .sum::<f64>()
        * props().mass_per_length;
    let from_matrix = e_dot.dot(&(el.mass_matrix() * e_dot));
    assert!((integral - from_matrix).abs() <= 64.0 * EPS * from_matrix);
}

/// Scale of the generalized elastic force for unit strains: EA + EI/l².
fn force_scale(el: &AncfBeam2d) -> f64 {
    el.properties.axial_stiffness + el.properties.bending_stiffness / (el.length * el.length)
}

#[test]
fn rigid_motion_gives_no_elastic_force_straight_and_precurved() {
    let l = 0.05;
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curv in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            for reference in [straight(l), arc(l, 0.08)] {
                let el = element(l, &reference, strain, curv);
                let mut out = ElementForces::default();
                for (theta, shift) in [
                    (0.0, Vec2::zeros()),
                    (0.7, Vec2::new(0.3, -0.2)),
                    (-2.9, Vec2::new(-1.0, 4.0)),
                ] {
                    let e = rigid_motion(&reference, theta, shift);
                    el.evaluate(&e, &Vec8::zeros(), false, &mut out);
                    // each Gauss term is EA·(ε − ε₀)·∂ε/∂e with |ε − ε₀| a rounding error of
                    // O(10 ε_mach) (norms, cross products of O(1) slopes); 5 + 3 points summed
                    let tol = 100.0 * EPS * force_scale(&el);
                    assert!(
                        out.force.amax() <= tol,
                        "{strain:?} {curv:?} θ={theta}: {} > {tol}",
                        out.force.amax()
                    );
                    assert!(el.strain_energy(&e) <= tol * l * 1e-6);
                }
            }
        }
    }
}

fn random_deformed(rng: &mut Splitmix, l: f64) -> Vec8 {
    let base = arc(l, 0.1);
    let mut e = rigid_motion(&base, rng.next() * 3.0, Vec2::new(rng.next(), rng.next()));
    for i in 0..8 {
        let scale = if i % 4 < 2 { 0.05 * l } else { 0.05 };
        e[i] += scale * rng.next();
    }
    e
}

#[test]
fn tangent_stiffness_matches_central_differences() {
    let l = 0.05;
    let mut rng = Splitmix(42);
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curv in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            let mut p = props();
            p.damping_beta = 1e-3;
            let el = AncfBeam2d::new(l, p, strain, curv, BeamIntegration::default(), &straight(l));
            for _ in 0..5 {
                let e = random_deformed(&mut rng, l);
                let e_dot = Vec8::from_fn(|_, _| rng.next());
                let mut out = ElementForces::default();
                el.evaluate(&e, &Vec8::zeros(), true, &mut out);
                let k = out.stiffness;
                let mut k_fd = Mat8::zeros();
                let h = 1e-6;
                let (mut fp, mut fm) = (ElementForces::default(), ElementForces::default());
                for j in 0..8 {
                    let step = if j % 4 < 2 { h * l } else { h };
                    let mut ep = e;
                    ep[j] += step;
                    let mut em = e;
                    em[j] -= step;
                    el.evaluate(&ep, &Vec8::zeros(), false, &mut fp);
                    el.evaluate(&em, &Vec8::zeros(), false, &mut fm);
                    k_fd.set_column(j, &((fp.force - fm.force) / (2.0 * step)));
                }
                let err = (k - k_fd).amax() / k.amax();
                assert!(err <= 1e-6, "{strain:?} {curv:?}: relative error {err}");
                assert!((k - k.transpose()).amax() <= 1e-9 * k.amax());

                // damping matrix ∂Q/∂ė: Q is linear in ė, so a difference quotient is exact
                el.evaluate(&e, &e_dot, true, &mut out);
                let mut q1 = ElementForces::default();
                el.evaluate(&e, &Vec8::zeros(), false, &mut q1);
                let predicted = q1.force + out.damping * e_dot;
                assert!((out.force - predicted).amax() <= 1e-9 * out.force.amax());
            }
        }
    }
}

#[test]
fn elastic_force_is_gradient_of_strain_energy() {
    let l = 0.05;
    let mut rng = Splitmix(3);
    let el = element(l, &arc(l, 0.2), AxialStrain::Engineering, CurvatureMeasure::Material);
    let e = random_deformed(&mut rng, l);
    let mut out = ElementForces::default();
    el.evaluate(&e, &Vec8::zeros(), false, &mut out);
    for j in 0..8 {
        let h = 1e-7;
        let mut ep = e;
        ep[j] += h;
        let mut em = e;
        em[j] -= h;
        let fd = (el.strain_energy(&ep) - el.strain_energy(&em)) / (2.0 * h);
        assert!(
            (fd - out.force[j]).abs() <= 1e-6 * out.force.amax(),
            "dof {j}: {fd} vs {}",
            out.force[j]
        );
    }
}

#[test]
fn hermite_arc_curvature_converges_at_second_order() {
    // interpolating a circle of radius R by one element of length l: the curvature error is
    // O((l/R)²), so halving l must divide the largest error along the element by about 4
    let r = 0.1;
    let max_error = |l: f64| {
        let el = element(l, &straight(l), AxialStrain::Engineering, CurvatureMeasure::Geometric);
        (0..=10)
            .map(|i| (el.centre_line_strain(&arc(l, r), i as f64 / 10.0).curvature * r - 1.0).abs())
            .fold(0.0, f64::max)
    };
    let ratio = max_error(0.04) / max_error(0.02);
    assert!((ratio - 4.0).abs() < 0.3, "error ratio {ratio}");
}

/// A stretched, bent and moved element: stretch 0.9–1.1, curvature up to 1/l, any rotation,
/// slightly off the arc so that no symmetry hides a wrong term.
fn random_bent(rng: &mut Splitmix, l: f64) -> Vec8 {
    let (stretch, kappa) = (1.0 + 0.1 * rng.next(), rng.next() / l);
    let phi = kappa * stretch * l;
    let end = if kappa.abs() < 1e-9 {
        Vec2::new(stretch * l, 0.0)
    } else {
        Vec2::new(phi.sin(), 1.0 - phi.cos()) / kappa
    };
    let slope = Vec2::new(phi.cos(), phi.sin()) * stretch;
    let e = Vec8::from_column_slice(&[0.0, 0.0, stretch, 0.0, end.x, end.y, slope.x, slope.y]);
    let mut e = rigid_motion(&e, std::f64::consts::PI * rng.next(), Vec2::new(rng.next(), rng.next()));
    for i in 0..8 {
        e[i] += if i % 4 < 2 { 0.01 * l } else { 0.01 } * rng.next();
    }
    e
}

/// `count` elements of graded lengths about those of the 0.4 m wire of 512 elements, pre-strained,
/// straight and curved in turn, with start and reference shapes that differ (so ε₀ and κ₀ vary
/// by Gauss point), and bent coordinates and velocities for each, one element after the other.
fn graded_elements(
    rng: &mut Splitmix,
    strain: AxialStrain,
    curv: CurvatureMeasure,
    beta: f64,
    count: usize,
) -> (Vec<AncfBeam2d>, Vec<f64>, Vec<f64>) {
    let elements: Vec<AncfBeam2d> = (0..count)
        .map(|k| {
            let l = 0.4 / 512.0 * (1.0 + 0.5 * rng.next());
            let p = graded_properties(rng, beta);
            let reference = if k % 2 == 0 { straight(l) } else { arc(l, 3.0 * l) };
            AncfBeam2d::new(l, p, strain, curv, GRADED_POINTS, &reference)
                .starting_from(&random_bent(rng, l))
                .formed(0.5)
        })
        .collect();
    let q: Vec<f64> = elements
        .iter()
        .flat_map(|el| random_bent(rng, el.length).data.0[0])
        .collect();
    let v = graded_velocities(rng, elements.iter().map(|el| el.length), 2);
    (elements, q, v)
}

#[test]
fn batched_forces_match_the_element_kernel() {
    // Every force component is a sum of a few Gauss-point terms, each a chain of ten or so
    // roundings; fused multiply–adds round each step once instead of twice, so the two kernels
    // differ by a few units in the last place of the largest term, ε − ε₀ taken from |r′| ≈ 1
    // included: about 1e-15 of the force's largest component here, held to 1e-13.
    const TOL: f64 = 1e-13;
    let mut rng = Splitmix(11);
    let mut worst: f64 = 0.0;
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curv in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            for beta in [0.0, 0.05] {
                for count in [1, 3, 4, 7, 13] {
                    let (elements, q, v) = graded_elements(&mut rng, strain, curv, beta, count);
                    let dofs: Vec<[usize; 8]> = (0..count).map(|k| core::array::from_fn(|i| 8 * k + i)).collect();
                    let lanes = lanes::ElementLanes::new(&elements).expect("uniform elements");
                    let mut batched = vec![vec![0.0; 8 * count]; 2];
                    lanes.add_forces(&dofs, &q, &v, &mut batched[0]);
                    lanes.add_forces_with(lanes::Portable, &dofs, &q, &v, &mut batched[1]);
                    let mut out = ElementForces::default();
                    for (k, el) in elements.iter().enumerate() {
                        let (e, e_dot) = (
                            Vec8::from_column_slice(&q[8 * k..8 * k + 8]),
                            Vec8::from_column_slice(&v[8 * k..8 * k + 8]),
                        );
                        el.evaluate(&e, &e_dot, false, &mut out);
                        let scale = out.force.amax();
                        for b in &batched {
                            let err = (Vec8::from_column_slice(&b[8 * k..8 * k + 8]) - out.force).amax() / scale;
                            worst = worst.max(err);
                            assert!(
                                err <= TOL,
                                "{strain:?} {curv:?} β={beta} {count} elements, element {k}: {err:e}"
                            );
                        }
                    }
                }
            }
        }
    }
    println!("largest relative difference {worst:e}");
}

#[test]
fn batched_tangents_match_the_element_kernel() {
    // Every entry of K or C is a sum of eight Gauss-point terms, each a product of two shape
    // values and an entry of w EA (g gᵀ + (ε − ε₀) H) or w EI (g gᵀ + (κ − κ₀) H), a chain of
    // some fifteen roundings; the batched kernel fuses and orders them differently, so the two
    // differ by tens of units in the last place of the largest term. The terms are bounded by the
    // matrix's largest entry (a diagonal one, where the material part's terms add up), so the
    // difference is about 1e-15 of that entry here; held to 1e-12.
    const TOL: f64 = 1e-12;
    let mut rng = Splitmix(17);
    let mut worst: f64 = 0.0;
    for strain in [AxialStrain::Engineering, AxialStrain::Green] {
        for curv in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
            for beta in [0.0, 0.05] {
                for count in [1, 3, 4, 7, 13] {
                    let (elements, q, _) = graded_elements(&mut rng, strain, curv, beta, count);
                    let dofs: Vec<[usize; 8]> = (0..count).map(|k| core::array::from_fn(|i| 8 * k + i)).collect();
                    // each element's matrix in a block of its own, row-major
                    let maps: Vec<[usize; 64]> = (0..count).map(|k| core::array::from_fn(|i| 64 * k + i)).collect();
                    let lanes = lanes::ElementLanes::new(&elements).expect("uniform elements");
                    // K alone (c_K = 1, c_D = 0) and C alone, by the SIMD and the portable operations
                    let batched = |c_stiffness: f64, c_damping: f64| {
                        let mut values = vec![vec![0.0; 64 * count]; 2];
                        lanes.add_tangents(&dofs, &maps, &q, c_stiffness, c_damping, &mut values[0]);
                        let portable = lanes::Portable;
                        lanes.add_tangents_with(portable, &dofs, &maps, &q, c_stiffness, c_damping, &mut values[1]);
                        values
                    };
                    let (stiffness, damping) = (batched(1.0, 0.0), batched(0.0, 1.0));
                    let mut out = ElementForces::default();
                    for (k, el) in elements.iter().enumerate() {
                        let e = Vec8::from_column_slice(&q[8 * k..8 * k + 8]);
                        el.evaluate(&e, &Vec8::zeros(), true, &mut out);
                        let block = |values: &[f64]| Mat8::from_row_slice(&values[64 * k..64 * k + 64]);
                        for (name, reference, values) in
                            [("K", &out.stiffness, &stiffness), ("C", &out.damping, &damping)]
                        {
                            let scale = reference.amax();
                            for v in values {
                                let err = if beta == 0.0 && name == "C" {
                                    block(v).amax()
                                } else {
                                    (block(v) - reference).amax() / scale
                                };
                                worst = worst.max(err);
                                assert!(
                                    err <= TOL,
                                    "{name}: {strain:?} {curv:?} β={beta} {count} elements, element {k}: {err:e}"
                                );
                            }
                        }
                    }
                }
            }
        }
    }
    println!("largest relative difference {worst:e}");
}
