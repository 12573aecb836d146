//! `strainwave analyze`: the loaded drive at one generator angle — ball loads, the tooth
//! load map, mesh zones, bore contact, windup and the driving torque against virtual
//! work.

use std::path::{Path, PathBuf};

use serde_json::{json, Value};
use strainwave::{Analysis, Branches, Model};
use strainwave_report::{HeatCell, Plot, Series};

use crate::files::{ensure_dir, write_atomic};
use crate::input::{report, DriveArgs, Input};
use crate::output::{provenance, provenance_text, to_json};

/// The contact solver, as on the command line.
#[derive(Debug, Clone, Copy, clap::ValueEnum)]
pub enum SolverArg {
    /// Primal–dual active set (the default).
    ActiveSet,
    /// The paper's restoring-forces method.
    RestoringForces,
}

/// Load and solver options shared by the loaded-drive commands.
#[derive(Debug, Clone, clap::Args)]
pub struct LoadArgs {
    /// Contact solver (overrides `numerics.solver`).
    #[arg(long, value_enum)]
    pub solver: Option<SolverArg>,
}

impl LoadArgs {
    /// Reads the drive with the command's overrides appended (so they show in the
    /// output's `overrides`).
    pub fn input(&self, drive: &DriveArgs, torque_nm: Option<f64>) -> miette::Result<Input> {
        let mut drive = drive.clone();
        if let Some(t) = torque_nm {
            if !(t.is_finite() && t >= 0.0) {
                return Err(miette::miette!(
                    "--torque {t} must be a finite, non-negative torque in N·m"
                ));
            }
            drive.set.push(format!("load.output_torque_nm={t:?}"));
        }
        if let Some(s) = self.solver {
            let name = match s {
                SolverArg::ActiveSet => "active-set",
                SolverArg::RestoringForces => "restoring-forces",
            };
            drive.set.push(format!("numerics.solver={name}"));
        }
        drive.load()
    }
}

/// Arguments of `analyze`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Output torque M_c, N·m (overrides `load.output_torque_nm`).
    #[arg(long, value_name = "N·m", allow_negative_numbers = true)]
    pub torque: Option<f64>,
    /// Generator angle ψ, degrees.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub angle_deg: f64,
    #[command(flatten)]
    pub load: LoadArgs,
    /// Write SVG plots into this folder (created if needed).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// Also solve warm from ψ − 0.01° and report whether the contact is bistable there:
    /// both equilibria's M_d and total potential (three solves instead of one).
    #[arg(long)]
    pub branches: bool,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The step back in ψ of `--branches`, degrees.
const BRANCH_STEP_DEG: f64 = 0.01;

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    if !a.angle_deg.is_finite() {
        return Err(miette::miette!(
            "--angle-deg {} is not a finite angle",
            a.angle_deg
        ));
    }
    let input = a.load.input(&a.drive, a.torque)?;
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let model = Model::new(&input.drive).map_err(fail)?;
    let torque = input.drive.spec().load.output_torque_nm;
    let st = model.analyze(torque, a.angle_deg).map_err(fail)?;
    let branches = if a.branches {
        Some(
            model
                .branches(torque, a.angle_deg, BRANCH_STEP_DEG)
                .map_err(fail)?,
        )
    } else {
        None
    };
    let branch_json = branches.as_ref().map(|b| {
        let one = |s: &Analysis| {
            json!({"driving_torque_nm": s.driving_torque_nm, "potential_j": s.potential_j, "windup_deg": s.windup_rad.to_degrees(), "strain_energy_j": s.strain_energy_j})
        };
        json!({
            "step_deg": BRANCH_STEP_DEG,
            "bistable": b.bistable,
            "cold": one(&b.cold),
            "warm": one(&b.warm),
            "lower_potential": if b.warm_is_lower { "warm" } else { "cold" },
        })
    });
    let plots = match &a.plot {
        Some(dir) => plot(dir, &model, &st)?,
        None => Vec::new(),
    };
    if a.json {
        return to_json(&json_report(a, &input, &st, branch_json, &plots));
    }
    Ok(text_report(
        a,
        &input,
        torque,
        &st,
        branches.as_ref(),
        &plots,
    ))
}

