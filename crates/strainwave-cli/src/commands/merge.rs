//! `strainwave merge`: the shards of a sweep (`sweep --shard K/N`, one per task of an
//! array job) joined into the sweep.csv of the whole grid, byte for byte the one a
//! single `strainwave sweep` writes.

use std::path::PathBuf;

use crate::files::{ensure_dir, write_atomic};
use crate::studies::SHARD_COLUMN;

/// Arguments of `merge`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The shards' CSV files (`sweep.shard-K-of-N.csv`), in any order.
    #[arg(value_name = "SHARD.csv", required = true)]
    pub shards: Vec<PathBuf>,
    /// Folder for sweep.csv (created if needed).
    #[arg(long, value_name = "DIR", default_value = "sweep")]
    pub out: PathBuf,
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let mut header: Option<csv::StringRecord> = None;
    let mut total: Option<usize> = None;
    let mut rows: Vec<Option<csv::StringRecord>> = Vec::new();
    for path in &a.shards {
        let fail = |why: String| miette::miette!("{}: {why}", path.display());
        let mut r = csv::Reader::from_path(path).map_err(|e| fail(e.to_string()))?;
        let h = r.headers().map_err(|e| fail(e.to_string()))?.clone();
        if h.get(0) != Some(SHARD_COLUMN) {
            return Err(fail(format!(
                "not a shard of a sweep: its first column is not `{SHARD_COLUMN}` (write shards with `strainwave sweep --shard K/N`)"
            )));
        }
        let own: csv::StringRecord = h.iter().skip(1).collect();
        match &header {
            None => header = Some(own),
            Some(first) if *first != own => {
                return Err(fail(
                    "its columns differ from the first shard's: a shard of another sweep".into(),
                ))
            }
            Some(_) => {}
        }
        for (line, rec) in r.records().enumerate() {
            let rec = rec.map_err(|e| fail(e.to_string()))?;
            let at = || format!("row {}", line + 2);
            let (i, n) = rec
                .get(0)
                .and_then(|p| p.split_once('/'))
                .and_then(|(i, n)| Some((i.parse::<usize>().ok()?, n.parse::<usize>().ok()?)))
                .ok_or_else(|| fail(format!("{}: `{SHARD_COLUMN}` is not INDEX/TOTAL", at())))?;
            match total {
                None => {
                    total = Some(n);
                    rows = vec![None; n];
                }
                Some(t) if t != n => {
                    return Err(fail(format!(
                        "{}: a grid of {n} points, the first shard's has {t}",
                        at()
                    )))
                }
                Some(_) => {}
            }
            let slot = rows
                .get_mut(i)
                .ok_or_else(|| fail(format!("{}: point {i} of a grid of {n}", at())))?;
            if slot.is_some() {
                return Err(fail(format!(
                    "{}: point {i} is in more than one shard",
                    at()
                )));
            }
            *slot = Some(rec.iter().skip(1).collect());
        }
    }
    let header = header.ok_or_else(|| miette::miette!("no shard given"))?;
    let missing: Vec<usize> = (0..rows.len()).filter(|&i| rows[i].is_none()).collect();
    if !missing.is_empty() {
        return Err(miette::miette!(
            "{} of {} points are in no shard given (the first: {}): is a shard missing?",
            missing.len(),
            rows.len(),
            missing[0]
        ));
    }
    let mut w = csv::Writer::from_writer(Vec::new());
    let fail = |e: csv::Error| miette::miette!("cannot write CSV: {e}");
    w.write_record(&header).map_err(fail)?;
    for r in rows.iter().flatten() {
        w.write_record(r).map_err(fail)?;
    }
    let bytes = w
        .into_inner()
        .map_err(|e| miette::miette!("cannot write CSV: {e}"))?;
    ensure_dir(&a.out)?;
    let path = write_atomic(&a.out.join("sweep.csv"), &bytes)?;
    let failed = rows
        .iter()
        .flatten()
        .filter(|r| r.iter().next_back() != Some("ok"))
        .count();
    Ok(format!(
        "strainwave merge — {} shards, {} points, {failed} failed\nwrote {}\n",
        a.shards.len(),
        rows.len(),
        path.display()
    ))
}
