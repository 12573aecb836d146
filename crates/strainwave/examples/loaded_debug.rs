//! Debug: solve at given angles cold and warm.
use strainwave::analysis::loaded::LoadedModel;
fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let torque: f64 = args[0].parse().unwrap();
    let angles: Vec<f64> = args[1]
        .split(',')
        .map(|a| a.parse::<f64>().unwrap().to_radians())
        .collect();
    let sets: Vec<String> = args.iter().skip(2).cloned().collect();
    let d = strainwave::presets::find(&std::env::var("SW_PRESET").unwrap_or("paper-1".into()))?
        .load(&sets)?
        .drive;
    let model = LoadedModel::new(&d)?;
    let mut prev = None;
    for &p in &angles {
        let t = std::time::Instant::now();
        let cold = model.solve(p, torque, None);
        let dt = t.elapsed().as_secs_f64();
        let warm = model.solve(p, torque, prev.as_ref());
        match (&cold, &warm) {
            (Ok(c), Ok(w)) => println!("ψ={:.3}° cold M_d {:.4} θ {:.6}° E {:.5} ({} rounds, {dt:.2}s) | warm M_d {:.4} θ {:.6}° E {:.5} ({} rounds)", p.to_degrees(), c.driving_torque, c.windup.to_degrees(), c.energy, c.rounds, w.driving_torque, w.windup.to_degrees(), w.energy, w.rounds),
            _ => println!("ψ={:.3}° cold {:?} warm {:?}", p.to_degrees(), cold.as_ref().map(|c| c.driving_torque), warm.as_ref().map(|c| c.driving_torque)),
        }
        prev = cold.ok().or(warm.ok());
    }
    Ok(())
}
