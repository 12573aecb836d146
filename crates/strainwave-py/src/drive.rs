//! `strainwave.Drive`: a validated drive ([`strainwave::Drive`]).

use pyo3::prelude::*;
use pyo3::types::{PyDict, PyTuple};
use strainwave::Drive;

use crate::convert::key_value;
use crate::errors::OrPy;
use crate::guard;

/// A validated drive: a built-in preset, TOML text or a file, with keys overridden.
/// Immutable: `with_` returns a new drive.
#[pyclass(name = "Drive", module = "strainwave", frozen)]
#[derive(Clone)]
pub struct PyDrive {
    pub(crate) inner: Drive,
}

#[pymethods]
impl PyDrive {
    /// A built-in drive by name (`Drive.presets()` lists them).
    #[staticmethod]
    fn preset(name: &str) -> PyResult<PyDrive> {
        guard(|| {
            Ok(PyDrive {
                inner: Drive::preset(name).or_py()?,
            })
        })
    }

    /// The built-in drives: (name, title) pairs.
    #[staticmethod]
    fn presets() -> Vec<(&'static str, &'static str)> {
        Drive::preset_names().collect()
    }

    /// A drive from TOML text (the drive file format, docs/drive-file.md).
    #[staticmethod]
    fn from_toml(text: &str) -> PyResult<PyDrive> {
        guard(|| {
            Ok(PyDrive {
                inner: Drive::from_toml_str(text).or_py_in(text)?,
            })
        })
    }

    /// A drive read from a TOML file.
    #[staticmethod]
    fn load(path: std::path::PathBuf) -> PyResult<PyDrive> {
        guard(|| {
            // Read here as well, so that an error's `.line` points into the file.
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            Ok(PyDrive {
                inner: Drive::from_path(&path).or_py_in(&text)?,
            })
        })
    }

    /// A new drive with keys set (dotted, as in a drive file), validated once at the
    /// end: `drive.with_({"gears.shift_circular": 4.306})` or
    /// `drive.with_(**{"gears.shift_circular": 4.306})`.
    #[pyo3(signature = (values=None, /, **kwargs))]
    fn with_(
        &self,
        values: Option<&Bound<'_, PyDict>>,
        kwargs: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<PyDrive> {
        guard(|| {
            let mut pairs: Vec<(String, strainwave::Value)> = Vec::new();
            for d in values.into_iter().chain(kwargs) {
                for (k, v) in d.iter() {
                    let key: String = k.extract().map_err(|_| {
                        crate::errors::drive_error(&k.to_string(), "a key is a str")
                    })?;
                    let value = key_value(&key, &v)?;
                    pairs.push((key, value));
                }
            }
            let inner = self
                .inner
                .with_all(pairs.iter().map(|(k, v)| (k.as_str(), v.clone())))
                .or_py()?;
            Ok(PyDrive { inner })
        })
    }

    /// The drive as a TOML drive file with every key (defaults filled in); reading it
    /// back gives the same parameters.
    fn to_toml(&self) -> String {
        self.inner.to_toml()
    }

    /// The drive as a complete drive file with every key commented: its unit, its
    /// meaning and where its value comes from.
    fn commented_toml(&self) -> PyResult<String> {
        guard(|| self.inner.commented_toml().or_py())
    }

    /// Where the drive came from: `preset NAME`, a path, or `TOML text`.
    #[getter]
    fn source(&self) -> &str {
        self.inner.source()
    }

    /// The keys set since the source, as `dotted.key=value`, in order.
    #[getter]
    fn overrides(&self) -> Vec<String> {
        self.inner.overrides().to_vec()
    }

    /// Dotted keys that took their documented default.
    #[getter]
    fn defaults_used(&self) -> Vec<String> {
        self.inner.defaults_used().to_vec()
    }

    /// The calibrations the drive relies on: (key, what it reproduces) pairs.
    #[getter]
    fn calibrations(&self) -> Vec<(&'static str, &'static str)> {
        self.inner.calibrations()
    }

    /// The gear ratio u.
    #[getter]
    fn gear_ratio(&self) -> f64 {
        self.inner.gear_ratio()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyDrive>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    fn __repr__(&self) -> String {
        if self.inner.overrides().is_empty() {
            format!("Drive({:?})", self.inner.source())
        } else {
            format!(
                "Drive({:?}, overrides={:?})",
                self.inner.source(),
                self.inner.overrides()
            )
        }
    }

    /// Pickles as TOML text and the source's name (what `dask` sends to its workers).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Bound<'py, PyTuple>> {
        let py = slf.py();
        let me = slf.get();
        let ctor = py.get_type::<PyDrive>().getattr("_from_pickle")?;
        let args = (me.inner.to_toml(), me.inner.source().to_string());
        PyTuple::new(py, [ctor, args.into_pyobject(py)?.into_any()])
    }

    /// The drive of `to_toml` text under the name `source` (unpickling).
    #[staticmethod]
    fn _from_pickle(text: &str, source: String) -> PyResult<PyDrive> {
        guard(|| {
            Ok(PyDrive {
                inner: Drive::from_toml_str(text).or_py_in(text)?.named(source),
            })
        })
    }
}