/// The `--json` report of one analysis.
fn json_report(
    a: &Args,
    input: &Input,
    st: &Analysis,
    branch_json: Option<Value>,
    plots: &[PathBuf],
) -> Value {
    let mut v = strainwave::json::analysis(st, a.angle_deg);
    v["driving_torque_note"] = json!("virtual work holds for the mean over the generator angle; at one angle M_d ripples with the teeth and balls");
    v["branches"] = json!(branch_json);
    v["plots"] = json!(plots
        .iter()
        .map(|p| p.display().to_string())
        .collect::<Vec<_>>());
    v["drive"] = provenance(input);
    v
}

/// The human-readable report of one analysis.
fn text_report(
    a: &Args,
    input: &Input,
    torque: f64,
    st: &Analysis,
    branches: Option<&Branches>,
    plots: &[PathBuf],
) -> String {
    let sol = &st.solver;
    let deg = |x: f64| x.to_degrees();
    let mut out = String::new();
    outln!(
        out,
        "strainwave analyze — {} at M_c = {torque} N·m, ψ = {}°",
        input.source.name,
        a.angle_deg
    );
    outln!(out);
    let relative = match st.virtual_work_error() {
        Some(e) => format!("{:+.2} % at this angle; ", 100.0 * e),
        None => String::new(),
    };
    outln!(
        out,
        "driving torque M_d = {:.4} N·m (of which rolling traction {:+.4}); virtual work M_c/|U| = {:.4} N·m ({relative}the balance holds for the mean over ψ)",
        st.driving_torque_nm,
        st.traction_torque_nm,
        st.virtual_work_torque_nm,
    );
    outln!(
        out,
        "windup of the output against the circular spline = {:.5}° (rim {:.5}°)",
        deg(st.windup_rad),
        deg(st.rim_windup_rad)
    );
    let pmax = st.balls.iter().fold(0.0f64, |m, b| m.max(b.load_n));
    outln!(
        out,
        "balls: {} of {} loaded, largest {:.1} N; teeth: {} flanks loaded, total {:.0} N",
        st.balls.iter().filter(|b| b.load_n > 0.0).count(),
        st.balls.len(),
        pmax,
        st.teeth.len(),
        st.total_tooth_force_n
    );
    let zones: Vec<String> = st
        .contact_zones_rad
        .iter()
        .map(|(s, e)| format!("{:.1}° to {:.1}°", deg(*s), deg(*e)))
        .collect();
    outln!(
        out,
        "mesh zones (tooth angles from the major axis): {}",
        zones.join(", ")
    );
    outln!(
        out,
        "solver: {}, {} linearisation rounds ({} on half the nodes by the half turn; harmonics resolved: {}), {} contact-set iterations (gap error {:.2e} µm), residual {:.1e}",
        sol.method,
        sol.linearisation_rounds,
        sol.halved_rounds,
        sol.harmonics_resolved,
        sol.contact_set_iterations,
        sol.linearisation_error_m * 1e6,
        sol.residual
    );
    if let Some(b) = branches {
        let line = |s: &Analysis| {
            format!(
                "M_d = {:.4} N·m, total potential Π = E − M_c θ = {:.6} J",
                s.driving_torque_nm, s.potential_j
            )
        };
        if b.bistable {
            let lower = if b.warm_is_lower { "warm" } else { "cold" };
            outln!(
                out,
                "BISTABLE at this angle: cold start {}; warm from ψ − {BRANCH_STEP_DEG}° {}; the {lower} branch has the lower potential",
                line(&b.cold),
                line(&b.warm)
            );
        } else {
            outln!(
                out,
                "one equilibrium: cold and warm from ψ − {BRANCH_STEP_DEG}° agree ({})",
                line(&b.cold)
            );
        }
    }
    outln!(out);
    let ball_angles: Vec<f64> = st.balls.iter().map(|b| b.angle_rad).collect();
    let ball_loads: Vec<f64> = st.balls.iter().map(|b| b.load_n).collect();
    let ball_deflections: Vec<f64> = st.balls.iter().map(|b| b.deflection_m).collect();
    crate::plots::ball_table(&mut out, &ball_angles, &ball_loads, &ball_deflections);
    outln!(out);
    outln!(
        out,
        "most loaded flanks (line load q at the face nodes, N/mm):"
    );
    let mut heavy: Vec<_> = st.teeth.iter().collect();
    heavy.sort_by(|a, b| b.force_n.total_cmp(&a.force_n));
    for t in heavy.iter().take(8) {
        let q: Vec<String> = t
            .load_n_per_m
            .iter()
            .map(|q| format!("{:6.1}", q * 1e-3))
            .collect();
        outln!(
            out,
            "tooth {:>3} ({:>7.2}°, {:<8}) {:>8.1} N: {}",
            t.index,
            deg(t.angle_rad),
            t.flank,
            t.force_n,
            q.join(" ")
        );
    }
    for p in plots {
        outln!(out, "wrote {}", p.display());
    }
    outln!(out);
    outln!(out, "{}", provenance_text(input));
    out
}

