//! `strainwave`: the command line of the strainwave model. The model lives in the
//! `strainwave` library; this binary reads drives, runs commands, and reports.

#[macro_use]
mod output;
mod commands;
mod files;
mod input;
mod notation;
mod plots;
mod studies;

use std::io::Write;
use std::process::ExitCode;

use clap::{Parser, Subcommand};

/// Efficiency of a harmonic drive with a cam wave generator, from a spatial force analysis.
#[derive(Debug, Parser)]
#[command(name = "strainwave", version, about, long_about = None)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// List the built-in drives.
    Presets(commands::presets::ListArgs),
    /// Print a built-in drive as a complete, commented drive file.
    Preset(commands::presets::PrintArgs),
    /// Gear data, gear ratio, interference and the per-tooth gap table of the unloaded drive.
    Geometry(commands::geometry::Args),
    /// Find the circular-spline shift X_b that gives a target interference.
    Calibrate(commands::calibrate::Args),
    /// The assembled drive with no torque: flexspline displacements, ball loads, bore pressure.
    Deform(commands::deform::Args),
    /// The flexspline alone under a radial patch load at both major axes (FE check case).
    ShellResponse(commands::shell_response::Args),
    /// The loaded drive at one generator angle: ball and tooth loads, windup, driving torque.
    Analyze(commands::analyze::Args),
    /// Windup against output torque: the torsional stiffness.
    Stiffness(commands::stiffness::Args),
    /// Generator and mesh efficiency under one torque, averaged over the generator angle.
    Efficiency(commands::efficiency::Args),
    /// Fit drive keys within bounds to measured efficiency points (CSV; docs/fit.md).
    Fit(commands::fit::Args),
    /// Efficiency over a grid of drive keys and torques (CSV and SVG).
    Sweep(commands::sweep::Args),
    /// Join the shards of a sweep (`sweep --shard K/N`) into the whole grid's sweep.csv.
    Merge(commands::merge::Args),
    /// The paper's figures 2–8 and conclusions 1–8 on the built-in drives (the main job).
    Reproduce(commands::reproduce::Args),
}

/// Exit codes: 0 done; 1 an error (bad input, a file that cannot be written, with
/// `reproduce --check` a conclusion not held); 2 bad arguments (clap);
/// [`studies::EXIT_POINTS_FAILED`] a sweep or `reproduce` that wrote every output but
/// has failed points.
fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Presets(a) => commands::presets::list(&a),
        Command::Preset(a) => commands::presets::print(&a),
        Command::Geometry(a) => commands::geometry::run(&a),
        Command::Calibrate(a) => commands::calibrate::run(&a),
        Command::Deform(a) => commands::deform::run(&a),
        Command::ShellResponse(a) => commands::shell_response::run(&a),
        Command::Analyze(a) => commands::analyze::run(&a),
        Command::Stiffness(a) => commands::stiffness::run(&a),
        Command::Efficiency(a) => commands::efficiency::run(&a),
        Command::Fit(a) => commands::fit::run(&a),
        Command::Sweep(a) => commands::sweep::run(&a),
        Command::Merge(a) => commands::merge::run(&a),
        Command::Reproduce(a) => commands::reproduce::run(&a),
    };
    let (text, code) = match result {
        Ok(text) => (text, ExitCode::SUCCESS),
        Err(e) => match e.downcast_ref::<studies::PointsFailed>() {
            Some(p) => {
                eprintln!("{e:?}");
                (
                    p.report.clone(),
                    ExitCode::from(studies::EXIT_POINTS_FAILED),
                )
            }
            None => {
                eprintln!("Error: {e:?}");
                return ExitCode::FAILURE;
            }
        },
    };
    // Each command builds its whole report first, so a failure prints no partial
    // output; a closed pipe (`| head`) is not an error.
    let mut stdout = std::io::stdout().lock();
    match stdout
        .write_all(text.as_bytes())
        .and_then(|()| stdout.flush())
    {
        Err(e) if e.kind() != std::io::ErrorKind::BrokenPipe => {
            eprintln!("Error: cannot write to standard output: {e}");
            ExitCode::FAILURE
        }
        _ => code,
    }
}
