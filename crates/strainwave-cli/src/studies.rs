//! Running a study: its load curves in parallel (rayon) with a progress bar, then a
//! tidy CSV (one row per point, a column per varied key named by its dotted key, then
//! the outputs) and an SVG plot. Each load curve depends only on its own inputs (its
//! torques are solved in order, warm-started one from the next), so the rows are the
//! same whatever the thread count; they are written in grid order.
//!
//! Each finished load curve is kept at once in the output folder's `.checkpoints`
//! ([`Checkpoints`]), so that a run killed midway loses only the curves in flight and
//! `--resume` takes up the rest; the folder goes once the outputs are written.

use std::path::{Path, PathBuf};

use rayon::prelude::*;
use strainwave::study::{Metric, Point, Row, Study, OUTPUT_COLUMNS, TORQUE_KEY};
use strainwave_report::{Plot, Series};

use crate::files::{ensure_dir, write_atomic};
use crate::notation;

/// The exit code of a study that wrote its outputs but has failed points.
pub const EXIT_POINTS_FAILED: u8 = 3;

/// A study run that wrote every output but some of whose points failed: `main` prints
/// the report on stdout as for a success and exits with [`EXIT_POINTS_FAILED`].
#[derive(Debug, thiserror::Error, miette::Diagnostic)]
#[error("{failed} of {total} points failed (their `status` column in the CSV says why); every output is written")]
pub struct PointsFailed {
    /// The command's report.
    pub report: String,
    /// Failed points.
    pub failed: usize,
    /// All points.
    pub total: usize,
}

/// `Ok(report)` if every point solved, else [`PointsFailed`].
pub fn outcome(report: String, rows: &[&[Row]]) -> miette::Result<String> {
    let total = rows.iter().map(|r| r.len()).sum();
    let failed = rows
        .iter()
        .flat_map(|r| r.iter())
        .filter(|r| r.result.is_err())
        .count();
    if failed == 0 {
        Ok(report)
    } else {
        Err(PointsFailed {
            report,
            failed,
            total,
        }
        .into())
    }
}

/// Finished load curves of a run, one file each in `<out>/.checkpoints`, written whole
/// as soon as the curve is solved. A file is named by a hash of the strainwave build,
/// the study and the curve's points, so `--resume` only ever takes rows that this
/// binary computed for exactly this curve.
pub struct Checkpoints {
    dir: PathBuf,
    resume: bool,
    build: String,
}

/// What a checkpoint file holds.
#[derive(serde::Serialize, serde::Deserialize)]
struct CurveFile {
    /// The hashed description, kept to tell collisions from matches.
    curve: String,
    rows: Vec<Row>,
}

impl Checkpoints {
    /// The checkpoints of a run writing into `out`; with `resume`, the curves kept by
    /// an earlier run of the same build are read instead of solved.
    pub fn new(out: &Path, resume: bool) -> miette::Result<Self> {
        let dir = out.join(".checkpoints");
        ensure_dir(&dir)?;
        // The binary's size and time of building stand for its model: a checkpoint of
        // another build is never resumed.
        let build = std::env::current_exe()
            .and_then(std::fs::metadata)
            .map(|m| format!("{} {:?}", m.len(), m.modified().ok()))
            .unwrap_or_default();
        Ok(Checkpoints {
            dir,
            resume,
            build: format!("strainwave {} {build}", env!("CARGO_PKG_VERSION")),
        })
    }

    fn describe(&self, study: &Study, points: &[Point]) -> String {
        format!("{}\n{study:?}\n{points:?}", self.build)
    }

