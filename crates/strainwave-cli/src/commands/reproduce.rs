//! `strainwave reproduce`: the paper's figures 2–8 on the built-in drives, each as
//! `figN.csv` and `figN.svg`, and `index.html` with the figures, the drive data, the
//! defaults and calibrations, and the paper's conclusions 1–8 checked against the
//! results. `--check` fails if a conclusion is not held.

use std::fmt::Write as _;
use std::path::PathBuf;

use strainwave::presets;
use strainwave::study::conclusions::{self, Conclusion, FigureRows};
use strainwave::study::figures::{paper_figures, Figure, Resolution};
use strainwave::study::Row;

use crate::files::{ensure_dir, write_atomic};
use crate::studies;

/// Arguments of `reproduce`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// Output folder (created if needed).
    #[arg(long, value_name = "DIR", default_value = "reproduce")]
    pub out: PathBuf,
    /// Exit with an error if any of the paper's conclusions is not held.
    #[arg(long)]
    pub check: bool,
    /// A fast smoke run at reduced resolution and one torque (not for conclusions).
    #[arg(long)]
    pub quick: bool,
    /// Worker threads (default: one per core).
    #[arg(long, default_value_t = 0)]
    pub threads: usize,
    /// Take the load curves that an interrupted run of this build kept in
    /// DIR/.checkpoints instead of solving them again.
    #[arg(long)]
    pub resume: bool,
}

/// HTML-escapes text.
fn esc(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
}

fn verdict(c: &Conclusion) -> &'static str {
    match c.held {
        Some(true) => "held",
        Some(false) => "not held",
        None => "not evaluated",
    }
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let res = if a.quick {
        Resolution::Quick
    } else {
        Resolution::Study
    };
    let figures = paper_figures(res).map_err(|e| miette::miette!("{e}"))?;
    let started = std::time::Instant::now();
    let studies_ref: Vec<_> = figures.iter().map(|f| &f.study).collect();
    let checkpoints = studies::Checkpoints::new(&a.out, a.resume)?;
    let studies::Ran {
        rows,
        resumed,
        shared,
        ..
    } = studies::run(
        &studies_ref,
        a.threads,
        "reproduce: study points",
        &checkpoints,
        None,
    )?;
    let elapsed = started.elapsed().as_secs_f64();
    ensure_dir(&a.out)?;
    let mut written = Vec::new();
    for (f, r) in figures.iter().zip(&rows) {
        written.extend(studies::write(
            &a.out,
            f.id,
            &f.study,
            r,
            f.metric,
            f.title,
            Some(f.x_key),
            f.metric
                .measured_band()
                .map(|(lo, hi)| ("measured (the paper's experiment)", lo, hi)),
        )?);
    }
    let fr: Vec<FigureRows> = figures
        .iter()
        .zip(&rows)
        .map(|(figure, rows)| FigureRows { figure, rows })
        .collect();
    let verdicts = conclusions::evaluate(&fr);
    let html = index_html(&figures, &rows, &verdicts, res, elapsed)?;
    written.push(write_atomic(&a.out.join("index.html"), html.as_bytes())?);
    checkpoints.finish()?;

    let mut out = String::new();
    let points: usize = rows.iter().map(Vec::len).sum();
    let failed: usize = rows.iter().flatten().filter(|r| r.result.is_err()).count();
    outln!(
        out,
        "strainwave reproduce — {} figures, {points} points ({failed} failed, {resumed} resumed, {shared} copied from an equal curve) in {elapsed:.0} s at {} resolution",
        figures.len(),
        if a.quick { "quick" } else { "study" }
    );
    outln!(out);
    for c in &verdicts {
        outln!(
            out,
            "conclusion {}: {} — {}",
            c.number,
            verdict(c),
            c.evidence
        );
    }
    outln!(out);
    for p in &written {
        outln!(out, "wrote {}", p.display());
    }
    let bad: Vec<usize> = verdicts
        .iter()
        .filter(|c| c.held != Some(true))
        .map(|c| c.number)
        .collect();
    if a.check && !bad.is_empty() {
        return Err(miette::miette!(
            "{out}\nconclusions not held: {bad:?} (see {})",
            a.out.join("index.html").display()
        ));
    }
    let per_figure: Vec<&[Row]> = rows.iter().map(Vec::as_slice).collect();
    studies::outcome(out, &per_figure)
}

