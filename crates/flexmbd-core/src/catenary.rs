//! A catenary ([`CatenarySpec`]) expanded into ordinary items, its droppers' lengths found so that
//! the static equilibrium under gravity has the contact wire at its designed heights.
//!
//! The shape finding solves the two wires apart, each a subproblem of the whole line's
//! equilibrium (the droppers are massless springs, so each carries one tension F_i):
//! 1. the contact wire alone, held at its designed height at every dropper and steady arm: the
//!    holds' reactions are the droppers' tensions F_i and the steady arms' preloads;
//! 2. the messenger alone, held at its supports and pulled down by F_i at the droppers: its
//!    heights there;
//! 3. each dropper's rest length ℓ_i − F_i/k from its length ℓ_i between the two clamps.
//!
//! The wires are free to move along x at their supports and at the balance weight, so their
//! points shift along the line as they sag (the messenger's by about 8f²/(3L) per span of sag
//! f); each wire's mesh is placed so that its clamps end where the droppers hang plumb and its
//! supports at the masts' x (a fixed point of x_final(s) = x_target, a few passes). The whole
//! line then starts in its equilibrium; a static solve of it checks the heights
//! ([`CatenaryDesign::height_error`]).

use crate::element::ancf_beam_2d::StressCurvature;
use crate::error::{Error, Result};
use crate::model::{
    BeamSpec, CatenarySpec, CoordinateSpec, Elements, Fibre, JointSpec, LoadSpec, MarkerSpec, ModelSpec,
    NodeCoordinate, OuterFibre, PathPoint, PointMass, SensorQuantity, SensorSpec, SpringSpec, StressMethod,
    SupportSpec, WireSpec,
};
use crate::solver::{solve_static, StaticOptions};
use crate::system::checks::{finite, non_negative, positive};
use crate::system::System;
use crate::time_function::TimeFunction;
use serde::Serialize;

/// What a catenary's shape finding found.
#[derive(Clone, Debug, Serialize)]
pub struct CatenaryDesign {
    /// Name of the line.
    pub name: String,
    /// The droppers in order along the line.
    pub droppers: Vec<DropperDesign>,
    /// The supports in order along the line.
    pub supports: Vec<SupportDesign>,
    /// Largest |y − designed y| of the contact wire at the droppers and supports in the static
    /// equilibrium of the whole line [m].
    pub height_error: f64,
    /// The evaluation section's first and last span, from 1.
    pub evaluation_spans: [usize; 2],
    /// The evaluation section's start and end along the contact wire: arc lengths [m].
    pub evaluation_section: [f64; 2],
    /// The evaluation section's supports, where the line records the contact wire's position.
    pub evaluation_supports: Vec<SensorPoint>,
    /// The evaluation section's droppers' clamps and steady arms, in order along the line, where
    /// the line records the contact wire's outer fibres' stress (sensors `SENSOR.top`, `.bottom`).
    pub evaluation_clamps: Vec<SensorPoint>,
}

/// A point of the contact wire that the line records.
#[derive(Clone, Debug, Serialize)]
pub struct SensorPoint {
    /// What stands there: `support K`, `steady arm K` or `dropper S.J`.
    pub name: String,
    /// Its sensor's name (of a stress: the prefix of the two sensors' names).
    pub sensor: String,
    /// Its arc length along the contact wire [m].
    pub arc_length: f64,
}

/// A dropper as the shape finding found it.
#[derive(Clone, Debug, Serialize)]
pub struct DropperDesign {
    /// Name of its spring.
    pub name: String,
    /// Its position x along the line [m].
    pub x: f64,
    /// Its clamp's arc length along the contact wire [m].
    pub arc_length: f64,
    /// The contact wire's designed height there [m].
    pub contact_height: f64,
    /// Its unstretched length [m].
    pub rest_length: f64,
    /// Its length in the static equilibrium [m].
    pub length: f64,
    /// Its static tension [N].
    pub force: f64,
}

/// A support as the shape finding found it.
#[derive(Clone, Debug, Serialize)]
pub struct SupportDesign {
    /// Its position x along the line [m].
    pub x: f64,
    /// The contact wire's arc length there [m].
    pub arc_length: f64,
    /// The upward force holding the contact wire at its height: the steady arm's preload [N]
    /// (0 at the line's ends, which are held).
    pub steady_arm_force: f64,
    /// The upward force holding the messenger [N].
    pub messenger_force: f64,
}

