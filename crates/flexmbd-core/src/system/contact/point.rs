//! The contact law at one point of the beam's centre line: the line load of the penalty and the
//! friction, and what it applies at a Gauss point to the element and the obstacle's carrier.

use super::{Contact, ObstacleState, Shape};
use crate::element::hermite::HermiteShape;
use crate::math::{cross, perp, Vec2, Vec8};
use nalgebra::{Matrix2, SMatrix};

/// 2×8 shape-function matrix S with r = S e.
type ShapeMatrix = SMatrix<f64, 2, 8>;
/// An 8×8 element block.
type Block8 = SMatrix<f64, 8, 8>;
/// A block over the element's 8 and the carrier's 3 coordinates.
pub type Block11 = SMatrix<f64, 11, 11>;
/// 2×3 derivative of a force by a rigid body's coordinates.
type Body2 = SMatrix<f64, 2, 3>;

/// S(ξ) of the Hermite weights `w`.
pub(super) fn shape_matrix(w: &[f64; 4]) -> ShapeMatrix {
    let mut m = ShapeMatrix::zeros();
    for i in 0..4 {
        m[(0, 2 * i)] = w[i];
        m[(1, 2 * i + 1)] = w[i];
    }
    m
}

/// The load per unit length at one centre-line point and its derivatives.
struct PointLoad {
    force: Vec2,
    /// ∂F/∂r, ∂F/∂ṙ.
    dr: Matrix2<f64>,
    dv: Matrix2<f64>,
    /// ∂F/∂q_b, ∂F/∂q̇_b of the obstacle's body.
    dq_body: Body2,
    dv_body: Body2,
    /// Surface point of the obstacle where the force acts, and its derivatives by r and q_b.
    surface: Vec2,
    surface_dr: Matrix2<f64>,
    surface_db: Body2,
    pressure: f64,
    friction: f64,
    /// The tangent t_c and ∂τ/∂w of the friction τ = −μpρ(w).
    tangent: Vec2,
    friction_rate: f64,
    energy: f64,
    dissipation: f64,
}

/// What the contact applies at one Gauss point of weight ds: the generalized force on the
/// element's coordinates and on the obstacle's carrier (a rigid body's x, y, θ, or a beam section's
/// centre and angle), their derivatives −∂Q/∂q and −∂Q/∂q̇ over [element's 8, carrier's 3], and the
/// point's share of the resultants.
pub(super) struct PointAction {
    /// Generalized force on the element [N, N·m].
    pub force: Vec8,
    /// Generalized force on the carrier [F_x, F_y, M_z].
    pub body_force: [f64; 3],
    /// The derivatives, where asked for.
    pub tangents: Option<Box<PointTangents>>,
    /// p ds, τ ds [N].
    pub normal: f64,
    /// See `normal`.
    pub friction: f64,
    /// ½kδ² ds [J] and the dissipated power [W].
    pub energy: f64,
    /// See `energy`.
    pub dissipation: f64,
}

/// −∂Q/∂q and −∂Q/∂q̇ of a [`PointAction`].
pub(super) struct PointTangents {
    /// −∂Q/∂q.
    pub stiffness: Block11,
    /// −∂Q/∂q̇.
    pub damping: Block11,
}

