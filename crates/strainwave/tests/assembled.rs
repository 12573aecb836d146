//! The assembled drive with no torque (issue 3): solver agreement, symmetry,
//! equilibrium, the cam sizing and the semi-momentless kinematics in the output.

use strainwave::analysis::unloaded::Unloaded;
use strainwave::drive::DriveSpec;
use strainwave::mesh::DisplacementField;
use strainwave::presets;

fn preset(name: &str, sets: &[&str]) -> DriveSpec {
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    presets::find(name).unwrap().load(&sets).unwrap().drive
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0f64, |m, x| m.max(x.abs()))
}

#[test]
fn restoring_forces_and_active_set_agree_on_every_preset() {
    for p in presets::PRESETS {
        let a = Unloaded::solve(&preset(p.name, &["numerics.harmonics=64"]), 0.0).unwrap();
        let b = Unloaded::solve(
            &preset(
                p.name,
                &["numerics.harmonics=64", "numerics.solver=restoring-forces"],
            ),
            0.0,
        )
        .unwrap();
        let scale = max_abs(&a.state.ball_loads);
        for (x, y) in a.state.ball_loads.iter().zip(&b.state.ball_loads) {
            assert!((x - y).abs() < 1e-7 * scale, "{}: balls {x} {y}", p.name);
        }
        for (x, y) in a.state.hat_forces.iter().zip(&b.state.hat_forces) {
            assert!((x - y).abs() < 1e-7 * scale, "{}: hats {x} {y}", p.name);
        }
        assert!((a.state.cam_amplitude - b.state.cam_amplitude).abs() < 1e-12);
    }
}

#[test]
fn loads_repeat_every_half_turn_and_mirror_about_the_major_axis() {
    let u = Unloaded::solve(&preset("paper-1", &["numerics.harmonics=64"]), 0.0).unwrap();
    let p = &u.state.ball_loads;
    let n = p.len();
    let scale = max_abs(p);
    for j in 0..n {
        assert!(
            (p[j] - p[(j + n / 2) % n]).abs() < 1e-8 * scale,
            "half turn {j}"
        );
        assert!((p[j] - p[(n - j) % n]).abs() < 1e-8 * scale, "mirror {j}");
    }
}

#[test]
fn outer_ring_is_in_equilibrium_and_unloaded_parts_carry_nothing() {
    let u = Unloaded::solve(&preset("paper-1", &["numerics.harmonics=64"]), 0.1).unwrap();
    let st = &u.state;
    let h = std::f64::consts::TAU / u.model.hats as f64;
    let s1 = ((h / 2.0).sin() / (h / 2.0)).powi(2);
    let (mut fx, mut fy) = (0.0, 0.0);
    for (t, p) in st.ball_angles.iter().zip(&st.ball_loads) {
        fx += p * t.cos();
        fy += p * t.sin();
    }
    for (t, f) in st.hat_angles.iter().zip(&st.hat_forces) {
        fx -= s1 * f * t.cos();
        fy -= s1 * f * t.sin();
    }
    let total: f64 = st.ball_loads.iter().sum();
    assert!(
        fx.abs() < 1e-9 * total && fy.abs() < 1e-9 * total,
        "{fx} {fy}"
    );
    // Compression only, and complementarity.
    assert!(st.ball_loads.iter().all(|&p| p >= 0.0));
    assert!(st.hat_forces.iter().all(|&f| f >= 0.0));
    assert!(
        st.hat_forces.contains(&0.0),
        "the outer ring lifts off near the minor axis"
    );
}

#[test]
fn cam_is_sized_to_w0_in_the_ball_plane() {
    for (name, w0) in [("paper-1", 0.72e-3), ("paper-2", 0.8e-3)] {
        let u = Unloaded::solve(&preset(name, &["numerics.harmonics=64"]), 0.0).unwrap();
        let f = u.model.field(&u.state);
        let zb = u.model.flexspline.ball_plane;
        let max = (0..3600)
            .map(|i| f.at(f64::from(i).to_radians() / 10.0, zb).w)
            .fold(f64::NEG_INFINITY, f64::max);
        assert!((max - w0).abs() < 1e-9, "{name}: {max}");
        // The cam differs from w0 by the balls' and rings' compliance and by the
        // difference of shape between the cam and the loaded flexspline: a little.
        assert!(
            (u.state.cam_amplitude / w0 - 1.0).abs() < 0.1,
            "{name}: {}",
            u.state.cam_amplitude
        );
    }
}

#[test]
fn semi_momentless_kinematics_hold_in_the_output() {
    // ε_φ = (∂v/∂φ + w)/R = 0 except for the n = 0 hoop stretch, and
    // γ_zφ = ∂u/(R ∂φ) + ∂v/∂z = 0, by central differences of the output field.
    // The semi-momentless model with the bore pressure uniform across the width: with
    // rows across it, the harmonics above numerics.shell_harmonics, felt locally,
    // follow the rows' shape along z without the axial displacement that would go
    // with it, so γ_zφ ≠ 0 under the bearing (8.8e-8 at z = 15 mm).
    let u = Unloaded::solve(
        &preset(
            "paper-1",
            &[
                "numerics.harmonics=64",
                "flexspline.model=semi-momentless",
                "numerics.bore_width_hats=1",
            ],
        ),
        0.0,
    )
    .unwrap();
    let f = u.model.field(&u.state);
    let r = u.geometry.mid_radius;
    let (dp, dz) = (1e-5, 1e-6);
    for z in [2e-3, 15e-3, 28e-3, 45e-3] {
        let mean_w: f64 = (0..720)
            .map(|i| f.at(f64::from(i).to_radians() / 2.0, z).w)
            .sum::<f64>()
            / 720.0;
        for deg in [10.0f64, 37.0, 61.0, 88.0] {
            let p = deg.to_radians();
            let dv_dphi = (f.at(p + dp, z).v - f.at(p - dp, z).v) / (2.0 * dp);
            let eps = (dv_dphi + f.at(p, z).w - mean_w) / r;
            let du_dphi = (f.at(p + dp, z).u - f.at(p - dp, z).u) / (2.0 * dp);
            let dv_dz = (f.at(p, z + dz).v - f.at(p, z - dz).v) / (2.0 * dz);
            let gamma = du_dphi / r + dv_dz;
            assert!(eps.abs() < 1e-9, "ε_φ = {eps} at z = {z}, φ = {deg}");
            assert!(
                gamma.abs() < 1e-6 * 0.72e-3 / 30e-3,
                "γ = {gamma} at z = {z}, φ = {deg}"
            );
        }
    }
}

