//! Construction of a system's parts from a [`ModelSpec`]: beams and their elements, rigid bodies,
//! markers, then (in [`joints`]) the welds at beam corners and the joints, (in [`forces`]) the
//! loads and spring–dampers, and the sensors. Every model value is checked as it is built; an
//! error names the item and the parameter, the value found and what is allowed.

mod forces;
mod joints;
mod sensors;
mod spatial;
#[cfg(test)]
mod tests;

use super::beam::{BeamElements, LumpedMass};
use super::checks::{finite, named, names, non_negative, planar_angle, planar_vector, positive};
use super::constraint::Constraint;
use super::contact::Contact;
use super::force::{Load, Spring};
use super::marker::Marker;
use super::point_contact::PointContact;
use super::{Beam, RigidBody, Sensor};
use crate::element::ancf_beam_2d::{AncfBeam2d, BeamProperties};
use crate::element::hermite::HermiteShape;
use crate::error::{Error, Result};
use crate::geometry::BeamGeometry;
use crate::math::{Vec2, Vec8};
use crate::model::{
    AxialVector, BeamSpec, BeamVelocity, BodyVelocity, ContactSpec, Friction, Inertia, MarkerSpec, ModelSpec,
    SectionSpec,
};

/// The parts of a system built from a model, before assembly; coordinates are numbered beams
/// first, then rigid bodies, and constraint rows corner welds first, then joints.
pub(super) struct SystemParts {
    pub dimension: crate::model::Dimension,
    pub beams: Vec<Beam>,
    pub spatial_beams: Vec<super::SpatialBeam>,
    pub rigid_bodies: Vec<RigidBody>,
    pub spatial_bodies: Vec<super::spatial_body::SpatialBody>,
    pub constraints: Vec<Constraint>,
    pub loads: Vec<Load>,
    pub springs: Vec<Spring>,
    pub contacts: Vec<Contact>,
    pub spatial_contacts: Vec<crate::system::spatial_contact::SpatialContact>,
    pub point_contacts: Vec<PointContact>,
    pub sensors: Vec<Sensor>,
    pub gravity: crate::math::Vec3,
    pub q0: Vec<f64>,
    pub v0: Vec<f64>,
}

/// Builds the parts in order, so that markers and joints can refer to the beams and bodies
/// already built and to their initial coordinates q₀.
struct PartsBuilder<'a> {
    spec: &'a ModelSpec,
    beams: Vec<Beam>,
    rigid_bodies: Vec<RigidBody>,
    q0: Vec<f64>,
    v0: Vec<f64>,
    /// Tolerance for "coincident" joint points [m].
    position_tolerance: f64,
    /// Whether the parts are built only to check the model (no elements).
    check_only: bool,
}

