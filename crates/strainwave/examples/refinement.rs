//! Mesh refinement of the assembled, unloaded paper drive 1 (docs/model.md §9: "results
//! converge as harmonics and elements are refined (show the table)").
//!
//! Each resolution knob of `[numerics]` is varied with the others at their defaults;
//! the tables give the cam amplitude, the largest ball load, the number of loaded
//! balls, the interference of the rigid teeth, the radial displacement w at
//! (φ = 0, z = 0) and the solver's iteration counts. A last table compares the
//! paper's restoring-forces solver with the default active set, and a cost section
//! times model construction, compliance assembly and the contact solve of each row
//! (median of a few wall-clock runs: indicative only; the divan benchmark
//! `benches/assembled.rs` is the measurement).
//!
//! Run: `cargo run --release -p strainwave --example refinement`; the output is
//! Markdown (docs/refinement.md holds a copy).

use std::time::{Duration, Instant};

use strainwave::analysis::generator::{GeneratorModel, GeneratorState};
use strainwave::geometry::DriveGeometry;
use strainwave::mesh::interference::interference_in;
use strainwave::mesh::DisplacementField;

/// Results of one assembled-drive solve.
struct Row {
    label: String,
    /// Cam amplitude, mm.
    cam: f64,
    /// Largest ball load, N.
    max_ball: f64,
    /// Balls with a load > 0.
    loaded: usize,
    /// Interference, mm.
    interference: f64,
    /// w at (φ = 0, z = 0), mm.
    w_front: f64,
    /// Cam-sizing iterations (contact solves).
    sizing: usize,
    /// Outer (contact-state) iterations of the last, warm-started contact solve.
    outer_last: usize,
    /// Outer iterations of a cold contact solve at the final cam amplitude (or why it
    /// failed).
    outer_cold: Result<usize, String>,
    /// Contact nodes (balls + bore hats).
    nodes: usize,
    /// Time of `GeneratorModel::new`.
    t_model: Duration,
    /// Time of `GeneratorModel::solve`.
    t_solve: Duration,
    /// Time of one compliance assembly (`GeneratorModel::problem`).
    t_assembly: Duration,
    /// Time of one cold contact solve at the final amplitude.
    t_cold: Option<Duration>,
    /// Estimated time of the ball-plane evaluations of the cam sizing.
    t_sizing_eval: Duration,
    /// Time of the interference.
    t_interference: Duration,
}

fn load(sets: &[String]) -> Result<strainwave::drive::DriveSpec, strainwave::Error> {
    Ok(strainwave::presets::find("paper-1")?.load(sets)?.drive)
}

fn solve(sets: &[String]) -> Result<(GeneratorModel, GeneratorState), strainwave::Error> {
    let d = load(sets)?;
    let geo = DriveGeometry::new(&d);
    let model = GeneratorModel::new(&d, &geo)?;
    let state = model.solve(0.0)?;
    Ok((model, state))
}

/// Repetitions of each timed section (the median is reported).
const REPEAT: usize = 5;

/// Runs `f` `REPEAT` times; its last value and the median time.
fn timed<T>(
    mut f: impl FnMut() -> Result<T, strainwave::Error>,
) -> Result<(T, Duration), strainwave::Error> {
    let mut times = Vec::with_capacity(REPEAT);
    let mut last = None;
    for _ in 0..REPEAT {
        let t = Instant::now();
        let v = f()?;
        times.push(t.elapsed());
        last = Some(v);
    }
    times.sort();
    Ok((last.expect("REPEAT > 0"), times[REPEAT / 2]))
}

