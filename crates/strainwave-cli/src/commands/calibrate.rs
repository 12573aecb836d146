//! `strainwave calibrate`: the circular-spline shift that gives a target interference.

use serde_json::json;

use crate::input::{report, DriveArgs};
use crate::output::{mm, provenance, provenance_text, to_json};

/// Arguments of `calibrate`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Target interference on the major axis, mm (negative: backlash).
    #[arg(long, allow_negative_numbers = true)]
    pub interference_mm: f64,
    /// Lower end of the shift range searched (default: the drive's X_b − 1.5).
    #[arg(long, allow_negative_numbers = true)]
    pub min_shift: Option<f64>,
    /// Upper end of the shift range searched (default: the drive's X_b + 1.5).
    #[arg(long, allow_negative_numbers = true)]
    pub max_shift: Option<f64>,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let input = a.drive.load()?;
    let drive = input.drive.spec();
    if !a.interference_mm.is_finite() {
        return Err(miette::miette!(
            "--interference-mm {} is not a finite number",
            a.interference_mm
        ));
    }
    let x = drive.gears.shift_circular;
    let (lo, hi) = (
        a.min_shift.unwrap_or(x - 1.5),
        a.max_shift.unwrap_or(x + 1.5),
    );
    if !(lo.is_finite() && hi.is_finite() && lo < hi) {
        return Err(miette::miette!(
            "the shift range [{lo}, {hi}] is empty or not finite (--min-shift, --max-shift)"
        ));
    }
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let target = a.interference_mm * 1e-3;
    let unloaded = input.drive.assemble(0.0).map_err(fail)?;
    let shift = unloaded
        .calibrate_circular_shift(drive, target, lo, hi)
        .map_err(fail)?;
    let mut candidate = drive.clone();
    candidate.gears.shift_circular = shift;
    if let Err(e) = candidate.validate() {
        return Err(miette::miette!(
            "X_b = {shift:.4} gives the target interference of {} mm, but the drive with it is invalid: {e}",
            a.interference_mm
        ));
    }
    // Check the answer through the whole input path, as a user would.
    let check = a
        .drive
        .load_with(&[format!("gears.shift_circular={shift}")])?;
    let got = check
        .drive
        .assemble(0.0)
        .and_then(|u| u.interference(check.drive.spec()))
        .map_err(fail)?
        .value;
    let model = super::geometry::model_name(drive);
    if a.json {
        return to_json(&json!({
            "shift_circular": shift,
            "target_interference_mm": a.interference_mm,
            "interference_mm": mm(got),
            "search_range": [lo, hi],
            "deformation_model": model,
            "drive": provenance(&input),
        }));
    }
    let mut out = String::new();
    outln!(out, "gears.shift_circular = {shift:.6}");
    outln!(
        out,
        "interference = {:.4} mm (target {} mm; {model} model)",
        got * 1e3,
        a.interference_mm
    );
    outln!(out, "use it: --set gears.shift_circular={shift:.6}");
    outln!(out);
    outln!(out, "{}", provenance_text(&input));
    Ok(out)
}
