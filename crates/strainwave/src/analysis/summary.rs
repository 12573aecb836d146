//! What one force analysis of the loaded drive tells a user (docs/model.md §5, outputs):
//! the tooth load map, the mesh zones, the ball deflections, the bore pressure, the
//! driving torque against virtual work, and the balances of the flexspline and the
//! outer ring.

use super::loaded::{LoadedModel, LoadedState};
use crate::kinematics;
use crate::mesh::gap::Flank;

/// The line load of one flank of one tooth along the face width.
#[derive(Debug, Clone, PartialEq)]
pub struct ToothLoad {
    /// Tooth index k (tooth 0 starts on the major axis).
    pub tooth: usize,
    /// Flank.
    pub flank: Flank,
    /// Angle of the tooth from the major axis, rad (in (−π, π]).
    pub angle: f64,
    /// (z, q): face-hat nodes from the front face, m, and the line load there, N/m.
    pub samples: Vec<(f64, f64)>,
    /// Resultant of the flank, N.
    pub force: f64,
}

/// The summary of a solved state.
#[derive(Debug, Clone, PartialEq)]
pub struct Summary {
    /// Loaded flanks, ordered by angle from the major axis.
    pub teeth: Vec<ToothLoad>,
    /// Mesh zones: contiguous runs of loaded teeth, as (first, last) tooth angles from
    /// the major axis, rad.
    pub zones: Vec<(f64, f64)>,
    /// Sum of all tooth forces, N.
    pub total_tooth_force: f64,
    /// Hertz approach of each ball, δ = (P/K)^{2/3}, m.
    pub ball_deflections: Vec<f64>,
    /// Angles of the bore hats around the circumference, rad.
    pub bore_angles: Vec<f64>,
    /// Bore line pressure at each hat (the rows across the width summed), N/m.
    pub bore_pressure: Vec<f64>,
    /// The torque the tooth forces put on the flexspline, Σ f_i ∂g_i/∂θ, N·m; the torque
    /// balance makes it −M_c.
    pub tooth_torque: f64,
    /// M_c/|U|: the driving torque virtual work asks for, N·m.
    pub virtual_work_torque: f64,
    /// Net force on the flexspline from the teeth and the bore, N (x along the major
    /// axis): what the diaphragm must take; zero for a two-wave drive up to the
    /// discreteness of balls and teeth.
    pub flexspline_net_force: [f64; 2],
    /// Net force on the outer ring from the balls and the bore, N: zero at equilibrium.
    pub outer_ring_net_force: [f64; 2],
    /// Sum of the magnitudes of the radial forces on the outer ring, N (a scale for the
    /// two balances above).
    pub force_scale: f64,
}

impl Summary {
    /// Summarises a state of `model`.
    pub fn new(model: &LoadedModel, state: &LoadedState) -> Summary {
        let g = &model.generator;
        let nz = model.face_nodes.len();
        // Group the nodes by flank.
        let mut teeth: Vec<ToothLoad> = Vec::new();
        let mut tooth_torque = 0.0;
        let mut fs_force = [0.0; 2];
        for (i, node) in state.nodes.iter().enumerate() {
            let f = state.node_forces[i];
            if f <= 0.0 {
                continue;
            }
            let lin = &state.warm.linear[i];
            tooth_torque += f * lin.windup;
            // (F_r, F_t) = f ∂g/∂(w, v) at the tooth's angle.
            let (s, c) = lin.angle.sin_cos();
            let (fr, ft) = (f * lin.grad[0], f * lin.grad[1]);
            fs_force[0] += fr * c - ft * s;
            fs_force[1] += fr * s + ft * c;
            let q = model.line_load(*node, f);
            let z = model.face_nodes[node.hat];
            match teeth
                .iter_mut()
                .find(|t| t.tooth == node.tooth && t.flank == node.flank)
            {
                Some(t) => {
                    t.samples[node.hat].1 = q;
                    t.force += f;
                }
                None => {
                    let mut samples: Vec<(f64, f64)> =
                        model.face_nodes.iter().map(|&z| (z, 0.0)).collect();
                    samples[node.hat] = (z, q);
                    teeth.push(ToothLoad {
                        tooth: node.tooth,
                        flank: node.flank,
                        angle: lin.angle,
                        samples,
                        force: f,
                    });
                }
            }
        }
        debug_assert!(teeth.iter().all(|t| t.samples.len() == nz));
        teeth.sort_by(|a, b| a.angle.total_cmp(&b.angle));
        let total_tooth_force = teeth.iter().map(|t| t.force).sum();

        let mut ring = [0.0; 2];
        let mut scale = 0.0;
        for (t, p) in state.ball_angles.iter().zip(&state.ball_loads) {
            ring[0] += p * t.cos();
            ring[1] += p * t.sin();
            scale += p.abs();
        }
        for (t, f) in state.hat_angles.iter().zip(&state.hat_forces) {
            ring[0] -= f * t.cos();
            ring[1] -= f * t.sin();
            fs_force[0] += f * t.cos();
            fs_force[1] += f * t.sin();
            scale += f.abs();
        }
        Summary {
            zones: zones(model, &teeth),
            teeth,
            total_tooth_force,
            ball_deflections: state
                .ball_loads
                .iter()
                .map(|&p| (p.max(0.0) / g.ball_stiffness).powf(2.0 / 3.0))
                .collect(),
            bore_angles: g.hat_angles_from(state.hat_offset()),
            bore_pressure: g.bore_line_load(&state.hat_forces),
            tooth_torque,
            virtual_work_torque: state.torque / kinematics::gear_ratio(&model.drive).abs(),
            flexspline_net_force: fs_force,
            outer_ring_net_force: ring,
            force_scale: scale,
        }
    }

    /// Relative error of the driving torque against virtual work at this one angle
    /// (the balance holds for the mean over the generator angle, not pointwise).
    pub fn virtual_work_error(&self, driving_torque: f64) -> f64 {
        driving_torque / self.virtual_work_torque - 1.0
    }
}

/// Contiguous runs of loaded teeth (either flank), as (first, last) angles.
fn zones(model: &LoadedModel, teeth: &[ToothLoad]) -> Vec<(f64, f64)> {
    let zg = model.geometry.flexspline.z as usize;
    let mut loaded = vec![None; zg];
    for t in teeth {
        loaded[t.tooth] = Some(t.angle);
    }
    if loaded.iter().all(Option::is_none) {
        return Vec::new();
    }
    // Start the scan just after an unloaded tooth so that no run wraps.
    let Some(start) = (0..zg).find(|&k| loaded[k].is_none()) else {
        return vec![(-std::f64::consts::PI, std::f64::consts::PI)];
    };
    let mut out = Vec::new();
    let mut open: Option<f64> = None;
    let mut last = 0.0;
    for i in 1..=zg {
        let k = (start + i) % zg;
        match (loaded[k], open) {
            (Some(a), None) => {
                open = Some(a);
                last = a;
            }
            (Some(a), Some(_)) => last = a,
            (None, Some(s)) => {
                out.push((s, last));
                open = None;
            }
            (None, None) => {}
        }
    }
    out.sort_by(|a, b| a.0.total_cmp(&b.0));
    out
}
