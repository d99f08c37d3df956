use super::*;
use crate::model::{DropperSpec, SectionSpec};

/// A wire of line mass ρA and tension T, bending stiffness EI.
fn wire(line_mass: f64, tension: f64, bending_stiffness: f64) -> WireSpec {
    let (e, area) = (1.2e11, 1.2e-4);
    WireSpec {
        tension,
        youngs_modulus: e,
        density: line_mass / area,
        section: SectionSpec {
            area,
            second_moment: bending_stiffness / e,
            fibre_top: 0.006,
            fibre_bottom: -0.006,
        },
        damping_beta: 0.0,
        clamp_mass: 0.0,
    }
}

/// Three spans of 30 m, four droppers each; wires nearly strings (EI = 1e-3 N·m²: √(EI/T) is
/// 0.2 mm against intervals of 4–8 m), `n` elements per interval.
fn line(presag: f64, n: usize) -> CatenarySpec {
    CatenarySpec {
        name: "line".into(),
        spans: 3,
        span_length: 30.0,
        start: [0.0, 5.0],
        encumbrance: 1.2,
        presag,
        contact_wire: wire(1.35, 20e3, 1e-3),
        messenger: wire(1.07, 16e3, 1e-3),
        droppers: DropperSpec {
            positions: vec![4.0, 11.0, 19.0, 26.0],
            stiffness: 1e5,
            damping: 0.0,
            mass: 0.0,
        },
        steady_arm: SupportSpec::default(),
        messenger_support: None,
        elements_per_interval: n,
        clamp_element_length: None,
        evaluation_spans: None,
    }
}

#[test]
fn graded_elements_grow_from_the_clamps_and_fill_each_interval() {
    let sizes = element_sizes(8, Some(0.05), 6.5);
    assert!((sizes.iter().sum::<f64>() - 6.5).abs() < 1e-12);
    assert!((sizes[0] - 0.05).abs() < 1e-9 && (sizes[7] - 0.05).abs() < 1e-9);
    let r = sizes[1] / sizes[0];
    for k in 1..4 {
        assert!((sizes[k] / sizes[k - 1] - r).abs() < 1e-9, "a common ratio");
        assert!((sizes[7 - k] - sizes[k]).abs() < 1e-12, "symmetric");
    }
    assert_eq!(element_sizes(4, None, 6.0), vec![1.5; 4]);
    // elements too long for a grading: equal ones
    let x = mesh_x(&[0.0, 1.0, 3.0], 4, Some(0.3));
    assert_eq!(x.len(), 9);
    assert!((x[1] - 0.25).abs() < 1e-12 && (x[5] - 1.3).abs() < 1e-9);
}

#[test]
fn the_evaluation_section_is_the_two_central_spans_unless_given() {
    let spans = |n: usize, given: Option<[usize; 2]>| {
        let mut spec = line(0.0, 2);
        spec.spans = n;
        spec.evaluation_spans = given;
        spec.evaluation_spans()
    };
    assert_eq!(spans(10, None), [5, 6]);
    assert_eq!(spans(3, None), [1, 2]);
    assert_eq!(spans(1, None), [1, 1]);
    assert_eq!(spans(10, Some([2, 2])), [2, 2]);
    let mut spec = line(0.0, 2);
    let (items, d) = design(&spec, [0.0, -G]).unwrap();
    assert_eq!(
        d.evaluation_section,
        [d.supports[0].arc_length, d.supports[2].arc_length]
    );
    assert_eq!(d.evaluation_supports.len(), 3);
    // four droppers in each of spans 1 and 2 and the steady arms at supports 1 and 2, two fibres
    // each (support 0 is the line's held end)
    assert_eq!(d.evaluation_clamps.len(), 10);
    assert_eq!(items.sensors.len(), 3 + 2 * 10);
    spec.evaluation_spans = Some([3, 4]);
    assert!(design(&spec, [0.0, -G])
        .unwrap_err()
        .to_string()
        .contains("evaluation_spans"));
}

