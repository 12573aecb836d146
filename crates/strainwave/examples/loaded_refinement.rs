//! Refinement of the loaded drive (docs/loaded.md): M_d, windup, the largest ball load
//! and the local energy balance at ψ = 1.5°, 800 N·m, paper-1 at X_b = 4.34, against
//! harmonics, axial elements and face hats. Run:
//! `cargo run --release -p strainwave --example loaded_refinement`.
use strainwave::analysis::loaded::LoadedModel;

fn row(sets: &[&str]) -> Result<String, strainwave::Error> {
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
    Ok(format!(
        "| {} | {:.4} | {:.5} | {:.1} | {:+.2} % |",
        if sets.is_empty() {
            "defaults".to_string()
        } else {
            sets.join(", ")
        },
        mid.driving_torque,
        mid.windup.to_degrees() * 60.0,
        pmax,
        100.0 * (mid.driving_torque / balance - 1.0)
    ))
}

fn main() -> Result<(), strainwave::Error> {
    println!("| resolution | M_d, N·m | windup, arcmin | largest ball, N | energy balance |");
    println!("|---|---|---|---|---|");
    for sets in [
        &[][..],
        &["numerics.harmonics=64", "numerics.bore_hats=64"][..],
        &["numerics.harmonics=192", "numerics.bore_hats=192"][..],
        &["numerics.axial_elements=8"][..],
        &["numerics.axial_elements=32"][..],
        &["numerics.face_hats=4"][..],
        &["numerics.face_hats=11"][..],
        &["numerics.face_hats=8"][..],
        &["numerics.face_hats=16"][..],
        &["numerics.face_hats=21"][..],
        &["numerics.flank_samples=48"][..],
    ] {
        println!("{}", row(sets)?);
    }
    Ok(())
}
