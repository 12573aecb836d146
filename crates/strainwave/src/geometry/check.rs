//! The checks of a drive that need its gear geometry (docs/model.md §2 "Bad input",
//! §3): pointed and undercut teeth, a rim or wall far from thin, the bearing against
//! the bore, and whether w_0 brings the teeth into mesh at the major axis. Every
//! refusal names the key, the value and the reason.

use super::DriveGeometry;
use crate::cam::CamProfile;
use crate::drive::{Diaphragm, DriveSpec};
use crate::error::{Error, Result};

/// A length in metres as shown in a refusal: millimetres to four decimals.
pub(crate) fn mm(x: f64) -> String {
    format!("{:.4} mm", x * 1e3)
}

/// The key and the value that a refusal of a gear's tip names: the tip diameter where
/// it is given, else the shift.
pub(crate) fn tip_key(
    tip: Option<f64>,
    (tip_key, shift_key): (&'static str, &'static str),
    shift: f64,
) -> (&'static str, f64) {
    match tip {
        Some(d) => (tip_key, d),
        None => (shift_key, shift),
    }
}

/// The key and value that a refusal of the circular spline's tips names.
pub(crate) fn circular_tip_key(drive: &DriveSpec) -> (&'static str, f64) {
    let g = &drive.gears;
    tip_key(
        g.tip_diameter_circular_mm,
        ("gears.tip_diameter_circular_mm", "gears.shift_circular"),
        g.shift_circular,
    )
}

impl DriveSpec {
    /// Checks every value ([`DriveSpec::validate_values`]), then the geometry
    /// ([`DriveGeometry::checked`]) and the cam ([`CamProfile::checked`]): the teeth
    /// difference, pointed and undercut teeth, the bearing against the bore, whether
    /// w_0 brings the teeth into mesh at all, and the cam's profile.
    pub fn validate(&self) -> Result<()> {
        self.validate_values()?;
        let geometry = DriveGeometry::checked(self)?;
        CamProfile::checked(self, &geometry).map(|_| ())
    }
}

impl DriveGeometry {
    /// [`DriveGeometry::new`] of a drive whose values are valid
    /// ([`DriveSpec::validate_values`]), refused where the geometry cannot work: the
    /// teeth of either gear, the rim and the walls, the bearing, the mesh at the major
    /// axis.
    pub fn checked(drive: &DriveSpec) -> Result<Self> {
        let geo = DriveGeometry::new(drive);
        geo.check_flexspline_teeth(drive)?;
        geo.check_rim(drive)?;
        geo.check_circular_teeth(drive)?;
        geo.check_bearing(drive)?;
        geo.check_major_axis(drive)?;
        Ok(geo)
    }

    /// The flexspline's teeth: not undercut by the basic rack, not pointed (tip land
    /// at least `gears.min_tip_land_coefficient` × m), with an involute flank below
    /// the tip.
    fn check_flexspline_teeth(&self, drive: &DriveSpec) -> Result<()> {
        let g = &drive.gears;
        let fs = &self.flexspline;
        if fs.form_base_tangent < 0.0 {
            return Err(Error::invalid(
                "gears.shift_flexspline",
                g.shift_flexspline,
                "the flexspline teeth are undercut by the basic rack; raise the shift",
            ));
        }
        let (fs_tip_key, fs_tip_value) = tip_key(
            g.tip_diameter_flexspline_mm,
            ("gears.tip_diameter_flexspline_mm", "gears.shift_flexspline"),
            g.shift_flexspline,
        );
        let min_land = g.min_tip_land_coefficient * drive.module_m();
        if fs.tip_land() < min_land {
            return Err(Error::invalid(fs_tip_key, fs_tip_value, format!(
                "the flexspline teeth are pointed: tip land {} at tip diameter {} is below {} (gears.min_tip_land_coefficient × m); set gears.tip_diameter_flexspline_mm to truncate the tips",
                mm(fs.tip_land()), mm(2.0 * fs.tip_radius), mm(min_land))));
        }
        if fs.tip_radius <= fs.form_radius.max(fs.base_radius) {
            return Err(Error::invalid(
                fs_tip_key,
                fs_tip_value,
                format!(
                    "the flexspline tip diameter {} leaves no involute flank (form diameter {})",
                    mm(2.0 * fs.tip_radius),
                    mm(2.0 * fs.form_radius)
                ),
            ));
        }
        Ok(())
    }