#[test]
fn a_cup_cones_and_a_ring_does_not() {
    let cup = Unloaded::solve(&preset("paper-1", &["numerics.harmonics=64"]), 0.0).unwrap();
    let f = cup.model.field(&cup.state);
    let (front, back) = (f.at(0.0, 0.0).w, f.at(0.0, 30e-3).w);
    assert!(front > 0.72e-3 && back < 0.72e-3, "{front} {back}");
    let ring = Unloaded::solve(
        &preset(
            "paper-1",
            &["numerics.harmonics=64", "flexspline.model=ring"],
        ),
        0.0,
    )
    .unwrap();
    let g = ring.model.field(&ring.state);
    assert!((g.at(0.0, 3.1e-3).w - g.at(0.0, 26.9e-3).w).abs() < 1e-12);
}

#[test]
fn the_bore_passes_the_outer_ring_at_neither_edge_and_the_ring_balances_its_moments() {
    // Five rows across the width (the default): every bore node, the two edges
    // included, has a gap ≥ 0 and a force ≥ 0, one of them zero; and the ring's
    // tilt is in equilibrium: Σ f_kl ζ_l (cos, sin) φ_k = 0.
    for model in ["semi-momentless", "revolution"] {
        let u = Unloaded::solve(
            &preset(
                "paper-1",
                &[
                    "numerics.harmonics=64",
                    &format!("flexspline.model={model}"),
                ],
            ),
            0.1,
        )
        .unwrap();
        let (st, g) = (&u.state, &u.model);
        assert_eq!(g.rows, 5);
        let nb = st.ball_loads.len();
        let scale = st.ball_loads.iter().fold(0.0f64, |m, &p| m.max(p));
        let sol = &st.solution;
        for (h, (&f, &gap)) in sol.forces[nb..].iter().zip(&sol.gaps[nb..]).enumerate() {
            assert!(
                gap >= -1e-12,
                "{model}: node {h} (row {}) overlaps by {gap}",
                h % 5
            );
            assert!(
                f >= 0.0 && (f * gap).abs() < 1e-9 * scale * 1e-6,
                "{model}: node {h}"
            );
        }
        let arms = g.row_arms();
        assert!(arms[0] < 0.0 && arms[4] > 0.0 && arms[2].abs() < 1e-12);
        let (mut mx, mut my) = (0.0, 0.0);
        for (h, (&a, &f)) in st.hat_angles.iter().zip(&st.hat_forces).enumerate() {
            mx += f * arms[h % 5] * a.cos();
            my += f * arms[h % 5] * a.sin();
        }
        let total: f64 = st.hat_forces.iter().sum::<f64>() * 0.012;
        assert!(
            mx.abs() < 1e-9 * total && my.abs() < 1e-9 * total,
            "{model}: {mx} {my}"
        );
    }
}

#[test]
fn the_patch_response_holds_the_ball_plane_and_is_linear() {
    use strainwave::flexspline::patch::{patch_response, PatchLoad, PatchOver};
    // Every harmonic a shell along the axis: the semi-momentless harmonics above
    // numerics.shell_harmonics are felt locally and have no axial extent to hold
    // (at the default 16 they leave w(z_b) at 1 % of the front face's).
    for model in ["revolution", "semi-momentless"] {
        let d = preset(
            "paper-1",
            &[
                "numerics.harmonics=64",
                "numerics.shell_harmonics=64",
                &format!("flexspline.model={model}"),
                "flexspline.teeth_rule=none",
            ],
        );
        let load = |force: f64, held: bool| PatchLoad {
            force,
            half_arc: 10f64.to_radians(),
            over: PatchOver::Face,
            ball_plane_held: held,
        };
        let held = patch_response(&d, &load(1000.0, true)).unwrap();
        let peak = held.samples.iter().fold(0.0f64, |m, s| m.max(s.1.abs()));
        let zb = d.flexspline.bearing_position_mm * 1e-3;
        let at_zb = held
            .samples
            .iter()
            .find(|s| (s.0 - zb).abs() < 1e-9)
            .unwrap()
            .1;
        assert!(at_zb.abs() < 1e-9 * peak, "{model}: w(z_b) = {at_zb}");
        // Inward load, inward front face.
        assert!(held.samples[0].1 < 0.0);
        let double = patch_response(&d, &load(2000.0, true)).unwrap();
        for (a, b) in held.samples.iter().zip(&double.samples) {
            assert!(
                (2.0 * a.1 - b.1).abs() < 1e-12 * peak,
                "{model}: not linear"
            );
        }
        // Holding the ball plane stiffens the front face.
        let free = patch_response(&d, &load(1000.0, false)).unwrap();
        assert!(free.front_face_stiffness < held.front_face_stiffness);
        assert!(patch_response(&d, &load(-1.0, false)).is_err());
    }
}
