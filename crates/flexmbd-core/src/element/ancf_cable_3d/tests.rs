use super::*;
use crate::element::ancf_beam_2d::{AncfBeam2d, ElementForces};
use crate::element::lanes::Portable;
use crate::element::test_support::{arc, graded_properties, graded_velocities, props, Splitmix, GRADED_POINTS};
use crate::math::{gauss_legendre_unit, Mat8, Vec8};
use nalgebra::{Rotation3, Unit};

const EPS: f64 = f64::EPSILON;

/// Random vectors and rotations for the spatial states.
impl Splitmix {
    fn vec3(&mut self) -> Vec3 {
        Vec3::new(self.next(), self.next(), self.next())
    }
    fn rotation(&mut self) -> Matrix3<f64> {
        let axis = Unit::new_normalize(self.vec3() + Vec3::new(0.1, 0.0, 0.0));
        Rotation3::from_axis_angle(&axis, 3.0 * self.next()).into_inner()
    }
}

const MEASURES: [(AxialStrain, CurvatureMeasure); 4] = [
    (AxialStrain::Engineering, CurvatureMeasure::Material),
    (AxialStrain::Engineering, CurvatureMeasure::Geometric),
    (AxialStrain::Green, CurvatureMeasure::Material),
    (AxialStrain::Green, CurvatureMeasure::Geometric),
];

fn nodal(r_a: Vec3, s_a: Vec3, r_b: Vec3, s_b: Vec3) -> Vec12 {
    let mut e = Vec12::zeros();
    for (i, v) in [r_a, s_a, r_b, s_b].iter().enumerate() {
        e.fixed_rows_mut::<3>(3 * i).copy_from(v);
    }
    e
}

/// Straight element from the origin along the unit vector `d`.
fn straight(l: f64, d: Vec3) -> Vec12 {
    nodal(Vec3::zeros(), d, d * l, d)
}

/// Hermite data of an arc of the helix (a cos θ, a sin θ, cθ) of arc length l from θ = 0:
/// curvature a/(a² + c²), torsion c/(a² + c²).
fn helix(l: f64, a: f64, c: f64) -> Vec12 {
    let m = (a * a + c * c).sqrt();
    let at = |theta: f64| {
        (
            Vec3::new(a * theta.cos(), a * theta.sin(), c * theta),
            Vec3::new(-a * theta.sin(), a * theta.cos(), c) / m,
        )
    };
    let ((r_a, s_a), (r_b, s_b)) = (at(0.0), at(l / m));
    nodal(r_a, s_a, r_b, s_b)
}

/// e rotated by `rot` and shifted by `shift`, nodal vector by nodal vector.
fn rigid_motion(e: &Vec12, rot: &Matrix3<f64>, shift: Vec3) -> Vec12 {
    let mut out = Vec12::zeros();
    for i in 0..4 {
        let v = rot * e.fixed_rows::<3>(3 * i);
        out.fixed_rows_mut::<3>(3 * i)
            .copy_from(&(if i % 2 == 0 { v + shift } else { v }));
    }
    out
}

fn element(l: f64, reference: &Vec12, strain: AxialStrain, curv: CurvatureMeasure) -> AncfCable3d {
    AncfCable3d::new(l, props(), strain, curv, BeamIntegration::default(), reference)
}

/// A stretched, bent and twisted element about a helical arc, rotated and moved at random.
fn random_deformed(rng: &mut Splitmix, l: f64) -> Vec12 {
    let base = helix(l, 0.08, 0.03);
    let mut e = rigid_motion(&base, &rng.rotation(), rng.vec3());
    for i in 0..12 {
        e[i] += if (i / 3) % 2 == 0 { 0.05 * l } else { 0.05 } * rng.next();
    }
    e
}

/// Scale of the generalized elastic force for unit strains: EA + EI/l².
fn force_scale(el: &AncfCable3d) -> f64 {
    el.properties.axial_stiffness + el.properties.bending_stiffness / (el.length * el.length)
}

fn forces(el: &AncfCable3d, e: &Vec12, e_dot: &Vec12, tangent: bool) -> CableForces {
    let mut out = CableForces::default();
    el.evaluate(e, e_dot, tangent, &mut out);
    out
}