impl PartsBuilder<'_> {
    /// Adds beam `b`: its nodes' coordinates and initial velocities, and its elements.
    fn add_beam(&mut self, b: &crate::model::BeamSpec) -> Result<()> {
        let item = b.name.as_str();
        let geometry = BeamGeometry::new(item, &b.points, &b.elements)?;
        let (e, section, props) = beam_properties(b, geometry.length())?;
        let first_dof = self.q0.len();
        let nodes = geometry.start_nodes();
        self.q0.extend(start_coordinates(b, &nodes)?.iter().flatten());
        self.v0.extend(initial_velocities(b, &nodes)?.iter().flatten());
        let element_dofs: Vec<[usize; 8]> = (0..geometry.elements())
            .map(|el| {
                let [n0, n1] = geometry.element_nodes(el);
                core::array::from_fn(|k| first_dof + 4 * if k < 4 { n0 } else { n1 } + k % 4)
            })
            .collect();
        let stress_free = geometry.stress_free_coordinates(&b.reference_shape)?;
        // a check builds no element: what it checks is decided by the geometry and the section
        let elements: Vec<_> = (0..if self.check_only { 0 } else { geometry.elements() })
            .map(|el| {
                let [n0, n1] = geometry.element_nodes(el);
                let start = Vec8::from_iterator(nodes[n0].iter().chain(&nodes[n1]).copied());
                AncfBeam2d::new(
                    geometry.element_length(el),
                    props,
                    b.axial_strain,
                    b.curvature,
                    b.integration,
                    &stress_free[el],
                )
                .starting_from(&start)
            })
            .collect();
        let mut point_masses = Vec::with_capacity(b.point_masses.len());
        for (k, p) in b.point_masses.iter().enumerate() {
            let parameter = format!("point_masses[{k}]");
            let mass = positive(item, &format!("{parameter}.mass"), p.mass)?;
            let (element, xi) = match geometry.locate_for(item, &format!("{parameter}.arc_length"), p.arc_length)? {
                (el, xi) if xi > 1.0 - 1e-12 && el + 1 < geometry.elements() => (el + 1, 0.0),
                (el, xi) if xi > 1.0 - 1e-12 => (el, 1.0),
                (el, xi) if xi < 1e-12 => (el, 0.0),
                point => point,
            };
            point_masses.push(LumpedMass {
                element,
                xi,
                shape: HermiteShape::at(xi, geometry.element_length(element)),
                mass,
            });
        }
        self.beams.push(Beam {
            name: b.name.clone(),
            geometry,
            elements: BeamElements::new(elements),
            element_dofs,
            first_dof,
            youngs_modulus: e,
            section,
            point_masses,
        });
        Ok(())
    }

    /// Adds rigid body `r` with its initial coordinates and velocities.
    fn add_rigid_body(&mut self, r: &crate::model::RigidBodySpec) -> Result<()> {
        let item = r.name.as_str();
        let mass = positive(item, "mass", r.mass)?;
        // a body that cannot turn (on a prismatic joint, welded) needs no inertia; one that can and
        // has none makes the start-up's matrix singular, which is reported there
        let Inertia::AboutZ(inertia) = r.inertia else {
            return Err(Error::model(
                item,
                "inertia",
                "a planar model (dimension = 2) takes the inertia J about z, one number",
            ));
        };
        let inertia = non_negative(item, "inertia", inertia)?;
        let position = planar_vector(item, "position", &r.position)?;
        let angle = planar_angle(item, "angle", &r.angle)?;
        let BodyVelocity::Planar(velocity) = r.velocity else {
            return Err(Error::model(
                item,
                "velocity",
                "a planar model (dimension = 2) takes the velocity [vx, vy, ω]",
            ));
        };
        for (k, v) in velocity.iter().enumerate() {
            finite(item, &format!("velocity[{k}]"), *v)?;
        }
        let first_dof = self.q0.len();
        self.q0.extend_from_slice(&[position.x, position.y, angle]);
        self.v0.extend_from_slice(&velocity);
        self.rigid_bodies.push(RigidBody {
            name: r.name.clone(),
            first_dof,
            mass,
            inertia,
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

    /// Index of the rigid body named `name`, for the error of `item`'s `parameter`.
    fn body_index(&self, item: &str, parameter: &str, name: &str) -> Result<usize> {
        let names = self.rigid_bodies.iter().map(|b| b.name.as_str());
        named(("rigid body", "rigid bodies"), names, item, parameter, name)
    }

    /// The point (element, ξ) at reference arc length `s` of beam `beam`.
    fn locate(&self, item: &str, parameter: &str, beam: usize, s: f64) -> Result<(usize, f64)> {
        self.beams[beam].geometry.locate_for(item, parameter, s)
    }

    /// The marker that `m` declares, its numbers checked.
    fn resolve_marker(&self, item: &str, parameter: &str, m: &MarkerSpec) -> Result<Marker> {
        match m {
            MarkerSpec::Ground { position, angle } => Ok(Marker::ground(
                planar_vector(item, &format!("{parameter}.position"), position)?,
                planar_angle(item, &format!("{parameter}.angle"), angle)?,
            )),
            MarkerSpec::Body { body, local, angle } => {
                let b = &self.rigid_bodies[self.body_index(item, &format!("{parameter}.body"), body)?];
                Ok(Marker::Rigid {
                    dofs: [b.first_dof, b.first_dof + 1, b.first_dof + 2],
                    local: planar_vector(item, &format!("{parameter}.local"), local)?,
                    angle: planar_angle(item, &format!("{parameter}.angle"), angle)?,
                })
            }
            MarkerSpec::Beam { beam, arc_length } => {
                let bi = self.beam_index(item, &format!("{parameter}.beam"), beam)?;
                let point = self.locate(item, &format!("{parameter}.arc_length"), bi, *arc_length)?;
                self.beam_marker(item, parameter, bi, point)
            }
        }
    }

    /// The marker at the point (element, ξ) of beam `beam`; its direction is the beam's tangent. A
    /// ξ within 1e-12 of a node (an arc length summed from a curve's pieces) is the node.
    fn beam_marker(&self, item: &str, parameter: &str, beam: usize, (el, xi): (usize, f64)) -> Result<Marker> {
        let xi = match xi {
            x if x < 1e-12 => 0.0,
            x if x > 1.0 - 1e-12 => 1.0,
            x => x,
        };
        let b = &self.beams[beam];
        let shape = HermiteShape::at(xi, b.geometry.element_length(el));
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
            xi,
            shape,
            reference_direction: d0.normalize(),
            reference_angle: d0.y.atan2(d0.x),
        })
    }
}

