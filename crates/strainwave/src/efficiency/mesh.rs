//! Sliding losses in the mesh: the paper's equations (7)–(9).
//!
//! Between two generator positions ψ⁽⁰⁾ and ψ⁽¹⁾ = ψ⁽⁰⁾ + Δψ, the friction work is
//! eq. (7): ΔA = f_tr Σ_k ∫₀ᵇ q̄_k(z) ΔS_k(z) dz, with the mean line load of each flank
//! eq. (9): q̄_k = ½ (q_k⁽⁰⁾ + q_k⁽¹⁾), and the flank's displacement relative to the
//! circular spline eq. (8): ΔS_k = √((ΔS_k^w/cos α)² + (ΔS_k^z)²), ΔS^w and ΔS^z the
//! changes of the tooth's radial and axial displacement w, u (tooth bending ignored, as
//! in the paper). α is the flank's profile angle, taken at the middle of the working
//! depth (between the two tip circles). The integral is the trapezoid rule on the
//! face-hat nodes, the nodes of q. The useful work over the same turn is M_c Δψ/|U|.

use super::super::analysis::loaded::{LoadedModel, LoadedState};
use crate::analysis::summary::Summary;
use crate::mesh::field::DisplacementField;

/// Profile angle of the flexspline flank at the middle of the working depth, rad.
pub fn profile_angle(model: &LoadedModel) -> f64 {
    let fs = &model.geometry.flexspline;
    let cs = &model.geometry.circular;
    let r = 0.5 * (fs.tip_radius + cs.tip_radius);
    (fs.base_radius / r).clamp(-1.0, 1.0).acos()
}

/// Trapezoid weights of the face nodes, m.
fn trapezoid(nodes: &[f64]) -> Vec<f64> {
    let n = nodes.len();
    (0..n)
        .map(|i| {
            let left = if i > 0 { nodes[i] - nodes[i - 1] } else { 0.0 };
            let right = if i + 1 < n {
                nodes[i + 1] - nodes[i]
            } else {
                0.0
            };
            0.5 * (left + right)
        })
        .collect()
}

/// Friction work ΔA of the mesh between two solved states (eq. 7), J.
pub fn friction_work(model: &LoadedModel, s0: &LoadedState, s1: &LoadedState) -> f64 {
    let f = model.drive.mesh.friction_coefficient;
    let cos_a = profile_angle(model).cos();
    let (a0, a1) = (Summary::new(model, s0), Summary::new(model, s1));
    let (f0, f1) = (model.deformation(s0), model.deformation(s1));
    let weights = trapezoid(&model.face_nodes);
    // Every flank loaded in either position.
    let mut flanks: Vec<_> = a0
        .teeth
        .iter()
        .chain(&a1.teeth)
        .map(|t| (t.tooth, t.flank))
        .collect();
    flanks.sort_by_key(|(k, fl)| (*k, fl.side() > 0.0));
    flanks.dedup();
    let line = |s: &Summary, k: usize, fl| {
        s.teeth
            .iter()
            .find(|t| t.tooth == k && t.flank == fl)
            .map(|t| t.samples.iter().map(|(_, q)| *q).collect::<Vec<_>>())
    };
    let mut work = 0.0;
    for (k, fl) in flanks {
        let q0 = line(&a0, k, fl);
        let q1 = line(&a1, k, fl);
        let (p0, p1) = (model.tooth_angle(s0, k), model.tooth_angle(s1, k));
        for (m, (&z, &wz)) in model.face_nodes.iter().zip(&weights).enumerate() {
            let q = 0.5 * (q0.as_ref().map_or(0.0, |v| v[m]) + q1.as_ref().map_or(0.0, |v| v[m]));
            if q <= 0.0 {
                continue;
            }
            let (d0, d1) = (f0.at(p0, z), f1.at(p1, z));
            let ds = ((d1.w - d0.w) / cos_a).hypot(d1.u - d0.u);
            work += wz * q * ds;
        }
    }
    f * work
}

/// Mesh efficiency of one turn: useful/(useful + ΔA).
pub fn mesh_efficiency(useful: f64, friction: f64) -> f64 {
    if useful > 0.0 {
        useful / (useful + friction)
    } else {
        0.0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn trapezoid_weights_integrate_constants_and_lines() {
        let z = [0.0, 0.006, 0.012, 0.018, 0.024, 0.030];
        let w = trapezoid(&z);
        assert!((w.iter().sum::<f64>() - 0.030).abs() < 1e-15);
        let zz: f64 = w.iter().zip(&z).map(|(w, z)| w * z).sum();
        assert!((zz - 0.030 * 0.030 / 2.0).abs() < 1e-15);
    }

    #[test]
    fn profile_angle_is_the_involute_angle_between_the_tip_circles() {
        // paper-1: r_b = m z cos α / 2, tips 164.3 and 163.8 mm (preset choices).
        let d = crate::presets::find("paper-1")
            .unwrap()
            .load(&[
                "numerics.harmonics=32".into(),
                "numerics.bore_hats=32".into(),
            ])
            .unwrap()
            .drive;
        let model = LoadedModel::new(&d).unwrap();
        let rb = 0.8e-3 * 196.0 * 20f64.to_radians().cos() / 2.0;
        let r = 0.25 * (164.3e-3 + 163.8e-3);
        assert!((profile_angle(&model) - (rb / r).acos()).abs() < 1e-12);
        assert!((profile_angle(&model).to_degrees() - 26.08).abs() < 0.01);
    }

    #[test]
    fn efficiency_is_one_without_friction_work() {
        assert_eq!(mesh_efficiency(2.0, 0.0), 1.0);
        assert!((mesh_efficiency(0.97, 0.03) - 0.97).abs() < 1e-15);
    }
}
