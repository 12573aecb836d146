//! `strainwave._native.Study`: a grid of efficiency ([`strainwave::study::Study`]) whose
//! load curves run here in parallel, or one by one wherever the caller sends them (the
//! Python layer's `sweep(..., client=)` maps them as dask tasks).

use pyo3::prelude::*;
use pyo3::types::{PyList, PyString, PyTuple};
use rayon::prelude::*;
use strainwave::study::{Row, Study, Vary, OUTPUT_COLUMNS};

use crate::convert::grid_value;
use crate::errors::OrPy;
use crate::guard;
use crate::model::Progress;

/// One row of output: the 13 numbers of [`OUTPUT_COLUMNS`] (NaN where the point
/// failed) and the status (`ok`, or why the point failed).
type RowOut = (usize, Vec<f64>, String);

fn row_out(index: usize, r: &Row) -> RowOut {
    let mut v = vec![r.shift_circular, r.interference * 1e3];
    let status = match &r.result {
        Ok(e) => {
            let h = e.ripple(|p| p.eta_generator);
            let m = e.ripple(|p| p.eta_mesh);
            v.extend([
                e.eta_generator,
                h.0,
                h.1,
                e.eta_mesh,
                m.0,
                m.1,
                e.eta_total(),
                e.driving_torque,
                e.virtual_work_torque,
                e.bearing_loss,
                e.mesh_loss,
            ]);
            "ok".to_string()
        }
        Err(why) => {
            v.extend([f64::NAN; 11]);
            why.clone()
        }
    };
    (index, v, status)
}

/// A study: base drive text, fixed overrides, varied keys, held interference.
#[pyclass(name = "Study", module = "strainwave._native", frozen)]
pub struct PyStudy {
    inner: Study,
    /// The held interference as given, mm (pickled as given).
    hold_mm: Option<f64>,
}

#[pymethods]
impl PyStudy {
    /// `vary` is a list of items, each a `--vary` text (`KEY=START:END:STEP`,
    /// `KEY=V1,V2`) or a pair (keys, rows): the dotted keys varied together and one
    /// tuple of values per step.
    #[new]
    #[pyo3(signature = (base, fixed, vary, hold_interference_mm=None))]
    fn new(
        base: String,
        fixed: Vec<String>,
        vary: &Bound<'_, PyList>,
        hold_interference_mm: Option<f64>,
    ) -> PyResult<PyStudy> {
        guard(|| {
            let mut out = Vec::new();
            for item in vary.iter() {
                if item.is_instance_of::<PyString>() {
                    out.push(Vary::parse(&item.extract::<String>()?).or_py()?);
                    continue;
                }
                let (keys, rows): (Vec<String>, Vec<Bound<'_, PyAny>>) = item.extract()?;
                let mut values = Vec::with_capacity(rows.len());
                for row in rows {
                    let row: Vec<Bound<'_, PyAny>> = if keys.len() == 1 {
                        vec![row]
                    } else {
                        row.extract()?
                    };
                    if row.len() != keys.len() {
                        return Err(crate::errors::drive_error(
                            &keys.join(","),
                            "each step gives one value per key varied together",
                        ));
                    }
                    values.push(
                        keys.iter()
                            .zip(&row)
                            .map(|(k, v)| grid_value(k, v))
                            .collect::<PyResult<Vec<String>>>()?,
                    );
                }
                if values.is_empty() {
                    return Err(crate::errors::drive_error(&keys.join(","), "no values"));
                }
                out.push(Vary { keys, values });
            }
            if let Some(x) = hold_interference_mm {
                if !(x.is_finite() && x > 0.0) {
                    return Err(crate::errors::drive_error(
                        "hold_interference_mm",
                        "must be a positive interference in mm",
                    ));
                }
            }
            Ok(PyStudy {
                inner: Study {
                    base,
                    fixed,
                    vary: out,
                    hold_interference: hold_interference_mm.map(|x| x * 1e-3),
                },
                hold_mm: hold_interference_mm,
            })
        })
    }