#[test]
fn curvature_derivatives_match_central_differences() {
    // J_b and ∇²(w·b) of the helper functions on their own, for a random (r′, r″) and w; steps
    // of 1e-6 on O(1) arguments: truncation O(h²) ≈ 1e-12, round-off O(ε/h) ≈ 1e-10
    let mut rng = Splitmix(5);
    let mut worst: f64 = 0.0;
    for n in [2, 3] {
        for _ in 0..10 {
            let z = Vec6::from_fn(|i, _| rng.next() + if i == 0 { 1.5 } else { 0.0 });
            let w = rng.vec3();
            let split = |z: &Vec6| (z.fixed_rows::<3>(0).into_owned(), z.fixed_rows::<3>(3).into_owned());
            let (rx, rxx) = split(&z);
            let (_, jac) = curvature_vector(n, rx, rxx);
            let hess = curvature_hessian(n, rx, rxx, w);
            let h = 1e-6;
            for j in 0..6 {
                let (mut zp, mut zm) = (z, z);
                zp[j] += h;
                zm[j] -= h;
                let ((bp, jp), (bm, jm)) = (
                    curvature_vector(n, split(&zp).0, split(&zp).1),
                    curvature_vector(n, split(&zm).0, split(&zm).1),
                );
                let col_j = (bp - bm) / (2.0 * h);
                let col_h = (jp.transpose() * w - jm.transpose() * w) / (2.0 * h);
                let err_j = (col_j - jac.column(j)).amax() / jac.amax();
                let err_h = (col_h - hess.column(j)).amax() / hess.amax();
                worst = worst.max(err_j).max(err_h);
                assert!(err_j <= 1e-8 && err_h <= 1e-8, "n={n} column {j}: {err_j:e} {err_h:e}");
            }
            assert!((hess - hess.transpose()).amax() <= 1e-14 * hess.amax());
        }
    }
    println!("largest relative error {worst:e}");
}

#[test]
fn tangent_and_damping_matrices_match_central_differences() {
    // steps of 1e-6 of the coordinates' scales: truncation O(h²) of third derivatives and
    // round-off O(ε/h) of forces ~ EA; measured 1.4e-9 of K's largest entry, and 1.4e-8 of C's
    // (Q is linear in ė, so C's quotient is all round-off of the elastic force, ~ 1/β larger
    // than the damping part differenced); held to 1e-6
    let l = 0.05;
    let mut rng = Splitmix(42);
    let mut worst = [0.0f64; 2];
    for (strain, curv) in MEASURES {
        for reference in [straight(l, Vec3::x()), helix(l, 0.08, 0.03)] {
            let mut p = props();
            p.damping_beta = 1e-3;
            let el = AncfCable3d::new(l, p, strain, curv, BeamIntegration::default(), &reference);
            for _ in 0..5 {
                let e = random_deformed(&mut rng, l);
                let e_dot = Vec12::from_fn(|_, _| rng.next());
                let out = forces(&el, &e, &e_dot, true);
                let (k, c) = (out.stiffness, out.damping);
                let (mut k_fd, mut c_fd) = (Mat12::zeros(), Mat12::zeros());
                for j in 0..12 {
                    let step = 1e-6 * if (j / 3) % 2 == 0 { l } else { 1.0 };
                    let mut d = Vec12::zeros();
                    d[j] = step;
                    let fd = |a: &Vec12, b: &Vec12, a_dot: &Vec12, b_dot: &Vec12| {
                        (forces(&el, a, a_dot, false).force - forces(&el, b, b_dot, false).force) / (2.0 * step)
                    };
                    // ∂Q/∂e without velocity (the damping's dependence on e is not linearized)
                    k_fd.set_column(j, &fd(&(e + d), &(e - d), &Vec12::zeros(), &Vec12::zeros()));
                    c_fd.set_column(j, &fd(&e, &e, &(e_dot + d), &(e_dot - d)));
                }
                let err_k = (k - k_fd).amax() / k.amax();
                let err_c = (c - c_fd).amax() / c.amax();
                worst[0] = worst[0].max(err_k);
                worst[1] = worst[1].max(err_c);
                assert!(err_k <= 1e-6, "{strain:?} {curv:?} K: relative error {err_k:e}");
                assert!(err_c <= 1e-6, "{strain:?} {curv:?} C: relative error {err_c:e}");
                assert!((k - k.transpose()).amax() <= 1e-12 * k.amax());
            }
        }
    }
    println!("largest relative error K {:e}, C {:e}", worst[0], worst[1]);
}

