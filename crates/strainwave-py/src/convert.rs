//! Values between Rust and Python: JSON-shaped results as dicts and lists, Python
//! values of drive keys as [`strainwave::Value`].

use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt, PyList, PyString};
use serde_json::Value as Json;

use crate::errors::drive_error;

/// A JSON value as Python objects (numbers exactly: serde_json keeps f64 as f64).
pub(crate) fn to_py<'py>(py: Python<'py>, v: &Json) -> PyResult<Bound<'py, PyAny>> {
    Ok(match v {
        Json::Null => py.None().into_bound(py),
        Json::Bool(b) => PyBool::new(py, *b).to_owned().into_any(),
        Json::Number(n) => match (n.as_i64(), n.as_u64()) {
            (Some(i), _) if !n.is_f64() => i.into_pyobject(py)?.into_any(),
            (_, Some(u)) if !n.is_f64() => u.into_pyobject(py)?.into_any(),
            _ => PyFloat::new(py, n.as_f64().unwrap_or(f64::NAN)).into_any(),
        },
        Json::String(s) => PyString::new(py, s).into_any(),
        Json::Array(a) => {
            let l = PyList::empty(py);
            for x in a {
                l.append(to_py(py, x)?)?;
            }
            l.into_any()
        }
        Json::Object(o) => {
            let d = PyDict::new(py);
            for (k, x) in o {
                d.set_item(k, to_py(py, x)?)?;
            }
            d.into_any()
        }
    })
}

/// A Python value for drive key `key`: a bool, an int, a float or a str. Anything else
/// is a `DriveError` naming the key.
pub(crate) fn key_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<strainwave::Value> {
    if v.is_instance_of::<PyBool>() {
        return Ok(strainwave::Value::Bool(v.extract()?));
    }
    if v.is_instance_of::<PyFloat>() {
        return Ok(strainwave::Value::Number(v.extract()?));
    }
    if v.is_instance_of::<PyInt>() {
        return v
            .extract::<i64>()
            .map(strainwave::Value::Integer)
            .map_err(|_| drive_error(key, "the integer does not fit in 64 bits"));
    }
    if v.is_instance_of::<PyString>() {
        return Ok(strainwave::Value::Text(v.extract()?));
    }
    // numpy's integers, then anything else that is a real number.
    if let Ok(i) = v.extract::<i64>() {
        return Ok(strainwave::Value::Integer(i));
    }
    if let Ok(x) = v.extract::<f64>() {
        return Ok(strainwave::Value::Number(x));
    }
    let ty = v
        .get_type()
        .name()
        .map(|n| n.to_string())
        .unwrap_or_else(|_| "?".into());
    Err(drive_error(
        key,
        &format!("a drive key takes a number, an integer, a bool or a str, not {ty}"),
    ))
}

/// A Python value as TOML text for a study's grid (floats in their shortest exact form,
/// words bare as on the command line's `--vary`).
pub(crate) fn grid_value(key: &str, v: &Bound<'_, PyAny>) -> PyResult<String> {
    Ok(match key_value(key, v)? {
        strainwave::Value::Number(x) => format!("{x:?}"),
        other => other.to_string(),
    })
}
