//! What the user declares: beams, rigid bodies, markers, joints, loads, springs and sensors.
//! Plain data (serde), SI units throughout; [`crate::system::System::new`] validates it and
//! builds the rows the solvers assemble.

use crate::element::ancf_beam_2d::{AxialStrain, BeamIntegration, CurvatureMeasure, StressCurvature};
use crate::time_function::TimeFunction;
use serde::{Deserialize, Serialize};

/// A complete planar model.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelSpec {
    /// Gravitational acceleration [m/s²].
    #[serde(default = "default_gravity")]
    pub gravity: [f64; 2],
    /// Flexible beams.
    #[serde(default)]
    pub beams: Vec<BeamSpec>,
    /// Rigid bodies.
    #[serde(default)]
    pub rigid_bodies: Vec<RigidBodySpec>,
    /// Joints and prescribed motions.
    #[serde(default)]
    pub joints: Vec<JointSpec>,
    /// External loads.
    #[serde(default)]
    pub loads: Vec<LoadSpec>,
    /// Spring–dampers.
    #[serde(default)]
    pub springs: Vec<SpringSpec>,
    /// Contacts between beams and rigid obstacles.
    #[serde(default)]
    pub contacts: Vec<ContactSpec>,
    /// Quantities recorded at every output time.
    #[serde(default)]
    pub sensors: Vec<SensorSpec>,
}

/// Unilateral contact of a beam's surface (at `offset` from its centre line) with a rigid obstacle:
/// a penalty line load p = max(0, kδ + cδ̇) per unit length where the penetration δ is positive,
/// with Coulomb friction along the surface.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ContactSpec {
    /// Unique name of the contact.
    pub name: String,
    /// Name of the beam.
    pub beam: String,
    /// The obstacle.
    pub obstacle: ObstacleSpec,
    /// Penalty stiffness k per unit length of beam [N/m²]: the line load per metre of penetration.
    pub stiffness: f64,
    /// Penalty damping c per unit length of beam [N·s/m²].
    #[serde(default)]
    pub damping: f64,
    /// Coulomb friction (None: frictionless).
    #[serde(default)]
    pub friction: Option<Friction>,
    /// Distance of the contacting surface from the centre line [m] (the section's outer fibre).
    #[serde(default)]
    pub offset: f64,
}

/// A rigid obstacle on the ground or on a rigid body.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "shape", rename_all = "snake_case", deny_unknown_fields)]
pub enum ObstacleSpec {
    /// A circle (a roller, a pulley, a pin; radius 0 for a point) about the marker's point.
    Circle {
        /// The centre.
        marker: MarkerSpec,
        /// Radius R [m].
        radius: f64,
    },
    /// A straight line (a flat, a stop, a wall) through the marker's point at `angle` [rad] from the
    /// marker's direction; the solid lies on its right, the beam is kept on its left.
    Line {
        /// A point of the line and the reference direction.
        marker: MarkerSpec,
        /// Direction of the line relative to the marker's [rad].
        #[serde(default)]
        angle: f64,
    },
}

impl ModelSpec {
    /// Every time function of the model (drivers, sliding joints, loads).
    pub fn time_functions(&self) -> Vec<&TimeFunction> {
        let mut out = Vec::new();
        for j in &self.joints {
            match j {
                JointSpec::Prescribed { function, .. } => out.push(function),
                JointSpec::Sliding {
                    position: Some(function),
                    ..
                } => out.push(function),
                _ => {}
            }
        }
        for l in &self.loads {
            match l {
                LoadSpec::Force { function, .. }
                | LoadSpec::Moment { function, .. }
                | LoadSpec::Distributed { function, .. } => out.push(function),
                LoadSpec::MovingForce { position, function, .. } => out.extend([position, function]),
            }
        }
        out
    }
}

fn default_gravity() -> [f64; 2] {
    [0.0, -9.81]
}

