//! The sensors of a model: what each measures, where, and the columns it gives.

use super::PartsBuilder;
use crate::element::ancf_beam_2d::StressCurvature;
use crate::error::{Error, Result};
use crate::model::{MarkerSpec, SensorQuantity, SensorSpec, StressMethod};
use crate::system::checks::{self, finite, positive};
use crate::system::constraint::Constraint;
use crate::system::constraint::ConstraintKind;
use crate::system::contact::Contact;
use crate::system::point_contact::PointContact;
use crate::system::stress::BeamSection;
use crate::system::{Follow, MovingPoint, Sensor, SensorKind};

impl PartsBuilder<'_> {
    /// The section of a sensor at reference arc length `s` of the beam named `beam`.
    fn beam_section(
        &self,
        item: &str,
        beam: &str,
        s: f64,
        method: StressMethod,
        curvature: StressCurvature,
    ) -> Result<BeamSection> {
        let bi = self.beam_index(item, "quantity.beam", beam)?;
        Ok(BeamSection {
            beam: bi,
            point: self.locate(item, "quantity.arc_length", bi, s)?,
            method,
            curvature,
        })
    }

    /// The contact or sliding joint named `name` on beam `bi`, whose point a sensor follows.
    fn moving_point(
        &self,
        item: &str,
        bi: usize,
        name: &str,
        constraints: &[Constraint],
        contacts: &[Contact],
        point_contacts: &[PointContact],
    ) -> Result<MovingPoint> {
        if let Some(k) = contacts.iter().position(|c| c.name == name && c.beam == bi) {
            return Ok(MovingPoint::Contact(k));
        }
        if let Some(k) = point_contacts.iter().position(|c| c.name == name && c.beam == bi) {
            return Ok(MovingPoint::PointContact(k));
        }
        let on_beam = |c: &Constraint| matches!(&c.kind, ConstraintKind::Sliding(j) if j.beam == bi);
        if let Some(k) = constraints.iter().position(|c| c.name == name && on_beam(c)) {
            return Ok(MovingPoint::Sliding(k));
        }
        let known: Vec<&str> = (contacts.iter().filter(|c| c.beam == bi).map(|c| c.name.as_str()))
            .chain(point_contacts.iter().filter(|c| c.beam == bi).map(|c| c.name.as_str()))
            .chain(constraints.iter().filter(|c| on_beam(c)).map(|c| c.name.as_str()))
            .collect();
        Err(Error::model(
            item,
            "quantity.follows",
            format!(
                "no contact or sliding joint named '{name}' on beam '{}'; those on it are {known:?}",
                self.beams[bi].name
            ),
        ))
    }

    /// The sensor that `s` declares, with its column names and units; a reaction names one of `constraints`.
    pub(super) fn sensor(
        &self,
        s: &SensorSpec,
        constraints: &[Constraint],
        contacts: &[Contact],
        point_contacts: &[PointContact],
    ) -> Result<Sensor> {
        let item = s.name.as_str();
        let kind = match &s.quantity {
            SensorQuantity::Position {
                at: marker,
                relative_to,
            } => {
                let marker = self.resolve_marker(item, "quantity.at", marker)?;
                match relative_to {
                    None => SensorKind::Position(marker),
                    Some(frame) => {
                        SensorKind::RelativePosition(marker, self.resolve_marker(item, "quantity.relative_to", frame)?)
                    }
                }
            }
            SensorQuantity::ChordDeflection { beam, arc_length } => {
                let length = self
                    .beams
                    .iter()
                    .find(|b| &b.name == beam)
                    .ok_or_else(|| Error::model(item, "quantity.beam", format!("no beam named '{beam}'")))?
                    .geometry
                    .length();
                let at = |s: f64| MarkerSpec::Beam {
                    beam: beam.clone(),
                    arc_length: s,
                };
                SensorKind::ChordDeflection {
                    point: self.resolve_marker(item, "quantity.arc_length", &at(*arc_length))?,
                    ends: [
                        self.resolve_marker(item, "quantity.beam", &at(0.0))?,
                        self.resolve_marker(item, "quantity.beam", &at(length))?,
                    ],
                }
            }
            SensorQuantity::Velocity { at: marker } => {
                SensorKind::Velocity(self.resolve_marker(item, "quantity.at", marker)?)
            }
            SensorQuantity::Acceleration { at: marker } => {
                SensorKind::Acceleration(self.resolve_marker(item, "quantity.at", marker)?)
            }
            SensorQuantity::Strain {
                beam,
                arc_length,
                method,
            } => SensorKind::BeamStrain(self.beam_section(
                item,
                beam,
                *arc_length,
                *method,
                StressCurvature::Geometric,
            )?),
            SensorQuantity::Stress {
                beam,
                arc_length,
                follows,
                fibre,
                method,
                curvature,
            } => {
                if *curvature != StressCurvature::Geometric && *method != StressMethod::Curvature {
                    return Err(Error::model(
                        item,
                        "quantity.curvature",
                        "\"small_strain\" sets the curvature of the curvature method; it needs method \"curvature\", not \"equilibrium\"",
                    ));
                }
                let (section, follows) = match follows {
                    None => (self.beam_section(item, beam, *arc_length, *method, *curvature)?, None),
                    Some(point) => {
                        let bi = self.beam_index(item, "quantity.beam", beam)?;
                        let follow = Follow {
                            point: self.moving_point(item, bi, point, constraints, contacts, point_contacts)?,
                            offset: finite(item, "quantity.arc_length", *arc_length)?,
                        };
                        let section = BeamSection {
                            beam: bi,
                            point: (0, 0.0),
                            method: *method,
                            curvature: *curvature,
                        };
                        (section, Some(follow))
                    }
                };
                let b = &self.beams[section.beam];
                let fibre = checks::fibre((item, "quantity.fibre"), (&b.name, &b.section), false, *fibre)?;
                SensorKind::BeamStress {
                    section,
                    fibre,
                    follows,
                }
            }
            SensorQuantity::Reaction { joint } => SensorKind::Reaction {
                constraint: constraints
                    .iter()
                    .position(|c| &c.name == joint)
                    .ok_or_else(|| Error::model(item, "quantity.joint", format!("no joint named '{joint}'")))?,
            },
            SensorQuantity::Contact { contact } => {
                if let Some(k) = contacts.iter().position(|c| &c.name == contact) {
                    SensorKind::Contact { contact: k }
                } else if let Some(k) = point_contacts.iter().position(|c| &c.name == contact) {
                    SensorKind::PointContact { contact: k }
                } else {
                    let known: Vec<&str> = (contacts.iter().map(|c| c.name.as_str()))
                        .chain(point_contacts.iter().map(|c| c.name.as_str()))
                        .collect();
                    return Err(Error::model(
                        item,
                        "quantity.contact",
                        format!("no contact named '{contact}'; contacts are {known:?}"),
                    ));
                }
            }
            SensorQuantity::Sliding { joint } => sliding_sensor(item, joint, constraints)?,
        };
        sensor(s, kind, 2)
    }
}

