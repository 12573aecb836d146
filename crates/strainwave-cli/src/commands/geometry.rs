//! `strainwave geometry`: gear data, ratio, interference and the gap table.

use serde_json::{json, Value};
use strainwave::{DriveGeometry, DriveSpec, GapTable, Gear};

use crate::input::{report, DriveArgs};
use crate::output::{mm, provenance, provenance_text, to_json};

/// Arguments of `geometry`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Generator angle ψ of the gap table, degrees (the interference is always at ψ = 0).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub angle_deg: f64,
    /// List every tooth in the gap table, also those out of mesh.
    #[arg(long)]
    pub all_teeth: bool,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

fn gear_json(g: &Gear, bore: Option<f64>) -> Value {
    let mut v = json!({
        "teeth": g.z,
        "shift": g.shift,
        "pitch_diameter_mm": mm(2.0 * g.pitch_radius),
        "base_diameter_mm": mm(2.0 * g.base_radius),
        "tip_diameter_mm": mm(2.0 * g.tip_radius),
        "root_diameter_mm": mm(2.0 * g.root_radius),
        "form_diameter_mm": mm(2.0 * g.form_radius),
        "tip_land_mm": mm(g.tip_land()),
        "tooth_thickness_at_pitch_mm": mm(g.tooth_thickness(g.pitch_radius)),
    });
    if let (Some(b), Some(o)) = (bore, v.as_object_mut()) {
        o.insert("bore_diameter_mm".into(), json!(mm(b)));
    }
    v
}

fn gap_mm(g: Option<f64>) -> Value {
    g.map_or(Value::Null, |g| json!(mm(g)))
}

fn table_json(t: &GapTable, all: bool) -> Vec<Value> {
    t.teeth
        .iter()
        .filter(|tooth| all || tooth.stations.iter().any(|s| s.iter().any(Option::is_some)))
        .map(|tooth| {
            json!({
                "index": tooth.index,
                "angle_deg": tooth.angle.to_degrees(),
                "stations": t.stations.iter().zip(&tooth.stations).map(|(z, g)| json!({
                    "z_mm": mm(*z),
                    "working_gap_mm": gap_mm(g[0]),
                    "opposite_gap_mm": gap_mm(g[1]),
                })).collect::<Vec<_>>(),
            })
        })
        .collect()
}

/// Name of the flexspline model for output.
pub fn model_name(drive: &DriveSpec) -> &'static str {
    drive.flexspline.model.name()
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let input = a.drive.load()?;
    let drive = input.drive.spec();
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let geo = DriveGeometry::new(drive);
    let unloaded = input.drive.assemble(0.0).map_err(fail)?;
    let inter = unloaded.interference(drive).map_err(fail)?;
    let model = model_name(drive);
    let psi = a.angle_deg.to_radians();
    if !psi.is_finite() {
        return Err(miette::miette!(
            "--angle-deg {} is not a finite angle",
            a.angle_deg
        ));
    }
    let table = if psi == 0.0 {
        inter.table.clone()
    } else {
        unloaded.gaps_at(drive, psi)
    };
    let ratio = input.drive.gear_ratio();
    let bore = 2.0 * geo.bore_radius;

    if a.json {
        return to_json(&json!({
            "gear_ratio": ratio,
            "interference_mm": mm(inter.value),
            "interference_station_mm": mm(inter.station),
            "peak_overlap_mm": mm(inter.peak_overlap),
            "peak_overlap_tooth": inter.peak_tooth,
            "peak_overlap_angle_deg": inter.table.teeth[inter.peak_tooth].angle.to_degrees(),
            "deformation_model": model,
            "w0_mm": mm(drive.w0_m()),
            "flexspline": gear_json(&geo.flexspline, Some(bore)),
            "circular_spline": gear_json(&geo.circular, None),
            "bearing_outer_diameter_mm": mm(geo.bearing_outer_diameter(drive)),
            "gap_table": { "angle_deg": a.angle_deg, "teeth": table_json(&table, a.all_teeth) },
            "drive": provenance(&input),
        }));
    }

    let fs = &geo.flexspline;
    let cs = &geo.circular;
    let mut out = String::new();
    outln!(out, "strainwave geometry — {}", input.source.name);
    outln!(out);
    outln!(out, "{:<28} {:>12} {:>12}", "", "flexspline", "circular");
    let row = |out: &mut String, name: &str, f: f64, c: f64| {
        outln!(out, "{name:<28} {f:>12.4} {c:>12.4}")
    };
    outln!(out, "{:<28} {:>12} {:>12}", "teeth", fs.z, cs.z);
    row(&mut out, "shift coefficient", fs.shift, cs.shift);
    row(
        &mut out,
        "pitch diameter, mm",
        2e3 * fs.pitch_radius,
        2e3 * cs.pitch_radius,
    );
    row(
        &mut out,
        "base diameter, mm",
        2e3 * fs.base_radius,
        2e3 * cs.base_radius,
    );
    row(
        &mut out,
        "tip diameter, mm",
        2e3 * fs.tip_radius,
        2e3 * cs.tip_radius,
    );
    row(
        &mut out,
        "root diameter, mm",
        2e3 * fs.root_radius,
        2e3 * cs.root_radius,
    );
    row(
        &mut out,
        "form diameter, mm",
        2e3 * fs.form_radius,
        2e3 * cs.form_radius,
    );
    row(
        &mut out,
        "tip land, mm",
        1e3 * fs.tip_land(),
        1e3 * cs.tip_land(),
    );
    outln!(out, "{:<28} {:>12.4}", "flexspline bore, mm", bore * 1e3);
    outln!(out);
    outln!(
        out,
        "gear ratio U = {ratio} ({:?} fixed)",
        drive.kinematics.fixed
    );
    outln!(
        out,
        "w0 = {:.4} mm (w0/m = {})",
        drive.w0_m() * 1e3,
        drive.cam.deformation_ratio
    );
    outln!(
        out,
        "interference on the major axis = {:.4} mm ({}; {model} model, at z = {:.1} mm)",
        inter.value * 1e3,
        if inter.value >= 0.0 {
            "overlap"
        } else {
            "negative: backlash"
        },
        inter.station * 1e3
    );
    outln!(
        out,
        "peak overlap anywhere = {:.4} mm (tooth {} at {:.1}° from the major axis)",
        inter.peak_overlap * 1e3,
        inter.peak_tooth,
        inter.table.teeth[inter.peak_tooth].angle.to_degrees()
    );
    outln!(out);
    outln!(out, "gap table at ψ = {}°, mm (negative is overlap; '-' out of mesh; least gap over the axial stations)", a.angle_deg);
    outln!(
        out,
        "{:>5} {:>9} {:>10} {:>10}",
        "tooth",
        "angle°",
        "working",
        "opposite"
    );
    for tooth in &table.teeth {
        let least = |f: usize| {
            tooth
                .stations
                .iter()
                .filter_map(|s| s[f])
                .fold(None, |m: Option<f64>, g| Some(m.map_or(g, |m| m.min(g))))
        };
        let (w, o) = (least(0), least(1));
        if !a.all_teeth && w.is_none() && o.is_none() {
            continue;
        }
        let f = |g: Option<f64>| g.map_or("-".to_string(), |g| format!("{:.4}", g * 1e3));
        outln!(
            out,
            "{:>5} {:>9.2} {:>10} {:>10}",
            tooth.index,
            tooth.angle.to_degrees(),
            f(w),
            f(o)
        );
    }
    outln!(out);
    outln!(out, "{}", provenance_text(&input));
    Ok(out)
}
