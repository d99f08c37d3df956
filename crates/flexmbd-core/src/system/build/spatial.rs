//! Construction of a spatial model's parts (`dimension = 3`): beams of [`AncfCable3d`] elements
//! along straight lines or smooth curves (stress-free there or straight), rigid bodies (Euler
//! parameters), joints between them and the ground (pins, revolute joints, welds, clamps), drivers
//! of beam nodes' and bodies' coordinates, point forces fixed in space and distributed loads on
//! beams, gravity, and position, velocity, acceleration, reaction, strain and stress sensors. An
//! item a spatial model cannot hold is refused with its field.

use super::sensors::{distinct_columns, sensor, sliding_sensor};
use super::{beam_properties, contact_law, item_names, SystemParts};
use crate::element::ancf_cable_3d::AncfCable3d;
use crate::element::strain_measure::StressCurvature;
use crate::error::{Error, Result};
use crate::math::{Vec12, Vec3};
use crate::model::{
    BeamSpec, BeamVelocity, BodyCoordinate, ContactSpec, CoordinateSpec, Fibre, Friction, JointSpec, LoadSpec,
    MarkerSpec, ModelSpec, NamedShape, ObstacleSpec, ReferenceShape, RigidBodySpec, SensorQuantity, SpringSpec,
    StressMethod, Vector,
};
use crate::system::beam::nearest_point;
use crate::system::checks::{
    self, finite, named, non_negative, positive, rotation_vector, spatial_vector, turned_angle,
};
use crate::system::constraint::MAX_LOCAL;
use crate::system::constraint::{Constraint, ConstraintKind};
use crate::system::force::{Load, LoadKind, LoadPlace, Spring, SpringKind};
use crate::system::sliding::{HeldPoint, SlidingJoint};
use crate::system::spatial_beam::{BeamPath, SpatialBeam};
use crate::system::spatial_body::{about_axis, quadratic_forms, EulerParameters, SpatialBody, SpatialInertia};
use crate::system::spatial_contact::{SpatialContact, SpatialObstacle};
use crate::system::spatial_joint::{normals, Drive, Slide, SpatialJoint};
use crate::system::spatial_marker::SpatialMarker;
use crate::system::stress::BeamSection;
use crate::system::SensorKind;
use crate::time_function::TimeFunction;
use nalgebra::{Matrix3, Rotation3};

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
    for (collection, given) in [("point_contacts", spec.point_contacts.len())] {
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
    for body in &spec.rigid_bodies {
        b.add_body(body)?;
    }
    let mut constraints = Vec::new();
    let mut row = 0;
    for body in &b.bodies {
        constraints.push(Constraint {
            name: format!("{}:normalization", body.name),
            kind: ConstraintKind::UnitParameters {
                first: body.first_dof + 3,
            },
            row,
            dofs: (body.first_dof + 3..body.first_dof + 7).collect(),
        });
        row += 1;
    }
    for j in &spec.joints {
        let (kind, dofs) = b.joint(j)?;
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
    let contacts = spec.contacts.iter().map(|c| b.contact(c)).collect::<Result<Vec<_>>>()?;
    let springs = spec.springs.iter().map(|s| b.spring(s)).collect::<Result<Vec<_>>>()?;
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
                SensorQuantity::Sliding { joint } => sliding_sensor(item, joint, &constraints)?,
                SensorQuantity::Contact { contact } => SensorKind::Contact {
                    contact: contacts.iter().position(|c| &c.name == contact).ok_or_else(|| {
                        let known: Vec<&str> = contacts.iter().map(|c| c.name.as_str()).collect();
                        Error::model(
                            item,
                            "quantity.contact",
                            format!("no contact named '{contact}'; contacts are {known:?}"),
                        )
                    })?,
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
        spatial_bodies: b.bodies,
        constraints,
        loads,
        springs,
        contacts: Vec::new(),
        spatial_contacts: contacts,
        point_contacts: Vec::new(),
        sensors,
        gravity,
        q0: b.q0,
        v0: b.v0,
    })
}

