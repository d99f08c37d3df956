//! The core's model description read from Python data: a value it cannot read is a `ModelError`
//! naming the item (by its name), the field's path within it, the value and what is allowed.

use crate::callables::{self, CallableError};
use crate::errors::{self, model_error};
use flexmbd_core::model::ModelSpec;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use serde_path_to_error::Segment;

/// The model description `model` with its callable time functions bound to `callables`, and the
/// slot that records a callable's failure.
pub fn bound_spec(model: &Bound<'_, PyAny>, callables: Vec<Py<PyAny>>) -> PyResult<(ModelSpec, CallableError)> {
    let spec = model_spec(model)?;
    let callable_error = CallableError::default();
    let functions: Vec<_> = callables
        .into_iter()
        .map(|f| callables::external(f, callable_error.clone()))
        .collect();
    for f in spec.time_functions() {
        f.bind(&functions).map_err(model_error)?;
    }
    Ok((spec, callable_error))
}

/// The model description read from `model`, or a located `ModelError`.
fn model_spec(model: &Bound<'_, PyAny>) -> PyResult<ModelSpec> {
    let mut reader = pythonize::Depythonizer::from_object(model);
    serde_path_to_error::deserialize(&mut reader).map_err(|e| {
        let mut path: Vec<String> = e.path().iter().map(Segment::to_string).collect();
        let reason = e.into_inner().to_string();
        let mut value = below(model, &path);
        // serde reads an internally tagged item (a joint, a sensor, a marker) without the path of
        // its fields: the field is the one holding the value the message quotes
        let leaf = if reason.contains("untagged enum MarkerSpec") {
            not_a_marker
        } else {
            quoted_leaf
        };
        if let Some(found) = value.as_ref().and_then(|v| leaf(v, &reason)) {
            path.extend(found);
            value = below(model, &path);
        }
        let (item, field) = match path.as_slice() {
            [collection, index, field @ ..] if index.starts_with('[') && collection != "gravity" => {
                let name =
                    below(model, &path[..2]).and_then(|item| item.get_item("name").ok()?.extract::<String>().ok());
                (name.unwrap_or_else(|| format!("{collection}{index}")), field)
            }
            _ => ("model".to_owned(), path.as_slice()),
        };
        let message = if reason.contains("untagged enum MarkerSpec") {
            format!("{} is not a marker; {MARKER_FORMS}", shown_value(value.as_ref()))
        } else if reason.starts_with("it must be") {
            // an untagged item (a path's point or curve, a reference shape) that is none of its forms
            format!("{} is not allowed; {reason}", shown_value(value.as_ref()))
        } else if reason.contains("Error: ") {
            // a Python value the conversion refused; a number too long to print is not shown
            format!("{} is not allowed; {}", shown_value(value.as_ref()), allowed(&reason))
        } else {
            reason
        };
        let parameter = field.join(".").replace(".[", "[");
        errors::from_core(&flexmbd_core::Error::model(item, parameter, message))
    })
}

/// What a marker may be.
const MARKER_FORMS: &str = "a marker is {ground = [x, y], angle = θ}, {body = NAME, local = [x, y], \
     angle = θ} or {beam = NAME, arc_length = s}, with numbers in m and rad (angle and local may be \
     left out; in a spatial model points [x, y, z] and angles θ about z or rotation vectors [φx, φy, φz])";

/// A Python value as a message shows it (its repr).
fn shown_value(value: Option<&Bound<'_, PyAny>>) -> String {
    value
        .and_then(|v| v.repr().ok().map(|r| r.to_string()))
        .unwrap_or_else(|| "the value".into())
}

/// The value at `path` (segments as serde_path_to_error prints them: `key`, `[index]`) in `root`.
fn below<'py>(root: &Bound<'py, PyAny>, path: &[String]) -> Option<Bound<'py, PyAny>> {
    path.iter().try_fold(root.clone(), |node, segment| {
        match segment.strip_prefix('[').and_then(|s| s.strip_suffix(']')) {
            Some(index) => node.get_item(index.parse::<usize>().ok()?).ok(),
            None => node.get_item(segment).ok(),
        }
    })
}

