//! Local energy balance of the loaded drive at given generator angles: the cam torque
//! M_d from the ball forces against M_c (2/Z_g − dθ/dψ) + dE/dψ (central differences
//! of the windup and the strain energy from two neighbouring solves, warm-started from
//! the middle one), and the part of the miss that the hat-mean force directions account
//! for ([`LoadedModel::jacobian_defect`], docs/loaded.md). Run:
//! `cargo run --release -p strainwave --example energy_balance -- PRESET TORQUE_NM ψ1,ψ2,... [KEY=VALUE ...]`.

use strainwave::analysis::loaded::LoadedModel;

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", String::as_str);
    let torque: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let angles: Vec<f64> = args
        .get(2)
        .map_or("1.5", String::as_str)
        .split(',')
        .filter_map(|a| a.trim().parse().ok())
        .collect();
    let sets: Vec<String> = args.iter().skip(3).cloned().collect();
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let model = LoadedModel::new(&d)?;
    let h = 0.01f64.to_radians();
    println!("{preset} at {torque} N·m {sets:?}");
    println!("ψ, deg   M_d, N·m   balance, N·m   error   rounds");
    for psi in angles {
        let lb = model.local_balance(psi.to_radians(), torque, h)?;
        let (mid, balance) = (&lb.mid, lb.balance);
        let defect = model.jacobian_defect(mid, &lb.before, &lb.after, h)?;
        println!("        hat-mean Jacobian defect {defect:+.4} N·m");
        println!(
            "{psi:6.3}  {:9.4}  {balance:12.4}  {:+.2} %  {} ({}, {})",
            mid.driving_torque,
            100.0 * (mid.driving_torque / balance - 1.0),
            mid.stats.rounds,
            lb.before.stats.rounds,
            lb.after.stats.rounds
        );
    }
    Ok(())
}