#[test]
fn elastic_force_is_gradient_of_strain_energy() {
    // U ~ EA ε² l ≈ 20 J; steps 1e-7 of the coordinates' scales: round-off ε U/h ≈ 1e-7 N
    // against forces ~ 1e4 N, truncation smaller; held to 1e-6 of the largest component
    let l = 0.05;
    let mut rng = Splitmix(3);
    let mut worst: f64 = 0.0;
    for (strain, curv) in MEASURES {
        for reference in [straight(l, Vec3::x()), helix(l, 0.1, -0.04)] {
            let el = element(l, &reference, strain, curv);
            let e = random_deformed(&mut rng, l);
            let q = forces(&el, &e, &Vec12::zeros(), false).force;
            for j in 0..12 {
                let h = 1e-7 * if (j / 3) % 2 == 0 { l } else { 1.0 };
                let mut d = Vec12::zeros();
                d[j] = h;
                let fd = (el.strain_energy(&(e + d)) - el.strain_energy(&(e - d))) / (2.0 * h);
                let err = (fd - q[j]).abs() / q.amax();
                worst = worst.max(err);
                assert!(err <= 1e-6, "{strain:?} {curv:?} dof {j}: {fd} vs {}", q[j]);
            }
        }
    }
    println!("largest relative error {worst:e}");
}

#[test]
fn rigid_motion_gives_no_force_and_rotation_is_objective() {
    let l = 0.05;
    let mut rng = Splitmix(9);
    let mut worst = [0.0f64; 3];
    for (strain, curv) in MEASURES {
        for reference in [straight(l, Vec3::new(0.3, -0.5, 0.8).normalize()), helix(l, 0.08, 0.03)] {
            let el = element(l, &reference, strain, curv);
            for _ in 0..3 {
                let (rot, shift) = (rng.rotation(), rng.vec3());
                // rigid motion of the reference: each Gauss term is EA (ε − ε₀) ∂ε/∂e with
                // |ε − ε₀| a rounding error of O(10 ε) (norms, cross products of O(1) slopes)
                let q = forces(&el, &rigid_motion(&reference, &rot, shift), &Vec12::zeros(), false).force;
                let tol = 100.0 * EPS * force_scale(&el);
                worst[0] = worst[0].max(q.amax() / force_scale(&el));
                assert!(q.amax() <= tol, "{strain:?} {curv:?}: {} > {tol}", q.amax());
                // a deformed state and its rotation: R·Q to round-off of the Gauss terms (O(EA ε)
                // with ε ~ 0.05; positions up to 1 m on an element of 0.05 m lose a digit in r′
                // and two in r″), held to 100 ε (EA + EI/l²) like the zero force, and U to that
                // times l (ΔU ≈ Q·δe with δe that rounding); relative to U itself the difference
                // reaches 1e-12 where ε − ε₀ is small
                let e = random_deformed(&mut rng, l);
                let moved = rigid_motion(&e, &rot, shift);
                let (u, u_moved) = (el.strain_energy(&e), el.strain_energy(&moved));
                let du = (u - u_moved).abs() / (force_scale(&el) * l);
                worst[1] = worst[1].max(du);
                assert!(du <= 100.0 * EPS, "{u} vs {u_moved}");
                let (q, q_moved) = (
                    forces(&el, &e, &Vec12::zeros(), false).force,
                    forces(&el, &moved, &Vec12::zeros(), false).force,
                );
                let err = (rigid_motion(&q, &rot, Vec3::zeros()) - q_moved).amax() / force_scale(&el);
                worst[2] = worst[2].max(err);
                assert!(err <= 100.0 * EPS, "{strain:?} {curv:?}: {err:e}");
            }
        }
    }
    println!(
        "largest |Q|, |RQ − Q(Re)|, |ΔU|/l over EA + EI/l²: {:e} {:e} {:e}",
        worst[0], worst[2], worst[1]
    );
}

/// Planar coordinates [x, y, x′, y′, …] in the plane spanned by the first two columns of `rot`.
fn embed(e: &Vec8, rot: &Matrix3<f64>) -> Vec12 {
    let mut out = Vec12::zeros();
    for i in 0..4 {
        let v = rot * Vec3::new(e[2 * i], e[2 * i + 1], 0.0);
        out.fixed_rows_mut::<3>(3 * i).copy_from(&v);
    }
    out
}

