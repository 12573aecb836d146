//! The unloaded drive (no torque, no tooth contact): the assembled wave generator and
//! flexspline, and the interference of the rigid teeth in the flexspline's deformed
//! shape (MODEL.md §3 "Interference", §4).

use super::generator::{GeneratorModel, GeneratorState};
use crate::drive::DriveSpec;
use crate::error::Result;
use crate::geometry::DriveGeometry;
use crate::mesh::interference::{calibrate_circular_shift_in, interference_in, Interference};

/// The solved unloaded drive.
#[derive(Debug, Clone)]
pub struct Unloaded {
    /// Gear geometry.
    pub geometry: DriveGeometry,
    /// The generator model (load-independent).
    pub model: GeneratorModel,
    /// The solved state at the cage angle asked for.
    pub state: GeneratorState,
}

impl Unloaded {
    /// Solves the assembled drive of a validated drive at a cage angle (rad, ball 0
    /// from the major axis).
    pub fn solve(drive: &DriveSpec, cage_angle: f64) -> Result<Self> {
        let geometry = DriveGeometry::new(drive);
        let model = GeneratorModel::new(drive, &geometry)?;
        let state = model.solve(cage_angle)?;
        Ok(Unloaded {
            geometry,
            model,
            state,
        })
    }

    /// The interference of the rigid teeth in the solved shape.
    pub fn interference(&self, drive: &DriveSpec) -> Result<Interference> {
        interference_in(drive, &self.geometry, &self.model.field(&self.state))
    }

    /// The gap table of the rigid teeth in the solved shape at generator angle `psi`
    /// (rad).
    pub fn gaps_at(&self, drive: &DriveSpec, psi: f64) -> crate::mesh::GapTable {
        let field = self.model.field(&self.state);
        crate::mesh::interference::unloaded_gaps(drive, &self.geometry, &field, psi)
    }

    /// The circular-spline shift that gives a target interference (m) in the solved
    /// shape.
    pub fn calibrate_circular_shift(
        &self,
        drive: &DriveSpec,
        target: f64,
        lo: f64,
        hi: f64,
    ) -> Result<f64> {
        calibrate_circular_shift_in(drive, &self.model.field(&self.state), target, lo, hi)
    }
}

/// Interference of a drive with its own flexspline model (shell or ring), cage angle 0.
pub fn interference(drive: &DriveSpec) -> Result<Interference> {
    Unloaded::solve(drive, 0.0)?.interference(drive)
}
