//! Checks of a drive description's values (docs/model.md §2 "Bad input"): every
//! refusal names the key, the value and the reason. Nothing is clamped silently. The
//! values are checked on their own and against each other here, with no model object;
//! what needs the gear geometry or the cam profile is checked where those are built
//! ([`DriveGeometry::checked`](crate::geometry::DriveGeometry::checked),
//! [`CamProfile::checked`](crate::cam::CamProfile::checked)), and
//! [`DriveSpec::validate`] (in [`crate::geometry`]) runs all three.

use super::{CamShape, Diaphragm, DriveSpec, FlexsplineKind, FlexsplineModel};
use crate::checks::{finite, non_negative, positive};
use crate::error::{Error, Result};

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
/// The least thickness of a bearing ring under its groove, per ball diameter D_w: a
/// ring much thinner than the depth of a ball's Hertz contact stresses (a fraction of
/// the contact width, itself a few hundredths of D_w) is not the ring the model
/// assumes; the flexible bearings of harmonic drives have 0.2–0.3 D_w.
pub const MIN_RING_THICKNESS_PER_BALL: f64 = 0.05;

/// The tooth-pair stiffness c′ a gear pair can have, N/(mm·µm), exclusive: from plastic
/// gears (E about 70 times below steel's, c′ near 0.2) to above any steel pair (ISO
/// 6336-1's single-pair stiffness of solid steel spur gears is about 14).
pub const TOOTH_PAIR_STIFFNESS_RANGE: (f64, f64) = (0.1, 100.0);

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
    /// Checks every value on its own and against the others, section by section
    /// (docs/model.md §2): the ranges, the teeth difference, the flexspline's and the
    /// bearing's lengths against each other, the cam's terms for its shape, the
    /// numerics' counts. Builds no model object; [`DriveSpec::validate`] adds the
    /// checks of the geometry and the cam.
    pub fn validate_values(&self) -> Result<()> {
        self.validate_gears()?;
        self.validate_flexspline()?;
        self.validate_bearing()?;
        self.validate_cam()?;
        self.validate_mesh_and_load()?;
        self.validate_numerics()?;
        self.validate_bearing_in_flexspline()
    }

    /// `[gears]`: the module, the tooth counts (Z_b = Z_g + 2), the rack and the tips.
    fn validate_gears(&self) -> Result<()> {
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
        Ok(())
    }

    /// `[flexspline]`: the lengths and their order, the diaphragm against the kind and the model, the material.
    fn validate_flexspline(&self) -> Result<()> {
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
        Ok(())
    }

    /// `[bearing]`: the sizes, the balls, the grooves, the clearance, the material and the rolling resistance.
    fn validate_bearing(&self) -> Result<()> {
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
        self.validate_bearing_proportions()?;
        non_negative("bearing.radial_clearance_mm", b.radial_clearance_mm)?;
        modulus("bearing.young_modulus_mpa", b.young_modulus_mpa)?;
        within("bearing.poisson_ratio", b.poisson_ratio, -1.0, 0.5, "")?;
        non_negative("bearing.rolling_resistance_k", b.rolling_resistance_k)?;
        Ok(())
    }

    /// The bearing's physical proportions: the rings at least as wide as the balls (a
    /// narrower ring cannot hold them in its groove) and each ring, under its groove, at
    /// least [`MIN_RING_THICKNESS_PER_BALL`] of the ball diameter thick.
    fn validate_bearing_proportions(&self) -> Result<()> {
        let b = &self.bearing;
        let dw = b.ball_diameter_mm;
        if b.width_mm < dw {
            return Err(Error::invalid(
                "bearing.width_mm",
                b.width_mm,
                format!(
                    "the bearing is narrower than its balls (D_w = {dw} mm): its rings could not hold them"
                ),
            ));
        }
        let least = MIN_RING_THICKNESS_PER_BALL * dw;
        for (key, t) in [
            ("bearing.inner_ring_thickness_mm", b.inner_ring_thickness_mm),
            ("bearing.outer_ring_thickness_mm", b.outer_ring_thickness_mm),
        ] {
            if t < least {
                return Err(Error::invalid(
                    key,
                    t,
                    format!(
                        "a ring thinner than {MIN_RING_THICKNESS_PER_BALL} D_w = {least:.3} mm under its groove is no ring under a ball's contact (flexible bearings have 0.2–0.3 D_w)"
                    ),
                ));
            }
        }
        Ok(())
    }

    /// `[cam]`: the deformation ratio, β, and the terms that a Fourier or table shape needs.
    fn validate_cam(&self) -> Result<()> {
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
        Ok(())
    }

    /// `[mesh]` and `[load]`: the friction coefficient, the tooth-pair stiffness and the output torque.
    fn validate_mesh_and_load(&self) -> Result<()> {
        let m = &self.mesh;
        finite("mesh.friction_coefficient", m.friction_coefficient)?;
        if !(0.0..1.0).contains(&m.friction_coefficient) {
            return Err(Error::invalid(
                "mesh.friction_coefficient",
                m.friction_coefficient,
                "must lie in [0, 1)",
            ));
        }
        within(
            "mesh.tooth_pair_stiffness_n_per_mm_um",
            m.tooth_pair_stiffness_n_per_mm_um,
            TOOTH_PAIR_STIFFNESS_RANGE.0,
            TOOTH_PAIR_STIFFNESS_RANGE.1,
            " N/(mm·µm), the range gears have (ISO 6336-1: about 14 for solid steel spur gears, \
             tens of times less for plastics)",
        )?;
        non_negative("load.output_torque_nm", self.load.output_torque_nm)?;
        Ok(())
    }

    /// `[numerics]`: the counts and the tolerances (no more bore hats than the 2N + 1 Fourier terms).
    fn validate_numerics(&self) -> Result<()> {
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
        Ok(())
    }

    /// The bearing's width at its position within the flexspline's length.
    fn validate_bearing_in_flexspline(&self) -> Result<()> {
        let f = &self.flexspline;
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
}