/// Validates `spec` and builds the system's parts: beams, then rigid bodies, then the welds at
/// the beams' corners and the joints in order of their rows, loads, springs and sensors. With
/// `check_only` the beams' elements are left out (every check holds without them).
pub(super) fn build_parts(spec: &ModelSpec, check_only: bool) -> Result<SystemParts> {
    match spec.dimension {
        2 => {}
        3 => return spatial::build_parts(spec, check_only),
        d => {
            return Err(Error::model(
                "model",
                "dimension",
                format!("{d} is not allowed; use 2 (planar) or 3 (spatial)"),
            ))
        }
    }
    let gravity = planar_vector("model", "gravity", &spec.gravity)?.push(0.0);
    item_names(spec)?;
    let mut b = PartsBuilder {
        spec,
        beams: Vec::new(),
        rigid_bodies: Vec::new(),
        q0: Vec::new(),
        v0: Vec::new(),
        position_tolerance: 0.0,
        check_only,
    };
    // the model's elements so far, refused at the beam that takes them past the memory
    let mut elements = 0.0;
    for beam in &spec.beams {
        elements += beam.elements.total();
        crate::memory::check_elements(&beam.name, elements)?;
    }
    for beam in &spec.beams {
        b.add_beam(beam)?;
    }
    for body in &spec.rigid_bodies {
        b.add_rigid_body(body)?;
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
        constraints.extend(b.corner_welds(beam, &mut row)?);
    }
    let spec = b.spec;
    for j in &spec.joints {
        let c = b.joint_constraint(j, row)?;
        row += c.kind.rows();
        constraints.push(c);
    }
    let loads = b.spec.loads.iter().map(|l| b.load(l)).collect::<Result<Vec<_>>>()?;
    let springs = b.spec.springs.iter().map(|s| b.spring(s)).collect::<Result<Vec<_>>>()?;
    let contacts = b
        .spec
        .contacts
        .iter()
        .map(|c| b.contact(c))
        .collect::<Result<Vec<_>>>()?;
    let point_contacts = b
        .spec
        .point_contacts
        .iter()
        .map(|c| b.point_contact(c))
        .collect::<Result<Vec<_>>>()?;
    let sensors = b
        .spec
        .sensors
        .iter()
        .map(|s| b.sensor(s, &constraints, &contacts, &point_contacts))
        .collect::<Result<Vec<_>>>()?;
    sensors::distinct_columns(&sensors)?;
    Ok(SystemParts {
        dimension: 2,
        beams: b.beams,
        spatial_beams: Vec::new(),
        rigid_bodies: b.rigid_bodies,
        spatial_bodies: Vec::new(),
        constraints,
        loads,
        springs,
        contacts,
        spatial_contacts: Vec::new(),
        point_contacts,
        sensors,
        gravity,
        q0: b.q0,
        v0: b.v0,
    })
}

