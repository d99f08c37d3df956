//! Time per element of the beam forces and tangents: the element-by-element kernel against the
//! batched one, on a 0.4 m steel wire of 1 mm diameter in 512 elements (5 axial and 3 bending
//! Gauss points), clamped and slightly bent. Prints medians in µs per element per call of
//! (a) the elastic forces alone, (b) the whole residual M q̈ + f − Q_e + Φ_qᵀλ, (c) the element
//! tangents c_K K alone, added into the matrix, and (d) the whole iteration matrix
//! [c_M M + c_C C + c_K K, Φ_qᵀ; Φ_q, 0] of a dynamic step, then (e) its band LU factorization
//! and (f) one solve with the factors: what a Newton iteration and a new matrix cost per element.
//! Run with `cargo bench -p flexmbd-core --bench element_kernel [-- ELEMENTS]` (512 by default;
//! larger meshes show where the step's data leave the caches).

use flexmbd_core::element::ancf_beam_2d::{BeamIntegration, ElementForces};
use flexmbd_core::linalg::BorderedLu;
use flexmbd_core::math::Vec8;
use flexmbd_core::model::{BeamSpec, JointSpec, MarkerSpec, ModelSpec, PathPoint, SectionSpec};
use flexmbd_core::system::{BeamElements, MatrixCoefficients, System};
use std::f64::consts::PI;
use std::hint::black_box;
use std::time::Instant;

const LENGTH: f64 = 0.4;
/// Calls of each part at 512 elements; fewer at more (at least 21).
const REPEATS: usize = 2001;

fn wire(elements: usize) -> ModelSpec {
    let d = 1e-3;
    ModelSpec {
        gravity: [0.0, -9.81].into(),
        beams: vec![BeamSpec {
            name: "wire".into(),
            points: vec![
                PathPoint::Point([0.0, 0.0].into()),
                PathPoint::Point([LENGTH, 0.0].into()),
            ],
            elements: elements.into(),
            material: None,
            youngs_modulus: 2.1e11,
            density: 7850.0,
            section: SectionSpec {
                area: PI / 4.0 * d * d,
                second_moment: PI / 64.0 * d.powi(4),
                fibre_top: d / 2.0,
                fibre_bottom: -d / 2.0,
            },
            damping_beta: 0.0,
            axial_strain: Default::default(),
            curvature: Default::default(),
            integration: BeamIntegration {
                axial_points: 5,
                bending_points: 3,
            },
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
                beam: "wire".into(),
                arc_length: 0.0,
            },
            b: MarkerSpec::Ground {
                position: [0.0, 0.0].into(),
                angle: Default::default(),
            },
        }],
        ..ModelSpec::default()
    }
}

/// The median of timings in seconds, in µs per element of `elements`.
fn median(times: &mut [f64], elements: usize) -> f64 {
    times.sort_by(f64::total_cmp);
    times[times.len() / 2] * 1e6 / elements as f64
}