/// The spatial beams and bodies built so far with their initial coordinates and velocities.
#[derive(Default)]
struct SpatialParts {
    beams: Vec<SpatialBeam>,
    bodies: Vec<SpatialBody>,
    q0: Vec<f64>,
    v0: Vec<f64>,
}

/// What a joint holds of its two markers.
#[derive(Clone, Copy, PartialEq)]
enum Hold {
    /// The points (a spherical joint).
    Point,
    /// The points and the axis (marker a's z, or the other's where a is a beam's point).
    Hinge,
    /// The points and the relative orientation (a beam's tangent direction).
    Weld,
    /// b's point on the axis at `axis_angle` [rad] from a's x towards y through a's point (off it
    /// as at the start), and the relative orientation: a prismatic joint of two frames.
    Slide(f64),
}

/// The frame of the rotation vector `phi` [rad] (its axes the columns).
fn frame(phi: Vec3) -> Matrix3<f64> {
    Rotation3::new(phi).into_inner()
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

    /// Adds rigid body `r`: its centre of mass and the Euler parameters of its orientation, and
    /// their rates (ẋ = v, ṗ = ½G(p)ᵀω).
    fn add_body(&mut self, r: &RigidBodySpec) -> Result<()> {
        let item = r.name.as_str();
        let mass = positive(item, "mass", r.mass)?;
        let Some(j) = r.inertia.tensor() else {
            return Err(Error::model(
                item,
                "inertia",
                "a spatial body's inertia is [Jxx, Jyy, Jzz] or [Jxx, Jyy, Jzz, Jxy, Jyz, Jzx] [kg·m²]; one number is J about z alone",
            ));
        };
        for (k, v) in j.iter().enumerate() {
            finite(item, &format!("inertia[{k}]"), *v)?;
        }
        let inertia = Matrix3::new(j[0], j[3], j[5], j[3], j[1], j[4], j[5], j[4], j[2]);
        if inertia.cholesky().is_none() {
            return Err(Error::model(
                item,
                "inertia",
                format!("{j:?} is not allowed; the inertia tensor must be positive definite (a body that turns about every axis)"),
            ));
        }
        let x = spatial_vector(item, "position", &r.position)?;
        let phi = rotation_vector(item, "angle", &r.angle)?;
        let p = if phi.norm() > 0.0 {
            about_axis(&phi.normalize(), phi.norm())
        } else {
            EulerParameters::new(1.0, 0.0, 0.0, 0.0)
        };
        let (v, w) = r.velocity.spatial();
        let v = spatial_vector(item, "velocity[0:3]", &Vector::Spatial(v))?;
        let w = spatial_vector(item, "velocity[3:6]", &Vector::Spatial(w))?;
        let first_dof = self.q0.len();
        self.q0.extend(x.iter().chain(p.iter()));
        self.v0
            .extend(v.iter().chain(SpatialInertia::parameter_rates(&p, &w).iter()));
        self.bodies.push(SpatialBody {
            name: r.name.clone(),
            first_dof,
            mass,
            inertia: SpatialInertia { inertia },
        });
        Ok(())
    }

    /// Index of the beam named `name`, for the error of `item`'s `parameter`.
    fn beam_index(&self, item: &str, parameter: &str, name: &str) -> Result<usize> {
        named(
            ("beam", "beams"),
            self.beams.iter().map(|b| b.name.as_str()),
            item,
            parameter,
            name,
        )
    }

    /// The rigid body named `name`, for the error of `item`'s `parameter`.
    fn body(&self, item: &str, parameter: &str, name: &str) -> Result<&SpatialBody> {
        let names = self.bodies.iter().map(|b| b.name.as_str());
        Ok(&self.bodies[named(("rigid body", "rigid bodies"), names, item, parameter, name)?])
    }

    /// The marker `m` of `item`'s `parameter`.
    fn marker(&self, item: &str, parameter: &str, m: &MarkerSpec) -> Result<SpatialMarker> {
        match m {
            MarkerSpec::Ground { position, angle } => Ok(SpatialMarker::Ground {
                position: spatial_vector(item, &format!("{parameter}.position"), position)?,
                frame: frame(rotation_vector(item, &format!("{parameter}.angle"), angle)?),
            }),
            MarkerSpec::Body { body, local, angle } => {
                let b = self.body(item, &format!("{parameter}.body"), body)?;
                Ok(SpatialMarker::Body {
                    first_dof: b.first_dof,
                    local: spatial_vector(item, &format!("{parameter}.local"), local)?,
                    frame: frame(rotation_vector(item, &format!("{parameter}.angle"), angle)?),
                })
            }
            MarkerSpec::Beam { beam, arc_length } => {
                let (bi, point) = self.beam_location(item, parameter, beam, *arc_length)?;
                Ok(SpatialMarker::Beam(self.beams[bi].point(point)))
            }
        }
    }

    /// (beam, (element, ξ)) of the point at arc length s [m] of beam `beam`, a marker of `item`'s
    /// `parameter`.
    fn beam_location(&self, item: &str, parameter: &str, beam: &str, s: f64) -> Result<(usize, (usize, f64))> {
        let bi = self.beam_index(item, &format!("{parameter}.beam"), beam)?;
        let point = self.beams[bi]
            .geometry
            .locate_for(item, &format!("{parameter}.arc_length"), s)?;
        Ok((bi, point))
    }

    /// The strain sensor (`fibre` None) or the stress sensor at the `fibre` of `item` on beam
    /// `beam` at arc length `s` [m].
    fn section_sensor(
        &self,
        item: &str,
        beam: &str,
        s: f64,
        method: StressMethod,
        curvature: StressCurvature,
        fibre: Option<Fibre>,
    ) -> Result<SensorKind> {
        let (bi, point) = self.beam_location(item, "quantity", beam, s)?;
        let section = BeamSection {
            beam: bi,
            point,
            method,
            curvature,
        };
        let b = &self.beams[bi];
        Ok(match fibre {
            None => SensorKind::BeamStrain(section),
            Some(f) => SensorKind::BeamStress {
                section,
                fibre: checks::fibre((item, "quantity.fibre"), (&b.name, &b.section), true, f)?,
                follows: None,
            },
        })
    }

    /// The rows of joint `j` and its coordinates: two markers' points held together (a pin to the
    /// ground, a revolute joint, a weld, a clamp: see [`SpatialJoint`]), or a coordinate driven.
    fn joint(&mut self, j: &JointSpec) -> Result<(ConstraintKind, Vec<usize>)> {
        let item = j.name();
        let mut angle = None;
        let (hold, a, b) = match j {
            JointSpec::Clamp { at, .. } | JointSpec::PinToGround { at, .. } => {
                let m = self.marker(item, "at", at)?;
                let ground = SpatialMarker::Ground {
                    position: m.position(&self.q0),
                    frame: self.global_frame(&m),
                };
                let hold = if matches!(j, JointSpec::Clamp { .. }) {
                    Hold::Weld
                } else {
                    Hold::Point
                };
                (hold, ("at", m), ("at", ground))
            }
            JointSpec::Revolute { a, b, .. } | JointSpec::Weld { a, b, .. } => {
                let hold = if matches!(j, JointSpec::Weld { .. }) {
                    Hold::Weld
                } else {
                    Hold::Hinge
                };
                if let JointSpec::Revolute { angle: Some(f), .. } = j {
                    angle = Some(turned_angle(item, f)?);
                }
                (
                    hold,
                    ("a", self.marker(item, "a", a)?),
                    ("b", self.marker(item, "b", b)?),
                )
            }
            JointSpec::Prescribed {
                coordinate, function, ..
            } => {
                let kind = self.driver(item, coordinate, function)?;
                let ConstraintKind::Prescribed { dof, .. } = &kind else {
                    unreachable!("a driver prescribes a coordinate")
                };
                let dofs = vec![*dof];
                return Ok((kind, dofs));
            }
            JointSpec::Prismatic { a, b, axis_angle, .. } => {
                let (a, b) = (("a", self.marker(item, "a", a)?), ("b", self.marker(item, "b", b)?));
                if let Some((field, _)) = [&a, &b].into_iter().find(|(_, m)| m.slope().is_some()) {
                    return Err(Error::model(
                        item,
                        *field,
                        "a prismatic joint connects rigid bodies or the ground, not beam points",
                    ));
                }
                (Hold::Slide(finite(item, "axis_angle", *axis_angle)?), a, b)
            }
            JointSpec::Sliding {
                at,
                beam,
                position,
                friction,
                ..
            } => return self.sliding_joint(item, at, beam, position.as_ref(), *friction),
        };
        let dofs = [&a.1, &b.1].iter().flat_map(|m| m.dofs()).collect();
        let joint = self.spatial_joint(item, hold, a, b, angle)?;
        Ok((ConstraintKind::Spatial(Box::new(joint)), dofs))
    }

    /// The sliding joint of `item` holding the point of `at` (the ground or a body) on `beam`: its
    /// coordinate s added with s₀ (the prescribed s(0), or the beam's point nearest the marker)
    /// and the initial ṡ of the marker's motion along the beam (or the prescribed ṡ(0)), as in the
    /// plane; its coordinates the marker's, s and the beam's.
    fn sliding_joint(
        &mut self,
        item: &str,
        at: &MarkerSpec,
        beam: &str,
        position: Option<&TimeFunction>,
        friction: Option<Friction>,
    ) -> Result<(ConstraintKind, Vec<usize>)> {
        let m = self.marker(item, "at", at)?;
        if m.slope().is_some() {
            return Err(Error::model(
                item,
                "at",
                "a sliding joint holds a point of the ground or of a rigid body on a beam, not a beam point",
            ));
        }
        let bi = self.beam_index(item, "beam", beam)?;
        let b = &self.beams[bi];
        let p0 = m.position(&self.q0);
        let point = match position {
            Some(f) => {
                f.validate().map_err(|msg| Error::model(item, "position", msg))?;
                b.geometry.locate_for(item, "position", f.value(0.0))?
            }
            None => nearest_point(p0, b.geometry.elements(), |k, xi| {
                let point = b.point((k, xi));
                let e = b.element_coordinates(k, &self.q0);
                let second = (0..4).fold(Vec3::zeros(), |acc, i| {
                    acc + e.fixed_rows::<3>(3 * i) * point.shape.sxx[i]
                });
                (
                    [point.position(&self.q0), point.slope(&self.q0), second],
                    b.geometry.element_length(k),
                )
            }),
        };
        let s0 = b.geometry.arc_length(point.0, point.1);
        let on = b.point(point);
        let r0 = on.position(&self.q0);
        let gap = (p0 - r0).norm();
        if gap > 1e-9 * p0.amax().max(r0.amax()).max(1.0) {
            return Err(Error::model(
                item,
                "at",
                format!("the marker at {p0:?} is {gap:.3e} m from beam '{beam}' (its point at s = {s0:.6} m is {r0:?}); it must start on the beam's centre line"),
            ));
        }
        if let Some(f) = &friction {
            checks::friction(item, f)?;
        }
        let sdot0 = match position {
            Some(f) => f.evaluate(0.0).1,
            None => {
                let rs = on.slope(&self.q0);
                (m.velocity(&self.q0, &self.v0) - on.position(&self.v0)).dot(&rs) / rs.norm_squared()
            }
        };
        let coordinate = self.q0.len();
        let beam_dofs = b.first_dof..b.first_dof + 6 * b.geometry.nodes();
        let dofs = m.dofs().into_iter().chain([coordinate]).chain(beam_dofs).collect();
        let joint = SlidingJoint {
            held: HeldPoint::Spatial {
                point: Box::new(m.point()),
                dofs: m.dofs(),
            },
            beam: bi,
            geometry: b.geometry.clone(),
            element_dofs: b.element_dofs.iter().map(|d| d.to_vec()).collect(),
            coordinate,
            position: position.cloned(),
            friction,
        };
        self.q0.push(s0);
        self.v0.push(sdot0);
        Ok((ConstraintKind::Sliding(joint), dofs))
    }

    /// The axes of marker `m`'s frame in the global frame at the start (a beam point's: any frame).
    fn global_frame(&self, m: &SpatialMarker) -> Matrix3<f64> {
        Matrix3::from_fn(|r, c| {
            m.axis(c)
                .map_or(if r == c { 1.0 } else { 0.0 }, |t| t.value(&self.q0)[r])
        })
    }

    /// The rows that hold `hold` of markers a and b (each with the field that names it), and in a
    /// hinge between two frames the drive of b's angle from a by `angle` f(t).
    fn spatial_joint(
        &self,
        item: &str,
        hold: Hold,
        (field_a, a): (&str, SpatialMarker),
        (field_b, b): (&str, SpatialMarker),
        angle: Option<TimeFunction>,
    ) -> Result<SpatialJoint> {
        let q0 = &self.q0;
        if a.dofs().is_empty() && b.dofs().is_empty() {
            return Err(Error::model(
                item,
                field_b,
                "both markers are on the ground; a joint needs at least one moving body",
            ));
        }
        let (pa, pb) = (a.position(q0), b.position(q0));
        let gap = (pa - pb).norm();
        if !matches!(hold, Hold::Slide(_)) && gap > 1e-9 * pa.amax().max(pb.amax()).max(1.0) {
            return Err(Error::model(
                item,
                field_b,
                format!("the joint's points are {gap:.3e} m apart in the initial configuration ({field_a} at {pa:?}, {field_b} at {pb:?}); they must coincide"),
            ));
        }
        let fixed = |m: &SpatialMarker, d: &Vec3| m.fixed_direction(q0, d).expect("a marker with a frame");
        let mut drive = None;
        let directions = match (hold, a.slope(), b.slope()) {
            (Hold::Point, ..) => Vec::new(),
            (_, Some(_), Some(_)) => {
                return Err(Error::model(
                    item,
                    field_b,
                    "both markers are beam points, which have no frame; hold a beam to the ground or to a rigid body",
                ))
            }
            (Hold::Hinge, sa, sb) => {
                if sa.is_none() && sb.is_none() {
                    let (xa, ya) = (a.axis(0).expect("a frame"), a.axis(1).expect("a frame"));
                    let (x, y) = (xa.value(q0), ya.value(q0));
                    let z = a.axis(2).expect("a frame");
                    drive = angle.map(|function| Drive {
                        function,
                        x: [xa, fixed(&b, &x)],
                        y: [ya, fixed(&b, &x)],
                    });
                    vec![[z.clone(), fixed(&b, &x)], [z, fixed(&b, &y)]]
                } else if angle.is_some() {
                    return Err(Error::model(
                        item,
                        "angle",
                        "a driven revolute joint turns one frame from another; a beam's point has none: drive a joint between rigid bodies or a body and the ground",
                    ));
                } else {
                    // a beam's slope stays normal to the other marker's z axis
                    let (slope, axis) = match (&sa, &sb) {
                        (Some(s), _) => (s, b.axis(2).expect("a frame")),
                        (_, Some(s)) => (s, a.axis(2).expect("a frame")),
                        _ => unreachable!(),
                    };
                    let (t, z) = (slope.value(q0), axis.value(q0));
                    if t.dot(&z).abs() > 1e-9 * t.norm() {
                        return Err(Error::model(
                            item,
                            if sa.is_some() { field_b } else { field_a },
                            format!("the beam's tangent {t:?} at the joint is not normal to the revolute axis {z:?} (the z axis of the other marker's frame); turn that marker (angle) so its z axis is normal to the beam"),
                        ));
                    }
                    if sa.is_some() {
                        vec![[slope.clone(), axis]]
                    } else {
                        vec![[axis, slope.clone()]]
                    }
                }
            }
            (Hold::Weld | Hold::Slide(_), None, None) => {
                let axes: Vec<_> = (0..3).map(|k| a.axis(k).expect("a frame")).collect();
                let global: Vec<Vec3> = axes.iter().map(|t| t.value(q0)).collect();
                (0..3)
                    .map(|k| [axes[k].clone(), fixed(&b, &global[(k + 1) % 3])])
                    .collect()
            }
            (Hold::Slide(_), ..) => unreachable!("a prismatic joint's markers have frames"),
            (Hold::Weld, Some(slope), None) => normals(&slope.value(q0))
                .iter()
                .map(|e| [slope.clone(), fixed(&b, e)])
                .collect(),
            (Hold::Weld, None, Some(slope)) => normals(&slope.value(q0))
                .iter()
                .map(|e| [fixed(&a, e), slope.clone()])
                .collect(),
        };
        let ends = [a.point(), b.point()];
        let (points, slide) = match hold {
            Hold::Slide(angle) => {
                let (s, c) = angle.sin_cos();
                let axis = a.axis(0).expect("a frame").value(q0) * c + a.axis(1).expect("a frame").value(q0) * s;
                let normals = normals(&axis).map(|e| (fixed(&a, &e), e.dot(&(pb - pa))));
                (None, Some(Slide { points: ends, normals }))
            }
            _ => (Some(ends), None),
        };
        Ok(SpatialJoint {
            points,
            slide,
            directions,
            drive,
            columns: [a.dofs().len(), b.dofs().len()],
        })
    }

    /// The driver q_i(t) = f(t) of `item` on a beam node's coordinate, which must start there.
    fn driver(
        &self,
        item: &str,
        coordinate: &CoordinateSpec,
        function: &crate::time_function::TimeFunction,
    ) -> Result<ConstraintKind> {
        function.validate().map_err(|m| Error::model(item, "function", m))?;
        let (beam, node, coordinate) = match coordinate {
            CoordinateSpec::BeamNode { beam, node, coordinate } => (beam, node, coordinate),
            CoordinateSpec::Body { body, coordinate } => {
                let b = self.body(item, "coordinate.body", body)?;
                let k = match coordinate {
                    BodyCoordinate::X => 0,
                    BodyCoordinate::Y => 1,
                    BodyCoordinate::Z => 2,
                    BodyCoordinate::Theta => {
                        return Err(planar_only(
                            item,
                            "coordinate.coordinate",
                            "a spatial body's orientation as a driven coordinate is an input",
                        ))
                    }
                };
                return self.prescribed(item, b.first_dof + k, function);
            }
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
        self.prescribed(item, dof, function)
    }

    /// The driver q_dof(t) = f(t) of `item`, which must start at q_dof.
    fn prescribed(
        &self,
        item: &str,
        dof: usize,
        function: &crate::time_function::TimeFunction,
    ) -> Result<ConstraintKind> {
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

    /// The spring–damper `s` between two markers' points, along the line between them.
    fn spring(&self, s: &SpringSpec) -> Result<Spring> {
        let item = s.name();
        let SpringSpec::Translational {
            a,
            b,
            stiffness,
            damping,
            rest_length,
            tension_only,
            ..
        } = s
        else {
            return self.torsion_spring(s);
        };
        let (a, b) = (self.marker(item, "a", a)?, self.marker(item, "b", b)?);
        let rest_length = match rest_length {
            Some(l) => non_negative(item, "rest_length", *l)?,
            None => (b.position(&self.q0) - a.position(&self.q0)).norm(),
        };
        let dofs: Vec<usize> = a.dofs().into_iter().chain(b.dofs()).collect();
        if dofs.len() > MAX_LOCAL {
            return Err(Error::model(
                item,
                "b",
                "a spring between two beam points inside elements couples too many coordinates; attach one end at a node",
            ));
        }
        Ok(Spring {
            name: item.to_string(),
            kind: SpringKind::Spatial {
                ends: Box::new([a.point(), b.point()]),
                split: a.dofs().len(),
                stiffness: non_negative(item, "stiffness", *stiffness)?,
                damping: non_negative(item, "damping", *damping)?,
                rest_length,
                tension_only: *tension_only,
            },
            dofs,
        })
    }

    /// The torsion spring–damper `s` between two frames, about marker a's z axis (b's vectors
    /// those of a at the start).
    fn torsion_spring(&self, s: &SpringSpec) -> Result<Spring> {
        let SpringSpec::Torsion {
            name: item,
            a,
            b,
            stiffness,
            damping,
            rest_angle,
        } = s
        else {
            unreachable!("the translational spring is built by `spring`")
        };
        let (a, b) = (self.marker(item, "a", a)?, self.marker(item, "b", b)?);
        for (field, m) in [("a", &a), ("b", &b)] {
            if m.slope().is_some() {
                return Err(Error::model(
                    item,
                    field,
                    "a torsion spring turns one frame against another; a beam's point has none (the cable holds no torque): connect rigid bodies or a body and the ground",
                ));
            }
        }
        if a.dofs().is_empty() && b.dofs().is_empty() {
            return Err(Error::model(
                item,
                "b",
                "both markers are on the ground; a spring needs at least one moving body",
            ));
        }
        let axes = |m: &SpatialMarker, k: usize| m.axis(k).expect("a frame").value(&self.q0);
        let xb = b.fixed_direction(&self.q0, &axes(&a, 0)).expect("a frame");
        let pairs = [
            [a.axis(0).expect("a frame"), xb.clone()],
            [a.axis(1).expect("a frame"), xb],
        ];
        // φ₀ is b's frame's angle from a's about z_a, as in the plane; φ counts from the start
        let start = axes(&a, 1).dot(&axes(&b, 0)).atan2(axes(&a, 0).dot(&axes(&b, 0)));
        let rest_angle = rest_angle.map_or(Ok(0.0), |r| finite(item, "rest_angle", r).map(|r| r - start))?;
        Ok(Spring {
            name: item.to_string(),
            kind: SpringKind::SpatialTorsion {
                pairs: Box::new(pairs),
                split: a.dofs().len(),
                stiffness: non_negative(item, "stiffness", *stiffness)?,
                damping: non_negative(item, "damping", *damping)?,
                rest_angle,
            },
            dofs: a.dofs().into_iter().chain(b.dofs()).collect(),
        })
    }

    /// The contact `c` of a beam's surface with a solid cylinder (a circle's section about the
    /// marker's z axis, of `length` or unbounded) or a plane (through a line and the marker's z
    /// axis), on the ground or on a rigid body.
    fn contact(&self, c: &ContactSpec) -> Result<SpatialContact> {
        let item = c.name.as_str();
        let beam = self.beam_index(item, "beam", &c.beam)?;
        // the obstacle's point and frame: global, or in its body's frame about the body's centre
        let mut carrier = None;
        let mut place = |at: &MarkerSpec| -> Result<(Vec3, Matrix3<f64>)> {
            match self.marker(item, "obstacle.at", at)? {
                m @ SpatialMarker::Ground { .. } => Ok((m.position(&self.q0), self.global_frame(&m))),
                SpatialMarker::Body {
                    first_dof,
                    local,
                    frame,
                } => {
                    carrier = Some(first_dof);
                    Ok((local, frame))
                }
                SpatialMarker::Beam(_) => Err(Error::model(
                    item,
                    "obstacle.at",
                    "an obstacle is on the ground or on a rigid body, not on a beam",
                )),
            }
        };
        let obstacle = match &c.obstacle {
            ObstacleSpec::Circle { at, radius, length } => {
                let (centre, frame) = place(at)?;
                SpatialObstacle::Cylinder {
                    centre,
                    axis: frame.column(2).into(),
                    radius: non_negative(item, "obstacle.radius", *radius)?,
                    half_length: match length {
                        Some(l) => positive(item, "obstacle.length", *l)? / 2.0,
                        None => f64::INFINITY,
                    },
                }
            }
            ObstacleSpec::Line { at, angle } => {
                let (point, frame) = place(at)?;
                let (s, c) = finite(item, "obstacle.angle", *angle)?.sin_cos();
                SpatialObstacle::Plane {
                    point,
                    normal: frame * Vec3::new(-s, c, 0.0),
                }
            }
            ObstacleSpec::Beam { .. } => {
                return Err(planar_only(
                    item,
                    "obstacle.shape",
                    "contact between beams is a contact",
                ))
            }
        };
        let (stiffness, damping, friction, offset) = contact_law(c, self.beams[beam].section.surface())?;
        Ok(SpatialContact {
            name: c.name.clone(),
            beam,
            obstacle,
            carrier,
            stiffness,
            damping,
            friction,
            offset,
        })
    }

    /// The load of `item` at the body marker `at`: a force F [N] at its point and a torque n
    /// [N·m], global or (`follower`) in the marker's frame, scaled by `function`.
    fn body_load(
        &self,
        item: &str,
        at: &MarkerSpec,
        (force, torque): (Vec3, Vec3),
        follower: bool,
        function: &TimeFunction,
    ) -> Result<Load> {
        function.validate().map_err(|m| Error::model(item, "function", m))?;
        let SpatialMarker::Body {
            first_dof,
            local,
            frame,
        } = self.marker(item, "at", at)?
        else {
            unreachable!("a body's marker")
        };
        let (force, torque) = if follower {
            // in the body frame; the torque about its centre
            let f = frame * force;
            (f, local.cross(&f) + frame * torque)
        } else {
            (force, torque)
        };
        Ok(Load {
            name: item.to_string(),
            kind: LoadKind::SpatialBody {
                first_dof,
                forms: Box::new(quadratic_forms(&local)),
                force,
                torque,
                follower,
                function: function.clone(),
            },
            dofs: (first_dof..first_dof + 7).collect(),
        })
    }

    /// The load `l`: a force fixed in space at a beam point, Sᵀ F₀, or a distributed load along a
    /// beam, Σ ∫ Sᵀ w₀ dx, each scaled by f(t).
    fn load(&self, l: &LoadSpec) -> Result<Load> {
        let item = l.name();
        let (entries, place, function) = match l {
            LoadSpec::Force {
                at,
                force,
                follower,
                function,
                ..
            } => {
                let MarkerSpec::Beam { beam, arc_length } = at else {
                    if let MarkerSpec::Body { .. } = at {
                        let f = spatial_vector(item, "force", force)?;
                        return self.body_load(item, at, (f, Vec3::zeros()), *follower, function);
                    }
                    return Err(Error::model(
                        item,
                        "at",
                        "a load on the ground has no effect; attach it to a beam or a body",
                    ));
                };
                if *follower {
                    return Err(planar_only(
                        item,
                        "follower",
                        "a follower force on a beam point (the cable has no frame to turn it with) is a load",
                    ));
                }
                let (bi, at) = self.beam_location(item, "at", beam, *arc_length)?;
                let point = self.beams[bi].point(at);
                let f = spatial_vector(item, "force", force)?;
                let entries = point
                    .position_weights()
                    .iter()
                    .enumerate()
                    .flat_map(|(i, w)| (0..3).map(move |k| (3 * i + k, w * f[k])))
                    .map(|(local, v)| (point.dofs()[local], v))
                    .collect();
                (entries, LoadPlace::At { beam: bi, point: at }, function)
            }
            LoadSpec::Distributed {
                beam, load, function, ..
            } => {
                let bi = self.beam_index(item, "beam", beam)?;
                let b = &self.beams[bi];
                let w = spatial_vector(item, "load", load)?;
                let mut entries = Vec::new();
                for (el, dofs) in b.element_dofs.iter().enumerate() {
                    let q = AncfCable3d::uniform_load(b.geometry.element_length(el), w);
                    entries.extend(dofs.iter().zip(q.iter()).map(|(&d, &v)| (d, v)));
                }
                (entries, LoadPlace::Along { beam: bi, load: w }, function)
            }
            LoadSpec::Moment {
                at,
                moment,
                follower,
                function,
                ..
            } => {
                if !matches!(at, MarkerSpec::Body { .. }) {
                    return Err(planar_only(
                        item,
                        "at",
                        "a moment on a beam point (the cable holds none about its tangent) is a load",
                    ));
                }
                let n = Vec3::from(moment.spatial());
                checks::finite(item, "moment", n.norm())?;
                return self.body_load(item, at, (Vec3::zeros(), n), *follower, function);
            }
            LoadSpec::MovingForce { .. } => return Err(planar_only(item, "type", "a moving force is a load")),
        };
        function.validate().map_err(|m| Error::model(item, "function", m))?;
        Ok(Load {
            name: item.to_string(),
            kind: LoadKind::Pattern {
                entries,
                place,
                function: function.clone(),
            },
            dofs: Vec::new(),
        })
    }
}