/// The sensor `s` of a model of `dimension` that evaluates `kind`, with its columns.
pub(super) fn sensor(s: &SensorSpec, kind: SensorKind, dimension: crate::model::Dimension) -> Result<Sensor> {
    let columns = s.quantity.columns(dimension);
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
        output_interval: s
            .output_interval
            .map(|dt| positive(&s.name, "output_interval", dt))
            .transpose()?,
    })
}

/// No two sensors give a column of the same name (sensor `tip` gives `tip_x`, so no other sensor
/// may be named `tip_x`).
pub(super) fn distinct_columns(sensors: &[Sensor]) -> Result<()> {
    let mut owner = std::collections::HashMap::new();
    for s in sensors {
        for c in &s.columns {
            if let Some(first) = owner.insert(c.as_str(), s.name.as_str()) {
                return Err(Error::model(
                    &s.name,
                    "name",
                    format!("its column '{c}' is also a column of sensor '{first}'; rename one of the two sensors"),
                ));
            }
        }
    }
    Ok(())
}

/// The sensor of `item` on the sliding joint `joint` among `constraints`.
pub(super) fn sliding_sensor(item: &str, joint: &str, constraints: &[Constraint]) -> Result<SensorKind> {
    let constraint = constraints
        .iter()
        .position(|c| c.name == joint && c.kind.moves())
        .ok_or_else(|| {
            let known: Vec<&str> = constraints
                .iter()
                .filter(|c| c.kind.moves())
                .map(|c| c.name.as_str())
                .collect();
            Error::model(
                item,
                "quantity.joint",
                format!("no sliding joint named '{joint}'; sliding joints are {known:?}"),
            )
        })?;
    Ok(SensorKind::Sliding { constraint })
}