#[test]
fn planar_states_match_the_planar_beam() {
    // the same terms computed in another order (3-vector cross products and norms against the
    // planar scalar ones): differences of a few ε of the largest Gauss term, held to 1e-12
    let l = 0.05;
    let mut rng = Splitmix(21);
    let mut worst: f64 = 0.0;
    let (p, _) = gauss_legendre_unit(BeamIntegration::default().bending_points);
    for (strain, curv) in MEASURES {
        let straight_2d = Vec8::from_column_slice(&[0.0, 0.0, 1.0, 0.0, l, 0.0, 1.0, 0.0]);
        for reference in [straight_2d, arc(l, 0.1)] {
            let mut props = props();
            props.damping_beta = 2e-3;
            let planar = AncfBeam2d::new(l, props, strain, curv, BeamIntegration::default(), &reference);
            let spatial = AncfCable3d::new(
                l,
                props,
                strain,
                curv,
                BeamIntegration::default(),
                &embed(&reference, &Matrix3::identity()),
            );
            for _ in 0..4 {
                // a bent state about a left-turning arc, so that κ has the sign of κ₀
                let theta = 3.0 * rng.next();
                let (s, c) = theta.sin_cos();
                let base = arc(l, 0.06);
                let mut e = Vec8::zeros();
                for i in 0..4 {
                    let (x, y) = (base[2 * i], base[2 * i + 1]);
                    e[2 * i] = c * x - s * y;
                    e[2 * i + 1] = s * x + c * y;
                }
                for i in 0..8 {
                    e[i] += if (i / 2) % 2 == 0 { 0.01 * l } else { 0.01 } * rng.next();
                }
                assert!(p.iter().all(|&xi| planar.centre_line_strain(&e, xi).curvature > 0.0));
                let e_dot = Vec8::from_fn(|_, _| rng.next());
                let mut q2 = ElementForces::default();
                planar.evaluate(&e, &e_dot, true, &mut q2);
                let in_plane = |m: &Mat12| Mat8::from_fn(|i, j| m[(3 * (i / 2) + i % 2, 3 * (j / 2) + j % 2)]);
                let q3 = forces(
                    &spatial,
                    &embed(&e, &Matrix3::identity()),
                    &embed(&e_dot, &Matrix3::identity()),
                    true,
                );
                let q_in = Vec8::from_fn(|i, _| q3.force[3 * (i / 2) + i % 2]);
                let z_rows = (0..4).map(|i| q3.force[3 * i + 2].abs()).fold(0.0, f64::max);
                let err = [
                    (q_in - q2.force).amax() / q2.force.amax(),
                    z_rows / q2.force.amax(),
                    (in_plane(&q3.stiffness) - q2.stiffness).amax() / q2.stiffness.amax(),
                    (in_plane(&q3.damping) - q2.damping).amax() / q2.damping.amax(),
                ];
                // in-plane rows against z columns of K vanish (no coupling at a planar state)
                let coupling = (0..12)
                    .flat_map(|i| (0..4).map(move |j| (i, 3 * j + 2)))
                    .filter(|&(i, _)| i % 3 != 2)
                    .map(|(i, j)| q3.stiffness[(i, j)].abs())
                    .fold(0.0, f64::max)
                    / q2.stiffness.amax();
                // the same state in an arbitrary plane: the force rotates with it
                let rot = rng.rotation();
                let rotated = forces(&spatial, &embed(&e, &rot), &embed(&e_dot, &rot), false).force;
                let err_rot = (rotated - embed(&q2.force, &rot)).amax() / q2.force.amax();
                for v in err.iter().chain([coupling, err_rot].iter()) {
                    worst = worst.max(*v);
                    assert!(*v <= 1e-12, "{strain:?} {curv:?}: {err:?} {coupling:e} {err_rot:e}");
                }
            }
        }
    }
    println!("largest relative difference {worst:e}");
}

