//! Tutorial 2: a sweep of one drive key against the torque.
//!
//! Reads a TOML drive file, then varies one key of it, the circular spline's profile
//! shift `gears.shift_circular` ([`Drive::with`] gives a new, validated drive), and
//! prints the interference of each drive and its efficiency η at a few output torques:
//! a grid of key × torque, one [`Model`] per value of the key.
//!
//! The generator angle is sampled at 6 positions instead of the drive's 12
//! ([`Options::generator_positions`]): a quicker, coarser look, to be refined before a
//! number is quoted.
//!
//! Run: `cargo run --release -p strainwave --example shift_sweep [-- DRIVE.toml]`
//! (about 12 s of CPU, 6 s on two idle cores; default `examples/drives/paper-1.toml`).
//! The command line's `strainwave sweep` does the same in parallel and writes a CSV
//! and a plot.

use strainwave::{Drive, Model, Options};

const DRIVE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/drives/paper-1.toml");

fn main() -> Result<(), strainwave::Error> {
    let path = std::env::args().nth(1).unwrap_or_else(|| DRIVE.to_string());
    let base = Drive::from_path(&path)?;
    let key = "gears.shift_circular";
    // From the tested drive's effective shift (4.306) to where the teeth hardly overlap.
    let values = [4.28, 4.306, 4.34];
    let torques = [400.0, 1600.0];
    let options = Options {
        generator_positions: Some(6),
        ..Options::default()
    };

    print!("{key:>20}  {:>17}", "interference, mm");
    for t in torques {
        print!("  {:>9}", format!("η@{t:.0}"));
    }
    println!();
    for x in values {
        let drive = base.with(key, x)?;
        // The rigid teeth's interference on the assembled, unloaded drive.
        let interference_mm = drive.assemble(0.0)?.interference(drive.spec())?.value * 1e3;
        let curve = Model::new(&drive)?.efficiency_curve(&torques, &options)?;
        print!("{x:>20.3}  {interference_mm:>17.4}");
        for e in &curve {
            print!("  {:>9.3}", e.eta_total());
        }
        println!();
    }
    println!("(drive {path}; η = η_H·η_mesh, the mean over 6 generator positions)");
    Ok(())
}
