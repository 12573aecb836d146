//! `strainwave deform`: the assembled drive with no torque — flexspline displacements,
//! ball loads, bore pressure and lift-off, interference.

use std::path::PathBuf;

use serde_json::{json, Value};
use strainwave::{DisplacementField, Unloaded};
use strainwave_report::{Plot, Series};

use crate::files::{ensure_dir, write_atomic};
use crate::input::{report, DriveArgs, Input};
use crate::output::{mm, provenance, provenance_text, to_json};

/// Arguments of `deform`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Cage angle: angle of ball 0 from the major axis, degrees.
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub cage_angle_deg: f64,
    /// Angular step of the sampled output, degrees.
    #[arg(long, default_value_t = 5.0)]
    pub step_deg: f64,
    /// Write SVG plots into this folder (created if needed).
    #[arg(long, value_name = "DIR")]
    pub plot: Option<PathBuf>,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Contiguous angular ranges where `flags` is true, as (start, end) degrees, over a
/// periodic grid of `angles` (radians).
fn zones(angles: &[f64], flags: &[bool]) -> Vec<(f64, f64)> {
    let n = flags.len();
    if n == 0 || flags.iter().all(|&f| f) {
        return if n == 0 { vec![] } else { vec![(0.0, 360.0)] };
    }
    let start = (0..n).find(|&i| !flags[i]).unwrap_or(0);
    let mut out = Vec::new();
    let mut open: Option<usize> = None;
    for k in 1..=n {
        let i = (start + k) % n;
        match (flags[i], open) {
            (true, None) => open = Some(i),
            (false, Some(s)) => {
                let prev = (i + n - 1) % n;
                out.push((angles[s].to_degrees(), angles[prev].to_degrees()));
                open = None;
            }
            _ => {}
        }
    }
    out
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    if !(a.step_deg.is_finite() && a.step_deg > 0.0 && a.step_deg <= 90.0) {
        return Err(miette::miette!(
            "--step-deg {} must lie in (0, 90]",
            a.step_deg
        ));
    }
    if !a.cage_angle_deg.is_finite() {
        return Err(miette::miette!(
            "--cage-angle-deg {} is not a finite angle",
            a.cage_angle_deg
        ));
    }
    let input = a.drive.load()?;
    let drive = input.drive.spec();
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let u = input.drive.assemble(a.cage_angle_deg).map_err(fail)?;
    let inter = u.interference(drive).map_err(fail)?;
    let field = u.model.field(&u.state);
    let st = &u.state;

    let steps = (360.0 / a.step_deg).round().max(4.0) as usize;
    let angles: Vec<f64> = (0..steps)
        .map(|i| std::f64::consts::TAU * i as f64 / steps as f64)
        .collect();
    let mut zs = input.drive.axial_stations_m();
    zs.push(u.model.flexspline.ball_plane);
    zs.sort_by(f64::total_cmp);
    zs.dedup_by(|x, y| (*x - *y).abs() < 1e-9);

    let cam: Vec<Value> = angles
        .iter()
        .map(|&p| json!({"angle_deg": p.to_degrees(), "radial_deviation_mm": mm(st.cam_amplitude * u.model.cam.value(p))}))
        .collect();
    let sections: Vec<Value> = zs
        .iter()
        .map(|&z| {
            let samples: Vec<Value> = angles
                .iter()
                .map(|&p| {
                    let d = field.at(p, z);
                    json!({"angle_deg": p.to_degrees(), "w_mm": mm(d.w), "v_mm": mm(d.v), "u_mm": mm(d.u), "rotation_mrad": d.rotation * 1e3})
                })
                .collect();
            json!({"z_mm": mm(z), "samples": samples})
        })
        .collect();
    let balls: Vec<Value> = st
        .ball_angles
        .iter()
        .zip(&st.ball_loads)
        .zip(&st.ball_approach)
        .map(|((t, p), d)| json!({"angle_deg": t.to_degrees().rem_euclid(360.0), "load_n": p, "deflection_um": d * 1e6}))
        .collect();
    let pressure = u.model.bore_pressure(st);
    let hat_angles = u.model.hat_angles();
    let bore: Vec<Value> = hat_angles
        .iter()
        .zip(&pressure)
        .map(|(t, p)| json!({"angle_deg": t.to_degrees(), "pressure_n_per_mm": p * 1e-3}))
        .collect();
    let lift: Vec<bool> = pressure.iter().map(|&f| f <= 0.0).collect();
    let lift_off = zones(&hat_angles, &lift);
    // Per row across the bearing width: where that row of the bore lifts off.
    let rows = u.model.rows;
    let row_contact: Vec<Value> = u
        .model
        .flexspline
        .rows
        .iter()
        .enumerate()
        .map(|(l, row)| {
            let lift: Vec<bool> = st
                .hat_forces
                .iter()
                .skip(l)
                .step_by(rows)
                .map(|&f| f <= 0.0)
                .collect();
            let z = row.quadrature.iter().map(|&(z, w)| z * w).sum::<f64>();
            json!({
                "z_mm": mm(z),
                "lift_off_deg": zones(&hat_angles, &lift).iter().map(|(s, e)| json!([s, e])).collect::<Vec<_>>(),
            })
        })
        .collect();
    let sol = &st.solution;
    let solver = json!({
        "method": sol.method.name(),
        "iterations": sol.iterations,
        "newton_iterations": sol.newton_iterations,
        "residual": sol.residual,
        "cam_sizing_iterations": st.sizing_iterations,
    });

    let plots = match &a.plot {
        Some(dir) => plot(dir, &u, &angles, &zs)?,
        None => Vec::new(),
    };

    if a.json {
        return to_json(&json!({
            "deformation_model": super::geometry::model_name(drive),
            "w0_mm": mm(drive.w0_m()),
            "cam_amplitude_mm": mm(st.cam_amplitude),
            "cage_angle_deg": a.cage_angle_deg,
            "cam_profile": cam,
            "sections": sections,
            "balls": balls,
            "bore_contact": bore,
            "lift_off_deg": lift_off.iter().map(|(s, e)| json!([s, e])).collect::<Vec<_>>(),
            "bore_rows": row_contact,
            "outer_ring_translation_um": [st.ring_translation[0] * 1e6, st.ring_translation[1] * 1e6],
            "interference_mm": mm(inter.value),
            "peak_overlap_mm": mm(inter.peak_overlap),
            "solver": solver,
            "plots": plots.iter().map(|p| p.display().to_string()).collect::<Vec<_>>(),
            "drive": provenance(&input),
        }));
    }

    Ok(text_report(
        &input,
        &u,
        &lift_off,
        (inter.value, inter.peak_overlap),
        &plots,
    ))
}

