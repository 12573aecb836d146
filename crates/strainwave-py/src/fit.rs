//! `strainwave._native.fit`: [`strainwave::fit::fit`] as `strainwave fit` runs it.

use pyo3::prelude::*;
use serde_json::json;
use strainwave::fit::{self as swfit, FreeKey, Options};

use crate::convert;
use crate::drive::PyDrive;
use crate::errors::OrPy;
use crate::guard;

/// Fits the free keys `free` — (dotted key, low, high) — of `drive` to the measured
/// points `points_csv` (the points file's text, docs/fit.md), with the GIL released.
/// Returns the report as a dict shaped as `strainwave fit --json` prints it (but its
/// `seconds`, `data`, `out` and `drive`) and the fitted drive. `progress(evaluations,
/// iterations, best_cost)` is called after each model evaluation.
#[pyfunction]
#[pyo3(signature = (drive, points_csv, free, max_evaluations=200, progress=None))]
pub fn fit<'py>(
    py: Python<'py>,
    drive: PyRef<'_, PyDrive>,
    points_csv: &str,
    free: Vec<(String, f64, f64)>,
    max_evaluations: usize,
    progress: Option<Py<PyAny>>,
) -> PyResult<(Bound<'py, PyAny>, PyDrive)> {
    guard(|| {
        let base = drive.inner.clone();
        let points = swfit::points::parse(points_csv).or_py_in(points_csv)?;
        let keys: Vec<FreeKey> = free
            .iter()
            .map(|(k, lo, hi)| FreeKey::parse(&format!("{k}={lo:?}:{hi:?}")))
            .collect::<strainwave::Result<_>>()
            .or_py()?;
        if max_evaluations == 0 {
            return Err(crate::errors::drive_error(
                "max_evaluations",
                "must be at least 1",
            ));
        }
        let options = Options {
            max_evaluations,
            ..Options::default()
        };
        let r = py
            .detach(|| {
                swfit::fit(base.spec(), &keys, &points, options, |p| {
                    if let Some(cb) = &progress {
                        Python::attach(|py| {
                            if let Err(e) = cb.call1(py, (p.evaluations, p.iterations, p.best_cost))
                            {
                                e.write_unraisable(py, Some(cb.bind(py)));
                            }
                        });
                    }
                })
            })
            .or_py()?;
        let points: Vec<serde_json::Value> = r
            .points
            .iter()
            .map(|p| {
                let sens: serde_json::Map<String, serde_json::Value> = r
                    .keys
                    .iter()
                    .zip(&p.sensitivities)
                    .map(|(k, s)| (k.key.clone(), json!(s)))
                    .collect();
                json!({
                    "line": p.line,
                    "output_torque_nm": p.output_torque_nm,
                    "quantity": p.quantity.name(),
                    "measured": p.measured,
                    "model": p.model,
                    "residual": p.residual,
                    "weight": p.weight,
                    "sensitivities": sens,
                })
            })
            .collect();
        let report = json!({
            "fitted": r.fitted,
            "points": points,
            "cost": r.cost,
            "keys": r.keys,
            "converged": r.converged,
            "termination": r.termination,
            "iterations": r.iterations,
            "evaluations": r.evaluations,
            "failed_evaluations": r.failed_evaluations,
            "force_solves": r.force_solves,
            "forces_reused": r.forces_reused,
        });
        // The fitted drive: the base with the fitted values set (the same parameters
        // as the report's drive, with the overrides named).
        let fitted = base
            .with_all(
                r.fitted
                    .iter()
                    .map(|(k, v)| (k.as_str(), strainwave::Value::Number(*v))),
            )
            .or_py()?;
        Ok((convert::to_py(py, &report)?, PyDrive { inner: fitted }))
    })
}
