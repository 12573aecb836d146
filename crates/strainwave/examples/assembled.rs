//! The assembled paper drive 1 with no torque: ball loads, cam size, interference.
//! Run: `cargo run --release --example assembled -p strainwave -- [--set k=v ...]`.

use strainwave::analysis::generator::GeneratorModel;
use strainwave::geometry::DriveGeometry;
use strainwave::mesh::interference::interference_in;

fn main() -> Result<(), strainwave::Error> {
    let sets: Vec<String> = std::env::args().skip(1).filter(|a| a != "--set").collect();
    let d = strainwave::presets::find("paper-1")?.load(&sets)?.drive;
    let geo = DriveGeometry::new(&d);
    let t0 = std::time::Instant::now();
    let model = GeneratorModel::new(&d, &geo)?;
    let t1 = std::time::Instant::now();
    let state = model.solve(0.0)?;
    let t2 = std::time::Instant::now();
    println!("model {:?}, solve {:?}", t1 - t0, t2 - t1);
    println!(
        "cam amplitude {:.4} mm (w0 {:.4}), {} sizing iterations, {} contact iterations, K = {:.4e}",
        state.cam_amplitude * 1e3,
        model.w0 * 1e3,
        state.sizing_iterations,
        state.solution.iterations,
        model.ball_stiffness
    );
    for (a, p) in state.ball_angles.iter().zip(&state.ball_loads) {
        println!("  ball {:7.2}°  {:9.2} N", a.to_degrees(), p);
    }
    let pressure = model.bore_pressure(&state);
    let contact: Vec<String> = model
        .hat_angles()
        .iter()
        .zip(&pressure)
        .filter(|(_, p)| **p > 0.0)
        .map(|(a, _)| format!("{:.0}", a.to_degrees()))
        .collect();
    println!("bore contact at: {}", contact.join(" "));
    let field = model.field(&state);
    let i = interference_in(&d, &geo, &field)?;
    println!(
        "interference {:.4} mm at z = {:.1} mm; peak overlap {:.4} mm",
        i.value * 1e3,
        i.station * 1e3,
        i.peak_overlap * 1e3
    );
    use strainwave::mesh::DisplacementField;
    for z in [0.0, 15e-3, 30e-3] {
        for deg in [0.0f64, 45.0, 80.0, 90.0] {
            let m = field.at(deg.to_radians(), z);
            println!(
                "  φ = {deg:>4}°, z = {:>2.0} mm: w = {:8.4} v = {:8.4} u = {:8.4} mm, γ = {:.5}",
                z * 1e3,
                m.w * 1e3,
                m.v * 1e3,
                m.u * 1e3,
                m.rotation
            );
        }
    }
    Ok(())
}