fn run(label: &str, sets: &[String]) -> Result<Row, String> {
    let stage = |what: &'static str| move |e: strainwave::Error| format!("{what}: {e}");
    let d = load(sets).map_err(stage("drive"))?;
    let geo = DriveGeometry::new(&d);
    let (model, t_model) =
        timed(|| GeneratorModel::new(&d, &geo)).map_err(stage("GeneratorModel::new"))?;
    let (state, t_solve) = timed(|| model.solve(0.0)).map_err(stage("GeneratorModel::solve"))?;
    let field = model.field(&state);
    let (interference, t_interference) =
        timed(|| interference_in(&d, &geo, &field)).map_err(stage("interference"))?;
    let w_front = field.at(0.0, 0.0).w;
    // The sections of the solve, timed on their own.
    let (problem, t_assembly) =
        timed(|| Ok(model.problem(state.cam_amplitude, 0.0))).map_err(stage("problem"))?;
    let (outer_cold, t_cold) = match timed(|| problem.solve(&model.options)) {
        Ok((cold, t)) => (Ok(cold.iterations), Some(t)),
        Err(e) => (Err(e.to_string()), None),
    };
    // The cam sizing evaluates w in the ball plane at 720 + 80 angles per contact
    // solve; the same number of field evaluations, as an estimate of its cost.
    let zb = model.flexspline.ball_plane;
    let (_, t_eval) = timed(|| {
        let mut acc = 0.0;
        for i in 0..800 {
            acc += field.at(i as f64 * 1e-3, zb).w;
        }
        Ok(std::hint::black_box(acc))
    })
    .map_err(stage("field"))?;
    let t_sizing_eval = t_eval * state.sizing_iterations as u32;
    Ok(Row {
        label: label.to_string(),
        cam: state.cam_amplitude * 1e3,
        max_ball: state.ball_loads.iter().fold(0.0f64, |a, &b| a.max(b)),
        loaded: state.ball_loads.iter().filter(|&&p| p > 0.0).count(),
        interference: interference.value * 1e3,
        w_front: w_front * 1e3,
        sizing: state.sizing_iterations,
        outer_last: state.solution.iterations,
        outer_cold,
        nodes: problem.len(),
        t_model,
        t_solve,
        t_assembly,
        t_cold,
        t_sizing_eval,
        t_interference,
    })
}

fn ms(d: Duration) -> String {
    format!("{:.1}", d.as_secs_f64() * 1e3)
}

type Rows = Vec<(String, Result<Row, String>)>;

fn table(title: &str, knob: &str, rows: &Rows) {
    println!("### {title}\n");
    println!(
        "| {knob} | cam amplitude (mm) | max ball load (N) | loaded balls | interference (mm) | w(0, 0) (mm) | sizing it. | contact it. (last, warm) | contact it. (cold) |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (label, r) in rows {
        match r {
            Ok(r) => println!(
                "| {} | {:.6} | {:.3} | {} | {:.6} | {:.6} | {} | {} | {} |",
                r.label,
                r.cam,
                r.max_ball,
                r.loaded,
                r.interference,
                r.w_front,
                r.sizing,
                r.outer_last,
                r.outer_cold
                    .as_ref()
                    .map_or("fails".to_string(), |n| n.to_string())
            ),
            Err(e) => println!("| {label} | error: {e} | | | | | | | |"),
        }
    }
    let failures: Vec<String> = rows
        .iter()
        .filter_map(|(label, r)| match r.as_ref().map(|r| &r.outer_cold) {
            Ok(Err(e)) => Some(format!("- {label}: the cold contact solve fails: {e}")),
            _ => None,
        })
        .collect();
    if !failures.is_empty() {
        println!("\n{}", failures.join("\n"));
    }
    // Each quantity against the finest row.
    let ok: Vec<&Row> = rows.iter().filter_map(|(_, r)| r.as_ref().ok()).collect();
    if let Some(fine) = ok.last() {
        println!(
            "\nDifference from the finest row ({knob} = {}), relative:\n",
            fine.label
        );
        println!(
            "| {knob} | cam amplitude | max ball load | interference | w(0, 0) |\n|---:|---:|---:|---:|---:|"
        );
        let rel = |a: f64, b: f64| {
            if b == 0.0 {
                f64::NAN
            } else {
                (a - b) / b.abs()
            }
        };
        for r in &ok[..ok.len() - 1] {
            println!(
                "| {} | {:+.2e} | {:+.2e} | {:+.2e} | {:+.2e} |",
                r.label,
                rel(r.cam, fine.cam),
                rel(r.max_ball, fine.max_ball),
                rel(r.interference, fine.interference),
                rel(r.w_front, fine.w_front)
            );
        }
    }
    println!();
}

