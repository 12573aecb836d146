//! Shared output helpers: JSON on stdout, the list of defaults and choices.

use serde_json::{json, Value};

use crate::input::Input;

/// Appends a line to a `String` report: `outln!(out, "x = {x}")`.
#[macro_export]
macro_rules! outln {
    ($o:expr) => {
        $o.push('\n')
    };
    ($o:expr, $($t:tt)*) => {{
        $o.push_str(&format!($($t)*));
        $o.push('\n');
    }};
}

/// A JSON value as pretty text with a final newline.
pub fn to_json(v: &Value) -> miette::Result<String> {
    let text =
        serde_json::to_string_pretty(v).map_err(|e| miette::miette!("cannot write JSON: {e}"))?;
    Ok(text + "\n")
}

/// The `drive` block every JSON output carries: where the drive came from, the
/// overrides, the keys left at their defaults and the preset's choices.
pub fn provenance(input: &Input) -> Value {
    let d = &input.drive;
    json!({
        "source": input.source.name,
        "overrides": input.overrides,
        "defaults_used": d.defaults_used(),
        "preset_choices": d.preset_choices().iter().map(|(k, why)| json!({"key": k, "why": why})).collect::<Vec<_>>(),
        "calibrations": d.calibrations().iter().map(|(k, what)| json!({"key": k, "calibration": what})).collect::<Vec<_>>(),
    })
}

/// The same as text, for the end of a human-readable report.
pub fn provenance_text(input: &Input) -> String {
    let d = &input.drive;
    let mut s = format!("drive: {}", input.source.name);
    if !input.overrides.is_empty() {
        s.push_str(&format!("\noverrides: {}", input.overrides.join(" ")));
    }
    for (k, why) in d.preset_choices() {
        s.push_str(&format!("\npreset choice (not in the paper): {k}: {why}"));
    }
    for (k, what) in d.calibrations() {
        s.push_str(&format!("\ncalibration: {k} = {what}"));
    }
    if !d.defaults_used().is_empty() {
        s.push_str(&format!(
            "\ndefaults used ({}; see docs/drive-file.md): {}",
            d.defaults_used().len(),
            d.defaults_used().join(", ")
        ));
    }
    s
}

/// Millimetres from metres, rounded to 0.1 µm (the library's [`strainwave::json::mm`]).
pub use strainwave::json::mm;
