//! The model checks of the build: names, sensor columns, sections and fibres.

use crate::model::*;
use crate::system::tests::cantilever;
use crate::system::System;
use crate::Error;
use serde_json::json;

/// The cantilever of the system tests (a 1 m steel rod, 10 mm square) with `sensors`.
fn rod_with(sensors: serde_json::Value) -> ModelSpec {
    let mut spec = cantilever(4, 1.0, 210e9, 1e-4, 1e-4 * 1e-4 / 12.0, 7850.0);
    spec.sensors = serde_json::from_value(sensors).unwrap();
    spec
}

fn refusal(spec: &ModelSpec) -> (String, String, String) {
    match System::check(spec) {
        Err(Error::Model {
            item,
            parameter,
            message,
        }) => (item, parameter, message),
        other => panic!("expected a model error, got {other:?}"),
    }
}

#[test]
fn sensor_columns_of_the_same_name_are_refused_instead_of_one_overwriting_the_other() {
    let tip = json!({"beam": "beam", "arc_length": 1.0});
    let spec = rod_with(json!([
        {"name": "tip", "quantity": {"type": "position", "at": tip}},
        {"name": "tip_x", "quantity": {"type": "stress", "beam": "beam", "arc_length": 0.5, "fibre": "top"}},
    ]));
    let (item, parameter, message) = refusal(&spec);
    assert_eq!((item.as_str(), parameter.as_str()), ("tip_x", "name"));
    assert!(
        message.contains("column 'tip_x'") && message.contains("sensor 'tip'"),
        "{message}"
    );
}

#[test]
fn names_holding_separators_or_control_characters_are_refused_and_the_corner_welds_names_stay_free() {
    for bad in ["a/b", "a,b", "beam:corner1", "tab\there", "", "  ", ".", ".."] {
        let mut spec = rod_with(json!([]));
        spec.beams[0].name = bad.into();
        let (_, parameter, message) = refusal(&spec);
        assert_eq!(parameter, "name", "{bad:?}: {message}");
    }
    let mut spec = rod_with(json!([]));
    spec.beams[0].name = "rod 1 (steel) – ø10".into();
    if let JointSpec::Weld {
        a: MarkerSpec::Beam { beam, .. },
        ..
    } = &mut spec.joints[0]
    {
        *beam = "rod 1 (steel) – ø10".into();
    }
    System::check(&spec).unwrap();
}

#[test]
fn a_stress_fibre_is_the_sections_outer_fibre_by_name_and_must_lie_within_the_section() {
    let stress = |fibre: serde_json::Value| {
        rod_with(json!([{"name": "s", "quantity": {
            "type": "stress", "beam": "beam", "arc_length": 0.0, "fibre": fibre, "method": "curvature"}}]))
    };
    let half = 0.005;
    for (fibre, y) in [
        (json!("top"), Some([half, 0.0])),
        (json!("bottom"), Some([-half, 0.0])),
        (json!(0.002), Some([0.002, 0.0])),
        (json!("largest"), None),
    ] {
        let system = System::new(&stress(fibre.clone())).unwrap();
        let crate::system::SensorKind::BeamStress { fibre: found, .. } = system.sensors[0].kind else {
            panic!("a stress sensor")
        };
        assert_eq!(found, y, "{fibre}");
    }
    // outside the section, and a spatial beam's fibres on a planar one
    for fibre in [json!(0.006), json!([0.001, 0.001]), json!({"angle": 1.0})] {
        let (_, parameter, message) = refusal(&stress(fibre));
        assert_eq!(parameter, "quantity.fibre", "{message}");
    }
    assert!(serde_json::from_value::<SensorSpec>(json!({"name": "s", "quantity": {
        "type": "stress", "beam": "beam", "arc_length": 0.0, "fibre": "middle"}}))
    .is_err());
}

#[test]
fn the_small_strain_curvature_is_refused_for_the_equilibrium_method_it_does_not_use() {
    let spec = rod_with(json!([{"name": "s", "quantity": {
        "type": "stress", "beam": "beam", "arc_length": 0.0, "fibre": "top", "curvature": "small_strain"}}]));
    assert_eq!(refusal(&spec).1, "quantity.curvature");
}

#[test]
fn a_contact_touches_at_the_sections_surface_unless_it_gives_its_offset() {
    let mut spec = rod_with(json!([]));
    spec.contacts = serde_json::from_value(json!([{
        "name": "floor", "beam": "beam", "stiffness": 1e6,
        "obstacle": {"shape": "line", "at": {"ground": [0.0, -0.1]}}}]))
    .unwrap();
    assert_eq!(System::new(&spec).unwrap().contacts[0].offset, 0.005);
    spec.contacts[0].offset = Some(0.0);
    assert_eq!(System::new(&spec).unwrap().contacts[0].offset, 0.0);
}

#[test]
fn a_section_needs_its_fibres_on_either_side_of_the_centre_line() {
    let mut spec = rod_with(json!([]));
    spec.beams[0].section.fibre_bottom = 0.001;
    assert_eq!(refusal(&spec).1, "section.fibre_bottom");
}

/// A check builds no element; it refuses what the build refuses, with the same words, and
/// accepts what the build accepts (a marker inside an element, a distributed load, a contact).
#[test]
fn a_check_without_elements_reaches_the_builds_verdict() {
    let marker = |s: f64| json!({"beam": "beam", "arc_length": s});
    let cases = [
        json!({"loads": [{"type": "distributed", "name": "w", "beam": "beam", "load": [0.0, -1.0]}]}),
        json!({"loads": [{"type": "force", "name": "f", "at": marker(0.37), "force": [0.0, 1.0]}]}),
        json!({"loads": [{"type": "force", "name": "f", "at": marker(1.5), "force": [0.0, 1.0]}]}),
        json!({"sensors": [{"name": "s", "quantity": {"type": "stress", "beam": "beam", "arc_length": 0.3, "fibre": 0.1}}]}),
        json!({"contacts": [{"name": "c", "beam": "beam", "stiffness": 1e6,
            "obstacle": {"shape": "line", "at": {"ground": [0.0, -0.1]}}}]}),
        json!({"joints": [{"type": "revolute", "name": "pin", "a": marker(0.62), "b": {"ground": [0.62, 0.01]}}]}),
        json!({"joints": [{"type": "sliding", "name": "slide", "at": {"ground": [0.55, 0.0]}, "beam": "beam"}]}),
        json!({"joints": [{"type": "sliding", "name": "slide", "at": {"ground": [0.55, 0.2]}, "beam": "beam"}]}),
    ];
    for case in cases {
        let mut spec = rod_with(json!([]));
        let extra: ModelSpec = serde_json::from_value(case.clone()).unwrap();
        spec.loads = extra.loads;
        spec.sensors = extra.sensors;
        spec.contacts = extra.contacts;
        spec.joints.extend(extra.joints);
        let checked = System::check(&spec).map_err(|e| e.to_string());
        let built = System::new(&spec).map(drop).map_err(|e| e.to_string());
        assert_eq!(checked, built, "{case}");
    }
}
