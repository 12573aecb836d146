//! Reading a drive from the command line (a file or `--preset`, plus `--set`), and
//! turning the library's errors into reports that point at the offending text.

use std::ops::Range;

use clap::Args;
use miette::{Diagnostic, NamedSource, SourceSpan};
use strainwave::{Drive, Error};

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
    /// The preset's name, if the drive is a built-in one.
    pub preset: Option<String>,
}

/// A drive that loaded, with where it came from.
pub struct Input {
    pub source: DriveSource,
    /// The drive, validated.
    pub drive: Drive,
    /// The `--set` overrides, in order.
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
                    preset: None,
                })
            }
            (None, Some(name)) => {
                let drive = Drive::preset(name).map_err(|e| InputReport::plain(e.to_string(), Some("`strainwave presets` lists them".into())))?;
                Ok(DriveSource {
                    name: drive.source().to_string(),
                    text: drive.preset_text().unwrap_or_default().to_string(),
                    preset: Some(name.to_string()),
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
        let fail = |e: Error| report(&source, &self.set, &e);
        let drive = match &source.preset {
            Some(name) => Drive::preset(name).and_then(|d| d.with_assignments(&self.set)),
            None => {
                Drive::from_toml_with(&source.text, &self.set).map(|d| d.named(source.name.clone()))
            }
        }
        .map_err(fail)?;
        Ok(Input {
            source,
            drive,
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
            let from_override = overrides.iter().rev().find(|a| a.split_once('=').map(|(k, _)| k.trim()) == Some(Drive::key_root(key)));
            match (from_override, Drive::key_span(&source.text, key)) {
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
