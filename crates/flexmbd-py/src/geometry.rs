//! `_core.BeamGeometry`: a beam's path meshed as the core meshes it, so a model can check a
//! beam point when it is declared.

use crate::errors;
use flexmbd_core::geometry::BeamGeometry as Geometry;
use flexmbd_core::model::BeamSpec;
use flexmbd_core::system::spatial_beam::BeamPath;
use pyo3::prelude::*;

/// The geometry of a beam: segments, corners and the map from arc length to element, and in a
/// spatial model the path it starts along.
#[pyclass(name = "BeamGeometry", module = "flexmbd._core", frozen)]
pub struct BeamGeometry {
    geometry: Geometry,
    path: Option<BeamPath>,
}

#[pymethods]
impl BeamGeometry {
    /// Meshes the path of `beam`, a beam's description in the core's terms (SI units), as the core
    /// does in a model of `dimension` (2 or 3); `ModelError` naming the beam and the parameter
    /// otherwise.
    #[new]
    #[pyo3(signature = (beam, dimension=2))]
    fn new(beam: &Bound<'_, PyAny>, dimension: u8) -> PyResult<Self> {
        let spec: BeamSpec =
            pythonize::depythonize(beam).map_err(|e| errors::model_error(format!("not a beam's description: {e}")))?;
        if dimension == 3 {
            let path = BeamPath::new(&spec).map_err(|e| errors::from_core(&e))?;
            return Ok(BeamGeometry {
                geometry: path.geometry.clone(),
                path: Some(path),
            });
        }
        let geometry = Geometry::new(&spec.name, &spec.points, &spec.elements)
            .and_then(|g| g.stress_free_coordinates(&spec.reference_shape).map(|_| g))
            .map_err(|e| errors::from_core(&e))?;
        Ok(BeamGeometry { geometry, path: None })
    }

    /// Reference length [m].
    #[getter]
    fn length(&self) -> f64 {
        self.geometry.length()
    }

    /// Number of elements.
    #[getter]
    fn elements(&self) -> usize {
        self.geometry.elements()
    }

    /// The segments (straight lines, arcs, smooth curves): (start arc length [m], length [m],
    /// elements).
    #[getter]
    fn segments(&self) -> Vec<(f64, f64, usize)> {
        self.geometry
            .segments
            .iter()
            .map(|s| (s.start_arc_length, s.length, s.elements))
            .collect()
    }

    /// (element, ξ) of the point at arc length s [m]; `ModelError` naming `item` and `parameter`
    /// when it lies outside the beam.
    fn locate(&self, item: &str, parameter: &str, arc_length: f64) -> PyResult<(usize, f64)> {
        self.geometry
            .locate_for(item, parameter, arc_length)
            .map_err(|e| errors::from_core(&e))
    }

    /// Start position (x, y) [m], in a spatial model (x, y, z), of the point at arc length s [m];
    /// `ModelError` when it lies outside the beam.
    fn position(&self, arc_length: f64) -> PyResult<Vec<f64>> {
        let (element, xi) = self.locate(&self.geometry.name, "arc_length", arc_length)?;
        if let Some(path) = &self.path {
            return Ok(path.at(arc_length).0.as_slice().to_vec());
        }
        let (p, _) = self.geometry.pose(element, xi);
        Ok(vec![p.x, p.y])
    }

    /// Arc length [m] of the point ξ of element `element`.
    fn arc_length(&self, element: usize, xi: f64) -> PyResult<f64> {
        if element >= self.geometry.elements() || !(0.0..=1.0).contains(&xi) {
            return Err(errors::options_error(format!(
                "element {element} must be in 0 … {} and ξ = {xi} in [0, 1]",
                self.geometry.elements() - 1
            )));
        }
        Ok(self.geometry.arc_length(element, xi))
    }
}
