//! Construction of a spatial model's parts (`dimension = 3`): beams of [`AncfCable3d`] elements
//! along straight lines or smooth curves (stress-free there or straight), their points held by the ground (pins, clamps) or their nodes' coordinates
//! prescribed, point forces fixed in space and distributed loads, gravity, and position, velocity,
//! acceleration, reaction, strain and stress sensors. An item a spatial model cannot hold is refused with its
//! field.

use super::sensors::{distinct_columns, sensor};
use super::{beam_properties, item_names, SystemParts};
use crate::element::ancf_cable_3d::AncfCable3d;
use crate::element::strain_measure::StressCurvature;
use crate::error::{Error, Result};
use crate::math::{Vec12, Vec3};
use crate::model::{
    BeamSpec, BeamVelocity, CoordinateSpec, Fibre, JointSpec, LoadSpec, MarkerSpec, ModelSpec, NamedShape,
    ReferenceShape, SensorQuantity, StressMethod, Vector,
};
use crate::system::checks::spatial_vector;
use crate::system::constraint::{Constraint, ConstraintKind};
use crate::system::force::{Load, LoadKind};
use crate::system::held_point::HeldPoint;
use crate::system::spatial_beam::{BeamPath, SpatialBeam, SpatialMarker};
use crate::system::SensorKind;

/// The error for an item or field a spatial model cannot hold.
fn planar_only(item: &str, parameter: &str, what: &str) -> Error {
    Error::model(
        item,
        parameter,
        format!("{what} a spatial model (dimension = 3) does not have yet; a planar model (dimension = 2) has it"),
    )
}

/// Validates the spatial model `spec` and builds its parts (beams' elements left out with
/// `check_only`).
pub(in crate::system) fn build_parts(spec: &ModelSpec, check_only: bool) -> Result<SystemParts> {
    let gravity = spatial_vector("model", "gravity", &spec.gravity)?;
    item_names(spec)?;
    for (collection, given) in [
        ("rigid_bodies", spec.rigid_bodies.len()),
        ("springs", spec.springs.len()),
        ("contacts", spec.contacts.len()),
        ("point_contacts", spec.point_contacts.len()),
    ] {
        if given > 0 {
            return Err(planar_only("model", collection, &format!("{collection} are items")));
        }
    }
    let mut elements = 0.0;
    for beam in &spec.beams {
        elements += beam.elements.total();
        crate::memory::check_elements(&beam.name, elements)?;
    }
    let mut b = SpatialParts::default();
    for beam in &spec.beams {
        b.add_beam(beam, check_only)?;
    }
    let mut constraints = Vec::new();
    let mut row = 0;
    for j in &spec.joints {
        let kind = b.joint(j)?;
        let dofs = match &kind {
            ConstraintKind::Held(h) => h.point.dofs().to_vec(),
            ConstraintKind::Prescribed { dof, .. } => vec![*dof],
            _ => unreachable!("a spatial joint holds a point or drives a coordinate"),
        };
        let rows = kind.rows();
        constraints.push(Constraint {
            name: j.name().to_string(),
            kind,
            row,
            dofs,
        });
        row += rows;
    }
    let loads = spec.loads.iter().map(|l| b.load(l)).collect::<Result<Vec<_>>>()?;
    let sensors = spec
        .sensors
        .iter()
        .map(|s| {
            let item = s.name.as_str();
            let kind = match &s.quantity {
                SensorQuantity::Position { at, relative_to: None } => {
                    SensorKind::SpatialPosition(b.marker(item, "quantity.at", at)?)
                }
                SensorQuantity::Velocity { at } => SensorKind::SpatialVelocity(b.marker(item, "quantity.at", at)?),
                SensorQuantity::Acceleration { at } => {
                    SensorKind::SpatialAcceleration(b.marker(item, "quantity.at", at)?)
                }
                SensorQuantity::Reaction { joint } => SensorKind::Reaction {
                    constraint: constraints
                        .iter()
                        .position(|c| &c.name == joint)
                        .ok_or_else(|| Error::model(item, "quantity.joint", format!("no joint named '{joint}'")))?,
                },
                SensorQuantity::Strain {
                    beam,
                    arc_length,
                    method,
                } => b.section_sensor(item, beam, *arc_length, *method, StressCurvature::Geometric, None)?,
                SensorQuantity::Stress {
                    beam,
                    arc_length,
                    follows: None,
                    fibre,
                    method,
                    curvature,
                } => b.section_sensor(item, beam, *arc_length, *method, *curvature, Some(*fibre))?,
                q => {
                    return Err(planar_only(
                        item,
                        "quantity",
                        &format!("a {} sensor (or one relative to a marker) is a sensor", q.kind()),
                    ))
                }
            };
            sensor(s, kind, 3)
        })
        .collect::<Result<Vec<_>>>()?;
    distinct_columns(&sensors)?;
    Ok(SystemParts {
        dimension: 3,
        beams: Vec::new(),
        spatial_beams: b.beams,
        rigid_bodies: Vec::new(),
        constraints,
        loads,
        springs: Vec::new(),
        contacts: Vec::new(),
        point_contacts: Vec::new(),
        sensors,
        gravity,
        q0: b.q0,
        v0: b.v0,
    })
}