/// A flexible beam along a polyline, meshed with planar ANCF elements.
///
/// The reference (stress-free) centre line runs through `points` [m]. Collinear points are merged;
/// each remaining straight run (segment) gets `elements` × its share of the length elements
/// (rounded, at least one; the longest takes the remainder), and at an interior corner the
/// segments are welded rigidly (a corner keeps its angle; the element's slope is continuous).
/// Markers address a beam point by its reference arc length s from the first point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamSpec {
    /// Unique name of the beam.
    pub name: String,
    /// Points of the reference centre line [m], at least two.
    pub points: Vec<[f64; 2]>,
    /// Number of elements along the whole beam, at least one per polyline segment.
    pub elements: usize,
    /// Young's modulus E [Pa].
    pub youngs_modulus: f64,
    /// Density ρ [kg/m³].
    pub density: f64,
    /// Cross-section area A [m²].
    pub area: f64,
    /// Second moment of area I [m⁴].
    pub second_moment: f64,
    /// Stiffness-proportional damping β [s] (Kelvin–Voigt, σ_d = β E ε̇).
    #[serde(default)]
    pub damping_beta: f64,
    /// Axial strain measure of the elements.
    #[serde(default)]
    pub axial_strain: AxialStrain,
    /// Curvature measure of the elements' bending energy.
    #[serde(default)]
    pub curvature: CurvatureMeasure,
    /// Gauss points of the axial and bending terms.
    #[serde(default)]
    pub integration: BeamIntegration,
    /// Initial velocity of the nodes (None: at rest).
    #[serde(default)]
    pub velocity: Option<BeamVelocity>,
    /// Axial strain of the mesh's shape relative to the beam's natural (stress-free) length [–]:
    /// a tensioned wire or belt (positive), in the element's strain measure.
    #[serde(default)]
    pub prestrain: f64,
    /// The beam's natural length L₀ [m] instead of `prestrain`: the mesh of length L is stretched
    /// by L/L₀, whose strain (in the element's measure) is the pre-strain.
    #[serde(default)]
    pub natural_length: Option<f64>,
}

/// Initial velocity of a beam's nodes. The start-up projects every velocity onto the joints and
/// drivers; a field that already meets them (e.g. the rigid motion of a mechanism at t = 0) is
/// kept as given.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum BeamVelocity {
    /// The velocity field of a rigid motion: ṙ = v + ω ẑ × (r − c) at every centre-line point r
    /// of the reference shape, and ṙ′ = ω ẑ × r′ for its slopes.
    RigidBody {
        /// Velocity v of the point c [m/s].
        translation: [f64; 2],
        /// Angular velocity ω [rad/s], counter-clockwise positive.
        #[serde(default)]
        angular: f64,
        /// The point c [m] that moves with v.
        #[serde(default)]
        about: [f64; 2],
    },
    /// [ẋ, ẏ, ẋ′, ẏ′] of every node [m/s, m/s, 1/s, 1/s], in the order of the mesh (a corner's
    /// node once for each segment it ends or starts).
    Nodes {
        /// One row per node.
        values: Vec<[f64; 4]>,
    },
}

/// A planar rigid body with coordinates [x, y, θ] of its centre of mass.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RigidBodySpec {
    /// Unique name of the body.
    pub name: String,
    /// Mass m [kg].
    pub mass: f64,
    /// Moment of inertia about the centre of mass J [kg·m²], ≥ 0 (zero only for a body that
    /// cannot turn).
    #[serde(default)]
    pub inertia: f64,
    /// Centre of mass [m].
    pub position: [f64; 2],
    /// Orientation θ [rad].
    #[serde(default)]
    pub angle: f64,
    /// Initial velocity [m/s, m/s, rad/s].
    #[serde(default)]
    pub velocity: [f64; 3],
}

