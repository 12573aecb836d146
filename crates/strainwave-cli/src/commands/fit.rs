//! `strainwave fit`: drive keys fitted within bounds to measured efficiency points
//! (the library's [`strainwave::fit`]; the points file format is in docs/fit.md).

use std::path::PathBuf;
use std::time::Instant;

use miette::{NamedSource, SourceSpan};
use serde_json::json;
use strainwave::fit::{self, FitReport, FreeKey, Options};

use super::analyze::LoadArgs;
use crate::files::write_atomic;
use crate::input::{report, DriveArgs, Input, InputReport};
use crate::output::{provenance, provenance_text, to_json};

/// Arguments of `fit`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Measured points, CSV: `output_torque_nm`, and `eta_generator`, `eta_mesh` and/or
    /// `eta_total`, optional `weight` (docs/fit.md).
    #[arg(long, value_name = "points.csv")]
    pub data: PathBuf,
    /// A key to fit and its bounds, e.g. `--free mesh.friction_coefficient=0.02:0.2`
    /// (repeatable). The fit starts from the drive's value.
    #[arg(
        long = "free",
        value_name = "KEY=LO:HI",
        required = true,
        allow_hyphen_values = true
    )]
    pub free: Vec<String>,
    /// Write the fitted drive, a complete drive file, to FILE.
    #[arg(long, value_name = "FILE")]
    pub out: Option<PathBuf>,
    /// Largest number of model evaluations (each: every distinct torque of the points).
    #[arg(long, default_value_t = Options::default().max_evaluations)]
    pub max_evaluations: usize,
    #[command(flatten)]
    pub load: LoadArgs,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// A points-file error with the file's text and the line marked.
fn points_report(path: &std::path::Path, text: &str, e: &strainwave::Error) -> miette::Report {
    let line = match e {
        strainwave::Error::Points { line: Some(l), .. } => (*l).max(1),
        _ => return InputReport::plain(format!("{}: {e}", path.display()), None).into(),
    };
    let start: usize = text
        .split_inclusive('\n')
        .take(line - 1)
        .map(str::len)
        .sum();
    let len = text[start.min(text.len())..]
        .find('\n')
        .unwrap_or(text.len() - start.min(text.len()));
    InputReport::spanned(
        e.to_string(),
        NamedSource::new(path.display().to_string(), text.to_string()),
        SourceSpan::from(start..start + len),
        format!("line {line}"),
        Some("the points file format is in docs/fit.md".into()),
    )
    .into()
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let input = a.load.input(&a.drive, None)?;
    let drive = input.drive.spec();
    let text = std::fs::read_to_string(&a.data).map_err(|e| {
        InputReport::plain(
            format!("cannot read points file {}: {e}", a.data.display()),
            None,
        )
    })?;
    let points = fit::points::parse(&text).map_err(|e| points_report(&a.data, &text, &e))?;
    let keys: Vec<FreeKey> = a
        .free
        .iter()
        .map(|s| {
            FreeKey::parse(s).map_err(|e| {
                InputReport::plain(
                    e.to_string(),
                    Some("`--free KEY=LO:HI`, KEY a dotted key of docs/drive-file.md".into()),
                )
                .into()
            })
        })
        .collect::<miette::Result<_>>()?;
    if a.max_evaluations == 0 {
        return Err(miette::miette!("--max-evaluations must be at least 1"));
    }
    let options = Options {
        max_evaluations: a.max_evaluations,
        ..Options::default()
    };
    let bar = indicatif::ProgressBar::new_spinner();
    if let Ok(style) = indicatif::ProgressStyle::with_template("{spinner} fit: {msg} [{elapsed}]") {
        bar.set_style(style);
    }
    bar.set_message("first model evaluation");
    bar.enable_steady_tick(std::time::Duration::from_millis(250));
    let started = Instant::now();
    let result = fit::fit(drive, &keys, &points, options, |p| {
        bar.set_message(format!(
            "{} model evaluations, {} iterations, best cost {:.3e}",
            p.evaluations, p.iterations, p.best_cost
        ));
    });
    bar.finish_and_clear();
    let r = result.map_err(|e| match e {
        strainwave::Error::FreeKey { .. } => InputReport::plain(
            e.to_string(),
            Some(format!(
                "the drive is {}; docs/drive-file.md lists the keys, docs/fit.md what can be fitted",
                input.source.name
            )),
        )
        .into(),
        other => report(&input.source, &input.overrides, &other),
    })?;
    let seconds = started.elapsed().as_secs_f64();
    let written = match &a.out {
        Some(path) => Some(write_atomic(path, drive_file(&r, &input, a).as_bytes())?),
        None => None,
    };
    if a.json {
        let mut points = Vec::new();
        for p in &r.points {
            let sens: serde_json::Map<String, serde_json::Value> = r
                .keys
                .iter()
                .zip(&p.sensitivities)
                .map(|(k, s)| (k.key.clone(), json!(s)))
                .collect();
            points.push(json!({
                "line": p.line,
                "output_torque_nm": p.output_torque_nm,
                "quantity": p.quantity.name(),
                "measured": p.measured,
                "model": p.model,
                "residual": p.residual,
                "weight": p.weight,
                "sensitivities": sens,
            }));
        }
        return to_json(&json!({
            "fitted": r.fitted,
            "points": points,
            "cost": r.cost,
            "keys": r.keys,
            "converged": r.converged,
            "termination": r.termination,
            "iterations": r.iterations,
            "evaluations": r.evaluations,
            "failed_evaluations": r.failed_evaluations,
            "seconds": seconds,
            "data": a.data.display().to_string(),
            "out": written.map(|p| p.display().to_string()),
            "drive": provenance(&input),
        }));
    }
    Ok(human(&r, &input, a, seconds, written))
}

