//! Interference (docs/model.md §3): the largest overlap of the unloaded drive with rigid
//! teeth, and the inverse problem (the circular-spline shift that gives a target).
//!
//! Definition used here (the "натяг" of the paper, measured on the major axis): at
//! the generator angle ψ = 0 the flexspline tooth 0 sits centred on the major axis,
//! facing a circular-spline space. Its interference at an axial station is minus the
//! sum of its two flank gaps, measured along the flank normals: positive is overlap
//! (the amount by which the tooth would have to be thinned along the normal to fit),
//! negative is backlash. The drive's interference is the largest over the axial
//! stations. Summing both flanks is why a change ΔX_b of the circular-spline shift
//! changes it by 2 ΔX_b m sin α (each flank of the space moves by ΔX_b m sin α).
//!
//! Teeth away from the major axis can overlap too, on one flank, where they enter and
//! leave the mesh; the largest such total overlap is reported as the peak overlap.

use super::field::{DisplacementField, RingField};
use super::gap::{GapTable, MeshSetup};
use crate::cam::CamProfile;
use crate::drive::DriveSpec;
use crate::error::{Error, Result};
use crate::geometry::DriveGeometry;

/// The interference of a drive and where it occurs.
#[derive(Debug, Clone, PartialEq)]
pub struct Interference {
    /// Interference on the major axis, metres: positive overlap, negative backlash.
    pub value: f64,
    /// Axial station where it is largest, metres from the open end.
    pub station: f64,
    /// The largest total overlap of any tooth at any station, metres (≥ 0).
    pub peak_overlap: f64,
    /// Tooth of the peak overlap.
    pub peak_tooth: usize,
    /// Axial station of the peak overlap, metres.
    pub peak_station: f64,
    /// The whole gap table at ψ = 0.
    pub table: GapTable,
}

/// The plane-ring displacement field of a drive (cam shape scaled to w_0 on the
/// rim's mid-surface).
pub fn ring_field(drive: &DriveSpec, geometry: &DriveGeometry) -> Result<RingField> {
    let profile = CamProfile::new(
        &drive.cam,
        geometry.mid_radius,
        drive.w0_m(),
        drive.numerics.harmonics.max(2) as usize,
    )?;
    Ok(RingField {
        profile,
        w0: drive.w0_m(),
        radius: geometry.mid_radius,
    })
}

/// Axial stations over the face width, metres from the open end:
/// `numerics.axial_stations` equally spaced points from the front face (z = 0) to the
/// back face (z = b); a single station is the middle of the face.
pub fn axial_stations(drive: &DriveSpec) -> Vec<f64> {
    let n = drive.numerics.axial_stations.max(1) as usize;
    let b = drive.flexspline.face_width_mm * 1e-3;
    if n == 1 {
        return vec![b / 2.0];
    }
    (0..n).map(|i| b * i as f64 / (n - 1) as f64).collect()
}

/// The gap table of the unloaded drive at generator angle `psi` in `field`.
pub fn unloaded_gaps(
    drive: &DriveSpec,
    geometry: &DriveGeometry,
    field: &dyn DisplacementField,
    psi: f64,
) -> GapTable {
    let setup = MeshSetup {
        geometry,
        flexspline_turn: crate::kinematics::flexspline_turn(drive, psi),
        windup: 0.0,
        psi,
        samples: drive.numerics.flank_samples.max(2) as usize,
        sample_table: None,
    };
    setup.table(field, &axial_stations(drive))
}

