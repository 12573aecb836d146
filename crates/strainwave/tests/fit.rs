//! `fit` (issue 13): it recovers known keys from points the model itself made, and it
//! refuses a bound outside a key's valid range. Paper-1 at reduced resolution with
//! X_b = 4.34 (almost no interference: fast solves, as in tests/efficiency.rs).

use std::time::Instant;

use strainwave::analysis::loaded::LoadedModel;
use strainwave::drive::DriveSpec;
use strainwave::efficiency;
use strainwave::fit::{self, FreeKey, Options};
use strainwave::presets;

const RESOLUTION: &[&str] = &[
    "numerics.harmonics=32",
    "numerics.bore_hats=32",
    "numerics.face_hats=4",
    "numerics.generator_positions=2",
    // The warm chain: the fit is tested, not the branch rule.
    "numerics.branch_steps=0",
    "gears.shift_circular=4.34",
];

fn drive(extra: &[String]) -> DriveSpec {
    let sets: Vec<String> = RESOLUTION
        .iter()
        .map(|s| s.to_string())
        .chain(extra.iter().cloned())
        .collect();
    presets::find("paper-1").unwrap().load(&sets).unwrap().drive
}

/// A points file of the model's own η_H and η_mesh at `torques` (ascending, each
/// warm-started from the last, as a load curve), written at full precision.
fn model_points(d: &DriveSpec, torques: &[f64]) -> String {
    let model = LoadedModel::new(d).unwrap();
    let mut text = String::from("# made by the model\noutput_torque_nm,eta_generator,eta_mesh\n");
    let mut start = None;
    for &t in torques {
        let (e, s) = efficiency::evaluate(&model, t, start.as_ref(), |_| {}).unwrap();
        start = Some(s);
        text.push_str(&format!("{t:?},{:?},{:?}\n", e.eta_generator, e.eta_mesh));
    }
    text
}

#[test]
fn recovers_two_keys_from_the_models_own_points() {
    // Truth away from the start (f = 0.07, r_i/D_w = 0.515, set here: the preset's
    // calibrated values lie on the bounds of their documented ranges).
    let (f, g) = (0.093, 0.5185);
    let truth = drive(&[
        format!("mesh.friction_coefficient={f}"),
        format!("bearing.groove_ratio_inner={g}"),
    ]);
    let t0 = Instant::now();
    let text = model_points(&truth, &[400.0, 1200.0]);
    eprintln!(
        "points made in {:.1} s:\n{text}",
        t0.elapsed().as_secs_f64()
    );
    let points = fit::points::parse(&text).unwrap();
    let keys = [
        FreeKey::parse("mesh.friction_coefficient=0.02:0.2").unwrap(),
        FreeKey::parse("bearing.groove_ratio_inner=0.505:0.56").unwrap(),
    ];
    let start = drive(&[
        "mesh.friction_coefficient=0.07".to_string(),
        "bearing.groove_ratio_inner=0.515".to_string(),
    ]);
    let t0 = Instant::now();
    let mut calls = 0;
    let r = fit::fit(&start, &keys, &points, Options::default(), |p| {
        calls += 1;
        eprintln!("{p:?} at {:.1} s", t0.elapsed().as_secs_f64());
    })
    .unwrap();
    eprintln!(
        "fit: {} evaluations, {} iterations in {:.1} s; {}; cost {:.3e}; {:?}",
        r.evaluations,
        r.iterations,
        t0.elapsed().as_secs_f64(),
        r.termination,
        r.cost,
        r.fitted
    );
    assert!(r.converged, "{}", r.termination);
    assert_eq!(calls, r.evaluations);
    // The groove ratio enters the force analysis (the balls' contact stiffness): every
    // evaluation solves it at both torques.
    assert!(!r.forces_reused);
    assert_eq!(r.force_solves, 2 * (r.evaluations - r.failed_evaluations));
    assert_eq!(r.keys[0].start, 0.07);
    assert_eq!(r.keys[1].start, 0.515);
    for (key, want) in [
        ("mesh.friction_coefficient", f),
        ("bearing.groove_ratio_inner", g),
    ] {
        let got = r.fitted[key];
        assert!(
            (got / want - 1.0).abs() < 1e-4,
            "{key}: fitted {got}, true {want}"
        );
    }
    assert!(r.keys.iter().all(|k| k.active_bound.is_none()));
    assert_eq!(r.points.len(), 4);
    for p in &r.points {
        assert!(p.residual.abs() < 1e-6, "{p:?}");
        assert_eq!(p.residual, p.model - p.measured);
        assert_eq!(p.sensitivities.len(), 2);
    }
    // The fitted drive carries the fitted values and nothing else changed.
    let mut want = start.clone();
    want.mesh.friction_coefficient = r.fitted["mesh.friction_coefficient"];
    want.bearing.groove_ratio_inner = r.fitted["bearing.groove_ratio_inner"];
    assert_eq!(r.drive, want);
    // f_tr enters η_mesh only, and more friction lowers it; a wider inner groove
    // lowers the reduced radius and raises the rolling loss, so η_H falls.
    use strainwave::fit::Quantity::*;
    for p in &r.points {
        match p.quantity {
            EtaMesh => assert!(p.sensitivities[0] < 0.0, "{p:?}"),
            EtaGenerator => {
                assert_eq!(p.sensitivities[0], 0.0, "{p:?}");
                assert!(p.sensitivities[1] < 0.0, "{p:?}");
            }
            EtaTotal => unreachable!(),
        }
    }
}