/// The fitted drive file, with a header that says where it came from.
fn drive_file(r: &FitReport, input: &Input, a: &Args) -> String {
    let mut header = format!(
        "# strainwave drive file: fitted by `strainwave fit` to {}\n# from {}",
        a.data.display(),
        input.source.name
    );
    if !input.overrides.is_empty() {
        header.push_str(&format!(" with --set {}", input.overrides.join(" --set ")));
    }
    header.push_str(&format!(
        "\n# cost {:.6e} after {} model evaluations; {}\n",
        r.cost, r.evaluations, r.termination
    ));
    let origin = |key: &str| -> String {
        let set = input
            .overrides
            .iter()
            .rev()
            .find(|o| o.split_once('=').map(|(k, _)| k.trim()) == Some(key));
        match set {
            Some(o) => format!("--set {o}"),
            None if input.drive.defaults_used().iter().any(|d| d == key) => "default".into(),
            None => format!("from {}", input.source.name),
        }
    };
    r.drive_file(&header, &origin)
}

fn human(r: &FitReport, input: &Input, a: &Args, seconds: f64, written: Option<PathBuf>) -> String {
    let mut out = String::new();
    outln!(
        out,
        "strainwave fit — {} to {} ({} values at {} torques)",
        input.source.name,
        a.data.display(),
        r.points.len(),
        {
            let mut t: Vec<f64> = r.points.iter().map(|p| p.output_torque_nm).collect();
            t.sort_by(f64::total_cmp);
            t.dedup();
            t.len()
        }
    );
    outln!(
        out,
        "{}{} after {} iterations, {} model evaluations ({} failed), {:.1} s",
        if r.converged { "" } else { "NOT CONVERGED: " },
        r.termination,
        r.iterations,
        r.evaluations,
        r.failed_evaluations,
        seconds
    );
    outln!(out);
    outln!(
        out,
        "     {:<36} {:>13} {:>13} {:>11}  {:<26} bound",
        "key",
        "start",
        "fitted",
        "± std.err.",
        "range"
    );
    for (i, k) in r.keys.iter().enumerate() {
        outln!(
            out,
            "[{}]  {:<36} {:>13.6e} {:>13.6e} {:>11}  {:<26} {}",
            i + 1,
            k.key,
            k.start,
            k.value,
            k.standard_error
                .map_or("—".to_string(), |s| format!("{s:.2e}")),
            format!("[{}, {}]", k.lo, k.hi),
            k.active_bound.unwrap_or("inside")
        );
    }
    outln!(out);
    let mut head = format!(
        "{:>5} {:>10} {:<14} {:>9} {:>9} {:>10} {:>6}",
        "line", "M_c [N·m]", "quantity", "measured", "model", "residual", "weight"
    );
    for i in 0..r.keys.len() {
        head.push_str(&format!(" {:>11}", format!("∂model/∂[{}]", i + 1)));
    }
    outln!(out, "{head}");
    for p in &r.points {
        let mut row = format!(
            "{:>5} {:>10} {:<14} {:>9.6} {:>9.6} {:>+10.2e} {:>6}",
            p.line,
            p.output_torque_nm,
            p.quantity.name(),
            p.measured,
            p.model,
            p.residual,
            p.weight
        );
        for s in &p.sensitivities {
            row.push_str(&format!(" {s:>+11.4e}"));
        }
        outln!(out, "{row}");
    }
    outln!(out);
    outln!(out, "cost ½Σw·residual² = {:.6e}", r.cost);
    let sets: Vec<String> = r
        .keys
        .iter()
        .map(|k| format!("--set {}={:?}", k.key, k.value))
        .collect();
    outln!(out, "use it: {}", sets.join(" "));
    if let Some(p) = written {
        outln!(out, "fitted drive written to {}", p.display());
    }
    outln!(out);
    outln!(out, "{}", provenance_text(input));
    out
}
