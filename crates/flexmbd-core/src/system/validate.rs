//! Validation of a [`ModelSpec`] and construction of the system's parts from it. Every error
//! names the item and the parameter, the value found and what is allowed.

use super::constraint::{Constraint, ConstraintKind};
use super::force::{Load, LoadKind, PointForce, Spring, SpringKind};
use super::marker::Marker;
use super::{Beam, RigidBody, Sensor, SensorKind};
use crate::element::ancf_beam_2d::{AncfBeam2d, BeamProperties, HermiteShape};
use crate::error::{Error, Result};
use crate::geometry::BeamGeometry;
use crate::math::{cross, Vec2, Vec8};
use crate::model::{
    BodyCoordinate, CoordinateSpec, JointSpec, LoadSpec, MarkerSpec, ModelSpec, NodeCoordinate, SensorQuantity,
    SpringSpec,
};
use std::collections::HashSet;

pub(super) struct Parts {
    pub beams: Vec<Beam>,
    pub rigid_bodies: Vec<RigidBody>,
    pub constraints: Vec<Constraint>,
    pub loads: Vec<Load>,
    pub springs: Vec<Spring>,
    pub sensors: Vec<Sensor>,
    pub gravity: Vec2,
    pub q0: Vec<f64>,
    pub v0: Vec<f64>,
}

fn finite(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number"),
        ))
    }
}

fn positive(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number > 0"),
        ))
    }
}

fn non_negative(item: &str, parameter: &str, v: f64) -> Result<f64> {
    if v.is_finite() && v >= 0.0 {
        Ok(v)
    } else {
        Err(Error::model(
            item,
            parameter,
            format!("{v} is not allowed; it must be a finite number ≥ 0"),
        ))
    }
}

fn unique<'a>(kind: &str, names: impl Iterator<Item = &'a str>) -> Result<()> {
    let mut seen = HashSet::new();
    for n in names {
        if n.trim().is_empty() {
            return Err(Error::model(kind, "name", "an empty name is not allowed"));
        }
        if !seen.insert(n) {
            return Err(Error::model(
                n,
                "name",
                format!("two {kind} are named '{n}'; names must be unique"),
            ));
        }
    }
    Ok(())
}

struct Builder<'a> {
    spec: &'a ModelSpec,
    beams: Vec<Beam>,
    rigid_bodies: Vec<RigidBody>,
    q0: Vec<f64>,
    v0: Vec<f64>,
    /// Tolerance for "coincident" joint points [m].
    position_tolerance: f64,
}

