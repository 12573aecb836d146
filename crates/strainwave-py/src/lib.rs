//! `strainwave._native`: the extension module under the Python package `strainwave`
//! (docs/python.md). It is built on the library's front door only — [`strainwave::Drive`],
//! [`strainwave::Model`], [`strainwave::study`] and [`strainwave::fit`] — and hands the
//! Python layer (`python/strainwave/`) plain values: dicts shaped as the command line's
//! JSON, lists of floats, tuples.
//!
//! Every method runs its Rust work through [`guard`]: a panic becomes a Python
//! exception, never an abort, and every solve runs with the GIL released.

use std::panic::{catch_unwind, AssertUnwindSafe};

use pyo3::prelude::*;

mod convert;
mod drive;
mod errors;
mod fit;
mod model;
mod study;

/// Runs `f`, turning a panic into `strainwave.InternalError` (a bug of strainwave, with
/// the panic's message) so that none unwinds into the interpreter.
pub(crate) fn guard<T>(f: impl FnOnce() -> PyResult<T>) -> PyResult<T> {
    match catch_unwind(AssertUnwindSafe(f)) {
        Ok(r) => r,
        Err(payload) => {
            let what = payload
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| payload.downcast_ref::<String>().cloned())
                .unwrap_or_else(|| "a panic without a message".into());
            Err(errors::InternalError::new_err(format!(
                "internal error of strainwave (please report it): {what}"
            )))
        }
    }
}

/// The extension module.
#[pymodule]
mod _native {
    #[pymodule_export]
    use super::drive::PyDrive;
    #[pymodule_export]
    use super::fit::fit;
    #[pymodule_export]
    use super::model::{PyAnalysis, PyModel};
    #[pymodule_export]
    use super::study::PyStudy;

    use pyo3::prelude::*;

    #[pymodule_init]
    fn init(m: &Bound<'_, PyModule>) -> PyResult<()> {
        let py = m.py();
        m.add("__version__", env!("CARGO_PKG_VERSION"))?;
        m.add(
            "StrainwaveError",
            py.get_type::<super::errors::StrainwaveError>(),
        )?;
        m.add("DriveError", py.get_type::<super::errors::DriveError>())?;
        m.add("SolveError", py.get_type::<super::errors::SolveError>())?;
        m.add(
            "InternalError",
            py.get_type::<super::errors::InternalError>(),
        )?;
        Ok(())
    }

    /// Times `repeat` calls of `Model::efficiency(torque_nm)` (or, with `angle_deg`,
    /// `Model::analyze(torque_nm, angle_deg)`) in Rust alone, with no Python between
    /// them, and returns each call's seconds: the reference of the overhead benchmark
    /// (docs/python.md).
    #[pyfunction]
    #[pyo3(signature = (model, torque_nm, repeat, angle_deg=None))]
    fn _time_rust(
        py: Python<'_>,
        model: PyRef<'_, super::model::PyModel>,
        torque_nm: f64,
        repeat: usize,
        angle_deg: Option<f64>,
    ) -> PyResult<Vec<f64>> {
        super::model::time_rust(py, &model, torque_nm, repeat, angle_deg)
    }
}
