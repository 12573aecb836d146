//! [`Drive`]: a drive description that has been read, overridden and validated — the
//! only way into a [`Model`](crate::Model).

use std::path::Path;

use crate::drive::{self, overrides, schema, DriveSpec};
use crate::error::{Error, Result};
use crate::presets::{self, Preset};

/// A validated drive: the parameters ([`DriveSpec`]), where they came from, the keys
/// left at their documented defaults, and the calibrations the drive relies on.
///
/// Every constructor validates, so a `Drive` that exists can be modelled.
///
/// ```
/// use strainwave::Drive;
///
/// let drive = Drive::preset("paper-1")?;
/// assert_eq!(drive.spec().gears.teeth_flexspline, 196);
///
/// // A new drive with one key changed; the error names a bad key.
/// let shifted = drive.with("gears.shift_circular", 4.306)?;
/// assert_eq!(shifted.spec().gears.shift_circular, 4.306);
/// let err = drive.with("gears.teeth_flexspline", -3).unwrap_err();
/// assert!(err.to_string().contains("gears.teeth_flexspline"));
/// # Ok::<(), strainwave::Error>(())
/// ```
#[derive(Debug, Clone)]
pub struct Drive {
    /// A name for messages: `preset NAME`, a path, or `TOML text`.
    source: String,
    /// The keys as the source gave them, with the overrides applied.
    table: toml::Table,
    /// The overrides applied, as `dotted.key=value`, in order.
    overrides: Vec<String>,
    /// The parameters, validated.
    spec: DriveSpec,
    /// Dotted keys that took their documented default.
    defaults_used: Vec<String>,
    /// The preset this drive started from.
    preset: Option<&'static Preset>,
}

/// A value for [`Drive::with`]: a number, an integer, a flag or a word.
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    /// A real number (lengths in mm, angles in degrees, as the key's name says).
    Number(f64),
    /// An integer (tooth and ball counts, resolutions).
    Integer(i64),
    /// A flag.
    Bool(bool),
    /// A word (`cos2`, `revolution`).
    Text(String),
}

impl From<f64> for Value {
    fn from(x: f64) -> Self {
        Value::Number(x)
    }
}
impl From<i64> for Value {
    fn from(x: i64) -> Self {
        Value::Integer(x)
    }
}
impl From<i32> for Value {
    fn from(x: i32) -> Self {
        Value::Integer(x.into())
    }
}
impl From<bool> for Value {
    fn from(x: bool) -> Self {
        Value::Bool(x)
    }
}
impl From<&str> for Value {
    fn from(x: &str) -> Self {
        Value::Text(x.to_string())
    }
}
impl From<String> for Value {
    fn from(x: String) -> Self {
        Value::Text(x)
    }
}

impl Value {
    fn to_toml(&self) -> toml::Value {
        match self {
            Value::Number(x) => toml::Value::Float(*x),
            Value::Integer(x) => toml::Value::Integer(*x),
            Value::Bool(x) => toml::Value::Boolean(*x),
            Value::Text(x) => toml::Value::String(x.clone()),
        }
    }
}

impl std::fmt::Display for Value {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Value::Number(x) => write!(f, "{x:?}"),
            Value::Integer(x) => write!(f, "{x}"),
            Value::Bool(x) => write!(f, "{x}"),
            Value::Text(x) => write!(f, "{x}"),
        }
    }
}

impl Drive {
    /// A built-in drive by name (`paper-1`, `paper-2`, `ratio-69`, `ratio-99`,
    /// `ratio-129`; [`Drive::preset_names`]).
    pub fn preset(name: &str) -> Result<Drive> {
        let p = presets::find(name)?;
        let mut d = Drive::build::<&str>(format!("preset {}", p.name), p.text, &[])?;
        d.preset = Some(p);
        Ok(d)
    }

    /// The names and one-line titles of the built-in drives.
    pub fn preset_names() -> impl Iterator<Item = (&'static str, &'static str)> {
        presets::PRESETS.iter().map(|p| (p.name, p.title))
    }

