//! Finds the cup length that gives paper drive 1 the paper's interference of 0.213 mm
//! at X_b = 3.95 (bearing at mid face), by bisection. This is how the default
//! `flexspline.length_mm` was calibrated (docs/calibration.md).
//! Run: `cargo run --release --example calibrate_cup -p strainwave [-- KEY=VALUE ...]`
//! (extra keys, e.g. `flexspline.model=revolution`, set the structure calibrated).

use strainwave::analysis::generator::GeneratorModel;
use strainwave::geometry::DriveGeometry;
use strainwave::mesh::interference::interference_in;

fn interference_mm(length_mm: f64, xb: f64, extra: &[String]) -> Result<f64, strainwave::Error> {
    let mut sets = vec![
        format!("flexspline.length_mm={length_mm}"),
        format!("gears.shift_circular={xb}"),
    ];
    sets.extend_from_slice(extra);
    let d = strainwave::presets::find("paper-1")?.load(&sets)?.drive;
    let geo = DriveGeometry::new(&d);
    let model = GeneratorModel::new(&d, &geo)?;
    let state = model.solve(0.0)?;
    Ok(interference_in(&d, &geo, &model.field(&state))?.value * 1e3)
}

fn main() -> Result<(), strainwave::Error> {
    let extra: Vec<String> = std::env::args().skip(1).collect();
    let (mut lo, mut hi) = (40.0, 130.0);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if interference_mm(mid, 3.95, &extra)? > 0.213 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let l = 0.5 * (lo + hi);
    println!("length_mm = {l:.3}");
    for xb in [3.95, 3.97, 3.99] {
        println!(
            "X_b = {xb}: interference {:.4} mm",
            interference_mm(l, xb, &extra)?
        );
    }
    Ok(())
}
