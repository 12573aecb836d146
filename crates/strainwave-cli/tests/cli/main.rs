//! The command line as a user meets it: exit codes, messages that name the key,
//! JSON keys the checks rely on.
//!
//! - [`basics`]: presets, geometry, overrides, bad input, `deform`, the shell response;
//! - [`loaded`]: `analyze`, `efficiency`, `sweep`, `stiffness`, a failed point;
//! - [`resume`]: killed runs leave whole files and resume to the same bytes;
//! - [`fit`]: `fit`'s errors and a recovered key.

use assert_cmd::Command;
use predicates::prelude::*;

fn sw() -> Command {
    Command::cargo_bin("strainwave").expect("binary")
}

fn json(args: &[&str]) -> serde_json::Value {
    let out = sw()
        .args(args)
        .assert()
        .success()
        .get_output()
        .stdout
        .clone();
    serde_json::from_slice(&out).expect("JSON on stdout")
}

/// Fast loaded-drive overrides: reduced resolution, interference removed.
/// Reduced resolution for the commands (the warm chain, `branch_steps` 0: these test
/// the command line, not the branch rule).
const FAST: [&str; 10] = [
    "--set",
    "numerics.harmonics=48",
    "--set",
    "numerics.bore_hats=48",
    "--set",
    "gears.shift_circular=4.34",
    "--set",
    "numerics.generator_positions=2",
    "--set",
    "numerics.branch_steps=0",
];

mod basics;
mod fit;
mod loaded;
mod resume;