/// What stands at a point of the line where both wires have a node.
#[derive(Clone, Copy, Debug, PartialEq)]
enum Station {
    /// Support k (0 at the first).
    Support(usize),
    /// Dropper j (from 0) of span s (from 0).
    Dropper(usize, usize),
}

/// A wire's mesh: the stations' positions along its straight path and its start coordinates.
struct Wire<'a> {
    name: String,
    spec: &'a WireSpec,
    y: f64,
    /// The path's x of each station (arc length + the first's x).
    path_x: Vec<f64>,
    /// The elements beside the stations [m] (None: equal elements).
    smallest: Option<f64>,
    nodes: Option<Vec<[f64; 4]>>,
}

/// The holds of a wire alone: (station, held y), and the forces on it: (station, F_y).
type Holds = Vec<(usize, f64)>;

/// The nodes' x [m] of a wire with n elements between each pair of neighbouring `stations` [m]:
/// equal elements, or elements growing from `smallest` [m] at both stations towards the
/// interval's middle by a common ratio r ≥ 1, Σₖ smallest·r^min(k, n−1−k) = the interval's length.
fn mesh_x(stations: &[f64], n: usize, smallest: Option<f64>) -> Vec<f64> {
    let mut x = Vec::with_capacity((stations.len() - 1) * n + 1);
    for w in stations.windows(2) {
        let length = w[1] - w[0];
        let sizes = element_sizes(n, smallest.filter(|&h| h * (n as f64) < length), length);
        let mut at = w[0];
        for h in sizes {
            x.push(at);
            at += h;
        }
    }
    x.push(stations[stations.len() - 1]);
    x
}

/// The n element lengths of an interval of `length` [m] (see [`mesh_x`]).
fn element_sizes(n: usize, smallest: Option<f64>, length: f64) -> Vec<f64> {
    let Some(h) = smallest else {
        return vec![length / n as f64; n];
    };
    let sizes = |r: f64| -> Vec<f64> { (0..n).map(|k| h * r.powi(k.min(n - 1 - k) as i32)).collect() };
    let total = |r: f64| -> f64 { sizes(r).iter().sum() };
    let (mut low, mut high) = (1.0, 2.0);
    while total(high) < length {
        high *= 2.0;
    }
    for _ in 0..100 {
        let r = 0.5 * (low + high);
        if total(r) < length {
            low = r;
        } else {
            high = r;
        }
    }
    let mut out = sizes(0.5 * (low + high));
    let scale = length / out.iter().sum::<f64>();
    out.iter_mut().for_each(|s| *s *= scale);
    out
}

impl CatenarySpec {
    /// The stations along the line and their target x [m].
    fn stations(&self) -> Vec<(Station, f64)> {
        let mut out = Vec::new();
        for s in 0..self.spans {
            let x0 = self.start[0] + s as f64 * self.span_length;
            out.push((Station::Support(s), x0));
            for (j, d) in self.droppers.positions.iter().enumerate() {
                out.push((Station::Dropper(s, j), x0 + d));
            }
        }
        out.push((
            Station::Support(self.spans),
            self.start[0] + self.spans as f64 * self.span_length,
        ));
        out
    }

    /// The contact wire's designed height at x [m]: the supports' height less presag · 4ξ(1 − ξ).
    pub fn designed_height(&self, x: f64) -> f64 {
        let xi = self.in_span(x);
        self.start[1] - self.presag * 4.0 * xi * (1.0 - xi)
    }

    /// ξ ∈ [0, 1] of x in its span.
    fn in_span(&self, x: f64) -> f64 {
        let u = (x - self.start[0]) / self.span_length;
        u - u.floor().clamp(0.0, self.spans as f64 - 1.0)
    }

