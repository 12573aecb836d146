//! Efficiency (issue 5): energy bookkeeping, the lossless limit, and the losses'
//! proportionality to k and f_tr, on paper-1 at reduced resolution with X_b = 4.34
//! (almost no interference: fast solves; see docs/loaded.md).

use strainwave::analysis::loaded::LoadedModel;
use strainwave::efficiency::{self, Efficiency};
use strainwave::presets;

fn evaluate(extra: &[&str]) -> Efficiency {
    let sets: Vec<String> = [
        "numerics.harmonics=64",
        "numerics.bore_hats=64",
        "numerics.generator_positions=6",
        // The warm chain: these check the bookkeeping, not the branch rule.
        "numerics.branch_steps=0",
        "gears.shift_circular=4.34",
    ]
    .iter()
    .chain(extra)
    .map(|s| s.to_string())
    .collect();
    let d = presets::find("paper-1").unwrap().load(&sets).unwrap().drive;
    let model = LoadedModel::new(&d).unwrap();
    // Progress is told of every state: each position's and its friction state's.
    let calls = std::sync::atomic::AtomicUsize::new(0);
    let e = efficiency::evaluate(&model, 800.0, None, |total| {
        assert_eq!(total, 12, "six positions, two states each");
        calls.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
    })
    .unwrap()
    .0;
    assert_eq!(calls.into_inner(), 12, "progress once per state");
    e
}

#[test]
fn input_power_is_output_power_plus_both_losses() {
    // P_in = M_in ω_h with M_in = M_d0 + L_bearing + L_mesh, and each efficiency is the
    // ratio of its means (eqs. 5 and 7). That the mean lossless cam torque M_d0 equals
    // M_c/|U| (virtual work) is a separate claim, which the warm chain of these tests
    // does not meet (the contact snaps): the next test checks it with the
    // least-potential rule (docs/loaded.md, "Virtual work over the period").
    let e = evaluate(&[]);
    assert_eq!(
        e.input_torque(),
        e.driving_torque + e.bearing_loss + e.mesh_loss
    );
    let eta_h = e.driving_torque / (e.driving_torque + e.bearing_loss);
    assert!(
        (e.eta_generator - eta_h).abs() < 1e-12,
        "{} {eta_h}",
        e.eta_generator
    );
    let useful = e.virtual_work_torque;
    let eta_m = useful / (useful + e.mesh_loss);
    assert!((e.eta_mesh - eta_m).abs() < 1e-12, "{} {eta_m}", e.eta_mesh);
    assert!(e.bearing_loss > 0.0 && e.mesh_loss > 0.0);
    assert!(e.eta_generator > 0.0 && e.eta_generator < 1.0);
    assert!(e.eta_mesh > 0.0 && e.eta_mesh < 1.0);
    // The means are the means of the positions.
    let n = e.positions.len() as f64;
    let md: f64 = e.positions.iter().map(|p| p.driving_torque).sum::<f64>() / n;
    assert!((md - e.driving_torque).abs() < 1e-12 * md);
}

#[test]
fn with_the_least_potential_rule_input_power_is_output_power_plus_both_losses() {
    // P_in = M_in ω_h, P_out = M_c ω_out: with each position's state of least potential
    // (`numerics.branch_steps` = 4, the default) the mean lossless cam torque meets
    // M_c/|U| (measured −0.38 % here; the warm chain of the other tests +3.55 %), so the
    // input balances the output and the two losses, and without losses η = 1 by
    // virtual work, not by definition.
    let e = evaluate(&["numerics.branch_steps=4"]);
    let balance = e.virtual_work_torque + e.bearing_loss + e.mesh_loss;
    let rel = e.input_torque() / balance - 1.0;
    assert!(
        rel.abs() < 0.02,
        "input {} against {balance}: {rel:+.4}",
        e.input_torque()
    );
    let lossless = e.virtual_work_torque / e.driving_torque;
    assert!((lossless - 1.0).abs() < 0.02, "{lossless}");
}