    /// A drive from TOML text (the drive file format, docs/drive-file.md). Unknown keys
    /// and wrong types are [`Error::Parse`] with the byte span in `text`; values the
    /// model refuses are [`Error::Invalid`] naming the key.
    pub fn from_toml_str(text: &str) -> Result<Drive> {
        Drive::build::<&str>("TOML text".into(), text, &[])
    }

    /// [`Drive::from_toml_str`] with `dotted.key=value` overrides applied in order
    /// before the drive is validated (the command line's `--set`): the text alone need
    /// not be valid, only the result.
    pub fn from_toml_with<S: AsRef<str>>(text: &str, assignments: &[S]) -> Result<Drive> {
        Drive::build("TOML text".into(), text, assignments)
    }

    /// A drive read from a TOML file; an unreadable file is [`Error::Io`].
    pub fn from_path(path: impl AsRef<Path>) -> Result<Drive> {
        let path = path.as_ref();
        let text = std::fs::read_to_string(path).map_err(|e| Error::Io {
            path: path.display().to_string(),
            message: e.to_string(),
        })?;
        let mut d = Drive::from_toml_str(&text)?;
        d.source = path.display().to_string();
        Ok(d)
    }

    /// The drive read from `text`, with `assignments` applied, validated.
    fn build<S: AsRef<str>>(source: String, text: &str, assignments: &[S]) -> Result<Drive> {
        // The source alone first, so that its own errors carry a span.
        DriveSpec::from_toml_str(text)?;
        let table: toml::Table = toml::from_str(text).map_err(|e| drive::parse_error(text, &e))?;
        let mut d = Drive {
            source,
            table: toml::Table::new(),
            overrides: Vec::new(),
            spec: DriveSpec::default(),
            defaults_used: Vec::new(),
            preset: None,
        };
        d.rebuild(table, assignments.iter().map(|a| a.as_ref().to_string()))?;
        Ok(d)
    }

    /// Applies `assignments` to `table`, then reads and validates the result into
    /// `self`.
    fn rebuild(
        &mut self,
        mut table: toml::Table,
        assignments: impl IntoIterator<Item = String>,
    ) -> Result<()> {
        let mut applied = self.overrides.clone();
        for a in assignments {
            overrides::apply(&mut table, &a)?;
            applied.push(a);
        }
        let defaults_used = schema::absent_keys(&table);
        let spec = DriveSpec::from_table(table.clone())?;
        spec.validate()?;
        self.table = table;
        self.spec = spec;
        self.defaults_used = defaults_used;
        self.overrides = applied;
        Ok(())
    }
}

impl PartialEq for Drive {
    /// Equal parameters from equal sources with equal overrides.
    fn eq(&self, other: &Self) -> bool {
        self.spec == other.spec
            && self.source == other.source
            && self.overrides == other.overrides
            && self.preset.map(|p| p.name) == other.preset.map(|p| p.name)
    }
}

impl Drive {
    /// A new drive with `key` (dotted, as in a drive file) set to `value`, validated.
    /// An unknown key is [`Error::Override`] listing its section's keys; a value the
    /// model refuses is [`Error::Invalid`] naming the key.
    pub fn with(&self, key: &str, value: impl Into<Value>) -> Result<Drive> {
        self.with_all([(key, value.into())])
    }

    /// [`Drive::with`] for several keys at once, validated once at the end (so keys
    /// that must change together, such as both tooth counts, can).
    pub fn with_all<'k>(
        &self,
        values: impl IntoIterator<Item = (&'k str, Value)>,
    ) -> Result<Drive> {
        let mut table = self.table.clone();
        let mut assignments = Vec::new();
        for (key, value) in values {
            let assignment = format!("{key}={value}");
            overrides::set(&mut table, key, value.to_toml()).map_err(|reason| Error::Override {
                assignment: assignment.clone(),
                reason,
            })?;
            assignments.push(assignment);
        }
        let mut d = self.clone();
        d.overrides.extend(assignments);
        d.rebuild(table, std::iter::empty())?;
        Ok(d)
    }