#[test]
fn out_of_plane_arc_has_curvature_one_over_radius() {
    // nodal data on a circle of radius R in the x–z plane over φ = 0.1 rad: the Hermite cubic's
    // curvature differs from 1/R by O(φ²), φ²/24 = 4.17e-4 at the midpoint (measured 4.166e-4,
    // 3.33e-4 at the outer Gauss points, either curvature measure, Green strain); held to
    // 1.05 φ²/24. The bending energy (EA = 0) differs from ½ EI l/R² by 1.4e-7 (material) and
    // 4.2e-7 (geometric) relative, the pointwise errors largely cancelling in the Gauss sum of k²;
    // held to 1e-6
    let (r, phi): (f64, f64) = (0.5, 0.1);
    let l = r * phi;
    let e = nodal(
        Vec3::zeros(),
        Vec3::x(),
        Vec3::new(r * phi.sin(), 0.0, r * (1.0 - phi.cos())),
        Vec3::new(phi.cos(), 0.0, phi.sin()),
    );
    let (mut worst_k, mut worst_u): (f64, f64) = (0.0, 0.0);
    for curv in [CurvatureMeasure::Material, CurvatureMeasure::Geometric] {
        let p = BeamProperties {
            axial_stiffness: 0.0,
            ..props()
        };
        let el = AncfCable3d::new(
            l,
            p,
            AxialStrain::Green,
            curv,
            BeamIntegration::default(),
            &straight(l, Vec3::x()),
        );
        let (points, _) = gauss_legendre_unit(BeamIntegration::default().bending_points);
        for &xi in points {
            let b = el.centre_line_strain(&e, xi).1;
            // r′ × r″ with r′ along x and r″ towards z: along −y
            assert!(b.x == 0.0 && b.z == 0.0 && b.y < 0.0);
            let err = (b.norm() * r - 1.0).abs();
            worst_k = worst_k.max(err);
            assert!(err <= 1.05 * phi * phi / 24.0, "{curv:?} ξ={xi}: kR − 1 = {err:e}");
        }
        let exact = 0.5 * p.bending_stiffness * l / (r * r);
        let err = (el.strain_energy(&e) / exact - 1.0).abs();
        worst_u = worst_u.max(err);
        assert!(err <= 1e-6, "{curv:?}: U/U_exact − 1 = {err:e}");
    }
    println!("largest |kR − 1| {worst_k:e}, |U/U_exact − 1| {worst_u:e}");
}

#[test]
fn mass_matrix_gives_total_mass_and_exact_rigid_rotation_energy() {
    let l = 0.07;
    let d = Vec3::new(0.2, -0.7, 0.4).normalize();
    let a = Vec3::new(0.1, 0.3, -0.2);
    let mut e = straight(l, d);
    for i in [0, 2] {
        let mut v = e.fixed_rows_mut::<3>(3 * i);
        v += a;
    }
    let el = element(l, &e, AxialStrain::Engineering, CurvatureMeasure::Material);
    let m = el.mass_matrix();
    let mass = props().mass_per_length * l;
    assert!((m - m.transpose()).amax() == 0.0);
    // translational rigid mode along each axis: ėᵀ M ė = ρA l (sums of a few O(1) products)
    for axis in 0..3 {
        let mut e_dot = Vec12::zeros();
        e_dot[axis] = 1.0;
        e_dot[6 + axis] = 1.0;
        let m_axis = e_dot.dot(&(m * e_dot));
        assert!(
            (m_axis - mass).abs() <= 8.0 * EPS * mass,
            "axis {axis}: {m_axis} vs {mass}"
        );
    }
    // rigid rotation ṙ = ω × r about the origin: the velocity is linear in x, which the Hermite
    // functions reproduce, so T = ½ ∫ ρA |ω × (a + x d)|² dx exactly, to round-off
    let omega = Vec3::new(1.3, -0.4, 2.1);
    let mut e_dot = Vec12::zeros();
    for i in 0..4 {
        let v = omega.cross(&e.fixed_rows::<3>(3 * i).into_owned());
        e_dot.fixed_rows_mut::<3>(3 * i).copy_from(&v);
    }
    let kinetic = 0.5 * e_dot.dot(&(m * e_dot));
    let (va, vd) = (omega.cross(&a), omega.cross(&d));
    let exact = 0.5
        * props().mass_per_length
        * (l * va.norm_squared() + l * l * va.dot(&vd) + l.powi(3) / 3.0 * vd.norm_squared());
    assert!((kinetic - exact).abs() <= 64.0 * EPS * exact, "{kinetic} vs {exact}");
}

#[test]
fn uniform_load_is_the_integral_of_the_shape_functions() {
    // ∫ Sᵀ w dx by 3-point Gauss, exact for the cubic shape functions
    let (l, w) = (0.07, Vec3::new(0.5, -2.0, 9.81));
    let (p, wt) = gauss_legendre_unit(3);
    let mut q = Vec12::zeros();
    for (&xi, &wt) in p.iter().zip(wt) {
        let s = HermiteShape::at(xi, l).s;
        for i in 0..4 {
            let mut v = q.fixed_rows_mut::<3>(3 * i);
            v += w * (s[i] * wt * l);
        }
    }
    assert!((AncfCable3d::uniform_load(l, w) - q).amax() <= 8.0 * EPS * q.amax());
}

