//! The assembled system: coordinates, elements, constraint rows and forces built from a
//! [`ModelSpec`], with the residual and the iteration matrix that the solvers use.
//!
//! Equations of motion (index-3 DAE): M q̈ + f(q, q̇) − Q_e(q, t) + Φ_qᵀ λ = 0, Φ(q, t) = 0,
//! where f collects the elastic, damping and spring forces.

mod assembly;
mod beam;
mod build;
pub(crate) mod checks;
pub mod constraint;
mod constraint_rows;
pub mod contact;
mod contacts;
mod energy;
pub mod force;
pub mod marker;
pub mod point_contact;
mod redundancy;
pub mod section_forces;
mod sensor;
pub mod sliding;
pub mod spatial_beam;
pub mod spatial_body;
pub mod spatial_contact;
pub mod spatial_joint;
pub mod spatial_marker;
pub mod spatial_section;
pub mod stress;

use crate::linalg::{BandLayout, SparsityPattern};
use crate::math::Vec3;
use crate::model::{Dimension, ModelSpec};
pub use assembly::MatrixCoefficients;
pub use beam::{Beam, BeamElements};
use constraint::{Constraint, ConstraintKind};
use contact::Contact;
pub use energy::{Energies, WorkMeter};
use force::{Load, Spring};
pub use sensor::{Follow, MovingPoint, Sensor, SensorKind};
pub use spatial_beam::SpatialBeam;

/// A rigid body of the assembled system with coordinates [x, y, θ] at `first_dof`.
#[derive(Clone, Debug)]
pub struct RigidBody {
    /// Name of the body.
    pub name: String,
    /// Index of its x coordinate; y and θ follow.
    pub first_dof: usize,
    /// Mass m [kg].
    pub mass: f64,
    /// Moment of inertia about the centre of mass J [kg·m²].
    pub inertia: f64,
}

/// The assembled multibody system, planar or spatial.
#[derive(Clone, Debug)]
pub struct System {
    /// Space dimensions: 2 (planar) or 3 (spatial).
    pub dimension: Dimension,
    /// Number of generalized coordinates.
    pub ndof: usize,
    /// Number of constraint rows (and Lagrange multipliers).
    pub ncon: usize,
    /// Beams of a planar model.
    pub beams: Vec<Beam>,
    /// Beams of a spatial model.
    pub spatial_beams: Vec<SpatialBeam>,
    /// Rigid bodies of a planar model.
    pub rigid_bodies: Vec<RigidBody>,
    /// Rigid bodies of a spatial model.
    pub spatial_bodies: Vec<spatial_body::SpatialBody>,
    /// Joints and drivers, each with its constraint rows.
    pub constraints: Vec<Constraint>,
    /// External loads.
    pub loads: Vec<Load>,
    /// Spring–dampers.
    pub springs: Vec<Spring>,
    /// Beam–obstacle contacts.
    pub contacts: Vec<Contact>,
    /// Spatial beam–obstacle contacts.
    pub spatial_contacts: Vec<spatial_contact::SpatialContact>,
    /// Points pressing beams where they run along them.
    pub point_contacts: Vec<point_contact::PointContact>,
    /// Sensors, in the order of their columns.
    pub sensors: Vec<Sensor>,
    /// Gravitational acceleration g [m/s²] (z = 0 in a planar model).
    pub gravity: Vec3,
    /// Initial coordinates q₀.
    pub q0: Vec<f64>,
    /// Initial velocities q̇₀.
    pub v0: Vec<f64>,
    /// What the shape finding of each catenary found.
    pub catenaries: Vec<crate::catenary::CatenaryDesign>,
    gravity_force: Vec<f64>,
    element_mass: Vec<Vec<assembly::ElementMass>>,
    /// Sparsity pattern of the iteration matrix (ndof + ncon rows).
    pub pattern: SparsityPattern,
    /// The iteration matrix's band (the beams' nodes and the joints beside them) and border (see
    /// [`BandLayout`]); None where the band is too wide or the border too large.
    pub band_layout: Option<BandLayout>,
    mass_values: Vec<f64>,
    element_map: Vec<Vec<[usize; 64]>>,
    spatial_element_mass: Vec<Vec<assembly::ElementMass>>,
    spatial_element_map: Vec<Vec<[usize; 144]>>,
    constraint_maps: Vec<Option<assembly::ConstraintMaps>>,
    load_map: Vec<Vec<usize>>,
    spring_map: Vec<Vec<usize>>,
}