    /// The rim and the walls: a bore inside the root circle, a cup or pipe some radii
    /// long at most, thin walls, a plate diaphragm's hub inside the bore.
    fn check_rim(&self, drive: &DriveSpec) -> Result<()> {
        if self.bore_radius <= 0.0 {
            return Err(Error::invalid(
                "flexspline.rim_thickness_mm",
                drive.flexspline.rim_thickness_mm,
                "thicker than the root radius of the flexspline",
            ));
        }
        let f = &drive.flexspline;
        // A cup or pipe some radii long at most (the fuzz run found a length of
        // 1.8·10³⁰⁸ mm that left the shell's beam mesh without stiffness).
        if f.length_mm * 1e-3 > 10.0 * self.mid_radius {
            return Err(Error::invalid(
                "flexspline.length_mm",
                f.length_mm,
                format!(
                    "above ten times the rim's mid radius ({}): not a harmonic drive's flexspline",
                    mm(self.mid_radius)
                ),
            ));
        }
        // The shell and ring theories are for thin walls (the fuzz run found a wall of
        // 1.6·10⁶ mm that made a shell harmonic singular).
        for (key, h) in [
            ("flexspline.rim_thickness_mm", f.rim_thickness_mm),
            ("flexspline.wall_thickness_mm", f.wall_thickness_mm),
        ] {
            if h * 1e-3 > 0.1 * self.mid_radius {
                return Err(Error::invalid(
                    key,
                    h,
                    format!(
                        "above a tenth of the rim's mid radius ({}): far outside a thin-shell model",
                        mm(self.mid_radius)
                    ),
                ));
            }
        }

        if f.diaphragm == Diaphragm::Plate && f.hub_diameter_mm * 1e-3 >= 2.0 * self.bore_radius {
            return Err(Error::invalid(
                "flexspline.hub_diameter_mm",
                f.hub_diameter_mm,
                format!(
                    "the hub must be smaller than the flexspline bore ({})",
                    mm(2.0 * self.bore_radius)
                ),
            ));
        }
        Ok(())
    }

    /// The circular spline's teeth: a tip circle outside the base circle, not pointed,
    /// with an involute flank beyond the tip.
    fn check_circular_teeth(&self, drive: &DriveSpec) -> Result<()> {
        let cs = &self.circular;
        let (cs_tip_key, cs_tip_value) = circular_tip_key(drive);
        let min_land = drive.gears.min_tip_land_coefficient * drive.module_m();
        if cs.tip_radius < cs.base_radius {
            return Err(Error::invalid(cs_tip_key, cs_tip_value, format!("the circular spline's tip circle ({}) lies inside its base circle ({}): no involute there", mm(2.0 * cs.tip_radius), mm(2.0 * cs.base_radius))));
        }
        if cs.tip_land() < min_land {
            return Err(Error::invalid(
                cs_tip_key,
                cs_tip_value,
                format!(
                    "the circular spline teeth are pointed: tip land {} is below {}",
                    mm(cs.tip_land()),
                    mm(min_land)
                ),
            ));
        }
        if cs.tip_radius >= cs.form_radius {
            return Err(Error::invalid(cs_tip_key, cs_tip_value, format!("the circular spline tip diameter {} leaves no involute flank (form diameter {})", mm(2.0 * cs.tip_radius), mm(2.0 * cs.form_radius))));
        }
        Ok(())
    }

    /// The bearing against the bore: its outer diameter within the bore, the ball and
    /// the rings within its radial section, the balls on its pitch circle.
    fn check_bearing(&self, drive: &DriveSpec) -> Result<()> {
        let outer = self.bearing_outer_diameter(drive);
        let bore = 2.0 * self.bore_radius;
        let b = &drive.bearing;
        if outer > bore + 1e-9 {
            return Err(Error::invalid(
                "bearing.outer_diameter_mm",
                outer * 1e3,
                format!(
                    "the bearing does not fit the flexspline bore {} (d_f − 2h_0)",
                    mm(bore)
                ),
            ));
        }
        let inner = b.bore_diameter_mm * 1e-3;
        let section = (outer - inner) / 2.0;
        let stack =
            (b.ball_diameter_mm + b.inner_ring_thickness_mm + b.outer_ring_thickness_mm) * 1e-3;
        if stack > section + 1e-9 {
            return Err(Error::invalid(
                "bearing.ball_diameter_mm",
                b.ball_diameter_mm,
                format!(
                    "ball plus ring thicknesses ({}) exceed the radial section (D − d)/2 = {}",
                    mm(stack),
                    mm(section)
                ),
            ));
        }
        let pitch_circle = std::f64::consts::PI * (outer + inner) / 2.0;
        if b.ball_count as f64 * b.ball_diameter_mm * 1e-3 >= pitch_circle {
            return Err(Error::invalid(
                "bearing.ball_count",
                b.ball_count,
                format!(
                    "{} balls of {} do not fit on the pitch circle {}",
                    b.ball_count,
                    mm(b.ball_diameter_mm * 1e-3),
                    mm(pitch_circle)
                ),
            ));
        }
        Ok(())
    }

    /// The wave must bring the teeth into mesh at the major axis without striking the
    /// roots: the flexspline's tip circle moved out by w_0 lies between the circular
    /// spline's tip and root circles.
    fn check_major_axis(&self, drive: &DriveSpec) -> Result<()> {
        let (fs, cs) = (&self.flexspline, &self.circular);
        let w0 = drive.w0_m();
        if fs.tip_radius + w0 <= cs.tip_radius {
            return Err(Error::invalid("cam.deformation_ratio", drive.cam.deformation_ratio, format!(
                "gives no tooth contact: the flexspline tip circle at the major axis ({}) stays inside the circular spline's tip circle ({})",
                mm(fs.tip_radius + w0), mm(cs.tip_radius))));
        }
        if fs.tip_radius + w0 >= cs.root_radius {
            return Err(Error::invalid("cam.deformation_ratio", drive.cam.deformation_ratio, format!(
                "drives the flexspline tips ({} at the major axis) into the circular spline's root circle ({})",
                mm(fs.tip_radius + w0), mm(cs.root_radius))));
        }
        Ok(())
    }
}