    /// The contact wire's nodes on its designed profile, n per interval between the stations at x
    /// `stations` ([`mesh_x`]): [x, y, cos φ, sin φ] along the parabolas.
    fn designed_nodes(&self, stations: &[f64], n: usize) -> Vec<[f64; 4]> {
        let node = |x: f64| {
            let slope = -self.presag * 4.0 * (1.0 - 2.0 * self.in_span(x)) / self.span_length;
            let c = 1.0 / slope.hypot(1.0);
            [x, self.designed_height(x), c, slope * c]
        };
        mesh_x(stations, n, self.clamp_element_length)
            .into_iter()
            .map(node)
            .collect()
    }

    fn check(&self) -> Result<()> {
        let item = self.name.as_str();
        let positive = |field: &str, v: f64| positive(item, field, v).map(drop);
        let non_negative = |field: &str, v: f64| non_negative(item, field, v).map(drop);
        if self.spans == 0 {
            return Err(Error::model(item, "spans", "a line needs at least one span"));
        }
        if let Some([a, b]) = self.evaluation_spans {
            if !(1 <= a && a <= b && b <= self.spans) {
                return Err(Error::model(
                    item,
                    "evaluation_spans",
                    format!(
                        "[{a}, {b}] is not allowed; the first and the last span of the section, from 1, with 1 ≤ first ≤ last ≤ spans = {}",
                        self.spans
                    ),
                ));
            }
        }
        if self.elements_per_interval == 0 {
            return Err(Error::model(
                item,
                "elements_per_interval",
                "at least one element is needed",
            ));
        }
        positive("span_length", self.span_length)?;
        positive("encumbrance", self.encumbrance)?;
        if let Some(h) = self.clamp_element_length {
            positive("clamp_element_length", h)?;
        }
        non_negative("presag", self.presag)?;
        for (k, v) in self.start.iter().enumerate() {
            finite(item, &format!("start[{k}]"), *v)?;
        }
        for (wire, w) in [("contact_wire", &self.contact_wire), ("messenger", &self.messenger)] {
            positive(&format!("{wire}.tension"), w.tension)?;
            positive(&format!("{wire}.youngs_modulus"), w.youngs_modulus)?;
            positive(&format!("{wire}.density"), w.density)?;
            positive(&format!("{wire}.section.area"), w.section.area)?;
            positive(&format!("{wire}.section.second_moment"), w.section.second_moment)?;
            positive(&format!("{wire}.section.fibre_top"), w.section.fibre_top)?;
            positive(&format!("{wire}.section.fibre_bottom"), -w.section.fibre_bottom)?;
            non_negative(&format!("{wire}.damping_beta"), w.damping_beta)?;
            non_negative(&format!("{wire}.clamp_mass"), w.clamp_mass)?;
        }
        let d = &self.droppers;
        positive("droppers.stiffness", d.stiffness)?;
        non_negative("droppers.damping", d.damping)?;
        non_negative("droppers.mass", d.mass)?;
        if d.positions.is_empty() {
            return Err(Error::model(
                item,
                "droppers.positions",
                "a span needs at least one dropper",
            ));
        }
        let mut last = 0.0;
        for (j, &p) in d.positions.iter().enumerate() {
            if !(p > last && p < self.span_length) {
                return Err(Error::model(
                    item,
                    format!("droppers.positions[{j}]"),
                    format!(
                        "{p} m is not allowed; the positions must increase from the span's first support (0) and stay inside the span (< {} m)",
                        self.span_length
                    ),
                ));
            }
            last = p;
        }
        for (field, s) in [
            ("steady_arm", Some(&self.steady_arm)),
            ("messenger_support", self.messenger_support.as_ref()),
        ] {
            if let Some(s) = s {
                non_negative(&format!("{field}.mass"), s.mass)?;
                non_negative(&format!("{field}.stiffness"), s.stiffness)?;
                non_negative(&format!("{field}.damping"), s.damping)?;
            }
        }
        Ok(())
    }
}

impl<'a> Wire<'a> {
    fn new(name: String, spec: &'a WireSpec, y: f64, stations: &[(Station, f64)], smallest: Option<f64>) -> Self {
        Wire {
            name,
            spec,
            y,
            path_x: stations.iter().map(|(_, x)| *x).collect(),
            smallest,
            nodes: None,
        }
    }

    /// The arc length of station i [m].
    fn arc_length(&self, i: usize) -> f64 {
        self.path_x[i] - self.path_x[0]
    }