/// Whether a Python value is the one looked for.
type Matcher = dyn Fn(&Bound<'_, PyAny>) -> bool;

/// The path below `node` of the first value that `reason` quotes (`invalid type: string "abc", …`,
/// `… floating point `1.5` …`, `invalid length 3, …`), if there is one.
fn quoted_leaf(node: &Bound<'_, PyAny>, reason: &str) -> Option<Vec<String>> {
    let quoted = |open: &str, close: char| {
        let start = reason.find(open)? + open.len();
        Some(reason[start..].split(close).next()?.to_owned())
    };
    let matches: Box<Matcher> = if let Some(text) = quoted("string \"", '"').or_else(|| quoted("variant `", '`')) {
        Box::new(move |v| v.cast::<PyString>().is_ok_and(|s| s.to_str().is_ok_and(|s| s == text)))
    } else if let Some(number) = quoted("floating point `", '`').or_else(|| quoted("integer `", '`')) {
        let number: f64 = number.parse().ok()?;
        Box::new(move |v| {
            (v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>())
                && v.extract::<f64>().is_ok_and(|x| x == number)
        })
    } else if let Some(flag) = quoted("boolean `", '`') {
        let flag = flag == "true";
        Box::new(move |v| v.cast::<PyBool>().is_ok_and(|b| b.is_true() == flag))
    } else if let Some(n) = quoted("invalid length ", ',') {
        let n: usize = n.parse().ok()?;
        Box::new(move |v| v.cast::<PyList>().is_ok_and(|l| l.len() == n))
    } else {
        return None;
    };
    find(node, &*matches)
}

/// The path below `node` of the first table written as a marker (with a key of one) that is not one:
/// not exactly one of `ground`, `body` and `beam`, a key the marker does not take, no arc length,
/// or a value that is not a number (or a point, or a rotation vector) where the marker takes one.
fn not_a_marker(node: &Bound<'_, PyAny>, _reason: &str) -> Option<Vec<String>> {
    const FORMS: [(&str, &[&str]); 3] = [
        ("ground", &["ground", "angle"]),
        ("body", &["body", "local", "angle"]),
        ("beam", &["beam", "arc_length", "s"]),
    ];
    fn number(v: &Bound<'_, PyAny>) -> bool {
        !v.is_instance_of::<PyBool>() && v.extract::<f64>().is_ok()
    }
    fn numbers(v: &Bound<'_, PyAny>, lengths: &[usize]) -> bool {
        v.extract::<Vec<Bound<'_, PyAny>>>()
            .is_ok_and(|p| lengths.contains(&p.len()) && p.iter().all(number))
    }
    let wrong = move |v: &Bound<'_, PyAny>| {
        let Ok(d) = v.cast::<PyDict>() else { return false };
        let keys: Vec<String> = d.keys().iter().map(|k| k.to_string()).collect();
        let has = |k: &str| keys.iter().any(|key| key == k);
        let places: Vec<_> = FORMS.iter().filter(|(place, _)| has(place)).collect();
        let marker_like = FORMS.iter().any(|(_, fields)| fields.iter().any(|k| has(k)));
        let typed = d.iter().all(|(k, v)| match k.to_string().as_str() {
            "ground" | "local" => numbers(&v, &[2, 3]),
            "angle" => number(&v) || numbers(&v, &[3]),
            "arc_length" | "s" => number(&v),
            _ => true,
        });
        match places.as_slice() {
            [(place, fields)] => {
                keys.iter().any(|k| !fields.contains(&k.as_str()))
                    || (*place == "beam" && !has("arc_length") && !has("s"))
                    || !typed
            }
            _ => marker_like,
        }
    };
    find(node, &wrong)
}

/// The path of the first value below `node` (depth first, in order) for which `matches` holds.
fn find(node: &Bound<'_, PyAny>, matches: &Matcher) -> Option<Vec<String>> {
    let children: Vec<(String, Bound<'_, PyAny>)> = if let Ok(d) = node.cast::<PyDict>() {
        d.iter().map(|(k, v)| (k.to_string(), v)).collect()
    } else if let Ok(l) = node.cast::<PyList>() {
        l.iter().enumerate().map(|(i, v)| (format!("[{i}]"), v)).collect()
    } else {
        return None;
    };
    children.into_iter().find_map(|(key, child)| {
        if matches(&child) {
            Some(vec![key])
        } else {
            find(&child, matches).map(|mut rest| {
                rest.insert(0, key);
                rest
            })
        }
    })
}

/// What a Python conversion error (`TypeError: must be real number, not str`) says is allowed.
fn allowed(reason: &str) -> String {
    if reason.contains("real number") {
        "it must be a number".into()
    } else if reason.contains("unsigned")
        || reason.contains("as an integer")
        || reason.contains("too big")
        || reason.contains("too large")
    {
        "it must be a whole number from 0 to 2⁶⁴ − 1".into()
    } else {
        reason.split_once("Error: ").map_or(reason, |(_, r)| r).into()
    }
}