    fn path(&self, curve: &str) -> PathBuf {
        // FNV-1a, 64 bits: stable across builds and platforms.
        let hash = curve.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
            (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3)
        });
        self.dir.join(format!("curve-{hash:016x}.toml"))
    }

    /// The kept rows of a curve, if resuming and a whole, matching file is there.
    fn load(&self, study: &Study, points: &[Point]) -> Option<Vec<Row>> {
        if !self.resume {
            return None;
        }
        let curve = self.describe(study, points);
        let text = std::fs::read_to_string(self.path(&curve)).ok()?;
        let file: CurveFile = toml::from_str(&text).ok()?;
        let matches = file.curve == curve
            && file.rows.len() == points.len()
            && file.rows.iter().zip(points).all(|(r, p)| r.point == *p);
        matches.then_some(file.rows)
    }

    /// Keeps a solved curve.
    fn save(&self, study: &Study, points: &[Point], rows: &[Row]) -> miette::Result<()> {
        let curve = self.describe(study, points);
        let path = self.path(&curve);
        let text = toml::to_string(&CurveFile {
            curve,
            rows: rows.to_vec(),
        })
        .map_err(|e| miette::miette!("cannot write the checkpoint {}: {e}", path.display()))?;
        write_atomic(&path, text.as_bytes()).map(|_| ())
    }

    /// Removes the checkpoints once the run's outputs are written.
    pub fn finish(self) -> miette::Result<()> {
        std::fs::remove_dir_all(&self.dir).map_err(|e| {
            miette::miette!("cannot remove the checkpoints {}: {e}", self.dir.display())
        })
    }
}

/// The rows of a [`run`], per study in grid order, and how many of them were resumed
/// from the checkpoints and how many copied from an equal curve.
pub struct Ran {
    pub rows: Vec<Vec<Row>>,
    /// Each row's index in its study's grid ([`Study::points`]): all of them, or a
    /// shard's.
    pub indices: Vec<Vec<usize>>,
    pub resumed: usize,
    pub shared: usize,
}

/// Runs every load curve of every study on `threads` threads (0: rayon's default), all
/// curves in one pool so that long studies do not leave cores idle; rows come back in
/// each study's grid order, with the number of points taken from `checkpoints` (a
/// curve kept there is not solved again; every curve solved is kept). A curve whose
/// inputs are an earlier curve's ([`Study::curve_inputs`]) is not solved again either:
/// it takes that curve's rows under its own points' names.
///
/// With `shard` = (K, N), only the K-th of N shares of the load curves is run: curve j
/// (over all studies, in order) belongs to shard j mod N + 1. The shards of a grid are
/// disjoint and cover it, and each row is what the whole run gives it (a curve depends
/// on its own inputs only).
pub fn run(
    studies: &[&Study],
    threads: usize,
    label: &str,
    checkpoints: &Checkpoints,
    shard: Option<Shard>,
) -> miette::Result<Ran> {
    let points: Vec<Vec<Point>> = studies.iter().map(|s| s.points()).collect();
    let jobs: Vec<(usize, Vec<usize>)> = studies
        .iter()
        .enumerate()
        .flat_map(|(i, s)| s.curves().into_iter().map(move |c| (i, c)))
        .enumerate()
        .filter(|(j, _)| shard.is_none_or(|s| s.has(*j)))
        .map(|(_, job)| job)
        .collect();
    let curve_points = |(i, curve): &(usize, Vec<usize>)| -> Vec<Point> {
        curve.iter().map(|&j| points[*i][j].clone()).collect()
    };
    // Each job's first job with the same inputs (itself if none before it).
    let inputs: Vec<_> = jobs
        .iter()
        .map(|job| studies[job.0].curve_inputs(&curve_points(job)))
        .collect();
    let first: Vec<usize> = (0..jobs.len())
        .map(|k| {
            (0..k)
                .find(|&e| inputs[k].is_some() && inputs[e] == inputs[k])
                .unwrap_or(k)
        })
        .collect();
    let total: usize = jobs.iter().map(|(_, c)| c.len()).sum();
    let bar = crate::commands::efficiency::progress(total as u64, label);
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads)
        .build()
        .map_err(|e| miette::miette!("cannot start the worker threads: {e}"))?;
    let solved: Vec<(usize, Vec<Row>, bool)> = pool.install(|| {
        (0..jobs.len())
            .into_par_iter()
            .filter(|&k| first[k] == k)
            .map(|k| {
                let study = studies[jobs[k].0];
                let pts = curve_points(&jobs[k]);
                let (rows, kept) = match checkpoints.load(study, &pts) {
                    Some(rows) => {
                        bar.inc(rows.len() as u64);
                        (rows, true)
                    }
                    None => {
                        let rows = study.evaluate_curve(&pts, |_| bar.inc(1));
                        checkpoints.save(study, &pts, &rows)?;
                        (rows, false)
                    }
                };
                Ok((k, rows, kept))
            })
            .collect::<miette::Result<_>>()
    })?;
    let mut curves: Vec<Option<(Vec<Row>, bool)>> = vec![None; jobs.len()];
    let mut shared = 0;
    for (k, rows, kept) in solved {
        curves[k] = Some((rows, kept));
    }
    for k in 0..jobs.len() {
        if first[k] != k {
            let (rows, kept) = curves[first[k]]
                .clone()
                .expect("the first of equal curves is solved");
            let pts = curve_points(&jobs[k]);
            let rows: Vec<Row> = rows.iter().zip(&pts).map(|(r, p)| r.renamed(p)).collect();
            bar.inc(rows.len() as u64);
            shared += rows.len();
            checkpoints.save(studies[jobs[k].0], &pts, &rows)?;
            curves[k] = Some((rows, kept));
        }
    }
    bar.finish_and_clear();
    let mut out: Vec<Vec<Option<Row>>> = points.iter().map(|p| vec![None; p.len()]).collect();
    let mut resumed = 0;
    for ((i, curve), solved) in jobs.into_iter().zip(curves) {
        let (rows, kept) = solved.expect("every curve solved or copied");
        if kept {
            resumed += rows.len();
        }
        for (j, r) in curve.into_iter().zip(rows) {
            out[i][j] = Some(r);
        }
    }
    let indices = out
        .iter()
        .map(|rows| {
            rows.iter()
                .enumerate()
                .filter(|(_, r)| r.is_some())
                .map(|(j, _)| j)
                .collect()
        })
        .collect();
    let rows = out
        .into_iter()
        .map(|rows| rows.into_iter().flatten().collect())
        .collect();
    Ok(Ran {
        rows,
        indices,
        resumed,
        shared,
    })
}

