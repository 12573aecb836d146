//! Virtual work on the lattice of generator positions (the averaging of
//! `efficiency::evaluate`), for several lattice sizes: the mean cam torque from the
//! ball forces against M_c/|U|. Run:
//! `cargo run --release -p strainwave --example virtual_work_lattice -- PRESET TORQUE_NM N1,N2,... [KEY=VALUE ...]`
//! e.g. `... -- paper-2 800 12,24,48,96`.

use strainwave::analysis::loaded::{LoadedModel, LoadedState};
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
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let model = LoadedModel::new(&d)?;
    let target = torque / strainwave::kinematics::gear_ratio(&d).abs();
    println!("{preset} at {torque} N·m, M_c/|U| = {target:.4} N·m {sets:?}");
    println!("positions  mean M_d, N·m  error  min..max M_d, N·m  seconds");
    for n in sizes {
        let clock = std::time::Instant::now();
        let psis = efficiency::lattice(n, efficiency::periods(&model));
        let mut prev: Option<LoadedState> = None;
        let mut md = Vec::with_capacity(n);
        for psi in psis {
            let s = model.solve(psi, torque, prev.as_ref())?;
            md.push(s.driving_torque);
            prev = Some(s);
        }
        let mean = md.iter().sum::<f64>() / n as f64;
        let (lo, hi) = md
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        println!(
            "{n:9}  {mean:13.4}  {:+.2} %  {lo:.3}..{hi:.3}  {:.0}",
            100.0 * (mean / target - 1.0),
            clock.elapsed().as_secs_f64()
        );
    }
    Ok(())
}