    fn point(&self, i: usize) -> MarkerSpec {
        MarkerSpec::Beam {
            beam: self.name.clone(),
            arc_length: self.arc_length(i),
        }
    }

    /// The beam with its lumped masses (station, m).
    fn beam(&self, n: usize, masses: &[(usize, f64)]) -> BeamSpec {
        let w = self.spec;
        BeamSpec {
            name: self.name.clone(),
            points: mesh_x(&self.path_x, n, self.smallest)
                .into_iter()
                .map(|x| PathPoint::Point([x, self.y].into()))
                .collect(),
            elements: Elements::PerSegment(vec![1; (self.path_x.len() - 1) * n]),
            material: None,
            youngs_modulus: w.youngs_modulus,
            density: w.density,
            section: w.section,
            damping_beta: w.damping_beta,
            axial_strain: Default::default(),
            curvature: Default::default(),
            integration: Default::default(),
            velocity: None,
            prestrain: w.tension / (w.youngs_modulus * w.section.area),
            natural_length: None,
            reference_shape: Default::default(),
            node_coordinates: self.nodes.clone(),
            point_masses: masses
                .iter()
                .filter(|(_, m)| *m > 0.0)
                .map(|&(i, mass)| PointMass {
                    arc_length: self.arc_length(i),
                    mass,
                })
                .collect(),
        }
    }

    /// Held at its first station, at height y at the last with the tension T pulling along +x.
    fn ends(&self, n: usize) -> (Vec<JointSpec>, LoadSpec) {
        let last = self.path_x.len() - 1;
        let joints = vec![
            JointSpec::PinToGround {
                name: format!("{}.anchor", self.name),
                at: self.point(0),
            },
            self.hold(format!("{}.end", self.name), last, n, self.y),
        ];
        let tension = LoadSpec::Force {
            name: format!("{}.tension", self.name),
            at: self.point(last),
            force: [self.spec.tension, 0.0].into(),
            follower: false,
            function: TimeFunction::default(),
        };
        (joints, tension)
    }

    /// Station i's node held at height y.
    fn hold(&self, name: String, i: usize, n: usize, y: f64) -> JointSpec {
        JointSpec::Prescribed {
            name,
            coordinate: CoordinateSpec::BeamNode {
                beam: self.name.clone(),
                node: i * n,
                coordinate: NodeCoordinate::Y,
            },
            function: TimeFunction::Constant { value: y },
        }
    }

    /// The wire alone under gravity, held at `holds` (station, y) and loaded by `forces` (station,
    /// F_y), its mesh placed so that the stations end at x `targets`: the holds' upward reactions
    /// [N] and the stations' positions [m]; the start coordinates are kept for the next solve.
    #[allow(clippy::too_many_arguments)]
    fn solve_alone(
        &mut self,
        item: &str,
        gravity: [f64; 2],
        n: usize,
        masses: &[(usize, f64)],
        holds: &Holds,
        forces: &Holds,
        targets: &[f64],
    ) -> Result<(Vec<f64>, Vec<[f64; 2]>)> {
        for _pass in 0..8 {
            let (joints, tension) = self.ends(n);
            let mut model = ModelSpec {
                gravity: gravity.into(),
                beams: vec![self.beam(n, masses)],
                joints,
                loads: vec![tension],
                ..ModelSpec::default()
            };
            model.joints.extend(
                holds
                    .iter()
                    .enumerate()
                    .map(|(k, &(i, y))| self.hold(format!("hold.{k}"), i, n, y)),
            );
            model
                .loads
                .extend(forces.iter().enumerate().map(|(k, &(i, f))| LoadSpec::Force {
                    name: format!("load.{k}"),
                    at: self.point(i),
                    force: [0.0, f].into(),
                    follower: false,
                    function: TimeFunction::default(),
                }));
            let system = System::new(&model)?;
            let solution = solve_static(&system, &StaticOptions::default()).map_err(|e| {
                Error::model(
                    item,
                    "",
                    format!(
                        "the shape finding of '{}' alone found no static equilibrium: {e}",
                        self.name
                    ),
                )
            })?;
            let q = &solution.coordinates;
            let beam = &system.beams[0];
            let node = |j: usize| -> [f64; 4] { core::array::from_fn(|k| q[beam.first_dof + 4 * j + k]) };
            self.nodes = Some((0..=beam.geometry.elements()).map(node).collect());
            let positions: Vec<[f64; 2]> = (0..self.path_x.len())
                .map(|i| {
                    let [x, y, ..] = node(i * n);
                    [x, y]
                })
                .collect();
            let reactions = (0..holds.len())
                .map(|k| {
                    let name = format!("hold.{k}");
                    let c = system
                        .constraints
                        .iter()
                        .find(|c| c.name == name)
                        .expect("the hold's joint");
                    -solution.multipliers[c.row]
                })
                .collect();
            let off = positions
                .iter()
                .zip(targets)
                .fold(0.0f64, |m, (p, t)| m.max((p[0] - t).abs()));
            if off <= 1e-5 {
                return Ok((reactions, positions));
            }
            for ((x, p), t) in self.path_x.iter_mut().zip(&positions).zip(targets).skip(1) {
                *x -= p[0] - t;
            }
        }
        Err(Error::model(
            item,
            "",
            format!(
                "the shape finding could not place the stations of '{}' at their x",
                self.name
            ),
        ))
    }
}

