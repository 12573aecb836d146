//! Checks of a drive description (docs/model.md §2 "Bad input"): every refusal names the
//! key, the value and the reason. Nothing is clamped silently.

use super::{CamShape, Diaphragm, DriveSpec, FlexsplineKind, FlexsplineModel};
use crate::checks::{finite, non_negative, positive};
use crate::error::{Error, Result};
use crate::geometry::DriveGeometry;

fn within(key: &str, v: f64, lo: f64, hi: f64, what: &str) -> Result<f64> {
    finite(key, v)?;
    if v > lo && v < hi {
        Ok(v)
    } else {
        Err(Error::invalid(
            key,
            v,
            format!("must lie in ({lo}, {hi}){what}"),
        ))
    }
}

/// A length, mm: from a micrometre to 100 m. Positive lengths far below (the fuzz run
/// found widths, walls and balls of 10⁻³⁰⁰ mm) leave a stiffness or a load of zero.
fn length(key: &str, v: f64) -> Result<f64> {
    within(key, v, 1e-3, 1e5, " mm")
}

/// A Young's modulus, MPa: from soft plastics to diamond. A positive value far outside
/// (the fuzz run found 5e-324) makes the contact stiffness underflow to zero.
fn modulus(key: &str, v: f64) -> Result<f64> {
    within(key, v, 1.0, 1e7, " MPa (soft plastics to diamond)")
}

fn count(key: &str, v: i64, lo: i64, hi: i64) -> Result<i64> {
    if (lo..=hi).contains(&v) {
        Ok(v)
    } else {
        Err(Error::invalid(
            key,
            v,
            format!("must be an integer in [{lo}, {hi}]"),
        ))
    }
}

impl DriveSpec {
    /// Checks every value, then the geometry: the teeth difference, pointed and
    /// undercut teeth, the bearing against the bore, and whether w_0 brings the teeth
    /// into mesh at all.
    pub fn validate(&self) -> Result<()> {
        self.validate_values()?;
        self.validate_geometry()
    }

