//! `strainwave._native.Model` and `Analysis`: [`strainwave::Model`] and
//! [`strainwave::Analysis`], with results as dicts shaped as the command line's JSON
//! (`strainwave efficiency --json`, `strainwave analyze --json`), units as there.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Instant;

use pyo3::prelude::*;
use strainwave::{Analysis, Model, Options};

use crate::convert;
use crate::drive::PyDrive;
use crate::errors::OrPy;
use crate::guard;

/// The load-independent model of a drive.
#[pyclass(name = "Model", module = "strainwave._native", frozen)]
pub struct PyModel {
    pub(crate) inner: Arc<Model>,
}

/// Checks a torque as the library checks the key `load.output_torque_nm` (finite, not
/// negative), so that the error names that key. Done here rather than by
/// `Drive::with`, whose re-validation of the whole drive would cost a millisecond a call.
fn checked_torque(torque_nm: f64) -> PyResult<()> {
    if torque_nm.is_finite() && torque_nm >= 0.0 {
        Ok(())
    } else {
        Err(crate::errors::to_py(
            &strainwave::Error::invalid(
                "load.output_torque_nm",
                torque_nm,
                "must be a finite, non-negative torque in N·m",
            ),
            None,
        ))
    }
}

/// A progress callback for [`Options::progress`]: `callback(done, total)` under the
/// GIL, from whichever thread finished a state. An exception in it is printed, not
/// raised (the solve cannot stop halfway).
pub(crate) struct Progress {
    callback: Option<Py<PyAny>>,
    done: AtomicUsize,
}

impl Progress {
    pub(crate) fn new(callback: Option<Py<PyAny>>) -> Progress {
        Progress {
            callback,
            done: AtomicUsize::new(0),
        }
    }

    pub(crate) fn tick(&self, total: usize) {
        let done = self.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some(cb) = &self.callback {
            Python::attach(|py| {
                if let Err(e) = cb.call1(py, (done, total)) {
                    e.write_unraisable(py, Some(cb.bind(py)));
                }
            });
        }
    }

    pub(crate) fn is_some(&self) -> bool {
        self.callback.is_some()
    }
}

#[pymethods]
impl PyModel {
    /// Builds the model of a drive (the geometry, the cam sized on the unloaded drive,
    /// the elastic responses); the GIL is released meanwhile.
    #[new]
    fn new(py: Python<'_>, drive: PyRef<'_, PyDrive>) -> PyResult<PyModel> {
        let d = drive.inner.clone();
        guard(|| {
            let m = py.detach(|| Model::new(&d)).or_py()?;
            Ok(PyModel { inner: Arc::new(m) })
        })
    }

    /// The drive of this model.
    #[getter]
    fn drive(&self) -> PyDrive {
        PyDrive {
            inner: self.inner.drive().clone(),
        }
    }

    /// η_H, η_mesh and η at `torque_nm`, averaged over the generator angle: a dict as
    /// `strainwave efficiency --json` prints it. `progress(done, total)` is called after
    /// each state solved.
    #[pyo3(signature = (torque_nm, *, progress=None, generator_positions=None, branch_steps=None))]
    fn efficiency<'py>(
        &self,
        py: Python<'py>,
        torque_nm: f64,
        progress: Option<Py<PyAny>>,
        generator_positions: Option<usize>,
        branch_steps: Option<usize>,
    ) -> PyResult<Bound<'py, PyAny>> {
        guard(|| {
            checked_torque(torque_nm)?;
            let p = Progress::new(progress);
            let tick = |total: usize| p.tick(total);
            let model = &self.inner;
            let e = py
                .detach(|| {
                    model.efficiency_with(
                        torque_nm,
                        &Options {
                            progress: if p.is_some() { Some(&tick) } else { None },
                            generator_positions,
                            branch_steps,
                            ..Options::default()
                        },
                    )
                })
                .or_py()?;
            convert::to_py(py, &strainwave::json::efficiency(model, &e))
        })
    }

    /// The loaded drive at generator angle `angle_deg` under `torque_nm`.
    #[pyo3(signature = (torque_nm, angle_deg=0.0))]
    fn analyze(&self, py: Python<'_>, torque_nm: f64, angle_deg: f64) -> PyResult<PyAnalysis> {
        guard(|| {
            checked_torque(torque_nm)?;
            let model = &self.inner;
            let st = py.detach(|| model.analyze(torque_nm, angle_deg)).or_py()?;
            Ok(PyAnalysis {
                model: self.inner.clone(),
                inner: st,
                angle_deg,
            })
        })
    }

    /// The face-hat nodes along the face width, from the front face, mm.
    #[getter]
    fn face_nodes_mm(&self) -> Vec<f64> {
        self.inner.face_nodes_m().iter().map(|z| z * 1e3).collect()
    }

    /// Radius of the flexspline's mid-surface, mm.
    #[getter]
    fn mid_radius_mm(&self) -> f64 {
        self.inner.mid_radius_m() * 1e3
    }
}

/// One solved force analysis ([`strainwave::Analysis`]) and its model.
#[pyclass(name = "Analysis", module = "strainwave._native", frozen)]
pub struct PyAnalysis {
    model: Arc<Model>,
    inner: Analysis,
    angle_deg: f64,
}

#[pymethods]
impl PyAnalysis {
    /// The analysis as `strainwave analyze --json` prints it (but its `drive`,
    /// `branches` and `plots`).
    fn to_dict<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        guard(|| convert::to_py(py, &strainwave::json::analysis(&self.inner, self.angle_deg)))
    }

    /// The radial displacement w of the flexspline's mid-surface, µm, at each pair of
    /// `phi_deg` (from the major axis) and `z_mm` (from the front face); the GIL is
    /// released meanwhile.
    fn deflection_um(
        &self,
        py: Python<'_>,
        phi_deg: Vec<f64>,
        z_mm: Vec<f64>,
    ) -> PyResult<Vec<f64>> {
        guard(|| {
            if phi_deg.len() != z_mm.len() {
                return Err(pyo3::exceptions::PyValueError::new_err(
                    "phi_deg and z_mm differ in length",
                ));
            }
            let (model, st) = (&self.model, &self.inner);
            py.detach(|| {
                let field = model.deflection(st)?;
                Ok(phi_deg
                    .iter()
                    .zip(&z_mm)
                    .map(|(p, z)| field.radial_m(p.to_radians(), z * 1e-3) * 1e6)
                    .collect())
            })
            .or_py()
        })
    }

    /// (start, end) tooth angles of the mesh zones, degrees.
    #[getter]
    fn contact_zones_deg(&self) -> Vec<(f64, f64)> {
        self.inner
            .contact_zones_rad
            .iter()
            .map(|(s, e)| (s.to_degrees(), e.to_degrees()))
            .collect()
    }
}

/// Seconds of each of `repeat` calls in Rust alone (`_native._time_rust`).
pub(crate) fn time_rust(
    py: Python<'_>,
    model: &PyModel,
    torque_nm: f64,
    repeat: usize,
    angle_deg: Option<f64>,
) -> PyResult<Vec<f64>> {
    guard(|| {
        let model = &model.inner;
        py.detach(|| {
            (0..repeat)
                .map(|_| {
                    let t = Instant::now();
                    match angle_deg {
                        Some(a) => model.analyze(torque_nm, a).map(|_| ()),
                        None => model.efficiency(torque_nm).map(|_| ()),
                    }?;
                    Ok(t.elapsed().as_secs_f64())
                })
                .collect::<strainwave::Result<Vec<f64>>>()
        })
        .or_py()
    })
}
