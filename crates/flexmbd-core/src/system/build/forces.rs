//! Loads (point forces, moments, moving forces, distributed beam loads) and spring–dampers of a model as the
//! system's generalized forces, with the coordinates their state-dependent parts couple.

use super::{contact_law, PartsBuilder};
use crate::element::ancf_beam_2d::AncfBeam2d;
use crate::error::{Error, Result};
use crate::math::{Vec2, Vec3};
use crate::model::{AxialVector, ContactSpec, LoadSpec, ObstacleSpec, PointContactSpec, SpringSpec};
use crate::system::checks::{finite, non_negative, planar_vector, positive};
use crate::system::contact::{Contact, Obstacle};
use crate::system::force::{Load, LoadKind, LoadPlace, MovingForce, PointForce, Spring, SpringKind};
use crate::system::marker::Marker;
use crate::system::point_contact::PointContact;

impl PartsBuilder<'_> {
    /// The load that `l` declares (the state-dependent part keeps its coordinates).
    pub(super) fn load(&self, l: &LoadSpec) -> Result<Load> {
        let item = l.name();
        let moving = |m: Marker| -> Result<Marker> {
            if m.dofs().is_empty() {
                Err(Error::model(
                    item,
                    "at",
                    "a load on the ground has no effect; attach it to a body or a beam",
                ))
            } else {
                Ok(m)
            }
        };
        let (kind, dofs) = match l {
            LoadSpec::Force {
                at: marker,
                force,
                follower,
                function,
                ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let m = moving(self.resolve_marker(item, "at", marker)?)?;
                let f = planar_vector(item, "force", force)?;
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
                at: marker,
                moment,
                function,
                ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let AxialVector::AboutZ(moment) = *moment else {
                    return Err(Error::model(
                        item,
                        "moment",
                        "a planar model's moment is a number M [N·m] about z; [Mx, My, Mz] is a spatial model's",
                    ));
                };
                let m = moving(self.resolve_marker(item, "at", marker)?)?;
                let dofs = m.dofs().to_vec();
                (
                    LoadKind::Moment {
                        marker: m,
                        moment: finite(item, "moment", moment)?,
                        function: function.clone(),
                    },
                    dofs,
                )
            }
            LoadSpec::MovingForce {
                beam,
                position,
                force,
                function,
                ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                position.validate().map_err(|m| Error::model(item, "position", m))?;
                let bi = self.beam_index(item, "beam", beam)?;
                let b = &self.beams[bi];
                let f = Vec2::new(finite(item, "force[0]", force[0])?, finite(item, "force[1]", force[1])?);
                (
                    LoadKind::Moving(MovingForce {
                        beam: bi,
                        geometry: b.geometry.clone(),
                        element_dofs: b.element_dofs.clone(),
                        force: f,
                        position: position.clone(),
                        function: function.clone(),
                    }),
                    Vec::new(),
                )
            }
            LoadSpec::Distributed {
                beam, load, function, ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let bi = self.beam_index(item, "beam", beam)?;
                let b = &self.beams[bi];
                let w = planar_vector(item, "load", load)?;
                let mut entries = Vec::new();
                for (el, dofs) in b.element_dofs.iter().enumerate() {
                    let q = AncfBeam2d::uniform_load(b.geometry.element_length(el), w);
                    entries.extend(dofs.iter().zip(q.iter()).map(|(&d, &v)| (d, v)));
                }
                (
                    LoadKind::Pattern {
                        entries,
                        place: LoadPlace::Along {
                            beam: bi,
                            load: Vec3::new(w.x, w.y, 0.0),
                        },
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

    /// The spring–damper that `s` declares; the rest length or angle defaults to the initial one.
    pub(super) fn spring(&self, s: &SpringSpec) -> Result<Spring> {
        let item = s.name();
        let kind = match s {
            SpringSpec::Translational {
                a,
                b,
                stiffness,
                damping,
                rest_length,
                tension_only,
                ..
            } => {
                let (a, b) = (self.resolve_marker(item, "a", a)?, self.resolve_marker(item, "b", b)?);
                let initial = (b.kinematics(&self.q0).position - a.kinematics(&self.q0).position).norm();
                SpringKind::Translational {
                    tension_only: *tension_only,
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
            SpringSpec::Torsion {
                a,
                b,
                stiffness,
                damping,
                rest_angle,
                ..
            } => {
                let (a, b) = (self.resolve_marker(item, "a", a)?, self.resolve_marker(item, "b", b)?);
                let initial = b.angle(&self.q0).angle - a.angle(&self.q0).angle;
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
            SpringKind::Spatial { .. } | SpringKind::SpatialTorsion { .. } => {
                unreachable!("the planar model's springs are planar")
            }
        };
        Ok(Spring {
            name: item.to_string(),
            kind,
            dofs,
        })
    }

    /// The contact that `c` declares: its obstacle on the ground or a rigid body.
    pub(super) fn contact(&self, c: &ContactSpec) -> Result<Contact> {
        let item = c.name.as_str();
        let beam = self.beam_index(item, "beam", &c.beam)?;
        let rigid = |m: Marker| -> Result<Marker> {
            if matches!(m, Marker::Beam { .. }) {
                return Err(Error::model(
                    item,
                    "obstacle.at",
                    "an obstacle is on the ground or on a rigid body, not on a beam",
                ));
            }
            Ok(m)
        };
        let obstacle = match &c.obstacle {
            ObstacleSpec::Circle { length: Some(_), .. } => {
                return Err(Error::model(
                    item,
                    "obstacle.length",
                    "a planar circle has no length (a spatial model's cylinder has)",
                ))
            }
            ObstacleSpec::Circle { at: marker, radius, .. } => Obstacle::Circle {
                marker: rigid(self.resolve_marker(item, "obstacle.at", marker)?)?,
                radius: non_negative(item, "obstacle.radius", *radius)?,
            },
            ObstacleSpec::Line { at: marker, angle } => Obstacle::Line {
                marker: rigid(self.resolve_marker(item, "obstacle.at", marker)?)?,
                angle: finite(item, "obstacle.angle", *angle)?,
            },
            ObstacleSpec::Beam { beam: other, offset } => {
                let other = self.beam_index(item, "obstacle.beam", other)?;
                Obstacle::Beam {
                    beam: other,
                    offset: match offset {
                        Some(offset) => non_negative(item, "obstacle.offset", *offset)?,
                        None => self.beams[other].section.surface(),
                    },
                }
            }
        };
        let (stiffness, damping, friction, offset) = contact_law(c, self.beams[beam].section.surface())?;
        Ok(Contact {
            name: c.name.clone(),
            beam,
            obstacle,
            stiffness,
            damping,
            friction,
            offset,
        })
    }
}

impl PartsBuilder<'_> {
    /// The point contact that `c` declares.
    pub(super) fn point_contact(&self, c: &PointContactSpec) -> Result<PointContact> {
        let item = c.name.as_str();
        c.position.validate().map_err(|m| Error::model(item, "position", m))?;
        let marker = self.resolve_marker(item, "at", &c.at)?;
        let beam = self.beam_index(item, "beam", &c.beam)?;
        let b = &self.beams[beam];
        if marker
            .dofs()
            .iter()
            .any(|d| (b.first_dof..b.first_dof + 4 * b.geometry.nodes()).contains(d))
        {
            return Err(Error::model(item, "at", "the pressing point is on the beam it presses"));
        }
        let d = Vec2::new(
            finite(item, "direction[0]", c.direction[0])?,
            finite(item, "direction[1]", c.direction[1])?,
        );
        if (d.norm() - 1.0).abs() > 1e-9 {
            return Err(Error::model(
                item,
                "direction",
                format!("|d| = {} is not allowed; the direction must be a unit vector", d.norm()),
            ));
        }
        let offset = match c.offset {
            Some(h) => non_negative(item, "offset", h)?,
            None => b.section.surface(),
        };
        Ok(PointContact {
            name: c.name.clone(),
            marker,
            beam,
            geometry: b.geometry.clone(),
            element_dofs: b.element_dofs.clone(),
            position: c.position.clone(),
            stiffness: positive(item, "stiffness", c.stiffness)?,
            damping: non_negative(item, "damping", c.damping)?,
            offset,
            direction: d,
        })
    }
}
