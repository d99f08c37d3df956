//! Sensors of the assembled system: what each one evaluates (marker kinematics, beam section
//! state and fibre stress, joint reactions) and the row of values it appends at every output.

use super::constraint::ConstraintKind;
use super::marker::Marker;
use super::section_forces::State;
use super::spatial_marker::SpatialMarker;
use super::stress::{fibre_stress, BalanceCache, BeamSection};
use super::System;

/// What a sensor of the assembled system evaluates.
#[derive(Clone, Debug)]
pub enum SensorKind {
    /// Position of a marker point [m].
    Position(Marker),
    /// Position (x, y, z) [m] of a point of a spatial model.
    SpatialPosition(SpatialMarker),
    /// Velocity [m/s] of a point of a spatial model.
    SpatialVelocity(SpatialMarker),
    /// Acceleration [m/s²] of a point of a spatial model.
    SpatialAcceleration(SpatialMarker),
    /// Position of a marker point [m] in the frame of a second marker.
    RelativePosition(Marker, Marker),
    /// Distance [m] of a beam point from the chord through the beam's first and last points
    /// (markers in that order), positive to the chord's left.
    ChordDeflection {
        /// The observed point.
        point: Marker,
        /// The beam's first and last points.
        ends: [Marker; 2],
    },
    /// Velocity of a marker point [m/s].
    Velocity(Marker),
    /// Acceleration of a marker point [m/s²].
    Acceleration(Marker),
    /// Section state of a beam: ε − ε₀, κ − κ₀, axial force and bending moment (of a spatial
    /// beam: ε, |κ|, N and |M|).
    BeamStrain(BeamSection),
    /// Reaction (F_x, F_y, M_z) of a joint on its first marker's body.
    Reaction {
        /// Index of the joint in [`System::constraints`].
        constraint: usize,
    },
    /// Gap, normal and friction force and contact point of a contact.
    Contact {
        /// Index of the contact in [`System::contacts`].
        contact: usize,
    },
    /// Gap, force (and a zero friction force) and arc length of a point contact.
    PointContact {
        /// Index of the contact in [`System::point_contacts`].
        contact: usize,
    },
    /// s, ṡ, normal and tangential force of a sliding joint.
    Sliding {
        /// Index of the joint in [`System::constraints`].
        constraint: usize,
    },
    /// Fibre stress σ = N/A − M_z y/I + M_y z/I [Pa] of a beam.
    BeamStress {
        /// Where and how (where it follows a point, its place is found at each output).
        section: BeamSection,
        /// The fibre (y, z) [m] in the section's frame (None: the largest stress around it).
        fibre: Option<[f64; 2]>,
        /// The point it follows, if any.
        follows: Option<Follow>,
    },
}

/// A moving point of a beam that a sensor's section follows, at `offset` [m] along the beam.
#[derive(Clone, Copy, Debug)]
pub struct Follow {
    /// The point's kind and index.
    pub point: MovingPoint,
    /// Distance along the beam from the point [m].
    pub offset: f64,
}

/// A point that moves along a beam.
#[derive(Clone, Copy, Debug)]
pub enum MovingPoint {
    /// A contact's point (index in [`System::contacts`]).
    Contact(usize),
    /// A sliding joint's s (index in [`System::constraints`]).
    Sliding(usize),
    /// A point contact's s(t) (index in [`System::point_contacts`]).
    PointContact(usize),
}

/// A sensor of the assembled system and the columns it writes.
#[derive(Clone, Debug)]
pub struct Sensor {
    /// Name of the sensor.
    pub name: String,
    /// Column names: `<name>_<suffix>`, or the sensor name alone for a one-column quantity.
    pub columns: Vec<String>,
    /// SI unit of each column.
    pub units: Vec<&'static str>,
    /// The quantity's type (see [`crate::model::SensorQuantity::kind`]).
    pub quantity: &'static str,
    /// What it evaluates.
    pub kind: SensorKind,
    /// Time between its outputs [s] (see [`crate::model::SensorSpec::output_interval`]).
    pub output_interval: Option<f64>,
}

impl System {
    /// Number of sensor columns.
    pub fn sensor_width(&self) -> usize {
        self.sensors.iter().map(|s| s.columns.len()).sum()
    }