impl Builder<'_> {
    fn beam(&mut self, b: &crate::model::BeamSpec) -> Result<()> {
        let item = b.name.as_str();
        let geometry = BeamGeometry::new(item, &b.points, b.elements)?;
        let e = positive(item, "youngs_modulus", b.youngs_modulus)?;
        let rho = positive(item, "density", b.density)?;
        let a = positive(item, "area", b.area)?;
        let i2 = positive(item, "second_moment", b.second_moment)?;
        let beta = non_negative(item, "damping_beta", b.damping_beta)?;
        for (field, n) in [
            ("integration.axial_points", b.integration.axial_points),
            ("integration.bending_points", b.integration.bending_points),
        ] {
            if !(1..=5).contains(&n) {
                return Err(Error::model(
                    item,
                    field,
                    format!("{n} is not allowed; use 1 to 5 Gauss points"),
                ));
            }
        }
        let props = BeamProperties {
            axial_stiffness: e * a,
            bending_stiffness: e * i2,
            mass_per_length: rho * a,
            damping_beta: beta,
        };
        let first_dof = self.q0.len();
        let nodes = geometry.reference_nodes();
        for n in &nodes {
            self.q0.extend_from_slice(n);
        }
        self.v0.resize(self.q0.len(), 0.0);
        let (elements, element_dofs) = (0..geometry.elements())
            .map(|el| {
                let [n0, n1] = geometry.element_nodes(el);
                let reference = Vec8::from_iterator(nodes[n0].iter().chain(&nodes[n1]).copied());
                let element = AncfBeam2d::new(
                    geometry.element_length(el),
                    props,
                    b.axial_strain,
                    b.curvature,
                    b.integration,
                    &reference,
                );
                let dofs: [usize; 8] = core::array::from_fn(|k| first_dof + 4 * if k < 4 { n0 } else { n1 } + k % 4);
                (element, dofs)
            })
            .unzip();
        self.beams.push(Beam {
            name: b.name.clone(),
            geometry,
            elements,
            element_dofs,
            first_dof,
            youngs_modulus: e,
            area: a,
            second_moment: i2,
        });
        Ok(())
    }

    fn rigid_body(&mut self, r: &crate::model::RigidBodySpec) -> Result<()> {
        let item = r.name.as_str();
        let mass = positive(item, "mass", r.mass)?;
        let inertia = positive(item, "inertia", r.inertia)?;
        for (k, v) in r.position.iter().enumerate() {
            finite(item, &format!("position[{k}]"), *v)?;
        }
        finite(item, "angle", r.angle)?;
        for (k, v) in r.velocity.iter().enumerate() {
            finite(item, &format!("velocity[{k}]"), *v)?;
        }
        let first_dof = self.q0.len();
        self.q0.extend_from_slice(&[r.position[0], r.position[1], r.angle]);
        self.v0.extend_from_slice(&r.velocity);
        self.rigid_bodies.push(RigidBody {
            name: r.name.clone(),
            first_dof,
            mass,
            inertia,
        });
        Ok(())
    }

    fn beam_index(&self, item: &str, parameter: &str, name: &str) -> Result<usize> {
        self.beams.iter().position(|b| b.name == name).ok_or_else(|| {
            let known: Vec<&str> = self.beams.iter().map(|b| b.name.as_str()).collect();
            Error::model(item, parameter, format!("no beam named '{name}'; beams are {known:?}"))
        })
    }

    fn body_index(&self, item: &str, parameter: &str, name: &str) -> Result<usize> {
        self.rigid_bodies.iter().position(|b| b.name == name).ok_or_else(|| {
            let known: Vec<&str> = self.rigid_bodies.iter().map(|b| b.name.as_str()).collect();
            Error::model(
                item,
                parameter,
                format!("no rigid body named '{name}'; rigid bodies are {known:?}"),
            )
        })
    }

    fn locate(&self, item: &str, parameter: &str, beam: usize, s: f64) -> Result<(usize, f64)> {
        self.beams[beam].geometry.locate_for(item, parameter, s)
    }

    fn marker(&self, item: &str, parameter: &str, m: &MarkerSpec) -> Result<Marker> {
        match m {
            MarkerSpec::Ground { position, angle } => Ok(Marker::Ground {
                position: Vec2::new(
                    finite(item, &format!("{parameter}.position[0]"), position[0])?,
                    finite(item, &format!("{parameter}.position[1]"), position[1])?,
                ),
                angle: finite(item, &format!("{parameter}.angle"), *angle)?,
            }),
            MarkerSpec::Body { body, local, angle } => {
                let b = &self.rigid_bodies[self.body_index(item, &format!("{parameter}.body"), body)?];
                Ok(Marker::Rigid {
                    dofs: [b.first_dof, b.first_dof + 1, b.first_dof + 2],
                    local: Vec2::new(
                        finite(item, &format!("{parameter}.local[0]"), local[0])?,
                        finite(item, &format!("{parameter}.local[1]"), local[1])?,
                    ),
                    angle: finite(item, &format!("{parameter}.angle"), *angle)?,
                })
            }
            MarkerSpec::Beam { beam, arc_length } => {
                let bi = self.beam_index(item, &format!("{parameter}.beam"), beam)?;
                let point = self.locate(item, &format!("{parameter}.arc_length"), bi, *arc_length)?;
                self.beam_point(item, parameter, bi, point)
            }
        }
    }

    /// The marker at the point (element, ξ) of beam `beam`; its direction is the beam's tangent.
    fn beam_point(&self, item: &str, parameter: &str, beam: usize, (el, xi): (usize, f64)) -> Result<Marker> {
        let b = &self.beams[beam];
        let shape = HermiteShape::at(xi, b.elements[el].length);
        let d0 = shape.slope(&b.element_coordinates(el, &self.q0));
        if d0.norm() == 0.0 {
            return Err(Error::model(
                item,
                parameter,
                "the beam's initial slope at this point is zero",
            ));
        }
        Ok(Marker::Beam {
            dofs: b.element_dofs[el],
            shape,
            reference_direction: d0.normalize(),
            reference_angle: d0.y.atan2(d0.x),
        })
    }

    /// The welds that keep the corners of beam `beam`: the end of each segment to the start of
    /// the next, named `beam:cornerK` (K = 1, 2, … along the beam).
    fn corners(&self, beam: usize, row: &mut usize) -> Result<Vec<Constraint>> {
        let b = &self.beams[beam];
        let mut out = Vec::new();
        for (k, w) in b.geometry.segments.windows(2).enumerate() {
            let name = format!("{}:corner{}", b.name, k + 1);
            let a = self.beam_point(&name, "a", beam, (w[0].first_element + w[0].elements - 1, 1.0))?;
            let c = self.beam_point(&name, "b", beam, (w[1].first_element, 0.0))?;
            let relative_angle = self.relative_angle(&a, &c);
            let dofs = a.dofs().iter().chain(c.dofs()).copied().collect();
            out.push(Constraint {
                name,
                kind: ConstraintKind::Fixed {
                    a,
                    b: c,
                    relative_angle,
                },
                row: *row,
                dofs,
            });
            *row += 3;
        }
        Ok(out)
    }

    /// A ground marker where marker `m` is initially: its point and, for a clamp, its direction.
    fn ground_at(&self, m: &Marker) -> Marker {
        let k = m.kinematics(&self.q0);
        Marker::Ground {
            position: k.position,
            angle: k.direction.y.atan2(k.direction.x),
        }
    }

    fn coincident(&self, item: &str, a: &Marker, b: &Marker) -> Result<()> {
        let (pa, pb) = (a.kinematics(&self.q0).position, b.kinematics(&self.q0).position);
        let gap = (pa - pb).norm();
        if gap > self.position_tolerance {
            return Err(Error::model(
                item,
                "b",
                format!(
                    "the joint's points are {gap:.3e} m apart in the initial configuration (a at ({:.6}, {:.6}), b at ({:.6}, {:.6})); they must coincide",
                    pa.x, pa.y, pb.x, pb.y
                ),
            ));
        }
        Ok(())
    }

    /// A driver must start where the coordinate is: q_i(0) = f(0), within the joint tolerance for
    /// positions and 1e-9 (relative to 1) for angles and slopes, as joints must coincide.
    fn starts_on_driver(&self, item: &str, dof: usize, c: &CoordinateSpec, f0: f64) -> Result<()> {
        let positional = matches!(
            c,
            CoordinateSpec::Body {
                coordinate: BodyCoordinate::X | BodyCoordinate::Y,
                ..
            } | CoordinateSpec::BeamNode {
                coordinate: NodeCoordinate::X | NodeCoordinate::Y,
                ..
            }
        );
        let (tolerance, unit) = if positional {
            (self.position_tolerance, "m")
        } else {
            (1e-9 * self.q0[dof].abs().max(1.0), "(rad or slope)")
        };
        let q = self.q0[dof];
        if (q - f0).abs() > tolerance {
            return Err(Error::model(
                item,
                "function",
                format!(
                    "the prescribed value at t = 0 is {f0:.6} but the coordinate starts at {q:.6}, {:.3e} {unit} away; the driver must start from the initial configuration (shift the function or the body)",
                    (q - f0).abs()
                ),
            ));
        }
        Ok(())
    }

    fn relative_angle(&self, a: &Marker, b: &Marker) -> f64 {
        let (da, db) = (a.kinematics(&self.q0).direction, b.kinematics(&self.q0).direction);
        cross(db, da).atan2(db.dot(&da))
    }

    fn coordinate(&self, item: &str, c: &CoordinateSpec) -> Result<usize> {
        match c {
            CoordinateSpec::Body { body, coordinate } => {
                let b = &self.rigid_bodies[self.body_index(item, "coordinate.body", body)?];
                Ok(b.first_dof
                    + match coordinate {
                        BodyCoordinate::X => 0,
                        BodyCoordinate::Y => 1,
                        BodyCoordinate::Theta => 2,
                    })
            }
            CoordinateSpec::BeamNode { beam, node, coordinate } => {
                let b = &self.beams[self.beam_index(item, "coordinate.beam", beam)?];
                let nodes = b.geometry.distinct_nodes();
                let n_nodes = nodes.len();
                if *node >= n_nodes {
                    return Err(Error::model(
                        item,
                        "coordinate.node",
                        format!(
                            "node {node} does not exist; beam '{beam}' has nodes 0 to {}",
                            n_nodes - 1
                        ),
                    ));
                }
                Ok(b.first_dof
                    + 4 * nodes[*node]
                    + match coordinate {
                        NodeCoordinate::X => 0,
                        NodeCoordinate::Y => 1,
                        NodeCoordinate::SlopeX => 2,
                        NodeCoordinate::SlopeY => 3,
                    })
            }
        }
    }

    fn joint(&self, j: &JointSpec, row: usize) -> Result<Constraint> {
        let item = j.name();
        let pair = |a: &MarkerSpec, b: &MarkerSpec| -> Result<(Marker, Marker)> {
            let (ma, mb) = (self.marker(item, "a", a)?, self.marker(item, "b", b)?);
            if ma.dofs().is_empty() && mb.dofs().is_empty() {
                return Err(Error::model(
                    item,
                    "a",
                    "both markers are on the ground; a joint needs at least one moving body",
                ));
            }
            Ok((ma, mb))
        };
        let kind = match j {
            JointSpec::Revolute { a, b, .. } => {
                let (a, b) = pair(a, b)?;
                self.coincident(item, &a, &b)?;
                ConstraintKind::Revolute { a, b }
            }
            JointSpec::Fixed { a, b, .. } => {
                let (a, b) = pair(a, b)?;
                self.coincident(item, &a, &b)?;
                let relative_angle = self.relative_angle(&a, &b);
                ConstraintKind::Fixed { a, b, relative_angle }
            }
            JointSpec::Clamp { marker, .. } | JointSpec::PinToGround { marker, .. } => {
                let a = self.marker(item, "marker", marker)?;
                if a.dofs().is_empty() {
                    return Err(Error::model(
                        item,
                        "marker",
                        "the marker is on the ground already; a joint needs at least one moving body",
                    ));
                }
                let b = self.ground_at(&a);
                if matches!(j, JointSpec::Clamp { .. }) {
                    let relative_angle = self.relative_angle(&a, &b);
                    ConstraintKind::Fixed { a, b, relative_angle }
                } else {
                    ConstraintKind::Revolute { a, b }
                }
            }
            JointSpec::Prismatic { a, b, axis_angle, .. } => {
                let (ma, mb) = pair(a, b)?;
                for (field, m) in [("a", &ma), ("b", &mb)] {
                    if matches!(m, Marker::Beam { .. }) {
                        return Err(Error::model(
                            item,
                            field,
                            "a prismatic joint connects rigid bodies or the ground, not beam points",
                        ));
                    }
                }
                let axis_angle = finite(item, "axis_angle", *axis_angle)?;
                let (ka, kb) = (ma.kinematics(&self.q0), mb.kinematics(&self.q0));
                let axis = crate::math::rotate(axis_angle, ka.direction);
                let offset = cross(axis, kb.position - ka.position);
                let relative_angle = self.relative_angle(&ma, &mb);
                ConstraintKind::Prismatic {
                    a: ma,
                    b: mb,
                    axis_angle,
                    relative_angle,
                    offset,
                }
            }
            JointSpec::Prescribed {
                coordinate, function, ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let dof = self.coordinate(item, coordinate)?;
                self.starts_on_driver(item, dof, coordinate, function.value(0.0))?;
                ConstraintKind::Prescribed {
                    dof,
                    function: function.clone(),
                }
            }
        };
        let dofs = match &kind {
            ConstraintKind::Revolute { a, b }
            | ConstraintKind::Fixed { a, b, .. }
            | ConstraintKind::Prismatic { a, b, .. } => a.dofs().iter().chain(b.dofs()).copied().collect(),
            ConstraintKind::Prescribed { dof, .. } => vec![*dof],
        };
        Ok(Constraint {
            name: item.to_string(),
            kind,
            row,
            dofs,
        })
    }

    fn load(&self, l: &LoadSpec) -> Result<Load> {
        let item = l.name();
        let moving = |m: Marker| -> Result<Marker> {
            if m.dofs().is_empty() {
                Err(Error::model(
                    item,
                    "marker",
                    "a load on the ground has no effect; attach it to a body or a beam",
                ))
            } else {
                Ok(m)
            }
        };
        let (kind, dofs) = match l {
            LoadSpec::Force {
                marker,
                force,
                follower,
                function,
                ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let m = moving(self.marker(item, "marker", marker)?)?;
                let f = Vec2::new(finite(item, "force[0]", force[0])?, finite(item, "force[1]", force[1])?);
                let dofs = m.dofs().to_vec();
                (
                    LoadKind::Force(PointForce {
                        marker: m,
                        force: f,
                        follower: *follower,
                        function: function.clone(),
                    }),
                    dofs,
                )
            }
            LoadSpec::Moment {
                marker,
                moment,
                function,
                ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let m = moving(self.marker(item, "marker", marker)?)?;
                let dofs = m.dofs().to_vec();
                (
                    LoadKind::Moment {
                        marker: m,
                        moment: finite(item, "moment", *moment)?,
                        function: function.clone(),
                    },
                    dofs,
                )
            }
            LoadSpec::Distributed {
                beam, load, function, ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let b = &self.beams[self.beam_index(item, "beam", beam)?];
                let w = Vec2::new(finite(item, "load[0]", load[0])?, finite(item, "load[1]", load[1])?);
                let mut entries = Vec::new();
                for (el, dofs) in b.elements.iter().zip(&b.element_dofs) {
                    let q = el.distributed_load(w);
                    entries.extend(dofs.iter().zip(q.iter()).map(|(&d, &v)| (d, v)));
                }
                (
                    LoadKind::Pattern {
                        entries,
                        function: function.clone(),
                    },
                    Vec::new(),
                )
            }
        };
        let dofs = if kind.depends_on_state() { dofs } else { Vec::new() };
        Ok(Load {
            name: item.to_string(),
            kind,
            dofs,
        })
    }

    fn spring(&self, s: &SpringSpec) -> Result<Spring> {
        let item = s.name();
        let kind = match s {
            SpringSpec::Translational {
                a,
                b,
                stiffness,
                damping,
                rest_length,
                ..
            } => {
                let (a, b) = (self.marker(item, "a", a)?, self.marker(item, "b", b)?);
                let initial = (b.kinematics(&self.q0).position - a.kinematics(&self.q0).position).norm();
                SpringKind::Translational {
                    stiffness: non_negative(item, "stiffness", *stiffness)?,
                    damping: non_negative(item, "damping", *damping)?,
                    rest_length: match rest_length {
                        Some(l) => non_negative(item, "rest_length", *l)?,
                        None => initial,
                    },
                    a,
                    b,
                }
            }
            SpringSpec::Rotational {
                a,
                b,
                stiffness,
                damping,
                rest_angle,
                ..
            } => {
                let (a, b) = (self.marker(item, "a", a)?, self.marker(item, "b", b)?);
                let initial = b.kinematics(&self.q0).angle - a.kinematics(&self.q0).angle;
                SpringKind::Rotational {
                    stiffness: non_negative(item, "stiffness", *stiffness)?,
                    damping: non_negative(item, "damping", *damping)?,
                    rest_angle: match rest_angle {
                        Some(x) => finite(item, "rest_angle", *x)?,
                        None => initial,
                    },
                    a,
                    b,
                }
            }
        };
        let dofs = match &kind {
            SpringKind::Translational { a, b, .. } | SpringKind::Rotational { a, b, .. } => {
                a.dofs().iter().chain(b.dofs()).copied().collect()
            }
        };
        Ok(Spring {
            name: item.to_string(),
            kind,
            dofs,
        })
    }

    fn sensor(&self, s: &crate::model::SensorSpec, constraints: &[Constraint]) -> Result<Sensor> {
        let item = s.name.as_str();
        let kind = match &s.quantity {
            SensorQuantity::Position { marker } => {
                SensorKind::Position(self.marker(item, "quantity.marker", marker)?)
            }
            SensorQuantity::Velocity { marker } => {
                SensorKind::Velocity(self.marker(item, "quantity.marker", marker)?)
            }
            SensorQuantity::Acceleration { marker } => {
                SensorKind::Acceleration(self.marker(item, "quantity.marker", marker)?)
            }
            SensorQuantity::BeamStrain { beam, arc_length } => {
                let bi = self.beam_index(item, "quantity.beam", beam)?;
                let (element, xi) = self.locate(item, "quantity.arc_length", bi, *arc_length)?;
                SensorKind::BeamStrain { beam: bi, element, xi }
            }
            SensorQuantity::BeamStress {
                beam,
                arc_length,
                fibre,
                curvature,
            } => {
                let bi = self.beam_index(item, "quantity.beam", beam)?;
                let (element, xi) = self.locate(item, "quantity.arc_length", bi, *arc_length)?;
                SensorKind::BeamStress {
                    beam: bi,
                    point: (element, xi),
                    fibre: finite(item, "quantity.fibre", *fibre)?,
                    curvature: *curvature,
                }
            }
            SensorQuantity::Reaction { joint } => SensorKind::Reaction {
                constraint: constraints
                    .iter()
                    .position(|c| &c.name == joint)
                    .ok_or_else(|| Error::model(item, "quantity.joint", format!("no joint named '{joint}'")))?,
            },
        };
        let columns = s.quantity.columns();
        Ok(Sensor {
            name: s.name.clone(),
            columns: columns
                .iter()
                .map(|(c, _)| {
                    if c.is_empty() {
                        s.name.clone()
                    } else {
                        format!("{}_{c}", s.name)
                    }
                })
                .collect(),
            units: columns.iter().map(|&(_, u)| u).collect(),
            quantity: s.quantity.kind(),
            kind,
        })
    }
}

