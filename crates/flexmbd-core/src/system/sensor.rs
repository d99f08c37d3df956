//! Sensors of the assembled system: what each one evaluates (marker kinematics, beam section
//! state and fibre stress, joint reactions) and the row of values it appends at every output.

use super::marker::Marker;
use super::System;
use crate::element::ancf_beam_2d::StressCurvature;

/// What a sensor of the assembled system evaluates.
#[derive(Clone, Debug)]
pub enum SensorKind {
    /// Position of a marker point [m].
    Position(Marker),
    /// Velocity of a marker point [m/s].
    Velocity(Marker),
    /// Acceleration of a marker point [m/s²].
    Acceleration(Marker),
    /// Section state of a beam: ε − ε₀, κ − κ₀, axial force and bending moment.
    BeamStrain {
        /// Index of the beam in [`System::beams`].
        beam: usize,
        /// Element of the beam.
        element: usize,
        /// Local coordinate ξ ∈ [0, 1] in the element.
        xi: f64,
    },
    /// Reaction (F_x, F_y, M_z) of a joint on its first marker's body.
    Reaction {
        /// Index of the joint in [`System::constraints`].
        constraint: usize,
    },
    /// Fibre stress σ = E(ε − ε₀ − y(κ − κ₀)) [Pa] of a beam.
    BeamStress {
        /// Index of the beam in [`System::beams`].
        beam: usize,
        /// Element and local coordinate ξ ∈ [0, 1] of the point.
        point: (usize, f64),
        /// Fibre distance y from the centre line along the left normal [m].
        fibre: f64,
        /// Curvature used in the stress recovery.
        curvature: StressCurvature,
    },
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
}

impl System {
    /// Number of sensor columns.
    pub fn sensor_width(&self) -> usize {
        self.sensors.iter().map(|s| s.columns.len()).sum()
    }

    /// Appends every sensor's values at the given state.
    pub fn record_sensors(&self, q: &[f64], v: &[f64], a: &[f64], lambda: &[f64], out: &mut Vec<f64>) {
        for s in &self.sensors {
            match &s.kind {
                SensorKind::Position(m) => {
                    let p = m.kinematics(q).position;
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::Velocity(m) => {
                    let p = m.velocity(q, v);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::Acceleration(m) => {
                    let p = m.acceleration(q, v, a);
                    out.extend_from_slice(&[p.x, p.y]);
                }
                SensorKind::BeamStrain { beam, element, xi } => {
                    let b = &self.beams[*beam];
                    let d = b.section_deformation((*element, *xi), q, StressCurvature::Exact);
                    let e = b.youngs_modulus;
                    out.extend_from_slice(&[
                        d.axial,
                        d.curvature,
                        e * b.area * d.axial,
                        e * b.second_moment * d.curvature,
                    ]);
                }
                SensorKind::BeamStress {
                    beam,
                    point,
                    fibre,
                    curvature,
                } => {
                    out.push(self.beams[*beam].fibre_stress(*point, *fibre, q, *curvature));
                }
                SensorKind::Reaction { constraint } => {
                    let c = &self.constraints[*constraint];
                    out.extend_from_slice(&c.kind.reaction(q, &lambda[c.row..c.row + c.kind.rows()]));
                }
            }
        }
    }
}