/// The K-th of N shards of a grid's load curves (`sweep --shard K/N`), 1 ≤ K ≤ N.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Shard {
    pub k: usize,
    pub n: usize,
}

impl Shard {
    /// Parses `K/N`.
    pub fn parse(s: &str) -> Result<Shard, String> {
        let bad = || format!("`{s}`: a shard is K/N with 1 ≤ K ≤ N, e.g. 3/8");
        let (k, n) = s.split_once('/').ok_or_else(bad)?;
        let (k, n): (usize, usize) = (
            k.trim().parse().map_err(|_| bad())?,
            n.trim().parse().map_err(|_| bad())?,
        );
        if k == 0 || k > n {
            return Err(bad());
        }
        Ok(Shard { k, n })
    }

    /// Whether load curve `j` (0-based, over the run's studies) is this shard's.
    pub fn has(self, j: usize) -> bool {
        j % self.n == self.k - 1
    }
}

/// The first column of a shard's CSV: `INDEX/TOTAL`, the row's place in the grid and
/// the grid's size, so that `strainwave merge` can order the rows and tell a missing
/// shard.
pub const SHARD_COLUMN: &str = "point";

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
    csv_rows(study, rows, None)
}

/// The CSV of a shard of a study: [`csv_text`] with a first column [`SHARD_COLUMN`],
/// `INDEX/TOTAL`, for the rows at grid indices `indices`.
pub fn shard_csv_text(study: &Study, rows: &[Row], indices: &[usize]) -> miette::Result<String> {
    csv_rows(study, rows, Some(indices))
}