pub(super) fn build(spec: &ModelSpec) -> Result<Parts> {
    let gravity = Vec2::new(
        finite("model", "gravity[0]", spec.gravity[0])?,
        finite("model", "gravity[1]", spec.gravity[1])?,
    );
    unique("beams", spec.beams.iter().map(|b| b.name.as_str()))?;
    unique("rigid bodies", spec.rigid_bodies.iter().map(|b| b.name.as_str()))?;
    unique("joints", spec.joints.iter().map(|j| j.name()))?;
    unique("loads", spec.loads.iter().map(|l| l.name()))?;
    unique("springs", spec.springs.iter().map(|s| s.name()))?;
    unique("sensors", spec.sensors.iter().map(|s| s.name.as_str()))?;
    if spec.beams.is_empty() && spec.rigid_bodies.is_empty() {
        return Err(Error::model(
            "model",
            "beams",
            "the model has no beams and no rigid bodies",
        ));
    }
    let mut b = Builder {
        spec,
        beams: Vec::new(),
        rigid_bodies: Vec::new(),
        q0: Vec::new(),
        v0: Vec::new(),
        position_tolerance: 0.0,
    };
    let elements: usize = spec.beams.iter().map(|beam| beam.elements).sum();
    crate::memory::check_elements("model", elements as f64)?;
    for beam in &spec.beams {
        b.beam(beam)?;
    }
    for body in &spec.rigid_bodies {
        b.rigid_body(body)?;
    }
    let extent = b.beams.iter().flat_map(|beam| {
        (0..beam.geometry.nodes()).flat_map(move |i| [beam.first_dof + 4 * i, beam.first_dof + 4 * i + 1])
    });
    let extent = extent
        .chain(b.rigid_bodies.iter().flat_map(|r| [r.first_dof, r.first_dof + 1]))
        .map(|d| b.q0[d].abs())
        .fold(1.0, f64::max);
    b.position_tolerance = 1e-9 * extent;
    let mut constraints = Vec::new();
    let mut row = 0;
    for beam in 0..b.beams.len() {
        constraints.extend(b.corners(beam, &mut row)?);
    }
    for j in &b.spec.joints {
        let c = b.joint(j, row)?;
        row += c.kind.rows();
        constraints.push(c);
    }
    let loads = b.spec.loads.iter().map(|l| b.load(l)).collect::<Result<Vec<_>>>()?;
    let springs = b.spec.springs.iter().map(|s| b.spring(s)).collect::<Result<Vec<_>>>()?;
    let sensors = b
        .spec
        .sensors
        .iter()
        .map(|s| b.sensor(s, &constraints))
        .collect::<Result<Vec<_>>>()?;
    Ok(Parts {
        beams: b.beams,
        rigid_bodies: b.rigid_bodies,
        constraints,
        loads,
        springs,
        sensors,
        gravity,
        q0: b.q0,
        v0: b.v0,
    })
}