    fn validate_values(&self) -> Result<()> {
        let g = &self.gears;
        length("gears.module_mm", g.module_mm)?;
        count("gears.teeth_flexspline", g.teeth_flexspline, 20, 100_000)?;
        count("gears.teeth_circular", g.teeth_circular, 22, 100_002)?;
        if g.teeth_circular - g.teeth_flexspline != 2 {
            return Err(Error::invalid(
                "gears.teeth_circular",
                g.teeth_circular,
                format!(
                    "a two-wave drive needs Z_b = Z_g + 2 = {} (teeth_flexspline = {})",
                    g.teeth_flexspline + 2,
                    g.teeth_flexspline
                ),
            ));
        }
        within(
            "gears.pressure_angle_deg",
            g.pressure_angle_deg,
            0.0,
            45.0,
            " degrees",
        )?;
        finite("gears.shift_flexspline", g.shift_flexspline)?;
        finite("gears.shift_circular", g.shift_circular)?;
        positive("gears.addendum_coefficient", g.addendum_coefficient)?;
        non_negative("gears.clearance_coefficient", g.clearance_coefficient)?;
        non_negative("gears.root_fillet_coefficient", g.root_fillet_coefficient)?;
        non_negative("gears.min_tip_land_coefficient", g.min_tip_land_coefficient)?;
        if let Some(d) = g.tip_diameter_flexspline_mm {
            length("gears.tip_diameter_flexspline_mm", d)?;
        }
        if let Some(d) = g.tip_diameter_circular_mm {
            length("gears.tip_diameter_circular_mm", d)?;
        }

        let f = &self.flexspline;
        length("flexspline.rim_thickness_mm", f.rim_thickness_mm)?;
        length("flexspline.face_width_mm", f.face_width_mm)?;
        length("flexspline.wall_thickness_mm", f.wall_thickness_mm)?;
        length("flexspline.length_mm", f.length_mm)?;
        if f.face_width_mm > f.length_mm {
            return Err(Error::invalid(
                "flexspline.face_width_mm",
                f.face_width_mm,
                format!("longer than the flexspline (length_mm = {})", f.length_mm),
            ));
        }
        non_negative("flexspline.bearing_position_mm", f.bearing_position_mm)?;
        if f.bearing_position_mm > f.length_mm {
            return Err(Error::invalid(
                "flexspline.bearing_position_mm",
                f.bearing_position_mm,
                format!("beyond the diaphragm (length_mm = {})", f.length_mm),
            ));
        }
        length(
            "flexspline.diaphragm_thickness_mm",
            f.diaphragm_thickness_mm,
        )?;
        length("flexspline.hub_diameter_mm", f.hub_diameter_mm)?;
        if f.diaphragm == Diaphragm::Plate {
            if f.kind != FlexsplineKind::Cup {
                return Err(Error::invalid(
                    "flexspline.diaphragm",
                    "plate",
                    "a pipe has no diaphragm: use `kind = \"cup\"`",
                ));
            }
            if f.model != FlexsplineModel::Revolution {
                return Err(Error::invalid(
                    "flexspline.diaphragm",
                    "plate",
                    format!(
                        "a plate diaphragm needs `model = \"revolution\"` (model is `{}`)",
                        f.model.name()
                    ),
                ));
            }
        }
        modulus("flexspline.young_modulus_mpa", f.young_modulus_mpa)?;
        within("flexspline.poisson_ratio", f.poisson_ratio, -1.0, 0.5, "")?;

        let b = &self.bearing;
        length("bearing.bore_diameter_mm", b.bore_diameter_mm)?;
        if let Some(d) = b.outer_diameter_mm {
            length("bearing.outer_diameter_mm", d)?;
        }
        length("bearing.width_mm", b.width_mm)?;
        length("bearing.ball_diameter_mm", b.ball_diameter_mm)?;
        count("bearing.ball_count", b.ball_count, 3, 1000)?;
        within(
            "bearing.groove_ratio_inner",
            b.groove_ratio_inner,
            0.5,
            1.0,
            ": the groove must be wider than the ball",
        )?;
        within(
            "bearing.groove_ratio_outer",
            b.groove_ratio_outer,
            0.5,
            1.0,
            ": the groove must be wider than the ball",
        )?;
        length("bearing.inner_ring_thickness_mm", b.inner_ring_thickness_mm)?;
        length("bearing.outer_ring_thickness_mm", b.outer_ring_thickness_mm)?;
        non_negative("bearing.radial_clearance_mm", b.radial_clearance_mm)?;
        modulus("bearing.young_modulus_mpa", b.young_modulus_mpa)?;
        within("bearing.poisson_ratio", b.poisson_ratio, -1.0, 0.5, "")?;
        non_negative("bearing.rolling_resistance_k", b.rolling_resistance_k)?;

        let c = &self.cam;
        positive("cam.deformation_ratio", c.deformation_ratio)?;
        within("cam.beta_deg", c.beta_deg, 0.0, 90.0, " degrees")?;
        match c.shape {
            CamShape::Fourier if c.fourier.is_empty() => {
                return Err(Error::invalid(
                    "cam.fourier",
                    "[]",
                    "cam.shape = \"fourier\" needs [[cam.fourier]] terms",
                ));
            }
            CamShape::Table if c.table.is_empty() => {
                return Err(Error::invalid(
                    "cam.table",
                    "[]",
                    "cam.shape = \"table\" needs [[cam.table]] points",
                ));
            }
            _ => {}
        }

        let m = &self.mesh;
        finite("mesh.friction_coefficient", m.friction_coefficient)?;
        if !(0.0..1.0).contains(&m.friction_coefficient) {
            return Err(Error::invalid(
                "mesh.friction_coefficient",
                m.friction_coefficient,
                "must lie in [0, 1)",
            ));
        }
        positive(
            "mesh.tooth_pair_stiffness_n_per_mm_um",
            m.tooth_pair_stiffness_n_per_mm_um,
        )?;
        non_negative("load.output_torque_nm", self.load.output_torque_nm)?;

        let n = &self.numerics;
        count("numerics.harmonics", n.harmonics, 8, 4096)?;
        count("numerics.flank_samples", n.flank_samples, 4, 10_000)?;
        count("numerics.axial_stations", n.axial_stations, 1, 1000)?;
        count("numerics.axial_elements", n.axial_elements, 1, 2000)?;
        count(
            "numerics.shell_harmonics",
            n.shell_harmonics,
            2,
            n.harmonics,
        )?;
        count("numerics.bore_hats", n.bore_hats, 8, 4096)?;
        count("numerics.bore_width_hats", n.bore_width_hats, 1, 16)?;
        if n.bore_hats > 2 * n.harmonics + 1 {
            return Err(Error::invalid(
                "numerics.bore_hats",
                n.bore_hats,
                format!(
                    "more hats than the 2N + 1 = {} Fourier terms of numerics.harmonics = {}: the bore pressure would not be unique",
                    2 * n.harmonics + 1,
                    n.harmonics
                ),
            ));
        }
        count("numerics.face_hats", n.face_hats, 2, 200)?;
        count(
            "numerics.generator_positions",
            n.generator_positions,
            2,
            720,
        )?;
        count("numerics.branch_steps", n.branch_steps, 0, 64)?;
        within("numerics.tolerance", n.tolerance, 0.0, 1e-2, "")?;
        within(
            "numerics.direction_tolerance",
            n.direction_tolerance,
            0.0,
            0.1,
            "",
        )?;
        let half = self.bearing.width_mm / 2.0;
        if f.bearing_position_mm - half < 0.0 || f.bearing_position_mm + half > f.length_mm {
            return Err(Error::invalid(
                "flexspline.bearing_position_mm",
                f.bearing_position_mm,
                format!(
                    "the bearing (width {} mm) would stick out of the flexspline (0 to {} mm)",
                    self.bearing.width_mm, f.length_mm
                ),
            ));
        }
        Ok(())
    }