const G: f64 = 9.81;

#[test]
fn the_whole_line_hangs_at_the_designed_heights() {
    for presag in [0.0, 0.03] {
        let (_, d) = design(&line(presag, 4), [0.0, -G]).unwrap();
        assert!(d.height_error < 1e-5, "presag {presag}: {:.3e} m", d.height_error);
        assert_eq!(d.droppers.len(), 12);
        assert_eq!(d.supports.len(), 4);
    }
}

/// A string held at heights y_i at x_i carries at station i the force
/// w (a_{i−1} + a_i)/2 + T ((y_i − y_{i−1})/a_{i−1} − (y_{i+1} − y_i)/a_i) (its weight per unit
/// x, to the slopes' squares, 4e-6 here). The string kinks at a hold, which the wire's C¹ nodes
/// round over an element, shifting force from the droppers beside a steady arm to the arm: the
/// forces converge to the string's at first order in the element length.
#[test]
fn droppers_carry_the_contact_wire_as_a_string_held_at_its_heights() {
    let worst = |n: usize| {
        let spec = line(0.03, n);
        let (_, d) = design(&spec, [0.0, -G]).unwrap();
        let mut xs: Vec<f64> = d.droppers.iter().map(|p| p.x).collect();
        xs.extend(d.supports.iter().map(|s| s.x));
        xs.sort_by(f64::total_cmp);
        let (w, t) = (1.35 * G, 20e3);
        d.droppers
            .iter()
            .map(|p| {
                let i = xs.iter().position(|&x| x == p.x).unwrap();
                let (x0, x1, x2) = (xs[i - 1], xs[i], xs[i + 1]);
                let [y0, y1, y2] = [x0, x1, x2].map(|x| spec.designed_height(x));
                let string = w * (x2 - x0) / 2.0 + t * ((y1 - y0) / (x1 - x0) - (y2 - y1) / (x2 - x1));
                ((p.force - string) / string).abs()
            })
            .fold(0.0f64, f64::max)
    };
    let (coarse, fine) = (worst(8), worst(32));
    println!("largest relative error of the droppers' forces: {coarse:.3e} (8 per interval), {fine:.3e} (32)");
    assert!(fine < 1e-2, "{fine}");
    assert!((3.0..5.0).contains(&(coarse / fine)), "order: {coarse} / {fine}");
}

/// The messenger is a string of horizontal tension H = T (the balance weight's) under its weight
/// and the droppers' pulls: its sag below the supports is M(x)/H, M the moment of a simply
/// supported span under the same loads. Each dropper's length is that height less the contact
/// wire's (to the squares of the slopes, 1e-3 of the sag, and the kinks' first-order error, 1.1
/// mm with 4 elements per interval).
#[test]
fn droppers_are_as_long_as_the_messengers_string_sag_leaves_them() {
    let spec = line(0.03, 32);
    let (_, d) = design(&spec, [0.0, -G]).unwrap();
    let (w, h, l) = (1.07 * G, 16e3, spec.span_length);
    for span in 0..spec.spans {
        let x0 = span as f64 * l;
        let here: Vec<&DropperDesign> = d.droppers.iter().filter(|p| p.x > x0 && p.x < x0 + l).collect();
        for p in &here {
            let x = p.x - x0;
            let mut moment = w * x * (l - x) / 2.0;
            for q in &here {
                let a = q.x - x0;
                moment += q.force * if a <= x { a * (l - x) / l } else { x * (l - a) / l };
            }
            let length = spec.start[1] + spec.encumbrance - moment / h - p.contact_height;
            assert!((p.length - length).abs() < 5e-4, "{}: {} vs {length}", p.name, p.length);
            assert!((p.length - p.rest_length - p.force / 1e5).abs() < 1e-12);
        }
    }
}

#[test]
fn a_dropper_that_would_have_to_push_is_named() {
    let spec = line(3.0, 4);
    let e = design(&spec, [0.0, -G]).unwrap_err().to_string();
    assert!(e.contains("would have to push"), "{e}");
}
