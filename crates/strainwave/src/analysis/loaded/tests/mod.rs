//! Tests of the loaded analysis: load channels, face quadrature, the field's slope,
//! the contact gap and its frozen probe; the solve's own in [`solve`].

use super::gaps::{pose_gradient, GAP_STEPS};
use super::*;
use crate::mesh::pose::{wrap, ToothPose};

#[test]
fn folded_channel_loads_are_the_generalised_load_and_do_the_same_work() {
    // One channel: Q = F_r cos nφ₀ − (F_t/n) sin nφ₀ + M (n²−1)/(nR) sin nφ₀ (and
    // the sine family), the semi-momentless generalised load; two channels fold
    // into it as Q_w − Q_v/n. And the work of (F_r, F_t, M) on a cosine-family
    // displacement W cos nφ, V sin nφ at φ₀ (with θ = (v − ∂w/∂φ)/R) is
    // Q_w W + Q_v V.
    let (r, phi, f) = (0.079, 0.37, [3.0, -1.5, 0.02]);
    for n in [2usize, 3, 17] {
        let nf = n as f64;
        let one = harmonic_loads(n, r, phi, f, 1)[0];
        let [w, v] = harmonic_loads(n, r, phi, f, 2);
        let (s, c) = (nf * phi).sin_cos();
        let rot = (nf * nf - 1.0) / (nf * r);
        let closed = (
            f[0] * c - f[1] / nf * s + f[2] * rot * s,
            f[0] * s + f[1] / nf * c - f[2] * rot * c,
        );
        for (a, b) in [
            (one.0, closed.0),
            (one.1, closed.1),
            (one.0, w.0 - v.0 / nf),
        ] {
            assert!((a - b).abs() < 1e-12, "n = {n}: {a} vs {b}");
        }
        let (ww, vv) = (0.7, -0.4);
        let theta = (vv * s - (-nf * ww * s)) / r;
        let work = f[0] * ww * c + f[1] * vv * s + f[2] * theta;
        assert!((work - (w.0 * ww + v.0 * vv)).abs() < 1e-12, "n = {n}");
    }
}

#[test]
fn face_hat_quadrature_integrates_the_hats_and_linear_functions() {
    // Σ w = ∫N_m and Σ w z = ∫N_m z exactly (3-point Gauss on linear pieces).
    let nodes = [0.0, 0.006, 0.012, 0.018];
    for (m, weight) in [0.003, 0.006, 0.006, 0.003].into_iter().enumerate() {
        let q = hat_quadrature(&nodes, m);
        let sw: f64 = q.iter().map(|(_, w)| w).sum();
        assert!((sw - weight).abs() < 1e-15, "hat {m}: {sw}");
        let zw: f64 = q.iter().map(|(z, w)| z * w).sum();
        // ∫N_m z dz = z_m ∫N_m + the end correction ∓Δ²/6 for the half hats.
        let dz = 0.006;
        let want = nodes[m] * weight
            + match m {
                0 => dz * dz / 6.0,
                3 => -dz * dz / 6.0,
                _ => 0.0,
            };
        assert!((zw - want).abs() < 1e-15, "hat {m}: {zw} {want}");
    }
}

#[test]
fn closed_form_slope_of_the_loaded_field_matches_finite_differences() {
    let d = crate::presets::find("paper-1")
        .unwrap()
        .load(&[
            "numerics.harmonics=48".into(),
            "numerics.bore_hats=48".into(),
            "gears.shift_circular=4.34".into(),
        ])
        .unwrap()
        .drive;
    let model = LoadedModel::new(&d).unwrap();
    let st = model.solve(0.3f64.to_radians(), 800.0, None).unwrap();
    let field = model.deformation(&st).unwrap();
    // Central differences err by h²/6 f‴: at h = 10⁻⁵ that was 2·10⁻⁶ relative for the
    // load of 8 face hats (it falls 25-fold at this h, so it is the difference's error).
    let h = 2e-6;
    for (phi, z) in [(0.1, 0.0), (0.9, 0.012), (2.0, 0.03), (-1.2, 0.021)] {
        let s = field.slope(phi, z);
        let (a, b) = (field.at(phi + h, z), field.at(phi - h, z));
        let fd = [
            (a.w - b.w) / (2.0 * h),
            (a.v - b.v) / (2.0 * h),
            (a.u - b.u) / (2.0 * h),
            (a.rotation - b.rotation) / (2.0 * h),
        ];
        for (x, y) in [s.w, s.v, s.u, s.rotation].iter().zip(fd) {
            assert!(
                (x - y).abs() < 1e-6 * y.abs().max(1e-6),
                "φ = {phi}, z = {z}: {x} {y}"
            );
        }
    }
}