#[test]
fn straight_state_of_a_curved_reference_is_the_cone_point() {
    // b = 0 exactly on a straight state: the k₀ term's gradient is taken as 0 there, so the
    // force and tangent stay finite and the bending terms add no force
    let l = 0.05;
    let el = element(
        l,
        &helix(l, 0.08, 0.03),
        AxialStrain::Green,
        CurvatureMeasure::Geometric,
    );
    let e = straight(l, Vec3::new(1.0, 2.0, -0.5).normalize());
    let out = forces(&el, &e, &Vec12::zeros(), true);
    assert!(out.force.iter().chain(out.stiffness.iter()).all(|v| v.is_finite()));
    let no_bending = AncfCable3d {
        properties: BeamProperties {
            bending_stiffness: 0.0,
            ..props()
        },
        ..el.clone()
    };
    let axial_only = forces(&no_bending, &e, &Vec12::zeros(), false).force;
    assert!((out.force - axial_only).amax() == 0.0);
    // U = ½ ∫ EI k₀² dx + the axial part
    assert!(el.strain_energy(&e) > no_bending.strain_energy(&e));
}

#[test]
fn section_deformation_in_a_plane_is_the_planar_beams() {
    // the planar beam's (ε − ε₀ + ε_p, κ − κ₀) along the plane's normal, the same terms in another
    // order: a few ε of the curvature
    let l = 0.05;
    let mut rng = Splitmix(5);
    let mut props = props();
    props.prestrain = 2e-4;
    for kind in [StressCurvature::Geometric, StressCurvature::SmallStrain] {
        for reference in [
            Vec8::from_column_slice(&[0.0, 0.0, 1.0, 0.0, l, 0.0, 1.0, 0.0]),
            arc(l, 0.1),
        ] {
            let integration = BeamIntegration::default();
            let (strain, curv) = (AxialStrain::Engineering, CurvatureMeasure::Material);
            let planar = AncfBeam2d::new(l, props, strain, curv, integration, &reference);
            let spatial = AncfCable3d::new(
                l,
                props,
                strain,
                curv,
                integration,
                &embed(&reference, &Matrix3::identity()),
            );
            let mut e = arc(l, 0.06);
            for i in 0..8 {
                e[i] += if (i / 2) % 2 == 0 { 0.01 * l } else { 0.01 } * rng.next();
            }
            let rot = rng.rotation();
            for xi in [0.0, 0.3, 1.0] {
                let d2 = planar.section_deformation(&e, xi, kind);
                assert!(d2.curvature > 0.0, "the bent state turns as its reference");
                let (axial, bending) = spatial.section_deformation(&embed(&e, &rot), xi, kind);
                let expected = rot * Vec3::new(0.0, 0.0, d2.curvature);
                // |r′| of a rotated 3-vector against a 2-vector: a few ulps of a strain near 1e-2
                assert!(
                    (axial - d2.axial).abs() <= 8.0 * EPS,
                    "{kind:?} {xi}: {axial} against {}",
                    d2.axial
                );
                assert!(
                    (bending - expected).amax() <= 64.0 * EPS * d2.curvature.abs().max(1.0),
                    "{kind:?} {xi}: {bending:?} against {expected:?}"
                );
            }
        }
    }
}

#[test]
fn a_cable_started_bent_is_stress_free_there_on_its_forming_path() {
    // a straight cable whose start shape is a helical arc: free of stress in that shape at s = 0,
    // the straight cable itself at s = 1, its energy at a state falling monotonically with s
    let l = 0.05;
    for (strain, curv) in MEASURES {
        let d = Vec3::new(1.0, 2.0, -0.5).normalize();
        let straight = element(l, &straight(l, d), strain, curv);
        let start = helix(l, 0.08, 0.02);
        let started = straight.clone().starting_from(&start);
        assert!(started.is_formed() && !straight.is_formed());
        let scale = force_scale(&straight);
        let zero = Vec12::zeros();
        let at_start = forces(&started.formed(0.0), &start, &zero, false).force;
        assert!(
            at_start.amax() <= 1e-12 * scale,
            "{strain:?} {curv:?}: {:e}",
            at_start.amax()
        );
        let (a, b) = (
            forces(&started.formed(1.0), &start, &zero, false).force,
            forces(&straight, &start, &zero, false).force,
        );
        // at s = 1 the stress-free state is the reference: start + (reference − start) is the
        // reference to an ulp of the measures
        assert!(
            (a - b).amax() <= 1e-12 * scale,
            "{strain:?} {curv:?}: {:e}",
            (a - b).amax()
        );
        let energies: Vec<f64> = [1.0, 0.75, 0.5, 0.25, 0.0]
            .map(|s| started.formed(s).strain_energy(&start))
            .to_vec();
        assert!(energies.windows(2).all(|w| w[1] < w[0]), "{energies:?}");
    }
}

