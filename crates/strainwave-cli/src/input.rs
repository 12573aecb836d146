//! Reading a drive from the command line (a file or `--preset`, plus `--set`), and
//! turning the library's errors into reports that point at the offending text.

use std::ops::Range;

use clap::Args;
use miette::{Diagnostic, NamedSource, SourceSpan};
use strainwave::drive::spans::{key_root, key_span};
use strainwave::drive::{self, LoadedDrive};
use strainwave::presets;
use strainwave::Error;

/// How a command is given its drive.
#[derive(Debug, Clone, Args)]
pub struct DriveArgs {
    /// Drive description file (TOML). See `strainwave preset paper-1` for a complete one.
    #[arg(value_name = "DRIVE.toml", conflicts_with = "preset")]
    pub file: Option<std::path::PathBuf>,
    /// Use a built-in drive instead of a file (see `strainwave presets`).
    #[arg(long, value_name = "NAME")]
    pub preset: Option<String>,
    /// Override a key, e.g. `--set gears.shift_circular=3.99` (repeatable; values are TOML, a bare word is a string).
    #[arg(long = "set", value_name = "KEY=VALUE")]
    pub set: Vec<String>,
}

/// Where the drive text came from.
#[derive(Debug, Clone)]
pub struct DriveSource {
    /// A name for messages: the path, or `preset NAME`.
    pub name: String,
    /// The TOML text.
    pub text: String,
    /// Keys the preset chose beyond the paper.
    pub choices: Vec<(String, String)>,
    /// Keys the preset holds at calibrated values, with what they reproduce.
    pub calibrations: Vec<(String, String)>,
}

/// A drive that loaded, with where it came from.
pub struct Input {
    pub source: DriveSource,
    pub loaded: LoadedDrive,
    pub overrides: Vec<String>,
}

/// A report about the drive input.
#[derive(Debug, thiserror::Error, Diagnostic)]
#[error("{message}")]
pub struct InputReport {
    message: String,
    #[source_code]
    src: Option<NamedSource<String>>,
    #[label("{label}")]
    span: Option<SourceSpan>,
    label: String,
    #[help]
    help: Option<String>,
}

impl InputReport {
    /// A report that marks `span` of `src` with `label`.
    pub fn spanned(
        message: String,
        src: NamedSource<String>,
        span: SourceSpan,
        label: String,
        help: Option<String>,
    ) -> Self {
        InputReport {
            message,
            src: Some(src),
            span: Some(span),
            label,
            help,
        }
    }

    /// A report with no source text.
    pub fn plain(message: String, help: Option<String>) -> Self {
        InputReport {
            message,
            src: None,
            span: None,
            label: String::new(),
            help,
        }
    }
}

impl DriveArgs {
    /// Reads the source text.
    pub fn source(&self) -> miette::Result<DriveSource> {
        match (&self.file, &self.preset) {
            (Some(path), _) => {
                let text = std::fs::read_to_string(path).map_err(|e| {
                    InputReport::plain(format!("cannot read drive file {}: {e}", path.display()), None)
                })?;
                Ok(DriveSource {
                    name: path.display().to_string(),
                    text,
                    choices: Vec::new(),
                    calibrations: Vec::new(),
                })
            }
            (None, Some(name)) => {
                let p = presets::find(name).map_err(|e| InputReport::plain(e.to_string(), Some("`strainwave presets` lists them".into())))?;
                Ok(DriveSource {
                    name: format!("preset {}", p.name),
                    text: p.text.to_string(),
                    choices: p.choices.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
                    calibrations: p.calibrations.iter().map(|(k, v)| (k.to_string(), v.to_string())).collect(),
                })
            }
            (None, None) => Err(InputReport::plain(
                "no drive given".into(),
                Some("pass a drive file, or --preset NAME (e.g. --preset paper-1; `strainwave presets` lists them)".into()),
            )
            .into()),
        }
    }

    /// Reads, overrides and validates the drive.
    pub fn load(&self) -> miette::Result<Input> {
        let source = self.source()?;
        let loaded =
            drive::load(&source.text, &self.set).map_err(|e| report(&source, &self.set, &e))?;
        Ok(Input {
            source,
            loaded,
            overrides: self.set.clone(),
        })
    }

    /// Loads the drive with extra overrides appended (used by `calibrate`).
    pub fn load_with(&self, extra: &[String]) -> miette::Result<Input> {
        let mut args = self.clone();
        args.set.extend_from_slice(extra);
        args.load()
    }
}

/// Turns a library error about the drive input into a report with the source text.
pub fn report(source: &DriveSource, overrides: &[String], e: &Error) -> miette::Report {
    let src = || Some(NamedSource::new(source.name.clone(), source.text.clone()));
    let r = match e {
        Error::Parse { span: Some(span), .. } => InputReport {
            message: format!("invalid drive in {}: {}", source.name, e.to_string().trim()),
            src: src(),
            span: Some(to_span(span.clone())),
            label: "here".into(),
            help: Some("`strainwave preset paper-1` prints a complete drive file with every key documented".into()),
        },
        Error::Parse { span: None, .. } => InputReport::plain(
            format!("invalid drive after --set overrides ({}): {}", overrides.join(" "), e.to_string().trim()),
            None,
        ),
        Error::Invalid { key, .. } => {
            let from_override = overrides.iter().rev().find(|a| a.split_once('=').map(|(k, _)| k.trim()) == Some(key_root(key)));
            match (from_override, key_span(&source.text, key)) {
                (Some(a), _) => InputReport::plain(format!("{e}"), Some(format!("set by --set {a}"))),
                (None, Some(span)) => InputReport {
                    message: format!("{e}"),
                    src: src(),
                    span: Some(to_span(span)),
                    label: key.to_string(),
                    help: None,
                },
                (None, None) => InputReport::plain(
                    format!("{e}"),
                    Some(format!("`{}` is not in {}: the value is its default or derived from other keys", key, source.name)),
                ),
            }
        }
        other => InputReport::plain(other.to_string(), None),
    };
    r.into()
}

fn to_span(r: Range<usize>) -> SourceSpan {
    SourceSpan::from(r.start..r.end)
}
