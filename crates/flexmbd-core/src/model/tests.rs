use super::*;
use serde_json::Value;

/// Every number of a model description outside the time functions and vectors (whose unit is
/// the unit of the field that holds them) says its unit: the field, or an array of numbers under it.
#[test]
fn every_number_of_the_schema_has_a_unit() {
    fn numbers_without_unit(schema: &Value, path: &str, unit: bool, out: &mut Vec<String>) {
        let Value::Object(map) = schema else { return };
        let unit = unit || map.contains_key("unit");
        let is_number = match map.get("type") {
            Some(Value::String(t)) => t == "number",
            Some(Value::Array(ts)) => ts.iter().any(|t| t == "number"),
            _ => false,
        };
        if is_number && !unit {
            out.push(path.to_owned());
        }
        for (key, value) in map {
            match value {
                Value::Object(_) => numbers_without_unit(value, &format!("{path}/{key}"), unit && key != "$defs", out),
                Value::Array(items) => {
                    for (i, item) in items.iter().enumerate() {
                        numbers_without_unit(item, &format!("{path}/{key}/{i}"), unit, out);
                    }
                }
                _ => {}
            }
        }
    }
    let mut schema = model_schema();
    for held in FIELD_UNIT_TYPES.iter().chain(&["TimeFunction"]) {
        schema["$defs"].as_object_mut().unwrap().remove(*held);
    }
    let mut missing = Vec::new();
    numbers_without_unit(&schema, "", false, &mut missing);
    assert!(missing.is_empty(), "numbers without a unit: {missing:#?}");
}

/// The schema's defaults are the ones the types apply when a field is left out.
#[test]
fn the_schema_carries_the_defaults_of_the_types() {
    let schema = model_schema();
    assert_eq!(
        schema["properties"]["gravity"]["default"],
        serde_json::json!([0.0, -9.81])
    );
    let empty: ModelSpec = serde_json::from_value(serde_json::json!({})).unwrap();
    assert_eq!(empty.gravity, default_gravity());
    let integration = &schema["$defs"]["BeamIntegration"]["properties"]["axial_points"];
    assert_eq!(
        (integration["minimum"].as_u64(), integration["maximum"].as_u64()),
        (Some(1), Some(5))
    );
}
