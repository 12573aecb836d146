//! Efficiency against torque on a preset: `cargo run --release --example efficiency_sweep -p strainwave -- PRESET T1,T2,... [key=value ...]`.
use strainwave::analysis::loaded::LoadedModel;
use strainwave::efficiency;
fn main() -> Result<(), strainwave::Error> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let preset = args.first().map_or("paper-1", |s| s.as_str());
    let torques: Vec<f64> = args
        .get(1)
        .map_or("200,800,1600", |s| s.as_str())
        .split(',')
        .map(|t| t.parse().unwrap())
        .collect();
    let sets: Vec<String> = args.iter().skip(2).cloned().collect();
    let d = strainwave::presets::find(preset)?.load(&sets)?.drive;
    let model = LoadedModel::new(&d)?;
    let mut start = None;
    for t in torques {
        let clock = std::time::Instant::now();
        let (e, first) = efficiency::evaluate(&model, t, start.as_ref(), |_| {})?;
        let (lo, hi) = e.ripple(|p| p.eta_generator);
        println!(
            "M_c {t:6.0}: M_d0 {:.3} (vw {:.3}, {:+.2} %), L_b {:.3}, L_m {:.3} N·m; η_H {:.4} [{lo:.3}, {hi:.3}], η_mesh {:.4}, η {:.4}  ({:.1} s)",
            e.driving_torque, e.virtual_work_torque, 100.0 * (e.driving_torque / e.virtual_work_torque - 1.0),
            e.bearing_loss, e.mesh_loss, e.eta_generator, e.eta_mesh, e.eta_total(), clock.elapsed().as_secs_f64()
        );
        start = Some(first);
    }
    Ok(())
}
