//! Virtual work of the loaded drive: the cam torque from the ball forces, averaged over
//! generator angles, against M_c/|U|. Run:
//! `cargo run --release --example virtual_work -p strainwave -- [torque_nm] [steps] [--set k=v ...]`.
//! It stops where a solve does not converge.

use strainwave::analysis::loaded::LoadedModel;

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let torque: f64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let steps: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(12);
    let sets: Vec<String> = args
        .iter()
        .skip(2)
        .filter(|a| *a != "--set")
        .cloned()
        .collect();
    let d = strainwave::presets::find(&std::env::var("SW_PRESET").unwrap_or("paper-1".into()))?
        .load(&sets)?
        .drive;
    let model = LoadedModel::new(&d)?;
    let u = strainwave::kinematics::gear_ratio(&d).abs();
    // One period of the ball pattern relative to the cam (the local energy balance is
    // the `energy_balance` example).
    let period = strainwave::efficiency::periods(&model).0;
    let mut sum = 0.0;
    let mut prev = None;
    for i in 0..steps {
        let psi = period * i as f64 / steps as f64;
        let st = model.solve(psi, torque, prev.as_ref())?;
        println!(
            "ψ = {:7.3}°: M_d = {:8.4} N·m, windup {:.5}°, {} rounds",
            psi.to_degrees(),
            st.driving_torque,
            st.windup.to_degrees(),
            st.stats.rounds
        );
        sum += st.driving_torque;
        prev = Some(st);
    }
    let mean = sum / steps as f64;
    println!("mean M_d = {mean:.4} N·m over one ball period ({:.2}°), M_c/|U| = {:.4} N·m, error {:+.2} %", period.to_degrees(), torque / u, 100.0 * (mean * u / torque - 1.0));
    Ok(())
}