/// Interference of a drive in a displacement field.
pub fn interference_in(
    drive: &DriveSpec,
    geometry: &DriveGeometry,
    field: &dyn DisplacementField,
) -> Result<Interference> {
    let table = unloaded_gaps(drive, geometry, field, 0.0);
    let engaged = table
        .teeth
        .iter()
        .any(|t| t.stations.iter().any(|s| s.iter().any(Option::is_some)));
    if !engaged {
        let fs = &geometry.flexspline;
        let cs = &geometry.circular;
        return Err(Error::NoEngagement {
            key: "cam.deformation_ratio".into(),
            detail: format!(
                "with w0 = {:.4} mm the flexspline tip circle reaches {:.4} mm, inside the circular spline's tip circle {:.4} mm",
                drive.w0_m() * 1e3,
                (fs.tip_radius + drive.w0_m()) * 1e3,
                cs.tip_radius * 1e3
            ),
        });
    }
    let major = &table.teeth[0];
    let mut value = f64::NEG_INFINITY;
    let mut station = 0;
    for (s, gaps) in major.stations.iter().enumerate() {
        if let [Some(a), Some(b)] = gaps {
            if -(a + b) > value {
                value = -(a + b);
                station = s;
            }
        }
    }
    if !value.is_finite() {
        return Err(Error::NoEngagement {
            key: "cam.deformation_ratio".into(),
            detail: format!(
                "the tooth on the major axis is out of mesh on at least one flank (w0 = {:.4} mm)",
                drive.w0_m() * 1e3
            ),
        });
    }
    let (mut peak, mut peak_tooth, mut peak_station) = (0.0, 0, 0);
    for t in &table.teeth {
        for s in 0..table.stations.len() {
            let o = t.overlap(s);
            if o > peak {
                peak = o;
                peak_tooth = t.index;
                peak_station = s;
            }
        }
    }
    Ok(Interference {
        value,
        station: table.stations[station],
        peak_overlap: peak,
        peak_tooth,
        peak_station: table.stations[peak_station],
        table,
    })
}

/// Interference of a drive in the cam-imposed ring mode (the flexspline takes the cam
/// shape scaled to w_0 everywhere; no bearing). The drive's own flexspline model is
/// used by [`crate::analysis::unloaded::interference`].
pub fn interference(drive: &DriveSpec) -> Result<Interference> {
    let geometry = DriveGeometry::new(drive);
    let field = ring_field(drive, &geometry)?;
    interference_in(drive, &geometry, &field)
}

/// Finds the circular-spline shift X_b in [`lo`, `hi`] that gives an interference of
/// `target` metres in the cam-imposed ring mode (see [`calibrate_circular_shift_in`]).
pub fn calibrate_circular_shift(drive: &DriveSpec, target: f64, lo: f64, hi: f64) -> Result<f64> {
    let geometry = DriveGeometry::new(drive);
    let field = ring_field(drive, &geometry)?;
    calibrate_circular_shift_in(drive, &field, target, lo, hi)
}

/// Finds the circular-spline shift X_b in [`lo`, `hi`] that gives an interference of
/// `target` metres in a displacement field (Brent's method). The unloaded
/// flexspline's deformation does not depend on X_b, so one field serves every trial
/// shift. Errors name the range and the interference at its ends when no shift in it
/// reaches the target.
pub fn calibrate_circular_shift_in(
    drive: &DriveSpec,
    field: &dyn DisplacementField,
    target: f64,
    lo: f64,
    hi: f64,
) -> Result<f64> {
    let at = |x: f64| -> Result<f64> {
        let mut d = drive.clone();
        d.gears.shift_circular = x;
        let geometry = DriveGeometry::new(&d);
        Ok(interference_in(&d, &geometry, field)?.value)
    };
    let (f_lo, f_hi) = (at(lo)?, at(hi)?);
    let no_root = || Error::NoShiftForInterference {
        target_mm: target * 1e3,
        lo,
        hi,
        at_lo_mm: f_lo * 1e3,
        at_hi_mm: f_hi * 1e3,
    };
    let bracketed = (f_lo - target) * (f_hi - target) <= 0.0;
    if !bracketed {
        return Err(no_root());
    }
    let mut failure = None;
    let f = |x: f64| match at(x) {
        Ok(v) => v - target,
        Err(e) => {
            failure.get_or_insert(e);
            f64::NAN
        }
    };
    let mut conv = roots::SimpleConvergency {
        eps: 1e-10,
        max_iter: 200,
    };
    let root = roots::find_root_brent(lo, hi, f, &mut conv);
    if let Some(e) = failure {
        return Err(e);
    }
    root.map_err(|_| no_root())
}