/// The human-readable report of the assembled drive: `lift_off` the bore's lift-off
/// zones, `interference` (on the major axis, peak overlap), m.
fn text_report(
    input: &Input,
    u: &Unloaded,
    lift_off: &[(f64, f64)],
    interference: (f64, f64),
    plots: &[PathBuf],
) -> String {
    let drive = input.drive.spec();
    let st = &u.state;
    let field = u.model.field(st);
    let sol = &st.solution;
    let mut out = String::new();
    outln!(
        out,
        "strainwave deform — {} ({} model, no torque)",
        input.source.name,
        super::geometry::model_name(drive)
    );
    outln!(out);
    outln!(
        out,
        "w0 = {:.4} mm in the ball plane z = {:.1} mm; cam amplitude = {:.4} mm",
        drive.w0_m() * 1e3,
        u.model.flexspline.ball_plane * 1e3,
        st.cam_amplitude * 1e3
    );
    let loaded = st.ball_loads.iter().filter(|&&p| p > 0.0).count();
    let pmax = st.ball_loads.iter().fold(0.0f64, |m, &p| m.max(p));
    outln!(
        out,
        "balls: {loaded} of {} loaded, largest load {:.1} N",
        st.ball_loads.len(),
        pmax
    );
    let zones_text: Vec<String> = lift_off
        .iter()
        .map(|(s, e)| format!("{s:.1}°–{e:.1}°"))
        .collect();
    outln!(
        out,
        "outer ring lifts off the bore at hats {}",
        if zones_text.is_empty() {
            "nowhere".to_string()
        } else {
            zones_text.join(", ")
        }
    );
    outln!(
        out,
        "interference on the major axis = {:.4} mm (peak overlap {:.4} mm)",
        interference.0 * 1e3,
        interference.1 * 1e3
    );
    outln!(
        out,
        "solver: {}, {} contact iterations, {} Newton steps, residual {:.1e}; cam sizing {} solves",
        sol.method.name(),
        sol.iterations,
        sol.newton_iterations,
        sol.residual,
        st.sizing_iterations
    );
    outln!(out);
    crate::plots::ball_table(&mut out, &st.ball_angles, &st.ball_loads, &st.ball_approach);
    outln!(out);
    outln!(
        out,
        "flexspline mid-surface, mm: w (v, u) at z = front face, ball plane, back face"
    );
    outln!(
        out,
        "{:>6} {:>26} {:>26} {:>26}",
        "φ°",
        "z = 0",
        format!("z = {:.1}", u.model.flexspline.ball_plane * 1e3),
        format!("z = {:.1}", drive.flexspline.face_width_mm)
    );
    let z3 = [
        0.0,
        u.model.flexspline.ball_plane,
        drive.flexspline.face_width_mm * 1e-3,
    ];
    for deg in [0.0f64, 15.0, 30.0, 45.0, 60.0, 75.0, 90.0] {
        let cells: Vec<String> = z3
            .iter()
            .map(|&z| {
                let d = field.at(deg.to_radians(), z);
                format!("{:8.4} ({:7.4}, {:7.4})", d.w * 1e3, d.v * 1e3, d.u * 1e3)
            })
            .collect();
        outln!(
            out,
            "{:>6.0} {:>26} {:>26} {:>26}",
            deg,
            cells[0],
            cells[1],
            cells[2]
        );
    }
    for p in plots {
        outln!(out, "wrote {}", p.display());
    }
    outln!(out);
    outln!(out, "{}", provenance_text(input));
    out
}