fn csv_rows(study: &Study, rows: &[Row], indices: Option<&[usize]>) -> miette::Result<String> {
    let mut w = csv::Writer::from_writer(Vec::new());
    let total = study.points().len();
    let header: Vec<&str> = indices
        .map(|_| SHARD_COLUMN)
        .into_iter()
        .chain(study.keys())
        .chain(OUTPUT_COLUMNS.iter().copied())
        .collect();
    let fail = |e: csv::Error| miette::miette!("cannot write CSV: {e}");
    w.write_record(&header).map_err(fail)?;
    for (i, r) in rows.iter().enumerate() {
        let rec: Vec<String> = indices
            .map(|ix| format!("{}/{total}", ix[i]))
            .into_iter()
            .chain(
                r.point
                    .values
                    .iter()
                    .map(|v| v.trim_matches('"').to_string()),
            )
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

/// A study's curve: the rows that differ only in the x key (and the keys varied
/// with it), named in the paper's notation ([`notation::legend`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Curve {
    /// Legend: the other varied keys' values, or the metric if there are none.
    pub label: String,
    /// The x values as written in the study (shown by [`notation::value`]), in grid
    /// order, and each row's metric (`None`: the point failed).
    pub points: Vec<(String, Option<f64>)>,
    /// Each row's re-chosen X_b (studies that hold the interference; NaN if failed).
    pub shift_circular: Vec<f64>,
}

/// The curves of `metric` against the x key: one per combination of the varied keys
/// other than the x key and those varied with it (`Vary::zipped`), in grid order.
/// The plot and the result tables are drawn from these.
pub fn curves(study: &Study, rows: &[Row], metric: Metric, x: Option<&str>) -> Vec<Curve> {
    let xi = x_index(study, x);
    let keys = study.keys();
    // The keys of the x key's Vary move with it: they name no curve.
    let along: Vec<&str> = study
        .vary
        .iter()
        .find(|v| {
            keys.get(xi)
                .is_some_and(|k| v.keys.iter().any(|vk| vk == k))
        })
        .map(|v| v.keys.iter().map(String::as_str).collect())
        .unwrap_or_default();
    let mut out: Vec<(Vec<&str>, Curve)> = Vec::new();
    for r in rows {
        let others: Vec<(&str, &str)> = keys
            .iter()
            .zip(&r.point.values)
            .enumerate()
            .filter(|(i, (k, _))| *i != xi && !along.contains(k))
            .map(|(_, (k, v))| (*k, v.as_str()))
            .collect();
        let id: Vec<&str> = others.iter().map(|(_, v)| *v).collect();
        let x = r.point.values.get(xi).cloned().unwrap_or_default();
        let y = r.result.as_ref().ok().map(|e| metric.of(e));
        match out.iter_mut().find(|(i, _)| *i == id) {
            Some((_, c)) => {
                c.points.push((x, y));
                c.shift_circular.push(r.shift_circular);
            }
            None => {
                let label = if others.is_empty() {
                    metric.label().to_string()
                } else {
                    notation::legend(&others)
                };
                out.push((
                    id,
                    Curve {
                        label,
                        points: vec![(x, y)],
                        shift_circular: vec![r.shift_circular],
                    },
                ));
            }
        }
    }
    out.into_iter().map(|(_, c)| c).collect()
}

/// The x axis label of a study's plot ([`notation::axis`]).
pub fn x_label(study: &Study, x: Option<&str>) -> String {
    study
        .keys()
        .get(x_index(study, x))
        .map_or("point".to_string(), |k| notation::axis(k))
}

/// An SVG plot of `metric` against the x key, one series per [`Curve`] (its solved
/// points with a numeric x), with an optional shaded band (label, low, high) behind
/// them.
pub fn plot_svg(
    study: &Study,
    rows: &[Row],
    metric: Metric,
    title: &str,
    x: Option<&str>,
    band: Option<(&str, f64, f64)>,
) -> miette::Result<String> {
    let s: Vec<Series> = curves(study, rows, metric, x)
        .into_iter()
        .filter_map(|c| {
            let pts: Vec<(f64, f64)> = c
                .points
                .iter()
                .filter_map(|(x, y)| Some((x.trim_matches('"').parse::<f64>().ok()?, (*y)?)))
                .collect();
            (!pts.is_empty()).then(|| Series::marked(c.label, pts))
        })
        .collect();
    let mut plot = Plot::new(title, x_label(study, x), metric.label());
    if let Some((label, lo, hi)) = band {
        plot = plot.band(label, lo, hi);
    }
    plot.svg(&s).map_err(|e| miette::miette!("{e}"))
}

/// Writes `stem.csv` and `stem.svg` (with `band` shaded, see [`plot_svg`]) into
/// `dir`; returns their paths.
#[allow(clippy::too_many_arguments)]
pub fn write(
    dir: &Path,
    stem: &str,
    study: &Study,
    rows: &[Row],
    metric: Metric,
    title: &str,
    x: Option<&str>,
    band: Option<(&str, f64, f64)>,
) -> miette::Result<Vec<PathBuf>> {
    let csv = csv_text(study, rows)?;
    let svg = plot_svg(study, rows, metric, title, x, band)?;
    Ok(vec![
        write_atomic(&dir.join(format!("{stem}.csv")), csv.as_bytes())?,
        write_atomic(&dir.join(format!("{stem}.svg")), svg.as_bytes())?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use strainwave::study::Vary;
    use strainwave::{Efficiency, Position};

    #[test]
    fn shards_are_disjoint_and_cover_the_curves() {
        assert_eq!(Shard::parse("2/3"), Ok(Shard { k: 2, n: 3 }));
        for bad in ["0/3", "4/3", "3", "a/b", "1/0"] {
            assert!(Shard::parse(bad).is_err(), "{bad}");
        }
        let shards: Vec<Shard> = (1..=3).map(|k| Shard { k, n: 3 }).collect();
        for j in 0..10 {
            assert_eq!(shards.iter().filter(|s| s.has(j)).count(), 1, "curve {j}");
        }
    }

    #[test]
    fn a_kept_curve_reads_back_to_the_same_bytes() {
        let study = Study {
            base: "[gears]\nmodule_mm = 0.8\n".into(),
            fixed: vec!["numerics.harmonics=48".into()],
            vary: vec![Vary::one(TORQUE_KEY, &["100.0", "200.0"])],
            hold_interference: None,
        };
        let points = study.points();
        let position = |x: f64| Position {
            psi: x,
            driving_torque: 1.0 / 3.0,
            bearing_loss: 1e-300,
            mesh_loss: -0.0,
            eta_generator: 0.1 + 0.2,
            eta_mesh: x.sqrt(),
        };
        let rows = vec![
            Row {
                point: points[0].clone(),
                shift_circular: 3.95,
                interference: 0.213e-3 / 7.0,
                result: Ok(Efficiency {
                    torque: 100.0,
                    positions: vec![position(0.1), position(2f64.sqrt())],
                    driving_torque: std::f64::consts::PI,
                    virtual_work_torque: 100.0 / 98.0,
                    bearing_loss: 5e-324,
                    mesh_loss: 1e300,
                    eta_generator: 0.5665,
                    eta_mesh: 2.0 / 3.0,
                    periods: (0.48, 0.0317),
                }),
            },
            Row {
                point: points[1].clone(),
                shift_circular: f64::NAN,
                interference: f64::NAN,
                result: Err("the loaded drive did not solve, \"quoted\"\nover two lines".into()),
            },
        ];
        let out = std::env::temp_dir().join(format!("sw-checkpoint-{}", std::process::id()));
        let kept = Checkpoints::new(&out, true).unwrap();
        assert!(kept.load(&study, &points).is_none());
        kept.save(&study, &points, &rows).unwrap();
        let back = kept.load(&study, &points).expect("kept");
        assert_eq!(format!("{back:?}"), format!("{rows:?}"));
        assert_eq!(
            csv_text(&study, &back).unwrap(),
            csv_text(&study, &rows).unwrap()
        );
        // Another curve, or a run without --resume, does not take it.
        assert!(kept.load(&study, &points[..1]).is_none());
        assert!(Checkpoints::new(&out, false)
            .unwrap()
            .load(&study, &points)
            .is_none());
        kept.finish().unwrap();
        assert!(!out.join(".checkpoints").exists());
        std::fs::remove_dir_all(&out).unwrap();
    }
}
