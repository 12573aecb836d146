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
use crate::error::Result;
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

/// The path of one flank between the two generator positions: its tooth's angle from
/// the major axis in each position and its line load at the face nodes, N/m.
#[derive(Debug, Clone, PartialEq)]
pub struct FlankPath {
    /// Tooth angle from the major axis at ψ⁽⁰⁾ and ψ⁽¹⁾, rad.
    pub angles: [f64; 2],
    /// Line load q at the face nodes at ψ⁽⁰⁾ (empty if unloaded there), N/m.
    pub load0: Vec<f64>,
    /// Line load q at the face nodes at ψ⁽¹⁾ (empty if unloaded there), N/m.
    pub load1: Vec<f64>,
}

/// Eqs. (7)–(9) without the friction coefficient: Σ_k ∫ q̄_k ΔS_k dz, J per unit f_tr.
///
/// q̄ = ½(q⁽⁰⁾ + q⁽¹⁾) (9) at each face node, ΔS = √((ΔS^w/cos α)² + (ΔS^z)²) (8) from
/// the tooth's radial and axial displacement in `field0` at its first angle and in
/// `field1` at its second, and the trapezoid rule over `nodes` (m).
pub fn sliding_work(
    nodes: &[f64],
    cos_alpha: f64,
    flanks: &[FlankPath],
    field0: &dyn DisplacementField,
    field1: &dyn DisplacementField,
) -> f64 {
    let weights = trapezoid(nodes);
    let at = |q: &[f64], m: usize| q.get(m).copied().unwrap_or(0.0);
    let mut work = 0.0;
    for path in flanks {
        for (m, (&z, &wz)) in nodes.iter().zip(&weights).enumerate() {
            let q = 0.5 * (at(&path.load0, m) + at(&path.load1, m));
            if q <= 0.0 {
                continue;
            }
            let (d0, d1) = (field0.at(path.angles[0], z), field1.at(path.angles[1], z));
            let ds = ((d1.w - d0.w) / cos_alpha).hypot(d1.u - d0.u);
            work += wz * q * ds;
        }
    }
    work
}

/// Friction work ΔA of the mesh between two solved states (eq. 7), J: f_tr times
/// [`sliding_work_between`].
pub fn friction_work(model: &LoadedModel, s0: &LoadedState, s1: &LoadedState) -> Result<f64> {
    let f = model.drive.mesh.friction_coefficient;
    Ok(f * sliding_work_between(model, s0, s1)?)
}