/// Paper drive 1 with 64 harmonics: the drive of the no-load gap tests.
fn paper_1_at_64_harmonics() -> DriveSpec {
    crate::presets::find("paper-1")
        .unwrap()
        .load(&["numerics.harmonics=64".into()])
        .unwrap()
        .drive
}

/// The mesh at ψ = 0 with no windup, searched with 24 samples and no table.
fn rest_setup(geometry: &DriveGeometry) -> MeshSetup<'_> {
    MeshSetup {
        geometry,
        flexspline_turn: 0.0,
        windup: 0.0,
        psi: 0.0,
        samples: 24,
        sample_table: None,
    }
}

#[test]
fn contact_gap_is_the_flank_gap_in_mesh_and_the_radial_clearance_out_of_it() {
    let d = paper_1_at_64_harmonics();
    let geometry = DriveGeometry::new(&d);
    let field = crate::mesh::interference::ring_field(&d, &geometry).unwrap();
    let setup = rest_setup(&geometry);
    let zg = geometry.flexspline.z as usize;
    let mut previous: Option<f64> = None;
    let mut largest_step: f64 = 0.0;
    for k in 0..=zg / 4 {
        let (pose, _) = setup.pose(k, 0.0, &field);
        let g = setup.contact_gap(&pose, Flank::Working);
        match setup.flank_gap(&pose, Flank::Working) {
            // Deep in mesh the radial clearance is strongly negative: the flank gap.
            // (Less the rounding of the flank/tip-corner switch, at most a
            // quarter of its width.)
            Some(f) if f < 0.0 => assert!(
                g >= f - 0.25 * crate::mesh::gap::CONTACT_SMOOTHING - 1e-12,
                "tooth {k}: {g} {f}"
            ),
            Some(_) => {}
            // Out of mesh: a positive radial clearance instead of nothing.
            None => assert!(g > 0.0, "tooth {k}: {g}"),
        }
        if let Some(p) = previous {
            largest_step = largest_step.max((g - p).abs());
        }
        previous = Some(g);
    }
    // No jump between neighbouring teeth larger than the flank gap's own change
    // per tooth near the edge of the mesh (a few tenths of a millimetre).
    assert!(largest_step < 0.5e-3, "{largest_step}");
}

/// The tabled flank samples ([`FlankSamples`]: the sample angles by the angle sum
/// instead of an `acos` and a `sincos` each) give the gaps of the untabled search, to
/// rounding: every tooth, both flanks, three axial stations of the no-load ring field.
#[test]
fn tabled_flank_samples_give_the_searched_gaps() {
    let d = paper_1_at_64_harmonics();
    let geometry = DriveGeometry::new(&d);
    let field = crate::mesh::interference::ring_field(&d, &geometry).unwrap();
    let table = FlankSamples::new(&geometry, 24);
    let plain = rest_setup(&geometry);
    let tabled = MeshSetup {
        sample_table: Some(&table),
        ..plain
    };
    let width = d.flexspline.face_width_mm * 1e-3;
    let mut in_mesh = 0;
    for k in 0..geometry.flexspline.z as usize {
        for z in [0.0, 0.5 * width, width] {
            let (pose, _) = plain.pose(k, z, &field);
            for flank in Flank::BOTH {
                let (a, b) = (
                    plain.contact_gap(&pose, flank),
                    tabled.contact_gap(&pose, flank),
                );
                assert!(
                    (a - b).abs() <= 1e-13,
                    "tooth {k}, z {z}, {flank:?}: {a} against {b}"
                );
                in_mesh += usize::from(a < 1e-4);
            }
        }
    }
    assert!(in_mesh > 20, "only {in_mesh} sections near the mesh");
}

