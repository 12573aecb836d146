//! Fitting drive keys to measured efficiencies (`strainwave fit`): bounded least
//! squares of the period-mean η_H, η_mesh or η against a test rig's points.
//!
//! - [`points`]: the measured-points file (CSV) and its parser;
//! - [`keys`]: the free keys `KEY=LO:HI`, checked against the drive;
//! - [`problem`]: the cost, the bound transform, the minimiser and the differences;
//! - [`report`]: the result, serialisable.
//!
//! [`fit`] is the entry point. The cost of a fit is its model evaluations: each
//! solves the loaded drive at `numerics.generator_positions` positions (two states
//! each) for every distinct torque, so the resolution keys `numerics.*` of the drive
//! set the time (docs/fit.md). A fit whose free keys enter only the loss formulas
//! solves that force analysis once (the reuse module measures which keys these are).

pub mod cup;
pub mod keys;
pub mod points;
pub mod problem;
pub mod report;
mod reuse;

use std::collections::BTreeMap;

use levenberg_marquardt::TerminationReason;

pub use keys::FreeKey;
pub use points::{Points, Quantity};
pub use problem::{Options, Progress};
pub use report::{FitReport, FittedKey, PointResult};

use crate::drive::DriveSpec;
use crate::error::Result;

/// Fits the free `keys` of `drive` to `points`, starting from the drive's values.
///
/// Every key is checked first ([`FreeKey::check`]: known, real-valued, the drive valid
/// at both bounds). A start value outside its bounds, or on one (where the bound
/// transform has no slope), is replaced by the middle of the range and reported as
/// the start. `progress` is called after every model evaluation.
pub fn fit(
    drive: &DriveSpec,
    keys: &[FreeKey],
    points: &Points,
    options: Options,
    mut progress: impl FnMut(Progress),
) -> Result<FitReport> {
    if keys.is_empty() {
        return Err(crate::Error::FreeKey {
            key: "--free".into(),
            reason: "no free key: give at least one KEY=LO:HI".into(),
        });
    }
    for (i, k) in keys.iter().enumerate() {
        if keys[..i].iter().any(|o| o.key == k.key) {
            return Err(crate::Error::FreeKey {
                key: k.key.clone(),
                reason: "given twice".into(),
            });
        }
    }
    let mut x0 = Vec::with_capacity(keys.len());
    for k in keys {
        let v = k.check(drive)?;
        x0.push(if v > k.lo && v < k.hi {
            v
        } else {
            0.5 * (k.lo + k.hi)
        });
    }
    let problem = problem::Problem::new(drive, keys, points, &x0, options, &mut progress);
    let (problem, lm) = problem::minimiser().minimize(problem);
    if let Some(e) = problem.error() {
        return Err(e);
    }
    let (_, _, _, exhausted) = problem.counts();
    let (termination, converged) = problem::termination(&lm.termination, exhausted);
    // The minimiser ends on its last accepted point; after a stop on the limit or a
    // failed evaluation, take the best point evaluated instead.
    let x = if exhausted || matches!(lm.termination, TerminationReason::User(_)) {
        problem.best().1
    } else {
        problem.x()
    };
    let values = problem.values(&x, true);
    let sens = problem.sensitivities(&x);
    if let Some(e) = problem.error() {
        return Err(e);
    }
    let (Some(values), Some(sens)) = (values, sens) else {
        return Err(crate::Error::FreeKey {
            key: keys
                .iter()
                .map(|k| k.key.as_str())
                .collect::<Vec<_>>()
                .join(", "),
            reason: "the model does not solve at the fitted values".into(),
        });
    };
    let model = problem.model_of(&values);
    let cost = problem.cost_of(&model);
    let (evaluations, iterations, failed, _) = problem.counts();
    let (force_solves, forces_reused) = problem.force_counts();
    let errors = report::standard_errors(points, &sens, cost);
    let fitted_keys: Vec<FittedKey> = keys
        .iter()
        .zip(&x)
        .zip(&x0)
        .enumerate()
        .map(|(k, ((key, &value), &start))| {
            FittedKey::new(key, start, value, errors.as_ref().map(|e| e[k]))
        })
        .collect();
    let fitted: BTreeMap<String, f64> = fitted_keys
        .iter()
        .map(|k| (k.key.clone(), k.value))
        .collect();
    let point_results = points
        .measurements
        .iter()
        .enumerate()
        .map(|(i, m)| PointResult {
            line: m.line,
            output_torque_nm: m.torque,
            quantity: m.quantity,
            measured: m.value,
            model: model[i],
            residual: model[i] - m.value,
            weight: m.weight,
            sensitivities: (0..keys.len()).map(|k| sens[(i, k)]).collect(),
        })
        .collect();
    Ok(FitReport {
        fitted,
        keys: fitted_keys,
        points: point_results,
        cost,
        evaluations,
        iterations,
        failed_evaluations: failed,
        force_solves,
        forces_reused,
        converged,
        termination,
        drive: keys::drive_at(drive, keys, &x)?,
    })
}
