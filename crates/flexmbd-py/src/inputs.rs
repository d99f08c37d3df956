//! The inputs the system's methods take from Python: option dicts, names of choices, and states
//! and beam points as numpy arrays, each checked against the compiled system.

use crate::errors::{model_error, options_error};
use crate::system::CompiledSystem;
use flexmbd_core::geometry::BeamGeometry;
use flexmbd_core::model::SectionSpec;
use flexmbd_core::system::section_forces::Motion;
use flexmbd_core::system::Beam;
use numpy::{PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyString;
use std::borrow::Cow;

/// The choice `name` of `what` ("method", "curvature") as the core's enum, by its serde name;
/// `OptionsError` listing the names allowed otherwise.
pub fn choice<T: for<'de> serde::Deserialize<'de>>(what: &str, name: &str) -> PyResult<T> {
    Python::attach(|py| pythonize::depythonize(PyString::new(py, name).as_any()))
        .map_err(|e| options_error(format!("{what} '{name}': {e}")))
}

/// The options of kind `T` out of a dict; an `OptionsError` naming the problem otherwise.
pub fn options<T: for<'de> serde::Deserialize<'de>>(options: &Bound<'_, PyAny>) -> PyResult<T> {
    pythonize::depythonize(options).map_err(|e| options_error(format!("solver options: {e}")))
}

/// A contiguous view of a 2-d array, one row of `width` values (`what`: "coordinates",
/// "velocities", "multipliers", …) per state.
pub fn rows<'a>(states: &'a PyReadonlyArray2<'_, f64>, width: usize, what: &str) -> PyResult<Cow<'a, [f64]>> {
    let shape = states.as_array().dim();
    if shape.1 != width {
        return Err(options_error(format!(
            "{what}: {} values per row; the model has {width}",
            shape.1
        )));
    }
    Ok(match states.as_slice() {
        Ok(s) => Cow::Borrowed(s),
        Err(_) => Cow::Owned(states.as_array().iter().copied().collect()),
    })
}

/// States one after another as numpy arrays: q, q̇, q̈ (n, ndof), λ (n, ncon) and t (n,).
pub type MotionArrays<'py> = (
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray2<'py, f64>,
    PyReadonlyArray1<'py, f64>,
);

/// The rows of [`MotionArrays`], checked against the system.
pub struct MotionRows<'a> {
    q: Cow<'a, [f64]>,
    v: Cow<'a, [f64]>,
    a: Cow<'a, [f64]>,
    lambda: Cow<'a, [f64]>,
    t: Vec<f64>,
}

impl MotionRows<'_> {
    /// The states as the core reads them.
    pub fn motion(&self) -> Motion<'_> {
        Motion {
            q: &self.q,
            v: &self.v,
            a: &self.a,
            lambda: &self.lambda,
            t: &self.t,
        }
    }
}

impl CompiledSystem {
    /// The rows of `motion`; `OptionsError` unless they fit the system and one another.
    pub fn motion_rows<'a>(&self, motion: &'a MotionArrays<'_>) -> PyResult<MotionRows<'a>> {
        let (ndof, ncon) = (self.system.ndof, self.system.ncon);
        let rows = MotionRows {
            q: rows(&motion.0, ndof, "coordinates")?,
            v: rows(&motion.1, ndof, "velocities")?,
            a: rows(&motion.2, ndof, "accelerations")?,
            lambda: rows(&motion.3, ncon, "multipliers")?,
            t: motion.4.as_array().to_vec(),
        };
        if !rows.motion().fits(ndof, ncon) {
            return Err(options_error(format!(
                "{} times need as many rows of coordinates, velocities, accelerations and multipliers",
                rows.t.len()
            )));
        }
        Ok(rows)
    }

    /// Index of planar beam `name`; `ModelError` naming the beams otherwise.
    pub fn beam_index(&self, name: &str) -> PyResult<usize> {
        self.system.beams.iter().position(|b| b.name == name).ok_or_else(|| {
            if self.system.spatial_beams.iter().any(|b| b.name == name) {
                return model_error(format!(
                    "beam '{name}' is a spatial beam, whose nodes hold six coordinates: this planar quantity is not given for it"
                ));
            }
            self.no_beam(name)
        })
    }

    fn no_beam(&self, name: &str) -> PyErr {
        let planar = self.system.beams.iter().map(|b| b.name.as_str());
        let known: Vec<&str> = planar
            .chain(self.system.spatial_beams.iter().map(|b| b.name.as_str()))
            .collect();
        model_error(format!("no beam named '{name}'; beams are {known:?}"))
    }

    /// Beam `name`; `ModelError` naming the beams otherwise.
    pub fn beam(&self, name: &str) -> PyResult<&Beam> {
        Ok(&self.system.beams[self.beam_index(name)?])
    }

    /// Beam `name` of either dimension: its index among the model's beams, its mesh and its
    /// section; `ModelError` naming the beams otherwise.
    pub fn any_beam(&self, name: &str) -> PyResult<(usize, &BeamGeometry, &SectionSpec)> {
        let planar = self
            .system
            .beams
            .iter()
            .map(|b| (b.name.as_str(), &b.geometry, &b.section));
        let spatial = self
            .system
            .spatial_beams
            .iter()
            .map(|b| (b.name.as_str(), &b.geometry, &b.section));
        let found = planar.enumerate().chain(spatial.enumerate()).find(|(_, b)| b.0 == name);
        found.map(|(i, (_, g, s))| (i, g, s)).ok_or_else(|| self.no_beam(name))
    }

    /// The points (element, ξ) of beam `name` (mesh `geometry`), checked against its elements.
    pub fn points(
        name: &str,
        geometry: &BeamGeometry,
        element: &PyReadonlyArray1<'_, i64>,
        xi: &PyReadonlyArray1<'_, f64>,
    ) -> PyResult<Vec<(usize, f64)>> {
        let (element, xi) = (element.as_array(), xi.as_array());
        let n_el = geometry.elements() as i64;
        if element.len() != xi.len()
            || element.iter().any(|&e| !(0..n_el).contains(&e))
            || xi.iter().any(|x| !(0.0..=1.0).contains(x))
        {
            return Err(options_error(format!(
                "points must pair element numbers 0 … {} of beam '{name}' with ξ in [0, 1]",
                n_el - 1,
            )));
        }
        Ok(element.iter().zip(xi.iter()).map(|(&e, &x)| (e as usize, x)).collect())
    }
}