/// A point (with an orientation) that joints, loads and sensors attach to.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "on", rename_all = "snake_case", deny_unknown_fields)]
pub enum MarkerSpec {
    /// A fixed point of the ground; `angle` [rad] is its reference direction.
    Ground {
        /// Position of the point [m].
        position: [f64; 2],
        /// Reference direction [rad].
        #[serde(default)]
        angle: f64,
    },
    /// A point of a rigid body given in body coordinates [m]; `angle` [rad] is the
    /// marker's direction relative to the body.
    Body {
        /// Name of the rigid body.
        body: String,
        /// Point in body coordinates, relative to the centre of mass [m].
        #[serde(default)]
        local: [f64; 2],
        /// Direction relative to the body [rad].
        #[serde(default)]
        angle: f64,
    },
    /// The centre-line point of a beam at reference arc length s [m] from its first node; its
    /// direction is the beam's tangent r′.
    Beam {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s from the beam's first point [m].
        arc_length: f64,
    },
}

/// Which coordinate a driver prescribes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum BodyCoordinate {
    /// x of the centre of mass [m].
    X,
    /// y of the centre of mass [m].
    Y,
    /// Orientation θ [rad].
    Theta,
}

/// Which coordinate of a beam node a driver prescribes: x, y, ∂x/∂s, ∂y/∂s.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum NodeCoordinate {
    /// Position x [m].
    X,
    /// Position y [m].
    Y,
    /// Slope ∂x/∂s (dimensionless).
    SlopeX,
    /// Slope ∂y/∂s (dimensionless).
    SlopeY,
}

/// A generalized coordinate of the model.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "of", rename_all = "snake_case", deny_unknown_fields)]
pub enum CoordinateSpec {
    /// A coordinate of a rigid body.
    Body {
        /// Name of the rigid body.
        body: String,
        /// Which of its coordinates.
        coordinate: BodyCoordinate,
    },
    /// Node `node` of a beam, numbered from 0 along the whole beam (a corner node is the last
    /// node of the segment before it).
    BeamNode {
        /// Name of the beam.
        beam: String,
        /// Node number along the beam, from 0.
        node: usize,
        /// Which of the node's coordinates.
        coordinate: NodeCoordinate,
    },
}

/// A kinematic joint between two markers (algebraic constraint with Lagrange multipliers).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum JointSpec {
    /// Pin: the two marker points coincide.
    Revolute {
        /// Unique name of the joint.
        name: String,
        /// First marker; the reaction is reported on its body.
        a: MarkerSpec,
        /// Second marker.
        b: MarkerSpec,
    },
    /// Weld (a clamp when one side is ground): points coincide and the relative orientation
    /// keeps its initial value; for a beam marker the slope direction is held, its stretch is free.
    Fixed {
        /// Unique name of the joint.
        name: String,
        /// First marker; the reaction is reported on its body.
        a: MarkerSpec,
        /// Second marker.
        b: MarkerSpec,
    },
    /// Slider: b moves along the axis of a (direction `axis_angle` [rad] in a's frame), the
    /// relative orientation is held. Markers on rigid bodies or ground.
    Prismatic {
        /// Unique name of the joint.
        name: String,
        /// Marker whose axis b slides along.
        a: MarkerSpec,
        /// Marker that slides.
        b: MarkerSpec,
        /// Direction of the axis in a's frame [rad].
        #[serde(default)]
        axis_angle: f64,
    },
    /// Clamp: the marker's point and direction are held where they are initially.
    Clamp {
        /// Unique name of the joint.
        name: String,
        /// The clamped marker.
        marker: MarkerSpec,
    },
    /// Pin to the ground: the marker's point is held where it is initially.
    PinToGround {
        /// Unique name of the joint.
        name: String,
        /// The pinned marker.
        marker: MarkerSpec,
    },
    /// Sliding joint: the marker's point (ground or rigid body) stays on the beam's centre line at
    /// a reference arc length s [m] that is a coordinate of its own, free (starting at the point
    /// of the beam nearest the marker) or prescribed as `position` s(t); the reaction is normal to
    /// the beam unless there is friction along it.
    Sliding {
        /// Unique name of the joint.
        name: String,
        /// The point held on the beam (ground or rigid body).
        marker: MarkerSpec,
        /// Name of the beam.
        beam: String,
        /// Prescribed arc length s(t) [m] (None: free).
        #[serde(default)]
        position: Option<TimeFunction>,
        /// Coulomb friction along the beam (None: frictionless).
        #[serde(default)]
        friction: Option<Friction>,
    },
    /// Prescribed motion q_i(t) = f(t) of one coordinate (m or rad, or – for slopes).
    Prescribed {
        /// Unique name of the joint.
        name: String,
        /// The prescribed coordinate.
        coordinate: CoordinateSpec,
        /// Its value f(t) (m or rad, or – for slopes).
        function: TimeFunction,
    },
}