/// The spatial beams built so far with their initial coordinates and velocities.
#[derive(Default)]
struct SpatialParts {
    beams: Vec<SpatialBeam>,
    q0: Vec<f64>,
    v0: Vec<f64>,
}

/// The initial velocities of the nodes `q0` (six coordinates each) of beam `b`: zero at rest, or
/// ṙ = v + ω × (r − c) and ṙ′ = ω × r′ for a rigid motion (c the first node's point unless given).
fn rigid_motion(b: &BeamSpec, q0: &[f64]) -> Result<Vec<f64>> {
    let item = b.name.as_str();
    let Some(BeamVelocity::RigidBody {
        translation,
        angular,
        about,
    }) = &b.velocity
    else {
        return Ok(vec![0.0; q0.len()]);
    };
    let v = spatial_vector(item, "velocity.translation", translation)?;
    let w = spatial_vector(item, "velocity.angular", &Vector::Spatial(angular.spatial()))?;
    let c = match about {
        Some(c) => spatial_vector(item, "velocity.about", c)?,
        None => Vec3::new(q0[0], q0[1], q0[2]),
    };
    Ok(q0
        .chunks(6)
        .flat_map(|node| {
            let (r, t) = (
                Vec3::new(node[0], node[1], node[2]),
                Vec3::new(node[3], node[4], node[5]),
            );
            let (dr, dt) = (v + w.cross(&(r - c)), w.cross(&t));
            [dr.x, dr.y, dr.z, dt.x, dt.y, dt.z]
        })
        .collect())
}

impl SpatialParts {
    /// Adds beam `b`: its nodes along its line, at rest, and its elements (none with `check_only`).
    fn add_beam(&mut self, b: &BeamSpec, check_only: bool) -> Result<()> {
        let item = b.name.as_str();
        let path = BeamPath::new(b)?;
        let geometry = path.geometry.clone();
        let length = geometry.length();
        let (e, section, props) = beam_properties(b, length)?;
        let unsupported = [
            ("velocity", matches!(b.velocity, Some(BeamVelocity::Nodes { .. }))),
            ("node_coordinates", b.node_coordinates.is_some()),
            ("point_masses", !b.point_masses.is_empty()),
            ("reference_shape", matches!(b.reference_shape, ReferenceShape::Path(_))),
        ];
        if let Some((field, _)) = unsupported.iter().find(|(_, given)| *given) {
            return Err(planar_only(item, field, &format!("`{field}` of a beam is an input")));
        }
        let first_dof = self.q0.len();
        let n = geometry.elements();
        let l = length / n as f64;
        for j in 0..=n {
            let (r, t) = path.at(l * j as f64);
            self.q0.extend(r.iter().chain(t.iter()));
        }
        // a straight stress-free shape: each element's own straight line of its length
        let straight = Vec12::from_column_slice(&[0.0, 0.0, 0.0, 1.0, 0.0, 0.0, l, 0.0, 0.0, 1.0, 0.0, 0.0]);
        let is_straight = matches!(b.reference_shape, ReferenceShape::Named(NamedShape::Straight));
        self.v0.extend(rigid_motion(b, &self.q0[first_dof..])?);
        let element_dofs: Vec<[usize; 12]> = (0..n)
            .map(|el| core::array::from_fn(|k| first_dof + 6 * el + k))
            .collect();
        let elements = (0..if check_only { 0 } else { n })
            .map(|el| {
                let start = Vec12::from_fn(|k, _| self.q0[element_dofs[el][k]]);
                let reference = if is_straight { straight } else { start };
                AncfCable3d::new(l, props, b.axial_strain, b.curvature, b.integration, &reference).starting_from(&start)
            })
            .collect();
        self.beams.push(SpatialBeam {
            name: b.name.clone(),
            geometry,
            elements,
            element_dofs,
            first_dof,
            youngs_modulus: e,
            section,
        });
        Ok(())
    }