/// Exudyn 1.13.6's `ObjectANCFCable` (length 0.05 m, the steel wire of `props`, straight along x,
/// default Gauss orders 9 and 5: 5 axial and 3 bending points) at three deformed states: its ODE2
/// right-hand side −Q, printed by `benches/exudyn_cable_element.py`.
const EXUDYN_CABLE: [([f64; 12], [f64; 12]); 3] = [
    (
        [
            0.00012509546660466697,
            0.0003972138009695755,
            0.00027568569024519354,
            0.9725207189990592,
            -0.019983371508877457,
            0.03735534453962619,
            0.04950526530456558,
            0.00032122841838276627,
            0.00029706942875204625,
            0.9967934952843721,
            -0.01969675731806865,
            -0.02215743878992267,
        ],
        [
            -1901.0252767447162,
            -2.3089406072126364,
            -10.76085825823067,
            18.366802299265423,
            -0.32701690992775523,
            0.8529328879918969,
            1901.0252767447162,
            2.3089406072126364,
            10.76085825823067,
            -14.218729211705137,
            -0.0274912177642109,
            -0.3200944205785831,
        ],
    ),
    (
        [
            -0.0004902608246917508,
            -0.00010984738823470685,
            9.096517915906599e-06,
            1.0106994704148984,
            0.09910005668687855,
            0.05853238384275061,
            0.05024435845888233,
            0.0009779202953637699,
            -0.0005693826035288021,
            0.9320424067715689,
            0.022507920854606157,
            -0.09121159840772333,
        ],
        [
            3947.382790319085,
            72.9124757187874,
            57.42645719076881,
            -21.217306238635377,
            -2.3274261401143557,
            -1.2496303597367577,
            -3947.382790319085,
            -72.9124757187874,
            -57.42645719076881,
            85.86545584290624,
            1.7034592540930553,
            -2.8044177556619334,
        ],
    ),
    (
        [
            -0.0013929591636792115,
            4.466646081411086e-05,
            -0.0001013819240241327,
            1.1251503319578557,
            0.03876787634730313,
            0.00423529397985416,
            0.04999062030618052,
            -0.0007574552339180076,
            -0.0014646179233724825,
            0.9077206431955932,
            0.057609636264551754,
            -0.08981798280390144,
        ],
        [
            5052.084127718373,
            -184.56249613704526,
            51.65947845577777,
            -136.41145872357515,
            -1.937605488361752,
            0.7716555204737259,
            -5052.084127718373,
            184.56249613704526,
            -51.65947845577777,
            152.86494928306516,
            0.29426852536933246,
            -6.207152665248674,
        ],
    ),
];

#[test]
fn the_forces_are_exudyns_ancf_cable_at_deformed_states() {
    // the same energy (engineering strain, material curvature, straight reference) integrated by
    // the same Gauss rules in another order of operations: round-off of the force's largest term
    let integration = BeamIntegration {
        axial_points: 5,
        bending_points: 3,
    };
    let l = 0.05;
    let reference = straight(l, Vec3::x());
    let el = AncfCable3d::new(
        l,
        props(),
        AxialStrain::Engineering,
        CurvatureMeasure::Material,
        integration,
        &reference,
    );
    let mut worst: f64 = 0.0;
    for (state, rhs) in EXUDYN_CABLE {
        let e = Vec12::from_column_slice(&state);
        let q = forces(&el, &e, &Vec12::zeros(), false).force;
        let expected = -Vec12::from_column_slice(&rhs);
        let error = (q - expected).amax() / expected.amax();
        assert!(error < 1e-12, "{error:e}: {q:?} against {expected:?}");
        worst = worst.max(error);
    }
    println!("largest difference from Exudyn, relative to the largest force: {worst:e}");
}