impl JointSpec {
    /// Name of the joint.
    pub fn name(&self) -> &str {
        match self {
            JointSpec::Revolute { name, .. }
            | JointSpec::Fixed { name, .. }
            | JointSpec::Prismatic { name, .. }
            | JointSpec::Clamp { name, .. }
            | JointSpec::PinToGround { name, .. }
            | JointSpec::Sliding { name, .. }
            | JointSpec::Prescribed { name, .. } => name,
        }
    }
}

/// Coulomb friction μ, regularized below a sliding speed v_ε: the friction force is
/// μ |N| w/√(w² + v_ε²) against the sliding speed w, fully developed once |w| ≫ v_ε.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Friction {
    /// Friction coefficient μ [–].
    pub coefficient: f64,
    /// Regularization velocity v_ε [m/s].
    #[serde(default = "default_regularization_velocity")]
    pub regularization_velocity: f64,
}

/// v_ε = 1 mm/s: slow against the sliding of belts, cables and strips, fast enough that a
/// step of a millisecond resolves the transition.
fn default_regularization_velocity() -> f64 {
    1e-3
}

/// An external load; its magnitude is multiplied by `function`(t).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum LoadSpec {
    /// Point force [N] at a marker: in the global frame, or with `follower` in the marker's
    /// frame (for a beam: x along the tangent, y along the left normal).
    Force {
        /// Unique name of the load.
        name: String,
        /// Point of application.
        marker: MarkerSpec,
        /// Force F₀ [N], scaled by `function`.
        force: [f64; 2],
        /// Whether F₀ is given in the marker's frame and turns with it.
        #[serde(default)]
        follower: bool,
        /// Time scale factor f(t) (dimensionless).
        #[serde(default)]
        function: TimeFunction,
    },
    /// Point moment about e_z [N·m] at a marker (work-conjugate to the marker's rotation).
    Moment {
        /// Unique name of the load.
        name: String,
        /// Point of application.
        marker: MarkerSpec,
        /// Moment M₀ about e_z [N·m], scaled by `function`.
        moment: f64,
        /// Time scale factor f(t) (dimensionless).
        #[serde(default)]
        function: TimeFunction,
    },
    /// A force [N] (global frame) that moves along a beam: applied at the centre-line point of
    /// reference arc length s(t) = `position`(t), off the beam while s(t) lies outside [0, L] —
    /// an axle crossing a bridge, a pantograph along a wire.
    MovingForce {
        /// Unique name of the load.
        name: String,
        /// Name of the beam it moves along.
        beam: String,
        /// Arc length s(t) [m] of the point of application.
        position: TimeFunction,
        /// Force F₀ [N], global frame, scaled by `function`.
        force: [f64; 2],
        /// Time scale factor f(t) (dimensionless).
        #[serde(default)]
        function: TimeFunction,
    },
    /// Uniform load along a whole beam [N/m] per unit reference length, global frame.
    Distributed {
        /// Unique name of the load.
        name: String,
        /// Name of the loaded beam.
        beam: String,
        /// Load w₀ per unit reference length [N/m], global frame, scaled by `function`.
        load: [f64; 2],
        /// Time scale factor f(t) (dimensionless).
        #[serde(default)]
        function: TimeFunction,
    },
}

impl LoadSpec {
    /// Name of the load.
    pub fn name(&self) -> &str {
        match self {
            LoadSpec::Force { name, .. }
            | LoadSpec::Moment { name, .. }
            | LoadSpec::MovingForce { name, .. }
            | LoadSpec::Distributed { name, .. } => name,
        }
    }
}