/// Writes the deform plots; returns their paths.
fn plot(
    dir: &std::path::Path,
    u: &Unloaded,
    angles: &[f64],
    zs: &[f64],
) -> miette::Result<Vec<PathBuf>> {
    ensure_dir(dir)?;
    let st = &u.state;
    let field = u.model.field(st);
    let r = u.geometry.mid_radius;
    // Exaggerate so the largest deviation shows as a tenth of the radius.
    let k = 0.1 * r / st.cam_amplitude.max(1e-9);
    let fine: Vec<f64> = (0..=720)
        .map(|i| std::f64::consts::TAU * i as f64 / 720.0)
        .collect();
    let ring = |dev: &dyn Fn(f64) -> f64, base: f64| -> Vec<(f64, f64)> {
        fine.iter()
            .map(|&p| {
                (
                    (base + k * dev(p)) * 1e3 * p.cos(),
                    (base + k * dev(p)) * 1e3 * p.sin(),
                )
            })
            .collect()
    };
    let cam_base = u.model.outer_race_radius - u.model.ball_diameter;
    let mut series = vec![
        Series::line("undeformed mid-surface", ring(&|_| 0.0, r)),
        Series::line(
            "inner race on the cam",
            ring(&|p| st.cam_amplitude * u.model.cam.value(p), cam_base),
        ),
    ];
    for &z in [zs[0], u.model.flexspline.ball_plane, zs[zs.len() - 1]].iter() {
        series.push(Series::line(
            format!("flexspline, z = {:.1} mm", z * 1e3),
            ring(&|p| field.at(p, z).w, r),
        ));
    }
    let title = format!("Deformed flexspline over the cam (radial deviations × {k:.0})");
    let svg1 = Plot::new(title, "x, mm", "y, mm")
        .equal()
        .svg(&series)
        .map_err(|e| miette::miette!("{e}"))?;
    let svg2 = crate::plots::ball_loads_svg(
        "Ball loads around the bearing",
        &st.ball_angles,
        &st.ball_loads,
    )?;
    let svg3 = crate::plots::bore_pressure_svg(&u.model.hat_angles(), &u.model.bore_pressure(st))?;
    let _ = angles;
    Ok(vec![
        write_atomic(&dir.join("deformed.svg"), svg1.as_bytes())?,
        write_atomic(&dir.join("ball-loads.svg"), svg2.as_bytes())?,
        write_atomic(&dir.join("bore-pressure.svg"), svg3.as_bytes())?,
    ])
}
