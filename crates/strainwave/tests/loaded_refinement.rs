//! Refinement of the loaded drive (docs/loaded.md, "Refinement"): the cam torque M_d,
//! the windup, the largest ball load and the local energy balance at ψ = 1.5°,
//! 800 N·m, paper-1 at X_b = 4.34, against each resolution knob. Slow (a minute in
//! release): `cargo test --release -p strainwave --test loaded_refinement -- --ignored
//! --nocapture the_loaded_drive_converges_with_the_resolution` prints the table
//! (Markdown).

use strainwave::analysis::loaded::LoadedModel;

/// One row: M_d (N·m), windup (arcmin), largest ball load (N), energy-balance error.
fn row(sets: &[&str]) -> Result<[f64; 4], strainwave::Error> {
    let mut all = vec!["gears.shift_circular=4.34".to_string()];
    all.extend(sets.iter().map(|s| s.to_string()));
    let d = strainwave::presets::find("paper-1")?.load(&all)?.drive;
    let model = LoadedModel::new(&d)?;
    let zg = d.gears.teeth_flexspline as f64;
    let (p0, h, torque) = (1.5f64.to_radians(), 0.01f64.to_radians(), 800.0);
    let mid = model.solve(p0, torque, None)?;
    let a = model.solve(p0 - h, torque, Some(&mid))?;
    let b = model.solve(p0 + h, torque, Some(&mid))?;
    let balance =
        torque * (2.0 / zg - (b.windup - a.windup) / (2.0 * h)) + (b.energy - a.energy) / (2.0 * h);
    let pmax = mid.ball_loads.iter().fold(0.0f64, |m, &p| m.max(p));
    Ok([
        mid.driving_torque,
        mid.windup.to_degrees() * 60.0,
        pmax,
        mid.driving_torque / balance - 1.0,
    ])
}

/// Harmonics, axial elements and flank samples move M_d and the windup by less than
/// 0.5 % from the defaults; from the default 8 face hats on, M_d stays within 2.5 % of
/// 21 hats; the local energy balance holds within 2 % on every row.
#[test]
#[ignore]
fn the_loaded_drive_converges_with_the_resolution() -> Result<(), strainwave::Error> {
    let rows: [&[&str]; 10] = [
        &[],
        &["numerics.harmonics=64", "numerics.bore_hats=64"],
        &["numerics.harmonics=192", "numerics.bore_hats=192"],
        &["numerics.axial_elements=8"],
        &["numerics.axial_elements=32"],
        &["numerics.flank_samples=48"],
        &["numerics.face_hats=6"],
        &["numerics.face_hats=11"],
        &["numerics.face_hats=16"],
        &["numerics.face_hats=21"],
    ];
    println!("| resolution | M_d, N·m | windup, arcmin | largest ball, N | energy balance |");
    println!("|---|---|---|---|---|");
    let mut results = Vec::new();
    for sets in rows {
        let r = row(sets)?;
        let label = if sets.is_empty() {
            "defaults".to_string()
        } else {
            sets.join(", ")
        };
        println!(
            "| {label} | {:.4} | {:.5} | {:.1} | {:+.2} % |",
            r[0],
            r[1],
            r[2],
            100.0 * r[3]
        );
        results.push((label, r));
    }
    let rel = |a: f64, b: f64| (a / b - 1.0).abs();
    let (base, finest) = (results[0].1, results[9].1);
    for (label, r) in &results {
        assert!(r[3].abs() < 0.02, "{label}: energy balance {:+.2e}", r[3]);
    }
    for (label, r) in &results[1..6] {
        assert!(
            rel(r[0], base[0]) < 5e-3,
            "{label}: M_d {} against {}",
            r[0],
            base[0]
        );
        assert!(
            rel(r[1], base[1]) < 5e-3,
            "{label}: windup {} against {}",
            r[1],
            base[1]
        );
    }
    for (label, r) in [&results[0], &results[7], &results[8]] {
        assert!(
            rel(r[0], finest[0]) < 0.025,
            "{label}: M_d {} against {}",
            r[0],
            finest[0]
        );
    }
    Ok(())
}
