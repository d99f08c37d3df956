//! `_core.System`: a model compiled once (validated, meshed, its sparsity pattern and element
//! matrices built) and then called with numpy arrays by the solvers and the post-processing.

use crate::callables::CallableError;
use crate::description::bound_spec;
use crate::errors::{self, options_error};
use crate::inputs::{choice, options, rows, MotionArrays};
use crate::{guarded, run};
use flexmbd_core::element::ancf_beam_2d::StressCurvature;
use flexmbd_core::model::Fibre;
use flexmbd_core::solver::{self, DynamicOptions, StaticOptions};
use flexmbd_core::system::section_forces::State;
use flexmbd_core::system::stress::StressMethod;
use flexmbd_core::system::System;
use flexmbd_core::Error;
use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayMethods, PyReadonlyArray1, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

/// Points of a beam as numpy arrays: element numbers and ξ.
type Points<'py> = (Bound<'py, PyArray1<i64>>, Bound<'py, PyArray1<f64>>);

/// A model (a dict of the core's model description, SI units) validated and assembled once.
#[pyclass(name = "System", module = "flexmbd._core", frozen)]
pub struct CompiledSystem {
    pub(crate) system: System,
    /// The first exception a Python callable time function raised.
    callable_error: CallableError,
}

impl CompiledSystem {
    /// The exception a callable time function raised since the last call, if any.
    pub(crate) fn raised(&self) -> Option<PyErr> {
        self.callable_error.lock().unwrap_or_else(|p| p.into_inner()).take()
    }
}

#[pymethods]
impl CompiledSystem {
    /// Validates and assembles `model` (the core's model description as a dict, SI units), whose
    /// `{"kind": "callable", "index": i}` time functions are `callables[i]`; `ModelError` naming
    /// the item and parameter otherwise.
    #[new]
    #[pyo3(signature = (model, callables=Vec::new()))]
    fn new(model: &Bound<'_, PyAny>, callables: Vec<Py<PyAny>>) -> PyResult<Self> {
        guarded("System", || {
            let (spec, callable_error) = bound_spec(model, callables)?;
            let system = System::new(&spec).map_err(|e| errors::from_core(&e))?;
            Ok(CompiledSystem { system, callable_error })
        })
    }

    /// Checks `model` (and its `callables`) as the constructor does, without assembling it:
    /// `ModelError` naming the item and parameter, None when it is valid.
    #[staticmethod]
    #[pyo3(signature = (model, callables=Vec::new()))]
    fn check(model: &Bound<'_, PyAny>, callables: Vec<Py<PyAny>>) -> PyResult<()> {
        guarded("System.check", || {
            let (spec, _) = bound_spec(model, callables)?;
            System::check(&spec).map_err(|e| errors::from_core(&e))
        })
    }

    /// Number of coordinates.
    #[getter]
    fn ndof(&self) -> usize {
        self.system.ndof
    }

    /// Number of constraint rows (Lagrange multipliers).
    #[getter]
    fn ncon(&self) -> usize {
        self.system.ncon
    }