impl System {
    /// Validates the model and assembles the system; errors name the item and parameter.
    pub fn new(spec: &ModelSpec) -> crate::Result<Self> {
        let lines = crate::composite::expanded(spec, true)?;
        let (spec, catenaries) = match &lines {
            Some((expanded, designs)) => (expanded, designs.clone()),
            None => (spec, Vec::new()),
        };
        if spec.beams.is_empty() && spec.rigid_bodies.is_empty() {
            return Err(crate::Error::model(
                "model",
                "beams",
                "the model has no beams and no rigid bodies",
            ));
        }
        let parts = build::build_parts(spec, false)?;
        Ok(Self {
            catenaries,
            ..Self::assemble(parts)
        })
    }

    /// Checks every item, name and value of `spec` as [`System::new`] does, without assembling it;
    /// a model still being declared may have no beams and bodies yet.
    pub fn check(spec: &ModelSpec) -> crate::Result<()> {
        let lines = crate::composite::expanded(spec, false)?;
        build::build_parts(lines.as_ref().map_or(spec, |(expanded, _)| expanded), true).map(drop)
    }

    /// Whether a beam starts in a shape other than its stress-free one (a straight strip
    /// installed bent), so that a static solve forms it (see [`System::formed`]).
    pub fn is_formed(&self) -> bool {
        self.beams.iter().any(|b| b.elements.iter().any(|e| e.is_formed()))
            || (self.spatial_beams.iter()).any(|b| b.elements.iter().any(|e| e.is_formed()))
    }

    /// The system whose beams are stress-free the share `s` of the way from their start shape to
    /// their reference shape ([`crate::element::ancf_beam_2d::AncfBeam2d::formed`]).
    pub fn formed(&self, s: f64) -> System {
        let mut stage = self.clone();
        for beam in &mut stage.beams {
            beam.elements = beam.elements.formed(s);
        }
        for beam in &mut stage.spatial_beams {
            beam.elements = beam.elements.formed(s);
        }
        stage
    }

    /// The components of each joint's reaction with their SI units: (F_x, F_y, M_z) in a planar
    /// model, (F_x, F_y, F_z, M_x, M_y, M_z) in a spatial one (see [`ConstraintKind::reaction`]).
    pub fn reaction_components(&self) -> &'static [(&'static str, &'static str)] {
        if self.dimension == 3 {
            &[
                ("Fx", "N"),
                ("Fy", "N"),
                ("Fz", "N"),
                ("Mx", "N·m"),
                ("My", "N·m"),
                ("Mz", "N·m"),
            ]
        } else {
            &[("Fx", "N"), ("Fy", "N"), ("Mz", "N·m")]
        }
    }

    /// Number of components of each joint's reaction ([`Self::reaction_components`]).
    pub fn reaction_width(&self) -> usize {
        self.reaction_components().len()
    }

    /// Dimension of the Newton system (coordinates + multipliers).
    pub fn dim(&self) -> usize {
        self.ndof + self.ncon
    }

    /// The coordinate `dof` in words: "beam 'rod', node 3, y′" or "rigid body 'crank', θ".
    pub fn coordinate_name(&self, dof: usize) -> String {
        for b in &self.beams {
            let local = dof.wrapping_sub(b.first_dof);
            if local < 4 * b.geometry.nodes() {
                let which = ["x", "y", "x′", "y′"][local % 4];
                return format!("beam '{}', node {}, {which}", b.name, local / 4);
            }
        }
        for b in &self.spatial_beams {
            let local = dof.wrapping_sub(b.first_dof);
            if local < 6 * b.geometry.nodes() {
                let which = ["x", "y", "z", "x′", "y′", "z′"][local % 6];
                return format!("beam '{}', node {}, {which}", b.name, local / 6);
            }
        }
        for r in &self.rigid_bodies {
            let local = dof.wrapping_sub(r.first_dof);
            if local < 3 {
                return format!("rigid body '{}', {}", r.name, ["x", "y", "θ"][local]);
            }
        }
        for r in &self.spatial_bodies {
            let local = dof.wrapping_sub(r.first_dof);
            if local < 7 {
                return format!(
                    "rigid body '{}', {}",
                    r.name,
                    ["x", "y", "z", "p₀", "p₁", "p₂", "p₃"][local]
                );
            }
        }
        for c in &self.constraints {
            if matches!(&c.kind, ConstraintKind::Sliding(j) if j.coordinate == dof) {
                return format!("sliding joint '{}', s", c.name);
            }
        }
        format!("coordinate {dof}")
    }
}

#[cfg(test)]
pub(crate) mod tests;
