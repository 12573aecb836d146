//! Tutorial 4: progress reports, warm starts and the sampling ([`Options`]).
//!
//! An efficiency solves the loaded drive at every generator position, twice (the state
//! and its friction state a small turn later). [`Options::progress`] is called once per
//! state with the total, so a program can show how far it is; it is called from
//! several threads, hence `Fn + Sync` and an atomic counter. [`Options::warm_start`]
//! starts the first position from a solved [`Analysis`](strainwave::Analysis) at a
//! neighbouring torque instead of from the generator alone (what
//! [`Model::efficiency_curve`] does from one torque to the next): the same efficiency
//! to the solver's tolerance. [`Options::generator_positions`] samples the generator
//! angle more coarsely (here 6 positions instead of the drive's 12) for a quick look.
//!
//! Run: `cargo run --release -p strainwave --example progress_and_warm_start [-- DRIVE.toml]`
//! (a few seconds; default `examples/drives/paper-1.toml` at X_b = 4.306).

use std::sync::atomic::{AtomicUsize, Ordering};

use strainwave::{Drive, Model, Options};

const DRIVE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/examples/drives/paper-1.toml");

fn main() -> Result<(), strainwave::Error> {
    let drive = match std::env::args().nth(1) {
        Some(path) => Drive::from_path(path)?,
        None => Drive::from_path(DRIVE)?.with("gears.shift_circular", 4.306)?,
    };
    let model = Model::new(&drive)?;

    // Progress on standard error, one line rewritten in place.
    let done = AtomicUsize::new(0);
    let tick = |total: usize| {
        let n = done.fetch_add(1, Ordering::Relaxed) + 1;
        eprint!("\r  state {n:2} of {total}");
    };
    let quick = Options {
        progress: Some(&tick),
        generator_positions: Some(6),
        ..Options::default()
    };

    // Cold: the first generator position starts from the generator alone.
    let cold = model.efficiency_with(850.0, &quick)?;
    eprintln!();
    println!("850 N·m, cold start: η = {:.5}", cold.eta_total());

    // Warm: from the drive solved at 800 N·m at generator angle 0, the first position.
    let start = model.analyze(800.0, 0.0)?;
    done.store(0, Ordering::Relaxed);
    let warm = model.efficiency_with(
        850.0,
        &Options {
            warm_start: Some(&start),
            ..quick
        },
    )?;
    eprintln!();
    println!("850 N·m, warm from 800 N·m: η = {:.5}", warm.eta_total());
    println!(
        "difference {:+.1e} over {} generator positions",
        warm.eta_total() - cold.eta_total(),
        warm.positions.len()
    );
    Ok(())
}
