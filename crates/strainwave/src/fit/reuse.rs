//! The force analysis solved once for a fit whose free keys enter only the losses.
//!
//! A model evaluation is a force analysis (the loaded drive solved at every generator
//! position and its friction state, for each torque) followed by the loss formulas,
//! eqs. (1)–(9) ([`efficiency::losses`]). A key such as `mesh.friction_coefficient`
//! enters the losses only: every evaluation of a fit of such keys would solve the same
//! forces again. Which keys these are is not a hand list: it is measured on the drive
//! being fitted. The force analysis of the first generator position at the first
//! torque is solved with each free key at its lower and at its upper bound; a key
//! whose two results (driving torque, ball loads, sliding work, outer race radius) are
//! bit for bit those at the start does not enter the force analysis. When no free key
//! does, the start's force analysis serves every evaluation, and each evaluation is the
//! loss formulas alone, with the same arithmetic as a full evaluation (so the values are
//! the same bit for bit).

use super::keys::{drive_at, FreeKey};
use crate::analysis::loaded::LoadedModel;
use crate::drive::DriveSpec;
use crate::efficiency::{self, PeriodForces, PositionForces, Sampling};
use crate::error::Result;

/// The force analyses of every torque of a fit, at the start.
#[derive(Debug, Clone)]
pub(super) struct Forces {
    /// The outer race radius the rolling loss reads, m.
    outer_race_radius: f64,
    /// One period's force analysis per torque, ascending.
    periods: Vec<PeriodForces>,
}

impl Forces {
    /// The force analysis of `drive` at `torques` (ascending), each torque's first
    /// position warm from the one before (the loading path of a full evaluation).
    pub(super) fn solve(model: &LoadedModel, torques: &[f64]) -> Result<Forces> {
        let sampling = Sampling::of(&model.drive);
        let mut start = None;
        let mut periods = Vec::with_capacity(torques.len());
        for &t in torques {
            let first = efficiency::first_sampled(model, t, start.as_ref(), sampling)?;
            periods.push(efficiency::period_forces(
                model,
                t,
                &first,
                sampling,
                |_| {},
            )?);
            start = Some(first);
        }
        Ok(Forces {
            outer_race_radius: model.generator.outer_race_radius,
            periods,
        })
    }

    /// (η_H, η_mesh) at each torque under the loss data of `drive`.
    pub(super) fn values(&self, drive: &DriveSpec) -> Vec<(f64, f64)> {
        self.periods
            .iter()
            .map(|p| {
                let e = efficiency::losses(drive, self.outer_race_radius, p);
                (e.eta_generator, e.eta_mesh)
            })
            .collect()
    }
}

/// Whether the force analysis of `drive` reads any of `keys`, from `forces`, the force
/// analysis with the free keys at `x0`: each key is set to its lower and its upper
/// bound in turn and the first position's force analysis at the first torque compared
/// bit for bit with that of `forces`. A probe that is refused or does not solve counts
/// as read.
pub(super) fn any_key_enters_forces(
    drive: &DriveSpec,
    keys: &[FreeKey],
    x0: &[f64],
    forces: &Forces,
) -> bool {
    let Some(first) = forces.periods.first() else {
        return true;
    };
    let Some(base) = first.positions.first() else {
        return true;
    };
    let probe = |x: &[f64]| -> Option<(f64, PositionForces)> {
        let d = drive_at(drive, keys, x).ok()?;
        let model = LoadedModel::new(&d).ok()?;
        let at = efficiency::first_position_forces(&model, first.torque, Sampling::of(&d)).ok()?;
        Some((model.generator.outer_race_radius, at))
    };
    keys.iter().enumerate().any(|(k, key)| {
        [key.lo, key.hi].into_iter().any(|bound| {
            let mut x = x0.to_vec();
            x[k] = bound;
            probe(&x).as_ref().map(|(r, at)| (*r, at)) != Some((forces.outer_race_radius, base))
        })
    })
}