fn main() {
    let elements: usize = std::env::args().skip(1).find_map(|a| a.parse().ok()).unwrap_or(512);
    let batched = System::new(&wire(elements)).expect("the wire builds");
    let mut scalar = batched.clone();
    for beam in &mut scalar.beams {
        beam.elements = BeamElements::scalar(beam.elements.to_vec());
    }
    // bent 1 cm at the tip and stretched 1e-4, moving and accelerating a little
    let mut q = batched.q0.clone();
    let beam = &batched.beams[0];
    for node in 0..=elements {
        let (d, x) = (beam.first_dof + 4 * node, LENGTH * node as f64 / elements as f64);
        let w = 0.01 * (x / LENGTH).powi(2);
        q[d] = x * (1.0 + 1e-4);
        q[d + 1] = w;
        q[d + 2] = 1.0 + 1e-4;
        q[d + 3] = 0.02 * x / (LENGTH * LENGTH);
    }
    let v: Vec<f64> = (0..q.len()).map(|i| 1e-3 * (i as f64).sin()).collect();
    let a: Vec<f64> = (0..q.len()).map(|i| (i as f64).cos()).collect();
    let lambda = vec![0.0; batched.dim() - batched.q0.len()];
    let lanes = beam.elements.lanes().expect("uniform elements");
    let n = q.len();

    let elastic_scalar = |out: &mut [f64]| {
        let mut ef = ElementForces::default();
        for (el, dofs) in beam.elements.iter().zip(&beam.element_dofs) {
            let gather = |x: &[f64]| Vec8::from_fn(|i, _| x[dofs[i]]);
            el.evaluate(&gather(&q), &gather(&v), false, &mut ef);
            for i in 0..8 {
                out[dofs[i]] += ef.force[i];
            }
        }
    };
    let elastic_batched = |out: &mut [f64]| lanes.add_forces(&beam.element_dofs, &q, &v, out);
    let residual = |system: &System, r: &mut [f64]| {
        system.residual(&q, &v, Some(&a), &lambda, 0.0, 1.0, r);
    };
    // the value indices of each element's 8×8 block, row-major
    let maps: Vec<[usize; 64]> = beam
        .element_dofs
        .iter()
        .map(|d| core::array::from_fn(|k| batched.pattern.index(d[k / 8], d[k % 8])))
        .collect();
    let tangent_scalar = |values: &mut [f64]| {
        let mut ef = ElementForces::default();
        for ((el, dofs), map) in beam.elements.iter().zip(&beam.element_dofs).zip(&maps) {
            let gather = |x: &[f64]| Vec8::from_fn(|i, _| x[dofs[i]]);
            el.evaluate(&gather(&q), &gather(&v), true, &mut ef);
            for (k, &idx) in map.iter().enumerate() {
                values[idx] += ef.stiffness[(k / 8, k % 8)];
            }
        }
    };
    let tangent_batched = |values: &mut [f64]| lanes.add_tangents(&beam.element_dofs, &maps, &q, 1.0, 0.0, values);
    // Newmark β = 1/4, γ = 1/2 with h = 1e-4 s
    let h = 1e-4;
    let coefficients = MatrixCoefficients {
        mass: 4.0 / (h * h),
        damping: 2.0 / h,
        stiffness: 1.0,
    };
    let matrix = |system: &System, values: &mut [f64]| {
        system.iteration_matrix_without_contacts(&q, &v, &lambda, 0.0, 1.0, coefficients, values);
    };
    let nnz = batched.pattern.nnz();

    let (mut out_s, mut out_b) = (vec![0.0; n], vec![0.0; n]);
    let (mut r_s, mut r_b) = (vec![0.0; batched.dim()], vec![0.0; batched.dim()]);
    let (mut k_s, mut k_b) = (vec![0.0; nnz], vec![0.0; nnz]);
    let (mut m_s, mut m_b) = (vec![0.0; nnz], vec![0.0; nnz]);
    let layout = batched.band_layout.clone().expect("a beam's band");
    let mut lu = BorderedLu::new(&batched.pattern, layout);
    let mut rhs = vec![0.0; batched.dim()];
    let repeats = (REPEATS * 512 / elements).max(21) | 1;
    let mut times = [(); 10].map(|_| Vec::with_capacity(repeats));
    let time = |f: &mut dyn FnMut()| {
        let start = Instant::now();
        f();
        start.elapsed().as_secs_f64()
    };
    for _ in 0..repeats {
        out_s.fill(0.0);
        out_b.fill(0.0);
        times[0].push(time(&mut || elastic_scalar(black_box(&mut out_s))));
        times[1].push(time(&mut || elastic_batched(black_box(&mut out_b))));
        times[2].push(time(&mut || residual(black_box(&scalar), &mut r_s)));
        times[3].push(time(&mut || residual(black_box(&batched), &mut r_b)));
        k_s.fill(0.0);
        k_b.fill(0.0);
        times[4].push(time(&mut || tangent_scalar(black_box(&mut k_s))));
        times[5].push(time(&mut || tangent_batched(black_box(&mut k_b))));
        times[6].push(time(&mut || matrix(black_box(&scalar), &mut m_s)));
        times[7].push(time(&mut || matrix(black_box(&batched), &mut m_b)));
        times[8].push(time(&mut || lu.factorize(black_box(&m_b)).expect("regular")));
        rhs.copy_from_slice(&r_b);
        times[9].push(time(&mut || lu.solve_in_place(black_box(&mut rhs)).expect("regular")));
    }
    let diff = |x: &[f64], y: &[f64]| {
        let scale = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        x.iter().zip(y).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs())) / scale
    };
    let [es, eb, rs, rb, ks, kb, ms, mb, factorize, solve] = times.each_mut().map(|t| median(t, elements));
    println!("{elements} elements, 5 axial and 3 bending Gauss points, median of {repeats} calls, µs per element:");
    println!(
        "elastic forces   element by element {es:.4}   batched {eb:.4}   ({:.2}×)",
        es / eb
    );
    println!(
        "whole residual   element by element {rs:.4}   batched {rb:.4}   ({:.2}×)",
        rs / rb
    );
    println!(
        "element tangents element by element {ks:.4}   batched {kb:.4}   ({:.2}×)",
        ks / kb
    );
    println!(
        "iteration matrix element by element {ms:.4}   batched {mb:.4}   ({:.2}×)",
        ms / mb
    );
    println!("band LU of the iteration matrix: factorization {factorize:.4}, one solve {solve:.4}");
    println!(
        "largest difference, relative to the largest component: elastic {:.1e}, residual {:.1e}, \
         tangents {:.1e}, iteration matrix {:.1e}",
        diff(&out_s, &out_b),
        diff(&r_s, &r_b),
        diff(&k_s, &k_b),
        diff(&m_s, &m_b)
    );
}
