//! Tutorial 1: the efficiency curve of a drive file.
//!
//! Reads a TOML drive file ([`Drive::from_path`]), builds the load-independent model
//! once ([`Model::new`]) and prints η_H (wave generator), η_mesh and η = η_H·η_mesh
//! against the output torque as a table ([`Model::efficiency_curve`]: each torque is
//! averaged over the generator angle and starts warm from the torque before).
//!
//! Run: `cargo run --release -p strainwave --example efficiency_curve [-- DRIVE.toml]`
//! (about 12 s of CPU, 6 s on two idle cores). Without an argument it reads
//! `examples/drives/paper-1.toml` (the paper's drive 1, written by
//! `strainwave preset paper-1`) at the tested drive's effective circular-spline shift
//! X_b = 4.306 (docs/calibration.md): the file's printed 3.95 jams the teeth and takes
//! minutes a curve.

use strainwave::{Drive, Model, Options};

/// The paper's drive 1 as a complete drive file.
const DRIVE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/drives/paper-1.toml");

fn main() -> Result<(), strainwave::Error> {
    let drive = match std::env::args().nth(1) {
        Some(path) => Drive::from_path(path)?,
        None => Drive::from_path(DRIVE)?.with("gears.shift_circular", 4.306)?,
    };
    println!("drive: {} {:?}", drive.source(), drive.overrides());

    // Everything that does not depend on the load: geometry, cam, shell, bearing.
    let model = Model::new(&drive)?;
    let torques = [200.0, 400.0, 800.0, 1600.0];
    let curve = model.efficiency_curve(&torques, &Options::default())?;

    println!(
        "{:>8}  {:>6}  {:>13}  {:>6}  {:>6}  {:>11}",
        "M_c, N·m", "η_H", "η_H ripple", "η_mesh", "η", "input, N·m"
    );
    for e in &curve {
        // The mean hides a ripple over the generator angle; show its range too.
        let (lo, hi) = e.ripple(|p| p.eta_generator);
        println!(
            "{:>8.0}  {:>6.3}  {lo:>6.3}–{hi:<6.3}  {:>6.3}  {:>6.3}  {:>11.3}",
            e.torque,
            e.eta_generator,
            e.eta_mesh,
            e.eta_total(),
            e.input_torque()
        );
    }
    println!(
        "({} generator positions a torque; input = lossless cam torque + bearing + mesh loss)",
        curve[0].positions.len()
    );
    Ok(())
}