    /// What each catenary's shape finding found: its name, droppers (name, x, contact_height,
    /// rest_length, length [m], force [N]), supports (x [m], steady_arm_force, messenger_force
    /// [N]) and height_error [m].
    #[getter]
    fn catenaries<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        Ok(pythonize::pythonize(py, &self.system.catenaries)?)
    }

    /// Stored entries of the iteration matrix.
    #[getter]
    fn nnz(&self) -> usize {
        self.system.pattern.nnz()
    }

    /// Initial coordinates q₀.
    #[getter]
    fn q0<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        PyArray1::from_slice(py, &self.system.q0)
    }

    /// Space dimensions of the model: 2 (planar) or 3 (spatial).
    #[getter]
    fn dimension(&self) -> u8 {
        self.system.dimension
    }

    /// The components of each joint's reaction and their SI units: (Fx, Fy, Mz) planar, (Fx, Fy,
    /// Fz, Mx, My, Mz) spatial.
    #[getter]
    fn reaction_components(&self) -> Vec<(&'static str, &'static str)> {
        self.system.reaction_components().to_vec()
    }

    /// Names of the joints in the order of their reactions (corner welds `beam:cornerK` first).
    #[getter]
    fn joints(&self) -> Vec<String> {
        self.system.constraints.iter().map(|c| c.name.clone()).collect()
    }

    /// Names of the contacts in the order of their resultants.
    #[getter]
    fn contacts(&self) -> Vec<String> {
        let planar = self.system.contacts.iter().map(|c| c.name.clone());
        planar
            .chain(self.system.spatial_contacts.iter().map(|c| c.name.clone()))
            .collect()
    }

    /// Every sensor column: (column name, sensor name, quantity type, SI unit).
    #[getter]
    fn sensor_columns(&self) -> Vec<(String, String, &'static str, &'static str)> {
        self.system
            .sensors
            .iter()
            .flat_map(|s| {
                s.columns
                    .iter()
                    .zip(&s.units)
                    .map(|(c, &u)| (c.clone(), s.name.clone(), s.quantity, u))
            })
            .collect()
    }

    /// First coordinate (x) of each rigid body, by name; (x, y, θ) follow in a planar model,
    /// (x, y, z, p₀, p₁, p₂, p₃) (Euler parameters) in a spatial one.
    #[getter]
    fn rigid_bodies<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for r in &self.system.rigid_bodies {
            d.set_item(&r.name, r.first_dof)?;
        }
        for r in &self.system.spatial_bodies {
            d.set_item(&r.name, r.first_dof)?;
        }
        Ok(d)
    }

    /// First coordinate of each node of a beam, each holding x, y [m], ∂x/∂s, ∂y/∂s (a spatial
    /// beam's x, y, z, ∂x/∂s, ∂y/∂s, ∂z/∂s): with `distinct`, the nodes numbered along the beam
    /// (0 … elements; at a corner, the node of the segment before it), else every segment's nodes
    /// (a corner's twice).
    #[pyo3(signature = (beam, distinct=true))]
    fn node_dofs<'py>(&self, py: Python<'py>, beam: &str, distinct: bool) -> PyResult<Bound<'py, PyArray1<i64>>> {
        let (index, geometry, _) = self.any_beam(beam)?;
        let (first, per_node) = match self.system.dimension {
            3 => (self.system.spatial_beams[index].first_dof, 6),
            _ => (self.system.beams[index].first_dof, 4),
        };
        let nodes = if distinct {
            geometry.distinct_nodes()
        } else {
            (0..geometry.nodes()).collect()
        };
        let dofs: Vec<i64> = nodes.into_iter().map(|n| (first + per_node * n) as i64).collect();
        Ok(dofs.into_pyarray(py))
    }

    /// `per_element` equally spaced points of every element of a beam, both ends included:
    /// (element, ξ, arc length s [m]).
    #[allow(clippy::type_complexity)]
    fn grid<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        per_element: usize,
    ) -> PyResult<(
        Bound<'py, PyArray1<i64>>,
        Bound<'py, PyArray1<f64>>,
        Bound<'py, PyArray1<f64>>,
    )> {
        if per_element < 2 {
            return Err(options_error(
                "points_per_element must be at least 2 (both element ends)",
            ));
        }
        let (_, geometry, _) = self.any_beam(beam)?;
        let points = geometry.grid(per_element);
        let arcs: Vec<f64> = points.iter().map(|&(e, x)| geometry.arc_length(e, x)).collect();
        Ok((
            points.iter().map(|p| p.0 as i64).collect::<Vec<_>>().into_pyarray(py),
            points.iter().map(|p| p.1).collect::<Vec<_>>().into_pyarray(py),
            arcs.into_pyarray(py),
        ))
    }

    /// (element, ξ) of the points at reference arc lengths s [m] of a beam; `ModelError` for a
    /// point outside it.
    fn locate<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        arc_lengths: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Points<'py>> {
        let (_, geometry, _) = self.any_beam(beam)?;
        let points = arc_lengths
            .as_array()
            .iter()
            .map(|&s| geometry.locate_for(beam, "arc_length", s))
            .collect::<Result<Vec<_>, Error>>()
            .map_err(|e| errors::from_core(&e))?;
        Ok((
            points.iter().map(|p| p.0 as i64).collect::<Vec<_>>().into_pyarray(py),
            points.iter().map(|p| p.1).collect::<Vec<_>>().into_pyarray(py),
        ))
    }

    /// Reference arc lengths s [m] of the points (element, ξ) of a beam.
    fn arc_lengths<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        element: PyReadonlyArray1<'py, i64>,
        xi: PyReadonlyArray1<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray1<f64>>> {
        let (_, geometry, _) = self.any_beam(beam)?;
        let points = Self::points(beam, geometry, &element, &xi)?;
        Ok(points
            .iter()
            .map(|&(e, x)| geometry.arc_length(e, x))
            .collect::<Vec<_>>()
            .into_pyarray(py))
    }

    /// Centre-line positions r(ξ) [m] of a beam at the points (element, ξ) for every row of
    /// `states`: (n_states, n_points, 2), in a spatial model (n_states, n_points, 3).
    fn centre_line<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        element: PyReadonlyArray1<'py, i64>,
        xi: PyReadonlyArray1<'py, f64>,
        states: PyReadonlyArray2<'py, f64>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let (bi, geometry, _) = self.any_beam(beam)?;
        let points = Self::points(beam, geometry, &element, &xi)?;
        let q = rows(&states, self.system.ndof, "coordinates")?;
        let n_states = q.len() / self.system.ndof.max(1);
        let width = usize::from(self.system.dimension);
        let mut out = Vec::with_capacity(n_states * points.len() * width);
        for q in q.chunks_exact(self.system.ndof) {
            for &p in &points {
                match width {
                    3 => out.extend_from_slice(self.system.spatial_beams[bi].point(p).position(q).as_slice()),
                    _ => out.extend_from_slice(self.system.beams[bi].position(p, q).as_slice()),
                }
            }
        }
        out.into_pyarray(py).reshape([n_states, points.len(), width])
    }

    /// Section quantities and fibre stresses of a beam at the points (element, ξ) and `fibres`
    /// (each y [m], "top", "bottom", "largest", or on a spatial beam [y, z] [m] or {"angle": φ
    /// [rad]}) for every state of `motion` (q, q̇, q̈, λ, t); `method` is "equilibrium" or
    /// "curvature" (N = EAε, M = EIκ), `curvature` "geometric" ((r′ × r″)/|r′|³) or "small_strain"
    /// (Eq. 17). Arrays (n_states, n_points) and (n_states, n_points, n_fibres), "curvature_y" and
    /// "bending_moment_y" of a spatial beam, and "fibres": each fibre's y [m] (planar) or (y, z)
    /// (spatial), NaN for the largest.
    #[allow(clippy::too_many_arguments)]
    fn section<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        element: PyReadonlyArray1<'py, i64>,
        xi: PyReadonlyArray1<'py, f64>,
        fibres: Vec<Bound<'py, PyAny>>,
        motion: MotionArrays<'py>,
        method: &str,
        curvature: &str,
    ) -> PyResult<Bound<'py, PyDict>> {
        guarded("section", || {
            let method: StressMethod = choice("method", method)?;
            let curvature: StressCurvature = choice("curvature", curvature)?;
            let (bi, geometry, _) = self.any_beam(beam)?;
            let points = Self::points(beam, geometry, &element, &xi)?;
            let fibres = fibres
                .iter()
                .enumerate()
                .map(|(i, f)| {
                    let fibre: Fibre =
                        pythonize::depythonize(f).map_err(|e| options_error(format!("fibres[{i}]: {e}")))?;
                    self.system
                        .fibre_point(bi, &format!("fibres[{i}]"), fibre)
                        .map_err(|e| errors::from_core(&e))
                })
                .collect::<PyResult<Vec<_>>>()?;
            let rows = self.motion_rows(&motion)?;
            let motion = rows.motion();
            let t = py.detach(|| {
                self.system
                    .beam_stress(bi, &points, &fibres, &motion, method, curvature)
            });
            let (s, p, f) = (t.states, t.points, t.fibres);
            let d = PyDict::new(py);
            let spatial = self.system.dimension == 3;
            let mut per_point = vec![
                ("strain", t.strain),
                ("curvature", t.curvature),
                ("axial_force", t.axial_force),
                ("bending_moment", t.bending_moment),
            ];
            if spatial {
                per_point.extend([("curvature_y", t.curvature_y), ("bending_moment_y", t.bending_moment_y)]);
            }
            for (key, values) in per_point {
                d.set_item(key, values.into_pyarray(py).reshape([s, p])?)?;
            }
            d.set_item("stress", t.stress.into_pyarray(py).reshape([s, p, f])?)?;
            d.set_item("bending_stress", t.bending_stress.into_pyarray(py).reshape([s, p, f])?)?;
            let at = |k: usize| fibres.iter().map(move |x| x.map_or(f64::NAN, |p| p[k]));
            if spatial {
                let yz: Vec<f64> = fibres.iter().flat_map(|x| x.unwrap_or([f64::NAN; 2])).collect();
                d.set_item("fibres", yz.into_pyarray(py).reshape([f, 2])?)?;
            } else {
                d.set_item("fibres", at(0).collect::<Vec<_>>().into_pyarray(py))?;
            }
            Ok(d)
        })
    }

    /// Section forces from equilibrium of a beam at the points (element, ξ) for every state of
    /// `motion` (q, q̇, q̈, λ, t): arrays (n_states, n_points) under "axial_force" N [N],
    /// "shear_force" Q_y [N] and "bending_moment" M_z [N·m], and of a spatial beam also
    /// "shear_force_z" Q_z [N], "bending_moment_y" M_y and "torque" M_t [N·m], in the section's
    /// frame (t, y, z).
    fn section_forces<'py>(
        &self,
        py: Python<'py>,
        beam: &str,
        element: PyReadonlyArray1<'py, i64>,
        xi: PyReadonlyArray1<'py, f64>,
        motion: MotionArrays<'py>,
    ) -> PyResult<Bound<'py, PyDict>> {
        guarded("section_forces", || {
            let (bi, geometry, _) = self.any_beam(beam)?;
            let points = Self::points(beam, geometry, &element, &xi)?;
            let rows = self.motion_rows(&motion)?;
            let motion = rows.motion();
            let (ndof, ncon, n) = (self.system.ndof, self.system.ncon, motion.t.len());
            let spatial = self.system.dimension == 3;
            let mut out: [Vec<f64>; 6] = Default::default();
            py.detach(|| {
                for k in 0..n {
                    let state = motion.state(k, ndof, ncon);
                    for f in self.system.section_forces(bi, &points, &state) {
                        for (column, value) in out
                            .iter_mut()
                            .zip([f.axial, f.shear, f.moment, f.shear_z, f.moment_y, f.torque])
                        {
                            column.push(value);
                        }
                    }
                }
            });
            let d = PyDict::new(py);
            let p = points.len();
            let keys = [
                "axial_force",
                "shear_force",
                "bending_moment",
                "shear_force_z",
                "bending_moment_y",
                "torque",
            ];
            for (key, values) in keys.into_iter().zip(out).take(if spatial { 6 } else { 3 }) {
                d.set_item(key, values.into_pyarray(py).reshape([n, p])?)?;
            }
            Ok(d)
        })
    }

    /// Static equilibrium: dict with `coordinates`, `multipliers`, `reactions` (n_joints, 3 or 6),
    /// `load_increments`, `newton_iterations`, `contacts` (n_contacts, 4: gap [m], normal and
    /// friction force [N], arc length [m]), `sensors` (every sensor column at the equilibrium)
    /// and `warnings`.
    fn solve_static<'py>(&self, py: Python<'py>, options: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyDict>> {
        guarded("solve_static", || {
            let opts: StaticOptions = self::options(options)?;
            let sol = py.detach(|| solver::solve_static(&self.system, &opts));
            let sol = match (sol, self.raised()) {
                (Err(_), Some(raised)) => return Err(raised),
                (sol, _) => sol.map_err(|e| errors::from_core(&e))?,
            };
            let mut reactions = Vec::new();
            self.system
                .reactions(&sol.coordinates, opts.time, &sol.multipliers, &mut reactions);
            let d = PyDict::new(py);
            d.set_item(
                "reactions",
                reactions
                    .into_pyarray(py)
                    .reshape([self.system.constraints.len(), self.system.reaction_width()])?,
            )?;
            d.set_item("load_increments", sol.load_increments)?;
            d.set_item("time", opts.time)?;
            d.set_item("newton_iterations", sol.newton_iterations)?;
            let zeros = vec![0.0; self.system.ndof];
            let contacts: Vec<f64> = self
                .system
                .contact_resultants(&sol.coordinates, &zeros)
                .iter()
                .flat_map(|r| [r.gap, r.normal, r.friction, r.arc_length])
                .collect();
            let n = contacts.len() / 4;
            d.set_item("contacts", contacts.into_pyarray(py).reshape([n, 4])?)?;
            let mut sensors = Vec::with_capacity(self.system.sensor_width());
            let state = State {
                q: &sol.coordinates,
                v: &zeros,
                a: &zeros,
                lambda: &sol.multipliers,
                t: opts.time,
            };
            self.system
                .record_sensors(&state, &vec![true; self.system.sensors.len()], &mut sensors);
            d.set_item("sensors", sensors.into_pyarray(py))?;
            d.set_item("warnings", sol.warnings)?;
            d.set_item("coordinates", sol.coordinates.into_pyarray(py))?;
            d.set_item("multipliers", sol.multipliers.into_pyarray(py))?;
            Ok(d)
        })
    }

    /// Modal analysis about (q, λ): dict with `frequencies` [Hz], `angular_frequencies` [rad/s],
    /// mass-normalized `mode_shapes` (n_modes, ndof) and `damping_ratios` ζ.
    fn modal<'py>(
        &self,
        py: Python<'py>,
        coordinates: PyReadonlyArray1<'py, f64>,
        multipliers: PyReadonlyArray1<'py, f64>,
        n_modes: i64,
    ) -> PyResult<Bound<'py, PyDict>> {
        guarded("modal", || {
            let n_modes = usize::try_from(n_modes).map_err(|_| {
                let e =
                    flexmbd_core::Error::options("n_modes", format!("{n_modes} requested; ask for at least one mode"));
                errors::from_core(&e)
            })?;
            let (q, lam) = (coordinates.as_array().to_vec(), multipliers.as_array().to_vec());
            if q.len() != self.system.ndof || lam.len() != self.system.ncon {
                return Err(options_error(format!(
                    "modal: {} coordinates and {} multipliers given; the model has {} and {}",
                    q.len(),
                    lam.len(),
                    self.system.ndof,
                    self.system.ncon
                )));
            }
            let m = py
                .detach(|| solver::modal_analysis(&self.system, &q, &lam, n_modes))
                .map_err(|e| errors::from_core(&e))?;
            let shapes = Array2::from_shape_vec((m.frequencies.len(), self.system.ndof), m.mode_shapes.concat())
                .map_err(|e| errors::internal_error(e.to_string()))?;
            let d = PyDict::new(py);
            d.set_item("frequencies", m.frequencies.into_pyarray(py))?;
            d.set_item("angular_frequencies", m.angular_frequencies.into_pyarray(py))?;
            d.set_item("mode_shapes", PyArray2::from_owned_array(py, shapes))?;
            d.set_item("damping_ratios", m.damping_ratios.into_pyarray(py))?;
            Ok(d)
        })
    }

    /// Checks that a simulation with these options (a dict, SI units) can run: the options'
    /// ranges and the memory for the outputs.
    fn check_run(&self, options: &Bound<'_, PyAny>) -> PyResult<()> {
        guarded("check_run", || {
            let opts: DynamicOptions = self::options(options)?;
            solver::check_run(&self.system, &opts).map_err(|e| errors::from_core(&e))
        })
    }

    /// Time integration with generalized-α. Returns (results, error): the results up to the last
    /// converged output in every case, and None or the exception the run ended with. About every
    /// 0.2 s of wall time the run checks for Ctrl-C, calls `progress(t)` if given, and passes the
    /// outputs added since the last call to `on_outputs(dict)` if given (the keys of the results).
    /// With `start` (coordinates, one per degree of freedom) the run starts there at `start_time`
    /// [s], with `start_velocities` (at rest if None), and runs on to t_end.
    #[pyo3(signature = (options, progress=None, on_outputs=None, start=None, start_time=0.0, start_velocities=None))]
    #[allow(clippy::too_many_arguments)]
    fn simulate<'py>(
        &self,
        py: Python<'py>,
        options: &Bound<'py, PyAny>,
        progress: Option<Py<PyAny>>,
        on_outputs: Option<Py<PyAny>>,
        start: Option<PyReadonlyArray1<'py, f64>>,
        start_time: f64,
        start_velocities: Option<PyReadonlyArray1<'py, f64>>,
    ) -> PyResult<(Bound<'py, PyDict>, Option<PyErr>)> {
        guarded("simulate", || {
            let opts: DynamicOptions = self::options(options)?;
            let q: Option<Vec<f64>> = start.map(|q| q.as_array().to_vec());
            let v: Option<Vec<f64>> = start_velocities.map(|v| v.as_array().to_vec());
            let start = q.as_deref().map(|coordinates| solver::Start {
                time: start_time,
                coordinates,
                velocities: v.as_deref(),
            });
            run::simulate(py, self, &opts, start.as_ref(), progress, on_outputs)
        })
    }
}
