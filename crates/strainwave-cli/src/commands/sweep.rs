//! `strainwave sweep`: efficiency over a grid of drive keys and torques, in parallel,
//! as a tidy CSV and an SVG plot.

use std::path::PathBuf;

use strainwave::study::{Metric, Study, Vary};

use crate::files::{ensure_dir, write_atomic};
use crate::input::{report, DriveArgs};
use crate::output::provenance_text;
use crate::studies;

/// Arguments of `sweep`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// A varied key, `KEY=START:END:STEP` or `KEY=V1,V2,...` (repeatable; the grid is
    /// the product). `preset=NAME,...` varies the base drive.
    #[arg(long = "vary", value_name = "KEY=VALUES", required = true)]
    pub vary: Vec<String>,
    /// Re-choose gears.shift_circular at every point for this interference, mm.
    #[arg(long, value_name = "MM")]
    pub hold_interference_mm: Option<f64>,
    /// Folder for sweep.csv and sweep.svg (created if needed).
    #[arg(long, value_name = "DIR", default_value = "sweep")]
    pub out: PathBuf,
    /// What the plot shows (the CSV has all of them).
    #[arg(long, value_name = "eta-generator|eta-mesh|eta-total", default_value = "eta-generator", value_parser = parse_metric)]
    pub metric: Metric,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Take the load curves that an interrupted run of this build kept in
    /// DIR/.checkpoints instead of solving them again.
    #[arg(long)]
    pub resume: bool,
    /// Run only the K-th of N shares of the grid's load curves (1 ≤ K ≤ N), for an
    /// array job of a batch scheduler: writes DIR/sweep.shard-K-of-N.csv, whose first
    /// column is each row's place in the grid; `strainwave merge` joins the N shards
    /// into the sweep.csv of the whole grid, byte for byte.
    #[arg(long, value_name = "K/N", value_parser = studies::Shard::parse)]
    pub shard: Option<studies::Shard>,
}

fn parse_metric(s: &str) -> Result<Metric, String> {
    s.parse().map_err(|e: strainwave::Error| e.to_string())
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let input = a.drive.load()?;
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let vary: Vec<Vary> = a
        .vary
        .iter()
        .map(|s| Vary::parse(s))
        .collect::<Result<_, _>>()
        .map_err(fail)?;
    if let Some(x) = a.hold_interference_mm {
        if !(x.is_finite() && x > 0.0) {
            return Err(miette::miette!(
                "--hold-interference-mm {x} must be a positive interference in mm"
            ));
        }
    }
    let study = Study {
        base: input.source.text.clone(),
        fixed: input.overrides.clone(),
        vary,
        hold_interference: a.hold_interference_mm.map(|x| x * 1e-3),
    };
    // Check the first point's drive before starting the workers: a bad key fails here.
    if let Some(p) = study.points().first() {
        study.drive(p).map_err(fail)?;
    }
    let checkpoints = studies::Checkpoints::new(&a.out, a.resume)?;
    let studies::Ran {
        mut rows,
        mut indices,
        resumed,
        shared,
    } = studies::run(&[&study], a.threads, "sweep points", &checkpoints, a.shard)?;
    let rows = rows.remove(0);
    ensure_dir(&a.out)?;
    let paths = match a.shard {
        None => studies::write(
            &a.out, "sweep", &study, &rows, a.metric, "Sweep", None, None,
        )?,
        Some(s) => {
            let csv = studies::shard_csv_text(&study, &rows, &indices.remove(0))?;
            let name = format!("sweep.shard-{}-of-{}.csv", s.k, s.n);
            vec![write_atomic(&a.out.join(name), csv.as_bytes())?]
        }
    };
    checkpoints.finish()?;
    let failed = rows.iter().filter(|r| r.result.is_err()).count();
    let mut out = String::new();
    let of = match a.shard {
        Some(s) => format!(" (shard {}/{} of {})", s.k, s.n, study.points().len()),
        None => String::new(),
    };
    outln!(
        out,
        "strainwave sweep — {} points{of} of {}, {failed} failed, {resumed} resumed, {shared} copied from an equal curve",
        rows.len(),
        input.source.name
    );
    for r in rows.iter().filter(|r| r.result.is_err()).take(5) {
        if let Err(why) = &r.result {
            outln!(out, "  failed at {}: {why}", r.point.values.join(", "));
        }
    }
    for p in &paths {
        outln!(out, "wrote {}", p.display());
    }
    outln!(out);
    outln!(out, "{}", provenance_text(&input));
    studies::outcome(out, &[&rows])
}