/// A support's mass, spring–damper and preload on `wire` at station i: the items of the whole line.
fn support_items(
    base: &str,
    wire: &Wire,
    i: usize,
    position: [f64; 2],
    support: &SupportSpec,
    preload: f64,
    items: &mut ModelSpec,
) {
    items.loads.push(LoadSpec::Force {
        name: format!("{base}.preload"),
        at: wire.point(i),
        force: [0.0, preload].into(),
        follower: false,
        function: TimeFunction::default(),
    });
    if support.stiffness > 0.0 || support.damping > 0.0 {
        items.springs.push(SpringSpec::Translational {
            name: base.to_string(),
            a: MarkerSpec::Ground {
                position: [position[0], position[1] - 1.0].into(),
                angle: Default::default(),
            },
            b: wire.point(i),
            stiffness: support.stiffness,
            damping: support.damping,
            rest_length: Some(1.0),
            tension_only: false,
        });
    }
}

/// A line's two wires, what they carry and where they are held, before and during the shape
/// finding.
struct Line<'a> {
    spec: &'a CatenarySpec,
    n: usize,
    stations: Vec<(Station, f64)>,
    contact: Wire<'a>,
    messenger: Wire<'a>,
    contact_masses: Vec<(usize, f64)>,
    messenger_masses: Vec<(usize, f64)>,
    /// The contact wire held at its designed heights at the droppers and steady arms.
    contact_holds: Holds,
    /// The messenger held at its supports between the ends.
    messenger_holds: Holds,
}

/// What the shape finding found: the holds' reactions [N] and the stations' positions [m] of
/// each wire.
struct Found {
    contact_reactions: Vec<f64>,
    contact_at: Vec<[f64; 2]>,
    messenger_reactions: Vec<f64>,
    messenger_at: Vec<[f64; 2]>,
}

impl<'a> Line<'a> {
    fn new(spec: &'a CatenarySpec) -> Result<Self> {
        spec.check()?;
        let item = spec.name.as_str();
        let n = spec.elements_per_interval;
        let stations = spec.stations();
        let last = spec.spans;
        let interior = |s: &Station| matches!(s, Station::Support(k) if *k > 0 && *k < last);
        let half_dropper = 0.5 * spec.droppers.mass;
        let masses = |clamp: f64, support: Option<&SupportSpec>| -> Vec<(usize, f64)> {
            stations
                .iter()
                .enumerate()
                .filter_map(|(i, (s, _))| match s {
                    Station::Dropper(..) => Some((i, clamp + half_dropper)),
                    s if interior(s) => support.map(|m| (i, m.mass)),
                    _ => None,
                })
                .collect()
        };
        let top = spec.start[1] + spec.encumbrance;
        Ok(Line {
            spec,
            n,
            contact: Wire::new(
                format!("{item}.contact_wire"),
                &spec.contact_wire,
                spec.start[1],
                &stations,
                spec.clamp_element_length,
            ),
            messenger: Wire::new(
                format!("{item}.messenger"),
                &spec.messenger,
                top,
                &stations,
                spec.clamp_element_length,
            ),
            contact_masses: masses(spec.contact_wire.clamp_mass, Some(&spec.steady_arm)),
            messenger_masses: masses(spec.messenger.clamp_mass, spec.messenger_support.as_ref()),
            contact_holds: stations
                .iter()
                .enumerate()
                .filter(|(_, (s, _))| matches!(s, Station::Dropper(..)) || interior(s))
                .map(|(i, (_, x))| (i, spec.designed_height(*x)))
                .collect(),
            messenger_holds: stations
                .iter()
                .enumerate()
                .filter(|(_, (s, _))| interior(s))
                .map(|(i, _)| (i, top))
                .collect(),
            stations,
        })
    }