    /// Index of the beam named `name`, for the error of `item`'s `parameter`.
    fn beam_index(&self, item: &str, parameter: &str, name: &str) -> Result<usize> {
        self.beams.iter().position(|b| b.name == name).ok_or_else(|| {
            let known: Vec<&str> = self.beams.iter().map(|b| b.name.as_str()).collect();
            Error::model(item, parameter, format!("no beam named '{name}'; beams are {known:?}"))
        })
    }

    /// The marker `m` of `item`'s `parameter`.
    fn marker(&self, item: &str, parameter: &str, m: &MarkerSpec) -> Result<SpatialMarker> {
        match m {
            MarkerSpec::Ground { position, angle } => {
                if *angle != 0.0 {
                    return Err(planar_only(
                        item,
                        &format!("{parameter}.angle"),
                        "a marker's angle is an input",
                    ));
                }
                Ok(SpatialMarker::Ground(spatial_vector(
                    item,
                    &format!("{parameter}.position"),
                    position,
                )?))
            }
            MarkerSpec::Body { .. } => Err(planar_only(item, parameter, "a rigid body's marker is a marker")),
            MarkerSpec::Beam { beam, arc_length } => {
                let bi = self.beam_index(item, &format!("{parameter}.beam"), beam)?;
                let b = &self.beams[bi];
                let point = b
                    .geometry
                    .locate_for(item, &format!("{parameter}.arc_length"), *arc_length)?;
                Ok(SpatialMarker::Beam(b.point(point)))
            }
        }
    }

    /// The strain sensor (`fibre` None) or the stress sensor at the `fibre` of `item` on beam
    /// `beam` at arc length `s` [m]: by the curvature method (the equilibrium method is planar), at a
    /// fibre ρ within the section, the largest stress around the circle of radius |ρ|.
    fn section_sensor(
        &self,
        item: &str,
        beam: &str,
        s: f64,
        method: StressMethod,
        curvature: StressCurvature,
        fibre: Option<Fibre>,
    ) -> Result<SensorKind> {
        if method != StressMethod::Curvature {
            return Err(Error::model(
                item,
                "quantity.method",
                "section forces from equilibrium are planar; a spatial beam's strain and stress come from its curvature: set method = \"curvature\"",
            ));
        }
        let bi = self.beam_index(item, "quantity.beam", beam)?;
        let b = &self.beams[bi];
        let fibre = match fibre {
            None => None,
            Some(f) => {
                let rho = f.distance(&b.section);
                if !rho.is_finite() || rho.abs() > b.section.surface() * (1.0 + 1e-12) {
                    return Err(Error::model(
                        item,
                        "quantity.fibre",
                        format!(
                            "{rho} m lies outside the section of beam '{beam}', whose surface is {} m from its centre line",
                            b.section.surface()
                        ),
                    ));
                }
                Some(rho)
            }
        };
        Ok(SensorKind::SpatialSection {
            beam: bi,
            point: b.geometry.locate_for(item, "quantity.arc_length", s)?,
            curvature,
            fibre,
        })
    }

    /// The rows of joint `j`: a beam point held by the ground (a pin, or a clamp that also holds
    /// its tangent's direction), or a node's coordinate driven.
    fn joint(&self, j: &JointSpec) -> Result<ConstraintKind> {
        let item = j.name();
        let (held, ground, clamp) = match j {
            JointSpec::Clamp { at, .. } | JointSpec::PinToGround { at, .. } => {
                (("at", at), None, matches!(j, JointSpec::Clamp { .. }))
            }
            JointSpec::Revolute { a, b, .. } | JointSpec::Weld { a, b, .. } => {
                let clamp = matches!(j, JointSpec::Weld { .. });
                match (a, b) {
                    (MarkerSpec::Ground { .. }, _) => (("b", b), Some(("a", a)), clamp),
                    (_, MarkerSpec::Ground { .. }) => (("a", a), Some(("b", b)), clamp),
                    _ => {
                        return Err(planar_only(
                            item,
                            "b",
                            "a joint between two parts (neither on the ground) is a joint",
                        ))
                    }
                }
            }
            JointSpec::Prescribed {
                coordinate, function, ..
            } => return self.driver(item, coordinate, function),
            JointSpec::Prismatic { .. } | JointSpec::Sliding { .. } => {
                return Err(planar_only(item, "type", "this joint type is a joint"))
            }
        };
        let SpatialMarker::Beam(point) = self.marker(item, held.0, held.1)? else {
            return Err(Error::model(
                item,
                held.0,
                "the marker is on the ground already; a joint needs at least one moving body",
            ));
        };
        let at = point.position(&self.q0);
        if let Some((field, m)) = ground {
            let p = match self.marker(item, field, m)? {
                SpatialMarker::Ground(p) => p,
                SpatialMarker::Beam(_) => unreachable!("matched as a ground marker"),
            };
            let gap = (p - at).norm();
            if gap > 1e-9 * at.amax().max(p.amax()).max(1.0) {
                return Err(Error::model(
                    item,
                    field,
                    format!("the joint's points are {gap:.3e} m apart in the initial configuration (the beam's at {at:?}, the ground's at {p:?}); they must coincide"),
                ));
            }
        }
        let direction = clamp.then(|| point.slope(&self.q0));
        Ok(ConstraintKind::Held(HeldPoint::new(point, at, direction)))
    }