/// Spring–dampers between two markers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SpringSpec {
    /// Axial spring–damper: force k (L − L₀) + c L̇ along the line between the points;
    /// k [N/m], c [N·s/m], L₀ [m] (initial distance when absent).
    Translational {
        /// Unique name of the spring.
        name: String,
        /// First end.
        a: MarkerSpec,
        /// Second end.
        b: MarkerSpec,
        /// Stiffness k [N/m].
        stiffness: f64,
        /// Damping c [N·s/m].
        #[serde(default)]
        damping: f64,
        /// Rest length L₀ [m]; the initial distance when absent.
        #[serde(default)]
        rest_length: Option<f64>,
    },
    /// Torsional spring–damper: moment k (φ_b − φ_a − φ₀) + c (φ̇_b − φ̇_a);
    /// k [N·m/rad], c [N·m·s/rad], φ₀ [rad] (initial relative angle when absent).
    Rotational {
        /// Unique name of the spring.
        name: String,
        /// First end.
        a: MarkerSpec,
        /// Second end.
        b: MarkerSpec,
        /// Stiffness k [N·m/rad].
        stiffness: f64,
        /// Damping c [N·m·s/rad].
        #[serde(default)]
        damping: f64,
        /// Rest angle φ₀ [rad]; the initial relative angle when absent.
        #[serde(default)]
        rest_angle: Option<f64>,
    },
}

impl SpringSpec {
    /// Name of the spring.
    pub fn name(&self) -> &str {
        match self {
            SpringSpec::Translational { name, .. } | SpringSpec::Rotational { name, .. } => name,
        }
    }
}

/// A quantity recorded at the output times.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SensorSpec {
    /// Unique name of the sensor, the prefix of its column names.
    pub name: String,
    /// What it measures.
    pub quantity: SensorQuantity,
    /// Time between the sensor's outputs [s]: it is recorded at the first output and then at the
    /// first output at or after each multiple of it (None: at every output of the run).
    #[serde(default)]
    pub output_interval: Option<f64>,
}

/// What a sensor measures; the columns it produces are listed in [`SensorQuantity::columns`].
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "type", rename_all = "snake_case", deny_unknown_fields)]
pub enum SensorQuantity {
    /// Position (x, y) [m] of a marker point.
    Position {
        /// The observed marker.
        marker: MarkerSpec,
    },
    /// Position (x, y) [m] of a marker point in the frame of another marker: R(φ)ᵀ(p − p_ref),
    /// φ the reference marker's direction (a body's angle, a beam point's tangent, a ground
    /// marker's angle), so x runs along it and y to its left.
    RelativePosition {
        /// The observed marker.
        marker: MarkerSpec,
        /// The marker whose point and direction are the frame.
        relative_to: MarkerSpec,
    },
    /// Deflection [m] of a beam's centre-line point from the chord through the beam's end points:
    /// its distance from that line, positive to the left of the chord's direction (first point to
    /// last) — the mid-span deflection of a connecting rod, whatever the rod's rigid motion.
    ChordDeflection {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m] of the point.
        arc_length: f64,
    },
    /// Velocity (vx, vy) [m/s] of a marker point.
    Velocity {
        /// The observed marker.
        marker: MarkerSpec,
    },
    /// Acceleration (ax, ay) [m/s²] of a marker point.
    Acceleration {
        /// The observed marker.
        marker: MarkerSpec,
    },
    /// Section state of a beam at arc length s relative to the reference shape: axial strain ε [–]
    /// and curvature κ [1/m] (exact, Eq. 16) of the element, axial force N [N] and bending moment
    /// M [N·m] by the stress method (from equilibrium, or EAε and EIκ).
    BeamStrain {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m].
        arc_length: f64,
        /// Where N and M come from.
        #[serde(default)]
        method: StressMethod,
    },
    /// Reaction of a joint on its first marker's body: (Fx, Fy, Mz) [N, N, N·m].
    Reaction {
        /// Name of the joint.
        joint: String,
    },
    /// State of a contact: the smallest gap between the beam's surface and the obstacle [m]
    /// (negative: the largest penetration), the normal and friction forces on the beam [N] (the
    /// friction along e_z × n, n the normal from the obstacle to the beam) and the arc length of
    /// the normal force's centre [m] (of the nearest point while apart).
    Contact {
        /// Name of the contact.
        contact: String,
    },
    /// State of a sliding joint: arc length s [m], its rate ṡ [m/s], and the forces on the marker
    /// along the beam's left normal and its tangent [N] (friction, or the force driving s(t)).
    Sliding {
        /// Name of the sliding joint.
        joint: String,
    },
    /// Fibre stress σ = N/A − yM/I [Pa] (relative to the reference shape) of a beam at arc length
    /// s [m] and fibre y [m] along the left normal, N and M by the stress method; one column named
    /// like the sensor.
    BeamStress {
        /// Name of the beam.
        beam: String,
        /// Reference arc length s [m].
        arc_length: f64,
        /// Fibre distance y from the centre line along the left normal [m].
        fibre: f64,
        /// Where N and M come from.
        #[serde(default)]
        method: StressMethod,
        /// Curvature of the curvature method.
        #[serde(default)]
        curvature: StressCurvature,
    },
}