    /// The varied keys, in column order.
    fn keys(&self) -> Vec<String> {
        self.inner.keys().into_iter().map(String::from).collect()
    }

    /// Every point of the grid: each varied key's value as TOML text.
    fn points(&self) -> Vec<Vec<String>> {
        self.inner.points().into_iter().map(|p| p.values).collect()
    }

    /// The grid's load curves: indices of the points that differ only in the torque.
    fn curves(&self) -> Vec<Vec<usize>> {
        self.inner.curves()
    }

    /// The output columns after the varied keys.
    #[staticmethod]
    fn output_columns() -> Vec<&'static str> {
        OUTPUT_COLUMNS.to_vec()
    }

    /// Validates the first point's drive (a bad key fails here, not at every point).
    fn check(&self) -> PyResult<()> {
        guard(|| {
            if let Some(p) = self.inner.points().first() {
                self.inner.drive(p).or_py_in(&self.inner.base)?;
            }
            Ok(())
        })
    }

    /// Solves the load curves `curves` (indices into `curves()`; all when `None`) in
    /// parallel on `threads` threads (0: one per core) with the GIL released, and
    /// returns their rows as (point index, the 13 numbers, status), in grid order.
    /// `progress(done, total)` is called after each point.
    #[pyo3(signature = (curves=None, threads=0, progress=None))]
    fn evaluate(
        &self,
        py: Python<'_>,
        curves: Option<Vec<usize>>,
        threads: usize,
        progress: Option<Py<PyAny>>,
    ) -> PyResult<Vec<RowOut>> {
        guard(|| {
            let all = self.inner.curves();
            let chosen: Vec<&Vec<usize>> = match &curves {
                None => all.iter().collect(),
                Some(ix) => ix
                    .iter()
                    .map(|&i| {
                        all.get(i).ok_or_else(|| {
                            pyo3::exceptions::PyIndexError::new_err(format!(
                                "curve {i} of {}",
                                all.len()
                            ))
                        })
                    })
                    .collect::<PyResult<_>>()?,
            };
            let points = self.inner.points();
            let total: usize = chosen.iter().map(|c| c.len()).sum();
            let bar = Progress::new(progress);
            let study = &self.inner;
            let run = || -> Vec<RowOut> {
                let mut rows: Vec<RowOut> = chosen
                    .par_iter()
                    .flat_map_iter(|curve| {
                        let pts: Vec<_> = curve.iter().map(|&j| points[j].clone()).collect();
                        let rows = study.evaluate_curve(&pts, |_| bar.tick(total));
                        curve
                            .iter()
                            .zip(rows)
                            .map(|(&j, r)| row_out(j, &r))
                            .collect::<Vec<_>>()
                    })
                    .collect();
                rows.sort_by_key(|r| r.0);
                rows
            };
            let rows = py.detach(|| -> PyResult<Vec<RowOut>> {
                if threads == 0 {
                    Ok(run())
                } else {
                    let pool = rayon::ThreadPoolBuilder::new()
                        .num_threads(threads)
                        .build()
                        .map_err(|e| {
                            pyo3::exceptions::PyRuntimeError::new_err(format!(
                                "cannot start the worker threads: {e}"
                            ))
                        })?;
                    Ok(pool.install(run))
                }
            })?;
            Ok(rows)
        })
    }

    /// Pickles as its text: base drive, overrides, grid, held interference.
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let s = &me.inner;
        // Values pickle as text; a one-key grid takes plain values.
        let vary = PyList::empty(py);
        for v in &s.vary {
            let rows = PyList::empty(py);
            for r in &v.values {
                if v.keys.len() == 1 {
                    rows.append(&r[0])?;
                } else {
                    rows.append(PyTuple::new(py, r)?)?;
                }
            }
            vary.append((v.keys.clone(), rows))?;
        }
        let args = (s.base.clone(), s.fixed.clone(), vary, me.hold_mm);
        PyTuple::new(
            py,
            [
                py.get_type::<PyStudy>().into_any(),
                args.into_pyobject(py)?.into_any(),
            ],
        )
    }
}