/// The results page.
fn index_html(
    figures: &[Figure],
    rows: &[Vec<Row>],
    verdicts: &[Conclusion],
    res: Resolution,
    elapsed: f64,
) -> miette::Result<String> {
    let mut h = String::new();
    let w = |h: &mut String, s: &str| h.push_str(s);
    w(&mut h, "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>strainwave — reproduction of Lyuminarsky &amp; Lyuminarsky (2013)</title>\n<style>body{font-family:sans-serif;max-width:1000px;margin:2em auto;padding:0 1em}table{border-collapse:collapse}td,th{border:1px solid #bbb;padding:4px 8px;vertical-align:top}.held{background:#dfd}.not{background:#fdd}pre{background:#f6f6f6;padding:8px;overflow:auto;font-size:12px}</style></head><body>\n");
    let _ = writeln!(
        h,
        "<h1>Efficiency of a harmonic drive: the paper's figures 2–8</h1>\n<p>S.E. and I.E. Lyuminarsky, <i>Effect of geometrical parameters on harmonic drive efficiency</i>, Izv. VUZov Mashinostroenie, 2013, No. 4 — recomputed by strainwave {} at {} resolution (overrides: <code>{}</code>) in {elapsed:.0} s. Every number below was computed; see docs/results.md for the comparison with the paper.</p>",
        env!("CARGO_PKG_VERSION"),
        if res == Resolution::Quick { "quick (smoke test)" } else { "study" },
        esc(&res.overrides().join(" "))
    );
    w(&mut h, "<h2>The paper's conclusions</h2>\n<table><tr><th>#</th><th>conclusion</th><th>evidence</th><th>verdict</th></tr>\n");
    for c in verdicts {
        let class = if c.held == Some(true) { "held" } else { "not" };
        let _ = writeln!(
            h,
            "<tr><td>{}</td><td>{}</td><td>{}</td><td class=\"{class}\">{}</td></tr>",
            c.number,
            esc(c.statement),
            esc(&c.evidence),
            verdict(c)
        );
    }
    w(&mut h, "</table>\n");
    for (f, r) in figures.iter().zip(rows) {
        let failed: Vec<&Row> = r.iter().filter(|x| x.result.is_err()).collect();
        let _ = writeln!(
            h,
            "<h2>{}</h2>\n<p>The paper: {}.</p>\n<p><img src=\"{}.svg\" alt=\"{}\"></p>\n<p>Data: <a href=\"{}.csv\">{}.csv</a> ({} points, {} failed).</p>",
            esc(f.title),
            esc(f.paper),
            f.id,
            esc(f.title),
            f.id,
            f.id,
            r.len(),
            failed.len()
        );
        if let Some(hold) = f.study.hold_interference {
            let _ = writeln!(
                h,
                "<p>gears.shift_circular re-chosen at every point for an interference of {:.3} mm (column <code>shift_circular</code>).</p>",
                hold * 1e3
            );
        }
        if !failed.is_empty() {
            w(&mut h, "<details><summary>failed points</summary><ul>");
            for x in failed.iter().take(20) {
                if let Err(why) = &x.result {
                    let _ = write!(
                        h,
                        "<li>{}: {}</li>",
                        esc(&x.point.values.join(", ")),
                        esc(why)
                    );
                }
            }
            w(&mut h, "</ul></details>\n");
        }
    }
    w(&mut h, "<h2>Drive data</h2>\n<p>Each built-in drive as a complete drive file: every key with its unit and where its value comes from (the paper, a preset choice, a calibration or a documented default).</p>\n");
    for p in presets::PRESETS {
        let text = p.complete_toml().map_err(|e| miette::miette!("{e}"))?;
        let _ = writeln!(
            h,
            "<details><summary>{} — {}</summary><pre>{}</pre></details>",
            p.name,
            esc(p.title),
            esc(&text)
        );
    }
    w(&mut h, "<h2>Calibrations</h2>\n<ul>\n");
    for (k, what) in strainwave::drive::schema::CALIBRATIONS
        .iter()
        .chain(presets::FIT_CALIBRATIONS)
    {
        let _ = writeln!(h, "<li><code>{k}</code>: {}</li>", esc(what));
    }
    let _ = writeln!(
        h,
        "<li><code>gears.shift_circular</code> of the tested drive 1 (figures 2, 5, 7, 8): {}</li>",
        esc(strainwave::study::figures::EFFECTIVE_SHIFT_WHY)
    );
    w(&mut h, "</ul>\n</body></html>\n");
    Ok(h)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_point_is_marked_on_the_page_and_in_the_csv() {
        let figures = paper_figures(Resolution::Quick).unwrap();
        let why = "the loaded drive did not solve at generator angle 1.5000° <here>";
        let rows: Vec<Vec<Row>> = figures
            .iter()
            .enumerate()
            .map(|(i, f)| {
                f.study
                    .points()
                    .into_iter()
                    .enumerate()
                    .map(|(j, point)| Row {
                        point,
                        shift_circular: f64::NAN,
                        interference: f64::NAN,
                        result: Err(if i == 1 && j == 0 { why } else { "not run" }.into()),
                    })
                    .collect()
            })
            .collect();
        let fr: Vec<FigureRows> = figures
            .iter()
            .zip(&rows)
            .map(|(figure, rows)| FigureRows { figure, rows })
            .collect();
        let verdicts = conclusions::evaluate(&fr);
        let html = index_html(&figures, &rows, &verdicts, Resolution::Quick, 1.0).unwrap();
        assert!(html.contains("(1 points, 1 failed)"), "fig3 has one point");
        assert!(html.contains(&esc(why)), "the reason is on the page");
        let csv = studies::csv_text(&figures[1].study, &rows[1]).unwrap();
        let last = csv.lines().nth(1).unwrap();
        assert!(
            last.ends_with(&format!("\"{why}\"")) || last.ends_with(why),
            "{last}"
        );
    }
}