/// Where the section forces N, M of the stresses come from.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "snake_case")]
pub enum StressMethod {
    /// From the balance of the forces on the element up to the section, continuous across element
    /// boundaries (docs/stress.md, "Section forces from equilibrium").
    #[default]
    Equilibrium,
    /// From the element's deformation, N = EAε and M = EIκ (paper Eq. 16–18).
    Curvature,
}

impl SensorQuantity {
    /// The quantity's type, as named in a model description ("position", "beam_stress", …).
    pub fn kind(&self) -> &'static str {
        match self {
            SensorQuantity::Position { .. } => "position",
            SensorQuantity::RelativePosition { .. } => "relative_position",
            SensorQuantity::ChordDeflection { .. } => "chord_deflection",
            SensorQuantity::Velocity { .. } => "velocity",
            SensorQuantity::Acceleration { .. } => "acceleration",
            SensorQuantity::BeamStrain { .. } => "beam_strain",
            SensorQuantity::Reaction { .. } => "reaction",
            SensorQuantity::Sliding { .. } => "sliding",
            SensorQuantity::Contact { .. } => "contact",
            SensorQuantity::BeamStress { .. } => "beam_stress",
        }
    }

    /// The columns this sensor produces: suffix of the sensor name ("" for the sensor name
    /// itself) and SI unit.
    pub fn columns(&self) -> &'static [(&'static str, &'static str)] {
        match self {
            SensorQuantity::Position { .. } | SensorQuantity::RelativePosition { .. } => &[("x", "m"), ("y", "m")],
            SensorQuantity::ChordDeflection { .. } => &[("", "m")],
            SensorQuantity::Velocity { .. } => &[("vx", "m/s"), ("vy", "m/s")],
            SensorQuantity::Acceleration { .. } => &[("ax", "m/s²"), ("ay", "m/s²")],
            SensorQuantity::BeamStrain { .. } => &[
                ("strain", "–"),
                ("curvature", "1/m"),
                ("axial_force", "N"),
                ("bending_moment", "N·m"),
            ],
            SensorQuantity::Reaction { .. } => &[("fx", "N"), ("fy", "N"), ("mz", "N·m")],
            SensorQuantity::Contact { .. } => &[
                ("gap", "m"),
                ("normal_force", "N"),
                ("friction_force", "N"),
                ("arc_length", "m"),
            ],
            SensorQuantity::Sliding { .. } => &[
                ("s", "m"),
                ("velocity", "m/s"),
                ("normal_force", "N"),
                ("tangential_force", "N"),
            ],
            SensorQuantity::BeamStress { .. } => &[("", "Pa")],
        }
    }
}