    /// Appends the values at the state `s` of every sensor `due`, NaN for the others.
    pub fn record_sensors(&self, s: &State, due: &[bool], out: &mut Vec<f64>) {
        let mut cache = BalanceCache::default();
        let (q, v, a) = (s.q, s.v, s.a);
        let mut contacts = None;
        for (sensor, &due) in self.sensors.iter().zip(due) {
            if !due {
                out.extend(sensor.columns.iter().map(|_| f64::NAN));
                continue;
            }
            match &sensor.kind {
                SensorKind::Position(m) => {
                    let p = m.kinematics(q).position;
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::SpatialPosition(m) => out.extend_from_slice(m.position(q).as_slice()),
                SensorKind::SpatialVelocity(m) => out.extend_from_slice(m.velocity(q, v).as_slice()),
                SensorKind::SpatialAcceleration(m) => out.extend_from_slice(m.acceleration(q, v, a).as_slice()),
                SensorKind::RelativePosition(m, frame) => {
                    let (k, f) = (m.kinematics(q), frame.kinematics(q));
                    let (d, axis) = (k.position - f.position, f.direction.normalize());
                    out.extend_from_slice(&[axis.dot(&d), axis.perp(&d)]);
                }
                SensorKind::ChordDeflection { point, ends } => {
                    let p = point.kinematics(q).position;
                    let (a, b) = (ends[0].kinematics(q).position, ends[1].kinematics(q).position);
                    out.push((b - a).normalize().perp(&(p - a)));
                }
                SensorKind::Velocity(m) => {
                    let p = m.velocity(q, v);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::Acceleration(m) => {
                    let p = m.acceleration(q, v, a);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::BeamStrain(section) => {
                    let v = self.section_values(section, s, &mut cache);
                    let [(ky, kz), (my, mz)] = [v.curvature, v.bending_moment].map(|[y, z]| (y, z));
                    out.extend_from_slice(&if self.dimension == 3 {
                        [v.strain, ky.hypot(kz), v.axial_force, my.hypot(mz)]
                    } else {
                        [v.strain, kz, v.axial_force, mz]
                    });
                }
                SensorKind::BeamStress {
                    section,
                    fibre,
                    follows,
                } => {
                    let mut section = *section;
                    if let Some(f) = follows {
                        let along = match f.point {
                            MovingPoint::Contact(k) => {
                                contacts.get_or_insert_with(|| self.contact_resultants(q, v))[k].arc_length
                            }
                            MovingPoint::Sliding(k) => match &self.constraints[k].kind {
                                ConstraintKind::Sliding(j) => q[j.coordinate],
                                _ => f64::NAN,
                            },
                            MovingPoint::PointContact(k) => self.point_contacts[k].position.value(s.t),
                        };
                        match self.beams[section.beam].locate(along + f.offset) {
                            Some(point) => section.point = point,
                            None => {
                                out.push(f64::NAN);
                                continue;
                            }
                        }
                    }
                    let v = self.section_values(&section, s, &mut cache);
                    let (spec, spatial) = self.beam_section(section.beam);
                    out.push(fibre_stress(spec, spatial, v.axial_force, v.bending_moment, *fibre));
                }
                SensorKind::Reaction { constraint } => {
                    let c = &self.constraints[*constraint];
                    out.extend_from_slice(
                        &c.kind.reaction(q, s.t, &s.lambda[c.row..c.row + c.kind.rows()])[..self.reaction_width()],
                    );
                }
                SensorKind::Contact { contact } => {
                    let r = &contacts.get_or_insert_with(|| self.contact_resultants(q, v))[*contact];
                    out.extend_from_slice(&[r.gap, r.normal, r.friction, r.arc_length]);
                }
                SensorKind::PointContact { contact } => match self.point_contacts[*contact].touch(q, v, s.t) {
                    Some(touch) => out.extend_from_slice(&[touch.gap, touch.force, 0.0, touch.arc_length]),
                    None => out.extend_from_slice(&[f64::NAN, 0.0, 0.0, f64::NAN]),
                },
                SensorKind::Sliding { constraint } => {
                    let c = &self.constraints[*constraint];
                    if let ConstraintKind::Sliding(j) = &c.kind {
                        let (normal, tangential) = j.forces_on_marker(q, &s.lambda[c.row..]);
                        out.extend_from_slice(&[q[j.coordinate], v[j.coordinate], normal, tangential]);
                    }
                }
            }
        }
    }
}