    /// The droppers' tensions (station, F) from the contact wire's reactions; an error names a
    /// dropper that would have to push.
    fn tensions(&self, reactions: &[f64]) -> Result<Vec<(usize, f64)>> {
        let mut out = Vec::new();
        for (&(i, _), &f) in self.contact_holds.iter().zip(reactions) {
            if let Station::Dropper(s, j) = self.stations[i].0 {
                if f < 0.0 {
                    return Err(Error::model(
                        self.spec.name.as_str(),
                        format!("droppers.positions[{j}]"),
                        format!(
                            "dropper {}.{} would have to push the contact wire down by {:.3} N to hold it at its designed height; a dropper only pulls (less pre-sag, or other dropper positions)",
                            s + 1,
                            j + 1,
                            -f
                        ),
                    ));
                }
                out.push((i, f));
            }
        }
        Ok(out)
    }

    /// The shape finding under `gravity`: the contact wire held at its heights, then the
    /// messenger pulled down by the droppers' tensions, each wire's mesh placed to hang plumb.
    fn find(&mut self, gravity: [f64; 2]) -> Result<Found> {
        let (item, n) = (self.spec.name.as_str(), self.n);
        let targets: Vec<f64> = self.stations.iter().map(|(_, x)| *x).collect();
        self.contact.nodes = Some(self.spec.designed_nodes(&targets, n));
        let (contact_reactions, contact_at) = self.contact.solve_alone(
            item,
            gravity,
            n,
            &self.contact_masses,
            &self.contact_holds,
            &Vec::new(),
            &targets,
        )?;
        let pulls: Holds = self
            .tensions(&contact_reactions)?
            .iter()
            .map(|&(i, f)| (i, -f))
            .collect();
        let plumb: Vec<f64> = contact_at.iter().map(|p| p[0]).collect();
        let (messenger_reactions, messenger_at) = self.messenger.solve_alone(
            item,
            gravity,
            n,
            &self.messenger_masses,
            &self.messenger_holds,
            &pulls,
            &plumb,
        )?;
        Ok(Found {
            contact_reactions,
            contact_at,
            messenger_reactions,
            messenger_at,
        })
    }

