//! The Python exceptions, and the library's [`Error`] mapped onto them with the key and
//! line it is about.
//!
//! - `StrainwaveError`: the base of all;
//! - `DriveError`: the input is refused (a drive file or text, a key, a value, a preset
//!   name, a points file, a free key of a fit), with `.key` (the dotted key, or `None`)
//!   and `.line` (1-based line of the text it came from, or `None`);
//! - `SolveError`: a solver did not converge or met a singular system, with
//!   `.angle_deg` (the generator angle, or `None`);
//! - `InternalError`: a bug of strainwave (a panic caught before it reached Python).
//!
//! Every exception has `.kind`, the library's name of the error (`Parse`, `Invalid`, …).

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;
use strainwave::Error;

create_exception!(
    strainwave,
    StrainwaveError,
    PyException,
    "Base of strainwave's errors."
);
create_exception!(
    strainwave,
    DriveError,
    StrainwaveError,
    "A drive, key, value or data file that strainwave refuses (`.key`, `.line`, `.kind`)."
);
create_exception!(
    strainwave,
    SolveError,
    StrainwaveError,
    "A solve that did not converge or met a singular system (`.angle_deg`, `.kind`)."
);
create_exception!(
    strainwave,
    InternalError,
    StrainwaveError,
    "A bug of strainwave: a panic caught before it reached Python."
);

/// The library's name of an error's variant.
fn kind(e: &Error) -> &'static str {
    match e {
        Error::Parse { .. } => "Parse",
        Error::Invalid { .. } => "Invalid",
        Error::Override { .. } => "Override",
        Error::Io { .. } => "Io",
        Error::UnknownPreset { .. } => "UnknownPreset",
        Error::NoShiftForInterference { .. } => "NoShiftForInterference",
        Error::NoConvergence { .. } => "NoConvergence",
        Error::SingularContactSystem { .. } => "SingularContactSystem",
        Error::LinearisationNoConvergence { .. } => "LinearisationNoConvergence",
        Error::SolveFailed { .. } => "SolveFailed",
        Error::Points { .. } => "Points",
        Error::FreeKey { .. } => "FreeKey",
        Error::HalfTurnBroken { .. } => "HalfTurnBroken",
        Error::NoEngagement { .. } => "NoEngagement",
    }
}

/// Whether the error is a solver's (as opposed to refused input).
fn is_solve(e: &Error) -> bool {
    matches!(
        e,
        Error::NoConvergence { .. }
            | Error::SingularContactSystem { .. }
            | Error::LinearisationNoConvergence { .. }
            | Error::SolveFailed { .. }
            | Error::HalfTurnBroken { .. }
    )
}

/// 1-based line of byte offset `at` in `text`.
fn line_of(text: &str, at: usize) -> usize {
    text.as_bytes()[..at.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// The line of `text` (the drive text or points file the error came from) that `e` is
/// about, if it points at one.
fn line(e: &Error, text: Option<&str>) -> Option<usize> {
    match (e, text) {
        (Error::Points { line, .. }, _) => *line,
        (Error::Parse { span: Some(s), .. }, Some(t)) => Some(line_of(t, s.start)),
        (Error::Invalid { key, .. }, Some(t)) => {
            strainwave::Drive::key_span(t, key).map(|s| line_of(t, s.start))
        }
        _ => None,
    }
}

/// The Python exception of `e`; `text` is the drive text or points file it came from,
/// for `.line`.
pub(crate) fn to_py(e: &Error, text: Option<&str>) -> PyErr {
    Python::attach(|py| {
        let err = if is_solve(e) {
            SolveError::new_err(e.to_string())
        } else {
            DriveError::new_err(e.to_string())
        };
        let v = err.value(py);
        let set = || -> PyResult<()> {
            v.setattr("kind", kind(e))?;
            if is_solve(e) {
                v.setattr("angle_deg", e.generator_angle_deg())?;
            } else {
                v.setattr("key", e.key())?;
                v.setattr("line", line(e, text))?;
            }
            Ok(())
        };
        match set() {
            Ok(()) => err,
            Err(other) => other,
        }
    })
}

/// A `DriveError` about `key` that the library does not raise itself (a value of a
/// Python type no drive key takes).
pub(crate) fn drive_error(key: &str, message: &str) -> PyErr {
    Python::attach(|py| {
        let err = DriveError::new_err(format!("`{key}`: {message}"));
        let v = err.value(py);
        let set = || -> PyResult<()> {
            v.setattr("kind", "Invalid")?;
            v.setattr("key", key)?;
            v.setattr("line", py.None())?;
            Ok(())
        };
        match set() {
            Ok(()) => err,
            Err(other) => other,
        }
    })
}

/// `Result` of the library as `PyResult`, with no text for lines.
pub(crate) trait OrPy<T> {
    fn or_py(self) -> PyResult<T>;
    fn or_py_in(self, text: &str) -> PyResult<T>;
}

impl<T> OrPy<T> for strainwave::Result<T> {
    fn or_py(self) -> PyResult<T> {
        self.map_err(|e| to_py(&e, None))
    }
    fn or_py_in(self, text: &str) -> PyResult<T> {
        self.map_err(|e| to_py(&e, Some(text)))
    }
}
