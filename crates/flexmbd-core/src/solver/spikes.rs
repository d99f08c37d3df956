//! The watch on the sliding joints' normal forces: a bilateral joint makes its body follow the
//! beam's centre line r(s) exactly, so the body's acceleration holds ṡ² r_ss, and r_ss of cubic
//! elements jumps at every node. A body crossing elements at speed then takes a force jump
//! m ṡ² Δκ at each node, which the step cannot follow: the force swings by orders of magnitude
//! around its true value (a 10 kg body at 68 m/s on a 20 kN wire: ±8e6 N about 120 N). A corner
//! of a polyline rail is an impulse of the same kind (a 1 kg cart at 0.5 m/s over a 10° corner
//! rings the rail with ±4e3 N about 9.8 N). Such a run carries a warning that says so and what to
//! use instead.

use crate::system::constraint::ConstraintKind;
use crate::system::System;

/// A jump of a sliding joint's normal force between consecutive outputs beyond this multiple of
/// the force's median magnitude over the run is a spike: a smooth force sampled at the outputs
/// changes by a fraction of its level between them.
pub const SPIKE_WARNING: f64 = 5.0;
/// More spikes than this make a warning: a corner of the beam or an impact is one event, a jump up
/// and one down; crossing elements at speed makes one at every node. A force whose median jump
/// exceeds its median magnitude is noise at every output (spikes that have grown into the level
/// itself) and makes a warning too.
pub const SPIKES_ALLOWED: usize = 4;

/// The normal force of every sliding joint at every output.
pub struct SpikeWatch {
    /// (constraint index, normal force at each output [N]).
    joints: Vec<(usize, Vec<f64>)>,
    times: Vec<f64>,
}

impl SpikeWatch {
    /// A watch on the system's sliding joints.
    pub fn new(system: &System) -> Self {
        let joints = (0..system.constraints.len())
            .filter(|&k| matches!(system.constraints[k].kind, ConstraintKind::Sliding(_)))
            .map(|k| (k, Vec::new()))
            .collect();
        SpikeWatch {
            joints,
            times: Vec::new(),
        }
    }

    /// Takes in the output at time t with coordinates q and multipliers λ.
    pub fn observe(&mut self, system: &System, t: f64, q: &[f64], lambda: &[f64]) {
        if self.joints.is_empty() {
            return;
        }
        self.times.push(t);
        for (k, forces) in &mut self.joints {
            let c = &system.constraints[*k];
            if let ConstraintKind::Sliding(j) = &c.kind {
                forces.push(j.forces_on_marker(q, &lambda[c.row..]).0);
            }
        }
    }

    /// A warning for each sliding joint whose normal force spiked.
    pub fn warnings(&self, system: &System) -> Vec<String> {
        let mut out = Vec::new();
        for (k, forces) in &self.joints {
            let mut sorted: Vec<f64> = forces.iter().map(|f| f.abs()).collect();
            sorted.sort_by(f64::total_cmp);
            let Some(&median) = sorted.get(sorted.len() / 2) else {
                continue;
            };
            let jumps: Vec<f64> = forces.windows(2).map(|w| (w[1] - w[0]).abs()).collect();
            let spikes = jumps.iter().filter(|&&j| j > SPIKE_WARNING * median).count();
            let mut sorted_jumps = jumps.clone();
            sorted_jumps.sort_by(f64::total_cmp);
            let noise = sorted_jumps.get(sorted_jumps.len() / 2).is_some_and(|&j| j > median);
            let Some((i, jump)) = jumps.iter().copied().enumerate().max_by(|a, b| a.1.total_cmp(&b.1)) else {
                continue;
            };
            if median > 0.0 && (spikes > SPIKES_ALLOWED || noise) {
                out.push(format!(
                    "sliding joint '{}': its normal force spikes, jumping by more than {SPIKE_WARNING} times its median {median:.3e} N between {spikes} pairs of outputs, by up to {jump:.3e} N (between t = {:.6} s and {:.6} s); the joint makes the body follow the beam's centre line exactly, so a corner of the beam and, at speed, the curvature the cubic elements change at each node act on it as impulses; carry a body that runs along a beam at speed by a contact instead (add_contact with a circle on the body), whose force spreads over the contact, and round a rail's corners (fm.arc, fm.smooth)",
                    system.constraints[*k].name,
                    self.times[i],
                    self.times[i + 1],
                ));
            }
        }
        out
    }
}