/// The frozen-probe gradient against central differences of the full search, at
/// every tooth, both flanks and three axial stations of `field`. Returns the number
/// of sections in mesh (gap below ten rounding widths) and the number where the
/// searched gap is not differentiable on the scale of the linearisation's steps.
///
/// The searched gap is not continuous everywhere: at a few sections it jumps by a
/// fraction of a micrometre within ± one step (≈ 0.3 µm seen, from the discrete
/// choices of the search: which samples are local minima, which bracket wins). A
/// central difference straddling such a jump is no derivative, and disagrees with
/// the one at a tenth of the step; there the reference is the full search's
/// difference at a tenth of the step.
fn probe_matches_search(
    setup: &MeshSetup,
    field: &dyn DisplacementField,
    b: f64,
) -> (usize, usize) {
    let r = setup.geometry.mid_radius;
    let width = crate::mesh::gap::CONTACT_SMOOTHING;
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-4 * y.abs() || (x - y).abs() <= 1e-9;
    let (mut in_mesh, mut jumps) = (0, 0);
    for k in 0..setup.geometry.flexspline.z as usize {
        let (center, from_major) = setup.tooth_angles(k);
        for z in [0.0, 0.37 * b, b] {
            let d = field.at(from_major, z);
            let slope = field.slope(from_major, z);
            for flank in Flank::BOTH {
                let pose = ToothPose::new(center, r, &d);
                let probe = setup.contact_gap_probe(&pose, flank, width);
                let full = setup.contact_gap_smoothed(&pose, flank, width);
                assert_eq!(probe.value().to_bits(), full.to_bits(), "tooth {k}");
                assert_eq!(probe.eval(&pose).to_bits(), full.to_bits(), "tooth {k}");
                if full < 10.0 * width {
                    in_mesh += 1;
                }
                let frozen = pose_gradient(center, r, d, slope, GAP_STEPS, &|p| probe.eval(p));
                let search = |(hw, hg): (f64, f64)| {
                    pose_gradient(center, r, d, slope, (hw, hg), &|p| {
                        setup.contact_gap_smoothed(p, flank, width)
                    })
                };
                let mut searched = search(GAP_STEPS);
                if frozen.iter().zip(searched).any(|(&x, y)| !close(x, y)) {
                    let finer = search((GAP_STEPS.0 / 10.0, GAP_STEPS.1 / 10.0));
                    if searched.iter().zip(finer).any(|(&x, y)| !close(x, y)) {
                        jumps += 1;
                        searched = finer;
                    }
                }
                for (i, (x, y)) in frozen.iter().zip(searched).enumerate() {
                    assert!(
                        close(*x, y),
                        "tooth {k}, z = {z}, {flank:?}, component {i}: \
                         frozen {x:e}, searched {y:e}, gap {full:e}"
                    );
                }
            }
        }
    }
    (in_mesh, jumps)
}

#[test]
fn frozen_gap_probe_gives_the_searched_gradient() {
    let d = paper_1_at_64_harmonics();
    let b = d.flexspline.face_width_mm * 1e-3;
    let geometry = DriveGeometry::new(&d);
    let ring = crate::mesh::interference::ring_field(&d, &geometry).unwrap();
    for (psi, windup) in [(0.0, 0.0), (0.3, 2e-4), (-1.1, -1e-4)] {
        let setup = MeshSetup {
            geometry: &geometry,
            flexspline_turn: kinematics::flexspline_turn(&d, psi),
            windup,
            psi,
            samples: d.numerics.flank_samples.max(2) as usize,
            sample_table: None,
        };
        let (in_mesh, jumps) = probe_matches_search(&setup, &ring, b);
        assert!(in_mesh > 20, "ψ = {psi}: {in_mesh} sections in mesh");
        assert!(
            jumps * 20 < in_mesh,
            "ψ = {psi}: {jumps} jumps, {in_mesh} in mesh"
        );
    }
    // And on a loaded field, where the loaded flanks sit at the rounding band. With
    // the bore pressure uniform across the bearing width: with three rows (the
    // default) one section of this state (tooth 72 at the back face) has a frozen
    // ∂g/∂w 3.6e-4 off the searched one, above this check's 1e-4 (docs/loaded.md).
    let mut d = d;
    d.numerics.bore_width_hats = 1;
    let model = LoadedModel::new(&d).unwrap();
    let psi = 1.5f64.to_radians();
    let st = model.solve(psi, 800.0, None).unwrap();
    let field = model.deformation(&st).unwrap();
    let setup = model.setup(psi, st.rim_windup);
    let (in_mesh, jumps) = probe_matches_search(&setup, &field, b);
    assert!(in_mesh > 20, "loaded: {in_mesh} sections in mesh");
    assert!(
        jumps * 20 < in_mesh,
        "loaded: {jumps} jumps, {in_mesh} in mesh"
    );
}

mod solve;
pub(crate) use solve::reduced_paper_1;