/// Writes the analyze plots; returns their paths.
fn plot(dir: &Path, model: &Model, st: &Analysis) -> miette::Result<Vec<PathBuf>> {
    ensure_dir(dir)?;
    let draw = |e: strainwave_report::PlotError| miette::miette!("{e}");
    let ball_angles: Vec<f64> = st.balls.iter().map(|b| b.angle_rad).collect();
    let ball_loads: Vec<f64> = st.balls.iter().map(|b| b.load_n).collect();
    let svg_balls = crate::plots::ball_loads_svg(
        &format!("Ball loads, M_c = {} N·m", st.torque_nm),
        &ball_angles,
        &ball_loads,
    )?;

    // Tooth load map: one column per loaded flank (working above, opposite below the
    // middle line would hide overlaps, so the flanks are summed per tooth), one row per
    // face node.
    let pitch = model.tooth_pitch_rad().to_degrees();
    let b = model.drive().spec().flexspline.face_width_mm;
    let nz = model.face_nodes_m().len();
    let dz = b / (nz - 1).max(1) as f64;
    let mut cells = Vec::new();
    for t in &st.teeth {
        let a = t.angle_rad.to_degrees();
        for (&z, &q) in t.z_m.iter().zip(&t.load_n_per_m) {
            let zm = z * 1e3;
            cells.push(HeatCell {
                x: (a - pitch / 2.0, a + pitch / 2.0),
                y: ((zm - dz / 2.0).max(0.0), (zm + dz / 2.0).min(b)),
                value: q * 1e-3,
            });
        }
    }
    let svg_map = Plot::new(
        "Tooth line load q over tooth angle and face width",
        "tooth angle from the major axis, deg",
        "z from the front face, mm",
    )
    .heat_svg(&cells, "q, N/mm")
    .map_err(draw)?;

    let field = model.deflection(st).map_err(|e| miette::miette!("{e}"))?;
    let r = model.mid_radius_m();
    let wmax = model.drive().spec().w0_m().max(1e-9);
    let k = 0.1 * r / wmax;
    let ring = |z: f64| -> Vec<(f64, f64)> {
        (0..=720)
            .map(|i| {
                let p = std::f64::consts::TAU * i as f64 / 720.0;
                let rr = (r + k * field.radial_m(p, z)) * 1e3;
                (rr * p.cos(), rr * p.sin())
            })
            .collect()
    };
    let circle: Vec<(f64, f64)> = (0..=720)
        .map(|i| {
            let p = std::f64::consts::TAU * i as f64 / 720.0;
            (r * 1e3 * p.cos(), r * 1e3 * p.sin())
        })
        .collect();
    let mut series = vec![Series::line("undeformed mid-surface", circle)];
    for z in [0.0, model.ball_plane_m(), b * 1e-3] {
        series.push(Series::line(format!("z = {:.1} mm", z * 1e3), ring(z)));
    }
    let svg_def = Plot::new(
        format!("Deformed flexspline under load (radial deviations × {k:.0})"),
        "x, mm",
        "y, mm",
    )
    .equal()
    .svg(&series)
    .map_err(draw)?;
    let bore_angles: Vec<f64> = st.bore.iter().map(|b| b.angle_rad).collect();
    let bore_pressure: Vec<f64> = st.bore.iter().map(|b| b.pressure_n_per_m).collect();
    let svg_bore = crate::plots::bore_pressure_svg(&bore_angles, &bore_pressure)?;
    Ok(vec![
        write_atomic(&dir.join("ball-loads.svg"), svg_balls.as_bytes())?,
        write_atomic(&dir.join("tooth-load-map.svg"), svg_map.as_bytes())?,
        write_atomic(&dir.join("deformed.svg"), svg_def.as_bytes())?,
        write_atomic(&dir.join("bore-pressure.svg"), svg_bore.as_bytes())?,
    ])
}