fn cost(title: &str, knob: &str, rows: &Rows) {
    println!("### {title}\n");
    println!(
        "| {knob} | nodes | model (ms) | solve (ms) | assembly (ms) | cold contact solve (ms) | sizing evaluations, est. (ms) | interference (ms) |"
    );
    println!("|---:|---:|---:|---:|---:|---:|---:|---:|");
    for r in rows.iter().filter_map(|(_, r)| r.as_ref().ok()) {
        println!(
            "| {} | {} | {} | {} | {} | {} | {} | {} |",
            r.label,
            r.nodes,
            ms(r.t_model),
            ms(r.t_solve),
            ms(r.t_assembly),
            r.t_cold.map_or("fails".to_string(), ms),
            ms(r.t_sizing_eval),
            ms(r.t_interference)
        );
    }
    println!();
}

fn sweep(base: &[&str], key: &str, values: &[u32]) -> Rows {
    values
        .iter()
        .map(|v| {
            let mut sets: Vec<String> = base.iter().map(|s| s.to_string()).collect();
            sets.push(format!("numerics.{key}={v}"));
            (v.to_string(), run(&v.to_string(), &sets))
        })
        .collect()
}

fn main() -> Result<(), strainwave::Error> {
    let start = Instant::now();
    let knobs: [(&str, &str, &[u32]); 4] = [
        ("harmonics", "Fourier harmonics", &[48, 64, 128, 256]),
        (
            "axial_elements",
            "Hermite elements per axial segment",
            &[4, 8, 16, 32, 64],
        ),
        ("bore_hats", "bore-pressure hats", &[48, 96, 192, 384]),
        (
            "shell_harmonics",
            "harmonics solved as a shell",
            &[8, 12, 16, 24, 32],
        ),
    ];
    let d = load(&[])?;
    println!(
        "## Refinement of the assembled drive: paper-1, unloaded, cage angle 0\n\n\
         Defaults: harmonics {}, axial_elements {}, bore_hats {}, shell_harmonics {}, \
         solver {:?}, tolerance {:e}; each table varies one knob.\n",
        d.numerics.harmonics,
        d.numerics.axial_elements,
        d.numerics.bore_hats,
        d.numerics.shell_harmonics,
        d.numerics.solver,
        d.numerics.tolerance
    );
    let results: Vec<_> = knobs
        .iter()
        .map(|(key, _, values)| sweep(&[], key, values))
        .collect();
    for ((key, what, _), rows) in knobs.iter().zip(&results) {
        table(&format!("`numerics.{key}` ({what})"), key, rows);
    }

    // The bore hats again with twice the harmonics, and the finest hats under the
    // other solver and more harmonics.
    let hats_fine = sweep(
        &["numerics.harmonics=256"],
        "bore_hats",
        &[48, 96, 192, 384],
    );
    table(
        "`numerics.bore_hats` with `numerics.harmonics = 256`",
        "bore_hats",
        &hats_fine,
    );
    let cases: [(&str, &[&str]); 4] = [
        ("active-set, harmonics 128", &[]),
        (
            "restoring-forces, harmonics 128",
            &["numerics.solver=restoring-forces"],
        ),
        ("active-set, harmonics 192", &["numerics.harmonics=192"]),
        ("active-set, harmonics 256", &["numerics.harmonics=256"]),
    ];
    let hats384: Rows = cases
        .iter()
        .map(|(label, base)| {
            let mut sets: Vec<String> = base.iter().map(|s| s.to_string()).collect();
            sets.push("numerics.bore_hats=384".into());
            (label.to_string(), run(label, &sets))
        })
        .collect();
    table(
        "`numerics.bore_hats = 384`: solver and harmonics",
        "case",
        &hats384,
    );

    // The two solvers at the defaults.
    println!("### Restoring forces against the active set (defaults)\n");
    let rf = ["numerics.solver=restoring-forces".to_string()];
    let ((ma, a), ta) = timed(|| solve(&[]))?;
    let ((mb, b), tb) = timed(|| solve(&rf))?;
    let cold_a = ma.problem(a.cam_amplitude, 0.0).solve(&ma.options)?;
    let cold_b = mb.problem(b.cam_amplitude, 0.0).solve(&mb.options)?;
    let max_abs = |v: &[f64]| v.iter().fold(0.0f64, |m, &x| m.max(x.abs()));
    let max_diff = |x: &[f64], y: &[f64]| {
        x.iter()
            .zip(y)
            .fold(0.0f64, |m, (p, q)| m.max((p - q).abs()))
    };
    let largest = max_abs(&a.ball_loads).max(max_abs(&a.hat_forces));
    println!(
        "| solver | cam amplitude (mm) | max ball load (N) | max hat force (N) | sizing it. | contact it. (last, warm) | contact it. (cold) | Newton it. (cold) | model + solve (ms) |"
    );
    println!("|---|---:|---:|---:|---:|---:|---:|---:|---:|");
    for (name, s, cold, t) in [
        ("active-set", &a, &cold_a, ta),
        ("restoring-forces", &b, &cold_b, tb),
    ] {
        println!(
            "| {name} | {:.9} | {:.6} | {:.6} | {} | {} | {} | {} | {} |",
            s.cam_amplitude * 1e3,
            max_abs(&s.ball_loads),
            max_abs(&s.hat_forces),
            s.sizing_iterations,
            s.solution.iterations,
            cold.iterations,
            cold.newton_iterations,
            ms(t)
        );
    }
    println!(
        "\n| largest difference, relative to the largest load ({:.3} N) | value |\n|---|---:|",
        largest
    );
    println!(
        "| ball loads | {:.2e} |",
        max_diff(&a.ball_loads, &b.ball_loads) / largest
    );
    println!(
        "| hat forces | {:.2e} |",
        max_diff(&a.hat_forces, &b.hat_forces) / largest
    );
    println!(
        "| cam amplitude (relative to itself) | {:.2e} |",
        (a.cam_amplitude - b.cam_amplitude).abs() / a.cam_amplitude
    );
    let contact = |s: &GeneratorState| -> (Vec<bool>, Vec<bool>) {
        (
            s.ball_loads.iter().map(|&p| p > 0.0).collect(),
            s.hat_forces.iter().map(|&f| f > 0.0).collect(),
        )
    };
    let (ca, cb) = (contact(&a), contact(&b));
    println!(
        "| nodes whose contact state differs | {} |\n",
        ca.0.iter().zip(&cb.0).filter(|(x, y)| x != y).count()
            + ca.1.iter().zip(&cb.1).filter(|(x, y)| x != y).count()
    );

    println!("## Cost of each row (median of {REPEAT} wall-clock runs, release build)\n");
    println!(
        "`solve` is `GeneratorModel::solve` (one compliance assembly, then the cam-sizing \
         loop of warm-started contact solves); `assembly` and `cold contact solve` time \
         `GeneratorModel::problem` and one `Problem::solve` from scratch at the final cam \
         amplitude on their own; `sizing evaluations` estimates the cam sizing's search \
         for the largest w in the ball plane (800 field evaluations per contact solve).\n"
    );
    for ((key, what, _), rows) in knobs.iter().zip(&results) {
        cost(&format!("`numerics.{key}` ({what})"), key, rows);
    }
    cost(
        "`numerics.bore_hats` with `numerics.harmonics = 256`",
        "bore_hats",
        &hats_fine,
    );
    cost("`numerics.bore_hats = 384`", "case", &hats384);
    println!("Total run time: {:.1} s", start.elapsed().as_secs_f64());
    Ok(())
}
