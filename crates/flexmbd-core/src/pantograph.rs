//! A pantograph ([`PantographSpec`]) expanded into ordinary items: a rigid body per mass and one
//! for the base, each driven along x at the running speed with its angle held; a spring–damper
//! below each mass; the uplift on the lowest mass; the head's point contact with the wire.
//!
//! The masses start stacked 0.5 m apart below the head, which starts on the wire's surface at
//! its start shape, pressed into it by F/k_c. The springs' rest lengths put the chain in
//! equilibrium there: spring i carries F + g Σ_{j ≤ i} m_j, the last none, and the uplift is
//! F + g Σ m_j, so the head presses the wire with F = F₀ + a v² + b v + c.

use crate::element::hermite::HermiteShape;
use crate::error::{Error, Result};
use crate::geometry::BeamGeometry;
use crate::math::Vec8;
use crate::model::{
    BeamSpec, BodyCoordinate, BodyVelocity, CoordinateSpec, Inertia, JointSpec, LoadSpec, MarkerSpec, ModelSpec,
    PantographSpec, PointContactSpec, RigidBodySpec, Rotation, SensorQuantity, SensorSpec, SpringSpec, Vector,
};
use crate::system::checks::{finite, non_negative, positive};
use crate::time_function::TimeFunction;

/// Spacing of the masses below the head [m] (the springs' lengths; vertical, so they do not matter).
const SPACING: f64 = 0.5;

impl PantographSpec {
    /// The uplift F = F₀ + a v² + b v + c the head presses the wire with [N].
    pub fn contact_force(&self) -> f64 {
        let [a, b, c] = self.aerodynamic;
        self.static_force + a * self.speed * self.speed + b * self.speed + c
    }

    fn check(&self) -> Result<()> {
        let item = self.name.as_str();
        let n = self.masses.len();
        if n == 0 {
            return Err(Error::model(
                item,
                "masses",
                "a pantograph needs at least one mass (its head)",
            ));
        }
        for (field, len) in [
            ("stiffnesses", self.stiffnesses.len()),
            ("dampings", self.dampings.len()),
        ] {
            if len != n {
                return Err(Error::model(
                    item,
                    field,
                    format!("{len} values given for {n} masses; give one for the spring below each mass"),
                ));
            }
        }
        for i in 0..n {
            positive(item, &format!("masses[{i}]"), self.masses[i])?;
            // the last spring may be absent (k = 0): the uplift alone holds the chain
            if i + 1 < n {
                positive(item, &format!("stiffnesses[{i}]"), self.stiffnesses[i])?;
            } else {
                non_negative(item, &format!("stiffnesses[{i}]"), self.stiffnesses[i])?;
            }
            non_negative(item, &format!("dampings[{i}]"), self.dampings[i])?;
        }
        positive(item, "contact_stiffness", self.contact_stiffness)?;
        non_negative(item, "contact_damping", self.contact_damping)?;
        finite(item, "start", self.start)?;
        finite(item, "speed", self.speed)?;
        for (k, v) in self.aerodynamic.iter().enumerate() {
            finite(item, &format!("aerodynamic[{k}]"), *v)?;
        }
        if self.contact_force() <= 0.0 {
            return Err(Error::model(
                item,
                "static_force",
                format!(
                    "the uplift F₀ + a v² + b v + c = {:.4} N must press the head on the wire",
                    self.contact_force()
                ),
            ));
        }
        Ok(())
    }
}

/// The start position [m] of the point at arc length s of `beam` (its start coordinates).
fn start_point(beam: &BeamSpec, item: &str, s: f64) -> Result<[f64; 2]> {
    let geometry = BeamGeometry::new(&beam.name, &beam.points, &beam.elements)?;
    let (element, xi) = geometry.locate_for(item, "start", s)?;
    let nodes = beam.node_coordinates.clone().unwrap_or_else(|| geometry.start_nodes());
    let [a, b] = geometry.element_nodes(element);
    let e = Vec8::from_iterator(nodes[a].iter().chain(&nodes[b]).copied());
    let r = HermiteShape::at(xi, geometry.element_length(element)).position(&e);
    Ok([r.x, r.y])
}