/// Σ_k ∫ q̄_k ΔS_k dz between two solved states (eqs. 7–9 without f_tr), J: every
/// flank loaded in either position, through [`sliding_work`].
pub fn sliding_work_between(
    model: &LoadedModel,
    s0: &LoadedState,
    s1: &LoadedState,
) -> Result<f64> {
    let cos_a = profile_angle(model).cos();
    let (a0, a1) = (Summary::new(model, s0), Summary::new(model, s1));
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
            .map_or_else(Vec::new, |t| t.samples.iter().map(|(_, q)| *q).collect())
    };
    let paths: Vec<FlankPath> = flanks
        .into_iter()
        .map(|(k, fl)| FlankPath {
            angles: [model.tooth_angle(s0, k), model.tooth_angle(s1, k)],
            load0: line(&a0, k, fl),
            load1: line(&a1, k, fl),
        })
        .collect();
    let (f0, f1) = (model.deformation(s0)?, model.deformation(s1)?);
    Ok(sliding_work(&model.face_nodes, cos_a, &paths, &f0, &f1))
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
        let model = crate::analysis::loaded::tests::reduced_paper_1();
        let rb = 0.8e-3 * 196.0 * 20f64.to_radians().cos() / 2.0;
        let r = 0.25 * (164.3e-3 + 163.8e-3);
        assert!((profile_angle(&model) - (rb / r).acos()).abs() < 1e-12);
        assert!((profile_angle(&model).to_degrees() - 26.08).abs() < 0.01);
    }

    use crate::mesh::field::MidSurface;

    /// A synthetic wave: w = a_w cos 2φ, u = a_u sin 2φ, uniform along the face.
    struct Wave {
        a_w: f64,
        a_u: f64,
    }

    impl DisplacementField for Wave {
        fn at(&self, phi: f64, _z: f64) -> MidSurface {
            MidSurface {
                w: self.a_w * (2.0 * phi).cos(),
                u: self.a_u * (2.0 * phi).sin(),
                ..MidSurface::default()
            }
        }
    }

    const NODES: [f64; 6] = [0.0, 0.006, 0.012, 0.018, 0.024, 0.030];

    #[test]
    fn sliding_work_of_a_rigid_wave_is_the_closed_form() {
        // A tooth riding the wave w = w0 cos 2φ from φ0 to φ1 under a uniform q slides
        // radially by ΔS^w = w0 (cos 2φ1 − cos 2φ0) everywhere on the face: eq. (8)
        // gives ΔS = |ΔS^w|/cos α and eq. (7) ΔA/f = q b |ΔS^w|/cos α.
        let (w0, q, cos_a) = (0.72e-3, 2.0e4, 26f64.to_radians().cos());
        let wave = Wave { a_w: w0, a_u: 0.0 };
        let (p0, p1) = (0.3, 0.3 + 0.002);
        let path = FlankPath {
            angles: [p0, p1],
            load0: vec![q; 6],
            load1: vec![q; 6],
        };
        let exact = q * 0.030 * (w0 * ((2.0 * p1).cos() - (2.0 * p0).cos())).abs() / cos_a;
        let got = sliding_work(&NODES, cos_a, std::slice::from_ref(&path), &wave, &wave);
        assert!((got / exact - 1.0).abs() < 1e-12, "{got} {exact}");
        // Small turns: ΔS^w ≈ 2 w0 sin 2φ Δφ.
        let small = q * 0.030 * 2.0 * w0 * (2.0 * p0).sin() * 0.002 / cos_a;
        assert!((got / small - 1.0).abs() < 5e-3, "{got} {small}");
        // Axial sliding alone enters without the 1/cos α: u = u0 sin 2φ.
        let axial = Wave { a_w: 0.0, a_u: w0 };
        let exact_u = q * 0.030 * (w0 * ((2.0 * p1).sin() - (2.0 * p0).sin())).abs();
        let got_u = sliding_work(&NODES, cos_a, &[path], &axial, &axial);
        assert!((got_u / exact_u - 1.0).abs() < 1e-12, "{got_u} {exact_u}");
    }

    #[test]
    fn sliding_work_uses_the_mean_load_of_the_two_positions() {
        // Eq. (9): a flank loaded in one position only carries half its load; a load
        // rising linearly along the face is integrated exactly by the trapezoid rule.
        let (w0, cos_a) = (0.5e-3, 0.9);
        let wave = Wave { a_w: w0, a_u: 0.0 };
        let rising: Vec<f64> = NODES.iter().map(|z| 1e6 * z).collect();
        let both = FlankPath {
            angles: [0.5, 0.51],
            load0: rising.clone(),
            load1: rising.clone(),
        };
        let one = FlankPath {
            load1: Vec::new(),
            ..both.clone()
        };
        let full = sliding_work(&NODES, cos_a, &[both], &wave, &wave);
        let half = sliding_work(&NODES, cos_a, &[one], &wave, &wave);
        assert!((half / full - 0.5).abs() < 1e-12);
        let ds = (w0 * ((1.02f64).cos() - (1.0f64).cos())).abs() / cos_a;
        let exact = 1e6 * 0.030 * 0.030 / 2.0 * ds;
        assert!((full / exact - 1.0).abs() < 1e-12, "{full} {exact}");
        // Nothing slides without a turn.
        let still = FlankPath {
            angles: [0.5, 0.5],
            load0: rising.clone(),
            load1: rising,
        };
        assert_eq!(sliding_work(&NODES, cos_a, &[still], &wave, &wave), 0.0);
    }

    #[test]
    fn efficiency_is_one_without_friction_work() {
        assert_eq!(mesh_efficiency(2.0, 0.0), 1.0);
        assert!((mesh_efficiency(0.97, 0.03) - 0.97).abs() < 1e-15);
    }
}