impl Contact {
    /// The load per unit length at centre-line point r with velocity ṙ, the section turning at φ̇ [rad/s]
    /// (its surface point then slips by −h φ̇ more along t).
    fn point_load(&self, o: &ObstacleState, r: Vec2, rdot: Vec2, turn_rate: f64) -> Option<PointLoad> {
        let (n, delta, dn) = match o.shape {
            Shape::Line(n) => (n, self.offset - n.dot(&(r - o.point)), Matrix2::zeros()),
            Shape::Circle(radius) => {
                let d = r - o.point;
                let dist = d.norm();
                let n = d / dist;
                (
                    n,
                    radius + self.offset - dist,
                    (Matrix2::identity() - n * n.transpose()) / dist,
                )
            }
        };
        if delta <= 0.0 {
            return None;
        }
        let surface = r - n * self.offset;
        let relative = rdot - o.velocity_at(surface);
        let delta_rate = -n.dot(&relative);
        let pressure = self.stiffness * delta + self.damping * delta_rate;
        // x_s = r − h n: n turns with r about a circle's centre, with the body's angle for a line
        let surface_dr = Matrix2::identity() - dn * self.offset;
        let mut surface_db = Body2::zeros();
        if let Some(b) = &o.body {
            let mut centre = Body2::zeros();
            centre[(0, 0)] = 1.0;
            centre[(1, 1)] = 1.0;
            centre.set_column(2, &perp(o.point - b.position));
            surface_db = match o.shape {
                Shape::Circle(_) => dn * centre * self.offset,
                Shape::Line(_) => {
                    let mut m = Body2::zeros();
                    m.set_column(2, &(-perp(n) * self.offset));
                    m
                }
            };
        }
        if pressure <= 0.0 {
            return Some(PointLoad {
                force: Vec2::zeros(),
                dr: Matrix2::zeros(),
                dv: Matrix2::zeros(),
                dq_body: Body2::zeros(),
                dv_body: Body2::zeros(),
                surface,
                surface_dr,
                surface_db,
                pressure: 0.0,
                friction: 0.0,
                tangent: perp(n),
                friction_rate: 0.0,
                energy: 0.5 * self.stiffness * delta * delta,
                dissipation: -self.stiffness * delta * delta_rate,
            });
        }
        // ∂p/∂r and ∂p/∂ṙ (δ̇ = −n·(ṙ − v_o), n turning with r about a circle's centre)
        let dp_dr = -n * self.stiffness - dn.transpose() * relative * self.damping;
        let dp_dv = -n * self.damping;
        let mut dr = n * dp_dr.transpose() + dn * pressure;
        let mut dv = n * dp_dv.transpose();
        let mut force = n * pressure;
        let (mut friction, mut friction_rate, mut slip_power) = (0.0, 0.0, 0.0);
        let t = perp(n);
        if let Some(f) = &self.friction {
            let w = t.dot(&relative) - self.offset * turn_rate;
            let (rho, drho) = f.regularized(w);
            friction = -f.coefficient * pressure * rho;
            friction_rate = -f.coefficient * pressure * drho;
            force += t * friction;
            dr -= t * dp_dr.transpose() * (f.coefficient * rho);
            dv -= t * (dp_dv * rho + t * (pressure * drho)).transpose() * f.coefficient;
            slip_power = -friction * w;
        }
        // the body moves the obstacle rigidly, as if r moved back by the body's motion at the point
        // that sets the force: a circle's centre, a line's point under r (whose normal turns too);
        // the velocities act through v_o at the surface point
        let (mut dq_body, mut dv_body) = (Body2::zeros(), Body2::zeros());
        if let Some(b) = &o.body {
            let rigid = |x: Vec2| {
                let mut m = Body2::zeros();
                m[(0, 0)] = 1.0;
                m[(1, 1)] = 1.0;
                m.set_column(2, &perp(x - b.position));
                m
            };
            dv_body = -dv * rigid(surface);
            match o.shape {
                Shape::Circle(_) => dq_body = -dr * rigid(o.point),
                Shape::Line(_) => {
                    dq_body = -dr * rigid(r);
                    let turn = perp(n) * pressure + perp(t) * friction;
                    dq_body.set_column(2, &(dq_body.column(2) + turn));
                }
            }
        }
        Some(PointLoad {
            force,
            dr,
            dv,
            dq_body,
            dv_body,
            surface,
            surface_dr,
            surface_db,
            pressure,
            friction,
            tangent: t,
            friction_rate,
            energy: 0.5 * self.stiffness * delta * delta,
            dissipation: (pressure - self.stiffness * delta) * delta_rate + slip_power,
        })
    }