/// Checks that the names of each kind of item are distinct and allowed.
fn item_names(spec: &ModelSpec) -> Result<()> {
    names("beams", spec.beams.iter().map(|b| b.name.as_str()))?;
    names("rigid bodies", spec.rigid_bodies.iter().map(|b| b.name.as_str()))?;
    names("joints", spec.joints.iter().map(|j| j.name()))?;
    names("loads", spec.loads.iter().map(|l| l.name()))?;
    names("springs", spec.springs.iter().map(|s| s.name()))?;
    names(
        "contacts",
        spec.contacts
            .iter()
            .map(|c| c.name.as_str())
            .chain(spec.point_contacts.iter().map(|c| c.name.as_str())),
    )?;
    names("sensors", spec.sensors.iter().map(|s| s.name.as_str()))
}

/// Young's modulus E [Pa], the section and the element properties of beam `b` whose mesh is
/// `length` [m] long, each value checked.
fn beam_properties(b: &BeamSpec, length: f64) -> Result<(f64, SectionSpec, BeamProperties)> {
    let item = b.name.as_str();
    let e = positive(item, "youngs_modulus", b.youngs_modulus)?;
    let rho = positive(item, "density", b.density)?;
    let section = checked_section(item, &b.section)?;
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
        axial_stiffness: e * section.area,
        bending_stiffness: e * section.second_moment,
        mass_per_length: rho * section.area,
        damping_beta: beta,
        prestrain: prestrain(b, length)?,
    };
    Ok((e, section, props))
}

/// `section` if its area and second moment are positive and its fibres lie on either side of the
/// centre line.
/// The law of contact `c` checked, (k [N/m²], c [N·s/m²], friction, offset h [m]), the offset
/// the section's `surface` [m] where none is given.
fn contact_law(c: &ContactSpec, surface: f64) -> Result<(f64, f64, Option<Friction>, f64)> {
    let item = c.name.as_str();
    if let Some(f) = &c.friction {
        non_negative(item, "friction.coefficient", f.coefficient)?;
        positive(item, "friction.regularization_velocity", f.regularization_velocity)?;
    }
    Ok((
        positive(item, "stiffness", c.stiffness)?,
        non_negative(item, "damping", c.damping)?,
        c.friction,
        match c.offset {
            Some(offset) => non_negative(item, "offset", offset)?,
            None => surface,
        },
    ))
}

fn checked_section(item: &str, section: &SectionSpec) -> Result<SectionSpec> {
    positive(item, "section.area", section.area)?;
    positive(item, "section.second_moment", section.second_moment)?;
    positive(item, "section.fibre_top", section.fibre_top)?;
    if !(section.fibre_bottom.is_finite() && section.fibre_bottom < 0.0) {
        return Err(Error::model(
            item,
            "section.fibre_bottom",
            format!(
                "{} is not allowed; it must be a finite number < 0 [m]",
                section.fibre_bottom
            ),
        ));
    }
    Ok(*section)
}

