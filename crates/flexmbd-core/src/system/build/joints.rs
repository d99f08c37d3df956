//! Joints of a model as constraint rows: revolute, fixed, prismatic, clamp, pin to the ground,
//! sliding and prescribed motion, and the welds that keep a beam's corners. Joint points must
//! coincide and drivers must start from the initial configuration.

use super::PartsBuilder;
use crate::element::hermite::HermiteShape;
use crate::error::{Error, Result};
use crate::math::cross;
use crate::model::{BodyCoordinate, CoordinateSpec, Friction, JointSpec, MarkerSpec};
use crate::system::checks::{self, finite, turned_angle};
use crate::system::constraint::{rotation, AngleDrive, Constraint, ConstraintKind};
use crate::system::marker::Marker;
use crate::system::sliding::{HeldPoint, SlidingJoint};
use crate::time_function::TimeFunction;
use nalgebra::Matrix2;

impl PartsBuilder<'_> {
    /// The welds that keep the corners of beam `beam`: the end of each segment to the start of
    /// the next, named `beam:cornerK` (K = 1, 2, … along the beam).
    pub(super) fn corner_welds(&self, beam: usize, row: &mut usize) -> Result<Vec<Constraint>> {
        let b = &self.beams[beam];
        let mut out = Vec::new();
        for (k, (before, after)) in b.geometry.corners().enumerate() {
            let name = format!("{}:corner{}", b.name, k + 1);
            let a = self.beam_marker(&name, "a", beam, (before.first_element + before.elements - 1, 1.0))?;
            let c = self.beam_marker(&name, "b", beam, (after.first_element, 0.0))?;
            let relative_rotation = self.relative_rotation(&a, &c);
            let dofs = a.dofs().iter().chain(c.dofs()).copied().collect();
            out.push(Constraint {
                name,
                kind: ConstraintKind::Fixed {
                    a,
                    b: c,
                    relative_rotation,
                },
                row: *row,
                dofs,
            });
            *row += 3;
        }
        Ok(out)
    }

    /// A ground marker where marker `m` is initially: its point and, for a clamp, its direction.
    fn ground_marker_at(&self, m: &Marker) -> Marker {
        let k = m.kinematics(&self.q0);
        Marker::ground(k.position, k.direction.y.atan2(k.direction.x))
    }

    /// Markers `a` and `b` of joint `item` must coincide in the initial configuration.
    fn check_coincident(&self, item: &str, a: &Marker, b: &Marker) -> Result<()> {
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
    fn check_driver_start(&self, item: &str, dof: usize, c: &CoordinateSpec, f0: f64) -> Result<()> {
        let positional = matches!(
            c,
            CoordinateSpec::Body {
                coordinate: BodyCoordinate::X | BodyCoordinate::Y | BodyCoordinate::Z,
                ..
            }
        ) || matches!(c, CoordinateSpec::BeamNode { coordinate, .. } if coordinate.is_position());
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

    /// R(β) of the initial angle β from d_b to d_a, so that R(β) d_b ∥ d_a.
    fn relative_rotation(&self, a: &Marker, b: &Marker) -> Matrix2<f64> {
        let (da, db) = (a.kinematics(&self.q0).direction, b.kinematics(&self.q0).direction);
        rotation(cross(db, da).atan2(db.dot(&da)))
    }

    /// Index of the coordinate that driver `item` prescribes.
    fn coordinate_index(&self, item: &str, c: &CoordinateSpec) -> Result<usize> {
        match c {
            CoordinateSpec::Body { body, coordinate } => {
                let b = &self.rigid_bodies[self.body_index(item, "coordinate.body", body)?];
                Ok(b.first_dof
                    + match coordinate {
                        BodyCoordinate::X => 0,
                        BodyCoordinate::Y => 1,
                        BodyCoordinate::Theta => 2,
                        BodyCoordinate::Z => {
                            return Err(Error::model(
                                item,
                                "coordinate.coordinate",
                                "z is a coordinate of a spatial body (dimension = 3); a planar body has x, y and theta",
                            ))
                        }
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
                let k = coordinate.index(2).ok_or_else(|| {
                    Error::model(
                        item,
                        "coordinate.coordinate",
                        "z and slope_z are coordinates of a spatial model (dimension = 3); a planar node has x, y, slope_x, slope_y",
                    )
                })?;
                Ok(b.first_dof + 4 * nodes[*node] + k)
            }
        }
    }

    /// The sliding joint of `item`: its marker on the ground or a rigid body, its coordinate s
    /// added with s₀ (the prescribed s(0), or the beam's point nearest the marker) and the
    /// initial ṡ of the marker's motion along the beam (or the prescribed ṡ(0)).
    fn sliding_joint(
        &mut self,
        item: &str,
        marker: &MarkerSpec,
        beam: &str,
        position: Option<&TimeFunction>,
        friction: Option<Friction>,
    ) -> Result<SlidingJoint> {
        let m = self.resolve_marker(item, "at", marker)?;
        if matches!(m, Marker::Beam { .. }) {
            return Err(Error::model(
                item,
                "at",
                "a sliding joint holds a point of the ground or of a rigid body on a beam, not a beam point",
            ));
        }
        let bi = self.beam_index(item, "beam", beam)?;
        let p0 = m.kinematics(&self.q0).position;
        let b = &self.beams[bi];
        let (s0, point) = match position {
            Some(f) => {
                f.validate().map_err(|msg| Error::model(item, "position", msg))?;
                let s0 = f.value(0.0);
                (s0, self.locate(item, "position", bi, s0)?)
            }
            None => {
                let point = b.nearest_point(p0, &self.q0);
                (b.geometry.arc_length(point.0, point.1), point)
            }
        };
        let r0 = b.position(point, &self.q0);
        let gap = (p0 - r0).norm();
        if gap > self.position_tolerance {
            return Err(Error::model(
                item,
                "at",
                format!(
                    "the marker at ({:.6}, {:.6}) is {gap:.3e} m from beam '{beam}' (its point at s = {s0:.6} m is ({:.6}, {:.6})); it must start on the beam's centre line",
                    p0.x, p0.y, r0.x, r0.y
                ),
            ));
        }
        if let Some(f) = &friction {
            checks::friction(item, f)?;
        }
        let sdot0 = match position {
            Some(f) => f.evaluate(0.0).1,
            None => {
                let shape = HermiteShape::at(point.1, b.geometry.element_length(point.0));
                let rs = shape.slope(&b.element_coordinates(point.0, &self.q0));
                let relative =
                    m.velocity(&self.q0, &self.v0) - shape.position(&b.element_coordinates(point.0, &self.v0));
                relative.dot(&rs) / rs.norm_squared()
            }
        };
        let joint = SlidingJoint {
            held: HeldPoint::Planar(m),
            beam: bi,
            geometry: b.geometry.clone(),
            element_dofs: b.element_dofs.iter().map(|d| d.to_vec()).collect(),
            coordinate: self.q0.len(),
            position: position.cloned(),
            friction,
        };
        self.q0.push(s0);
        self.v0.push(sdot0);
        Ok(joint)
    }

    /// The constraint of joint `j`, its rows starting at `row`.
    pub(super) fn joint_constraint(&mut self, j: &JointSpec, row: usize) -> Result<Constraint> {
        let item = j.name();
        let pair = |a: &MarkerSpec, b: &MarkerSpec| -> Result<(Marker, Marker)> {
            let (ma, mb) = (self.resolve_marker(item, "a", a)?, self.resolve_marker(item, "b", b)?);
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
            JointSpec::Revolute { a, b, angle, .. } => {
                let (a, b) = pair(a, b)?;
                self.check_coincident(item, &a, &b)?;
                let drive = match angle {
                    Some(function) => Some(AngleDrive {
                        function: turned_angle(item, function)?,
                        offset: b.angle(&self.q0).angle - a.angle(&self.q0).angle,
                    }),
                    None => None,
                };
                ConstraintKind::Revolute { a, b, drive }
            }
            JointSpec::Weld { a, b, .. } => {
                let (a, b) = pair(a, b)?;
                self.check_coincident(item, &a, &b)?;
                let relative_rotation = self.relative_rotation(&a, &b);
                ConstraintKind::Fixed {
                    a,
                    b,
                    relative_rotation,
                }
            }
            JointSpec::Clamp { at: marker, .. } | JointSpec::PinToGround { at: marker, .. } => {
                let a = self.resolve_marker(item, "at", marker)?;
                if a.dofs().is_empty() {
                    return Err(Error::model(
                        item,
                        "at",
                        "the marker is on the ground already; a joint needs at least one moving body",
                    ));
                }
                let b = self.ground_marker_at(&a);
                if matches!(j, JointSpec::Clamp { .. }) {
                    let relative_rotation = self.relative_rotation(&a, &b);
                    ConstraintKind::Fixed {
                        a,
                        b,
                        relative_rotation,
                    }
                } else {
                    ConstraintKind::Revolute { a, b, drive: None }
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
                let relative_rotation = self.relative_rotation(&ma, &mb);
                ConstraintKind::Prismatic {
                    a: ma,
                    b: mb,
                    axis_angle,
                    relative_rotation,
                    offset,
                }
            }
            JointSpec::Sliding {
                at: marker,
                beam,
                position,
                friction,
                ..
            } => ConstraintKind::Sliding(self.sliding_joint(item, marker, beam, position.as_ref(), *friction)?),
            JointSpec::Prescribed {
                coordinate, function, ..
            } => {
                function.validate().map_err(|m| Error::model(item, "function", m))?;
                let dof = self.coordinate_index(item, coordinate)?;
                self.check_driver_start(item, dof, coordinate, function.value(0.0))?;
                ConstraintKind::Prescribed {
                    dof,
                    function: function.clone(),
                }
            }
        };
        let dofs = match &kind {
            ConstraintKind::Revolute { a, b, .. }
            | ConstraintKind::Fixed { a, b, .. }
            | ConstraintKind::Prismatic { a, b, .. } => a.dofs().iter().chain(b.dofs()).copied().collect(),
            ConstraintKind::Prescribed { dof, .. } => vec![*dof],
            ConstraintKind::Spatial(_) | ConstraintKind::UnitParameters { .. } => {
                unreachable!("a planar model has no spatial joints")
            }
            ConstraintKind::Sliding(sj) => {
                let b = &self.beams[sj.beam];
                let beam_dofs = b.first_dof..b.first_dof + 4 * b.geometry.nodes();
                sj.held
                    .dofs()
                    .iter()
                    .copied()
                    .chain([sj.coordinate])
                    .chain(beam_dofs)
                    .collect()
            }
        };
        Ok(Constraint {
            name: item.to_string(),
            kind,
            row,
            dofs,
        })
    }
}
