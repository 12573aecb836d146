//! `strainwave presets` and `strainwave preset NAME`.

use serde_json::json;
use strainwave::Drive;

use crate::input::InputReport;
use crate::output::to_json;

/// Arguments of `presets`.
#[derive(Debug, clap::Args)]
pub struct ListArgs {
    /// JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `preset`.
#[derive(Debug, clap::Args)]
pub struct PrintArgs {
    /// Preset name (see `strainwave presets`).
    pub name: String,
}

/// Lists the presets.
pub fn list(a: &ListArgs) -> miette::Result<String> {
    if a.json {
        let v: Vec<_> = Drive::preset_names()
            .map(|(name, title)| json!({"name": name, "title": title}))
            .collect();
        return to_json(&json!(v));
    }
    let mut out = String::new();
    for (name, title) in Drive::preset_names() {
        outln!(out, "{:<10} {}", name, title);
    }
    Ok(out)
}

/// Prints one preset as a complete drive file.
pub fn print(a: &PrintArgs) -> miette::Result<String> {
    let drive = Drive::preset(&a.name).map_err(|e| {
        InputReport::plain(
            e.to_string(),
            Some("`strainwave presets` lists them".into()),
        )
    })?;
    let text = drive
        .commented_toml()
        .map_err(|e| miette::miette!("preset {} does not load: {e}", a.name))?;
    Ok(text)
}