/// The axial pre-strain of beam `b` whose mesh is `length` [m] long: `prestrain` (finite, above
/// −1), or the strain of the stretch L/L₀ for a `natural_length` L₀.
fn prestrain(b: &BeamSpec, length: f64) -> Result<f64> {
    let item = b.name.as_str();
    match b.natural_length {
        Some(_) if b.prestrain != 0.0 => Err(Error::model(
            item,
            "natural_length",
            "give prestrain or natural_length, not both",
        )),
        Some(natural) if natural.is_finite() && natural > 0.0 => Ok(b.axial_strain.of_stretch(length / natural)),
        Some(natural) => Err(Error::model(
            item,
            "natural_length",
            format!("{natural} is not allowed; it must be a positive length [m]"),
        )),
        None if b.prestrain.is_finite() && b.prestrain > -1.0 => Ok(b.prestrain),
        None => Err(Error::model(
            item,
            "prestrain",
            format!("{} is not allowed; it must be a finite strain above −1", b.prestrain),
        )),
    }
}

/// The initial [ẋ, ẏ, ẋ′, ẏ′] of every node of beam `b`, whose start nodes are `nodes`.
/// The coordinates beam `b` starts at: its `node_coordinates`, checked against the mesh's `nodes`,
/// or the nodes themselves.
fn start_coordinates<'a>(b: &'a BeamSpec, nodes: &'a [[f64; 4]]) -> Result<&'a [[f64; 4]]> {
    let Some(given) = &b.node_coordinates else {
        return Ok(nodes);
    };
    let item = b.name.as_str();
    if given.len() != nodes.len() {
        return Err(Error::model(
            item,
            "node_coordinates",
            format!(
                "{} rows given; the mesh has {} nodes (a corner's node once for each segment it ends or starts)",
                given.len(),
                nodes.len()
            ),
        ));
    }
    for (j, row) in given.iter().enumerate() {
        for (k, x) in row.iter().enumerate() {
            finite(item, &format!("node_coordinates[{j}][{k}]"), *x)?;
        }
        if row[2] == 0.0 && row[3] == 0.0 {
            return Err(Error::model(
                item,
                format!("node_coordinates[{j}]"),
                "the slope (∂x/∂s, ∂y/∂s) is zero; a node's slope is the centre line's tangent, about unit length",
            ));
        }
    }
    Ok(given)
}

fn initial_velocities(b: &BeamSpec, nodes: &[[f64; 4]]) -> Result<Vec<[f64; 4]>> {
    let item = b.name.as_str();
    match &b.velocity {
        None => Ok(vec![[0.0; 4]; nodes.len()]),
        Some(BeamVelocity::RigidBody {
            translation,
            angular,
            about,
        }) => {
            let translation = planar_vector(item, "velocity.translation", translation)?;
            let about = match about {
                Some(c) => planar_vector(item, "velocity.about", c)?,
                None => Vec2::new(nodes[0][0], nodes[0][1]),
            };
            let AxialVector::AboutZ(w) = *angular else {
                return Err(Error::model(
                    item,
                    "velocity.angular",
                    "a vector [ωx, ωy, ωz] is a spatial model's; a planar model takes ω about z",
                ));
            };
            let w = finite(item, "velocity.angular", w)?;
            Ok(nodes
                .iter()
                .map(|[x, y, dx, dy]| {
                    [
                        translation[0] - w * (y - about[1]),
                        translation[1] + w * (x - about[0]),
                        -w * dy,
                        w * dx,
                    ]
                })
                .collect())
        }
        Some(BeamVelocity::Nodes { values }) => {
            if values.len() != nodes.len() {
                return Err(Error::model(
                    item,
                    "velocity.values",
                    format!(
                        "{} rows given; the mesh has {} nodes (a corner's node once for each segment it ends or starts), one row [ẋ, ẏ, ẋ′, ẏ′] each",
                        values.len(),
                        nodes.len()
                    ),
                ));
            }
            for (i, row) in values.iter().enumerate() {
                for (k, &x) in row.iter().enumerate() {
                    finite(item, &format!("velocity.values[{i}][{k}]"), x)?;
                }
            }
            Ok(values.clone())
        }
    }
}
