//! `strainwave efficiency`: η_H (eqs. 1–6), η_mesh (eqs. 7–9) and η = η_H·η_mesh of a
//! drive under one output torque, averaged over the generator angle.

use strainwave::{Model, Options};

use super::analyze::LoadArgs;
use crate::input::{report, DriveArgs};
use crate::output::{provenance, provenance_text, to_json};

/// Arguments of `efficiency`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Output torque M_c, N·m (overrides `load.output_torque_nm`).
    #[arg(long, value_name = "N·m", allow_negative_numbers = true)]
    pub torque: Option<f64>,
    #[command(flatten)]
    pub load: LoadArgs,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// A progress bar on standard error (hidden when it is not a terminal).
pub fn progress(len: u64, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{msg} {bar:30} {pos}/{len} [{elapsed}<{eta}]")
    {
        bar.set_style(style);
    }
    bar.set_message(what.to_string());
    bar
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let input = a.load.input(&a.drive, a.torque)?;
    let drive = input.drive.spec();
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    let model = Model::new(&input.drive).map_err(fail)?;
    let torque = drive.load.output_torque_nm;
    // Each position's state and its friction state; the library tells the count.
    let bar = progress(0, "states (two per generator position)");
    let tick = |total: usize| {
        bar.set_length(total as u64);
        bar.inc(1);
    };
    let e = model
        .efficiency_with(
            torque,
            &Options {
                progress: Some(&tick),
                ..Options::default()
            },
        )
        .map_err(fail)?;
    bar.finish_and_clear();
    let losses = model.loss_data();
    let eta_h = e.ripple(|p| p.eta_generator);
    let eta_m = e.ripple(|p| p.eta_mesh);
    let form = drive.bearing.reduced_radius.name();
    let rho = losses.reduced_radius_m;
    let profile_deg = losses.profile_angle_rad.to_degrees();
    if a.json {
        let mut v = strainwave::json::efficiency(&model, &e);
        v["drive"] = provenance(&input);
        return to_json(&v);
    }
    let mut out = String::new();
    outln!(
        out,
        "strainwave efficiency — {} at M_c = {torque} N·m",
        input.source.name
    );
    outln!(out);
    outln!(
        out,
        "η_H    = {:.4}  (ripple {:.4} … {:.4})",
        e.eta_generator,
        eta_h.0,
        eta_h.1
    );
    outln!(
        out,
        "η_mesh = {:.4}  (ripple {:.4} … {:.4})",
        e.eta_mesh,
        eta_m.0,
        eta_m.1
    );
    outln!(out, "η      = {:.4}", e.eta_total());
    outln!(out);
    outln!(
        out,
        "cam torque: lossless {:.4} N·m (virtual work M_c/|U| = {:.4}, {:+.2} %), bearing loss {:.4}, mesh loss {:.4}, input {:.4} N·m",
        e.driving_torque,
        e.virtual_work_torque,
        100.0 * (e.driving_torque / e.virtual_work_torque - 1.0),
        e.bearing_loss,
        e.mesh_loss,
        e.input_torque()
    );
    outln!(
        out,
        "rolling: ρ = {:.1} / {:.1} mm (inner/outer, {form}), ω_ball/ω_h = {:.3}, k = {:.2e} m³",
        rho.0 * 1e3,
        rho.1 * 1e3,
        losses.ball_speed_ratio,
        losses.rolling_resistance_m3
    );
    outln!(
        out,
        "mesh: f = {}, profile angle {:.2}°; averaged over {} generator positions (ball period {:.2}°, tooth period {:.3}°)",
        drive.mesh.friction_coefficient,
        profile_deg,
        e.positions.len(),
        e.periods.0.to_degrees(),
        e.periods.1.to_degrees()
    );
    outln!(out);
    outln!(out, "{}", provenance_text(&input));
    Ok(out)
}