    /// The driver q_i(t) = f(t) of `item` on a beam node's coordinate, which must start there.
    fn driver(
        &self,
        item: &str,
        coordinate: &CoordinateSpec,
        function: &crate::time_function::TimeFunction,
    ) -> Result<ConstraintKind> {
        function.validate().map_err(|m| Error::model(item, "function", m))?;
        let CoordinateSpec::BeamNode { beam, node, coordinate } = coordinate else {
            return Err(planar_only(
                item,
                "coordinate",
                "a rigid body's coordinate is a coordinate",
            ));
        };
        let b = &self.beams[self.beam_index(item, "coordinate.beam", beam)?];
        let nodes = b.geometry.nodes();
        if *node >= nodes {
            return Err(Error::model(
                item,
                "coordinate.node",
                format!("node {node} does not exist; beam '{beam}' has nodes 0 to {}", nodes - 1),
            ));
        }
        let dof = b.first_dof + 6 * node + coordinate.index(3).expect("every coordinate is spatial");
        let (q, f0) = (self.q0[dof], function.value(0.0));
        if (q - f0).abs() > 1e-9 * q.abs().max(1.0) {
            return Err(Error::model(
                item,
                "function",
                format!("the prescribed value at t = 0 is {f0:.6} but the coordinate starts at {q:.6}; the driver must start from the initial configuration"),
            ));
        }
        Ok(ConstraintKind::Prescribed {
            dof,
            function: function.clone(),
        })
    }

    /// The load `l`: a force fixed in space at a beam point, Sᵀ F₀, or a distributed load along a
    /// beam, Σ ∫ Sᵀ w₀ dx, each scaled by f(t).
    fn load(&self, l: &LoadSpec) -> Result<Load> {
        let item = l.name();
        let (entries, function) = match l {
            LoadSpec::Force {
                at,
                force,
                follower,
                function,
                ..
            } => {
                if *follower {
                    return Err(planar_only(item, "follower", "a follower force is a load"));
                }
                let SpatialMarker::Beam(point) = self.marker(item, "at", at)? else {
                    return Err(Error::model(
                        item,
                        "at",
                        "a load on the ground has no effect; attach it to a beam",
                    ));
                };
                let f = spatial_vector(item, "force", force)?;
                let entries = point
                    .position_weights()
                    .iter()
                    .enumerate()
                    .flat_map(|(i, w)| (0..3).map(move |k| (3 * i + k, w * f[k])))
                    .map(|(local, v)| (point.dofs()[local], v))
                    .collect();
                (entries, function)
            }
            LoadSpec::Distributed {
                beam, load, function, ..
            } => {
                let b = &self.beams[self.beam_index(item, "beam", beam)?];
                let w = spatial_vector(item, "load", load)?;
                let mut entries = Vec::new();
                for (el, dofs) in b.element_dofs.iter().enumerate() {
                    let q = AncfCable3d::uniform_load(b.geometry.element_length(el), w);
                    entries.extend(dofs.iter().zip(q.iter()).map(|(&d, &v)| (d, v)));
                }
                (entries, function)
            }
            LoadSpec::Moment { .. } | LoadSpec::MovingForce { .. } => {
                return Err(planar_only(item, "type", "this load type is a load"))
            }
        };
        function.validate().map_err(|m| Error::model(item, "function", m))?;
        Ok(Load {
            name: item.to_string(),
            kind: LoadKind::Pattern {
                entries,
                spread: None,
                function: function.clone(),
            },
            dofs: Vec::new(),
        })
    }
}