#[test]
fn a_loss_only_key_reuses_the_force_analysis_with_the_same_result() {
    // The friction coefficient enters η_mesh's friction work only: one force analysis
    // per torque serves the whole fit, and the fit is the one that solves it every time.
    let truth = drive(&["mesh.friction_coefficient=0.093".to_string()]);
    let points = fit::points::parse(&model_points(&truth, &[400.0, 1200.0])).unwrap();
    let keys = [FreeKey::parse("mesh.friction_coefficient=0.02:0.2").unwrap()];
    let start = drive(&["mesh.friction_coefficient=0.07".to_string()]);
    let mut solves = Vec::new();
    let reused = fit::fit(&start, &keys, &points, Options::default(), |p| {
        solves.push((p.force_solves, p.forces_reused));
    })
    .unwrap();
    assert!(reused.converged, "{}", reused.termination);
    assert!(reused.forces_reused);
    assert_eq!(reused.force_solves, 2, "one force analysis per torque");
    assert!(solves.iter().all(|s| *s == (2, true)), "{solves:?}");
    let options = Options {
        reuse_forces: false,
        ..Options::default()
    };
    let solved = fit::fit(&start, &keys, &points, options, |_| {}).unwrap();
    assert!(!solved.forces_reused);
    assert_eq!(solved.force_solves, 2 * solved.evaluations);
    assert_eq!(
        (
            &reused.fitted,
            &reused.points,
            reused.cost,
            reused.evaluations
        ),
        (
            &solved.fitted,
            &solved.points,
            solved.cost,
            solved.evaluations
        )
    );
    assert!((reused.fitted["mesh.friction_coefficient"] / 0.093 - 1.0).abs() < 1e-4);
}

#[test]
fn a_start_in_the_middle_of_its_range_moves() {
    // The middle of a range is where a start on a bound or outside it is put; the
    // minimiser's first trust region scales with the parameter's norm, so the bound
    // transform must not put the middle at zero (a fit from there stopped at once).
    let truth = drive(&["mesh.friction_coefficient=0.1".to_string()]);
    let points = fit::points::parse(&model_points(&truth, &[400.0, 800.0])).unwrap();
    let keys = [FreeKey::parse("mesh.friction_coefficient=0.02:0.2").unwrap()];
    for start in ["0.11", "0.02", "0.5"] {
        let from = drive(&[format!("mesh.friction_coefficient={start}")]);
        let r = fit::fit(&from, &keys, &points, Options::default(), |_| {}).unwrap();
        let got = r.fitted["mesh.friction_coefficient"];
        assert!(r.converged, "from {start}: {}", r.termination);
        assert!((got / 0.1 - 1.0).abs() < 1e-4, "from {start}: fitted {got}");
    }
}

#[test]
fn a_bound_outside_the_valid_range_is_refused_naming_the_key() {
    let d = drive(&[]);
    let points = fit::points::parse("output_torque_nm,eta_generator\n800,0.97\n").unwrap();
    for (spec, key, want) in [
        (
            "bearing.groove_ratio_inner=0.45:0.53",
            "bearing.groove_ratio_inner",
            "the lower bound 0.45 is outside the key's valid range: `bearing.groove_ratio_inner` = 0.45: must lie in (0.5, 1)",
        ),
        (
            "mesh.friction_coefficient=0.05:1.2",
            "mesh.friction_coefficient",
            "the upper bound 1.2 is outside the key's valid range: `mesh.friction_coefficient` = 1.2",
        ),
    ] {
        let keys = [
            FreeKey::parse("bearing.rolling_resistance_k=1e-10:2e-9").unwrap(),
            FreeKey::parse(spec).unwrap(),
        ];
        let mut calls = 0;
        let e = fit::fit(&d, &keys, &points, Options::default(), |_| calls += 1).unwrap_err();
        let msg = e.to_string();
        assert!(msg.starts_with(&format!("free key `{key}`: ")), "{msg}");
        assert!(msg.contains(want), "{msg}");
        assert_eq!(e.key(), Some(key));
        assert_eq!(calls, 0, "refused before any model evaluation");
    }
}