/// `count` straight elements of graded lengths about those of a 1 m wire of 512 elements along
/// the axes, pre-strained and stretched (so ε₀ varies by element), with deformed coordinates and
/// velocities for each, one element after the other.
fn graded_cables(
    rng: &mut Splitmix,
    strain: AxialStrain,
    curv: CurvatureMeasure,
    beta: f64,
    count: usize,
) -> (Vec<AncfCable3d>, Vec<f64>, Vec<f64>) {
    let elements: Vec<AncfCable3d> = (0..count)
        .map(|_| {
            let l = (1.0 + 0.5 * rng.next()) / 512.0;
            let p = graded_properties(rng, beta);
            // along a coordinate axis, where r′ × r″ of the straight line is 0 to the last bit
            let axis = ((rng.next() + 1.0) * 1.5) as usize;
            let d = Vec3::ith(axis.min(2), rng.next().signum() * (1.0 + 1e-3 * rng.next()));
            AncfCable3d::new(l, p, strain, curv, GRADED_POINTS, &straight(l, d))
        })
        .collect();
    let q: Vec<f64> = elements
        .iter()
        .flat_map(|el| random_deformed(rng, el.length).data.0[0])
        .collect();
    let v = graded_velocities(rng, elements.iter().map(|el| el.length), 3);
    (elements, q, v)
}

#[test]
fn batched_forces_and_tangents_match_the_element_kernel() {
    // As for the planar beam's batched kernel: fused multiply–adds round differently, so the
    // kernels agree to a few units in the last place of the largest Gauss-point term, about 1e-15
    // of the largest force component or matrix entry here; held to 1e-13 and 1e-12.
    let mut rng = Splitmix(23);
    let mut worst: [f64; 2] = [0.0; 2];
    for (strain, curv) in MEASURES {
        for beta in [0.0, 0.05] {
            for count in [1, 3, 4, 7, 13] {
                let (elements, q, v) = graded_cables(&mut rng, strain, curv, beta, count);
                let dofs: Vec<[usize; 12]> = (0..count).map(|k| core::array::from_fn(|i| 12 * k + i)).collect();
                // each element's matrix in a block of its own, row-major
                let maps: Vec<[usize; 144]> = (0..count).map(|k| core::array::from_fn(|i| 144 * k + i)).collect();
                let lanes = lanes::CableLanes::new(&elements).expect("straight uniform elements");
                let mut batched = vec![vec![0.0; 12 * count]; 2];
                lanes.add_forces(&dofs, &q, &v, &mut batched[0]);
                lanes.add_forces_with(Portable, &dofs, &q, &v, &mut batched[1]);
                // K alone (c_K = 1, c_D = 0) and C alone, by the SIMD and the portable operations
                let tangents = |c_stiffness: f64, c_damping: f64| {
                    let mut values = vec![vec![0.0; 144 * count]; 2];
                    lanes.add_tangents(&dofs, &maps, &q, c_stiffness, c_damping, &mut values[0]);
                    lanes.add_tangents_with(Portable, &dofs, &maps, &q, c_stiffness, c_damping, &mut values[1]);
                    values
                };
                let (stiffness, damping) = (tangents(1.0, 0.0), tangents(0.0, 1.0));
                for (k, el) in elements.iter().enumerate() {
                    let part = |x: &[f64]| Vec12::from_column_slice(&x[12 * k..12 * k + 12]);
                    let out = forces(el, &part(&q), &part(&v), true);
                    for b in &batched {
                        let err = (part(b) - out.force).amax() / out.force.amax();
                        worst[0] = worst[0].max(err);
                        assert!(
                            err <= 1e-13,
                            "{strain:?} {curv:?} β={beta} {count} elements, element {k}: {err:e}"
                        );
                    }
                    let block = |values: &[f64]| Mat12::from_row_slice(&values[144 * k..144 * k + 144]);
                    for (name, reference, values) in [("K", &out.stiffness, &stiffness), ("C", &out.damping, &damping)]
                    {
                        for v in values {
                            let err = if beta == 0.0 && name == "C" {
                                block(v).amax()
                            } else {
                                (block(v) - reference).amax() / reference.amax()
                            };
                            worst[1] = worst[1].max(err);
                            assert!(
                                err <= 1e-12,
                                "{name}: {strain:?} {curv:?} β={beta} {count} elements, element {k}: {err:e}"
                            );
                        }
                    }
                }
            }
        }
    }
    println!(
        "largest relative differences: force {:e}, matrices {:e}",
        worst[0], worst[1]
    );
}

#[test]
fn curved_cables_are_evaluated_element_by_element() {
    let l = 0.01;
    let curved = element(
        l,
        &helix(l, 0.08, 0.03),
        AxialStrain::Engineering,
        CurvatureMeasure::Material,
    );
    let straight = element(
        l,
        &straight(l, Vec3::x()),
        AxialStrain::Engineering,
        CurvatureMeasure::Material,
    );
    assert!(lanes::CableLanes::new(std::slice::from_ref(&straight)).is_some());
    assert!(lanes::CableLanes::new(&[straight, curved]).is_none());
}
