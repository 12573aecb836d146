//! The flexspline alone under a radial patch load at both major axes: the linear
//! response that `strainwave shell-response` prints and that the CalculiX check
//! (`validation/calculix/shell_response.py`, docs/validation-shell.md) compares with.
//!
//! F newtons per wave push radially inward, spread uniformly over |φ| < A about φ = 0
//! and φ = π, either as a pressure over the whole face width (p = F/(2ARb)) or as a
//! line load along the open end (f = F/(2AR)). The two patches are symmetric, so only
//! the even harmonics are loaded: the pressure's Fourier coefficients are
//! p_0 = 2pA/π and p_n = (4p/π) sin(nA)/n (n even), all inward. With the ball plane
//! `held`, the radial displacement there is zero all round: each harmonic gets the
//! ring line load at z_b that cancels its W_n(z_b) (superposition of the response to a
//! unit line load there, exact for the linear shell). The semi-momentless harmonics
//! above `numerics.shell_harmonics` are felt locally (no axial extent): a line support
//! cannot hold them, and their W at z_b stays (about 1 % of the front face's for the
//! paper-1 patch of ±10°).

use std::f64::consts::PI;

use super::hermite::AxialLoad;
use super::response::FlexsplineResponse;
use crate::drive::DriveSpec;
use crate::error::{Error, Result};
use crate::geometry::DriveGeometry;

/// Where the patch load acts along the axis.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PatchOver {
    /// A pressure over the whole face width.
    Face,
    /// A line load along the open end (z = 0).
    FrontEdge,
}

/// The patch load.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PatchLoad {
    /// Force per wave, N (radially inward).
    pub force: f64,
    /// Half-angle A of each patch, rad.
    pub half_arc: f64,
    /// Face or front edge.
    pub over: PatchOver,
    /// The ball plane held radially (rotation free).
    pub ball_plane_held: bool,
}

/// The response on the major axis φ = 0.
#[derive(Debug, Clone, PartialEq)]
pub struct PatchResponse {
    /// (z, w) along the axis, m; w radial, negative inward.
    pub samples: Vec<(f64, f64)>,
    /// F / |w(z = 0, φ = 0)|, N/m.
    pub front_face_stiffness: f64,
    /// Highest harmonic summed.
    pub harmonics: usize,
}

/// Solves the flexspline of a validated drive under the patch load, summing the
/// harmonics 0..=`numerics.harmonics` (module docs).
pub fn patch_response(drive: &DriveSpec, load: &PatchLoad) -> Result<PatchResponse> {
    if !(load.force.is_finite() && load.force > 0.0) {
        return Err(Error::invalid(
            "load_n",
            load.force,
            "must be a positive force",
        ));
    }
    if !(load.half_arc > 0.0 && load.half_arc <= 0.5 * PI) {
        return Err(Error::invalid(
            "arc_deg",
            load.half_arc.to_degrees(),
            "the half-angle of a patch must lie in (0, 90] degrees",
        ));
    }
    let geometry = DriveGeometry::new(drive);
    let harmonics = drive.numerics.harmonics as usize;
    let fs = FlexsplineResponse::new(drive, &geometry, harmonics)?;
    let (r, b, length) = (fs.radius, fs.face_width, fs.length);
    let a = load.half_arc;
    // Intensity of the patch: a pressure over the face, or a line load at z = 0.
    let intensity = match load.over {
        PatchOver::Face => -load.force / (2.0 * a * r * b),
        PatchOver::FrontEdge => -load.force / (2.0 * a * r),
    };
    let shape = |c: f64| match load.over {
        PatchOver::Face => AxialLoad::Uniform {
            from: 0.0,
            to: b,
            intensity: c,
        },
        PatchOver::FrontEdge => AxialLoad::Point { z: 0.0, force: c },
    };
    let step = 0.5e-3;
    let count = (length / step).round().max(1.0) as usize;
    let mut zs: Vec<f64> = (0..=count)
        .map(|i| length * i as f64 / count as f64)
        .collect();
    zs.push(fs.ball_plane);
    zs.sort_by(f64::total_cmp);
    zs.dedup_by(|x, y| (*x - *y).abs() < 1e-9);
    let mut w = vec![0.0; zs.len()];
    for n in (0..=harmonics).step_by(2) {
        let coefficient = if n == 0 {
            2.0 * intensity * a / PI
        } else {
            4.0 * intensity / PI * (n as f64 * a).sin() / n as f64
        };
        if coefficient == 0.0 {
            continue;
        }
        let response = fs.solve(n, &shape(coefficient))?;
        let mut correction = None;
        if load.ball_plane_held {
            let unit = fs.solve(n, &AxialLoad::unit_point(fs.ball_plane))?;
            let g = unit.at(fs.ball_plane, length).0;
            if g.is_finite() && g > 0.0 {
                correction = Some((unit, response.at(fs.ball_plane, length).0 / g));
            }
        }
        for (wi, &z) in w.iter_mut().zip(&zs) {
            *wi += response.at(z, length).0;
            if let Some((unit, k)) = &correction {
                *wi -= k * unit.at(z, length).0;
            }
        }
    }
    let front = w[0];
    Ok(PatchResponse {
        samples: zs.into_iter().zip(w).collect(),
        front_face_stiffness: load.force / front.abs(),
        harmonics,
    })
}