/// The pantograph `spec`'s items, running along its wire among `beams` under `gravity` [m/s²].
pub fn expand(spec: &PantographSpec, beams: &[BeamSpec], gravity: [f64; 2]) -> Result<ModelSpec> {
    spec.check()?;
    let item = spec.name.as_str();
    let wire = beams.iter().find(|b| b.name == spec.wire).ok_or_else(|| {
        let known: Vec<&str> = beams.iter().map(|b| b.name.as_str()).collect();
        Error::model(
            item,
            "wire",
            format!("no beam named '{}'; beams are {known:?}", spec.wire),
        )
    })?;
    let [x0, y_wire] = start_point(wire, item, spec.start)?;
    let force = spec.contact_force();
    let surface = wire.section.surface();
    let g = -gravity[1];
    let n = spec.masses.len();
    let drive = TimeFunction::Linear {
        slope: spec.speed,
        offset: x0,
    };
    let body = |name: &str, y: f64, mass: f64| RigidBodySpec {
        name: name.to_string(),
        mass,
        inertia: Inertia::AboutZ(mass * 1e-2),
        position: [x0, y].into(),
        angle: Rotation::AboutZ(0.0),
        velocity: BodyVelocity::Planar([spec.speed, 0.0, 0.0]),
    };
    let centre = |name: &str| MarkerSpec::Body {
        body: name.to_string(),
        local: Vector::origin(),
        angle: Rotation::AboutZ(0.0),
    };
    let names: Vec<String> = (1..=n)
        .map(|i| format!("{item}.mass.{i}"))
        .chain([format!("{item}.base")])
        .collect();
    let head_y = y_wire - surface + force / spec.contact_stiffness;
    let mut items = ModelSpec {
        gravity: gravity.into(),
        ..ModelSpec::default()
    };
    for (i, name) in names.iter().enumerate() {
        // the base carries no weight the chain needs: any mass, held in every coordinate
        let mass = spec.masses.get(i).copied().unwrap_or(1.0);
        items.rigid_bodies.push(body(name, head_y - SPACING * i as f64, mass));
        let coordinates: &[(BodyCoordinate, &str)] = if i < n {
            &[(BodyCoordinate::X, "run"), (BodyCoordinate::Theta, "level")]
        } else {
            &[
                (BodyCoordinate::X, "run"),
                (BodyCoordinate::Y, "height"),
                (BodyCoordinate::Theta, "level"),
            ]
        };
        for &(coordinate, what) in coordinates {
            let function = match coordinate {
                BodyCoordinate::X => drive.clone(),
                BodyCoordinate::Y => TimeFunction::Constant {
                    value: head_y - SPACING * i as f64,
                },
                BodyCoordinate::Theta => TimeFunction::Constant { value: 0.0 },
                BodyCoordinate::Z => unreachable!("a planar pantograph's bodies have no z"),
            };
            items.joints.push(JointSpec::Prescribed {
                name: format!("{name}.{what}"),
                coordinate: CoordinateSpec::Body {
                    body: name.clone(),
                    coordinate,
                },
                function,
            });
        }
    }
    let mut carried = force;
    for i in 0..n {
        carried += g * spec.masses[i];
        let last = i + 1 == n;
        if spec.stiffnesses[i] == 0.0 && spec.dampings[i] == 0.0 {
            continue;
        }
        let preload = if last { 0.0 } else { carried / spec.stiffnesses[i] };
        items.springs.push(SpringSpec::Translational {
            name: format!("{item}.spring.{}", i + 1),
            a: centre(&names[i + 1]),
            b: centre(&names[i]),
            stiffness: spec.stiffnesses[i],
            damping: spec.dampings[i],
            rest_length: Some(SPACING + preload),
            tension_only: false,
        });
    }
    items.loads.push(LoadSpec::Force {
        name: format!("{item}.uplift"),
        at: centre(&names[n - 1]),
        force: [0.0, carried].into(),
        follower: false,
        function: TimeFunction::default(),
    });
    items.point_contacts.push(PointContactSpec {
        name: format!("{item}.contact"),
        at: centre(&names[0]),
        beam: spec.wire.clone(),
        position: TimeFunction::Linear {
            slope: spec.speed,
            offset: spec.start,
        },
        stiffness: spec.contact_stiffness,
        damping: spec.contact_damping,
        offset: None,
        direction: [0.0, 1.0],
    });
    let sensor = |name: String, quantity| SensorSpec {
        name,
        quantity,
        output_interval: None,
    };
    items.sensors.extend([
        sensor(
            format!("{item}.contact"),
            SensorQuantity::Contact {
                contact: format!("{item}.contact"),
            },
        ),
        sensor(
            format!("{item}.head"),
            SensorQuantity::Position {
                at: centre(&names[0]),
                relative_to: None,
            },
        ),
    ]);
    Ok(items)
}