#[test]
fn no_friction_and_no_rolling_resistance_give_efficiency_one() {
    let e = evaluate(&[
        "bearing.rolling_resistance_k=0.0",
        "mesh.friction_coefficient=0.0",
    ]);
    assert_eq!(e.bearing_loss, 0.0);
    assert_eq!(e.mesh_loss, 0.0);
    assert_eq!(e.eta_total(), 1.0);
    for p in &e.positions {
        assert_eq!((p.eta_generator, p.eta_mesh), (1.0, 1.0));
    }
}

#[test]
fn losses_are_proportional_to_k_and_to_the_friction_coefficient() {
    // Neither k nor f_tr enters the force analysis, so the loads stay and the losses
    // scale exactly.
    let a = evaluate(&["mesh.friction_coefficient=0.05"]);
    let b = evaluate(&[
        "bearing.rolling_resistance_k=1.66e-9",
        "mesh.friction_coefficient=0.10",
    ]);
    assert!((b.bearing_loss / a.bearing_loss - 2.0).abs() < 1e-9);
    assert!((b.mesh_loss / a.mesh_loss - 2.0).abs() < 1e-9);
    assert_eq!(a.driving_torque, b.driving_torque);
    assert!(b.eta_generator < a.eta_generator && b.eta_mesh < a.eta_mesh);
}

#[test]
fn a_warm_started_load_curve_agrees_with_cold_points() {
    // Without the interference wedge the contact problem has one solution: solving a
    // load curve in ascending torque, each torque warm-started from the last, must give
    // what each torque gives on its own (the study's continuation is only a speed-up
    // there), and the rows come back in the grid's order.
    let study = curve_study(2, "800,400");
    assert_eq!(study.curves(), [vec![0, 1]]);
    let points = study.points();
    let finished = std::sync::Mutex::new(Vec::new());
    let curve = study.evaluate_curve(&points, |r| {
        finished.lock().unwrap().push(r.point.values[0].clone())
    });
    let mut finished = finished.into_inner().unwrap();
    finished.sort();
    assert_eq!(finished, ["400", "800"], "`done` once per point");
    for (row, point) in curve.iter().zip(&points) {
        assert_eq!(&row.point, point);
        let warm = row.result.as_ref().unwrap();
        let cold = study.evaluate(point).result.unwrap();
        for (a, b) in [
            (warm.eta_generator, cold.eta_generator),
            (warm.eta_mesh, cold.eta_mesh),
            (warm.driving_torque / 8.0, cold.driving_torque / 8.0),
        ] {
            assert!(
                (a - b).abs() < 1e-5,
                "{}: warm {a} cold {b}",
                point.values[0]
            );
        }
    }
}

/// Paper drive 1 at X_b = 4.34 and reduced resolution, `positions` generator
/// positions, the output torques `torques` (a list) as one load curve.
fn curve_study(positions: usize, torques: &str) -> strainwave::study::Study {
    use strainwave::study::{Study, Vary};
    Study {
        base: presets::find("paper-1").unwrap().text.to_string(),
        fixed: vec![
            "numerics.harmonics=48".into(),
            "numerics.bore_hats=48".into(),
            format!("numerics.generator_positions={positions}"),
            "numerics.branch_steps=0".into(),
            "gears.shift_circular=4.34".into(),
        ],
        vary: vec![Vary::parse(&format!("load.output_torque_nm={torques}")).unwrap()],
        hold_interference: None,
    }
}

#[test]
fn a_load_curve_is_the_same_on_one_and_two_threads() {
    // A curve runs each position's friction state and each torque's later positions
    // as parallel tasks (issue: the main job in a minute); every solve has fixed
    // inputs, so the rows are bit for bit the same whatever the pool.
    let study = curve_study(3, "600,300,900");
    let points = study.points();
    let on = |threads: usize| {
        rayon::ThreadPoolBuilder::new()
            .num_threads(threads)
            .build()
            .unwrap()
            .install(|| study.evaluate_curve(&points, |_| {}))
    };
    let (one, two) = (on(1), on(2));
    assert!(one.iter().all(|r| r.result.is_ok()), "{one:?}");
    assert_eq!(one, two);
}
