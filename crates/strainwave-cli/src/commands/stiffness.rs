//! `strainwave stiffness`: windup of the output against the circular spline over a
//! range of torques — the torsional stiffness the force analysis gives as a by-product.

use std::path::PathBuf;

use serde_json::json;
use strainwave::{Analysis, Model};
use strainwave_report::{Plot, Series};

use super::analyze::LoadArgs;
use crate::files::{ensure_dir, write_atomic};
use crate::input::{report, DriveArgs};
use crate::output::{provenance, provenance_text, to_json};

/// Arguments of `stiffness`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Largest output torque, N·m.
    #[arg(long, default_value_t = 1600.0, value_name = "N·m")]
    pub max_torque: f64,
    /// Number of torque steps from 0 to the largest.
    #[arg(long, default_value_t = 8)]
    pub steps: usize,
    /// Generator angle ψ, degrees.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub angle_deg: f64,
    #[command(flatten)]
    pub load: LoadArgs,
    /// Write `stiffness.svg` into this folder (created if needed).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    if !(a.max_torque.is_finite() && a.max_torque > 0.0) {
        return Err(miette::miette!(
            "--max-torque {} must be a positive torque in N·m",
            a.max_torque
        ));
    }
    if !(1..=200).contains(&a.steps) {
        return Err(miette::miette!("--steps {} must lie in 1..=200", a.steps));
    }
    if !a.angle_deg.is_finite() {
        return Err(miette::miette!(
            "--angle-deg {} is not a finite angle",
            a.angle_deg
        ));
    }
    let input = a.load.input(&a.drive, None)?;
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let model = Model::new(&input.drive).map_err(fail)?;
    let bar = indicatif::ProgressBar::new(a.steps as u64 + 1).with_message("torques");
    let mut rows = Vec::new();
    let mut prev: Option<Analysis> = None;
    for i in 0..=a.steps {
        let t = a.max_torque * i as f64 / a.steps as f64;
        let st = match &prev {
            Some(p) => model.analyze_from(t, a.angle_deg, p),
            None => model.analyze(t, a.angle_deg),
        }
        .map_err(fail)?;
        rows.push((
            t,
            st.windup_rad.to_degrees(),
            st.rim_windup_rad.to_degrees(),
        ));
        prev = Some(st);
        bar.inc(1);
    }
    bar.finish_and_clear();
    // Secant stiffness between neighbouring torques, N·m per arc minute.
    let secant: Vec<Option<f64>> = rows
        .windows(2)
        .map(|w| {
            let d = (w[1].1 - w[0].1) * 60.0;
            (d.abs() > 0.0).then(|| (w[1].0 - w[0].0) / d)
        })
        .collect();
    let plots = match &a.plot {
        Some(dir) => {
            ensure_dir(dir)?;
            let pts: Vec<(f64, f64)> = rows.iter().map(|r| (r.1 * 60.0, r.0)).collect();
            let svg = Plot::new(
                "Torsional stiffness: output torque against windup",
                "windup of the output, arcmin",
                "output torque M_c, N·m",
            )
            .svg(&[Series::marked(format!("ψ = {}°", a.angle_deg), pts)])
            .map_err(|e| miette::miette!("{e}"))?;
            vec![write_atomic(&dir.join("stiffness.svg"), svg.as_bytes())?]
        }
        None => Vec::new(),
    };
    if a.json {
        return to_json(&json!({
            "angle_deg": a.angle_deg,
            "points": rows.iter().enumerate().map(|(i, r)| json!({
                "torque_nm": r.0,
                "windup_deg": r.1,
                "rim_windup_deg": r.2,
                "secant_stiffness_nm_per_arcmin": if i == 0 { None } else { secant[i - 1] },
            })).collect::<Vec<_>>(),
            "plots": plots.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "drive": provenance(&input),
        }));
    }
    let mut out = String::new();
    outln!(
        out,
        "strainwave stiffness — {} at ψ = {}°",
        input.source.name,
        a.angle_deg
    );
    outln!(out);
    outln!(
        out,
        "{:>10} {:>12} {:>12} {:>22}",
        "M_c, N·m",
        "windup, '",
        "rim, '",
        "secant, N·m/arcmin"
    );
    for (i, r) in rows.iter().enumerate() {
        let s = if i == 0 { None } else { secant[i - 1] };
        outln!(
            out,
            "{:>10.1} {:>12.4} {:>12.4} {:>22}",
            r.0,
            r.1 * 60.0,
            r.2 * 60.0,
            s.map_or("—".to_string(), |s| format!("{s:.1}"))
        );
    }
    for p in &plots {
        outln!(out, "wrote {}", p.display());
    }
    outln!(out);
    outln!(out, "{}", provenance_text(&input));
    Ok(out)
}