    /// A new drive with `dotted.key=value` overrides (values as TOML, a bare word a
    /// string: the command line's `--set`), validated once at the end.
    pub fn with_assignments<S: AsRef<str>>(&self, assignments: &[S]) -> Result<Drive> {
        let mut d = self.clone();
        d.rebuild(
            self.table.clone(),
            assignments.iter().map(|a| a.as_ref().to_string()),
        )?;
        Ok(d)
    }

    /// The validated parameters.
    pub fn spec(&self) -> &DriveSpec {
        &self.spec
    }

    /// Where the drive came from: `preset NAME`, a path, or `TOML text`.
    pub fn source(&self) -> &str {
        &self.source
    }

    /// The same drive under another source name (for messages).
    pub fn named(mut self, source: impl Into<String>) -> Drive {
        self.source = source.into();
        self
    }

    /// The overrides applied since the source, as `dotted.key=value`, in order.
    pub fn overrides(&self) -> &[String] {
        &self.overrides
    }

    /// Dotted keys that took their documented default (docs/drive-file.md).
    pub fn defaults_used(&self) -> &[String] {
        &self.defaults_used
    }

    /// Keys the preset chose beyond the paper, with the reason (empty for a file).
    pub fn preset_choices(&self) -> Vec<(&'static str, &'static str)> {
        self.preset.map(|p| p.choices.to_vec()).unwrap_or_default()
    }

    /// The calibrations this drive uses, with what each reproduces: the calibrated
    /// defaults that its source did not set, and the preset's calibrated keys that no
    /// override changed (docs/calibration.md). Every output that uses one names it.
    pub fn calibrations(&self) -> Vec<(&'static str, &'static str)> {
        let overridden = |k: &str| self.overrides.iter().any(|o| overrides::key(o) == Some(k));
        let defaults = schema::CALIBRATIONS
            .iter()
            .filter(|(k, _)| self.defaults_used.iter().any(|d| d == k))
            .copied();
        let preset = self
            .preset
            .map(|p| p.calibrations)
            .unwrap_or_default()
            .iter()
            .filter(move |(k, _)| !overridden(k))
            .copied();
        defaults.chain(preset).collect()
    }

    /// The preset's own TOML text (only what the paper gives and the preset's
    /// choices), if this drive is a built-in one.
    pub fn preset_text(&self) -> Option<&'static str> {
        self.preset.map(|p| p.text)
    }

    /// The byte span in drive-file `text` of dotted `key`'s value (for a report that
    /// points at the line an [`Error::Invalid`] is about).
    pub fn key_span(text: &str, key: &str) -> Option<std::ops::Range<usize>> {
        drive::spans::key_span(text, key)
    }

    /// The key an override must set to change dotted `key` (`cam.fourier[1].n` →
    /// `cam.fourier`).
    pub fn key_root(key: &str) -> &str {
        drive::spans::key_root(key)
    }

    /// The gear ratio u of the fixed member's choice (docs/model.md §1).
    pub fn gear_ratio(&self) -> f64 {
        crate::kinematics::gear_ratio(&self.spec)
    }

    /// The axial stations over the face width at which the gaps are evaluated, from
    /// the front face, m.
    pub fn axial_stations_m(&self) -> Vec<f64> {
        crate::mesh::interference::axial_stations(&self.spec)
    }

    /// The flexspline alone under a radial patch load at both major axes (the
    /// CalculiX check case of docs/validation-shell.md).
    pub fn shell_response(
        &self,
        load: &crate::flexspline::patch::PatchLoad,
    ) -> Result<crate::flexspline::patch::PatchResponse> {
        crate::flexspline::patch::patch_response(&self.spec, load)
    }

    /// The assembled drive with no torque at cage angle `cage_angle_deg` (ball 0 from
    /// the major axis): the flexspline's shape, the ball loads, the bore pressure
    /// (docs/model.md §4).
    pub fn assemble(&self, cage_angle_deg: f64) -> Result<crate::analysis::unloaded::Unloaded> {
        crate::analysis::unloaded::Unloaded::solve(&self.spec, cage_angle_deg.to_radians())
    }

    /// The drive as a TOML drive file with every key (defaults filled in); reading it
    /// back gives the same parameters.
    pub fn to_toml(&self) -> String {
        toml::to_string(&self.spec.to_table()).unwrap_or_default()
    }
}
