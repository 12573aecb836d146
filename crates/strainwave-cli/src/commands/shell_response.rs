//! `strainwave shell-response`: the flexspline alone under a radial patch load at both
//! major axes, the case the CalculiX check compares with (docs/validation-shell.md).

use serde_json::json;
use strainwave::{PatchLoad, PatchOver};

use crate::input::{report, DriveArgs};
use crate::output::{mm, provenance, provenance_text, to_json};

/// Where the load acts along the axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Over {
    /// A pressure over the whole face width.
    Face,
    /// A line load along the open end.
    FrontEdge,
}

/// The ball plane's radial condition.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum BallPlane {
    /// Radial displacement zero all round at the ball plane (rotation free).
    Held,
    /// Nothing holds it.
    Free,
}

/// Arguments of `shell-response`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    pub drive: DriveArgs,
    /// Force per wave, radially inward, N.
    #[arg(long)]
    pub load_n: f64,
    /// Half-angle of each loaded patch about a major axis, degrees.
    #[arg(long)]
    pub arc_deg: f64,
    /// Over the whole face width, or as a line at the open end.
    #[arg(long, value_enum, default_value_t = Over::Face)]
    pub over: Over,
    /// Hold the ball plane radially, or leave it free.
    #[arg(long, value_enum, default_value_t = BallPlane::Free)]
    pub ball_plane: BallPlane,
    /// A plain rim of thickness h_0: no teeth rule (`flexspline.teeth_rule = "none"`),
    /// to compare with a plain-shell FE model.
    #[arg(long)]
    pub bare_rim: bool,
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Runs the command.
pub fn run(a: &Args) -> miette::Result<String> {
    let extra: Vec<String> = if a.bare_rim {
        vec!["flexspline.teeth_rule=none".to_string()]
    } else {
        Vec::new()
    };
    let input = a.drive.load_with(&extra)?;
    let drive = input.drive.spec();
    let fail = |e: strainwave::Error| report(&input.source, &input.overrides, &e);
    if !(a.load_n.is_finite() && a.load_n > 0.0) {
        return Err(miette::miette!(
            "--load-n {} must be a positive force in N",
            a.load_n
        ));
    }
    if !(a.arc_deg.is_finite() && a.arc_deg > 0.0 && a.arc_deg <= 90.0) {
        return Err(miette::miette!(
            "--arc-deg {} must lie in (0, 90]",
            a.arc_deg
        ));
    }
    let load = PatchLoad {
        force: a.load_n,
        half_arc: a.arc_deg.to_radians(),
        over: match a.over {
            Over::Face => PatchOver::Face,
            Over::FrontEdge => PatchOver::FrontEdge,
        },
        ball_plane_held: a.ball_plane == BallPlane::Held,
    };
    let res = input.drive.shell_response(&load).map_err(fail)?;
    let f = &drive.flexspline;
    let over = match a.over {
        Over::Face => "face",
        Over::FrontEdge => "front-edge",
    };
    let ball_plane = match a.ball_plane {
        BallPlane::Held => "held",
        BallPlane::Free => "free",
    };
    let diaphragm = f.diaphragm.name();
    let stiffness = res.front_face_stiffness * 1e-3;
    if a.json {
        return to_json(&json!({
            "deformation_model": f.model.name(),
            "diaphragm": diaphragm,
            "bare_rim": a.bare_rim,
            "load_n": a.load_n,
            "arc_deg": a.arc_deg,
            "over": over,
            "ball_plane": ball_plane,
            "ball_plane_mm": f.bearing_position_mm,
            "harmonics": res.harmonics,
            // w unrounded: the responses are micrometres.
            "samples": res.samples.iter().map(|(z, w)| json!({"z_mm": mm(*z), "w_mm": w * 1e3})).collect::<Vec<_>>(),
            "front_face_stiffness_n_per_mm": stiffness,
            "drive": provenance(&input),
        }));
    }
    let mut out = String::new();
    outln!(
        out,
        "strainwave shell-response — {} ({} model, diaphragm {diaphragm}{})",
        input.source.name,
        f.model.name(),
        if a.bare_rim { ", bare rim" } else { "" }
    );
    outln!(out);
    outln!(
        out,
        "{} N per wave inward over ±{}° about both major axes, over the {over}; ball plane z = {} mm {ball_plane}; harmonics 0–{}",
        a.load_n,
        a.arc_deg,
        f.bearing_position_mm,
        res.harmonics
    );
    outln!(out, "front-face stiffness F/|w(0)| = {stiffness:.1} N/mm");
    outln!(out);
    outln!(
        out,
        "radial displacement on the major axis (negative inward):"
    );
    outln!(out, "  {:>8}  {:>12}", "z, mm", "w, mm");
    let stride = (res.samples.len() / 30).max(1);
    for (i, (z, w)) in res.samples.iter().enumerate() {
        if i % stride == 0 || i + 1 == res.samples.len() {
            outln!(out, "  {:>8.2}  {:>12.6}", z * 1e3, w * 1e3);
        }
    }
    outln!(out);
    out.push_str(&provenance_text(&input));
    Ok(out)
}