    /// The whole line's items with what the shape finding `found` (None: straight wires, droppers
    /// as long as the wires are apart, no preloads), its droppers and supports.
    fn items(
        &self,
        gravity: [f64; 2],
        found: Option<&Found>,
    ) -> Result<(ModelSpec, Vec<DropperDesign>, Vec<SupportDesign>)> {
        let (spec, n, item) = (self.spec, self.n, self.spec.name.as_str());
        let (contact, messenger) = (&self.contact, &self.messenger);
        let straight = |wire: &Wire| -> Vec<[f64; 2]> { wire.path_x.iter().map(|&x| [x, wire.y]).collect() };
        let contact_at = found.map_or_else(|| straight(contact), |f| f.contact_at.clone());
        let messenger_at = found.map_or_else(|| straight(messenger), |f| f.messenger_at.clone());
        let zeros = |holds: &Holds| vec![0.0; holds.len()];
        let contact_reactions = found.map_or_else(|| zeros(&self.contact_holds), |f| f.contact_reactions.clone());
        let messenger_reactions = found.map_or_else(|| zeros(&self.messenger_holds), |f| f.messenger_reactions.clone());
        let mut items = ModelSpec {
            gravity: gravity.into(),
            beams: vec![
                contact.beam(n, &self.contact_masses),
                messenger.beam(n, &self.messenger_masses),
            ],
            ..ModelSpec::default()
        };
        for wire in [contact, messenger] {
            let (joints, tension) = wire.ends(n);
            items.joints.extend(joints);
            items.loads.push(tension);
        }
        let mut steady_arm = vec![0.0; spec.spans + 1];
        let mut messenger_force = vec![0.0; spec.spans + 1];
        for (&(i, y), &f) in self.messenger_holds.iter().zip(&messenger_reactions) {
            let Station::Support(k) = self.stations[i].0 else {
                unreachable!("holds at supports")
            };
            messenger_force[k] = f;
            let base = format!("{item}.messenger_support.{k}");
            match &spec.messenger_support {
                None => items.joints.push(messenger.hold(base, i, n, y)),
                Some(support) => support_items(&base, messenger, i, messenger_at[i], support, f, &mut items),
            }
        }
        for (&(i, _), &f) in self.contact_holds.iter().zip(&contact_reactions) {
            if let Station::Support(k) = self.stations[i].0 {
                steady_arm[k] = f;
                let base = format!("{item}.steady_arm.{k}");
                support_items(&base, contact, i, contact_at[i], &spec.steady_arm, f, &mut items);
            }
        }
        let d = &spec.droppers;
        let mut droppers = Vec::new();
        for (i, f) in self.tensions(&contact_reactions)? {
            let Station::Dropper(s, j) = self.stations[i].0 else {
                unreachable!("tensions at droppers")
            };
            let name = format!("{item}.dropper.{}.{}", s + 1, j + 1);
            let (a, b) = (contact_at[i], messenger_at[i]);
            let length = (b[0] - a[0]).hypot(b[1] - a[1]);
            let rest_length = length - f / d.stiffness;
            if rest_length <= 0.0 {
                return Err(Error::model(
                    item,
                    "encumbrance",
                    format!("dropper {}.{} would be {length:.4} m long under {f:.1} N, shorter than its stretch; the encumbrance is too small for the messenger's sag", s + 1, j + 1),
                ));
            }
            items.springs.push(SpringSpec::Translational {
                name: name.clone(),
                a: contact.point(i),
                b: messenger.point(i),
                stiffness: d.stiffness,
                damping: d.damping,
                rest_length: Some(rest_length),
                tension_only: true,
            });
            droppers.push(DropperDesign {
                name,
                x: self.stations[i].1,
                arc_length: contact.arc_length(i),
                contact_height: spec.designed_height(self.stations[i].1),
                rest_length,
                length,
                force: f,
            });
        }
        let supports = self
            .stations
            .iter()
            .enumerate()
            .filter_map(|(i, (s, x))| match s {
                Station::Support(k) => Some(SupportDesign {
                    x: *x,
                    arc_length: contact.arc_length(i),
                    steady_arm_force: steady_arm[*k],
                    messenger_force: messenger_force[*k],
                }),
                Station::Dropper(..) => None,
            })
            .collect();
        items.sensors.extend(self.sensors());
        Ok((items, droppers, supports))
    }