    fn validate_geometry(&self) -> Result<()> {
        let geo = DriveGeometry::new(self);
        let g = &self.gears;
        let m = self.module_m();
        let mm = |x: f64| format!("{:.4} mm", x * 1e3);
        let fs = &geo.flexspline;
        let cs = &geo.circular;

        // Flexspline teeth.
        if fs.form_base_tangent < 0.0 {
            return Err(Error::invalid(
                "gears.shift_flexspline",
                g.shift_flexspline,
                "the flexspline teeth are undercut by the basic rack; raise the shift",
            ));
        }
        let fs_tip_key = if g.tip_diameter_flexspline_mm.is_some() {
            "gears.tip_diameter_flexspline_mm"
        } else {
            "gears.shift_flexspline"
        };
        let fs_tip_value = g.tip_diameter_flexspline_mm.unwrap_or(g.shift_flexspline);
        let min_land = g.min_tip_land_coefficient * m;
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
        if geo.bore_radius <= 0.0 {
            return Err(Error::invalid(
                "flexspline.rim_thickness_mm",
                self.flexspline.rim_thickness_mm,
                "thicker than the root radius of the flexspline",
            ));
        }
        let f = &self.flexspline;
        // A cup or pipe some radii long at most (the fuzz run found a length of
        // 1.8·10³⁰⁸ mm that left the shell's beam mesh without stiffness).
        if f.length_mm * 1e-3 > 10.0 * geo.mid_radius {
            return Err(Error::invalid(
                "flexspline.length_mm",
                f.length_mm,
                format!(
                    "above ten times the rim's mid radius ({}): not a harmonic drive's flexspline",
                    mm(geo.mid_radius)
                ),
            ));
        }
        // The shell and ring theories are for thin walls (the fuzz run found a wall of
        // 1.6·10⁶ mm that made a shell harmonic singular).
        for (key, h) in [
            ("flexspline.rim_thickness_mm", f.rim_thickness_mm),
            ("flexspline.wall_thickness_mm", f.wall_thickness_mm),
        ] {
            if h * 1e-3 > 0.1 * geo.mid_radius {
                return Err(Error::invalid(
                    key,
                    h,
                    format!(
                        "above a tenth of the rim's mid radius ({}): far outside a thin-shell model",
                        mm(geo.mid_radius)
                    ),
                ));
            }
        }

        if self.flexspline.diaphragm == Diaphragm::Plate
            && self.flexspline.hub_diameter_mm * 1e-3 >= 2.0 * geo.bore_radius
        {
            return Err(Error::invalid(
                "flexspline.hub_diameter_mm",
                self.flexspline.hub_diameter_mm,
                format!(
                    "the hub must be smaller than the flexspline bore ({})",
                    mm(2.0 * geo.bore_radius)
                ),
            ));
        }

        // Circular spline teeth.
        let cs_tip_key = if g.tip_diameter_circular_mm.is_some() {
            "gears.tip_diameter_circular_mm"
        } else {
            "gears.shift_circular"
        };
        let cs_tip_value = g.tip_diameter_circular_mm.unwrap_or(g.shift_circular);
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

        // Bearing against the bore.
        let outer = geo.bearing_outer_diameter(self);
        let bore = 2.0 * geo.bore_radius;
        let b = &self.bearing;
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

        // The wave must bring the teeth into mesh without striking the roots.
        let w0 = self.w0_m();
        if fs.tip_radius + w0 <= cs.tip_radius {
            return Err(Error::invalid("cam.deformation_ratio", self.cam.deformation_ratio, format!(
                "gives no tooth contact: the flexspline tip circle at the major axis ({}) stays inside the circular spline's tip circle ({})",
                mm(fs.tip_radius + w0), mm(cs.tip_radius))));
        }
        if fs.tip_radius + w0 >= cs.root_radius {
            return Err(Error::invalid("cam.deformation_ratio", self.cam.deformation_ratio, format!(
                "drives the flexspline tips ({} at the major axis) into the circular spline's root circle ({})",
                mm(fs.tip_radius + w0), mm(cs.root_radius))));
        }
        let profile = crate::cam::CamProfile::new(
            &self.cam,
            geo.mid_radius,
            w0,
            self.numerics.harmonics as usize,
        )?;
        // Terms given for a shape the cam does not have are checked all the same, so
        // that a drive never carries a NaN (they serve when cam.shape is changed).
        for (shape, given) in [
            (CamShape::Fourier, !self.cam.fourier.is_empty()),
            (CamShape::Table, !self.cam.table.is_empty()),
        ] {
            if given && self.cam.shape != shape {
                let cam = crate::drive::Cam {
                    shape,
                    ..self.cam.clone()
                };
                crate::cam::CamProfile::new(
                    &cam,
                    geo.mid_radius,
                    w0,
                    self.numerics.harmonics as usize,
                )?;
            }
        }
        let w_min = w0 * profile_min(&profile);
        let fs_tip_minor = fs.tip_radius + w_min;
        if fs_tip_minor >= cs.tip_radius {
            return Err(Error::invalid(cs_tip_key, cs_tip_value, format!(
                "the flexspline tips strike the circular spline's tips near the minor axis: there the flexspline tip circle reaches {} (w = {}), beyond the circular spline's tip circle {}; raise gears.tip_diameter_circular_mm or lower gears.tip_diameter_flexspline_mm",
                mm(fs_tip_minor), mm(w_min), mm(cs.tip_radius))));
        }
        let clearance = self.bearing.radial_clearance_mm * 1e-3;
        if clearance >= w0 {
            return Err(Error::invalid(
                "bearing.radial_clearance_mm",
                self.bearing.radial_clearance_mm,
                format!(
                    "not below w_0 = {} (cam.deformation_ratio × m): the clearance would swallow the wave and no ball would carry load",
                    mm(w0)
                ),
            ));
        }
        if w0 >= geo.bore_radius * 0.1 {
            return Err(Error::invalid(
                "cam.deformation_ratio",
                self.cam.deformation_ratio,
                "w0 is above a tenth of the bore radius: far outside a thin-shell model",
            ));
        }
        Ok(())
    }
}

/// Smallest value of a cam profile over a turn (sampled at 0.1°).
fn profile_min(p: &crate::cam::CamProfile) -> f64 {
    let phis: Vec<f64> = (0..3600)
        .map(|i| f64::from(i).to_radians() / 10.0)
        .collect();
    p.values_parallel(&phis)
        .into_iter()
        .fold(f64::INFINITY, f64::min)
}
