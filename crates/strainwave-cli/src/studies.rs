//! Running a study: its load curves in parallel (rayon) with a progress bar, then a
//! tidy CSV (one row per point, a column per varied key named by its dotted key, then
//! the outputs) and an SVG plot. Each load curve depends only on its own inputs (its
//! torques are solved in order, warm-started one from the next), so the rows are the
//! same whatever the thread count; they are written in grid order.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use strainwave::study::figures::Metric;
use strainwave::study::{Point, Row, Study, TORQUE_KEY};
use strainwave_report::{Plot, Series};

use crate::files::write_atomic;

/// Output columns after the varied keys.
pub const OUTPUT_COLUMNS: &[&str] = &[
    "shift_circular",
    "interference_mm",
    "eta_generator",
    "eta_generator_min",
    "eta_generator_max",
    "eta_mesh",
    "eta_mesh_min",
    "eta_mesh_max",
    "eta_total",
    "driving_torque_nm",
    "driving_torque_virtual_work_nm",
    "loss_bearing_nm",
    "loss_mesh_nm",
    "status",
];

/// Runs every load curve of every study on `threads` threads (0: rayon's default), all
/// curves in one pool so that long studies do not leave cores idle; rows come back in
/// each study's grid order.
pub fn run(studies: &[&Study], threads: usize, label: &str) -> miette::Result<Vec<Vec<Row>>> {
    let points: Vec<Vec<Point>> = studies.iter().map(|s| s.points()).collect();
    let jobs: Vec<(usize, Vec<usize>)> = studies
        .iter()
        .enumerate()
        .flat_map(|(i, s)| s.curves().into_iter().map(move |c| (i, c)))
        .collect();
    let total: usize = points.iter().map(Vec::len).sum();
    let bar = crate::commands::efficiency::progress(total as u64, label);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| miette::miette!("cannot start the worker threads: {e}"))?;
    let done: Vec<(usize, Vec<usize>, Vec<Row>)> = pool.install(|| {
        jobs.into_par_iter()
            .map(|(i, curve)| {
                let pts: Vec<Point> = curve.iter().map(|&j| points[i][j].clone()).collect();
                let rows = studies[i].evaluate_curve(&pts, |_| bar.inc(1));
                (i, curve, rows)
            })
            .collect()
    });
    bar.finish_and_clear();
    let mut out: Vec<Vec<Option<Row>>> = points.iter().map(|p| vec![None; p.len()]).collect();
    for (i, curve, rows) in done {
        for (j, r) in curve.into_iter().zip(rows) {
            out[i][j] = Some(r);
        }
    }
    Ok(out
        .into_iter()
        .map(|rows| rows.into_iter().flatten().collect())
        .collect())
}

/// The output values of a row, as CSV fields (empty where the point failed).
fn fields(row: &Row) -> Vec<String> {
    let num = |x: f64| {
        if x.is_finite() {
            format!("{x}")
        } else {
            String::new()
        }
    };
    let mut out = vec![num(row.shift_circular), num(row.interference * 1e3)];
    match &row.result {
        Ok(e) => {
            let h = e.ripple(|p| p.eta_generator);
            let m = e.ripple(|p| p.eta_mesh);
            out.extend(
                [
                    e.eta_generator,
                    h.0,
                    h.1,
                    e.eta_mesh,
                    m.0,
                    m.1,
                    e.eta_total(),
                    e.driving_torque,
                    e.virtual_work_torque,
                    e.bearing_loss,
                    e.mesh_loss,
                ]
                .map(num),
            );
            out.push("ok".into());
        }
        Err(why) => {
            out.extend(std::iter::repeat_n(String::new(), 11));
            out.push(why.clone());
        }
    }
    out
}

/// The tidy CSV of a study, as text.
pub fn csv_text(study: &Study, rows: &[Row]) -> miette::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let header: Vec<&str> = study
        .keys()
        .into_iter()
        .chain(OUTPUT_COLUMNS.iter().copied())
        .collect();
    let fail = |e: csv::Error| miette::miette!("cannot write CSV: {e}");
    w.write_record(&header).map_err(fail)?;
    for r in rows {
        let rec: Vec<String> = r
            .point
            .values
            .iter()
            .map(|v| v.trim_matches('"').to_string())
            .chain(fields(r))
            .collect();
        w.write_record(&rec).map_err(fail)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| miette::miette!("cannot write CSV: {e}"))?;
    String::from_utf8(bytes).map_err(|e| miette::miette!("CSV is not UTF-8: {e}"))
}

/// The x key of a plot: `x` if given and varied, else the torque if varied, else the
/// first varied key.
pub fn x_index(study: &Study, x: Option<&str>) -> usize {
    let keys = study.keys();
    x.and_then(|x| keys.iter().position(|k| *k == x))
        .or_else(|| keys.iter().position(|k| *k == TORQUE_KEY))
        .unwrap_or(0)
}

/// An SVG plot of `metric` against the x key, one series per combination of the
/// other varied keys.
pub fn plot_svg(
    study: &Study,
    rows: &[Row],
    metric: Metric,
    title: &str,
    x: Option<&str>,
) -> miette::Result<String> {
    let xi = x_index(study, x);
    let keys = study.keys();
    let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
    for r in rows {
        let name: Vec<String> = keys
            .iter()
            .zip(&r.point.values)
            .enumerate()
            .filter(|(i, _)| *i != xi)
            .map(|(_, (k, x))| format!("{k} = {}", x.trim_matches('"')))
            .collect();
        let name = if name.is_empty() {
            metric.label().to_string()
        } else {
            name.join(", ")
        };
        let x = r.point.values.get(xi).and_then(|v| v.parse::<f64>().ok());
        let (Some(x), Some(y)) = (x, r.result.as_ref().ok().map(|e| metric.of(e))) else {
            continue;
        };
        match series.iter_mut().find(|(n, _)| *n == name) {
            Some((_, pts)) => pts.push((x, y)),
            None => series.push((name, vec![(x, y)])),
        }
    }
    let xlabel = keys.get(xi).map_or("point".to_string(), |k| {
        if *k == TORQUE_KEY {
            "output torque M_c, N·m".to_string()
        } else {
            k.to_string()
        }
    });
    let s: Vec<Series> = series
        .into_iter()
        .map(|(n, p)| Series::marked(n, p))
        .collect();
    Plot::new(title, xlabel, metric.label())
        .svg(&s)
        .map_err(|e| miette::miette!("{e}"))
}

/// Writes `stem.csv` and `stem.svg` into `dir`; returns their paths.
pub fn write(
    dir: &Path,
    stem: &str,
    study: &Study,
    rows: &[Row],
    metric: Metric,
    title: &str,
    x: Option<&str>,
) -> miette::Result<Vec<PathBuf>> {
    let csv = csv_text(study, rows)?;
    let svg = plot_svg(study, rows, metric, title, x)?;
    Ok(vec![
        write_atomic(&dir.join(format!("{stem}.csv")), csv.as_bytes())?,
        write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?,
    ])
}
