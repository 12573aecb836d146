//! Gear geometry of the drive: the flexspline (external) and circular spline
//! (internal) teeth, and the flexspline rim (docs/model.md §3).

pub(crate) mod check;
pub mod gear;
pub mod involute;

pub(crate) use gear::BasicRack;
pub use gear::{Gear, Teeth};

use crate::drive::DriveSpec;

/// The two gears and the rim radii of a drive. Metres.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriveGeometry {
    /// Flexspline, external teeth.
    pub flexspline: Gear,
    /// Circular spline, internal teeth.
    pub circular: Gear,
    /// Radius of the flexspline bore, (d_f − 2h_0)/2.
    pub bore_radius: f64,
    /// Radius of the rim's mid-surface, bore + h_0/2: the surface whose
    /// displacements w, v, u the shell and ring models give.
    pub mid_radius: f64,
}

impl DriveGeometry {
    /// Geometry of a drive. Unchecked: [`Self::checked`] refuses a geometry that cannot
    /// work ([`DriveSpec::validate`] checks a drive from user input in full).
    pub fn new(drive: &DriveSpec) -> Self {
        let g = &drive.gears;
        let rack = BasicRack {
            alpha: g.pressure_angle_deg.to_radians(),
            addendum: g.addendum_coefficient,
            clearance: g.clearance_coefficient,
            fillet: g.root_fillet_coefficient,
        };
        let m = drive.module_m();
        let zg = g.teeth_flexspline.clamp(0, u32::MAX as i64) as u32;
        let zb = g.teeth_circular.clamp(0, u32::MAX as i64) as u32;
        let flexspline = Gear::new(
            Teeth::External,
            zg,
            m,
            g.shift_flexspline,
            rack,
            g.tip_diameter_flexspline_mm.map(|d| d * 0.5e-3),
        );
        let circular = Gear::new(
            Teeth::Internal,
            zb,
            m,
            g.shift_circular,
            rack,
            g.tip_diameter_circular_mm.map(|d| d * 0.5e-3),
        );
        let h0 = drive.flexspline.rim_thickness_mm * 1e-3;
        let bore_radius = flexspline.root_radius - h0;
        DriveGeometry {
            flexspline,
            circular,
            bore_radius,
            mid_radius: bore_radius + h0 / 2.0,
        }
    }

    /// The bearing's outer diameter: given, or the flexspline bore. Metres.
    pub fn bearing_outer_diameter(&self, drive: &DriveSpec) -> f64 {
        drive
            .bearing
            .outer_diameter_mm
            .map(|d| d * 1e-3)
            .unwrap_or(2.0 * self.bore_radius)
    }
}
