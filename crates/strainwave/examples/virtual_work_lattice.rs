//! Virtual work of the period means: the mean cam torque from the ball forces over the
//! lattice of generator positions, exactly as `efficiency::evaluate` takes it (with the
//! drive's `numerics.branch_steps` rule), against M_c/|U|, for several lattice sizes.
//! Run:
//! `cargo run --release -p strainwave --example virtual_work_lattice -- PRESET TORQUE_NM N1,N2,... [KEY=VALUE ...]`
//! e.g. `... -- paper-1 800 6,12,24 gears.shift_circular=4.306 numerics.branch_steps=0`.

use strainwave::analysis::loaded::LoadedModel;
use strainwave::efficiency;

fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", String::as_str);
    let torque: f64 = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(800.0);
    let sizes: Vec<usize> = args
        .get(2)
        .map_or("12", String::as_str)
        .split(',')
        .filter_map(|n| n.trim().parse().ok())
        .collect();
    let sets: Vec<String> = args.iter().skip(3).cloned().collect();
    let target = {
        let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
        torque / strainwave::kinematics::gear_ratio(&d).abs()
    };
    println!("{preset} at {torque} N·m, M_c/|U| = {target:.4} N·m {sets:?}");
    println!("positions  mean M_d, N·m  error  min..max M_d, N·m  seconds");
    for n in sizes {
        let clock = std::time::Instant::now();
        let mut with_n = sets.clone();
        with_n.push(format!("numerics.generator_positions={n}"));
        let d = strainwave::presets::find(preset)?.load(&with_n)?.drive;
        let model = LoadedModel::new(&d)?;
        let (e, _) = efficiency::evaluate(&model, torque, None, |_| {})?;
        let (lo, hi) = e.ripple(|p| p.driving_torque);
        println!(
            "{n:9}  {:13.4}  {:+.2} %  {lo:.3}..{hi:.3}  {:.0}",
            e.driving_torque,
            100.0 * (e.driving_torque / target - 1.0),
            clock.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