    /// The stations of the evaluation section, in order: (index, station).
    fn evaluated(&self) -> impl Iterator<Item = (usize, Station)> + '_ {
        let [a, b] = self.spec.evaluation_spans();
        self.stations.iter().enumerate().filter_map(move |(i, &(station, _))| {
            let inside = match station {
                Station::Support(k) => a - 1 <= k && k <= b,
                Station::Dropper(s, _) => a - 1 <= s && s < b,
            };
            inside.then_some((i, station))
        })
    }

    /// The evaluation section's recorded points, in order along the line: its supports (position
    /// sensors) and its droppers' clamps and steady arms (stress sensors, `.top` and `.bottom`).
    fn evaluation_points(&self) -> (Vec<SensorPoint>, Vec<SensorPoint>) {
        let item = self.spec.name.as_str();
        let (mut supports, mut clamps) = (Vec::new(), Vec::new());
        for (i, station) in self.evaluated() {
            let arc_length = self.contact.arc_length(i);
            let point = |name: String, sensor: String| SensorPoint {
                name,
                sensor,
                arc_length,
            };
            match station {
                Station::Support(k) => {
                    supports.push(point(format!("support {k}"), format!("{item}.support.{k}")));
                    if 0 < k && k < self.spec.spans {
                        clamps.push(point(
                            format!("steady arm {k}"),
                            format!("{item}.steady_arm_stress.{k}"),
                        ));
                    }
                }
                Station::Dropper(s, j) => {
                    let (s, j) = (s + 1, j + 1);
                    clamps.push(point(
                        format!("dropper {s}.{j}"),
                        format!("{item}.clamp_stress.{s}.{j}"),
                    ));
                }
            }
        }
        (supports, clamps)
    }

    /// The evaluation section's sensors: the contact wire's position at each support, and its
    /// outer fibres' stress at each dropper's clamp and steady arm.
    fn sensors(&self) -> Vec<SensorSpec> {
        let sensor = |name: String, quantity| SensorSpec {
            name,
            quantity,
            output_interval: None,
        };
        let (supports, clamps) = self.evaluation_points();
        let mut sensors: Vec<SensorSpec> = supports
            .into_iter()
            .map(|p| {
                let at = MarkerSpec::Beam {
                    beam: self.contact.name.clone(),
                    arc_length: p.arc_length,
                };
                sensor(p.sensor, SensorQuantity::Position { at, relative_to: None })
            })
            .collect();
        for p in clamps {
            for (side, fibre) in [("top", OuterFibre::Top), ("bottom", OuterFibre::Bottom)] {
                let quantity = SensorQuantity::Stress {
                    beam: self.contact.name.clone(),
                    arc_length: p.arc_length,
                    follows: None,
                    fibre: Fibre::Outer(fibre),
                    method: StressMethod::default(),
                    curvature: StressCurvature::default(),
                };
                sensors.push(sensor(format!("{}.{side}", p.sensor), quantity));
            }
        }
        sensors
    }
}

/// The catenary `spec`'s items without the shape finding: straight wires, droppers as long as the
/// wires are apart, no preloads (what a model's check sees: its names, references and numbers).
pub fn expand(spec: &CatenarySpec) -> Result<ModelSpec> {
    Ok(Line::new(spec)?.items([0.0, 0.0], None)?.0)
}

/// The catenary `spec` expanded under `gravity` [m/s²], its droppers' lengths found: the line's
/// beams, springs, loads and joints, starting in its static equilibrium, and what was found.
pub fn design(spec: &CatenarySpec, gravity: [f64; 2]) -> Result<(ModelSpec, CatenaryDesign)> {
    let mut line = Line::new(spec)?;
    let found = line.find(gravity)?;
    let (mut items, droppers, supports) = line.items(gravity, Some(&found))?;
    let height_error = check_heights(spec, &mut items, &line.stations, line.n)?;
    let (supports_in, clamps) = line.evaluation_points();
    let design = CatenaryDesign {
        name: spec.name.clone(),
        droppers,
        supports,
        height_error,
        evaluation_spans: spec.evaluation_spans(),
        evaluation_section: [supports_in[0].arc_length, supports_in[supports_in.len() - 1].arc_length],
        evaluation_supports: supports_in,
        evaluation_clamps: clamps,
    };
    Ok((items, design))
}

/// The static equilibrium of the whole line `items`, kept as its start: the largest distance of
/// the contact wire from its designed heights at the stations [m].
fn check_heights(spec: &CatenarySpec, items: &mut ModelSpec, stations: &[(Station, f64)], n: usize) -> Result<f64> {
    let system = System::new(items)?;
    let solution = solve_static(&system, &StaticOptions::default()).map_err(|e| {
        Error::model(
            spec.name.as_str(),
            "",
            format!("the whole line found no static equilibrium from its shape finding's: {e}"),
        )
    })?;
    let q = &solution.coordinates;
    let mut error = 0.0f64;
    for (beam, spec_beam) in system.beams.iter().zip(items.beams.iter_mut()) {
        let node = |j: usize| -> [f64; 4] { core::array::from_fn(|k| q[beam.first_dof + 4 * j + k]) };
        spec_beam.node_coordinates = Some((0..=beam.geometry.elements()).map(node).collect());
    }
    let contact = &system.beams[0];
    for (i, (_, x)) in stations.iter().enumerate() {
        let y = q[contact.first_dof + 4 * i * n + 1];
        error = error.max((y - spec.designed_height(*x)).abs());
    }
    Ok(error)
}

#[cfg(test)]
mod tests;