    /// The action at ξ of the element of length l, coordinates e and velocities ė, weight ds [m];
    /// None where it does not press; derivatives only if `tangent`.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn point_action(
        &self,
        o: &ObstacleState,
        xi: f64,
        l: f64,
        e: &Vec8,
        edot: &Vec8,
        ds: f64,
        tangent: bool,
    ) -> Option<PointAction> {
        let shape = HermiteShape::at(xi, l);
        let s = shape_matrix(&shape.s);
        let (slope, slope_rate) = (shape.slope(e), shape.slope(edot));
        let turn_rate = cross(slope, slope_rate) / slope.norm_squared();
        let p = self.point_load(o, s * e, s * edot, turn_rate)?;
        // F acts at the surface point x_s = r − h n: on the centre line F and the couple
        // (x_s − r) × F = −hτ of the friction, work-conjugate to the tangent angle φ
        let couple = -self.offset * p.friction;
        let sx = shape_matrix(&shape.sx);
        let turn = sx.transpose() * (perp(slope) / slope.norm_squared()); // ∂φ/∂e = ∂φ̇/∂ė
                                                                          // −∂Q/∂q: the beam block, the beam–body blocks and the body block, where the body
                                                                          // takes −F at the surface point: Q_b = −G F, G = [I; (x_s − x_b)⊥ᵀ]
        let mut g = SMatrix::<f64, 3, 2>::zeros();
        let arm = o.body.map_or(Vec2::zeros(), |b| p.surface - b.position);
        g[(0, 0)] = 1.0;
        g[(1, 1)] = 1.0;
        g.set_row(2, &perp(arm).transpose());
        let fb = -(g * p.force) * ds;
        let mut act = PointAction {
            force: s.transpose() * p.force * ds + turn * (couple * ds),
            body_force: [fb[0], fb[1], fb[2]],
            tangents: None,
            normal: p.pressure * ds,
            friction: p.friction * ds,
            energy: p.energy * ds,
            dissipation: p.dissipation * ds,
        };
        if !tangent {
            return Some(act);
        }
        let mut t = Box::new(PointTangents {
            stiffness: Block11::zeros(),
            damping: Block11::zeros(),
        });
        // the friction's and the couple's rates through the slip's −hφ̇: with T = Sᵀt, G = ∂φ/∂e,
        // ∂w/∂ė = T − hG, −∂(Tτ − hGτ)/∂ė ⊃ h τ_w (T Gᵀ + G Tᵀ − h G Gᵀ)
        // and the couple's rate through p's damping part: −∂(−hGτ)/∂ė ⊃ −h(τc/p) G (Sᵀn)ᵀ
        if p.friction != 0.0 {
            let (t_map, n_map) = (s.transpose() * p.tangent, s.transpose() * -perp(p.tangent));
            let h = self.offset;
            let block: Block8 = (t_map * turn.transpose() + turn * t_map.transpose() - turn * turn.transpose() * h)
                * (h * p.friction_rate * ds)
                - turn * n_map.transpose() * (h * p.friction * self.damping / p.pressure * ds);
            let mut view = t.damping.fixed_view_mut::<8, 8>(0, 0);
            view += block;
        }
        let PointTangents { stiffness, damping } = &mut *t;
        for (m, d_beam, d_body) in [(&mut *stiffness, p.dr, p.dq_body), (&mut *damping, p.dv, p.dv_body)] {
            let beam: Block8 = -(s.transpose() * d_beam * s) * ds;
            let mut view = m.fixed_view_mut::<8, 8>(0, 0);
            view += beam;
            if o.body.is_some() {
                let mut view = m.fixed_view_mut::<8, 3>(0, 8);
                view += -(s.transpose() * d_body) * ds;
                let mut view = m.fixed_view_mut::<3, 8>(8, 0);
                view += (g * d_beam * s) * ds;
                let mut view = m.fixed_view_mut::<3, 3>(8, 8);
                view += (g * d_body) * ds;
            }
        }
        if o.body.is_some() {
            // the moment's arm x_s − x_b moves too: −∂(−arm × F)/∂q = −F⊥ᵀ ∂arm/∂q
            let f = perp(p.force).transpose() * ds;
            let mut row = stiffness.fixed_view_mut::<1, 8>(10, 0);
            row -= f * p.surface_dr * s;
            let mut arm_db = p.surface_db;
            arm_db[(0, 0)] -= 1.0;
            arm_db[(1, 1)] -= 1.0;
            let mut row = stiffness.fixed_view_mut::<1, 3>(10, 8);
            row -= f * arm_db;
        }
        act.tangents = Some(t);
        Some(act)
    }
}
